#pragma once

/** \file labelled_symmetry.h  A symmetry set for a labelled real scan: its labelled instances
  * (truthFromLabels) with transforms estimated by ICP, so that the filters of #6 can be
  * measured on real windows where the detector finds none. */

#include <pcl_symmetry/common/symmetry_set.h>
#include <pcl_symmetry/io/scan.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <functional>
#include <map>
#include <string>

namespace pcl_symmetry {
namespace bench {

/** \brief The labelled instances of \a scan as a symmetry set with estimated transforms.
  *
  * truthFromLabels (scan, class_field, instance_field, class_names) gives the instances with
  * identity transforms. Per set, the instance with the most points is the reference (the
  * urshape frame is its placement, transform identity); every other instance's transform
  * urshape -> instance is point-to-point ICP (pcl::IterativeClosestPoint) of the reference's
  * points onto the instance's, started from the translation between their centroids, first
  * pairing points within 5 spacings, then within 2. An instance on which less than half the
  * aligned reference lands (within 2 spacings of its points) is left out: a differently shaped
  * window is no instance of the reference. Sets left with fewer than 2 instances are dropped. Points
  * with non-finite positions are skipped; instance ids stay those of truthFromLabels.
  *
  * \return the set, producer "labelledSymmetry"; empty when the scan has no such labels. */
SymmetrySet
labelledSymmetry (const Scan& scan, const std::string& class_field,
                  const std::string& instance_field, const std::map<int, std::string>& class_names);

/** \brief labelledSymmetry () with the labels of the NUIST facade scans (column_4 the class: 1
  * window, 2 door; column_5 the instance), after printing a line naming its sets to stdout. */
SymmetrySet
labelledWindowsAndDoors (const Scan& scan);

/** What a bench measures on one symmetry set of a real scan: the scan's points (x y z) and
  * the set. */
using RealSymmetryMeasure =
    std::function<void (const pcl::PointCloud<pcl::PointXYZ>::Ptr&, const SymmetrySet&)>;

/** \brief The real-scan part of the filter benches: prints a "## name (path)" heading, reads
  * \a path (prints "missing, skipped" when it is absent), runs SymmetryDetector with default
  * parameters and prints what it found; then calls \a measure with the detector's set and,
  * when \a labelled, with labelledWindowsAndDoors (); a set without instances is skipped. */
void
measureRealScene (const std::string& name, const std::string& path, bool labelled,
                  const RealSymmetryMeasure& measure);

} // namespace bench
} // namespace pcl_symmetry
