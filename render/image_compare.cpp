#include "render/image_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

namespace defvol::render {

Result<ImageDifference> compareImages(const Image& a, const Image& b, int threshold) {
  if (a.empty() || b.empty())
    return Error{"an image is empty"};
  if (a.width != b.width || a.height != b.height) {
    return Error{"the images differ in size: " + std::to_string(a.width) + "x" +
                 std::to_string(a.height) + " and " + std::to_string(b.width) + "x" +
                 std::to_string(b.height) + " (render both at the same size)"};
  }
  ImageDifference d;
  d.threshold = threshold;
  const std::size_t n = std::size_t(a.width) * a.height;
  std::vector<std::uint8_t> per_pixel(n);
  double sum = 0.0, squared = 0.0;
  std::size_t over = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t* p = a.rgba.data() + 4 * i;
    const std::uint8_t* q = b.rgba.data() + 4 * i;
    int m = 0;
    for (int c = 0; c < 4; ++c) {
      const int e = std::abs(int(p[c]) - int(q[c]));
      m = std::max(m, e);
      if (c < 3)
        squared += double(e) * e;
    }
    per_pixel[i] = static_cast<std::uint8_t>(m);
    sum += m;
    d.max = std::max(d.max, m);
    over += m > threshold;
  }
  d.mean = sum / double(n);
  d.fraction_over = double(over) / double(n);
  const double mse = squared / (3.0 * double(n));
  d.psnr =
      mse > 0.0 ? 10.0 * std::log10(255.0 * 255.0 / mse) : std::numeric_limits<double>::infinity();

  d.diff = Image(a.width, a.height);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t* p = a.rgba.data() + 4 * i;
    std::uint8_t* o = d.diff.rgba.data() + 4 * i;
    const int grey = (p[0] * 77 + p[1] * 150 + p[2] * 29) / 256 / 3;
    const int m = per_pixel[i];
    if (m > threshold) {
      o[0] = 255, o[1] = 0, o[2] = 96;
    } else if (m > 0) {
      const int red = std::max(64, 255 * m / std::max(1, d.max));
      o[0] = static_cast<std::uint8_t>(std::max(grey, red));
      o[1] = o[2] = static_cast<std::uint8_t>(grey / 2);
    } else {
      o[0] = o[1] = o[2] = static_cast<std::uint8_t>(grey);
    }
    o[3] = 255;
  }
  return d;
}

}  // namespace defvol::render
