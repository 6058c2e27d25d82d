#include <pcl_symmetry/matching/icp_candidate_verifier.h>
#include <pcl_symmetry/matching/impl/icp_candidate_verifier.hpp>

#include <pcl/point_types.h>

// The short list of point types (others: define PCL_SYMMETRY_NO_PRECOMPILE before the
// include). The patches and ICP always use pcl::PointXYZ, so the type only selects the input.
PCL_SYMMETRY_INSTANTIATE_IcpCandidateVerifier (pcl::PointXYZ)
PCL_SYMMETRY_INSTANTIATE_IcpCandidateVerifier (pcl::PointNormal)
PCL_SYMMETRY_INSTANTIATE_IcpCandidateVerifier (pcl::PointXYZRGBNormal)
