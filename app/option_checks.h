#pragma once
// Validators for the command line's numbers. CLI11's own (Range, PositiveNumber) compare with <
// and >, which NaN passes, and read "-1" into an unsigned seed as 2^64 - 1: these read the text
// themselves and refuse both, saying what range is expected.
#include <CLI/CLI.hpp>
#include <cstdint>

#include "core/result.h"

namespace defvol::app {

/// Any finite number ("nan", "inf" and "1e999" refused; the option's own checks do the rest).
CLI::Validator finiteNumber();

/// A finite number in [lo, hi] ("nan", "inf" and "1e999" refused).
CLI::Validator finiteRange(double lo, double hi);

/// `--seed`: a whole number from 1 to 2^62 in digits, the rule every seed follows
/// (planning/configuration.h: kMaxSeed, kSeedRule), from the command line, YAML or Python.
CLI::Validator seedRange();

/// `--seed FIRST --runs R` of the benchmarks: every seed they use, FIRST … FIRST + R − 1, by the
/// same rule; an error naming both options otherwise.
Status benchSeedsFit(std::uint64_t first, long long runs);

/// `--time-limit`: finite seconds in (0, 1e7], as a scenario's planner.time_limit (CLI11's
/// PositiveNumber lets NaN through, and the plan would never stop).
CLI::Validator timeLimitRange();

}  // namespace defvol::app
