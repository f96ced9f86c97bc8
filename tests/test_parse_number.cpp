// Numbers from text (CLI lists, OBJ vertices, COLLADA units) read alike under every locale.
#include <gtest/gtest.h>

#include <clocale>
#include <cmath>

#include "core/parse_number.h"

namespace defvol {
namespace {

TEST(ParseNumber, ReadsWholeNumbersOnlyAndSaysWhatIsNotFinite) {
  EXPECT_EQ(parseNumber("0.5"), 0.5);
  EXPECT_EQ(parseNumber(" -2.5e-3\t"), -2.5e-3);
  EXPECT_EQ(parseNumber("+7"), 7.0);
  EXPECT_TRUE(std::isnan(*parseNumber("nan")));
  EXPECT_EQ(parseNumber("1e999"), HUGE_VAL);
  EXPECT_EQ(parseNumber("-1e999"), -HUGE_VAL);
  EXPECT_EQ(parseNumber("1e-999"), 0.0);
  for (const char* bad : {"", " ", "0,5", "0.5x", "x", "--1", "1 2", "0x10"})
    EXPECT_FALSE(parseNumber(bad).has_value()) << "'" << bad << "'";
}

// strtod follows LC_NUMERIC: under de_DE it stops at the '.' of "0.5". parseNumber does not.
TEST(ParseNumber, IgnoresTheLocale) {
  if (!std::setlocale(LC_ALL, "de_DE.UTF-8"))
    GTEST_SKIP() << "no de_DE.UTF-8 locale here (tools/install-deps.sh generates it)";
  EXPECT_EQ(parseNumber("0.5"), 0.5);
  EXPECT_FALSE(parseNumber("0,5").has_value());
  std::setlocale(LC_ALL, "C");
}

}  // namespace
}  // namespace defvol
