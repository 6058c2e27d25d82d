# Scene generators with known answers (ground truth), see docs/generators.md.
target_sources(pcl_symmetry PRIVATE
  random_stream.cpp
  scene.cpp
  ray_caster.cpp
  height_field_glyph.cpp
  glyph_plane.cpp
  composite_solid.cpp
  facade_generator.cpp
  relief_generator.cpp
  parts_generator.cpp
  clutter_generator.cpp
  circuit_image.cpp
  generate_scene.cpp)
