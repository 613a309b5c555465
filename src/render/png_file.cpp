#include "render/png_file.hpp"

#include <png.h>

#include <csetjmp>
#include <ostream>
#include <stdexcept>

namespace meshspline::render {
namespace {

void write_to_stream(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::ostream*>(png_get_io_ptr(png));
  out->write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(length));
}

void flush_stream(png_structp png) {
  static_cast<std::ostream*>(png_get_io_ptr(png))->flush();
}

// libpng reports errors by longjmp; this frame holds no objects with destructors.
bool encode(png_structp png, png_infop info, std::ostream& out, const Image& image) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_write_fn(png, &out, write_to_stream, flush_stream);
  png_set_compression_level(png, 9);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_BASE, PNG_FILTER_TYPE_BASE);
  png_write_info(png, info);
  const std::size_t stride = 3 * static_cast<std::size_t>(image.width);
  for (int y = 0; y < image.height; ++y) {
    png_write_row(png, image.rgb.data() + stride * static_cast<std::size_t>(y));
  }
  png_write_end(png, nullptr);
  return true;
}

}  // namespace

void write_png(std::ostream& out, const Image& image) {
  if (image.width <= 0 || image.height <= 0) throw std::invalid_argument("write_png: empty image");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  const bool written = info != nullptr && encode(png, info, out, image);
  png_destroy_write_struct(&png, &info);
  if (!written) throw std::runtime_error("PNG encoding failed");
}

}  // namespace meshspline::render
