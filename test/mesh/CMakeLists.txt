# Issue #9: symmetry detection on triangle meshes.
pcl_symmetry_add_test(test_mesh_symmetry test_mesh_symmetry.cpp)

# The app as a user runs it (its path on the command line), on generated meshes, bad inputs
# and the shared CAD meshes (skipped when absent).
if(TARGET pcl_symmetry_mesh)
  pcl_symmetry_add_test(test_mesh_app test_mesh_app.cpp
    ARGS $<TARGET_FILE:pcl_symmetry_mesh>)
  target_link_libraries(test_mesh_app PRIVATE nlohmann_json::nlohmann_json)
  add_dependencies(test_mesh_app pcl_symmetry_mesh)
  set_tests_properties(test_mesh_app PROPERTIES TIMEOUT 600)
endif()
