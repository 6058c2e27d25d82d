#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/io/atomic_file.h>
#include <pcl_symmetry/io/detection_visuals.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <stdexcept>

namespace pcl_symmetry {

namespace {

/** HSV (hue in degrees, saturation and value in [0, 1]) to 8-bit RGB. */
Rgb
hsvToRgb (double hue, double saturation, double value)
{
  const double h = std::fmod (std::fmod (hue, 360.0) + 360.0, 360.0) / 60.0;
  const double chroma = value * saturation;
  const double x = chroma * (1.0 - std::abs (std::fmod (h, 2.0) - 1.0));
  double r = 0.0, g = 0.0, b = 0.0;
  switch (static_cast<int> (h)) {
  case 0: r = chroma; g = x; break;
  case 1: r = x; g = chroma; break;
  case 2: g = chroma; b = x; break;
  case 3: g = x; b = chroma; break;
  case 4: r = x; b = chroma; break;
  default: r = chroma; b = x; break;
  }
  const double m = value - chroma;
  const auto byte = [m] (double channel) {
    return static_cast<std::uint8_t> (std::lround (std::clamp (channel + m, 0.0, 1.0) * 255.0));
  };
  return Rgb{{byte (r), byte (g), byte (b)}};
}

/** Appends little-endian binary values to a buffer and flushes it to a FILE in blocks. */
class BinaryWriter
{
public:
  explicit BinaryWriter (std::FILE* file) : file_ (file) { buffer_.reserve (kBlock + 64); }

  void
  put (std::uint8_t value)
  {
    buffer_.push_back (static_cast<char> (value));
  }
  void
  put (std::int32_t value)
  {
    std::uint32_t bits;
    std::memcpy (&bits, &value, sizeof bits);
    putBits (bits, 4);
  }
  void
  put (float value)
  {
    std::uint32_t bits;
    std::memcpy (&bits, &value, sizeof bits);
    putBits (bits, 4);
  }
  void
  put (double value)
  {
    std::uint64_t bits;
    std::memcpy (&bits, &value, sizeof bits);
    putBits (bits, 8);
  }
  void
  put (const std::string& text)
  {
    buffer_.insert (buffer_.end (), text.begin (), text.end ());
  }

  /** Call after each vertex: writes the buffer when a block is full. */
  bool
  maybeFlush ()
  {
    return buffer_.size () < kBlock || flush ();
  }

  bool
  flush ()
  {
    const bool ok = std::fwrite (buffer_.data (), 1, buffer_.size (), file_) == buffer_.size ();
    buffer_.clear ();
    return ok;
  }

private:
  static constexpr std::size_t kBlock = 1 << 20;

  void
  putBits (std::uint64_t bits, int bytes)
  {
    for (int i = 0; i < bytes; ++i)
      buffer_.push_back (static_cast<char> ((bits >> (8 * i)) & 0xffu));
  }

  std::FILE* file_;
  std::vector<char> buffer_;
};

/** Extra vertex properties after x y z red green blue: their header lines, and a function
  * writing point i's values. */
struct ExtraProperties
{
  std::vector<std::string> declarations;
  std::function<void (BinaryWriter&, std::size_t)> write;
};

/** The writer both files share: header, then per vertex x y z, colour, extras. */
void
writeColouredPly (const std::string& path, const pcl::PointCloud<pcl::PointXYZ>& points,
                  const Eigen::Vector3d& offset, const std::string& comment,
                  const std::vector<Rgb>& colours, const ExtraProperties& extra)
{
  const bool wide = !offset.isZero ();
  const char* coordinate_type = wide ? "double" : "float";
  std::string header = "ply\nformat binary_little_endian 1.0\ncomment " + comment + "\n";
  if (wide) {
    char line[160];
    std::snprintf (line, sizeof line,
                   "comment file coordinates = local + offset %.17g %.17g %.17g\n", offset.x (),
                   offset.y (), offset.z ());
    header += line;
  }
  header += "element vertex " + std::to_string (points.size ()) + "\n";
  for (const char* axis : {"x", "y", "z"})
    header += std::string ("property ") + coordinate_type + " " + axis + "\n";
  header += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  for (const std::string& declaration : extra.declarations)
    header += "property " + declaration + "\n";
  header += "end_header\n";

  writeFileAtomically (path, [&] (const std::string& temporary) {
    std::FILE* file = std::fopen (temporary.c_str (), "wb");
    if (!file)
      return false;
    BinaryWriter out (file);
    out.put (header);
    bool ok = true;
    for (std::size_t i = 0; i < points.size () && ok; ++i) {
      const pcl::PointXYZ& p = points[i];
      if (wide) {
        out.put (static_cast<double> (p.x) + offset.x ());
        out.put (static_cast<double> (p.y) + offset.y ());
        out.put (static_cast<double> (p.z) + offset.z ());
      }
      else {
        out.put (p.x);
        out.put (p.y);
        out.put (p.z);
      }
      for (const std::uint8_t channel : colours[i])
        out.put (channel);
      extra.write (out, i);
      ok = out.maybeFlush ();
    }
    ok = ok && out.flush ();
    return (std::fclose (file) == 0) && ok;
  });
}

} // namespace

Rgb
instanceColour (std::size_t set_index, std::size_t instance_index)
{
  constexpr double kGoldenAngle = 137.50776405003785; // degrees: 360 (1 - 1 / phi)
  constexpr double kGoldenFraction = 0.6180339887498949;
  const double hue = std::fmod (static_cast<double> (set_index) * kGoldenAngle, 360.0);
  const double shade = std::fmod (static_cast<double> (instance_index) * kGoldenFraction, 1.0);
  // Full colour for the reference instance, then deeper and more muted shades.
  return hsvToRgb (hue, 1.0 - 0.5 * shade, 1.0 - 0.45 * shade);
}

Rgb
residualColour (double t)
{
  if (std::isnan (t))
    return kUncoveredColour;
  // Dark blue, blue, cyan, green, yellow-green, amber, orange, dark red: evenly spaced.
  static constexpr std::uint8_t kStops[][3] = {{35, 25, 110},  {55, 95, 220},  {35, 175, 235},
                                               {45, 225, 150}, {165, 240, 60}, {250, 195, 45},
                                               {235, 100, 25}, {155, 20, 10}};
  constexpr int kLast = static_cast<int> (sizeof kStops / sizeof kStops[0]) - 1;
  const double position = std::clamp (t, 0.0, 1.0) * kLast;
  const int lower = std::min (static_cast<int> (position), kLast - 1);
  const double weight = position - lower;
  Rgb colour;
  for (int c = 0; c < 3; ++c)
    colour[c] = static_cast<std::uint8_t> (
        std::lround ((1.0 - weight) * kStops[lower][c] + weight * kStops[lower + 1][c]));
  return colour;
}

void
writeInstancesPly (const std::string& path, const pcl::PointCloud<pcl::PointXYZ>& points_local,
                   const SymmetrySet& symmetry)
{
  const std::string problem = symmetry.validate (points_local.size ());
  if (!problem.empty ())
    throw std::invalid_argument (path + ": cannot write an invalid symmetry set: " + problem);

  const std::size_t n = points_local.size ();
  std::vector<Rgb> colours (n, kUncoveredColour);
  std::vector<std::int32_t> set_ids (n, 0);
  std::vector<std::int32_t> instance_ids (n, 0);
  for (std::size_t s = 0; s < symmetry.instance_sets.size (); ++s) {
    const InstanceSet& set = symmetry.instance_sets[s];
    for (std::size_t k = 0; k < set.instances.size (); ++k) {
      const Instance& instance = set.instances[k];
      const Rgb colour = instanceColour (s, k);
      for (const int index : instance.point_indices) {
        const auto i = static_cast<std::size_t> (index);
        colours[i] = colour;
        set_ids[i] = set.id;
        instance_ids[i] = instance.id;
      }
    }
  }
  ExtraProperties extra;
  extra.declarations = {"int set_id", "int instance_id"};
  extra.write = [&] (BinaryWriter& out, std::size_t i) {
    out.put (set_ids[i]);
    out.put (instance_ids[i]);
  };
  writeColouredPly (path, points_local, symmetry.offset,
                    "pcl_symmetry instances: colour by instance set (hue) and instance (shade)",
                    colours, extra);
}

void
writeResidualsPly (const std::string& path, const pcl::PointCloud<pcl::PointXYZ>& points_local,
                   const SymmetrySet& symmetry, const std::vector<float>& residuals,
                   double max_residual)
{
  if (residuals.size () != points_local.size ())
    throw std::invalid_argument (path + ": " + std::to_string (residuals.size ()) +
                                 " residuals for " + std::to_string (points_local.size ()) +
                                 " points");
  if (!(max_residual > 0.0) || !std::isfinite (max_residual))
    throw std::invalid_argument (path + ": the maximum residual must be > 0, got " +
                                 std::to_string (max_residual));
  std::vector<Rgb> colours (residuals.size ());
  for (std::size_t i = 0; i < residuals.size (); ++i)
    colours[i] = residualColour (static_cast<double> (residuals[i]) / max_residual);
  ExtraProperties extra;
  extra.declarations = {"float residual"};
  extra.write = [&] (BinaryWriter& out, std::size_t i) { out.put (residuals[i]); };
  char comment[160];
  std::snprintf (comment, sizeof comment,
                 "pcl_symmetry residuals: colour map from 0 (dark blue) to %g (dark red), grey "
                 "= none",
                 max_residual);
  writeColouredPly (path, points_local, symmetry.offset, comment, colours, extra);
}

} // namespace pcl_symmetry
