/** \file example_symmetry_editor.cpp  Paint brush strokes on one window of a generated facade
  * and see them on every window (the code of SymmetryEditor's \code block), with timings.
  *
  *   example_symmetry_editor [NUM_POINTS]     (default 200000) */

#include <pcl_symmetry/filters/symmetry_editor.h>
#include <pcl_symmetry/generation/generate_scene.h>

#include <pcl/common/io.h>
#include <pcl/point_types.h>

#include <chrono>
#include <cstdlib>
#include <iostream>

int
main (int argc, char** argv)
{
  if (argc > 2 || (argc == 2 && std::atol (argv[1]) <= 0)) {
    std::cerr << "usage: " << argv[0] << " [NUM_POINTS]\n";
    return 2;
  }
  pcl_symmetry::GenerateOptions options;
  options.num_points = argc == 2 ? static_cast<std::size_t> (std::atol (argv[1])) : 200000;
  const pcl_symmetry::GeneratedScene scene = pcl_symmetry::generateScene ("facade", options);
  pcl::PointCloud<pcl::PointXYZRGB>::Ptr cloud (new pcl::PointCloud<pcl::PointXYZRGB>);
  pcl::copyPointCloud (*scene.cloud, *cloud);
  const pcl::PointCloud<pcl::PointXYZRGB> original = *cloud;
  const pcl_symmetry::Instance& window = scene.truth.instance_sets.front ().instances.front ();
  const pcl::PointXYZRGB& clicked = (*cloud)[window.point_indices.front ()];

  pcl_symmetry::SymmetryEditor<pcl::PointXYZRGB> editor;
  editor.setInputCloud (cloud);           // edited in place
  editor.setSymmetrySet (scene.truth);    // with point_indices, same frame as the cloud
  using Clock = std::chrono::steady_clock;
  const auto ms = [] (Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli> (b - a).count ();
  };
  const int strokes = 100;
  const auto t0 = Clock::now ();
  pcl_symmetry::EditResult result = editor.paint (
      pcl_symmetry::EditSource::instance (window.id),
      pcl_symmetry::EditRegion::brush (clicked.getVector3fMap (), 0.2f), 255, 0, 0);
  const auto t1 = Clock::now ();
  for (int k = 1; k <= strokes && result.success; ++k) // a stroke dragged along the window
    result = editor.paint (pcl_symmetry::EditSource::instance (window.id),
                           pcl_symmetry::EditRegion::brush (
                               clicked.getVector3fMap () + Eigen::Vector3f (0.01f * k, 0, 0), 0.2f),
                           255, 0, 0);
  const auto t2 = Clock::now ();
  if (!result.success)
    return 1;
  std::cout << "last stroke: " << result.num_changed << " points painted in "
            << result.instances.size () << " windows\n"
            << "[done, " << ms (t0, t1) << " ms (first stroke, builds the kd-tree), "
            << ms (t1, t2) / strokes << " ms per stroke : " << cloud->size () << " points]\n";
  while (editor.historySize () > 0)
    editor.undo ();                       // the cloud is back, bit for bit
  std::size_t differ = 0;
  for (std::size_t i = 0; i < cloud->size (); ++i)
    differ += (*cloud)[i].rgba != original[i].rgba ? 1 : 0;
  std::cout << "[done, " << ms (t2, Clock::now ()) << " ms to undo " << strokes + 1
            << " strokes : " << differ << " points differ from the original]\n";
  return differ == 0 ? 0 : 1;
}
