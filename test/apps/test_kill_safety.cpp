/** \file test_kill_safety.cpp  Issue #8: outputs are never half-written. Runs
  * pcl_symmetry_detect and pcl_symmetry_compress into an output folder that holds a complete
  * previous result, SIGKILLs them at several moments and checks what is left:
  *
  * - every output file is either byte-identical to the previous result's or to a complete
  *   new result's (computed beforehand by an uninterrupted run; symmetry.json compared
  *   without its timings), never missing, never truncated;
  * - all outputs of one run agree: all previous or all new, never a new symmetry.json beside
  *   an old labels.pcd, once a reader has finished a commit the app was killed in
  *   (finishInterruptedCommit, pcl_symmetry/io/output_commit.h: detect commits all its files
  *   with one rename, then moves them into place);
  * - a file of the user's in the folder is untouched;
  * - whatever else is left is a temporary a user cannot mistake for a result: a hidden name,
  *   `.pcl_symmetry_detect-XXXXXX/` (detect's staging folder; the next run removes those of
  *   killed runs) or `.<stem>.tmp-XXXXXX.<ext>` (writeFileAtomically's temporary file).
  *   SIGKILL cannot be caught, so these stay behind.
  *
  * The moments: delays spread over the app's runtime (measured by an uninterrupted run; they
  * land in the computation, the write phase is too short to hit by timing), and, where
  * ptrace is allowed, exactly at the app's renames (a seccomp filter stops the app at each
  * rename only): at its first rename, at the entry of each rename into the output folder
  * (those publish its files: between two of them nothing else in the folder changes) and
  * after its last rename.
  *
  *   test_kill_safety PATH_OF_pcl_symmetry_detect PATH_OF_pcl_symmetry_compress */

#include <pcl_symmetry/generation/generate_scene.h>
#include <pcl_symmetry/io/output_commit.h>

#include "support/app_run.h"
#include "support/temp_dir.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstddef>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include <fcntl.h>
#include <linux/filter.h>
#include <linux/seccomp.h>
#include <sys/prctl.h>
#include <sys/ptrace.h>
#include <sys/syscall.h>
#include <sys/types.h>
#include <sys/uio.h>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using pcl_symmetry::test::pcdPoints;
using pcl_symmetry::test::readBytes;
using pcl_symmetry::test::TempDir;

namespace {

std::string detect_path;
std::string compress_path;

/** Timed kills: fractions of the measured runtime of an uninterrupted run. */
const double kKillFractions[] = {0.05, 0.3, 0.6, 0.85, 0.97, 1.2};

/** A file of the user's in the output folder: no run may touch it. */
const char* const kUserFile = "notes.txt";
const char* const kUserText = "my notes\n";

/** How a kill is placed. */
struct KillMoment
{
  double delay_s = -1.0; ///< SIGKILL after this many seconds (when >= 0) ...
  int rename_entry = 0;  ///< ... or at the entry of the n-th rename (1-based), under ptrace
  int rename_exit = 0;   ///< ... or at the exit of the n-th rename
  std::string
  describe () const
  {
    std::ostringstream text;
    if (delay_s >= 0.0)
      text << "SIGKILL after " << delay_s << " s";
    else if (rename_entry > 0)
      text << "SIGKILL at the entry of rename #" << rename_entry;
    else
      text << "SIGKILL after rename #" << rename_exit;
    return text.str ();
  }
};

/** What a run under test did. */
struct Outcome
{
  bool killed = false;      ///< died of SIGKILL (else it exited)
  int exit_code = -1;       ///< when it exited
  int renames = 0;          ///< renames seen (ptrace runs only)
  double seconds = 0.0;     ///< wall time
};

/** A command ready for execv, prepared before fork: the child of a multi-threaded process
  * (OpenMP's pool) may only make async-signal-safe calls, no allocation. */
struct Exec
{
  Exec (const std::vector<std::string>& command, const std::string& capture_dir)
    : words (command), out (capture_dir + "/stdout.txt"), err (capture_dir + "/stderr.txt")
  {
    for (std::string& word : words)
      argv.push_back (word.data ());
    argv.push_back (nullptr);
  }

  /** Child side: stdin from /dev/null, stdout and stderr to the capture files, then exec. */
  [[noreturn]] void
  run () const
  {
    const int in = ::open ("/dev/null", O_RDONLY);
    const int out_fd = ::open (out.c_str (), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err_fd = ::open (err.c_str (), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in >= 0)
      ::dup2 (in, STDIN_FILENO);
    if (out_fd >= 0)
      ::dup2 (out_fd, STDOUT_FILENO);
    if (err_fd >= 0)
      ::dup2 (err_fd, STDERR_FILENO);
    ::execv (argv[0], argv.data ());
    ::_exit (127);
  }

  std::vector<std::string> words;
  std::vector<char*> argv;
  std::string out, err;
};

Outcome
outcomeOf (int status, std::chrono::steady_clock::time_point start)
{
  Outcome outcome;
  outcome.killed = WIFSIGNALED (status) && WTERMSIG (status) == SIGKILL;
  outcome.exit_code = WIFEXITED (status) ? WEXITSTATUS (status) : -1;
  outcome.seconds =
      std::chrono::duration<double> (std::chrono::steady_clock::now () - start).count ();
  return outcome;
}

/** Run \a command; SIGKILL it after \a delay_s seconds when that is >= 0. */
Outcome
runTimed (const std::vector<std::string>& command, const std::string& capture_dir, double delay_s)
{
  const Exec exec (command, capture_dir);
  const auto start = std::chrono::steady_clock::now ();
  const pid_t pid = ::fork ();
  if (pid == 0)
    exec.run ();
  if (pid < 0)
    return Outcome ();
  if (delay_s >= 0.0) {
    std::this_thread::sleep_for (std::chrono::duration<double> (delay_s));
    ::kill (pid, SIGKILL); // harmless when it has exited already: it is not reaped yet
  }
  int status = 0;
  ::waitpid (pid, &status, 0);
  return outcomeOf (status, start);
}

/** Whether this process may ptrace a child of its own (containers may forbid it). */
bool
ptraceAllowed ()
{
  const pid_t pid = ::fork ();
  if (pid == 0)
    ::_exit (::ptrace (PTRACE_TRACEME, 0, nullptr, nullptr) == 0 ? 0 : 1);
  int status = 0;
  ::waitpid (pid, &status, 0);
  return WIFEXITED (status) && WEXITSTATUS (status) == 0;
}

/** Exit code of a traced child that cannot install its seccomp filter. */
constexpr int kNoSeccomp = 126;

/** A seccomp filter that hands every rename to the tracer (PTRACE_EVENT_SECCOMP) and lets
  * everything else run at full speed. */
std::vector<sock_filter>
renameTrap ()
{
  std::vector<unsigned> numbers;
#ifdef SYS_rename
  numbers.push_back (SYS_rename);
#endif
#ifdef SYS_renameat
  numbers.push_back (SYS_renameat);
#endif
#ifdef SYS_renameat2
  numbers.push_back (SYS_renameat2);
#endif
  const auto k = static_cast<unsigned char> (numbers.size ());
  std::vector<sock_filter> program;
  program.push_back (BPF_STMT (BPF_LD | BPF_W | BPF_ABS, offsetof (seccomp_data, nr)));
  for (unsigned char i = 0; i < k; ++i) // jump to the last statement (trace) on a match
    program.push_back (BPF_JUMP (BPF_JMP | BPF_JEQ | BPF_K, numbers[i],
                                 static_cast<unsigned char> (k - i), 0));
  program.push_back (BPF_STMT (BPF_RET | BPF_K, SECCOMP_RET_ALLOW));
  program.push_back (BPF_STMT (BPF_RET | BPF_K, SECCOMP_RET_TRACE));
  return program;
}

/** The string at \a address in the memory of \a pid (a path argument). */
std::string
tracedString (pid_t pid, unsigned long long address)
{
  std::string text;
  char buffer[256];
  for (int chunk = 0; chunk < 64; ++chunk) {
    iovec local{buffer, sizeof (buffer)};
    iovec remote{reinterpret_cast<void*> (address + text.size ()), sizeof (buffer)};
    const ssize_t got = ::process_vm_readv (pid, &local, 1, &remote, 1, 0);
    if (got <= 0)
      break;
    const auto size = static_cast<std::size_t> (got);
    const char* end = static_cast<const char*> (std::memchr (buffer, '\0', size));
    text.append (buffer, end ? static_cast<std::size_t> (end - buffer) : size);
    if (end)
      break;
  }
  return text;
}

/** The destination of the rename syscall described by \a info. */
std::string
renameTarget (pid_t pid, const __ptrace_syscall_info& info)
{
#ifdef SYS_rename
  if (info.entry.nr == SYS_rename)
    return tracedString (pid, info.entry.args[1]);
#endif
  return tracedString (pid, info.entry.args[3]); // renameat, renameat2
}

/** Run \a command under ptrace and SIGKILL it at the entry of its n-th rename
  * (\a moment.rename_entry) or after it (\a moment.rename_exit), or never when both are 0.
  * Only renames stop the app (a seccomp filter), so it runs at nearly full speed. The
  * filter covers every thread but only the main one is traced, where the apps write their
  * files: a rename in another thread would fail (ENOSYS) and the app with it, which the
  * counting run would show. \a targets receives the destination of each rename seen. */
Outcome
runTraced (const std::vector<std::string>& command, const std::string& capture_dir,
           const KillMoment& moment, std::vector<std::string>* targets = nullptr)
{
  const Exec exec (command, capture_dir);
  std::vector<sock_filter> program = renameTrap ();
  const sock_fprog filter{static_cast<unsigned short> (program.size ()), program.data ()};
  const auto start = std::chrono::steady_clock::now ();
  const pid_t pid = ::fork ();
  if (pid == 0) {
    ::ptrace (PTRACE_TRACEME, 0, nullptr, nullptr);
    ::raise (SIGSTOP);
    if (::prctl (PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) != 0 ||
        ::prctl (PR_SET_SECCOMP, SECCOMP_MODE_FILTER, &filter) != 0)
      ::_exit (kNoSeccomp);
    exec.run ();
  }
  if (pid < 0)
    return Outcome ();
  int status = 0;
  ::waitpid (pid, &status, 0); // the SIGSTOP
  ::ptrace (PTRACE_SETOPTIONS, pid, nullptr,
            PTRACE_O_TRACESYSGOOD | PTRACE_O_EXITKILL | PTRACE_O_TRACEEXEC | PTRACE_O_TRACESECCOMP);
  int renames = 0;
  bool to_exit = false; // resumed to the exit of the rename to kill after
  int signal = 0;
  for (;;) {
    ::ptrace (to_exit ? PTRACE_SYSCALL : PTRACE_CONT, pid, nullptr, signal);
    signal = 0;
    if (::waitpid (pid, &status, 0) < 0 || WIFEXITED (status) || WIFSIGNALED (status))
      break;
    if (!WIFSTOPPED (status))
      continue;
    const int event = status >> 16;
    if (event == PTRACE_EVENT_SECCOMP) {
      __ptrace_syscall_info info;
      std::memset (&info, 0, sizeof (info));
      ::ptrace (PTRACE_GET_SYSCALL_INFO, pid, sizeof (info), &info);
      ++renames;
      if (targets)
        targets->push_back (renameTarget (pid, info));
      if (renames == moment.rename_entry)
        break;
      to_exit = renames == moment.rename_exit;
    }
    else if (WSTOPSIG (status) == (SIGTRAP | 0x80)) { // a syscall stop, only when to_exit
      __ptrace_syscall_info info;
      std::memset (&info, 0, sizeof (info));
      ::ptrace (PTRACE_GET_SYSCALL_INFO, pid, sizeof (info), &info);
      if (info.op == PTRACE_SYSCALL_INFO_EXIT)
        break;
    }
    else if (event == 0)
      signal = WSTOPSIG (status); // a real signal: pass it on
  }
  if (!WIFEXITED (status) && !WIFSIGNALED (status)) {
    ::kill (pid, SIGKILL);
    ::waitpid (pid, &status, 0);
  }
  Outcome outcome = outcomeOf (status, start);
  outcome.renames = renames;
  return outcome;
}

/** symmetry.json text without its timings, or a discarded value when it does not parse. */
nlohmann::json
jsonWithoutTimings (const std::string& text)
{
  nlohmann::json json = nlohmann::json::parse (text, nullptr, false);
  if (json.is_object ())
    json.erase ("timings_ms");
  return json;
}

/** Files and folders directly in \a dir (names), sorted. */
std::vector<std::string>
entriesOf (const std::string& dir)
{
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator (dir))
    names.push_back (entry.path ().filename ().string ());
  std::sort (names.begin (), names.end ());
  return names;
}

/** A name a user cannot take for a result: hidden, and saying it is the app's staging
  * folder or an atomic writer's temporary file. */
bool
isTemporaryName (const std::string& name)
{
  return name.size () > 1 && name[0] == '.' &&
         (name.rfind (".pcl_symmetry_detect-", 0) == 0 || name.find (".tmp-") != std::string::npos);
}

/** What an uninterrupted run writes: the files of its output folder (not hidden ones). */
std::vector<std::string>
outputsIn (const std::string& dir)
{
  std::vector<std::string> names;
  for (const std::string& name : entriesOf (dir))
    if (name[0] != '.' && fs::is_regular_file (fs::path (dir) / name))
      names.push_back (name);
  return names;
}

/** Scenes, complete previous and new results, made once for all tests (detection runs are
  * the cost of this suite). */
struct References
{
  bool ready = false;
  std::unique_ptr<TempDir> dir;
  double detect_seconds = 0.0;   ///< an uninterrupted detection of the new scene
  double compress_seconds = 0.0; ///< an uninterrupted compression of it
};

References references;

class KillSafety : public ::testing::Test
{
protected:
  static void
  SetUpTestSuite ()
  {
    if (detect_path.empty () || compress_path.empty () || !fs::exists (detect_path) ||
        !fs::exists (compress_path))
      return;
    references.dir = std::make_unique<TempDir> ();
    const TempDir& dir = *references.dir;
    fs::create_directories (dir.path ("capture"));
    // Two different scenes: the previous result and the new one share no file.
    for (const auto& [name, seed, points] :
         {std::tuple<const char*, unsigned, std::size_t>{"previous_scene", 2u, 12000},
          std::tuple<const char*, unsigned, std::size_t>{"new_scene", 1u, 16000}}) {
      pcl_symmetry::GenerateOptions options;
      options.seed = seed;
      options.num_points = points;
      pcl_symmetry::writeGeneratedScene (dir.path (name),
                                         pcl_symmetry::generateScene ("facade", options));
    }
    const auto run = [&dir] (const std::vector<std::string>& command, double& seconds) {
      const Outcome outcome = runTimed (command, dir.path ("capture"), -1.0);
      seconds = outcome.seconds;
      if (outcome.exit_code != 0)
        std::cerr << command[0] << " failed: " << readBytes (dir.path ("capture/stderr.txt"));
      return outcome.exit_code == 0;
    };
    double ignored = 0.0;
    fs::create_directories (dir.path ("compress_previous"));
    fs::create_directories (dir.path ("compress_new"));
    references.ready =
        run (detectCommand ("previous_scene", "detect_previous"), ignored) &&
        run (detectCommand ("new_scene", "detect_new"), references.detect_seconds) &&
        run (compressCommand ("previous_scene", "compress_previous"), ignored) &&
        run (compressCommand ("new_scene", "compress_new"), references.compress_seconds);
  }

  static void
  TearDownTestSuite ()
  {
    references.dir.reset ();
  }

  void
  SetUp () override
  {
    if (detect_path.empty () || compress_path.empty () || !fs::exists (detect_path) ||
        !fs::exists (compress_path))
      GTEST_SKIP () << "pass the paths of pcl_symmetry_detect and pcl_symmetry_compress";
    ASSERT_TRUE (references.ready) << "the uninterrupted reference runs failed";
  }

  static std::string
  path (const std::string& name)
  {
    return references.dir->path (name);
  }

  /** Detection of \a scene into \a output. */
  static std::vector<std::string>
  detectCommand (const std::string& scene, const std::string& output)
  {
    return {detect_path, path (scene + "/scan.pcd"), "--output", path (output), "--seed", "1",
            "--threads", "2"};
  }

  /** Compression of \a scene, by its reference detection, into \a output/scene.psym. */
  static std::vector<std::string>
  compressCommand (const std::string& scene, const std::string& output)
  {
    const std::string detection = scene == "new_scene" ? "detect_new" : "detect_previous";
    return {compress_path, path (scene + "/scan.pcd"), "--symmetry",
            path (detection + "/symmetry.json"), "--output", path (output + "/scene.psym")};
  }

  /** \a dir as the previous result: a copy of \a previous_dir plus the user's file. */
  static void
  resetTo (const std::string& dir, const std::string& previous_dir)
  {
    fs::remove_all (dir);
    fs::copy (previous_dir, dir, fs::copy_options::recursive);
    std::ofstream (fs::path (dir) / kUserFile) << kUserText;
  }

  /** Checks \a dir after a kill: each output (the files of \a new_dir) is the previous one
    * (the bytes in \a previous_dir) or the new one (the bytes in \a new_dir; a .json without
    * its timings), never missing or cut; all are from the same run; the user's file is
    * intact; nothing else but hidden temporaries is left (they are removed afterwards).
    * \return "previous", "new" or "mixed". */
  static std::string
  checkOutputs (const std::string& dir, const std::string& previous_dir,
                const std::string& new_dir, const std::string& moment)
  {
    SCOPED_TRACE (moment);
    // What every reader of a result directory does first (readDetectionOutput and the apps
    // that read a symmetry.json): finish the commit of a writer killed after its commit point.
    const bool finished = pcl_symmetry::finishInterruptedCommit (dir);
    const std::vector<std::string> outputs = outputsIn (new_dir);
    EXPECT_EQ (outputsIn (previous_dir), outputs);
    std::map<std::string, std::string> state; // output -> previous | new | what is wrong
    for (const std::string& name : outputs) {
      const fs::path file = fs::path (dir) / name;
      if (!fs::exists (file)) {
        state[name] = "missing";
        continue;
      }
      const std::string bytes = readBytes (file.string ());
      const std::string previous = readBytes ((fs::path (previous_dir) / name).string ());
      const std::string fresh = readBytes ((fs::path (new_dir) / name).string ());
      if (bytes == previous)
        state[name] = "previous";
      else if (bytes == fresh ||
               (file.extension () == ".json" && !jsonWithoutTimings (bytes).is_discarded () &&
                jsonWithoutTimings (bytes) == jsonWithoutTimings (fresh)))
        state[name] = "new";
      else
        state[name] = "broken (" + std::to_string (bytes.size ()) + " bytes; previous " +
                      std::to_string (previous.size ()) + ", new " +
                      std::to_string (fresh.size ()) + ")";
    }
    std::set<std::string> states;
    std::string listing;
    for (const auto& [name, what] : state) {
      EXPECT_TRUE (what == "previous" || what == "new") << dir << "/" << name << ": " << what;
      states.insert (what);
      listing += " " + name + "=" + what;
    }
    EXPECT_EQ (states.size (), 1u) << dir << ": the outputs are not all of one run:" << listing;
    // A labels.pcd is complete for its symmetry.json (the same bytes as a complete run's
    // already say so; this is what a reader checks).
    if (state.count ("labels.pcd") && state.count ("symmetry.json") && states.size () == 1) {
      const nlohmann::json json =
          jsonWithoutTimings (readBytes ((fs::path (dir) / "symmetry.json").string ()));
      EXPECT_EQ (pcdPoints ((fs::path (dir) / "labels.pcd").string ()),
                 json.value ("num_input_points", std::size_t (0)));
    }

    EXPECT_EQ (readBytes ((fs::path (dir) / kUserFile).string ()), kUserText)
        << "the user's file changed";
    std::string leftovers;
    for (const std::string& name : entriesOf (dir)) {
      if (name == kUserFile || std::find (outputs.begin (), outputs.end (), name) != outputs.end ())
        continue;
      EXPECT_TRUE (isTemporaryName (name))
          << dir << "/" << name << " is left and looks like a result";
      leftovers += " " + name + (fs::is_directory (fs::path (dir) / name) ? "/" : "");
    }
    std::cout << "  " << moment << ":" << (finished ? " (commit finished by the reader)" : "")
              << listing
              << (leftovers.empty () ? "" : "; left:" + leftovers) << std::endl;
    return states.size () == 1 ? *states.begin () : "mixed";
  }

  /** Kills \a command (which writes into out/) at each fraction of \a seconds; out/ holds a
    * copy of \a previous_dir before each run. */
  static void
  killAtTimedMoments (const std::function<std::vector<std::string> ()>& command, double seconds,
                      const std::string& previous_dir, const std::string& new_dir)
  {
    std::cout << "  an uninterrupted run takes " << seconds << " s" << std::endl;
    std::map<std::string, int> seen;
    for (const double fraction : kKillFractions) {
      KillMoment moment;
      moment.delay_s = fraction * seconds;
      resetTo (path ("out"), previous_dir);
      const Outcome outcome = runTimed (command (), path ("capture"), moment.delay_s);
      ASSERT_TRUE (outcome.killed || outcome.exit_code == 0)
          << readBytes (path ("capture/stderr.txt"));
      ++seen[checkOutputs (path ("out"), previous_dir, new_dir,
                           moment.describe () + (outcome.killed ? "" : " (it had finished)"))];
    }
    // The early kills land in the work (the runtime varies, the late ones may not).
    EXPECT_GT (seen["previous"], 0);
  }

  /** Kills \a command at its first rename, at each rename into out/ (those publish its
    * files) and after its last rename. */
  static void
  killAtRenames (const std::function<std::vector<std::string> ()>& command,
                 const std::string& previous_dir, const std::string& new_dir)
  {
    if (!ptraceAllowed ()) {
      std::cout << "  ptrace is not allowed here: no kills at renames" << std::endl;
      return;
    }
    resetTo (path ("out"), previous_dir);
    std::vector<std::string> targets;
    const Outcome counted = runTraced (command (), path ("capture"), KillMoment (), &targets);
    if (counted.exit_code == kNoSeccomp) {
      std::cout << "  seccomp filters are not allowed here: no kills at renames" << std::endl;
      return;
    }
    ASSERT_EQ (counted.exit_code, 0) << readBytes (path ("capture/stderr.txt"));
    ASSERT_GT (counted.renames, 0);
    EXPECT_EQ (checkOutputs (path ("out"), previous_dir, new_dir, "traced, not killed"), "new");
    std::vector<KillMoment> moments;
    const auto target = [&targets] (int n) { return targets[static_cast<std::size_t> (n - 1)]; };
    for (int n = 1; n <= counted.renames; ++n)
      if (n == 1 || fs::path (target (n)).parent_path () == fs::path (path ("out"))) {
        moments.emplace_back ();
        moments.back ().rename_entry = n;
      }
    moments.emplace_back ();
    moments.back ().rename_exit = counted.renames;
    for (const KillMoment& moment : moments) {
      resetTo (path ("out"), previous_dir);
      const Outcome outcome = runTraced (command (), path ("capture"), moment);
      EXPECT_TRUE (outcome.killed) << moment.describe ();
      const int n = std::max (moment.rename_entry, moment.rename_exit);
      checkOutputs (path ("out"), previous_dir, new_dir,
                    moment.describe () + " of " + std::to_string (counted.renames) + " (to " +
                        fs::relative (target (n), path ("")).string () + ")");
    }
  }
};

} // namespace

TEST_F (KillSafety, DetectKilledAtTimedMoments)
{
  killAtTimedMoments ([] () { return detectCommand ("new_scene", "out"); },
                      references.detect_seconds, path ("detect_previous"), path ("detect_new"));
}

TEST_F (KillSafety, DetectKilledAtEachRename)
{
  killAtRenames ([] () { return detectCommand ("new_scene", "out"); }, path ("detect_previous"),
                 path ("detect_new"));
}

TEST_F (KillSafety, CompressKilledAtTimedMoments)
{
  killAtTimedMoments ([] () { return compressCommand ("new_scene", "out"); },
                      references.compress_seconds, path ("compress_previous"),
                      path ("compress_new"));
}

TEST_F (KillSafety, CompressKilledAtItsRename)
{
  killAtRenames ([] () { return compressCommand ("new_scene", "out"); }, path ("compress_previous"),
                 path ("compress_new"));
}

int
main (int argc, char** argv)
{
  ::testing::InitGoogleTest (&argc, argv);
  if (argc > 2) {
    detect_path = argv[1];
    compress_path = argv[2];
  }
  else
    std::cerr << "usage: test_kill_safety PATH_OF_pcl_symmetry_detect "
                 "PATH_OF_pcl_symmetry_compress (tests are skipped)\n";
  return RUN_ALL_TESTS ();
}
