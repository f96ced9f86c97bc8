// render/ordered_png_writer.h: the bytes do not depend on the number of encoder threads, files
// appear in queue order, and an error or a cancel leaves a prefix of the queue on disk, never a
// file after it nor a temporary.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "render/ordered_png_writer.h"
#include "render/png_io.h"
#include "tests/scratch_files.h"

namespace {

using namespace defvol;
using namespace defvol::render;
namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  return test::scratchDir("png_writer", name);
}
using test::slurp;

/// Image k of a sequence: a pattern that changes with k, translucent when k is odd, so both
/// the RGB and the RGBA encodings are covered.
Image patternImage(int k) {
  Image im(64 + 8 * (k % 3), 48);
  for (int y = 0; y < im.height; ++y) {
    for (int x = 0; x < im.width; ++x)
      im.set(x, y,
             {std::uint8_t(x * 3 + k * 17), std::uint8_t((x ^ y) + k), std::uint8_t(y * 5),
              std::uint8_t(k % 2 ? 128 + (x & 63) : 255)});
  }
  return im;
}

std::string frameName(int k) {
  return "f" + std::to_string(100 + k) + ".png";
}

/// The files in dir, by name.
std::vector<std::string> filesIn(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(OrderedPngWriter, TheBytesAreEncodePngsWhateverTheNumberOfThreads) {
  constexpr int kImages = 9;
  PngOptions png;
  png.compression = 2;
  for (const int threads : {0, 1, 2, 4}) {
    const fs::path dir = scratch("threads_" + std::to_string(threads));
    OrderedPngWriter writer(threads, png);
    EXPECT_EQ(writer.threads(), threads);
    for (int k = 0; k < kImages; ++k)
      ASSERT_TRUE(writer.push((dir / frameName(k)).string(), patternImage(k)).ok());
    ASSERT_TRUE(writer.finish().ok());
    for (int k = 0; k < kImages; ++k) {
      const std::string expected = encodePng(patternImage(k), png).value();
      EXPECT_EQ(slurp(dir / frameName(k)), expected) << threads << " threads, image " << k;
    }
    EXPECT_EQ(filesIn(dir).size(), size_t(kImages)) << "a temporary left behind";
  }
}

// A folder in the way of file 3 (with a file inside, so it cannot be replaced): the error names
// it, files 0-2 are written, none after it, whatever was queued behind it.
TEST(OrderedPngWriter, AFileThatCannotBeWrittenEndsTheFilesThere) {
  for (const int threads : {0, 2}) {
    const fs::path dir = scratch("blocked_" + std::to_string(threads));
    fs::create_directories(dir / frameName(3));
    std::ofstream(dir / frameName(3) / "keep") << "x";
    OrderedPngWriter writer(threads, PngOptions{});
    Status first_error = Ok{};
    for (int k = 0; k < 8 && first_error.ok(); ++k)
      first_error = writer.push((dir / frameName(k)).string(), patternImage(k));
    const Status done = writer.finish();
    ASSERT_FALSE(done.ok());
    EXPECT_NE(done.error().message.find(frameName(3)), std::string::npos) << done.error().message;
    EXPECT_NE(done.error().message.find("directory"), std::string::npos) << done.error().message;
    EXPECT_EQ(filesIn(dir),
              (std::vector<std::string>{frameName(0), frameName(1), frameName(2), frameName(3)}))
        << threads << " threads";
    EXPECT_FALSE(writer.push((dir / frameName(9)).string(), patternImage(9)).ok());
  }
}

// Cancelled midway: the files written are the first few, whole; nothing appears afterwards and
// later pushes fail.
TEST(OrderedPngWriter, CancelLeavesAPrefixAndNothingAfter) {
  const fs::path dir = scratch("cancel");
  OrderedPngWriter writer(2, PngOptions{});
  for (int k = 0; k < 6; ++k)
    ASSERT_TRUE(writer.push((dir / frameName(k)).string(), patternImage(k)).ok());
  writer.cancel();
  const std::vector<std::string> left = filesIn(dir);
  ASSERT_LE(left.size(), 6u);
  for (size_t k = 0; k < left.size(); ++k) {
    EXPECT_EQ(left[k], frameName(int(k)));
    EXPECT_EQ(slurp(dir / left[k]), encodePng(patternImage(int(k))).value());
  }
  usleep(50000);
  EXPECT_EQ(filesIn(dir), left) << "a file appeared after cancel() returned";
  EXPECT_FALSE(writer.push((dir / frameName(7)).string(), patternImage(7)).ok());
  EXPECT_FALSE(writer.finish().ok());
}

// A written image's buffer comes back for the next frame to be drawn into.
TEST(OrderedPngWriter, WrittenBuffersAreRecycled) {
  const fs::path dir = scratch("spares");
  OrderedPngWriter writer(1, PngOptions{});
  EXPECT_TRUE(writer.spare().rgba.empty());
  const Image im = patternImage(0);
  ASSERT_TRUE(writer.push((dir / frameName(0)).string(), im).ok());
  ASSERT_TRUE(writer.finish().ok());
  EXPECT_EQ(writer.spare().rgba.size(), im.rgba.size());
}

}  // namespace
