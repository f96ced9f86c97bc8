#pragma once
// Numbers read from text the same way under every locale: strtod and std::stod follow
// LC_NUMERIC, so under de_DE a library's setlocale would read "0.5" as 0. std::from_chars does
// not.
#include <optional>
#include <string_view>

namespace defvol {

/// The number `text` spells, blanks around it allowed, a leading '+' too; "nan" and "inf" as
/// themselves, and a magnitude beyond a double (1e999) as ±inf. nullopt when it is not one
/// number.
std::optional<double> parseNumber(std::string_view text);

}  // namespace defvol
