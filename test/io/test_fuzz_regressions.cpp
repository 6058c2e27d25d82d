/* Every file of fuzz/regressions/<parser>/ (inputs that once crashed a reader or broke its
 * contract, found by the fuzzers of fuzz/) and of the seed corpus fuzz/corpus/<parser>/, fed
 * to its reader: the reader must return, or throw an InputError with a one-line message that
 * starts with the file name. A crash, a sanitizer report or any other exception fails. */

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/filters/psym_format.h>
#include <pcl_symmetry/image/image_io.h>
#include <pcl_symmetry/io/detection_config.h>
#include <pcl_symmetry/io/scan_io.h>
#include <pcl_symmetry/io/symmetry_json.h>

#include "support/temp_dir.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

std::string
slurp (const fs::path& path)
{
  std::ifstream file (path, std::ios::binary);
  std::ostringstream contents;
  contents << file.rdbuf ();
  return (contents.str ());
}

/** The files of fuzz/corpus/<parser>/ and fuzz/regressions/<parser>/, sorted. */
std::vector<fs::path>
inputsOf (const std::string& parser)
{
  std::vector<fs::path> files;
  for (const char* kind : {"corpus", "regressions"}) {
    const fs::path dir = fs::path (PCL_SYMMETRY_FUZZ_DIR) / kind / parser;
    if (fs::is_directory (dir))
      for (const auto& entry : fs::directory_iterator (dir))
        if (entry.is_regular_file ())
          files.push_back (entry.path ());
  }
  std::sort (files.begin (), files.end ());
  return (files);
}

/** Run \a read on the bytes of every input of \a parser; \a source is the name it reports. */
void
expectReturnOrInputError (const std::string& parser, const std::string& source,
                          const std::function<void (const std::string&)>& read)
{
  const std::vector<fs::path> files = inputsOf (parser);
  ASSERT_FALSE (files.empty ()) << "no inputs in " << PCL_SYMMETRY_FUZZ_DIR << "/*/" << parser;
  for (const fs::path& file : files) {
    SCOPED_TRACE (file.string ());
    try {
      read (slurp (file));
    }
    catch (const pcl_symmetry::InputError& e) {
      const std::string message = e.what ();
      EXPECT_EQ (message.rfind (source, 0), 0u) << message;
      EXPECT_EQ (message.find_first_of ("\r\n"), std::string::npos) << message;
    }
  }
}

/** The scan formats PCL reads from files only: each input is copied to a .<parser> file. */
void
expectScanFileReturnsOrThrows (const std::string& parser)
{
  const pcl_symmetry::test::TempDir dir;
  const std::string path = dir.path ("input." + parser);
  expectReturnOrInputError (parser, path, [&path] (const std::string& bytes) {
    std::ofstream (path, std::ios::binary | std::ios::trunc) << bytes;
    pcl_symmetry::readScan (path);
  });
}

void
expectScanBytesReturnOrThrow (const std::string& parser)
{
  const std::string source = "input." + parser;
  expectReturnOrInputError (parser, source, [&] (const std::string& bytes) {
    pcl_symmetry::readScanFromMemory (bytes, "." + parser, source);
  });
}

} // namespace

TEST (FuzzRegressions, Xyz) { expectScanBytesReturnOrThrow ("xyz"); }
TEST (FuzzRegressions, Off) { expectScanBytesReturnOrThrow ("off"); }
TEST (FuzzRegressions, Obj) { expectScanBytesReturnOrThrow ("obj"); }
TEST (FuzzRegressions, Stl) { expectScanBytesReturnOrThrow ("stl"); }
TEST (FuzzRegressions, Ply) { expectScanFileReturnsOrThrows ("ply"); }
TEST (FuzzRegressions, Pcd) { expectScanFileReturnsOrThrows ("pcd"); }

TEST (FuzzRegressions, SymmetryJson)
{
  expectReturnOrInputError ("symmetry_json", "symmetry.json", [] (const std::string& text) {
    pcl_symmetry::symmetryFromJson (text, "symmetry.json");
  });
}

TEST (FuzzRegressions, DetectionConfig)
{
  expectReturnOrInputError ("detection_config", "config.json", [] (const std::string& text) {
    pcl_symmetry::detectionConfigFromJson (text, "config.json");
  });
}

// The files are stored as the harness fed them to the reader, checksums already fixed up.
TEST (FuzzRegressions, Psym)
{
  expectReturnOrInputError ("psym", "data.psym", [] (const std::string& bytes) {
    pcl_symmetry::decodePsym (bytes, "data.psym");
  });
}

TEST (FuzzRegressions, Png)
{
  expectReturnOrInputError ("png", "fuzz.png", [] (const std::string& bytes) {
    pcl_symmetry::readImageFromMemory (bytes, ".png", "fuzz.png");
  });
}

TEST (FuzzRegressions, Jpeg)
{
  expectReturnOrInputError ("jpeg", "fuzz.jpg", [] (const std::string& bytes) {
    pcl_symmetry::readImageFromMemory (bytes, ".jpg", "fuzz.jpg");
  });
}
