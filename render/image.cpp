#include "render/image.hpp"

#include <png.h>

#include <cstdio>
#include <memory>

namespace tandem::render {
namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

void say(std::string* error, const std::string& what) {
  if (error != nullptr) *error = what;
}

}  // namespace

bool write_png(const std::filesystem::path& file, const Image& image, std::string* error) {
  if (image.width < 1 || image.height < 1 ||
      image.rgb.size() != static_cast<std::size_t>(image.width) * image.height * 3) {
    say(error, file.string() + ": the image has no pixels or a wrong size");
    return false;
  }
  const std::filesystem::path partial = file.string() + ".partial";
  {
    File f(std::fopen(partial.c_str(), "wb"));
    if (!f) {
      say(error, file.string() + ": cannot write the file");
      return false;
    }
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (png == nullptr || info == nullptr) {
      png_destroy_write_struct(&png, &info);
      say(error, file.string() + ": libpng could not start");
      return false;
    }
    // libpng reports errors by longjmp; nothing with a destructor lives past this point.
    if (setjmp(png_jmpbuf(png))) {
      png_destroy_write_struct(&png, &info);
      say(error, file.string() + ": libpng failed while writing");
      return false;
    }
    png_init_io(png, f.get());
    png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
                 static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < image.height; ++y)
      png_write_row(png, const_cast<png_bytep>(image.at(0, y)));
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
  }
  std::error_code ec;
  std::filesystem::rename(partial, file, ec);
  if (ec) {
    say(error, file.string() + ": cannot write the file (" + ec.message() + ")");
    return false;
  }
  return true;
}

std::optional<Image> read_png(const std::filesystem::path& file, std::string* error) {
  File f(std::fopen(file.c_str(), "rb"));
  if (!f) {
    say(error, file.string() + ": cannot read the file");
    return std::nullopt;
  }
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (png == nullptr || info == nullptr) {
    png_destroy_read_struct(&png, &info, nullptr);
    say(error, file.string() + ": libpng could not start");
    return std::nullopt;
  }
  Image img;
  std::vector<png_bytep> rows;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    say(error, file.string() + ": not a PNG file libpng can read");
    return std::nullopt;
  }
  png_init_io(png, f.get());
  png_read_info(png, info);
  const png_byte type = png_get_color_type(png, info);
  if (png_get_bit_depth(png, info) != 8 ||
      (type != PNG_COLOR_TYPE_RGB && type != PNG_COLOR_TYPE_RGBA)) {
    png_destroy_read_struct(&png, &info, nullptr);
    say(error, file.string() + ": only 8-bit RGB and RGBA PNG files are read");
    return std::nullopt;
  }
  if (type == PNG_COLOR_TYPE_RGBA) png_set_strip_alpha(png);
  png_read_update_info(png, info);
  img.width = static_cast<int>(png_get_image_width(png, info));
  img.height = static_cast<int>(png_get_image_height(png, info));
  img.rgb.resize(static_cast<std::size_t>(img.width) * img.height * 3);
  rows.resize(static_cast<std::size_t>(img.height));
  for (int y = 0; y < img.height; ++y)
    rows[static_cast<std::size_t>(y)] = &img.rgb[static_cast<std::size_t>(y) * img.width * 3];
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return img;
}

}  // namespace tandem::render
