#pragma once

/** \file output_commit.h  Replacing several output files of a directory together, so that a
  * reader finds either the complete previous result or the complete new one, even when the
  * writer is killed midway (SIGKILL, power loss).
  *
  * A writer stages every file in a folder inside DIR (same file system), then calls
  * commitStagedOutputs (): the staging folder is renamed to DIR/.pcl_symmetry-commit in one
  * step, the commit point, and its files are then moved over the old ones. A writer killed
  * after the commit point leaves that folder behind; finishInterruptedCommit () completes the
  * moves, and every reader of a result directory (readDetectionOutput (), the apps that read a
  * symmetry.json beside its labels.pcd) calls it before reading. Before the commit point the
  * directory holds the previous result untouched. */

#include <pcl_symmetry/exports.h>

#include <string>

namespace pcl_symmetry {

/** The name of the folder of a commit in progress inside an output directory. */
constexpr const char* kCommitFolder = ".pcl_symmetry-commit";

/** \brief Move every file staged under \a staging (a folder directly inside \a dir) to the
  * same relative path in \a dir, replacing older files, as one commit: first a commit an
  * earlier killed writer left is finished, then \a staging becomes DIR/.pcl_symmetry-commit
  * (one rename), then its files are moved and the folder removed.
  * \throws OutputError naming the directory or the file that cannot be moved. */
PCL_SYMMETRY_EXPORT void
commitStagedOutputs (const std::string& dir, const std::string& staging);

/** \brief Finish the commit a killed writer left in \a dir (DIR/.pcl_symmetry-commit): move
  * its files into place and remove it. Safe to repeat; a kill during it leaves the rest to
  * the next call. \return true when there was one.
  * \throws OutputError naming the file that cannot be moved (e.g. a read-only directory). */
PCL_SYMMETRY_EXPORT bool
finishInterruptedCommit (const std::string& dir);

/** \brief What a reader of the result directory \a dir calls first: finishInterruptedCommit ()
  * with the error of a reader. \throws InputError "<dir>: holds an interrupted write that
  * cannot be finished: ..." (e.g. a read-only copy of a killed run's directory). */
PCL_SYMMETRY_EXPORT void
finishInterruptedCommitBeforeReading (const std::string& dir);

} // namespace pcl_symmetry
