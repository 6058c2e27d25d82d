#include "text_parsing.h"

#include <pcl_symmetry/common/errors.h>

#include <charconv>
#include <cmath>
#include <system_error>

namespace pcl_symmetry {
namespace detail {

namespace {

bool
isSpace (char c)
{
  return (c == ' ' || c == '\t' || c == '\v' || c == '\f' || c == '\r' || c == '\n');
}

std::string_view
stripSign (std::string_view token)
{
  // std::from_chars rejects a leading '+'; files written by printf ("%+f") have one.
  if (token.size () > 1 && token[0] == '+' && token[1] != '-' && token[1] != '+')
    token.remove_prefix (1);
  return (token);
}

} // namespace

bool
LineReader::next (std::string_view& line)
{
  if (pos_ >= text_.size ())
    return (false);
  std::size_t end = pos_;
  while (end < text_.size () && text_[end] != '\n' && text_[end] != '\r')
    ++end;
  line = text_.substr (pos_, end - pos_);
  if (end < text_.size ())
  {
    if (text_[end] == '\r' && end + 1 < text_.size () && text_[end + 1] == '\n')
      ++end;
    ++end;
  }
  pos_ = end;
  ++line_number_;
  return (true);
}

bool
nextLfLine (std::string_view text, std::size_t& pos, std::string_view& line)
{
  if (pos >= text.size ())
    return (false);
  std::size_t end = text.find ('\n', pos);
  const std::size_t next = end == std::string_view::npos ? text.size () : end + 1;
  if (end == std::string_view::npos)
    end = text.size ();
  line = text.substr (pos, end - pos);
  if (!line.empty () && line.back () == '\r')
    line.remove_suffix (1);
  pos = next;
  return (true);
}

std::string_view
stripComment (std::string_view line, char marker)
{
  const std::size_t comment = line.find (marker);
  if (comment != std::string_view::npos)
    line = line.substr (0, comment);
  while (!line.empty () && isSpace (line.front ()))
    line.remove_prefix (1);
  while (!line.empty () && isSpace (line.back ()))
    line.remove_suffix (1);
  return (line);
}

void
splitTokens (std::string_view line, std::vector<std::string_view>& tokens, bool comma_separates)
{
  tokens.clear ();
  std::size_t i = 0;
  const auto separates = [comma_separates] (char c) {
    return (isSpace (c) || (comma_separates && c == ','));
  };
  while (i < line.size ())
  {
    while (i < line.size () && separates (line[i]))
      ++i;
    const std::size_t begin = i;
    while (i < line.size () && !separates (line[i]))
      ++i;
    if (i > begin)
      tokens.push_back (line.substr (begin, i - begin));
  }
}

NumberStatus
parseDouble (std::string_view token, double& value)
{
  token = stripSign (token);
  if (token.empty ())
    return (NumberStatus::not_a_number);
  const char* const end = token.data () + token.size ();
  const auto result = std::from_chars (token.data (), end, value, std::chars_format::general);
  if (result.ec == std::errc::result_out_of_range && result.ptr == end)
    return (NumberStatus::out_of_range);
  if (result.ec != std::errc () || result.ptr != end)
    return (NumberStatus::not_a_number);
  if (!std::isfinite (value))
    return (NumberStatus::not_finite);
  return (NumberStatus::ok);
}

NumberStatus
parseInteger (std::string_view token, long long& value)
{
  token = stripSign (token);
  if (token.empty ())
    return (NumberStatus::not_a_number);
  const char* const end = token.data () + token.size ();
  const auto result = std::from_chars (token.data (), end, value, 10);
  if (result.ec == std::errc::result_out_of_range && result.ptr == end)
    return (NumberStatus::out_of_range);
  if (result.ec != std::errc () || result.ptr != end)
    return (NumberStatus::not_a_number);
  return (NumberStatus::ok);
}

std::string
quoteToken (std::string_view token)
{
  constexpr std::size_t max_length = 24;
  std::string quoted = "'";
  for (std::size_t i = 0; i < token.size () && i < max_length; ++i)
  {
    const auto c = static_cast<unsigned char> (token[i]);
    quoted += (c >= 0x20 && c < 0x7f) ? static_cast<char> (c) : '?';
  }
  if (token.size () > max_length)
    quoted += "...";
  quoted += "'";
  return (quoted);
}

void
throwAtLine (const std::string& source, std::size_t line, const std::string& what)
{
  throw InputError (source + ": line " + std::to_string (line) + ": " + what);
}

void
throwBadNumber (NumberStatus status, std::string_view token, const std::string& source,
                std::size_t line, const std::string& what)
{
  switch (status)
  {
  case NumberStatus::not_finite:
    throwAtLine (source, line, what + " " + quoteToken (token) + " is not a finite number");
  case NumberStatus::out_of_range:
    throwAtLine (source, line, what + " " + quoteToken (token) + " is out of range");
  default:
    throwAtLine (source, line, what + " " + quoteToken (token) + " is not a number");
  }
}

long long
requireInteger (std::string_view token, const std::string& source, std::size_t line,
                const std::string& what, long long min_value, long long max_value)
{
  long long value = 0;
  const NumberStatus status = parseInteger (token, value);
  if (status == NumberStatus::not_a_number)
    throwAtLine (source, line, what + " " + quoteToken (token) + " is not an integer");
  if (status != NumberStatus::ok || value < min_value || value > max_value)
    throwAtLine (source, line,
                 what + " " + quoteToken (token) + " is out of range [" +
                   std::to_string (min_value) + ", " + std::to_string (max_value) + "]");
  return (value);
}

} // namespace detail
} // namespace pcl_symmetry
