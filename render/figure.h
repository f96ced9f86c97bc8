#pragma once
// Figures made of several renders: panels side by side with labels, captions.
#include <string>
#include <vector>

#include "render/image.h"

namespace defvol::render {

struct PanelLayout {
  int columns = 1, rows = 1;
  int panel_width = 0, panel_height = 0;  ///< [pixels]
};

/// The grid (columns × rows ≥ n) of a width × height figure in which content of the given aspect
/// ratio (its width / height on screen) is drawn largest; ties go to fewer empty cells.
PanelLayout panelLayout(int n, int width, int height, double content_aspect);

/// The panels, in reading order, in a width × height figure (layout from panelLayout), separated
/// by thin lines, each labelled in its top-left corner.
///   panels  each layout.panel_width × layout.panel_height
Image composePanels(const std::vector<Image>& panels, const PanelLayout& layout, int width,
                    int height, const std::vector<std::string>& labels, int font);

/// Words in lines no wider than width [pixels] (a word longer than that gets a line of its own).
std::vector<std::string> wrapText(const std::string& text, int width, int font);

/// Text in a light band along the image's top (or bottom) edge, wrapped to its width.
void drawCaption(Image& image, const std::string& text, bool bottom, int font);
/// The height drawCaption takes in an image this wide.
int captionHeight(const std::string& text, int width, int font);

/// Text in a small box with its top-left corner at (x, y).
void drawLabel(Image& image, int x, int y, const std::string& text, int font);

}  // namespace defvol::render
