# The point cloud and mesh readers behind pcl_symmetry::readScan (), one file per job:
# dispatch and recentring, PCL-based PCD/PLY (with our own header and ASCII body checks),
# and small parsers of our own for OBJ, OFF, STL and XYZ text.
target_sources(pcl_symmetry PRIVATE
  scan.cpp
  scan_io.cpp
  file_bytes.cpp
  make_scan.cpp
  recentre.cpp
  text_parsing.cpp
  to_lower.cpp
  xyz_reader.cpp
  off_reader.cpp
  obj_reader.cpp
  stl_reader.cpp
  pcd_check.cpp
  ply_check.cpp
  cloud2_fields.cpp
  pcl_format_reader.cpp)
