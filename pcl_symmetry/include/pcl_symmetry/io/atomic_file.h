#pragma once

#include <pcl_symmetry/exports.h>

#include <functional>
#include <string>

namespace pcl_symmetry {

/** \brief Write \a path atomically: \a write_to is called with a temporary path in the same
  * directory; when it returns normally the temporary file is renamed onto \a path, otherwise
  * (or when it throws) the temporary file is removed and \a path is left as it was.
  *
  * \param[in] write_to writes the complete file to the path it is given; returns false (or
  *            throws) on failure.
  * \throws OutputError naming \a path when writing or renaming fails; exceptions from
  *         \a write_to are rethrown after clean-up. */
PCL_SYMMETRY_EXPORT void
writeFileAtomically (const std::string& path,
                     const std::function<bool (const std::string& temporary_path)>& write_to);

/** \brief Remove the temporary files of the writeFileAtomically () calls in progress (their
  * targets are left as they were). Async-signal-safe: an app's SIGINT handler calls it before
  * _exit (), so that Ctrl-C leaves no partial file behind. */
PCL_SYMMETRY_EXPORT void
removePendingTemporaryFiles () noexcept;

/** \brief Atomically write \a contents (bytes) to \a path. \throws OutputError. */
PCL_SYMMETRY_EXPORT void
writeTextFileAtomically (const std::string& path, const std::string& contents);

/** \brief Make \a dir usable as an output directory: create it (and parents) when missing.
  * \throws OutputError when it exists as a file, cannot be created or is not writable. */
PCL_SYMMETRY_EXPORT void
prepareOutputDirectory (const std::string& dir);

/** \brief Refuse to write \a output when it is the same file as \a input (after resolving
  * links and relative paths). \throws OutputError "<output>: would overwrite the input". */
PCL_SYMMETRY_EXPORT void
checkNotSameFile (const std::string& input, const std::string& output);

} // namespace pcl_symmetry
