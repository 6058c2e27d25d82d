# The image modality (issue #9): PNG / JPEG reading and PNG writing with libpng and libjpeg
# (not VTK's readers, which print and may crash on truncated files); Harris corners and colour
# ring histograms -> the feature graph and matcher -> growing on the pixel grid -> pictures.
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
target_sources(pcl_symmetry PRIVATE
  image_io.cpp
  image_codec.cpp
  png_header_check.cpp
  png_reader.cpp
  jpeg_reader.cpp
  png_writer.cpp
  harris_corners.cpp
  colour_histogram.cpp
  pixel_region_growing.cpp
  pixel_grid_motion.cpp
  image_symmetry_detector.cpp
  image_output.cpp)
# Linked here: the imported targets exist in this directory's scope.
target_link_libraries(pcl_symmetry PRIVATE PNG::PNG JPEG::JPEG)
