#pragma once

/** \file text_document.h  (private) Reading a small text document (a JSON file) whole, with
  * the one-line errors every reader of the library gives. */

#include <string>

namespace pcl_symmetry {
namespace detail {

/** \brief The whole contents of the text file \a path.
  * \param[in] expected what the file should be, for the directory error ("a JSON config file")
  * \param[in] expected_contents what it should hold, for the empty-file error ("a JSON object
  *   of parameters")
  * \throws InputError "<path>: cannot open (<reason>)", "<path>: is a directory, expected
  *   <expected>", "<path>: read error", "<path>: file is empty, expected <expected_contents>". */
std::string
readTextDocument (const std::string& path, const std::string& expected,
                  const std::string& expected_contents);

} // namespace detail
} // namespace pcl_symmetry
