# The apps run as a user runs them: each test binary gets the app's path on its command line.
if(TARGET pcl_symmetry_detect)
  pcl_symmetry_add_test(test_detect_app test_detect_app.cpp
    ARGS $<TARGET_FILE:pcl_symmetry_detect>)
  target_link_libraries(test_detect_app PRIVATE nlohmann_json::nlohmann_json)
  add_dependencies(test_detect_app pcl_symmetry_detect)
  set_tests_properties(test_detect_app PROPERTIES TIMEOUT 300)
endif()
