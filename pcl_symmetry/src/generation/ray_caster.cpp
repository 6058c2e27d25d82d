#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/generation/ray_caster.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace pcl_symmetry {

namespace {

constexpr double kMinDistance = 1e-9;

/** Slab test of a ray against a box; \return the entry distance or +inf when missed. */
inline double
rayBoxEntry (const Eigen::AlignedBox3d& box, const Eigen::Vector3d& origin,
             const Eigen::Vector3d& inverse_direction, double t_max)
{
  double t0 = kMinDistance;
  double t1 = t_max;
  for (int k = 0; k < 3; ++k) {
    double near = (box.min ()[k] - origin[k]) * inverse_direction[k];
    double far = (box.max ()[k] - origin[k]) * inverse_direction[k];
    if (near > far)
      std::swap (near, far);
    // NaN (0 * inf on a flat box side) must not shrink the interval: compare so that NaN
    // leaves t0/t1 unchanged.
    if (near > t0)
      t0 = near;
    if (far < t1)
      t1 = far;
    if (t0 > t1)
      return std::numeric_limits<double>::infinity ();
  }
  return t0;
}

std::string
describe (const char* method, const char* what)
{
  std::ostringstream message;
  message << "RayCaster::" << method << ": " << what;
  return message.str ();
}

} // namespace

int
RayCaster::addRectangle (int axis, double coordinate, const Eigen::Vector2d& min,
                         const Eigen::Vector2d& max, int label)
{
  if (axis < 0 || axis > 2)
    throw ParameterError (describe ("addRectangle", "axis must be 0, 1 or 2"));
  if (!(min[0] < max[0]) || !(min[1] < max[1]))
    throw ParameterError (describe ("addRectangle", "min must be below max in both coordinates"));
  const int u = (axis + 1) % 3;
  const int v = (axis + 2) % 3;
  Surface surface{};
  surface.type = Type::Rectangle;
  surface.axis = axis;
  surface.a[axis] = coordinate;
  surface.b[axis] = coordinate;
  surface.a[u] = min[0];
  surface.b[u] = max[0];
  surface.a[v] = min[1];
  surface.b[v] = max[1];
  surface.radius = 0.0;
  surface.label = label;
  surfaces_.push_back (surface);
  built_ = false;
  return static_cast<int> (surfaces_.size ()) - 1;
}

int
RayCaster::addRectangle (int axis, const Eigen::Vector3d& corner_min,
                         const Eigen::Vector3d& corner_max, int label)
{
  if (axis < 0 || axis > 2)
    throw ParameterError (describe ("addRectangle", "axis must be 0, 1 or 2"));
  if (corner_min[axis] != corner_max[axis])
    throw ParameterError (describe ("addRectangle", "the corners must lie on one plane"));
  const int u = (axis + 1) % 3;
  const int v = (axis + 2) % 3;
  return addRectangle (axis, corner_min[axis], Eigen::Vector2d (corner_min[u], corner_min[v]),
                       Eigen::Vector2d (corner_max[u], corner_max[v]), label);
}

int
RayCaster::addBox (const Eigen::Vector3d& min, const Eigen::Vector3d& max, int label)
{
  if (!(min.array () < max.array ()).all ())
    throw ParameterError (describe ("addBox", "min must be below max in every coordinate"));
  Surface surface{};
  surface.type = Type::Box;
  surface.a = min;
  surface.b = max;
  surface.radius = 0.0;
  surface.axis = 0;
  surface.label = label;
  surfaces_.push_back (surface);
  built_ = false;
  return static_cast<int> (surfaces_.size ()) - 1;
}

int
RayCaster::addSphere (const Eigen::Vector3d& centre, double radius, int label)
{
  if (!(radius > 0.0))
    throw ParameterError (describe ("addSphere", "radius must be > 0"));
  Surface surface{};
  surface.type = Type::Sphere;
  surface.a = centre;
  surface.b = centre;
  surface.radius = radius;
  surface.axis = 2;
  surface.label = label;
  surfaces_.push_back (surface);
  built_ = false;
  return static_cast<int> (surfaces_.size ()) - 1;
}

int
RayCaster::addVerticalCylinder (const Eigen::Vector3d& base_centre, double radius, double height,
                                int label)
{
  if (!(radius > 0.0) || !(height > 0.0))
    throw ParameterError (describe ("addVerticalCylinder", "radius and height must be > 0"));
  Surface surface{};
  surface.type = Type::Cylinder;
  surface.a = base_centre;
  surface.b = Eigen::Vector3d (0.0, 0.0, height);
  surface.radius = radius;
  surface.axis = 2;
  surface.label = label;
  surfaces_.push_back (surface);
  built_ = false;
  return static_cast<int> (surfaces_.size ()) - 1;
}

Eigen::AlignedBox3d
RayCaster::surfaceBounds (const Surface& surface) const
{
  switch (surface.type) {
  case Type::Rectangle:
  case Type::Box:
    return Eigen::AlignedBox3d (surface.a, surface.b);
  case Type::Sphere:
    return Eigen::AlignedBox3d (surface.a - Eigen::Vector3d::Constant (surface.radius),
                                surface.a + Eigen::Vector3d::Constant (surface.radius));
  case Type::Cylinder:
    return Eigen::AlignedBox3d (
        surface.a - Eigen::Vector3d (surface.radius, surface.radius, 0.0),
        surface.a + Eigen::Vector3d (surface.radius, surface.radius, surface.b.z ()));
  }
  return Eigen::AlignedBox3d ();
}

Eigen::AlignedBox3d
RayCaster::bounds () const
{
  Eigen::AlignedBox3d all;
  for (const auto& surface : surfaces_)
    all.extend (surfaceBounds (surface));
  return all;
}

void
RayCaster::build ()
{
  nodes_.clear ();
  order_.resize (surfaces_.size ());
  std::vector<Eigen::Vector3d> centres (surfaces_.size ());
  for (std::size_t i = 0; i < surfaces_.size (); ++i) {
    order_[i] = static_cast<int> (i);
    centres[i] = surfaceBounds (surfaces_[i]).center ();
  }
  if (!surfaces_.empty ())
    buildNode (0, static_cast<int> (surfaces_.size ()), centres);
  built_ = true;
}

int
RayCaster::buildNode (int first, int count, const std::vector<Eigen::Vector3d>& centres)
{
  const int index = static_cast<int> (nodes_.size ());
  nodes_.emplace_back ();
  Eigen::AlignedBox3d box;
  Eigen::AlignedBox3d centre_box;
  for (int i = first; i < first + count; ++i) {
    box.extend (surfaceBounds (surfaces_[order_[i]]));
    centre_box.extend (centres[order_[i]]);
  }
  nodes_[index].box = box;
  constexpr int kLeafSize = 4;
  if (count <= kLeafSize) {
    nodes_[index].first = first;
    nodes_[index].count = count;
    return index;
  }
  int axis = 0;
  centre_box.sizes ().maxCoeff (&axis);
  const int half = count / 2;
  // Stable order for equal keys (index as tie-break) keeps the build deterministic.
  std::nth_element (order_.begin () + first, order_.begin () + first + half,
                    order_.begin () + first + count, [&] (int a, int b) {
                      if (centres[a][axis] != centres[b][axis])
                        return centres[a][axis] < centres[b][axis];
                      return a < b;
                    });
  const int left = buildNode (first, half, centres);
  const int right = buildNode (first + half, count - half, centres);
  nodes_[index].left = left;
  nodes_[index].right = right;
  return index;
}

bool
RayCaster::intersectSurface (const Surface& surface, const Eigen::Vector3d& origin,
                             const Eigen::Vector3d& direction, double t_max, double& t,
                             Eigen::Vector3d& normal) const
{
  switch (surface.type) {
  case Type::Rectangle: {
    const int axis = surface.axis;
    if (direction[axis] == 0.0)
      return false;
    const double distance = (surface.a[axis] - origin[axis]) / direction[axis];
    if (!(distance > kMinDistance) || !(distance < t_max))
      return false;
    const int u = (axis + 1) % 3;
    const int v = (axis + 2) % 3;
    const double pu = origin[u] + distance * direction[u];
    const double pv = origin[v] + distance * direction[v];
    if (pu < surface.a[u] || pu > surface.b[u] || pv < surface.a[v] || pv > surface.b[v])
      return false;
    t = distance;
    normal = Eigen::Vector3d::Zero ();
    normal[axis] = direction[axis] > 0.0 ? -1.0 : 1.0;
    return true;
  }
  case Type::Box: {
    double t0 = -std::numeric_limits<double>::infinity ();
    double t1 = std::numeric_limits<double>::infinity ();
    int entry_axis = -1;
    for (int k = 0; k < 3; ++k) {
      if (direction[k] == 0.0) {
        if (origin[k] < surface.a[k] || origin[k] > surface.b[k])
          return false;
        continue;
      }
      double near = (surface.a[k] - origin[k]) / direction[k];
      double far = (surface.b[k] - origin[k]) / direction[k];
      if (near > far)
        std::swap (near, far);
      if (near > t0) {
        t0 = near;
        entry_axis = k;
      }
      t1 = std::min (t1, far);
    }
    if (entry_axis < 0 || t0 > t1 || !(t0 > kMinDistance) || !(t0 < t_max))
      return false;
    t = t0;
    normal = Eigen::Vector3d::Zero ();
    normal[entry_axis] = direction[entry_axis] > 0.0 ? -1.0 : 1.0;
    return true;
  }
  case Type::Sphere: {
    const Eigen::Vector3d offset = origin - surface.a;
    const double b = offset.dot (direction);
    const double c = offset.squaredNorm () - surface.radius * surface.radius;
    const double discriminant = b * b - c;
    if (discriminant < 0.0)
      return false;
    const double root = std::sqrt (discriminant);
    double distance = -b - root;
    if (!(distance > kMinDistance))
      return false; // origin inside or sphere behind: solid spheres are seen from outside
    if (!(distance < t_max))
      return false;
    t = distance;
    normal = (origin + distance * direction - surface.a) / surface.radius;
    return true;
  }
  case Type::Cylinder: {
    bool found = false;
    double best = t_max;
    // Side: (o + t d - a) projected on xy has length r.
    const double ox = origin.x () - surface.a.x ();
    const double oy = origin.y () - surface.a.y ();
    const double qa = direction.x () * direction.x () + direction.y () * direction.y ();
    if (qa > 0.0) {
      const double qb = ox * direction.x () + oy * direction.y ();
      const double qc = ox * ox + oy * oy - surface.radius * surface.radius;
      const double discriminant = qb * qb - qa * qc;
      if (discriminant >= 0.0) {
        const double distance = (-qb - std::sqrt (discriminant)) / qa;
        if (distance > kMinDistance && distance < best) {
          const double z = origin.z () + distance * direction.z () - surface.a.z ();
          if (z >= 0.0 && z <= surface.b.z ()) {
            best = distance;
            normal = Eigen::Vector3d (ox + distance * direction.x (),
                                      oy + distance * direction.y (), 0.0) /
                     surface.radius;
            found = true;
          }
        }
      }
    }
    // Top cap.
    if (direction.z () != 0.0) {
      const double top = surface.a.z () + surface.b.z ();
      const double distance = (top - origin.z ()) / direction.z ();
      if (distance > kMinDistance && distance < best) {
        const double px = ox + distance * direction.x ();
        const double py = oy + distance * direction.y ();
        if (px * px + py * py <= surface.radius * surface.radius) {
          best = distance;
          normal = Eigen::Vector3d (0.0, 0.0, direction.z () > 0.0 ? -1.0 : 1.0);
          found = true;
        }
      }
    }
    if (found)
      t = best;
    return found;
  }
  }
  return false;
}

bool
RayCaster::intersect (const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, Hit& hit,
                      double max_distance) const
{
  if (!built_ || nodes_.empty ())
    return false;
  const Eigen::Vector3d inverse_direction = direction.cwiseInverse ();
  double best = max_distance;
  int best_surface = -1;
  Eigen::Vector3d best_normal = Eigen::Vector3d::UnitZ ();

  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (!(rayBoxEntry (node.box, origin, inverse_direction, best) <= best))
      continue;
    if (node.count > 0) {
      // Accept equal distances too, and let the surface added first win a tie, so that the
      // result does not depend on the traversal order.
      const double limit = std::nextafter (best, std::numeric_limits<double>::infinity ());
      for (int i = node.first; i < node.first + node.count; ++i) {
        const int index = order_[i];
        double t;
        Eigen::Vector3d normal;
        if (!intersectSurface (surfaces_[index], origin, direction, limit, t, normal))
          continue;
        if (t < best || (t == best && (best_surface < 0 || index < best_surface))) {
          best = t;
          best_surface = index;
          best_normal = normal;
        }
      }
      continue;
    }
    // Visit the nearer child first.
    const Node& left = nodes_[node.left];
    const Node& right = nodes_[node.right];
    const double t_left = rayBoxEntry (left.box, origin, inverse_direction, best);
    const double t_right = rayBoxEntry (right.box, origin, inverse_direction, best);
    if (t_left <= t_right) {
      if (t_right <= best)
        stack[top++] = node.right;
      if (t_left <= best)
        stack[top++] = node.left;
    }
    else {
      if (t_left <= best)
        stack[top++] = node.left;
      if (t_right <= best)
        stack[top++] = node.right;
    }
  }
  if (best_surface < 0)
    return false;
  hit.distance = best;
  hit.surface = best_surface;
  hit.label = surfaces_[best_surface].label;
  hit.normal = best_normal;
  return true;
}

double
RayCaster::closestOnSurface (const Surface& surface, const Eigen::Vector3d& query,
                             Eigen::Vector3d& point) const
{
  switch (surface.type) {
  case Type::Rectangle:
    // The corners agree on the normal axis, so clamping projects onto the plane as well.
    point = query.cwiseMax (surface.a).cwiseMin (surface.b);
    break;
  case Type::Box: {
    point = query.cwiseMax (surface.a).cwiseMin (surface.b);
    if (point != query)
      break; // outside: the clamped point is on the boundary
    // Inside: the nearest face (first axis, then the min side, on a tie).
    int face_axis = 0;
    double face_coordinate = surface.a[0];
    double best = std::numeric_limits<double>::infinity ();
    for (int k = 0; k < 3; ++k) {
      if (query[k] - surface.a[k] < best) {
        best = query[k] - surface.a[k];
        face_axis = k;
        face_coordinate = surface.a[k];
      }
      if (surface.b[k] - query[k] < best) {
        best = surface.b[k] - query[k];
        face_axis = k;
        face_coordinate = surface.b[k];
      }
    }
    point[face_axis] = face_coordinate;
    break;
  }
  case Type::Sphere: {
    const Eigen::Vector3d offset = query - surface.a;
    const double length = offset.norm ();
    const Eigen::Vector3d direction = length > 0.0 ? Eigen::Vector3d (offset / length)
                                                   : Eigen::Vector3d::UnitX ();
    point = surface.a + surface.radius * direction;
    break;
  }
  case Type::Cylinder: {
    // In the half-plane (rho, z) through the axis and the query, the surface is two
    // segments: the side rho = r, 0 <= z <= h and the top cap z = h, 0 <= rho <= r.
    const Eigen::Vector3d offset = query - surface.a;
    const double rho = std::hypot (offset.x (), offset.y ());
    const double height = surface.b.z ();
    const double side_z = std::clamp (offset.z (), 0.0, height);
    const double cap_rho = std::min (rho, surface.radius);
    const double side = (rho - surface.radius) * (rho - surface.radius) +
                        (offset.z () - side_z) * (offset.z () - side_z);
    const double cap = (offset.z () - height) * (offset.z () - height) +
                       (rho - cap_rho) * (rho - cap_rho);
    const Eigen::Vector2d radial = rho > 0.0 ? Eigen::Vector2d (offset.x () / rho, offset.y () / rho)
                                             : Eigen::Vector2d::UnitX ();
    const double point_rho = side <= cap ? surface.radius : cap_rho;
    const double point_z = side <= cap ? side_z : height;
    point = surface.a + Eigen::Vector3d (point_rho * radial.x (), point_rho * radial.y (), point_z);
    break;
  }
  }
  return (point - query).squaredNorm ();
}

bool
RayCaster::closest (const Eigen::Vector3d& query, Closest& nearest, int label,
                    double max_distance) const
{
  if (!built_ || nodes_.empty ())
    return false;
  double best = max_distance * max_distance; // squared
  int best_surface = -1;
  Eigen::Vector3d best_point = Eigen::Vector3d::Zero ();

  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    // Visit boxes at exactly the best distance too: a tie goes to the lower surface index.
    if (node.box.squaredExteriorDistance (query) > best)
      continue;
    if (node.count > 0) {
      for (int i = node.first; i < node.first + node.count; ++i) {
        const int index = order_[i];
        const Surface& surface = surfaces_[index];
        if (label != kAnyLabel && surface.label != label)
          continue;
        Eigen::Vector3d point;
        const double d2 = closestOnSurface (surface, query, point);
        if (d2 < best || (d2 == best && (best_surface < 0 || index < best_surface))) {
          best = d2;
          best_surface = index;
          best_point = point;
        }
      }
      continue;
    }
    // Visit the nearer child first (pushed last).
    const double d_left = nodes_[node.left].box.squaredExteriorDistance (query);
    const double d_right = nodes_[node.right].box.squaredExteriorDistance (query);
    if (d_left <= d_right) {
      if (d_right <= best)
        stack[top++] = node.right;
      if (d_left <= best)
        stack[top++] = node.left;
    }
    else {
      if (d_left <= best)
        stack[top++] = node.left;
      if (d_right <= best)
        stack[top++] = node.right;
    }
  }
  if (best_surface < 0)
    return false;
  nearest.distance = std::sqrt (best);
  nearest.point = best_point;
  nearest.surface = best_surface;
  nearest.label = surfaces_[best_surface].label;
  return true;
}

} // namespace pcl_symmetry
