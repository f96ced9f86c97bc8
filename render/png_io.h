#pragma once
// PNG files through libpng: RGBA8 out, any PNG in (converted to RGBA8). Writing encodes in
// memory and hands the bytes to core's atomic writer, so a reader never sees half a file.
// A corrupt or truncated file is an Error naming it, never a crash (libpng's longjmp is caught
// inside).
#include <string>

#include "core/result.h"
#include "render/image.h"

namespace defvol::render {

struct PngOptions {
  /// zlib level 0–9: 1 is several times faster than 6 and about 15 % larger on renders.
  int compression = 3;
};

/// The PNG file's bytes (encoding can run on any thread: it touches nothing but the image).
Result<std::string> encodePng(const Image& image, const PngOptions& options = {});

Status writePng(const std::string& path, const Image& image, const PngOptions& options = {});

/// Any colour type or bit depth, converted to RGBA8 (16-bit samples rounded to 8).
Result<Image> readPng(const std::string& path);

}  // namespace defvol::render
