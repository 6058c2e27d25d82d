# The apps run as a user runs them: each test binary gets the app's path on its command line.
if(TARGET pcl_symmetry_detect)
  pcl_symmetry_add_test(test_detect_app test_detect_app.cpp
    ARGS $<TARGET_FILE:pcl_symmetry_detect>)
  target_link_libraries(test_detect_app PRIVATE nlohmann_json::nlohmann_json)
  add_dependencies(test_detect_app pcl_symmetry_detect)
  set_tests_properties(test_detect_app PROPERTIES TIMEOUT 300)
endif()

# The viewer's screenshots, rendered under xvfb-run (skipped without it) on a result of
# pcl_symmetry_detect; the PNGs are decoded with VTK's reader.
if(TARGET pcl_symmetry_viewer AND TARGET pcl_symmetry_detect AND TARGET pcl_visualization
   AND TARGET VTK::IOImage)
  pcl_symmetry_add_test(test_viewer_app test_viewer_app.cpp
    ARGS $<TARGET_FILE:pcl_symmetry_viewer> $<TARGET_FILE:pcl_symmetry_detect>)
  target_link_libraries(test_viewer_app PRIVATE VTK::IOImage)
  add_dependencies(test_viewer_app pcl_symmetry_viewer pcl_symmetry_detect)
  set_tests_properties(test_viewer_app PROPERTIES TIMEOUT 400)
endif()

# Compression round trip through both apps (issue #6).
if(TARGET pcl_symmetry_compress AND TARGET pcl_symmetry_decompress)
  pcl_symmetry_add_test(test_compress_app test_compress_app.cpp
    ARGS $<TARGET_FILE:pcl_symmetry_compress> $<TARGET_FILE:pcl_symmetry_decompress>)
  target_link_libraries(test_compress_app PRIVATE pcl_symmetry::filters)
  add_dependencies(test_compress_app pcl_symmetry_compress pcl_symmetry_decompress)
  set_tests_properties(test_compress_app PROPERTIES TIMEOUT 300)
endif()

# Symmetry-based reconstruction through its app (issue #6).
if(TARGET pcl_symmetry_reconstruct)
  pcl_symmetry_add_test(test_reconstruct_app test_reconstruct_app.cpp
    ARGS $<TARGET_FILE:pcl_symmetry_reconstruct>)
  target_link_libraries(test_reconstruct_app PRIVATE pcl_symmetry::filters)
  add_dependencies(test_reconstruct_app pcl_symmetry_reconstruct)
  set_tests_properties(test_reconstruct_app PROPERTIES TIMEOUT 300)
endif()

# Issue #8: the same input, seed and parameters give the same outputs at --threads 1 and 2
# and from run to run.
if(TARGET pcl_symmetry_detect AND TARGET pcl_symmetry_generate)
  pcl_symmetry_add_test(test_determinism test_determinism.cpp
    ARGS $<TARGET_FILE:pcl_symmetry_detect> $<TARGET_FILE:pcl_symmetry_generate>)
  target_link_libraries(test_determinism PRIVATE nlohmann_json::nlohmann_json)
  add_dependencies(test_determinism pcl_symmetry_detect pcl_symmetry_generate)
  set_tests_properties(test_determinism PROPERTIES TIMEOUT 300)
endif()

# Issue #8: outputs are never half-written. Kills the apps (SIGKILL at timed moments and, under
# ptrace, at each rename) and checks the output folder holds the previous or the new result.
if(TARGET pcl_symmetry_detect AND TARGET pcl_symmetry_compress)
  pcl_symmetry_add_test(test_kill_safety test_kill_safety.cpp
    ARGS $<TARGET_FILE:pcl_symmetry_detect> $<TARGET_FILE:pcl_symmetry_compress>)
  target_link_libraries(test_kill_safety PRIVATE nlohmann_json::nlohmann_json)
  add_dependencies(test_kill_safety pcl_symmetry_detect pcl_symmetry_compress)
  set_tests_properties(test_kill_safety PROPERTIES TIMEOUT 300)
endif()

# Issue #8's bad-input table (docs/bad_input.md): every app on every bad input, one test a row.
# Each app built is passed as NAME=PATH; the rows of an app that is not (the viewer without
# PCL's visualization) are skipped. libjpeg writes the test's JPEG inputs.
set(_bad_input_apps "")
set(_bad_input_deps "")
foreach(_app detect compress decompress reconstruct evaluate generate viewer image mesh)
  if(TARGET pcl_symmetry_${_app}
     AND (NOT _app STREQUAL "viewer" OR TARGET pcl_visualization))
    list(APPEND _bad_input_apps ${_app}=$<TARGET_FILE:pcl_symmetry_${_app}>)
    list(APPEND _bad_input_deps pcl_symmetry_${_app})
  endif()
endforeach()
find_package(JPEG)
if(_bad_input_apps AND JPEG_FOUND)
  pcl_symmetry_add_test(test_bad_input test_bad_input.cpp ARGS ${_bad_input_apps})
  target_link_libraries(test_bad_input PRIVATE JPEG::JPEG)
  add_dependencies(test_bad_input ${_bad_input_deps})
  set_tests_properties(test_bad_input PROPERTIES TIMEOUT 600)
endif()
