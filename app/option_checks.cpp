#include "app/option_checks.h"

#include <fmt/core.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <optional>

#include "core/parse_number.h"
#include "planning/configuration.h"

namespace defvol::app {

namespace {

std::string formatBound(double v) {
  return fmt::format("{:g}", v);
}

}  // namespace

CLI::Validator finiteNumber() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const std::optional<double> v = parseNumber(text);
        if (v && std::isfinite(*v))
          return {};
        return "expected a finite number, got '" + text + "'";
      },
      "NUMBER");
}

CLI::Validator finiteRange(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        const std::optional<double> v = parseNumber(text);
        if (v && std::isfinite(*v) && *v >= lo && *v <= hi)
          return {};
        return "expected a finite number from " + formatBound(lo) + " to " + formatBound(hi) +
               ", got '" + text + "'";
      },
      "NUMBER in [" + formatBound(lo) + ", " + formatBound(hi) + "]");
}

CLI::Validator seedRange() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::uint64_t value = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (text.empty() || ec != std::errc() || end != text.data() + text.size() ||
            !validSeed(value))
          return std::string("a seed is ") + kSeedRule + ", got '" + text + "'";
        return {};
      },
      "SEED in [1, 2^62]");
}

Status benchSeedsFit(std::uint64_t first, long long runs) {
  const std::uint64_t last = first + static_cast<std::uint64_t>(runs - 1);
  if (validSeed(first) && runs >= 1 && last >= first && validSeed(last))
    return Ok{};
  return Error{fmt::format(
      "--seed {} with --runs {} would use seeds up to {}, and a seed is {}; a smaller --seed or "
      "fewer --runs",
      first, runs, last, kSeedRule)};
}

CLI::Validator timeLimitRange() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double value = 0.0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (text.empty() || ec != std::errc() || end != text.data() + text.size() ||
            !std::isfinite(value) || value <= 0.0 || value > kMaxTimeLimit)
          return "a time limit is a number of seconds greater than 0 and at most 1e7, got '" +
                 text + "'";
        return {};
      },
      "SECONDS in (0, 1e7]");
}

}  // namespace defvol::app
