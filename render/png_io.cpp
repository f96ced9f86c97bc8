#include "render/png_io.h"

#include <png.h>

#include <algorithm>
#include <cerrno>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <new>
#include <string>

#include "core/atomic_file.h"
#include "core/input_file.h"

namespace defvol::render {

namespace {

struct FileCloser {
  void operator()(FILE* f) const {
    if (f)
      std::fclose(f);
  }
};
using File = std::unique_ptr<FILE, FileCloser>;

/// libpng reports errors by calling this, which must not return: it records the message and
/// jumps back to the setjmp in the caller.
struct ErrorState {
  char message[256] = "";
};

extern "C" void onPngError(png_structp png, png_const_charp msg) {
  auto* state = static_cast<ErrorState*>(png_get_error_ptr(png));
  std::snprintf(state->message, sizeof state->message, "%s", msg);
  png_longjmp(png, 1);
}

extern "C" void onPngWarning(png_structp, png_const_charp) {}

// The setjmp bodies live in functions without C++ objects whose destructors a longjmp would
// skip: only plain pointers and PODs in scope.
extern "C" void appendBytes(png_structp png, png_bytep data, png_size_t n) {
  auto* out = static_cast<std::string*>(png_get_io_ptr(png));
  try {
    out->append(reinterpret_cast<const char*>(data), n);
  } catch (const std::bad_alloc&) {
    png_error(png, "out of memory");
  }
}

extern "C" void flushNothing(png_structp) {}

/// Every alpha byte 255.
bool isOpaque(const Image& image) {
  const std::uint8_t* p = image.rgba.data();
  const std::size_t n = image.rgba.size();
  std::uint8_t all = 255;
  for (std::size_t i = 3; i < n; i += 4)
    all &= p[i];
  return all == 255;
}

bool encode(std::string* out, const Image& image, const PngOptions& options, bool rgb,
            ErrorState& err) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &err, onPngError, onPngWarning);
  if (!png) {
    std::snprintf(err.message, sizeof err.message, "out of memory");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, out, appendBytes, flushNothing);
  png_set_compression_level(png, std::clamp(options.compression, 0, 9));
  png_set_filter(png, PNG_FILTER_TYPE_BASE,
                 options.adaptive_filters ? PNG_ALL_FILTERS : PNG_FILTER_NONE);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8,
               rgb ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  // The rows stay RGBA in memory: libpng drops the fourth byte as it writes, with no copy here.
  if (rgb)
    png_set_filler(png, 0, PNG_FILLER_AFTER);
  for (int y = 0; y < image.height; ++y)
    png_write_row(png, image.pixel(0, y));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

/// The largest image read: the largest defvol renders (--width, --height at most 8192).
constexpr png_uint_32 kLargestSide = 8192;

/// Deflate expands at most about 1032:1, so a file of `bytes` cannot hold more than this many
/// bytes of rows; a header claiming more is forged or truncated, refused before the rows are
/// allocated.
std::size_t mostRowBytes(long bytes) {
  constexpr std::size_t kDeflateRatio = 1100, kSlack = 1 << 16;
  return kDeflateRatio * static_cast<std::size_t>(std::max(bytes, 0L)) + kSlack;
}

/// Decodes the PNG in f (`bytes` long) into 8-bit RGBA.
bool decode(FILE* f, long bytes, Image* out, ErrorState& err) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &err, onPngError, onPngWarning);
  if (!png) {
    std::snprintf(err.message, sizeof err.message, "out of memory");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_init_io(png, f);
  png_read_info(png, info);
  const png_uint_32 w = png_get_image_width(png, info), h = png_get_image_height(png, info);
  if (w == 0 || h == 0 || w > kLargestSide || h > kLargestSide) {
    std::snprintf(err.message, sizeof err.message,
                  "its header declares %ux%u pixels; at most %ux%u are read", w, h, kLargestSide,
                  kLargestSide);
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  if (std::size_t(h) * (png_get_rowbytes(png, info) + 1) > mostRowBytes(bytes)) {
    std::snprintf(err.message, sizeof err.message,
                  "its header declares %ux%u pixels, more than its %ld bytes can hold", w, h,
                  bytes);
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  const int type = png_get_color_type(png, info);
  if (png_get_bit_depth(png, info) == 16)
    png_set_strip_16(png);
  if (type == PNG_COLOR_TYPE_PALETTE)
    png_set_palette_to_rgb(png);
  if (type == PNG_COLOR_TYPE_GRAY || type == PNG_COLOR_TYPE_GRAY_ALPHA)
    png_set_gray_to_rgb(png);
  if (png_get_bit_depth(png, info) < 8)
    png_set_packing(png);
  if (type == PNG_COLOR_TYPE_GRAY && png_get_bit_depth(png, info) < 8)
    png_set_expand_gray_1_2_4_to_8(png);
  if (png_get_valid(png, info, PNG_INFO_tRNS))
    png_set_tRNS_to_alpha(png);
  if (!(type & PNG_COLOR_MASK_ALPHA) && !png_get_valid(png, info, PNG_INFO_tRNS))
    png_set_filler(png, 0xff, PNG_FILLER_AFTER);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  if (png_get_rowbytes(png, info) != std::size_t(w) * 4) {
    std::snprintf(err.message, sizeof err.message, "unsupported pixel format");
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  out->width = static_cast<int>(w);
  out->height = static_cast<int>(h);
  out->rgba.assign(std::size_t(w) * h * 4, 0);
  // Row pointers into out->rgba, allocated before any libpng call that may jump.
  png_bytep* rows = static_cast<png_bytep*>(png_malloc(png, sizeof(png_bytep) * h));
  for (png_uint_32 y = 0; y < h; ++y)
    rows[y] = out->pixel(0, static_cast<int>(y));
  png_set_rows(png, info, rows);
  // png_read_image may jump on a truncated file: the rows buffer is freed by the jump target
  // through png's own allocator bookkeeping below.
  static_assert(sizeof(png_bytep) == sizeof(void*));
  if (setjmp(png_jmpbuf(png))) {
    png_free(png, rows);
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_read_image(png, rows);
  png_read_end(png, nullptr);
  png_free(png, rows);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

}  // namespace

Result<std::string> encodePng(const Image& image, const PngOptions& options) {
  if (image.empty())
    return Error{"the image is empty"};
  std::string bytes;
  ErrorState err;
  const bool rgb = options.opaque_as_rgb && isOpaque(image);
  if (!encode(&bytes, image, options, rgb, err))
    return Error{std::string("PNG encoding failed: ") + err.message};
  return bytes;
}

Status writePng(const std::string& path, const Image& image, const PngOptions& options) {
  Result<std::string> bytes = encodePng(image, options);
  if (!bytes)
    return Error{"cannot write " + path + ": " + bytes.error().message};
  return writeFileAtomically(path, bytes.value());
}

Result<Image> readPng(const std::string& path) {
  if (Status ok = checkInputFile(path, "PNG image"); !ok)
    return ok.error();
  File f(std::fopen(path.c_str(), "rb"));
  if (!f)
    return Error{"cannot read " + path + ": " + std::strerror(errno)};
  unsigned char sig[8] = {};
  if (std::fread(sig, 1, 8, f.get()) != 8 || png_sig_cmp(sig, 0, 8) != 0)
    return Error{path + ": not a PNG file (its first bytes are not the PNG signature)"};
  std::fseek(f.get(), 0, SEEK_END);
  const long bytes = std::ftell(f.get());
  std::rewind(f.get());
  Image image;
  ErrorState err;
  if (!decode(f.get(), bytes, &image, err))
    return Error{path + ": corrupt or truncated PNG (" + err.message + ")"};
  return image;
}

}  // namespace defvol::render
