// `defvol compare A.png B.png`: for smoke tests that compare rendered frames with references.

#include <fmt/core.h>

#include <cmath>

#include "app/commands.h"
#include "render/image_compare.h"
#include "render/png_io.h"

namespace defvol::app {

namespace {

struct CompareOptions {
  std::string a, b, diff;
  render::CompareTolerance tolerance;
};

int runCompare(const CompareOptions& o) {
  Result<render::Image> a = render::readPng(o.a);
  if (!a)
    return badInput(a.error().message);
  Result<render::Image> b = render::readPng(o.b);
  if (!b)
    return badInput(b.error().message);
  Result<render::ImageDifference> d =
      render::compareImages(a.value(), b.value(), o.tolerance.threshold);
  if (!d)
    return badInput(o.a + " and " + o.b + ": " + d.error().message);
  const render::ImageDifference& r = d.value();
  const double pixels = double(a.value().width) * a.value().height;
  fmt::print("{} vs {} ({}x{})\n", o.a, o.b, a.value().width, a.value().height);
  fmt::print("  max difference    {} / 255\n", r.max);
  fmt::print("  mean difference   {:.4f} / 255\n", r.mean);
  fmt::print("  over threshold    {:.4f} % of pixels ({} of {:.0f} differ by more than {})\n",
             100.0 * r.fraction_over, std::llround(r.fraction_over * pixels), pixels,
             o.tolerance.threshold);
  if (std::isinf(r.psnr))
    fmt::print("  PSNR              inf (identical)\n");
  else
    fmt::print("  PSNR              {:.2f} dB\n", r.psnr);
  if (!o.diff.empty()) {
    if (auto ok = render::writePng(o.diff, r.diff); !ok)
      return badInput(ok.error().message);
    fmt::print("  wrote {}\n", o.diff);
  }
  const bool within = o.tolerance.accepts(r);
  std::string limits = fmt::format("at most {:g} % of pixels over {}",
                                   100.0 * o.tolerance.max_fraction, o.tolerance.threshold);
  if (o.tolerance.min_psnr > 0.0)
    limits += fmt::format(", PSNR at least {:g} dB", o.tolerance.min_psnr);
  fmt::print("{} ({})\n", within ? "within tolerance" : "OUTSIDE TOLERANCE", limits);
  return within ? 0 : 1;
}

}  // namespace

Runner addCompareCommand(CLI::App& parent) {
  auto opts = std::make_shared<CompareOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "compare",
      "Compare two PNG images (a render against a reference). A pixel's difference is its "
      "largest channel difference, 0-255. Reports the largest and mean difference, the fraction "
      "of pixels differing by more than --threshold, and PSNR. Exit 0 within tolerance, 1 "
      "outside it, 2 for an unreadable image or images of different sizes.");
  cmd->add_option("a", opts->a, "first PNG")->required();
  cmd->add_option("b", opts->b, "second PNG")->required();
  cmd->add_option("--threshold", opts->tolerance.threshold,
                  "a pixel counts as different above this difference (0-255, default 16)")
      ->check(CLI::Range(0, 254));
  cmd->add_option("--tolerance", opts->tolerance.max_fraction,
                  "largest fraction of pixels over the threshold that still passes (default "
                  "0.001, i.e. 0.1 %)")
      ->check(finiteRange(0.0, 1.0));
  cmd->add_option("--min-psnr", opts->tolerance.min_psnr,
                  "also require a PSNR of at least this many dB (default: not checked)")
      ->check(finiteRange(0.0, 1000.0));
  cmd->add_option("--diff", opts->diff,
                  "write a difference image: A dimmed in grey, differing pixels in red, those "
                  "over the threshold in bright red");
  return [opts]() -> int { return runCompare(*opts); };
}

}  // namespace defvol::app
