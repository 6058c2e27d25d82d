#pragma once

/** \file bench_common.h  What the feature-stage benchmarks share: the clouds (generated facades,
  * real scans), the perturbation of the repeatability protocol, normal estimation, our feature
  * stage and PCL's baselines behind one call each, the metrics and peak-memory probes.
  * Definitions of every metric: bench/README.md. */

#include <pcl_symmetry/io/scan.h>
#include <pcl_symmetry/point_types.h>

#include <Eigen/Geometry>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace pcl_symmetry {
namespace bench {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using Normals = pcl::PointCloud<pcl::Normal>;

// ---------------------------------------------------------------------------------- clouds

/** A benchmark input: a name for the tables and the points (finite, local frame, metres). */
struct NamedCloud
{
  std::string name;
  std::string source;
  Cloud::Ptr cloud;
};

/** The generated facade of #2 (generateScene ("facade")) with \a num_points points, as x y z
  * only (its true normals are not used: every method gets estimated normals). */
Cloud::Ptr
generatedFacade (std::size_t num_points, std::uint32_t seed = 1);

/** Read a scan with readScan() and keep its finite points as x y z. */
Cloud::Ptr
loadScan (const std::string& path);

/** A Scan of \a xyz as a user's scan would be: x y z only, no normals (has_normals false,
  * normals NaN), so the detector estimates them. */
pcl_symmetry::Scan
scanWithoutNormals (const Cloud& xyz, const std::string& name);

/** A real scan of the benchmark. */
struct ScanFile
{
  std::string name;
  /** Relative to the data directory. */
  std::string path;
  /** Coordinates in metres (the facades); false: model units (the dragon). */
  bool metres;
};

/** The real scans of the benchmark: NUIST facades, the CGAL building, the dragon. */
std::vector<ScanFile>
realScanFiles ();

/** The non-empty parts of a comma-separated command-line list ("a,b,,c" -> a, b, c). */
std::vector<std::string>
splitCommas (const std::string& text);

/** \brief Parse "--name value" pairs into \a values (name -> where its text goes).
  * \return -1 to go on; else the exit code: 0 after printing \a usage for --help, 2 after a
  *         one-line error on stderr (prefixed by \a program) for an unknown option or a
  *         missing value. */
int
parseOptions (int argc, char** argv, const char* program, const std::string& usage,
              const std::map<std::string, std::string*>& values);

/** \return the median distance (metres) from a point to its nearest neighbour, over
  * \a samples points drawn with \a seed (all points when the cloud is smaller). */
double
medianSpacing (const Cloud& cloud, std::size_t samples = 20000, std::uint32_t seed = 7);

/** Bounding box diagonal (metres). */
double
boundingBoxDiagonal (const Cloud& cloud);

// ------------------------------------------------------------------------- normals, motion

/** The normal viewpoint of a cloud, the orientation rule of the protocol: the centroid moved
  * by 2 bounding-box diagonals along the axis of least variance (PCA), on the side of +z
  * (+y, +x when that axis is horizontal). The same physical viewpoint, mapped by the motion,
  * orients the perturbed copy. */
Eigen::Vector3f
viewpointOf (const Cloud& cloud);

/** pcl::NormalEstimationOMP with k = \a k neighbours, \a threads threads, normals flipped
  * toward \a viewpoint. */
Normals::Ptr
estimateNormals (const Cloud::ConstPtr& cloud, int k, int threads,
                 const Eigen::Vector3f& viewpoint);

/** A random rigid motion: rotation uniform on SO(3) (from a uniform unit quaternion),
  * translation uniform in [-\a max_translation, \a max_translation]^3 (metres). */
Eigen::Isometry3f
randomRigidMotion (std::mt19937& rng, double max_translation);

/** How the perturbed copy is resampled. */
enum class Resampling
{
  /** Keep each point with probability keep_fraction (seeded). */
  random_subset,
  /** pcl::VoxelGrid (centroid per voxel) with leaf = voxel_leaf on a grid shifted by a random
    * offset in [0, leaf)^3. */
  voxel
};

struct PerturbOptions
{
  Resampling resampling = Resampling::random_subset;
  double keep_fraction = 0.8;
  /** Voxel leaf (metres), Resampling::voxel only. */
  double voxel_leaf = 0.0;
  /** Standard deviation of the isotropic Gaussian noise, per coordinate (metres). */
  double noise_sigma = 0.001;
  std::uint32_t seed = 42;
};

/** The perturbed copy B of A: resample A, add noise, then move it by \a motion. */
Cloud::Ptr
perturb (const Cloud& a, const Eigen::Isometry3f& motion, const PerturbOptions& options);

// ------------------------------------------------------------------------------ detectors

/** Keypoints of one detector on one cloud: indices into the cloud, positions, and the scale
  * each keypoint is judged with (metres: ours its own scale, ISS / Harris their support
  * radius). */
struct Keypoints
{
  std::vector<int> indices;
  std::vector<Eigen::Vector3f> positions;
  std::vector<float> scales;
  double milliseconds = 0.0;

  std::size_t
  size () const
  {
    return indices.size ();
  }
};

struct IssParameters
{
  double salient_radius = 0.0;
  double non_max_radius = 0.0;
  double gamma_21 = 0.975;
  double gamma_32 = 0.975;
  int min_neighbors = 5;
};

/** pcl::ISSKeypoint3D (no border estimation), scale = salient radius. */
Keypoints
detectIss (const Cloud::ConstPtr& cloud, const IssParameters& parameters, int threads);

struct HarrisParameters
{
  /** Support radius, also the non-maximum suppression radius (PCL uses one radius). */
  double radius = 0.0;
  float threshold = 0.0f;
};

/** pcl::HarrisKeypoint3D (method HARRIS, non-maximum suppression, no refinement so the
  * keypoints are input points), scale = radius, keypoints sorted by index. \a responses gets
  * the response of every keypoint when not null. */
Keypoints
detectHarris (const Cloud::ConstPtr& cloud, const Normals::ConstPtr& normals,
              const HarrisParameters& parameters, int threads,
              std::vector<float>* responses = nullptr);

struct OurParameters
{
  /** eps1 (metres); 0 = derived by SlippageKeypoint from the spacing. */
  double smallest_scale = 0.0;
  int number_of_scales = 4;
  /** Negative: keep SlippageKeypoint's default. */
  float min_measure = -1.0f;
  /** OpenMP threads (0 = OpenMP's default, i.e. setThreads()). */
  unsigned threads = 0;
};

/** SlippageKeypoint on (cloud, normals). */
Keypoints
detectOurs (const Cloud::ConstPtr& cloud, const Normals::ConstPtr& normals,
            const OurParameters& parameters);

/** RingCurvatureHistogram at \a keypoints, each with its own scale, with \a threads OpenMP
  * threads (0 = OpenMP's default). */
pcl::PointCloud<RingCurvatureSignature56>
describeOurs (const Cloud::ConstPtr& cloud, const Normals::ConstPtr& normals,
              const Keypoints& keypoints, unsigned threads, double* milliseconds = nullptr);

// ---------------------------------------------------------------------------- descriptors

/** Descriptors as rows of floats, NaN rows where the method failed. */
struct DescriptorSet
{
  int dimension = 0;
  std::vector<float> values;  // size () * dimension
  double milliseconds = 0.0;

  std::size_t
  size () const
  {
    return dimension > 0 ? values.size () / dimension : 0;
  }
  const float*
  row (std::size_t i) const
  {
    return values.data () + i * dimension;
  }
  bool
  valid (std::size_t i) const;
};

/** How FPFH / SHOT choose their radius at a keypoint. */
enum class RadiusRule
{
  /** The keypoint's own scale (keypoints grouped by scale, one PCL call per group). */
  keypoint_scale,
  /** One radius for all keypoints: the median keypoint scale. */
  common_median
};

/** pcl::FPFHEstimationOMP at \a keypoints on the full cloud as search surface. */
DescriptorSet
describeFpfh (const Cloud::ConstPtr& cloud, const Normals::ConstPtr& normals,
              const Keypoints& keypoints, RadiusRule rule, int threads);

/** pcl::SHOTEstimationOMP (LRF radius = descriptor radius), as describeFpfh. */
DescriptorSet
describeShot (const Cloud::ConstPtr& cloud, const Normals::ConstPtr& normals,
              const Keypoints& keypoints, RadiusRule rule, int threads);

/** Our signatures as a DescriptorSet (56 floats a row). */
DescriptorSet
toDescriptorSet (const pcl::PointCloud<RingCurvatureSignature56>& signatures, double ms);

// -------------------------------------------------------------------------------- metrics

struct RepeatabilityResult
{
  std::size_t count_a = 0;
  std::size_t count_b = 0;
  std::size_t repeated = 0;
  /** repeated / count_a (NaN when A has no keypoint). */
  double share = 0.0;
  /** Per keypoint of A: repeated or not. */
  std::vector<bool> is_repeated;
};

/** A keypoint a of A is repeated when some keypoint of B lies within scale(a) / 2 of
  * motion * a. */
RepeatabilityResult
repeatability (const Keypoints& a, const Keypoints& b, const Eigen::Isometry3f& motion);

struct PrecisionResult
{
  /** Repeated keypoints of A with a valid descriptor, each matched to its nearest valid B
    * descriptor. */
  std::size_t matches = 0;
  std::size_t correct = 0;
  /** correct / matches (NaN without matches). */
  double precision = 0.0;
};

/** The distance between two descriptor rows of \a dimension floats. */
using DescriptorDistance = float (*) (const float*, const float*, int);

/** Euclidean distance (what a kd-tree over the descriptors ranks by). */
float
euclideanDistance (const float* a, const float* b, int dimension);

/** Match every repeated keypoint of A (with a valid descriptor) to the B keypoint of nearest
  * descriptor (exhaustive search, exact); correct when that B keypoint lies within
  * scale(a) / 2 of motion * a. */
PrecisionResult
descriptorPrecision (const Keypoints& a, const DescriptorSet& da, const Keypoints& b,
                     const DescriptorSet& db, const Eigen::Isometry3f& motion,
                     const std::vector<bool>& is_repeated, DescriptorDistance distance);

// --------------------------------------------------------------------------- measurement

/** Milliseconds since \a start. */
double
millisecondsSince (const std::chrono::steady_clock::time_point& start);

/** Current resident set size (bytes), from /proc/self/statm. */
std::size_t
currentRssBytes ();

/** Peak resident set size (bytes) since the process start or the last resetPeakRss():
  * VmHWM from /proc/self/status (getrusage's ru_maxrss when that is unavailable). */
std::size_t
peakRssBytes ();

/** Release freed heap pages (malloc_trim) and reset the peak RSS to the current RSS (Linux:
  * "5" to /proc/self/clear_refs).
  * \return false when the kernel refused (then peakRssBytes() is the process peak). */
bool
resetPeakRss ();

/** Set the OpenMP thread count for code that does not take one (our classes). */
void
setThreads (int threads);

/** The median of \a values (0 when empty). */
double
median (std::vector<float> values);

} // namespace bench
} // namespace pcl_symmetry
