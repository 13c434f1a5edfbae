// The report of a real rehearsal (scenario 6, planned and rehearsed by the tandem
// binary) opened in headless Chromium from a file:// URL: it renders, its frames load,
// and the browser logs no console error. Chromium is one of scripts/install-deps.sh's
// packages; the test fails, not skips, without it.

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "render/image.hpp"
#include "tests/apps/cli_run.hpp"

namespace tandem::render {
namespace {

namespace fs = std::filesystem;

std::string chromium() {
  for (const char* name : {"chromium", "chromium-browser", "google-chrome"}) {
    const std::string probe = std::string("command -v ") + name + " > /dev/null 2>&1";
    if (std::system(probe.c_str()) == 0) return name;
  }
  return "";
}

std::string read(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ReportInBrowser, Scenario6sReportRendersWithItsFramesAndNoConsoleError) {
  const std::string browser = chromium();
  ASSERT_FALSE(browser.empty()) << "no chromium: scripts/install-deps.sh installs it";
  const fs::path dir = fs::temp_directory_path() / "tandem_report_browser";
  fs::remove_all(dir);
  const cli_test::CliRun run = cli_test::tandem(
      "scenario scenarios/coordinated/06_load_and_transport.json -o " + dir.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  ASSERT_TRUE(fs::exists(dir / "report.html")) << run.output;
  const std::string html = read(dir / "report.html");
  std::size_t frames = 0;
  for (std::size_t at = html.find("<img src='"); at != std::string::npos;
       at = html.find("<img src='", at + 1)) {
    const std::size_t start = at + 10, end = html.find('\'', start);
    EXPECT_TRUE(fs::exists(dir / html.substr(start, end - start)))
        << html.substr(start, end - start);
    ++frames;
  }
  EXPECT_GE(frames, 4u);

  // Headless, as root or not, with a profile of its own (no HOME needed) and without
  // /dev/shm (small in containers); console messages and failed loads go to the log.
  const auto run_browser = [&](const std::string& flags, const fs::path& page,
                               const fs::path& log_file) {
    const std::string command = browser +
                                " --headless=new --no-sandbox --disable-gpu"
                                " --disable-dev-shm-usage --enable-logging=stderr --v=0"
                                " --user-data-dir=" +
                                (dir / "profile").string() + " " + flags + " file://" +
                                page.string() + " > " + log_file.string() + " 2>&1";
    return std::system(command.c_str());
  };
  const fs::path shot = dir / "screenshot.png", log = dir / "chromium.log";
  const int shot_status =
      run_browser("--hide-scrollbars --window-size=1100,4000 --screenshot=" + shot.string(),
                  dir / "report.html", log);
  ASSERT_EQ(shot_status, 0) << read(log);
  const std::string said = read(log);
  // Chromium logs a page's console errors and failed loads as CONSOLE lines.
  EXPECT_EQ(said.find(":CONSOLE"), std::string::npos) << said;
  EXPECT_EQ(said.find("ERR_FILE_NOT_FOUND"), std::string::npos) << said;

  // Every frame loaded: a page beside the report opens it in a frame and says how many
  // of its images the browser decoded (file:// pages may read each other only with
  // --allow-file-access-from-files).
  std::ofstream(dir / "check_images.html")
      << "<html><body><iframe id='r' src='report.html' width='1100' height='800'></iframe>"
         "<script>document.getElementById('r').onload = function () {"
         "  var imgs = this.contentDocument.images, ok = 0;"
         "  for (var i = 0; i < imgs.length; ++i) ok += imgs[i].complete && imgs[i].naturalWidth > "
         "0;"
         "  console.log('tandem-images: ' + ok + ' of ' + imgs.length + ' loaded');"
         "};</script></body></html>";
  const fs::path check_log = dir / "check_images.log";
  const int check_status = run_browser("--allow-file-access-from-files --dump-dom",
                                       dir / "check_images.html", check_log);
  ASSERT_EQ(check_status, 0) << read(check_log);
  const std::string expected =
      "tandem-images: " + std::to_string(frames) + " of " + std::to_string(frames) + " loaded";
  EXPECT_NE(read(check_log).find(expected), std::string::npos) << read(check_log);

  std::string error;
  const std::optional<Image> page = read_png(shot, &error);
  ASSERT_TRUE(page) << error;
  EXPECT_EQ(page->width, 1100);
  EXPECT_EQ(page->height, 4000);
  // The frames' sky (the renderer's clear colour) shows only if the images loaded; the
  // charts' green "true" bars only if the SVG rendered.
  std::size_t sky = 0, green = 0;
  for (int y = 0; y < page->height; ++y) {
    for (int x = 0; x < page->width; ++x) {
      const std::uint8_t* p = page->at(x, y);
      sky += std::abs(p[0] - 204) < 6 && std::abs(p[1] - 222) < 6 && std::abs(p[2] - 240) < 6;
      green += std::abs(p[0] - 89) < 6 && std::abs(p[1] - 161) < 6 && std::abs(p[2] - 79) < 6;
    }
  }
  EXPECT_GT(sky, 20000u) << "the frames' sky is missing from the screenshot";
  EXPECT_GT(green, 2000u) << "the flag chart's bars are missing from the screenshot";
  std::printf("screenshot %s: %dx%d, %zu sky pixels (frames), %zu flag-bar pixels (SVG)\n",
              shot.c_str(), page->width, page->height, sky, green);
}

}  // namespace
}  // namespace tandem::render
