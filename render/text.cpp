#include "render/text.h"

#include <algorithm>
#include <cstdlib>

namespace defvol::render {

namespace {

struct GlyphRecord {
  int advance, left, top;
  unsigned width, rows;
  unsigned long offset;
};

#include "render/glyph_data.inc"

struct Font {
  int size;
  const GlyphRecord* glyphs;
  int ascent, line_height;
  const char* coverage;
};

const Font kFonts[] = {{12, kGlyphs12, kAscent12, kLineHeight12, kCoverage12},
                       {16, kGlyphs16, kAscent16, kLineHeight16, kCoverage16},
                       {22, kGlyphs22, kAscent22, kLineHeight22, kCoverage22},
                       {30, kGlyphs30, kAscent30, kLineHeight30, kCoverage30}};

const Font& font(int size) {
  const Font* best = &kFonts[0];
  for (const Font& f : kFonts) {
    if (std::abs(f.size - size) < std::abs(best->size - size))
      best = &f;
  }
  return *best;
}

const GlyphRecord& glyph(const Font& f, char c) {
  const int code = static_cast<unsigned char>(c);
  return f.glyphs[(code >= 32 && code < 127 ? code : '?') - 32];
}

int hexValue(char h) {
  return h <= '9' ? h - '0' : h - 'a' + 10;
}

void blend(std::uint8_t* p, Rgba c, int alpha /* 0–255 */) {
  p[0] = static_cast<std::uint8_t>((p[0] * (255 - alpha) + c.r * alpha + 127) / 255);
  p[1] = static_cast<std::uint8_t>((p[1] * (255 - alpha) + c.g * alpha + 127) / 255);
  p[2] = static_cast<std::uint8_t>((p[2] * (255 - alpha) + c.b * alpha + 127) / 255);
  p[3] = static_cast<std::uint8_t>(std::max<int>(p[3], alpha));
}

}  // namespace

int fontSize(int pixels) {
  return font(pixels).size;
}

int textWidth(const std::string& text, int size) {
  const Font& f = font(size);
  int w = 0;
  for (char c : text)
    w += glyph(f, c).advance;
  return w;
}

int lineHeight(int size) {
  return font(size).line_height;
}

void drawText(Image& image, int x, int y, const std::string& text, Rgba colour, int size) {
  const Font& f = font(size);
  int pen = x;
  const int baseline = y + f.ascent;
  for (char c : text) {
    const GlyphRecord& g = glyph(f, c);
    const char* cov = f.coverage + g.offset;
    for (unsigned row = 0; row < g.rows; ++row) {
      const int py = baseline - g.top + static_cast<int>(row);
      if (py < 0 || py >= image.height)
        continue;
      for (unsigned col = 0; col < g.width; ++col) {
        const int px = pen + g.left + static_cast<int>(col);
        if (px < 0 || px >= image.width)
          continue;
        const int a = hexValue(cov[row * g.width + col]) * 17 * colour.a / 255;
        if (a > 0)
          blend(image.pixel(px, py), colour, a);
      }
    }
    pen += g.advance;
  }
}

void fillRect(Image& image, int x, int y, int w, int h, Rgba colour) {
  for (int py = std::max(0, y); py < std::min(image.height, y + h); ++py) {
    for (int px = std::max(0, x); px < std::min(image.width, x + w); ++px)
      blend(image.pixel(px, py), colour, colour.a);
  }
}

void framedBox(Image& image, int x, int y, int w, int h, Rgba fill, Rgba border) {
  fillRect(image, x, y, w, h, fill);
  fillRect(image, x, y, w, 1, border);
  fillRect(image, x, y + h - 1, w, 1, border);
  fillRect(image, x, y, 1, h, border);
  fillRect(image, x + w - 1, y, 1, h, border);
}

}  // namespace defvol::render
