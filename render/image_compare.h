#pragma once
// Comparing two renders, for golden-image tests and `defvol compare`.
//
// A pixel's difference is the largest of its four channel differences |a − b| (0–255). From it:
// the largest and mean difference over all pixels, the fraction of pixels whose difference is
// above a threshold, and the PSNR over the R, G, B channels, 10 log10(255² / MSE) in dB (infinite
// for identical images).
#include <limits>

#include "core/result.h"
#include "render/image.h"

namespace defvol::render {

struct ImageDifference {
  int max = 0;                 ///< largest pixel difference, 0–255
  double mean = 0.0;           ///< mean pixel difference, 0–255
  double fraction_over = 0.0;  ///< pixels whose difference > threshold, over all pixels
  double psnr = std::numeric_limits<double>::infinity();  ///< [dB], RGB
  int threshold = 0;
  /// a at a third of its brightness, in grey, with every differing pixel in red, its intensity
  /// the difference scaled so that the largest is full red; pixels above the threshold in
  /// full magenta-red so that the eye finds them.
  Image diff;
};

/// Errors when the sizes differ (saying both) or an image is empty.
///   threshold  0–255: a pixel differing by more counts in fraction_over
Result<ImageDifference> compareImages(const Image& a, const Image& b, int threshold);

/// Within tolerance: at most max_fraction of pixels over the threshold and a PSNR of at least
/// min_psnr (0 to skip).
struct CompareTolerance {
  int threshold = 16;
  double max_fraction = 0.001;
  double min_psnr = 0.0;
  bool accepts(const ImageDifference& d) const {
    return d.fraction_over <= max_fraction && d.psnr >= min_psnr;
  }
};

}  // namespace defvol::render
