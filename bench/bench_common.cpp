#include "bench_common.h"

#include <pcl_symmetry/features/ring_curvature_histogram.h>
#include <pcl_symmetry/features/slippage_keypoint.h>
#include <pcl_symmetry/generation/generate_scene.h>
#include <pcl_symmetry/io/scan_io.h>

#include <Eigen/Eigenvalues>
#include <pcl/common/centroid.h>
#include <pcl/common/common.h>
#include <pcl/features/fpfh_omp.h>
#include <pcl/features/normal_3d_omp.h>
#include <pcl/features/shot_omp.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/keypoints/harris_3d.h>
#include <pcl/keypoints/iss_3d.h>
#include <pcl/search/kdtree.h>

#include <malloc.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <numeric>
#include <sstream>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace pcl_symmetry {
namespace bench {

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN ();

Cloud::Ptr
finitePoints (const pcl::PointCloud<pcl::PointXYZRGBNormal>& in)
{
  Cloud::Ptr out (new Cloud);
  out->reserve (in.size ());
  for (const auto& p : in)
    if (std::isfinite (p.x) && std::isfinite (p.y) && std::isfinite (p.z))
      out->push_back (pcl::PointXYZ (p.x, p.y, p.z));
  out->width = static_cast<std::uint32_t> (out->size ());
  out->height = 1;
  out->is_dense = true;
  return out;
}

/** Keypoint groups of equal (or, when scales are continuous, similar) scale, with the radius
  * each group is described with. */
std::vector<std::pair<double, std::vector<int>>>
radiusGroups (const Keypoints& keypoints, RadiusRule rule)
{
  std::vector<std::pair<double, std::vector<int>>> groups;
  if (keypoints.size () == 0)
    return groups;
  if (rule == RadiusRule::common_median) {
    std::vector<int> all (keypoints.size ());
    std::iota (all.begin (), all.end (), 0);
    groups.emplace_back (median (keypoints.scales), all);
    return groups;
  }
  std::map<float, std::vector<int>> exact;
  for (std::size_t i = 0; i < keypoints.size (); ++i)
    exact[keypoints.scales[i]].push_back (static_cast<int> (i));
  if (exact.size () <= 16) {
    for (auto& g : exact)
      groups.emplace_back (g.first, std::move (g.second));
    return groups;
  }
  // Continuous scales: quarter-octave bins, each described at its bin's median scale.
  std::map<int, std::vector<int>> bins;
  for (std::size_t i = 0; i < keypoints.size (); ++i)
    bins[static_cast<int> (std::lround (4.0 * std::log2 (keypoints.scales[i])))].push_back (
        static_cast<int> (i));
  for (auto& b : bins) {
    std::vector<float> s;
    for (int i : b.second)
      s.push_back (keypoints.scales[i]);
    groups.emplace_back (median (s), std::move (b.second));
  }
  return groups;
}

/** Run a PCL feature estimator per radius group and gather rows in keypoint order. */
template <typename Estimator, typename Signature, int Dimension, typename Copy>
DescriptorSet
describeGrouped (Estimator& estimator, const Cloud::ConstPtr& cloud,
                 const Normals::ConstPtr& normals, const Keypoints& keypoints, RadiusRule rule,
                 Copy copy)
{
  DescriptorSet set;
  set.dimension = Dimension;
  set.values.assign (keypoints.size () * Dimension, kNaN);
  const auto start = std::chrono::steady_clock::now ();
  typename pcl::search::KdTree<pcl::PointXYZ>::Ptr tree (new pcl::search::KdTree<pcl::PointXYZ>);
  tree->setInputCloud (cloud);
  estimator.setInputCloud (cloud);
  estimator.setSearchSurface (cloud);
  estimator.setInputNormals (normals);
  estimator.setSearchMethod (tree);
  for (const auto& group : radiusGroups (keypoints, rule)) {
    pcl::IndicesPtr indices (new pcl::Indices);
    for (int i : group.second)
      indices->push_back (keypoints.indices[i]);
    estimator.setIndices (indices);
    estimator.setRadiusSearch (group.first);
    pcl::PointCloud<Signature> out;
    estimator.compute (out);
    if (out.size () != group.second.size ())
      continue;  // failure logged by PCL; the rows stay NaN
    for (std::size_t j = 0; j < out.size (); ++j)
      copy (out[j], set.values.data () + group.second[j] * Dimension);
  }
  set.milliseconds = millisecondsSince (start);
  return set;
}

Keypoints
keypointsFromIndices (const Cloud& cloud, std::vector<int> indices, float scale)
{
  std::sort (indices.begin (), indices.end ());
  Keypoints k;
  k.indices = std::move (indices);
  for (int i : k.indices) {
    k.positions.push_back (cloud[i].getVector3fMap ());
    k.scales.push_back (scale);
  }
  return k;
}

} // namespace

// ---------------------------------------------------------------------------------- clouds

Cloud::Ptr
generatedFacade (std::size_t num_points, std::uint32_t seed)
{
  GenerateOptions options;
  options.seed = seed;
  options.num_points = num_points;
  const GeneratedScene scene = generateScene ("facade", options);
  Cloud::Ptr out (new Cloud (toXYZ (*scene.cloud)));
  return out;
}

Cloud::Ptr
loadScan (const std::string& path)
{
  return finitePoints (*readScan (path).cloud);
}

pcl_symmetry::Scan
scanWithoutNormals (const Cloud& xyz, const std::string& name)
{
  pcl_symmetry::Scan scan;
  scan.path = name;
  scan.cloud->reserve (xyz.size ());
  const float nan = std::numeric_limits<float>::quiet_NaN ();
  for (const pcl::PointXYZ& p : xyz) {
    pcl::PointXYZRGBNormal q;
    q.x = p.x;
    q.y = p.y;
    q.z = p.z;
    q.normal_x = q.normal_y = q.normal_z = nan;
    q.curvature = nan;
    q.r = q.g = q.b = 0;
    q.a = 255;
    scan.cloud->push_back (q);
  }
  scan.cloud->is_dense = true;
  scan.has_normals = false;
  return scan;
}

std::vector<ScanFile>
realScanFiles ()
{
  return {{"nuist_building_1", "facades/building_1_facade_1_labelled.xyz", true},
          {"nuist_building_2", "facades/building_2_facade_1_labelled.xyz", true},
          {"cgal_building", "facades/cgal_building.ply", true},
          {"asian_dragon", "objects/stanford_asian_dragon_50k.ply", false}};
}

double
medianSpacing (const Cloud& cloud, std::size_t samples, std::uint32_t seed)
{
  if (cloud.size () < 2)
    return 0.0;
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud (cloud.makeShared ());
  std::vector<int> order (cloud.size ());
  std::iota (order.begin (), order.end (), 0);
  if (samples < cloud.size ()) {
    std::mt19937 rng (seed);
    std::shuffle (order.begin (), order.end (), rng);
    order.resize (samples);
  }
  std::vector<float> d;
  pcl::Indices nn (2);
  std::vector<float> d2 (2);
  for (int i : order)
    if (tree.nearestKSearch (cloud[i], 2, nn, d2) == 2)
      d.push_back (std::sqrt (d2[1]));
  return median (d);
}

double
boundingBoxDiagonal (const Cloud& cloud)
{
  pcl::PointXYZ lo, hi;
  pcl::getMinMax3D (cloud, lo, hi);
  return (hi.getVector3fMap () - lo.getVector3fMap ()).norm ();
}

// ------------------------------------------------------------------------- normals, motion

Eigen::Vector3f
viewpointOf (const Cloud& cloud)
{
  Eigen::Matrix3f covariance = Eigen::Matrix3f::Zero ();
  Eigen::Vector4f centroid = Eigen::Vector4f::Zero ();
  pcl::computeMeanAndCovarianceMatrix (cloud, covariance, centroid);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> solver (covariance);
  Eigen::Vector3f axis = solver.eigenvectors ().col (0);  // least variance
  for (int d = 2; d >= 0; --d)
    if (std::abs (axis[d]) > 1e-3f) {
      if (axis[d] < 0.0f)
        axis = -axis;
      break;
    }
  return centroid.head<3> () +
         axis * static_cast<float> (2.0 * boundingBoxDiagonal (cloud));
}

Normals::Ptr
estimateNormals (const Cloud::ConstPtr& cloud, int k, int threads,
                 const Eigen::Vector3f& viewpoint)
{
  pcl::NormalEstimationOMP<pcl::PointXYZ, pcl::Normal> ne (static_cast<unsigned> (threads));
  ne.setInputCloud (cloud);
  ne.setKSearch (k);
  ne.setViewPoint (viewpoint.x (), viewpoint.y (), viewpoint.z ());
  Normals::Ptr normals (new Normals);
  ne.compute (*normals);
  return normals;
}

Eigen::Isometry3f
randomRigidMotion (std::mt19937& rng, double max_translation)
{
  std::normal_distribution<float> gauss (0.0f, 1.0f);
  Eigen::Quaternionf q (gauss (rng), gauss (rng), gauss (rng), gauss (rng));
  q.normalize ();
  std::uniform_real_distribution<float> uniform (static_cast<float> (-max_translation),
                                                 static_cast<float> (max_translation));
  Eigen::Isometry3f motion = Eigen::Isometry3f::Identity ();
  motion.linear () = q.toRotationMatrix ();
  const float tx = uniform (rng), ty = uniform (rng), tz = uniform (rng);
  motion.translation () = Eigen::Vector3f (tx, ty, tz);
  return motion;
}

Cloud::Ptr
perturb (const Cloud& a, const Eigen::Isometry3f& motion, const PerturbOptions& options)
{
  std::mt19937 rng (options.seed);
  Cloud::Ptr resampled (new Cloud);
  if (options.resampling == Resampling::random_subset) {
    std::bernoulli_distribution keep (options.keep_fraction);
    for (const auto& p : a)
      if (keep (rng))
        resampled->push_back (p);
  }
  else {
    std::uniform_real_distribution<float> offset (0.0f, static_cast<float> (options.voxel_leaf));
    const Eigen::Vector3f shift (offset (rng), offset (rng), offset (rng));
    Cloud::Ptr shifted (new Cloud (a));
    for (auto& p : *shifted)
      p.getVector3fMap () += shift;
    pcl::VoxelGrid<pcl::PointXYZ> grid;
    const float leaf = static_cast<float> (options.voxel_leaf);
    grid.setLeafSize (leaf, leaf, leaf);
    grid.setInputCloud (shifted);
    grid.filter (*resampled);
    for (auto& p : *resampled)
      p.getVector3fMap () -= shift;
  }
  std::normal_distribution<float> noise (0.0f, static_cast<float> (options.noise_sigma));
  for (auto& p : *resampled) {
    const Eigen::Vector3f n (noise (rng), noise (rng), noise (rng));
    p.getVector3fMap () = motion * (p.getVector3fMap () + n);
  }
  resampled->width = static_cast<std::uint32_t> (resampled->size ());
  resampled->height = 1;
  resampled->is_dense = true;
  return resampled;
}

// ------------------------------------------------------------------------------ detectors

Keypoints
detectIss (const Cloud::ConstPtr& cloud, const IssParameters& parameters, int threads)
{
  const auto start = std::chrono::steady_clock::now ();
  pcl::ISSKeypoint3D<pcl::PointXYZ, pcl::PointXYZ, pcl::Normal> iss;
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree (new pcl::search::KdTree<pcl::PointXYZ>);
  iss.setSearchMethod (tree);
  iss.setInputCloud (cloud);
  iss.setSalientRadius (parameters.salient_radius);
  iss.setNonMaxRadius (parameters.non_max_radius);
  iss.setThreshold21 (parameters.gamma_21);
  iss.setThreshold32 (parameters.gamma_32);
  iss.setMinNeighbors (parameters.min_neighbors);
  iss.setNumberOfThreads (static_cast<unsigned> (threads));
  Cloud out;
  iss.compute (out);
  const double ms = millisecondsSince (start);
  Keypoints k = keypointsFromIndices (*cloud, iss.getKeypointsIndices ()->indices,
                                      static_cast<float> (parameters.salient_radius));
  k.milliseconds = ms;
  return k;
}

Keypoints
detectHarris (const Cloud::ConstPtr& cloud, const Normals::ConstPtr& normals,
              const HarrisParameters& parameters, int threads, std::vector<float>* responses)
{
  using Harris = pcl::HarrisKeypoint3D<pcl::PointXYZ, pcl::PointXYZI, pcl::Normal>;
  const auto start = std::chrono::steady_clock::now ();
  Harris harris (Harris::HARRIS, static_cast<float> (parameters.radius), parameters.threshold);
  harris.setInputCloud (cloud);
  harris.setNormals (normals);
  harris.setNonMaxSupression (true);
  harris.setRefine (false);
  harris.setNumberOfThreads (static_cast<unsigned> (threads));
  pcl::PointCloud<pcl::PointXYZI> out;
  harris.compute (out);
  const double ms = millisecondsSince (start);
  const std::vector<int> found = harris.getKeypointsIndices ()->indices;
  if (responses) {
    // out[j] is the keypoint found[j] (both pushed in the same critical section).
    responses->clear ();
    for (std::size_t j = 0; j < out.size () && j < found.size (); ++j)
      responses->push_back (out[j].intensity);
  }
  Keypoints k = keypointsFromIndices (*cloud, found, static_cast<float> (parameters.radius));
  k.milliseconds = ms;
  return k;
}

Keypoints
detectOurs (const Cloud::ConstPtr& cloud, const Normals::ConstPtr& normals,
            const OurParameters& parameters)
{
  const auto start = std::chrono::steady_clock::now ();
  SlippageKeypoint<pcl::PointXYZ, pcl::Normal> detector;
  detector.setInputCloud (cloud);
  detector.setNormals (normals);
  detector.setSmallestScale (parameters.smallest_scale);
  detector.setNumberOfScales (parameters.number_of_scales);
  detector.setNumberOfThreads (parameters.threads);
  if (parameters.min_measure >= 0.0f)
    detector.setMinMeasure (parameters.min_measure);
  pcl::PointCloud<PointKeypoint> out;
  detector.compute (out);
  Keypoints k;
  k.milliseconds = millisecondsSince (start);
  const auto indices = detector.getKeypointsIndices ();
  if (!indices || indices->indices.size () != out.size ())
    return k;
  k.indices.assign (indices->indices.begin (), indices->indices.end ());
  for (const auto& p : out) {
    k.positions.push_back (p.getVector3fMap ());
    k.scales.push_back (p.scale);
  }
  return k;
}

pcl::PointCloud<RingCurvatureSignature56>
describeOurs (const Cloud::ConstPtr& cloud, const Normals::ConstPtr& normals,
              const Keypoints& keypoints, unsigned threads, double* milliseconds)
{
  const auto start = std::chrono::steady_clock::now ();
  RingCurvatureHistogram<pcl::PointXYZ, pcl::Normal> describer;
  describer.setInputCloud (cloud);
  describer.setInputNormals (normals);
  pcl::IndicesPtr indices (new pcl::Indices (keypoints.indices.begin (), keypoints.indices.end ()));
  describer.setIndices (indices);
  describer.setScales (keypoints.scales);
  describer.setNumberOfThreads (threads);
  pcl::PointCloud<RingCurvatureSignature56> out;
  if (!keypoints.indices.empty ())
    describer.compute (out);
  if (milliseconds)
    *milliseconds = millisecondsSince (start);
  return out;
}

// ---------------------------------------------------------------------------- descriptors

bool
DescriptorSet::valid (std::size_t i) const
{
  const float* r = row (i);
  for (int d = 0; d < dimension; ++d)
    if (!std::isfinite (r[d]))
      return false;
  return true;
}

DescriptorSet
describeFpfh (const Cloud::ConstPtr& cloud, const Normals::ConstPtr& normals,
              const Keypoints& keypoints, RadiusRule rule, int threads)
{
  pcl::FPFHEstimationOMP<pcl::PointXYZ, pcl::Normal, pcl::FPFHSignature33> fpfh (
      static_cast<unsigned> (threads));
  return describeGrouped<decltype (fpfh), pcl::FPFHSignature33, 33> (
      fpfh, cloud, normals, keypoints, rule,
      [] (const pcl::FPFHSignature33& s, float* row) {
        std::copy (s.histogram, s.histogram + 33, row);
      });
}

DescriptorSet
describeShot (const Cloud::ConstPtr& cloud, const Normals::ConstPtr& normals,
              const Keypoints& keypoints, RadiusRule rule, int threads)
{
  pcl::SHOTEstimationOMP<pcl::PointXYZ, pcl::Normal, pcl::SHOT352> shot (
      static_cast<unsigned> (threads));
  return describeGrouped<decltype (shot), pcl::SHOT352, 352> (
      shot, cloud, normals, keypoints, rule, [] (const pcl::SHOT352& s, float* row) {
        std::copy (s.descriptor, s.descriptor + 352, row);
      });
}

DescriptorSet
toDescriptorSet (const pcl::PointCloud<RingCurvatureSignature56>& signatures, double ms)
{
  DescriptorSet set;
  set.dimension = RingCurvatureSignature56::descriptorSize ();
  for (const auto& s : signatures)
    set.values.insert (set.values.end (), s.histogram, s.histogram + set.dimension);
  set.milliseconds = ms;
  return set;
}

// -------------------------------------------------------------------------------- metrics

RepeatabilityResult
repeatability (const Keypoints& a, const Keypoints& b, const Eigen::Isometry3f& motion)
{
  RepeatabilityResult r;
  r.count_a = a.size ();
  r.count_b = b.size ();
  r.is_repeated.assign (a.size (), false);
  if (a.size () == 0) {
    r.share = std::numeric_limits<double>::quiet_NaN ();
    return r;
  }
  if (b.size () == 0)
    return r;
  Cloud::Ptr bp (new Cloud);
  for (const auto& p : b.positions)
    bp->push_back (pcl::PointXYZ (p.x (), p.y (), p.z ()));
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud (bp);
  pcl::Indices nn (1);
  std::vector<float> d2 (1);
  for (std::size_t i = 0; i < a.size (); ++i) {
    const Eigen::Vector3f q = motion * a.positions[i];
    const float tolerance = 0.5f * a.scales[i];
    if (tree.nearestKSearch (pcl::PointXYZ (q.x (), q.y (), q.z ()), 1, nn, d2) == 1 &&
        d2[0] <= tolerance * tolerance) {
      r.is_repeated[i] = true;
      ++r.repeated;
    }
  }
  r.share = static_cast<double> (r.repeated) / static_cast<double> (r.count_a);
  return r;
}

float
euclideanDistance (const float* a, const float* b, int dimension)
{
  float s = 0.0f;
  for (int d = 0; d < dimension; ++d) {
    const float e = a[d] - b[d];
    s += e * e;
  }
  return std::sqrt (s);
}

PrecisionResult
descriptorPrecision (const Keypoints& a, const DescriptorSet& da, const Keypoints& b,
                     const DescriptorSet& db, const Eigen::Isometry3f& motion,
                     const std::vector<bool>& is_repeated, DescriptorDistance distance)
{
  PrecisionResult r;
  std::vector<int> valid_b;
  for (std::size_t j = 0; j < db.size () && j < b.size (); ++j)
    if (db.valid (j))
      valid_b.push_back (static_cast<int> (j));
  std::vector<int> queries;
  for (std::size_t i = 0; i < da.size () && i < a.size (); ++i)
    if (i < is_repeated.size () && is_repeated[i] && da.valid (i))
      queries.push_back (static_cast<int> (i));
  if (valid_b.empty () || queries.empty ()) {
    r.precision = std::numeric_limits<double>::quiet_NaN ();
    return r;
  }
  std::vector<char> correct (queries.size (), 0);
#pragma omp parallel for schedule(dynamic, 16)
  for (int q = 0; q < static_cast<int> (queries.size ()); ++q) {
    const int i = queries[q];
    float best = std::numeric_limits<float>::infinity ();
    int best_j = -1;
    for (int j : valid_b) {
      const float d = distance (da.row (i), db.row (j), da.dimension);
      if (d < best) {
        best = d;
        best_j = j;
      }
    }
    const float tolerance = 0.5f * a.scales[i];
    correct[q] = best_j >= 0 && ((motion * a.positions[i]) - b.positions[best_j]).norm () <=
                                    tolerance;
  }
  r.matches = queries.size ();
  r.correct = static_cast<std::size_t> (std::count (correct.begin (), correct.end (), 1));
  r.precision = static_cast<double> (r.correct) / static_cast<double> (r.matches);
  return r;
}

// --------------------------------------------------------------------------- measurement

double
millisecondsSince (const std::chrono::steady_clock::time_point& start)
{
  return std::chrono::duration<double, std::milli> (std::chrono::steady_clock::now () - start)
      .count ();
}

std::size_t
currentRssBytes ()
{
  std::ifstream statm ("/proc/self/statm");
  std::size_t pages_total = 0, pages_resident = 0;
  if (!(statm >> pages_total >> pages_resident))
    return 0;
  return pages_resident * static_cast<std::size_t> (sysconf (_SC_PAGESIZE));
}

std::size_t
peakRssBytes ()
{
  std::ifstream status ("/proc/self/status");
  std::string line;
  while (std::getline (status, line))
    if (line.rfind ("VmHWM:", 0) == 0) {
      std::istringstream in (line.substr (6));
      std::size_t kb = 0;
      if (in >> kb)
        return kb * 1024;
    }
  rusage usage{};
  getrusage (RUSAGE_SELF, &usage);
  return static_cast<std::size_t> (usage.ru_maxrss) * 1024;
}

bool
resetPeakRss ()
{
  malloc_trim (0);  // return freed heap pages, so that "before" counts only live memory
  std::ofstream clear ("/proc/self/clear_refs");
  clear << "5";
  clear.flush ();
  return static_cast<bool> (clear);
}

void
setThreads (int threads)
{
#ifdef _OPENMP
  omp_set_num_threads (threads);
#else
  (void) threads;
#endif
}

double
median (std::vector<float> values)
{
  if (values.empty ())
    return 0.0;
  const auto mid = values.begin () + values.size () / 2;
  std::nth_element (values.begin (), mid, values.end ());
  return *mid;
}

std::vector<std::string>
splitCommas (const std::string& text)
{
  std::vector<std::string> parts;
  std::stringstream in (text);
  for (std::string part; std::getline (in, part, ',');)
    if (!part.empty ())
      parts.push_back (part);
  return parts;
}

int
parseOptions (int argc, char** argv, const char* program, const std::string& usage,
              const std::map<std::string, std::string*>& values)
{
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help") {
      std::printf ("%s", usage.c_str ());
      return 0;
    }
    const auto found = values.find (arg);
    if (found == values.end ()) {
      std::fprintf (stderr, "%s: unknown option %s (see --help)\n", program, arg.c_str ());
      return 2;
    }
    if (i + 1 >= argc) {
      std::fprintf (stderr, "%s: %s needs a value\n", program, arg.c_str ());
      return 2;
    }
    *found->second = argv[++i];
  }
  return -1;
}

} // namespace bench
} // namespace pcl_symmetry
