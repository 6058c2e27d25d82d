#pragma once

/** \file output_staging.h  The outputs of one app run written together: staged in a hidden
  * folder inside the output directory, then committed with one rename
  * (commitStagedOutputs, pcl_symmetry/io/output_commit.h), so that the directory holds the
  * complete previous result or the complete new one, also when the run is killed. Used by
  * pcl_symmetry_detect and pcl_symmetry_mesh. */

#include <pcl_symmetry/common/errors.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace pcl_symmetry {
namespace apps {

/** \throws pcl_symmetry::OutputError when something is in the way of an output file \a names
  * (relative paths) in \a dir: a directory of that name, or a file where its folder goes. */
void
checkOutputTargets (const std::string& dir, const std::vector<std::string>& names);

/** All outputs of a run: written into DIR/.<app>-XXXXXX/, moved into DIR by commit (); on
  * destruction without commit the staging folder, and the directory the run created (if
  * any), are removed. The staging folder is locked (flock) while the run lives; a later run
  * removes those of killed runs. */
class OutputStaging
{
public:
  /** \param[in] dir the output directory (created when missing)
    * \param[in] created_root the topmost directory this run is about to create
    *   (checkOutputDirectory ()), removed on failure; empty when \a dir exists
    * \param[in] app the app's name, which names the staging folder
    * \throws pcl_symmetry::OutputError when \a dir cannot be prepared. */
  OutputStaging (std::string dir, std::filesystem::path created_root, const std::string& app);
  ~OutputStaging ();
  OutputStaging (const OutputStaging&) = delete;
  OutputStaging&
  operator= (const OutputStaging&) = delete;

  /** \return where to write \a name (a path relative to DIR) before the commit. */
  std::string
  path (const std::string& name) const
  {
    return (staging_ / name).string ();
  }

  /** Run \a write_files, naming DIR instead of the staging folder in its errors. */
  template <typename Write>
  void
  write (Write&& write_files) const
  {
    try {
      write_files ();
    }
    catch (const pcl_symmetry::OutputError& e) {
      throw pcl_symmetry::OutputError (unstaged (e.what ()));
    }
    catch (const std::invalid_argument& e) {
      throw std::invalid_argument (unstaged (e.what ()));
    }
  }

  /** Replace the result in DIR by the staged files \a names, all together (one rename is the
    * commit point; a reader finishes a commit this process did not live to finish).
    * \throws pcl_symmetry::OutputError naming the file that cannot be moved. */
  void
  commit (const std::vector<std::string>& names);

private:
  std::string
  unstaged (std::string message) const;

  void
  removeStaleStagingFolders () const;

  void
  discard ();

  std::string dir_;
  std::filesystem::path created_root_;
  std::string prefix_;
  std::filesystem::path staging_;
  int lock_ = -1;
  bool committed_ = false;
};

} // namespace apps
} // namespace pcl_symmetry
