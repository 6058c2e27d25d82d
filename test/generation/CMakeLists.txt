# Generator tests (helper-owned): every scene kind is deterministic for a seed and its ground
# truth is consistent with its points. Small scenes, so the whole set runs in seconds.
pcl_symmetry_add_test(test_ray_caster test_ray_caster.cpp)
pcl_symmetry_add_test(test_ray_caster_closest test_ray_caster_closest.cpp)
pcl_symmetry_add_test(test_facade_generator test_facade_generator.cpp)
pcl_symmetry_add_test(test_relief_generator test_relief_generator.cpp)
pcl_symmetry_add_test(test_parts_generator test_parts_generator.cpp)
pcl_symmetry_add_test(test_clutter_generator test_clutter_generator.cpp)
pcl_symmetry_add_test(test_generate_scene test_generate_scene.cpp)
pcl_symmetry_add_test(test_circuit_image test_circuit_image.cpp)
