#include <pcl_symmetry/io/scan_io.h>

#include "file_bytes.h"
#include "make_scan.h"
#include "obj_reader.h"
#include "off_reader.h"
#include "pcl_format_reader.h"
#include "stl_reader.h"
#include "to_lower.h"
#include "xyz_reader.h"

#include <pcl_symmetry/common/errors.h>

#include <filesystem>

namespace pcl_symmetry {

namespace {

enum class Format
{
  pcd,
  ply,
  obj,
  off,
  stl,
  xyz,
  unknown
};

Format
formatOf (const std::string& extension)
{
  const std::string e = detail::toLower (extension);
  if (e == ".pcd")
    return (Format::pcd);
  if (e == ".ply")
    return (Format::ply);
  if (e == ".obj")
    return (Format::obj);
  if (e == ".off")
    return (Format::off);
  if (e == ".stl")
    return (Format::stl);
  if (e == ".xyz" || e == ".txt" || e == ".asc" || e == ".pts")
    return (Format::xyz);
  return (Format::unknown);
}

std::string
extensionList ()
{
  std::string list;
  for (const std::string& e : supportedScanExtensions ())
    list += (list.empty () ? "" : " ") + e;
  return (list);
}

[[noreturn]] void
throwUnknownExtension (const std::string& source, const std::string& extension)
{
  if (extension.empty ())
    throw InputError (source + ": no file extension, cannot tell the format (supported: " +
                      extensionList () + ")");
  throw InputError (source + ": unknown extension '" + extension + "' (supported: " +
                    extensionList () + ")");
}

/** Parse one of our own formats from memory. */
detail::RawScan
parseOwnFormat (Format format, const std::string& bytes, const std::string& source)
{
  switch (format)
  {
  case Format::obj:
    return (detail::readObj (bytes, source));
  case Format::off:
    return (detail::readOff (bytes, source));
  case Format::stl:
    return (detail::readStl (bytes, source));
  case Format::xyz:
    return (detail::readXyz (bytes, source));
  default:
    throw InputError (source + ": this format cannot be parsed from memory");
  }
}

} // namespace

std::vector<std::string>
supportedScanExtensions ()
{
  return {".pcd", ".ply", ".obj", ".off", ".stl", ".xyz", ".txt", ".asc", ".pts"};
}

bool
isSupportedScanExtension (const std::string& path)
{
  return (formatOf (std::filesystem::path (path).extension ().string ()) != Format::unknown);
}

Scan
readScan (const std::string& path, const ReadOptions& options)
{
  const std::string extension = std::filesystem::path (path).extension ().string ();
  const std::uintmax_t size = detail::checkInputFile (path);
  const Format format = formatOf (extension);
  detail::RawScan raw;
  switch (format)
  {
  case Format::pcd:
    raw = detail::readPcdFile (path, size);
    break;
  case Format::ply:
    raw = detail::readPlyFile (path, size);
    break;
  case Format::unknown:
    throwUnknownExtension (path, extension);
  default:
    raw = parseOwnFormat (format, detail::readFileBytes (path), path);
    break;
  }
  return (detail::makeScan (std::move (raw), path, options));
}

Scan
readScanFromMemory (const std::string& bytes, const std::string& extension,
                    const std::string& source_name, const ReadOptions& options)
{
  const Format format = formatOf (extension);
  if (format == Format::unknown)
    throwUnknownExtension (source_name, extension);
  if (format == Format::pcd || format == Format::ply)
    throw InputError (source_name + ": " + detail::toLower (extension) +
                      " cannot be parsed from memory, only .xyz .txt .asc .pts .off .obj .stl");
  if (bytes.empty ())
    throw InputError (source_name + ": empty file");
  return (detail::makeScan (parseOwnFormat (format, bytes, source_name), source_name, options));
}

} // namespace pcl_symmetry
