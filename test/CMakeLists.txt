# Tests that need ../shared/data look for it here and skip (GTEST_SKIP) when it is absent.
set(PCL_SYMMETRY_SHARED_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH
  "Folder of the shared real scans and meshes used by data-driven tests")

add_subdirectory(common)
add_subdirectory(io)
add_subdirectory(features)
add_subdirectory(graph)
add_subdirectory(matching)
add_subdirectory(generation)
add_subdirectory(evaluation)
foreach(_module segmentation detection filters apps mesh image)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_module}/CMakeLists.txt)
    add_subdirectory(${_module})
  endif()
endforeach()
add_subdirectory(package)
