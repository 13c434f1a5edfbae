#pragma once
// An RGB image, rows top to bottom, and PNG files of it (libpng).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace tandem::render {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  ///< width * height * 3, the top row first

  [[nodiscard]] const std::uint8_t* at(int x, int y) const {
    return &rgb[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                 static_cast<std::size_t>(x)) *
                3];
  }
};

/// Writes `image` as an 8-bit RGB PNG; false (and `error` says why) when it cannot.
[[nodiscard]] bool write_png(const std::filesystem::path& file, const Image& image,
                             std::string* error = nullptr);
/// Reads an 8-bit RGB or RGBA PNG (alpha dropped); nullopt with `error` otherwise.
[[nodiscard]] std::optional<Image> read_png(const std::filesystem::path& file,
                                            std::string* error = nullptr);

}  // namespace tandem::render
