/** Tests of solveInstancePoseGraph (): from exact pairwise corrections the true transforms come
  * back (mirrored instances too); a direction one pair does not constrain is carried over from
  * the others; a direction no pair constrains stays put; unusable pairs are ignored. */

#include <pcl_symmetry/segmentation/instance_pose_graph.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <random>
#include <vector>

namespace {

using pcl_symmetry::motionTwist;
using pcl_symmetry::PairAlignment;
using pcl_symmetry::solveInstancePoseGraph;
using pcl_symmetry::Twist;
using pcl_symmetry::twistMotion;

using Matrix6d = Eigen::Matrix<double, 6, 6>;

/** A window-like layout: instance k sits in bay k % 3 of floor k / 3, facing -y; odd bays of the
  * first floor mirrored in x. */
Eigen::Affine3d
truePose (int k)
{
  Eigen::Affine3d pose = Eigen::Affine3d::Identity ();
  pose.translation () = Eigen::Vector3d (3.6 * (k % 3), 0.0, 3.0 * (k / 3));
  if (k == 1)
    pose.linear () = Eigen::Vector3d (-1.0, 1.0, 1.0).asDiagonal ();
  return pose;
}

/** The largest displacement between two urshape -> instance maps over a 2 m box of samples. */
double
maxDisplacement (const Eigen::Affine3d& a, const Eigen::Affine3d& b)
{
  double worst = 0.0;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d p ((i & 1) ? 1.0 : -1.0, (i & 2) ? 0.3 : -0.3, (i & 4) ? 1.0 : -1.0);
    worst = std::max (worst, (a * p - b * p).norm ());
  }
  return worst;
}

/** The pair (from -> to) an exact ICP would report for the current poses: the correction that
  * takes the current map onto the true one, about the mapped source centre. */
PairAlignment
exactPair (const std::vector<Eigen::Affine3d>& current, const std::vector<Eigen::Vector3d>& centres,
           int from, int to, const Matrix6d& information)
{
  PairAlignment pair;
  pair.from = from;
  pair.to = to;
  pair.map = current[to] * current[from].inverse ();
  const Eigen::Affine3d truth = truePose (to) * truePose (from).inverse ();
  pair.centre = pair.map * centres[from];
  pair.correction = motionTwist (truth * pair.map.inverse (), pair.centre);
  pair.information = information;
  return pair;
}

/** Current poses: the true ones, each but the first moved by a small known motion. */
std::vector<Eigen::Affine3d>
perturbedPoses (int n, std::vector<Eigen::Vector3d>& centres)
{
  std::mt19937 rng (7);
  std::uniform_real_distribution<double> angle (-2e-3, 2e-3);
  std::uniform_real_distribution<double> shift (-0.02, 0.02);
  std::vector<Eigen::Affine3d> current;
  centres.clear ();
  for (int k = 0; k < n; ++k) {
    const Eigen::Affine3d truth = truePose (k);
    centres.push_back (truth.translation ());
    Twist error = Twist::Zero ();
    if (k > 0)
      error << angle (rng), angle (rng), angle (rng), shift (rng), shift (rng), shift (rng);
    current.push_back (twistMotion (error, centres.back ()) * truth);
  }
  return current;
}

} // namespace

TEST (TwistMotion, RoundTripsAboutAnyCentre)
{
  Twist twist;
  twist << 0.01, -0.02, 0.03, 0.1, -0.2, 0.05;
  const Eigen::Vector3d centre (2.0, -1.0, 4.0);
  const Eigen::Affine3d motion = twistMotion (twist, centre);
  EXPECT_NEAR ((motion.linear () * motion.linear ().transpose () - Eigen::Matrix3d::Identity ()).norm (), 0.0, 1e-12);
  // The centre moves by v exactly.
  EXPECT_NEAR ((motion * centre - centre - twist.tail<3> ()).norm (), 0.0, 1e-12);
  EXPECT_NEAR ((motionTwist (motion, centre) - twist).norm (), 0.0, 1e-12);
  EXPECT_TRUE (motionTwist (Eigen::Affine3d::Identity (), centre).isZero (0.0));
}

TEST (InstancePoseGraph, ExactPairsGiveBackTheTruePoses)
{
  std::vector<Eigen::Vector3d> centres;
  const std::vector<Eigen::Affine3d> current = perturbedPoses (6, centres);
  std::vector<PairAlignment> pairs;
  for (int a = 0; a < 6; ++a)
    for (int b = a + 1; b < 6; ++b)
      pairs.push_back (exactPair (current, centres, a, b, Matrix6d::Identity ()));
  const std::vector<Twist> deltas = solveInstancePoseGraph (centres, 0, pairs, 0.0);
  ASSERT_EQ (deltas.size (), 6u);
  EXPECT_TRUE (deltas[0].isZero (0.0));
  for (int k = 1; k < 6; ++k) {
    const double before = maxDisplacement (current[k], truePose (k));
    const double after = maxDisplacement (twistMotion (deltas[k], centres[k]) * current[k], truePose (k));
    EXPECT_GT (before, 1e-3) << "instance " << k;
    // Linearised: what is left is second order in the perturbation.
    EXPECT_LT (after, 1e-4) << "instance " << k << " (the mirrored one is 1)";
  }
}

TEST (InstancePoseGraph, ASlideOnePairCannotSeeComesFromTheOthers)
{
  std::vector<Eigen::Vector3d> centres;
  const std::vector<Eigen::Affine3d> current = perturbedPoses (3, centres);
  // The pair 0 -> 2 knows nothing about the slide along x (a far window showing the other
  // jamb) and reports none; 0 -> 1 and 1 -> 2 see everything.
  Matrix6d blind = Matrix6d::Identity ();
  blind (3, 3) = 0.0;
  PairAlignment far = exactPair (current, centres, 0, 2, blind);
  far.correction (3) = 0.0;
  const std::vector<PairAlignment> pairs = {exactPair (current, centres, 0, 1, Matrix6d::Identity ()),
                                            exactPair (current, centres, 1, 2, Matrix6d::Identity ()), far};
  const std::vector<Twist> deltas = solveInstancePoseGraph (centres, 0, pairs, 0.0);
  EXPECT_LT (maxDisplacement (twistMotion (deltas[2], centres[2]) * current[2], truePose (2)), 1e-4);

  // With the far pair alone, the slide stays where it was and the rest is corrected.
  const std::vector<Twist> alone = solveInstancePoseGraph (centres, 0, {far}, 1e-3);
  const Twist wanted = motionTwist (truePose (2) * current[2].inverse (), centres[2]);
  EXPECT_NEAR (alone[2] (3), 0.0, 1e-9);
  for (const int d : {0, 1, 2, 4, 5})
    EXPECT_NEAR (alone[2] (d), wanted (d), 1e-3 * std::abs (wanted (d)) + 1e-5) << "component " << d;
}

TEST (InstancePoseGraph, UnusablePairsAreIgnored)
{
  std::vector<Eigen::Vector3d> centres;
  const std::vector<Eigen::Affine3d> current = perturbedPoses (3, centres);
  PairAlignment out_of_range = exactPair (current, centres, 0, 1, Matrix6d::Identity ());
  out_of_range.to = 7;
  PairAlignment not_finite = exactPair (current, centres, 0, 2, Matrix6d::Identity ());
  not_finite.information (0, 0) = std::nan ("");
  PairAlignment self = exactPair (current, centres, 1, 1, Matrix6d::Identity ());
  const std::vector<Twist> deltas = solveInstancePoseGraph (centres, 0, {out_of_range, not_finite, self});
  ASSERT_EQ (deltas.size (), 3u);
  for (const Twist& delta : deltas)
    EXPECT_TRUE (delta.isZero (0.0));
  EXPECT_TRUE (solveInstancePoseGraph ({}, 0, {}).empty ());
}
