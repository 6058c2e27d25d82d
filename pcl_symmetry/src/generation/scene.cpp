#include <pcl_symmetry/generation/scene.h>

#include <stdexcept>

namespace pcl_symmetry {

void
finalizeGeneratedScene (GeneratedScene& scene, const std::vector<std::uint32_t>& labels)
{
  GeneratedScene::Cloud& cloud = *scene.cloud;
  if (labels.size () != cloud.size ())
    throw std::logic_error ("finalizeGeneratedScene: " + std::to_string (labels.size ()) +
                            " labels for " + std::to_string (cloud.size ()) + " points");
  cloud.width = static_cast<std::uint32_t> (cloud.size ());
  cloud.height = 1;
  cloud.is_dense = true;
  scene.truth.offset = Eigen::Vector3d::Zero ();
  scene.truth.num_input_points = cloud.size ();
  scene.truth.assignPointsFromLabels (labels);
  const std::string problem = scene.truth.validate (cloud.size ());
  if (!problem.empty ())
    throw std::logic_error ("generated ground truth (" + scene.kind + ") is invalid: " + problem);
}

pcl::PointCloud<pcl::PointXYZ>
toXYZ (const GeneratedScene::Cloud& cloud)
{
  pcl::PointCloud<pcl::PointXYZ> xyz;
  xyz.resize (cloud.size ());
  for (std::size_t i = 0; i < cloud.size (); ++i)
    xyz[i] = pcl::PointXYZ (cloud[i].x, cloud[i].y, cloud[i].z);
  xyz.width = static_cast<std::uint32_t> (cloud.size ());
  xyz.height = 1;
  xyz.is_dense = cloud.is_dense;
  return xyz;
}

} // namespace pcl_symmetry
