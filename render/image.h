#pragma once
// An RGBA8 image in memory, rows top to bottom (the order PNG stores and people read).
#include <cstdint>
#include <vector>

namespace defvol::render {

/// The image sizes defvol renders (render.width and height, --width, --height) [pixels].
constexpr int kMinImageSide = 16, kMaxImageSide = 8192;

struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  bool operator==(const Rgba& o) const { return r == o.r && g == o.g && b == o.b && a == o.a; }
  bool operator!=(const Rgba& o) const { return !(*this == o); }
};

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  ///< width × height × 4 bytes, row 0 at the top

  Image() = default;
  Image(int w, int h, Rgba fill = {}) : width(w), height(h), rgba(std::size_t(w) * h * 4) {
    for (std::size_t i = 0; i < rgba.size(); i += 4) {
      rgba[i] = fill.r;
      rgba[i + 1] = fill.g;
      rgba[i + 2] = fill.b;
      rgba[i + 3] = fill.a;
    }
  }
  bool empty() const { return width == 0 || height == 0; }
  std::uint8_t* pixel(int x, int y) { return rgba.data() + (std::size_t(y) * width + x) * 4; }
  const std::uint8_t* pixel(int x, int y) const {
    return rgba.data() + (std::size_t(y) * width + x) * 4;
  }
  Rgba at(int x, int y) const {
    const std::uint8_t* p = pixel(x, y);
    return {p[0], p[1], p[2], p[3]};
  }
  void set(int x, int y, Rgba c) {
    std::uint8_t* p = pixel(x, y);
    p[0] = c.r;
    p[1] = c.g;
    p[2] = c.b;
    p[3] = c.a;
  }
};

/// Copies src into dst with its top-left corner at (x, y), clipped to dst.
void blit(const Image& src, Image& dst, int x, int y);

}  // namespace defvol::render
