#pragma once
// PNG files through libpng: RGBA8 out (RGB8 when opaque), any PNG in (converted to RGBA8). Writing
// encodes in memory and hands the bytes to core's atomic writer, so a reader never sees half a
// file. A corrupt or truncated file is an Error naming it, never a crash (libpng's longjmp is
// caught inside).
#include <string>

#include "core/result.h"
#include "render/image.h"

namespace defvol::render {

struct PngOptions {
  /// zlib level 0–9: 1 is several times faster than 6 and about 15 % larger on renders.
  int compression = 3;
  /// libpng's per-row choice among the five filters. On renders (flat shading, a smooth sky) no
  /// filter is both faster and smaller: a 1280x720 frame at level 2 took 12 ms and 134 KB
  /// unfiltered against 42 ms and 189 KB adaptive (as RGBA), since repeated pixels stay
  /// repeated for deflate to match. Off unless asked (the old setting, for `bench render`).
  bool adaptive_filters = false;
  /// An image whose every alpha is 255 is stored as RGB: a quarter less to deflate. readPng
  /// gives it back as RGBA with alpha 255, the same pixels.
  bool opaque_as_rgb = true;
};

/// The PNG file's bytes (encoding can run on any thread: it touches nothing but the image).
Result<std::string> encodePng(const Image& image, const PngOptions& options = {});

Status writePng(const std::string& path, const Image& image, const PngOptions& options = {});

/// Any colour type or bit depth, converted to RGBA8 (16-bit samples rounded to 8).
Result<Image> readPng(const std::string& path);

}  // namespace defvol::render
