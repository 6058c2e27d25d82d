#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/generation/composite_solid.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pcl_symmetry {

namespace {
constexpr double kPi = 3.14159265358979323846;
} // namespace

void
CompositeSolid::addBox (const Eigen::Vector3d& min, const Eigen::Vector3d& max)
{
  if (!(min.array () < max.array ()).all ())
    throw ParameterError ("CompositeSolid::addBox: min must be below max in every coordinate");
  primitives_.push_back ({false, min, max});
}

void
CompositeSolid::addCylinder (const Eigen::Vector3d& base_centre, double radius, double height)
{
  if (!(radius > 0.0) || !(height > 0.0))
    throw ParameterError ("CompositeSolid::addCylinder: radius and height must be > 0");
  primitives_.push_back ({true, base_centre, Eigen::Vector3d (radius, 0.0, height)});
}

void
CompositeSolid::translate (const Eigen::Vector3d& offset)
{
  for (Primitive& primitive : primitives_) {
    primitive.a += offset;
    if (!primitive.cylinder)
      primitive.b += offset;
  }
}

double
CompositeSolid::area (const Primitive& primitive) const
{
  if (primitive.cylinder) {
    const double r = primitive.b.x ();
    return 2.0 * kPi * r * primitive.b.z () + 2.0 * kPi * r * r;
  }
  const Eigen::Vector3d s = primitive.b - primitive.a;
  return 2.0 * (s.x () * s.y () + s.y () * s.z () + s.z () * s.x ());
}

double
CompositeSolid::primitiveArea () const
{
  double sum = 0.0;
  for (const Primitive& primitive : primitives_)
    sum += area (primitive);
  return sum;
}

Eigen::AlignedBox3d
CompositeSolid::bounds () const
{
  Eigen::AlignedBox3d box;
  for (const Primitive& primitive : primitives_) {
    if (primitive.cylinder) {
      const double r = primitive.b.x ();
      box.extend (primitive.a - Eigen::Vector3d (r, r, 0.0));
      box.extend (primitive.a + Eigen::Vector3d (r, r, primitive.b.z ()));
    }
    else {
      box.extend (primitive.a);
      box.extend (primitive.b);
    }
  }
  return box;
}

bool
CompositeSolid::contains (const Eigen::Vector3d& point, int except, double margin) const
{
  for (std::size_t i = 0; i < primitives_.size (); ++i) {
    if (static_cast<int> (i) == except)
      continue;
    const Primitive& primitive = primitives_[i];
    if (primitive.cylinder) {
      const Eigen::Vector3d d = point - primitive.a;
      const double r = primitive.b.x () - margin;
      if (r > 0.0 && d.x () * d.x () + d.y () * d.y () < r * r && d.z () > margin &&
          d.z () < primitive.b.z () - margin)
        return true;
    }
    else if ((point.array () > primitive.a.array () + margin).all () &&
             (point.array () < primitive.b.array () - margin).all ())
      return true;
  }
  return false;
}

bool
CompositeSolid::insideClosed (const Primitive& primitive, const Eigen::Vector3d& point,
                              double margin) const
{
  if (primitive.cylinder) {
    const Eigen::Vector3d d = point - primitive.a;
    const double r = primitive.b.x () + margin;
    return d.x () * d.x () + d.y () * d.y () <= r * r && d.z () >= -margin &&
           d.z () <= primitive.b.z () + margin;
  }
  return (point.array () >= primitive.a.array () - margin).all () &&
         (point.array () <= primitive.b.array () + margin).all ();
}

bool
CompositeSolid::onOuterSurface (const Eigen::Vector3d& point, const Eigen::Vector3d& normal,
                                int index) const
{
  constexpr double kEps = 1e-7;
  if (contains (point, index, kEps))
    return false;
  for (std::size_t j = 0; j < primitives_.size (); ++j) {
    if (static_cast<int> (j) == index || !insideClosed (primitives_[j], point, kEps))
      continue;
    // On the boundary of primitive j too: either a face of j lies against this one from
    // outside (an interior face of the union: drop it), or both faces lie in the same plane
    // facing the same way (keep it for the lower index only, so that it is not sampled twice).
    if (insideClosed (primitives_[j], point + 10.0 * kEps * normal, kEps))
      return false;
    if (static_cast<int> (j) < index)
      return false;
  }
  return true;
}

void
CompositeSolid::samplePrimitive (const Primitive& primitive, std::mt19937& rng,
                                 Eigen::Vector3d& point, Eigen::Vector3d& normal) const
{
  std::uniform_real_distribution<double> unit (0.0, 1.0);
  if (primitive.cylinder) {
    const double r = primitive.b.x ();
    const double h = primitive.b.z ();
    const double side = 2.0 * kPi * r * h;
    const double cap = kPi * r * r;
    const double pick = unit (rng) * (side + 2.0 * cap);
    if (pick < side) {
      const double phi = 2.0 * kPi * unit (rng);
      const double z = h * unit (rng);
      normal = Eigen::Vector3d (std::cos (phi), std::sin (phi), 0.0);
      point = primitive.a + Eigen::Vector3d (r * normal.x (), r * normal.y (), z);
    }
    else {
      const bool top = pick >= side + cap;
      const double rho = r * std::sqrt (unit (rng));
      const double phi = 2.0 * kPi * unit (rng);
      normal = Eigen::Vector3d (0.0, 0.0, top ? 1.0 : -1.0);
      point = primitive.a +
              Eigen::Vector3d (rho * std::cos (phi), rho * std::sin (phi), top ? h : 0.0);
    }
    return;
  }
  const Eigen::Vector3d s = primitive.b - primitive.a;
  const double areas[3] = {s.y () * s.z (), s.z () * s.x (), s.x () * s.y ()}; // faces normal x, y, z
  double pick = unit (rng) * 2.0 * (areas[0] + areas[1] + areas[2]);
  int axis = 0;
  bool high = false;
  for (int k = 0; k < 3; ++k) {
    axis = k;
    if (pick < areas[k]) {
      high = false;
      break;
    }
    pick -= areas[k];
    if (pick < areas[k]) {
      high = true;
      break;
    }
    pick -= areas[k];
  }
  const double u = unit (rng);
  const double v = unit (rng);
  point = primitive.a;
  point[(axis + 1) % 3] += u * s[(axis + 1) % 3];
  point[(axis + 2) % 3] += v * s[(axis + 2) % 3];
  point[axis] = high ? primitive.b[axis] : primitive.a[axis];
  normal = Eigen::Vector3d::Zero ();
  normal[axis] = high ? 1.0 : -1.0;
}

void
CompositeSolid::sampleSurface (std::size_t n, std::mt19937& rng,
                               std::vector<Eigen::Vector3d>& points,
                               std::vector<Eigen::Vector3d>& normals) const
{
  points.resize (n);
  normals.resize (n);
  if (n == 0)
    return;
  if (primitives_.empty ())
    throw std::logic_error ("CompositeSolid::sampleSurface: " + name_ + " has no primitives");
  std::vector<double> cumulative;
  double sum = 0.0;
  for (const Primitive& primitive : primitives_)
    cumulative.push_back (sum += area (primitive));
  std::uniform_real_distribution<double> unit (0.0, sum);
  const std::size_t max_attempts = 1000 * n + 1000;
  std::size_t accepted = 0;
  for (std::size_t attempt = 0; accepted < n; ++attempt) {
    if (attempt >= max_attempts)
      throw std::logic_error ("CompositeSolid::sampleSurface: " + name_ +
                              " has (almost) no outer surface");
    const double pick = unit (rng);
    const std::size_t index = std::min (
        primitives_.size () - 1,
        static_cast<std::size_t> (std::upper_bound (cumulative.begin (), cumulative.end (), pick) -
                                  cumulative.begin ()));
    Eigen::Vector3d point, normal;
    samplePrimitive (primitives_[index], rng, point, normal);
    if (!onOuterSurface (point, normal, static_cast<int> (index)))
      continue;
    points[accepted] = point;
    normals[accepted] = normal;
    ++accepted;
  }
}

} // namespace pcl_symmetry
