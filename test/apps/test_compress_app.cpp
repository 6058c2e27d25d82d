/** \file test_compress_app.cpp  Runs pcl_symmetry_compress and pcl_symmetry_decompress (their
  * paths are the first two command line arguments) on a small generated facade: the round
  * trip keeps the uncovered points bit for bit and labels the rest; bad input gives a one-line
  * error, a non-zero exit and no output; an input is never overwritten. */

#include <pcl_symmetry/filters/psym_format.h>
#include <pcl_symmetry/generation/generate_scene.h>
#include <pcl_symmetry/io/scan_io.h>
#include <pcl_symmetry/io/symmetry_json.h>

#include "support/app_run.h"
#include "support/temp_dir.h"

#include <gtest/gtest.h>

#include <pcl/io/pcd_io.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

namespace fs = std::filesystem;
using pcl_symmetry::test::AppRun;
using pcl_symmetry::test::readBytes;
using pcl_symmetry::test::runCommand;
using pcl_symmetry::test::shellQuoted;
using pcl_symmetry::test::TempDir;

namespace {

std::string compress_path;
std::string decompress_path;

class CompressApp : public ::testing::Test
{
protected:
  void
  SetUp () override
  {
    if (compress_path.empty () || decompress_path.empty () || !fs::exists (compress_path) ||
        !fs::exists (decompress_path))
      GTEST_SKIP () << "pass the paths of pcl_symmetry_compress and pcl_symmetry_decompress";
    fs::create_directories (dir_.path ("capture"));
    pcl_symmetry::GenerateOptions options;
    options.num_points = 20000;
    scene_ = pcl_symmetry::generateScene ("facade", options);
    pcl_symmetry::writeGeneratedScene (dir_.path ("scene"), scene_);
  }

  std::string
  path (const std::string& name) const
  {
    return dir_.path (name);
  }

  std::string
  arg (const std::string& name) const
  {
    return shellQuoted (dir_.path (name));
  }

  AppRun
  compress (const std::string& arguments) const
  {
    return runCommand (shellQuoted (compress_path) + " " + arguments, dir_.path ("capture"));
  }

  AppRun
  decompress (const std::string& arguments) const
  {
    return runCommand (shellQuoted (decompress_path) + " " + arguments, dir_.path ("capture"));
  }

  /** exit code \a code, one line "<app>: error: ..." containing \a mention. */
  static void
  expectError (const AppRun& run, const std::string& app, int code, const std::string& mention)
  {
    EXPECT_EQ (run.exit_code, code) << run.err;
    EXPECT_EQ (run.err.rfind (app + ": error: ", 0), 0u) << run.err;
    EXPECT_EQ (std::count (run.err.begin (), run.err.end (), '\n'), 1) << run.err;
    EXPECT_NE (run.err.find (mention), std::string::npos)
        << "expected \"" << mention << "\" in: " << run.err;
  }

  TempDir dir_;
  pcl_symmetry::GeneratedScene scene_;
};

} // namespace

TEST_F (CompressApp, RoundTripThroughBothApps)
{
  const std::string input_bytes = readBytes (path ("scene/scan.pcd"));
  const AppRun compressed = compress (arg ("scene/scan.pcd") + " --symmetry " +
                                      arg ("scene/symmetry.json") + " --output " + arg ("s.psym"));
  ASSERT_EQ (compressed.exit_code, 0) << compressed.err << compressed.out;
  EXPECT_TRUE (compressed.err.empty ()) << compressed.err;
  EXPECT_EQ (readBytes (path ("scene/scan.pcd")), input_bytes);
  for (const char* expected : {"[done, ", "Sizes: input as binary PCD ", ".psym ", "ratio ",
                               "Reconstruction error", "RMS ", "max "})
    EXPECT_NE (compressed.out.find (expected), std::string::npos) << expected << " in\n"
                                                                  << compressed.out;
  // The printed PCD size is the size of the binary PCD the generator wrote.
  EXPECT_NE (compressed.out.find ("binary PCD " + std::to_string (input_bytes.size ()) + " bytes"),
             std::string::npos)
      << compressed.out;
  EXPECT_NE (compressed.out.find (".psym " + std::to_string (fs::file_size (path ("s.psym"))) +
                                  " bytes"),
             std::string::npos)
      << compressed.out;
  const pcl_symmetry::PsymData data = pcl_symmetry::readPsymFile (path ("s.psym"));
  EXPECT_EQ (data.instances.size (), scene_.truth.numInstances ());
  EXPECT_EQ (data.num_input_points, scene_.cloud->size ());

  const AppRun restored = decompress (arg ("s.psym") + " --output " + arg ("out.pcd") +
                                      " --symmetry " + arg ("out.json"));
  ASSERT_EQ (restored.exit_code, 0) << restored.err << restored.out;
  EXPECT_NE (restored.out.find ("[done, "), std::string::npos) << restored.out;
  pcl::PointCloud<pcl::PointXYZL> cloud;
  ASSERT_EQ (pcl::io::loadPCDFile (path ("out.pcd"), cloud), 0);
  // The verbatim points, then each instance's restored urshape points (all of them when the
  // file gives no restore flags).
  ASSERT_EQ (cloud.size (), data.numUncovered () + [&] {
    std::size_t n = 0;
    for (const auto& instance : data.instances)
      for (const auto& urshape : data.urshapes)
        if (urshape.set_id == instance.set_id)
          n += instance.restore.empty ()
                   ? urshape.points.size ()
                   : static_cast<std::size_t> (std::count (instance.restore.begin (),
                                                           instance.restore.end (), 1));
    return n;
  }());
  // Verbatim points first, bit-identical to the input's and in its order: the uncovered ones
  // with label 0, the instance points the urshape does not represent with their instance's.
  const std::vector<std::uint32_t> labels = scene_.truth.labels (scene_.cloud->size ());
  const auto same = [] (const pcl::PointXYZ& a, const pcl::PointXYZL& b) {
    return std::memcmp (&a.x, &b.x, 4) == 0 && std::memcmp (&a.y, &b.y, 4) == 0 &&
           std::memcmp (&a.z, &b.z, 4) == 0;
  };
  std::size_t k = 0, mismatches = 0;
  for (std::size_t i = 0; i < scene_.cloud->size () && k < data.numUncovered (); ++i) {
    const pcl::PointXYZ a ((*scene_.cloud)[i].x, (*scene_.cloud)[i].y, (*scene_.cloud)[i].z);
    const pcl::PointXYZL& b = cloud[k];
    if (labels[i] == 0) {
      mismatches += same (a, b) && b.label == 0 ? 0 : 1;
      ++k;
    }
    else if (b.label == labels[i] && same (a, b))
      ++k;
  }
  EXPECT_EQ (k, data.numUncovered ());
  EXPECT_EQ (mismatches, 0u);
  for (std::size_t i = k; i < cloud.size (); ++i)
    ASSERT_NE (scene_.truth.findInstance (static_cast<int> (cloud[i].label)), nullptr) << i;
  const pcl_symmetry::SymmetrySet symmetry = pcl_symmetry::readSymmetryFile (path ("out.json"));
  EXPECT_EQ (symmetry.numInstances (), scene_.truth.numInstances ());
  EXPECT_EQ (symmetry.validate (cloud.size ()), "");
}

TEST_F (CompressApp, MissingInput)
{
  const AppRun run = compress (arg ("nothing.pcd") + " --symmetry " + arg ("scene/symmetry.json") +
                               " --output " + arg ("s.psym"));
  expectError (run, "pcl_symmetry_compress", 1, path ("nothing.pcd") + ": ");
  EXPECT_FALSE (fs::exists (path ("s.psym")));
  const AppRun missing = decompress (arg ("nothing.psym") + " --output " + arg ("o.pcd"));
  expectError (missing, "pcl_symmetry_decompress", 1, path ("nothing.psym") + ": cannot open");
  EXPECT_FALSE (fs::exists (path ("o.pcd")));
  expectError (compress (arg ("scene/scan.pcd")), "pcl_symmetry_compress", 2, "--symmetry");
}

TEST_F (CompressApp, BadSymmetryFile)
{
  std::ofstream (path ("broken.json")) << "{\"format\": \"pcl_symmetry/1\", \"instance_sets\": 3}";
  const AppRun run = compress (arg ("scene/scan.pcd") + " --symmetry " + arg ("broken.json") +
                               " --output " + arg ("s.psym"));
  expectError (run, "pcl_symmetry_compress", 1, path ("broken.json") + ": instance_sets");
  EXPECT_FALSE (fs::exists (path ("s.psym")));
  // A valid symmetry.json of another cloud: indices beyond this one.
  fs::create_directories (path ("other"));
  pcl::PointCloud<pcl::PointXYZ> small;
  for (int i = 0; i < 10; ++i)
    small.push_back (pcl::PointXYZ (0.1f * i, 0.0f, 0.0f));
  ASSERT_EQ (pcl::io::savePCDFileBinary (path ("other/small.pcd"), small), 0);
  const AppRun other = compress (arg ("other/small.pcd") + " --symmetry " +
                                 arg ("scene/symmetry.json") + " --output " + arg ("s.psym"));
  expectError (other, "pcl_symmetry_compress", 1, path ("scene/"));
  EXPECT_FALSE (fs::exists (path ("s.psym")));
}

TEST_F (CompressApp, CorruptPsymFile)
{
  ASSERT_EQ (compress (arg ("scene/scan.pcd") + " --symmetry " + arg ("scene/symmetry.json") +
                       " --output " + arg ("s.psym"))
                 .exit_code,
             0);
  std::string bytes = readBytes (path ("s.psym"));
  bytes[bytes.size () / 2] ^= 0x04;
  std::ofstream (path ("bad.psym"), std::ios::binary) << bytes;
  const AppRun run = decompress (arg ("bad.psym") + " --output " + arg ("o.pcd"));
  expectError (run, "pcl_symmetry_decompress", 1, path ("bad.psym") + ": checksum mismatch");
  std::ofstream (path ("short.psym"), std::ios::binary) << bytes.substr (0, 150);
  expectError (decompress (arg ("short.psym") + " --output " + arg ("o.pcd")),
               "pcl_symmetry_decompress", 1, path ("short.psym") + ": ");
  EXPECT_FALSE (fs::exists (path ("o.pcd")));
}

TEST_F (CompressApp, OutputEqualsInputIsRefused)
{
  const std::string before = readBytes (path ("scene/scan.pcd"));
  const AppRun run = compress (arg ("scene/scan.pcd") + " --symmetry " +
                               arg ("scene/symmetry.json") + " --output " + arg ("scene/scan.pcd"));
  expectError (run, "pcl_symmetry_compress", 1, "would overwrite the input");
  EXPECT_EQ (readBytes (path ("scene/scan.pcd")), before);
  const std::string json = readBytes (path ("scene/symmetry.json"));
  expectError (compress (arg ("scene/scan.pcd") + " --symmetry " + arg ("scene/symmetry.json") +
                         " --output " + arg ("scene/symmetry.json")),
               "pcl_symmetry_compress", 1, "would overwrite the input");
  EXPECT_EQ (readBytes (path ("scene/symmetry.json")), json);

  ASSERT_EQ (compress (arg ("scene/scan.pcd") + " --symmetry " + arg ("scene/symmetry.json") +
                       " --output " + arg ("s.psym"))
                 .exit_code,
             0);
  const std::string psym = readBytes (path ("s.psym"));
  expectError (decompress (arg ("s.psym") + " --output " + arg ("s.psym")),
               "pcl_symmetry_decompress", 1, "would overwrite the input");
  EXPECT_EQ (readBytes (path ("s.psym")), psym);
}

/** Ctrl-C at moments spread over a run (issue #8): the app either finished (a complete .psym)
  * or stopped with exit 130 and one line, and the output folder holds no file at all: no
  * partial .psym, no temporary of the atomic write. */
TEST_F (CompressApp, CtrlCLeavesNoPartialFile)
{
  pcl_symmetry::GenerateOptions options;
  options.num_points = 600000;
  pcl_symmetry::writeGeneratedScene (path ("big"), pcl_symmetry::generateScene ("facade", options));
  fs::create_directories (path ("out"));
  const auto run_until = [&] (double seconds) {
    const std::string err = path ("capture/interrupted.err");
    const pid_t child = ::fork ();
    if (child == 0) {
      const int err_fd = ::open (err.c_str (), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int null_fd = ::open ("/dev/null", O_WRONLY);
      ::dup2 (null_fd, 1);
      ::dup2 (err_fd, 2);
      const std::string input = path ("big/scan.pcd"), symmetry = path ("big/symmetry.json"),
                        output = path ("out/big.psym");
      ::execl (compress_path.c_str (), compress_path.c_str (), input.c_str (), "--symmetry",
               symmetry.c_str (), "--output", output.c_str (), static_cast<char*> (nullptr));
      ::_exit (127);
    }
    const auto start = std::chrono::steady_clock::now ();
    int status = 0;
    bool done = false;
    while (!done && std::chrono::duration<double> (std::chrono::steady_clock::now () - start)
                            .count () < seconds) {
      done = ::waitpid (child, &status, WNOHANG) == child;
      ::usleep (2000);
    }
    if (!done) {
      ::kill (child, SIGINT);
      ::waitpid (child, &status, 0);
    }
    return std::make_pair (status, readBytes (err));
  };
  // The uninterrupted time, then interrupts spread over it.
  const auto start = std::chrono::steady_clock::now ();
  const auto [full_status, full_err] = run_until (600.0);
  const double seconds =
      std::chrono::duration<double> (std::chrono::steady_clock::now () - start).count ();
  ASSERT_TRUE (WIFEXITED (full_status) && WEXITSTATUS (full_status) == 0) << full_err;
  std::size_t interrupted = 0;
  for (const double fraction : {0.2, 0.4, 0.6, 0.7, 0.8, 0.9, 0.95}) {
    fs::remove_all (path ("out"));
    fs::create_directories (path ("out"));
    const auto [status, err] = run_until (fraction * seconds);
    SCOPED_TRACE ("Ctrl-C after " + std::to_string (fraction * seconds) + " s");
    std::vector<std::string> left;
    for (const auto& entry : fs::directory_iterator (path ("out")))
      left.push_back (entry.path ().filename ().string ());
    if (WIFSIGNALED (status)) {
      // Before runApp installs its handler (while the program loads) SIGINT ends it the
      // default way: nothing can have been written yet.
      EXPECT_EQ (WTERMSIG (status), SIGINT);
      EXPECT_TRUE (left.empty ()) << "left: " << left.front ();
      continue;
    }
    if (WEXITSTATUS (status) == 130) {
      ++interrupted;
      EXPECT_EQ (err, "pcl_symmetry_compress: interrupted: stopped, no partial file left\n");
    }
    else {
      EXPECT_EQ (WEXITSTATUS (status), 0) << err;
    }
    // Nothing, or the complete file (an interrupt after its rename, while the app still
    // checks the reconstruction error); never a partial one or a temporary.
    if (!left.empty ()) {
      EXPECT_EQ (left, std::vector<std::string>{"big.psym"});
      EXPECT_NO_THROW (pcl_symmetry::readPsymFile (path ("out/big.psym")));
    }
    else {
      EXPECT_EQ (WEXITSTATUS (status), 130) << "finished without writing its output";
    }
  }
  EXPECT_GT (interrupted, 0u) << "no interrupt came before the end of the run";
}

int
main (int argc, char** argv)
{
  ::testing::InitGoogleTest (&argc, argv);
  if (argc > 2) {
    compress_path = argv[1];
    decompress_path = argv[2];
  }
  else
    std::cerr << "usage: test_compress_app PATH_OF_pcl_symmetry_compress "
                 "PATH_OF_pcl_symmetry_decompress (tests are skipped)\n";
  return RUN_ALL_TESTS ();
}
