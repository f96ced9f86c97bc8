#include "render/image.h"

#include <algorithm>
#include <cstring>

namespace defvol::render {

void blit(const Image& src, Image& dst, int x, int y) {
  const int x0 = std::max(0, x), x1 = std::min(dst.width, x + src.width);
  if (x1 <= x0)
    return;
  for (int row = std::max(0, y); row < std::min(dst.height, y + src.height); ++row)
    std::memcpy(dst.pixel(x0, row), src.pixel(x0 - x, row - y), std::size_t(x1 - x0) * 4);
}

}  // namespace defvol::render
