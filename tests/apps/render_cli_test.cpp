// `tandem render` as a user runs it, on a small replay.json: a frame of the asked size,
// and clear refusals for a camera, a time or a file it cannot use.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "render/image.hpp"
#include "tests/apps/cli_run.hpp"

namespace tandem::cli_test {
namespace {

namespace fs = std::filesystem;

// A directory of its own per test: ctest runs them at once.
fs::path replay_dir(const std::string& test) {
  const fs::path dir = fs::temp_directory_path() / ("tandem_render_cli_" + test);
  fs::create_directories(dir);
  fs::copy_file("fuzz/corpus/replay/valid.json", dir / "replay.json",
                fs::copy_options::overwrite_existing);
  return dir;
}

TEST(RenderCli, AFrameOfTheAskedSizeFromAReplay) {
  const fs::path dir = replay_dir("frame");
  const fs::path png = dir / "frame.png";
  const CliRun run =
      tandem("render " + dir.string() + " --at 0.1 --camera top --size 64x48 -o " + png.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("64x48, top at 0.10 s"), std::string::npos) << run.output;
  const std::optional<render::Image> image = render::read_png(png);
  ASSERT_TRUE(image);
  EXPECT_EQ(image->width, 64);
  EXPECT_EQ(image->height, 48);
}

TEST(RenderCli, WhatItCannotUseIsRefusedByName) {
  const fs::path dir = replay_dir("refusals");
  CliRun run = tandem("render " + dir.string() + " --camera drone -o /dev/null");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("unknown camera 'drone'"), std::string::npos) << run.output;
  run = tandem("render " + dir.string() + " --at 5 -o /dev/null");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("the rehearsal runs from 0 to 0.20 s"), std::string::npos)
      << run.output;
  std::ofstream(dir / "replay.json") << R"({"format": "tandem replay 1", "end_time_s": 1})";
  run = tandem("render " + dir.string() + " -o /dev/null");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("replay.json: error: replay: missing field 'terrain'"),
            std::string::npos)
      << run.output;
}

}  // namespace
}  // namespace tandem::cli_test
