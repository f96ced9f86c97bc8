// The renderer: PNG files (row order, corrupt input), image comparison, the lattice surface,
// the camera's projection against what is drawn, and golden images.
//
// Golden images (tests/data/golden/*.png, 320x240) are compared with the project's own
// comparison (render/image_compare.h) at a tolerance of at most 0.5 % of pixels differing by
// more than 24/255. Why that much and no more: llvmpipe is deterministic on one machine and one
// Mesa build, and its tiles are shaded independently, so the thread count (LP_NUM_THREADS) does
// not change a pixel (GoldenImage.SameAcrossThreadCounts checks it); but another CPU (AVX2 vs
// AVX-512 code paths in LLVM's JIT), another Mesa or LLVM release, round differently: shading
// moves by a few levels (well under 24) everywhere, and edge pixels, where coverage of an MSAA
// sample flips, move by more, along silhouettes — a few hundred of the 76 800 pixels. A real
// regression (a missing object, a wrong camera, flipped rows, lost shading) changes thousands.
//
// Regenerate, after a deliberate change to how things look (never automatically):
//   DEFVOL_WRITE_GOLDEN=/tmp/golden build/release/bin/defvol_render_tests --gtest_filter='Golden*'
// writes the current renders into /tmp/golden; look at them, then copy them to tests/data/golden/.
#include <gtest/gtest.h>
#include <unistd.h>
#include <zlib.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "render/camera.h"
#include "render/colour_map.h"
#include "render/figure.h"
#include "render/image_compare.h"
#include "render/lattice_surface.h"
#include "render/png_io.h"
#include "render/scene_renderer.h"
#include "render/text.h"
#include "solve/shape_checks.h"

namespace {

using namespace defvol;
using namespace defvol::render;
namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("defvol_render_" + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir / name;
}

Lattice makeLattice(std::array<int, 3> dims, std::array<double, 3> spacing) {
  LatticeSettings s;
  s.dims = dims;
  s.spacing = spacing;
  s.material = materialFromYoungPoisson(2e6, 0.3).value();
  return Lattice::create(s).value();
}

/// An asymmetric test image: a gradient with a red top-left pixel and a blue bottom-right one.
Image testImage(int w, int h) {
  Image im(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x)
      im.set(x, y, {std::uint8_t(x * 20), std::uint8_t(y * 30), 100, 255});
  }
  im.set(0, 0, {255, 0, 0, 255});
  im.set(w - 1, h - 1, {0, 0, 255, 255});
  return im;
}

// ---- PNG -------------------------------------------------------------------------------------

TEST(Png, RoundTripKeepsRowOrderAndEveryByte) {
  const Image im = testImage(7, 5);
  const std::string path = scratch("round.png").string();
  ASSERT_TRUE(writePng(path, im).ok());
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  Result<Image> back = readPng(path);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back.value().width, 7);
  EXPECT_EQ(back.value().height, 5);
  EXPECT_EQ(back.value().rgba, im.rgba);
  EXPECT_EQ(back.value().at(0, 0), (Rgba{255, 0, 0, 255}));  // row 0 is the top
  EXPECT_EQ(back.value().at(6, 4), (Rgba{0, 0, 255, 255}));
}

TEST(Png, CorruptTruncatedMissingAndForeignFilesAreErrorsNamingTheFile) {
  const std::string good = scratch("good.png").string();
  ASSERT_TRUE(writePng(good, testImage(40, 30)).ok());
  std::ifstream in(good, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});

  const std::string truncated = scratch("truncated.png").string();
  std::ofstream(truncated, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  std::string garbled = bytes;
  for (size_t i = 40; i < garbled.size(); i += 7)
    garbled[i] = static_cast<char>(garbled[i] ^ 0x5a);
  const std::string corrupt = scratch("corrupt.png").string();
  std::ofstream(corrupt, std::ios::binary) << garbled;
  const std::string text = scratch("text.png").string();
  std::ofstream(text) << "not a png at all\n";
  const std::string header_only = scratch("header.png").string();
  std::ofstream(header_only, std::ios::binary) << bytes.substr(0, 8);

  for (const std::string& f :
       {truncated, corrupt, text, header_only, scratch("missing.png").string()}) {
    Result<Image> r = readPng(f);
    ASSERT_FALSE(r.ok()) << f;
    EXPECT_NE(r.error().message.find(f), std::string::npos) << r.error().message;
  }
}

/// The PNG `bytes` with its header's size replaced (and the header's CRC made right again).
std::string withDeclaredSize(std::string bytes, std::uint32_t w, std::uint32_t h) {
  // Signature (8), IHDR length (4), "IHDR" (4), width (4), height (4), ..., CRC over type+data.
  for (int i = 0; i < 4; ++i) {
    bytes[16 + i] = static_cast<char>(w >> (24 - 8 * i));
    bytes[20 + i] = static_cast<char>(h >> (24 - 8 * i));
  }
  const auto* data = reinterpret_cast<const Bytef*>(bytes.data() + 12);
  const uLong crc = crc32(crc32(0L, Z_NULL, 0), data, 4 + 13);
  for (int i = 0; i < 4; ++i)
    bytes[29 + i] = static_cast<char>(crc >> (24 - 8 * i));
  return bytes;
}

// A header may declare any size; the rows are allocated only for what the file can hold, so a
// forged 30000² or 8000² header over 40×30 pixels of data is an error, not gigabytes.
TEST(Png, AHeaderDeclaringMorePixelsThanTheFileHoldsIsRefusedBeforeAllocating) {
  const std::string good = scratch("small.png").string();
  ASSERT_TRUE(writePng(good, testImage(40, 30)).ok());
  std::ifstream in(good, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  ASSERT_TRUE(readPng(good).ok());
  for (const auto& [side, expected] : std::vector<std::pair<std::uint32_t, std::string>>{
           {30000, "declares 30000x30000 pixels; at most 8192x8192 are read"},
           {8000, "declares 8000x8000 pixels, more than its"}}) {
    const std::string forged = scratch("forged.png").string();
    std::ofstream(forged, std::ios::binary) << withDeclaredSize(bytes, side, side);
    Result<Image> r = readPng(forged);
    ASSERT_FALSE(r.ok()) << side;
    EXPECT_NE(r.error().message.find(expected), std::string::npos) << r.error().message;
  }
}

TEST(Png, WriteIntoAMissingFolderCreatesItAndAnUnwritablePlaceIsAnError) {
  const std::string nested = (scratch("a") / "b" / "c.png").string();
  EXPECT_TRUE(writePng(nested, testImage(3, 3)).ok());
  EXPECT_FALSE(writePng("/proc/defvol_cannot_write_here.png", testImage(3, 3)).ok());
  EXPECT_FALSE(writePng(scratch("empty.png").string(), Image()).ok());
}

// ---- comparison ------------------------------------------------------------------------------

TEST(ImageCompare, IdenticalSlightlyChangedVeryDifferentAndMismatchedSizes) {
  const Image a = testImage(20, 10);
  auto same = compareImages(a, a, 16);
  ASSERT_TRUE(same.ok());
  EXPECT_EQ(same.value().max, 0);
  EXPECT_EQ(same.value().mean, 0.0);
  EXPECT_EQ(same.value().fraction_over, 0.0);
  EXPECT_TRUE(std::isinf(same.value().psnr));
  EXPECT_TRUE(CompareTolerance{}.accepts(same.value()));

  Image slight = a;
  for (int x = 0; x < 10; ++x)
    slight.pixel(x, 3)[1] = static_cast<std::uint8_t>(slight.pixel(x, 3)[1] + 3);
  auto s = compareImages(a, slight, 16);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s.value().max, 3);
  EXPECT_NEAR(s.value().mean, 3.0 * 10 / 200, 1e-12);
  EXPECT_EQ(s.value().fraction_over, 0.0);
  // MSE over R, G, B: 10 pixels × 3² / (200 × 3).
  EXPECT_NEAR(s.value().psnr, 10 * std::log10(255.0 * 255.0 / (90.0 / 600.0)), 1e-9);
  EXPECT_TRUE(CompareTolerance{}.accepts(s.value()));
  EXPECT_EQ(s.value().diff.width, 20);
  EXPECT_GT(s.value().diff.at(0, 3).r, s.value().diff.at(0, 3).g);  // the change shows in red

  Image inverted = a;
  for (size_t i = 0; i < inverted.rgba.size(); ++i) {
    if (i % 4 != 3)
      inverted.rgba[i] = static_cast<std::uint8_t>(255 - inverted.rgba[i]);
  }
  auto v = compareImages(a, inverted, 16);
  ASSERT_TRUE(v.ok());
  EXPECT_GT(v.value().fraction_over, 0.9);
  EXPECT_LT(v.value().psnr, 15.0);
  EXPECT_FALSE(CompareTolerance{}.accepts(v.value()));

  auto mismatch = compareImages(a, testImage(20, 11), 16);
  ASSERT_FALSE(mismatch.ok());
  EXPECT_NE(mismatch.error().message.find("20x10 and 20x11"), std::string::npos);
}

// ---- lattice surface -------------------------------------------------------------------------

TEST(LatticeSurface, ClosedOutwardFacingAndStrainMatchesTheShapeCheck) {
  const Lattice lat = makeLattice({5, 3, 4}, {0.1, 0.05, 0.04});
  const LatticeSurface s = latticeSurface({{lat.nx(), lat.ny(), lat.nz()}, lat.rest()});
  // Six sides, each (a − 1)(b − 1) quads of two triangles.
  EXPECT_EQ(s.F.rows(), 2 * 2 * ((4 * 2) + (4 * 3) + (2 * 3)));
  Eigen::MatrixX3f V, N;
  surfaceGeometry(s, lat.rest(), V, N);
  const Eigen::Vector3f centre = V.colwise().mean();
  for (Eigen::Index f = 0; f < s.F.rows(); ++f) {
    const Eigen::Vector3f a = V.row(s.F(f, 0)), b = V.row(s.F(f, 1)), c = V.row(s.F(f, 2));
    EXPECT_GT((b - a).cross(c - a).dot((a + b + c) / 3 - centre), 0.0f) << "face " << f;
  }
  for (Eigen::Index v = 0; v < N.rows(); ++v)
    EXPECT_NEAR(N.row(v).norm(), 1.0f, 1e-5f);
  Positions X = lat.rest();
  X.col(0) *= 1.1;  // stretched 10 % along x
  const Eigen::VectorXd e = massStrain(lat, X);
  EXPECT_NEAR(e.maxCoeff(), 0.1, 1e-12);
  EXPECT_NEAR(e.cwiseAbs().maxCoeff(), maxStrain(lat, X), 1e-12);
  EXPECT_EQ(strainColour(0.0, 0.1), strainColour(0.0, 0.1));
  EXPECT_GT(strainColour(0.1, 0.1)[0], strainColour(0.1, 0.1)[2]);    // stretched: red
  EXPECT_GT(strainColour(-0.1, 0.1)[2], strainColour(-0.1, 0.1)[0]);  // compressed: blue
}

// ---- camera and rendering --------------------------------------------------------------------

TEST(Camera, FramedBoxFitsInsideTheImage) {
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-1, 2, 0), Eigen::Vector3d(3, 2.5, 0.4));
  const CameraView c = frameBox(box, 16.0 / 9.0, -1.0, 0.4, 0.7, 0.9);
  const Projection p(c, 320, 180, box);
  for (int k = 0; k < 8; ++k) {
    Eigen::Vector2d px;
    ASSERT_TRUE(p.toPixel(box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k)), &px));
    EXPECT_GE(px.x(), 0.0);
    EXPECT_LE(px.x(), 320.0);
    EXPECT_GE(px.y(), 0.0);
    EXPECT_LE(px.y(), 180.0);
  }
}

bool greenish(Rgba c) {
  return c.g > c.r + 40 && c.g > c.b + 40;
}

std::unique_ptr<SceneRenderer> renderer(RendererSettings settings = {}) {
  auto r = SceneRenderer::create(settings);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
  return r.ok() ? std::move(r).value() : nullptr;
}

// A green cube above and to the right of the camera's target must appear up and to the right
// in the image, where the projection puts it (rows top-down), and nowhere else.
TEST(Render, LatticeAppearsWhereTheProjectionSaysAndNowhereElse) {
  auto r = renderer();
  ASSERT_TRUE(r);
  const Lattice lat = makeLattice({2, 2, 2}, {0.2, 0.2, 0.2});
  LatticeDrawing d;
  d.X = lat.rest();
  const Eigen::Vector3d offset(0.5, 0.0, 0.35);  // right (+x) and up (+z) of the origin
  d.X.rowwise() += offset.transpose();
  d.colour = Eigen::Vector3f(0.1f, 0.8f, 0.1f);
  View view;
  view.width = 200;
  view.height = 150;
  view.camera.eye = Eigen::Vector3d(0, -4, 0);
  view.camera.target = Eigen::Vector3d::Zero();
  view.camera.up = Eigen::Vector3d::UnitZ();
  view.camera.fov = 0.6;
  view.bounds = Eigen::AlignedBox3d(Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(1, 1, 1));
  view.ground = false;
  r->setObstacles({});
  r->setBody({{lat.nx(), lat.ny(), lat.nz()}, lat.rest()});
  const Image im = r->render(view, {d});
  ASSERT_EQ(im.width, 200);
  ASSERT_EQ(im.height, 150);

  const Projection proj(view.camera, view.width, view.height, view.bounds);
  Eigen::AlignedBox2d expected;
  for (Eigen::Index m = 0; m < d.X.rows(); ++m) {
    Eigen::Vector2d px;
    ASSERT_TRUE(proj.toPixel(d.X.row(m).transpose(), &px));
    expected.extend(px);
  }
  Eigen::Vector2d centre;
  ASSERT_TRUE(proj.toPixel(offset + Eigen::Vector3d(0.1, 0.1, 0.1), &centre));
  EXPECT_GT(centre.x(), 100.0);  // right of the image's centre
  EXPECT_LT(centre.y(), 75.0);   // above it
  EXPECT_TRUE(greenish(im.at(int(centre.x()), int(centre.y()))));
  // Mirrored about the horizontal midline (what flipped rows would show): background.
  EXPECT_FALSE(greenish(im.at(int(centre.x()), 149 - int(centre.y()))));
  int inside = 0, outside_green = 0;
  for (int y = 0; y < im.height; ++y) {
    for (int x = 0; x < im.width; ++x) {
      const Eigen::Vector2d p(x + 0.5, y + 0.5);
      Eigen::AlignedBox2d grown = expected;
      grown.extend(expected.min() - Eigen::Vector2d(2, 2));
      grown.extend(expected.max() + Eigen::Vector2d(2, 2));
      if (greenish(im.at(x, y))) {
        if (grown.contains(p))
          ++inside;
        else
          ++outside_green;
      }
    }
  }
  EXPECT_GT(inside, int(0.6 * expected.volume()));
  EXPECT_EQ(outside_green, 0);
}

TEST(Render, TextIsDrawnWhereAsked) {
  Image im(120, 40, {255, 255, 255, 255});
  drawText(im, 10, 10, "Fig. 5", {0, 0, 0, 255}, 16);
  int dark = 0, dark_outside = 0;
  const int w = textWidth("Fig. 5", 16);
  for (int y = 0; y < im.height; ++y) {
    for (int x = 0; x < im.width; ++x) {
      if (im.at(x, y).r < 128) {
        ++dark;
        dark_outside += x < 9 || x > 11 + w || y < 9 || y > 11 + lineHeight(16);
      }
    }
  }
  EXPECT_GT(dark, 40);
  EXPECT_EQ(dark_outside, 0);
  EXPECT_GT(wrapText("one two three four five six", textWidth("one two three", 16), 16).size(), 1u);
}

// ---- golden images ---------------------------------------------------------------------------

/// The lattice bent along a circular arc of the given angle about z (exact, no solver): the
/// golden scenes do not move when the physics does.
Positions bent(const Lattice& lat, double angle) {
  Positions X = lat.rest();
  const double L = lat.length(), R = L / angle;
  for (Eigen::Index m = 0; m < X.rows(); ++m) {
    const double s = X(m, 0), y = X(m, 1);
    const double a = s / R, r = R - y;  // the inside of the bend compressed, the outside stretched
    X(m, 0) = r * std::sin(a);
    X(m, 1) = R - r * std::cos(a);
  }
  return X;
}

struct GoldenScene {
  std::vector<SceneObstacle> obstacles;
  std::vector<LatticeDrawing> states;
  View view;
};

GoldenScene bentPipeScene(const Lattice& lat) {
  GoldenScene g;
  SceneObstacle base;
  base.mesh = boxMesh({0.1, 0.2, 0.3}, Eigen::Isometry3d(Eigen::Translation3d(-0.06, 0, -0.05)));
  g.obstacles.push_back(base);
  SceneObstacle post;
  post.mesh = cylinderMesh(0.04, 0.3, Eigen::Isometry3d(Eigen::Translation3d(0.45, 0.1, -0.05)));
  post.colour = Eigen::Vector3f(0.5f, 0.55f, 0.65f);
  g.obstacles.push_back(post);
  LatticeDrawing d;
  d.X = bent(lat, 1.4);
  g.states.push_back(d);
  std::vector<const Positions*> ptrs{&g.states[0].X};
  g.view.width = 320;
  g.view.height = 240;
  g.view.bounds = sceneBounds(g.obstacles, ptrs);
  g.view.camera = frameBox(g.view.bounds, 320.0 / 240.0, -1.1, 0.5, 0.7, 0.9);
  g.view.strain_range = 0.1;
  return g;
}

GoldenScene overlayScene(const Lattice& lat) {
  GoldenScene g;
  SceneObstacle frame;
  frame.mesh = boxMesh({0.05, 0.4, 0.4}, Eigen::Isometry3d(Eigen::Translation3d(0.3, 0.25, 0)));
  frame.opacity = 0.4f;
  g.obstacles.push_back(frame);
  for (int i = 0; i < 3; ++i) {
    LatticeDrawing d;
    d.X = bent(lat, 0.3 + 0.6 * i);
    d.opacity = i == 2 ? 1.0f : 0.3f + 0.3f * i;
    g.states.push_back(d);
  }
  std::vector<const Positions*> ptrs;
  for (const auto& s : g.states)
    ptrs.push_back(&s.X);
  g.view.width = 320;
  g.view.height = 240;
  g.view.bounds = sceneBounds(g.obstacles, ptrs);
  g.view.camera = frameBox(g.view.bounds, 320.0 / 240.0, -1.3, 0.6, 0.7, 0.9);
  return g;
}

Image renderGolden(SceneRenderer& r, const Lattice& lat, const GoldenScene& g) {
  r.setObstacles(g.obstacles);
  r.setBody({{lat.nx(), lat.ny(), lat.nz()}, lat.rest()});
  std::vector<LatticeDrawing> states = g.states;
  if (g.view.strain_range > 0)
    for (LatticeDrawing& d : states)
      d.values = massStrain(lat, d.X);
  Image im = r.render(g.view, states);
  if (g.view.strain_range > 0)
    drawStrainLegend(im, g.view.strain_range, im.width - 6, 6, 60, 12);
  return im;
}

void expectMatchesGolden(const Image& im, const std::string& name) {
  if (const char* dir = std::getenv("DEFVOL_WRITE_GOLDEN")) {
    ASSERT_TRUE(writePng((fs::path(dir) / name).string(), im).ok());
    GTEST_SKIP() << "wrote " << name << " to " << dir << " (DEFVOL_WRITE_GOLDEN); not compared";
  }
  const std::string golden = std::string(TEST_DATA_DIR) + "/golden/" + name;
  Result<Image> ref = readPng(golden);
  ASSERT_TRUE(ref.ok()) << ref.error().message;
  auto d = compareImages(ref.value(), im, 24);
  ASSERT_TRUE(d.ok()) << d.error().message;
  const CompareTolerance tolerance{24, 0.005, 0.0};
  if (!tolerance.accepts(d.value())) {
    (void)writePng(scratch("actual_" + name).string(), im);
    (void)writePng(scratch("diff_" + name).string(), d.value().diff);
  }
  EXPECT_TRUE(tolerance.accepts(d.value()))
      << name << ": " << 100 * d.value().fraction_over << " % of pixels over 24 (max "
      << d.value().max << ", PSNR " << d.value().psnr << " dB); actual and diff in "
      << scratch("").string();
}

TEST(Golden, BentPipeWithStrainColoursShadowsAndLegend) {
  auto r = renderer();
  ASSERT_TRUE(r);
  const Lattice lat = makeLattice({16, 3, 3}, {0.04, 0.03, 0.03});
  expectMatchesGolden(renderGolden(*r, lat, bentPipeScene(lat)), "bent_pipe.png");
}

TEST(Golden, OverlaidStatesThroughASeeThroughObstacle) {
  auto r = renderer();
  ASSERT_TRUE(r);
  const Lattice lat = makeLattice({16, 3, 3}, {0.04, 0.03, 0.03});
  expectMatchesGolden(renderGolden(*r, lat, overlayScene(lat)), "overlay.png");
}

TEST(Golden, SameAcrossThreadCountsAndRepeatedRenders) {
  // One context per thread count: llvmpipe reads LP_NUM_THREADS when a context is made.
  const Lattice lat = makeLattice({16, 3, 3}, {0.04, 0.03, 0.03});
  const GoldenScene g = bentPipeScene(lat);
  std::vector<Image> images;
  for (const char* threads : {"1", "2"}) {
    setenv("LP_NUM_THREADS", threads, 1);
    auto r = renderer();
    ASSERT_TRUE(r);
    images.push_back(renderGolden(*r, lat, g));
    images.push_back(renderGolden(*r, lat, g));
  }
  unsetenv("LP_NUM_THREADS");
  for (size_t i = 1; i < images.size(); ++i)
    EXPECT_EQ(images[i].rgba, images[0].rgba) << "render " << i;
}

// The frame encoding's two choices (render/png_io.h): an opaque render is stored as RGB (colour
// type 2 in the header) and a translucent image as RGBA (6), both read back pixel for pixel; and
// on a render, no filter is smaller than libpng's adaptive choice, the reason it is the default
// (at 1280x720 it is also over three times faster, which `bench render` shows). The margin
// asserted, 5 %, is well inside the 20-30 % measured on renders.
TEST(Png, OpaqueRendersAreStoredAsRgbUnfilteredAndReadBackTheSame) {
  auto r = renderer();
  ASSERT_TRUE(r);
  const Lattice lat = makeLattice({16, 3, 3}, {0.04, 0.03, 0.03});
  const Image im = renderGolden(*r, lat, bentPipeScene(lat));
  Image translucent = im;
  translucent.set(5, 7, {10, 20, 30, 40});
  const auto colourType = [](const std::string& png) { return int(png.at(25)); };
  PngOptions adaptive;
  adaptive.adaptive_filters = true;
  for (const auto& [image, colour_type] :
       std::vector<std::pair<const Image*, int>>{{&im, 2}, {&translucent, 6}}) {
    const Image& source = *image;
    const std::string path = scratch("opaque_or_not.png").string();
    ASSERT_TRUE(writePng(path, source).ok());
    std::ifstream in(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), {});
    EXPECT_EQ(colourType(bytes), colour_type);
    Result<Image> back = readPng(path);
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(back.value().rgba, source.rgba);
  }
  PngOptions rgba;
  rgba.opaque_as_rgb = false;
  EXPECT_EQ(colourType(encodePng(im, rgba).value()), 6);
  const std::size_t unfiltered = encodePng(im).value().size();
  const std::size_t filtered = encodePng(im, adaptive).value().size();
  EXPECT_LT(double(unfiltered), 0.95 * double(filtered)) << unfiltered << " vs " << filtered;
}

}  // namespace
