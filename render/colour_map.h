#pragma once
// Strain as colour: a diverging map (Moreland's cool-warm), blue for compression, neutral grey at
// rest length, red for stretch, symmetric about zero so that equal |strain| reads as equal
// saturation; and its legend drawn into an image.
#include <Eigen/Core>
#include <string>

#include "render/image.h"

namespace defvol::render {

/// sRGB in 0–1 for a signed strain; ±range and beyond saturate.
Eigen::Vector3f strainColour(double strain, double range);

/// A vertical colour bar with ticks at −range, 0 and +range, titled, in a white box whose
/// top-right corner is at (right, top). Returns the box's width. In an image narrower than 600
/// pixels, only the numbers and the word "strain".
///   font  pixel size of the labels (text.h)
int drawStrainLegend(Image& image, double range, int right, int top, int bar_height, int font,
                     const std::string& title = "strain (l - l0) / l0");
/// The legend's width, without drawing it.
int strainLegendWidth(double range, int font, int image_width,
                      const std::string& title = "strain (l - l0) / l0");

}  // namespace defvol::render
