#include <pcl_symmetry/image/image_output.h>
#include <pcl_symmetry/io/detection_visuals.h>

#include <stdexcept>
#include <string>
#include <unordered_map>

namespace pcl_symmetry {

namespace {

/** Per global instance id, its colour; throws when a label of \a labels names no instance. */
std::unordered_map<std::uint32_t, Rgb>
coloursOfLabels (const std::vector<std::uint32_t>& labels, const SymmetrySet& symmetry)
{
  std::unordered_map<std::uint32_t, Rgb> colours;
  for (std::size_t s = 0; s < symmetry.instance_sets.size (); ++s)
    for (std::size_t i = 0; i < symmetry.instance_sets[s].instances.size (); ++i)
      colours[static_cast<std::uint32_t> (symmetry.instance_sets[s].instances[i].id)] =
          instanceColour (s, i);
  for (std::size_t p = 0; p < labels.size (); ++p)
    if (labels[p] != 0 && colours.find (labels[p]) == colours.end ())
      throw std::invalid_argument ("pixel " + std::to_string (p) + ": label " +
                                   std::to_string (labels[p]) + " names no instance");
  return colours;
}

void
checkSize (const RgbImage& input, const std::vector<std::uint32_t>& labels)
{
  if (labels.size () != input.size () || input.size () != std::size_t (input.width) * input.height)
    throw std::invalid_argument ("labels: " + std::to_string (labels.size ()) +
                                 " values for an image of " + std::to_string (input.width) +
                                 " x " + std::to_string (input.height) + " pixels");
}

pcl::RGB
toPcl (const Rgb& c)
{
  pcl::RGB out;
  out.r = c[0];
  out.g = c[1];
  out.b = c[2];
  out.a = 255;
  return out;
}

} // namespace

Grey16Image
labelImage (const std::vector<std::uint32_t>& labels, std::uint32_t width, std::uint32_t height)
{
  if (labels.size () != std::size_t (width) * height)
    throw std::invalid_argument ("labels: " + std::to_string (labels.size ()) +
                                 " values for an image of " + std::to_string (width) + " x " +
                                 std::to_string (height) + " pixels");
  Grey16Image out;
  out.width = width;
  out.height = height;
  out.pixels.resize (labels.size ());
  for (std::size_t p = 0; p < labels.size (); ++p) {
    if (labels[p] > 65535)
      throw std::invalid_argument ("pixel " + std::to_string (p) + ": instance id " +
                                   std::to_string (labels[p]) +
                                   " does not fit labels.png's 16 bits");
    out.pixels[p] = static_cast<std::uint16_t> (labels[p]);
  }
  return out;
}

RgbImage
instancesImage (const RgbImage& input, const std::vector<std::uint32_t>& labels,
                const SymmetrySet& symmetry)
{
  checkSize (input, labels);
  const auto colours = coloursOfLabels (labels, symmetry);
  RgbImage out = input;
  for (std::size_t p = 0; p < out.size (); ++p) {
    if (labels[p] != 0) {
      out[p] = toPcl (colours.at (labels[p]));
      continue;
    }
    const pcl::RGB& c = input[p];
    const int grey = (c.r + c.g + c.b) / 3;
    const auto faded = static_cast<std::uint8_t> (255 - (255 - grey) / 4);
    out[p].r = out[p].g = out[p].b = faded;
    out[p].a = 255;
  }
  return out;
}

RgbImage
overlayImage (const RgbImage& input, const std::vector<std::uint32_t>& labels,
              const SymmetrySet& symmetry)
{
  checkSize (input, labels);
  const auto colours = coloursOfLabels (labels, symmetry);
  const int width = static_cast<int> (input.width), height = static_cast<int> (input.height);
  RgbImage out = input;
  for (pcl::RGB& c : out)
    c.a = 255;
  // A pixel outside an instance, within 2 pixels (Chebyshev) of it, takes its colour.
  const int reach = 2;
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      const std::uint32_t label = labels[static_cast<std::size_t> (v) * width + u];
      if (label == 0)
        continue;
      for (int dv = -reach; dv <= reach; ++dv)
        for (int du = -reach; du <= reach; ++du) {
          const int nu = u + du, nv = v + dv;
          if (nu < 0 || nv < 0 || nu >= width || nv >= height)
            continue;
          const std::size_t q = static_cast<std::size_t> (nv) * width + nu;
          if (labels[q] == 0)
            out[q] = toPcl (colours.at (label));
        }
    }
  return out;
}

} // namespace pcl_symmetry
