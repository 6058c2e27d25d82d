# Symmetry-based filters (reconstruction, compression, editing; thesis ch. 2.9) live here as
# the pcl_symmetry_filters library once they exist (issue #6). Nothing is built yet.
