# Issue #9: the image modality.
# Reading and writing PNG / JPEG; the test writes its inputs with libpng and VTK directly.
find_package(PNG REQUIRED)
pcl_symmetry_add_test(test_image_io test_image_io.cpp)
target_link_libraries(test_image_io PRIVATE PNG::PNG VTK::IOImage)

# Harris corners, colour ring histograms, the detector and the growing on the pixel grid.
pcl_symmetry_add_test(test_image_features test_image_features.cpp)
pcl_symmetry_add_test(test_image_symmetry_detector test_image_symmetry_detector.cpp)

# The app as a user runs it: the built-in circuit diagram, PNG and JPEG inputs, bad inputs.
if(TARGET pcl_symmetry_image)
  pcl_symmetry_add_test(test_image_app test_image_app.cpp
    ARGS $<TARGET_FILE:pcl_symmetry_image>)
  add_dependencies(test_image_app pcl_symmetry_image)
  set_tests_properties(test_image_app PROPERTIES TIMEOUT 600)
endif()
