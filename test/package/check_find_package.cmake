# Installs the build tree into a scratch prefix, then configures, builds and runs a small
# project that uses find_package(pcl_symmetry). Run by CTest as `cmake -P`.
file(REMOVE_RECURSE ${WORK_DIR})
set(_prefix ${WORK_DIR}/prefix)

function(run_step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "step failed (${_rc}): ${ARGN}\n${_out}\n${_err}")
  endif()
endfunction()

run_step(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${_prefix} --component Unspecified)
run_step(${CMAKE_COMMAND} -S ${DOWNSTREAM_SOURCE} -B ${WORK_DIR}/build
  -DCMAKE_PREFIX_PATH=${_prefix} -DCMAKE_BUILD_TYPE=Release)
run_step(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run_step(${CMAKE_COMMAND} -E env LD_LIBRARY_PATH=${_prefix}/lib ${WORK_DIR}/build/downstream)
message(STATUS "downstream project built and ran against ${_prefix}")
