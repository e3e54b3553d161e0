// PNG writing with libpng.
#include "viewer/gl/png_writer.hpp"

#include <string>

#include <png.h>

#include "feedsim/atomic_file.hpp"

namespace feedsim::viewer {

namespace {

void append(png_structp png, png_bytep data, png_size_t n) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), n);
}
void noFlush(png_structp) {}

}  // namespace

Status writePng(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb) {
  if (width <= 0 || height <= 0 || rgb.size() != static_cast<std::size_t>(width) * height * 3)
    return fail(path, "cannot write PNG: the image is not " + std::to_string(width) + " x " + std::to_string(height) + " RGB");
  std::string bytes;  // encoded in memory, then written atomically (never a half-written picture)
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    return fail(path, "cannot write PNG: out of memory");
  }
  std::vector<png_bytep> rows(static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y) rows[static_cast<std::size_t>(y)] = const_cast<png_bytep>(&rgb[static_cast<std::size_t>(y) * width * 3]);
  if (setjmp(png_jmpbuf(png))) {  // libpng reports errors by longjmp; nothing with a destructor is made below
    png_destroy_write_struct(&png, &info);
    return fail(path, "cannot write PNG: libpng failed");
  }
  png_set_write_fn(png, &bytes, &append, &noFlush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return writeFileAtomically(path, bytes, "the PNG");
}

}  // namespace feedsim::viewer
