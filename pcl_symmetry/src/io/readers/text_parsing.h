#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace pcl_symmetry {
namespace detail {

/** \brief Iterate over the lines of an in-memory text file. Lines end with "\n", "\r\n" or a
  * lone "\r"; the end-of-line characters are not part of the line. Line numbers are 1-based.
  * A UTF-8 byte order mark at the start of the text is skipped.
  */
class LineReader
{
public:
  explicit LineReader (std::string_view text) : text_ (text)
  {
    if (text_.substr (0, 3) == "\xEF\xBB\xBF")
      pos_ = 3;
  }

  /** \brief Get the next line. \return false at the end of the text. */
  bool
  next (std::string_view& line);

  /** \return the 1-based number of the line last returned by next (), 0 before the first. */
  std::size_t
  lineNumber () const
  {
    return (line_number_);
  }

  /** \return true when every byte has been returned. */
  bool
  atEnd () const
  {
    return (pos_ >= text_.size ());
  }

private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t line_number_ = 0;
};

/** \brief Get the '\n'-terminated line that starts at byte \a pos of \a text, without its
  * "\n" or "\r\n", and move \a pos past it: for headers followed by binary data, where the
  * header's byte length must be exact. \return false when \a pos is at the end. */
bool
nextLfLine (std::string_view text, std::size_t& pos, std::string_view& line);

/** \brief Cut \a line at the first \a marker (a comment) and trim spaces, tabs and other
  * ASCII whitespace from both ends. */
std::string_view
stripComment (std::string_view line, char marker);

/** \brief Split \a line into tokens separated by ASCII whitespace, and also by commas when
  * \a comma_separates. \a tokens is cleared first (its capacity is reused). */
void
splitTokens (std::string_view line, std::vector<std::string_view>& tokens,
             bool comma_separates = false);

/** How parsing a number token went. */
enum class NumberStatus
{
  ok,
  not_a_number,
  not_finite,
  out_of_range
};

/** \brief Parse a whole token as a finite double, locale-independently (std::from_chars);
  * an optional leading '+' is accepted. "nan", "inf" and the like give not_finite. */
NumberStatus
parseDouble (std::string_view token, double& value);

/** \brief Parse a whole token as a decimal integer (optional sign). */
NumberStatus
parseInteger (std::string_view token, long long& value);

/** \brief A token made safe for a one-line message: at most 24 characters, control and
  * non-ASCII bytes replaced by '?', in single quotes. */
std::string
quoteToken (std::string_view token);

/** \brief Throw InputError "<source>: line <line>: <what>". */
[[noreturn]] void
throwAtLine (const std::string& source, std::size_t line, const std::string& what);

/** \brief Throw InputError "<source>: line <line>: <what> <token> is not a number" (or "is
  * not a finite number", "is out of range", as \a status says). */
[[noreturn]] void
throwBadNumber (NumberStatus status, std::string_view token, const std::string& source,
                std::size_t line, const std::string& what);

/** \brief Parse \a token as a finite double or throw as throwBadNumber () does. \a what is
  * a short description such as "x" or "vertex x". */
inline double
requireDouble (std::string_view token, const std::string& source, std::size_t line,
               const char* what)
{
  double value = 0.0;
  const NumberStatus status = parseDouble (token, value);
  if (status != NumberStatus::ok)
    throwBadNumber (status, token, source, line, what);
  return (value);
}

/** \brief Parse \a token as an integer in [min_value, max_value] or throw InputError naming
  * the line and \a what. */
long long
requireInteger (std::string_view token, const std::string& source, std::size_t line,
                const std::string& what, long long min_value, long long max_value);

} // namespace detail
} // namespace pcl_symmetry
