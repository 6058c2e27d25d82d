#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/io/atomic_file.h>
#include <pcl_symmetry/io/detection_visuals.h>
#include <pcl_symmetry/mesh/mesh_output.h>

#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace pcl_symmetry {

void
writeFaceLabels (const std::string& path, const std::vector<std::uint32_t>& face_labels)
{
  std::string text;
  text.reserve (face_labels.size () * 3);
  for (const std::uint32_t label : face_labels)
    text += std::to_string (label) + "\n";
  writeTextFileAtomically (path, text);
}

std::vector<std::uint32_t>
readFaceLabels (const std::string& path)
{
  std::ifstream file (path);
  if (!file)
    throw InputError (path + ": cannot open");
  std::vector<std::uint32_t> labels;
  std::string line;
  std::size_t number = 0;
  while (std::getline (file, line)) {
    ++number;
    std::size_t used = 0;
    unsigned long value = 0;
    bool ok = !line.empty () && line.find_first_not_of ("0123456789") == std::string::npos;
    if (ok) {
      try {
        value = std::stoul (line, &used);
      }
      catch (const std::exception&) {
        ok = false;
      }
    }
    if (!ok || used != line.size () || value > std::numeric_limits<std::uint32_t>::max ())
      throw InputError (path + ": line " + std::to_string (number) +
                        ": expected one instance id (an integer >= 0), got '" + line + "'");
    labels.push_back (static_cast<std::uint32_t> (value));
  }
  return labels;
}

void
writeInstancesMeshPly (const std::string& path, const TriangleMesh& mesh,
                       const std::vector<std::uint32_t>& triangle_labels,
                       const SymmetrySet& symmetry)
{
  if (triangle_labels.size () != mesh.triangles.size ())
    throw std::invalid_argument (path + ": " + std::to_string (triangle_labels.size ()) +
                                 " labels for " + std::to_string (mesh.triangles.size ()) +
                                 " triangles");
  // id -> (colour, set id)
  std::map<std::uint32_t, std::pair<Rgb, int>> style;
  for (std::size_t s = 0; s < symmetry.instance_sets.size (); ++s)
    for (std::size_t i = 0; i < symmetry.instance_sets[s].instances.size (); ++i)
      style[static_cast<std::uint32_t> (symmetry.instance_sets[s].instances[i].id)] = {
          instanceColour (s, i), symmetry.instance_sets[s].id};
  std::ostringstream out;
  out << "ply\nformat ascii 1.0\ncomment pcl_symmetry_mesh instances: face colour by instance\n"
      << "element vertex " << mesh.vertices.size ()
      << "\nproperty double x\nproperty double y\nproperty double z\n"
      << "element face " << mesh.triangles.size ()
      << "\nproperty list uchar int vertex_indices\nproperty uchar red\nproperty uchar green\n"
         "property uchar blue\nproperty int set_id\nproperty int instance_id\nend_header\n";
  char buffer[128];
  for (const Eigen::Vector3d& v : mesh.vertices) {
    const Eigen::Vector3d p = v + mesh.offset;
    std::snprintf (buffer, sizeof (buffer), "%.17g %.17g %.17g\n", p.x (), p.y (), p.z ());
    out << buffer;
  }
  for (std::size_t t = 0; t < mesh.triangles.size (); ++t) {
    Rgb colour = kUncoveredColour;
    int set_id = 0;
    const std::uint32_t label = triangle_labels[t];
    if (label != 0u) {
      const auto it = style.find (label);
      if (it == style.end ())
        throw std::invalid_argument (path + ": triangle " + std::to_string (t) + " has label " +
                                     std::to_string (label) + ", which names no instance");
      colour = it->second.first;
      set_id = it->second.second;
    }
    out << "3 " << mesh.triangles[t][0] << ' ' << mesh.triangles[t][1] << ' '
        << mesh.triangles[t][2] << ' ' << static_cast<int> (colour[0]) << ' '
        << static_cast<int> (colour[1]) << ' ' << static_cast<int> (colour[2]) << ' ' << set_id
        << ' ' << label << '\n';
  }
  writeTextFileAtomically (path, out.str ());
}

} // namespace pcl_symmetry
