#include "render/image.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace tandem::render {
namespace {

TEST(Png, AnImageSurvivesItsFile) {
  Image img;
  img.width = 7;
  img.height = 3;
  for (int k = 0; k < 7 * 3 * 3; ++k) img.rgb.push_back(static_cast<std::uint8_t>(k * 11));
  const auto file = std::filesystem::temp_directory_path() / "tandem_png_round_trip.png";
  std::string error;
  ASSERT_TRUE(write_png(file, img, &error)) << error;
  const std::optional<Image> back = read_png(file, &error);
  ASSERT_TRUE(back) << error;
  EXPECT_EQ(back->width, 7);
  EXPECT_EQ(back->height, 3);
  EXPECT_EQ(back->rgb, img.rgb);
  std::filesystem::remove(file);
}

TEST(Png, AFileThatIsNoPngIsRefusedByName) {
  const auto file = std::filesystem::temp_directory_path() / "tandem_not_a_png.png";
  std::ofstream(file) << "not a png";
  std::string error;
  EXPECT_FALSE(read_png(file, &error));
  EXPECT_NE(error.find("tandem_not_a_png.png"), std::string::npos) << error;
  EXPECT_FALSE(write_png("/nonexistent-dir/x.png", Image{1, 1, {0, 0, 0}}, &error));
  EXPECT_NE(error.find("/nonexistent-dir/x.png"), std::string::npos) << error;
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace tandem::render
