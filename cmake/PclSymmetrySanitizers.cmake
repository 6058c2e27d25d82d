# AddressSanitizer + UndefinedBehaviorSanitizer, and the libFuzzer flags of fuzz/.
#
# PCL_SYMMETRY_SANITIZE=ON instruments every target of the build (GCC or Clang). Undefined
# behaviour is fatal (-fno-sanitize-recover=undefined), so a test that triggers it fails.
# Dependencies (PCL, VTK, Boost, GoogleTest) come from Debian packages and are not
# instrumented; AddressSanitizer still checks every heap block they allocate through
# operator new / malloc.

option(PCL_SYMMETRY_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

set(PCL_SYMMETRY_SANITIZER_FLAGS
  -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

if(PCL_SYMMETRY_SANITIZE)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    message(FATAL_ERROR "PCL_SYMMETRY_SANITIZE needs GCC or Clang, not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(${PCL_SYMMETRY_SANITIZER_FLAGS})
  add_link_options(-fsanitize=address,undefined)
endif()

# pcl_symmetry_sanitize(<target>): the sanitizer flags on one target, whatever
# PCL_SYMMETRY_SANITIZE says (the fuzz/ targets are always sanitized).
function(pcl_symmetry_sanitize target)
  target_compile_options(${target} PRIVATE ${PCL_SYMMETRY_SANITIZER_FLAGS})
  target_link_options(${target} PRIVATE -fsanitize=address,undefined)
endfunction()
