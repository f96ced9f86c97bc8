#pragma once
// Labels drawn into an image: printable ASCII in DejaVu Sans, rasterized ahead of time at a few
// pixel sizes (tools/make_glyphs.cpp, render/glyph_data.inc), alpha-blended. Other characters
// are drawn as '?'.
#include <string>

#include "render/image.h"

namespace defvol::render {

/// The embedded pixel size nearest to the one asked for (12, 16, 22 or 30).
int fontSize(int pixels);
/// Advance width of the text [pixels].
int textWidth(const std::string& text, int size);
/// Line height [pixels].
int lineHeight(int size);

/// Draws text with its top-left corner at (x, y); colour's alpha scales the coverage.
void drawText(Image& image, int x, int y, const std::string& text, Rgba colour, int size);

/// Fills the rectangle, blending colour by its alpha.
void fillRect(Image& image, int x, int y, int w, int h, Rgba colour);

/// A label's or legend's box: filled with `fill`, outlined one pixel wide in `border`.
void framedBox(Image& image, int x, int y, int w, int h, Rgba fill, Rgba border);

}  // namespace defvol::render
