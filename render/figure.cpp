#include "render/figure.h"

#include <algorithm>

#include "render/text.h"

namespace defvol::render {

PanelLayout panelLayout(int n, int width, int height, double content_aspect) {
  PanelLayout best;
  double best_scale = -1.0;
  int best_empty = 0;
  n = std::max(1, n);
  for (int columns = 1; columns <= n; ++columns) {
    const int rows = (n + columns - 1) / columns;
    const int pw = width / columns, ph = height / rows;
    // The content's size when fitted into a panel.
    const double scale = std::min(double(pw), double(ph) * content_aspect);
    const int empty = columns * rows - n;
    if (scale > best_scale * 1.02 || (scale > best_scale * 0.98 && empty < best_empty)) {
      best = {columns, rows, pw, ph};
      best_scale = scale;
      best_empty = empty;
    }
  }
  return best;
}

Image composePanels(const std::vector<Image>& panels, const PanelLayout& layout, int width,
                    int height, const std::vector<std::string>& labels, int font) {
  Image figure(width, height, {255, 255, 255, 255});
  for (size_t i = 0; i < panels.size(); ++i) {
    const int c = static_cast<int>(i) % layout.columns, r = static_cast<int>(i) / layout.columns;
    const int x = c * layout.panel_width, y = r * layout.panel_height;
    blit(panels[i], figure, x, y);
    if (i < labels.size() && !labels[i].empty())
      drawLabel(figure, x + font / 2, y + font / 2, labels[i], font);
  }
  for (int c = 1; c < layout.columns; ++c)
    fillRect(figure, c * layout.panel_width - 1, 0, 2, height, {90, 90, 90, 255});
  for (int r = 1; r < layout.rows; ++r)
    fillRect(figure, 0, r * layout.panel_height - 1, width, 2, {90, 90, 90, 255});
  return figure;
}

std::vector<std::string> wrapText(const std::string& text, int width, int font) {
  std::vector<std::string> lines;
  std::string line, word;
  const auto flush_word = [&]() {
    if (word.empty())
      return;
    const std::string candidate = line.empty() ? word : line + " " + word;
    if (!line.empty() && textWidth(candidate, font) > width) {
      lines.push_back(line);
      line = word;
    } else {
      line = candidate;
    }
    word.clear();
  };
  for (char c : text) {
    if (c == ' ')
      flush_word();
    else
      word += c;
  }
  flush_word();
  if (!line.empty())
    lines.push_back(line);
  return lines;
}

int captionHeight(const std::string& text, int width, int font) {
  const int lh = lineHeight(font), pad = std::max(4, font / 3);
  return lh * static_cast<int>(wrapText(text, width - 4 * pad, font).size()) + 2 * pad;
}

void drawCaption(Image& image, const std::string& text, bool bottom, int font) {
  const int lh = lineHeight(font), pad = std::max(4, font / 3);
  const std::vector<std::string> lines = wrapText(text, image.width - 4 * pad, font);
  const int h = lh * static_cast<int>(lines.size()) + 2 * pad;
  const int y = bottom ? image.height - h : 0;
  fillRect(image, 0, y, image.width, h, {255, 255, 255, 210});
  fillRect(image, 0, bottom ? y : y + h - 1, image.width, 1, {150, 150, 150, 255});
  for (size_t i = 0; i < lines.size(); ++i)
    drawText(image, pad * 2, y + pad + lh * static_cast<int>(i), lines[i], {25, 25, 25, 255}, font);
}

void drawLabel(Image& image, int x, int y, const std::string& text, int font) {
  const int pad = std::max(3, font / 4);
  const int w = textWidth(text, font) + 2 * pad, h = lineHeight(font) + 2 * pad;
  framedBox(image, x, y, w, h, {255, 255, 255, 220}, {120, 120, 120, 255});
  drawText(image, x + pad, y + pad, text, {25, 25, 25, 255}, font);
}

}  // namespace defvol::render
