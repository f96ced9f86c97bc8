#include "render/colour_map.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/text.h"

namespace defvol::render {

namespace {

// Moreland's cool-warm at t = 0, 1/8, …, 1 (sRGB 0–255).
constexpr float kCoolWarm[9][3] = {{59, 76, 192},   {98, 130, 234},  {141, 176, 254},
                                   {184, 208, 249}, {221, 221, 221}, {245, 196, 173},
                                   {244, 154, 123}, {222, 96, 77},   {180, 4, 38}};

std::string tick(double v) {
  char buf[32];
  if (v == 0.0)
    std::snprintf(buf, sizeof buf, "0");
  else
    std::snprintf(buf, sizeof buf, "%+.3g", v);
  return buf;
}

}  // namespace

Eigen::Vector3f strainColour(double strain, double range) {
  double t = range > 0.0 && std::isfinite(strain) ? 0.5 + 0.5 * strain / range : 0.5;
  t = std::clamp(t, 0.0, 1.0) * 8.0;
  const int i = std::min(7, static_cast<int>(t));
  const float f = static_cast<float>(t - i);
  Eigen::Vector3f c;
  for (int k = 0; k < 3; ++k)
    c[k] = ((1.0f - f) * kCoolWarm[i][k] + f * kCoolWarm[i + 1][k]) / 255.0f;
  return c;
}

int strainLegendWidth(double range, int font, int image_width, const std::string& title) {
  // Drawn off the left edge of a one-row image as wide as the real one: all clipped.
  Image scratch(std::max(1, image_width), 1);
  return drawStrainLegend(scratch, range, -1, 0, 1, font, title);
}

int drawStrainLegend(Image& image, double range, int right, int top, int bar_height, int font,
                     const std::string& title) {
  const int pad = std::max(6, font / 2), bar_w = std::max(10, font);
  const int lh = lineHeight(font);
  const std::string labels[3] = {tick(range), "0", tick(-range)};
  // Small images get the numbers only: the notes would cover a third of the picture.
  const bool notes_fit = image.width >= 600;
  const std::string notes[3] = {notes_fit ? "stretched" : "", notes_fit ? "rest length" : "",
                                notes_fit ? "compressed" : ""};
  int label_w = 0;
  for (int k = 0; k < 3; ++k)
    label_w = std::max(label_w, textWidth(labels[k] + (notes_fit ? "  " : "") + notes[k], font));
  const std::string heading = notes_fit ? title : "strain";
  const int w = std::max(textWidth(heading, font), bar_w + pad + label_w) + 2 * pad;
  const int h = lh + pad + bar_height + lh / 2 + 2 * pad;
  const int x = right - w, y = top;
  framedBox(image, x, y, w, h, {255, 255, 255, 215}, {120, 120, 120, 255});
  drawText(image, x + pad, y + pad, heading, {30, 30, 30, 255}, font);
  const int bx = x + pad, by = y + pad + lh + pad / 2 + lh / 4;
  for (int row = 0; row < bar_height; ++row) {
    const double s = range * (1.0 - 2.0 * row / std::max(1, bar_height - 1));
    const Eigen::Vector3f c = strainColour(s, range) * 255.0f;
    fillRect(
        image, bx, by + row, bar_w, 1,
        {static_cast<std::uint8_t>(std::lround(c[0])), static_cast<std::uint8_t>(std::lround(c[1])),
         static_cast<std::uint8_t>(std::lround(c[2])), 255});
  }
  for (int k = 0; k < 3; ++k) {
    const int ty = by + k * (bar_height - 1) / 2;
    fillRect(image, bx + bar_w, ty, pad / 2 + 1, 1, {60, 60, 60, 255});
    drawText(image, bx + bar_w + pad, ty - lh / 2, labels[k] + (notes_fit ? "  " : "") + notes[k],
             {30, 30, 30, 255}, font);
  }
  return w;
}

}  // namespace defvol::render
