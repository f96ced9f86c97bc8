#include "core/parse_number.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <system_error>

namespace defvol {

std::optional<double> parseNumber(std::string_view text) {
  const auto blank = [](char c) { return c == ' ' || c == '\t'; };
  while (!text.empty() && blank(text.front()))
    text.remove_prefix(1);
  while (!text.empty() && blank(text.back()))
    text.remove_suffix(1);
  if (!text.empty() && text.front() == '+')
    text.remove_prefix(1);
  if (text.empty())
    return std::nullopt;
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (end != text.data() + text.size())
    return std::nullopt;
  if (ec == std::errc::result_out_of_range) {
    // Too large or too small: from_chars leaves value alone. Which one decides the answer.
    const bool negative = text.front() == '-';
    const bool tiny = text.find_first_of("eE") != std::string_view::npos &&
                      text[text.find_first_of("eE") + 1] == '-';
    return tiny ? 0.0 : (negative ? -1.0 : 1.0) * std::numeric_limits<double>::infinity();
  }
  if (ec != std::errc())
    return std::nullopt;
  return value;
}

}  // namespace defvol
