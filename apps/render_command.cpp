// tandem render DIR --at T [--camera C] [--size WxH] [--sensors] -o frame.png
//                  [--video out.mp4 [--fps N]]
// A frame of a rehearsal at simulated time T, from the replay.json the rehearsal wrote
// in DIR (nothing is simulated again); or, with --video, the whole rehearsal as a video
// through ffmpeg when it is installed.

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <regex>

#include <CLI/CLI.hpp>

#include "apps/commands.hpp"
#include "apps/diagnostics_output.hpp"
#include "common/file_io.hpp"
#include "rehearsal/replay.hpp"
#include "render/site_renderer.hpp"
#include "site/site_loader.hpp"

namespace tandem::apps {
namespace {

struct RenderOptions {
  std::string dir;
  double at = 0;
  std::string camera = "overview";
  std::string size = "1280x720";
  std::string out = "frame.png";
  std::string site;  ///< overrides the site replay.json names
  std::string video;
  int fps = 10;
  bool sensors = false;
};

bool parse_size(const std::string& text, int& w, int& h) {
  static const std::regex form("([0-9]{1,5})x([0-9]{1,5})");
  std::smatch m;
  if (!std::regex_match(text, m, form)) return false;
  w = std::stoi(m[1]);
  h = std::stoi(m[2]);
  return w >= 16 && h >= 16 && w <= 8192 && h <= 8192;
}

bool ffmpeg_installed() { return std::system("command -v ffmpeg > /dev/null 2>&1") == 0; }

int run(const RenderOptions& o) {
  render::FrameOptions frame;
  if (!parse_size(o.size, frame.width, frame.height)) {
    std::cout << "error: --size " << o.size
              << ": expected WxH, 16 to 8192 pixels each (1280x720)\n";
    return kUsage;
  }
  frame.camera = o.camera;
  frame.sensors = o.sensors;
  const std::filesystem::path file = std::filesystem::path(o.dir) / "replay.json";
  const auto text = common::read_text_file(file);
  if (!text) {
    std::cout << file.string()
              << ": error: cannot read the file (rehearse, run or scenario with -o write it)\n";
    return kUsage;
  }
  const nlohmann::json j = nlohmann::json::parse(*text, nullptr, false);
  rehearsal::Replay replay;
  try {
    replay = rehearsal::Replay::from_json(j);
  } catch (const std::exception& e) {
    std::cout << file.string() << ": error: " << e.what() << "\n";
    return kUsage;
  }
  const std::string site_file = !o.site.empty() ? o.site : j.value("site", "");
  if (site_file.empty()) {
    std::cout << file.string() << ": error: it names no site; give --site\n";
    return kUsage;
  }
  site::SiteLoadResult loaded = site::load_site_file(site_file);
  print_diagnostics(std::cout, loaded.diagnostics);
  if (!loaded.site) return kUsage;
  if (!std::isfinite(o.at) || o.at < 0 || o.at > replay.end_time + 1e-9) {
    std::printf("error: --at %.2f: the rehearsal runs from 0 to %.2f s\n", o.at, replay.end_time);
    return kUsage;
  }
  try {
    render::SiteRenderer renderer(*loaded.site, replay, ".");
    if (!o.video.empty()) {
      if (!ffmpeg_installed()) {
        std::cout << "ffmpeg is not installed: no video written (frames: render --at T)\n";
        return kOk;
      }
      const std::filesystem::path frames = std::filesystem::path(o.video).string() + ".frames";
      std::filesystem::create_directories(frames);
      int n = 0;
      for (double t = 0; t <= replay.end_time + 1e-9; t += 1.0 / o.fps) {
        char name[32];
        std::snprintf(name, sizeof name, "%06d.png", n++);
        std::string error;
        if (!render::write_png(frames / name, renderer.render(t, frame), &error)) {
          std::cout << "error: " << error << "\n";
          return kUsage;
        }
      }
      const std::string command = "ffmpeg -y -loglevel error -framerate " + std::to_string(o.fps) +
                                  " -i '" + (frames / "%06d.png").string() +
                                  "' -pix_fmt yuv420p '" + o.video + "'";
      if (std::system(command.c_str()) != 0) {
        std::cout << o.video << ": error: ffmpeg failed (frames kept in " << frames.string()
                  << ")\n";
        return kUsage;
      }
      std::filesystem::remove_all(frames);
      std::cout << "wrote " << o.video << " (" << n << " frames at " << o.fps << " fps)\n";
      return kOk;
    }
    const render::Image image = renderer.render(o.at, frame);
    std::string error;
    if (!render::write_png(o.out, image, &error)) {
      std::cout << "error: " << error << "\n";
      return kUsage;
    }
    std::printf("wrote %s (%dx%d, %s at %.2f s; %s)\n", o.out.c_str(), image.width, image.height,
                o.camera.c_str(), o.at, renderer.renderer().c_str());
    return kOk;
  } catch (const std::invalid_argument& e) {
    std::cout << "error: " << e.what() << "\n";
    return kUsage;
  } catch (const std::exception& e) {
    std::cout << "error: " << e.what() << "\n";
    return kFindings;
  }
}

}  // namespace

Command add_render(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand(
      "render", "Render a frame of a rehearsal (its replay.json) off-screen to a PNG file");
  cmd->add_option("dir", o->dir, "A directory a rehearsal wrote (replay.json)")->required();
  cmd->add_option("--at", o->at, "Simulated time, seconds")->capture_default_str();
  cmd->add_option("--camera", o->camera,
                  "overview, loading, top, follow:<machine> or place:<place>")
      ->capture_default_str();
  cmd->add_option("--size", o->size, "Width x height in pixels")->capture_default_str();
  cmd->add_option("-o,--output", o->out, "PNG file to write")->capture_default_str();
  cmd->add_option("--site", o->site, "Site file (default: the one replay.json names)");
  cmd->add_flag("--sensors", o->sensors, "Draw each LiDAR and the range it sees");
  cmd->add_option("--video", o->video, "Write the whole rehearsal as a video (needs ffmpeg)");
  cmd->add_option("--fps", o->fps, "Frames per second of --video")
      ->check(CLI::Range(1, 60))
      ->capture_default_str();
  return [o, cmd]() { return cmd->parsed() ? run(*o) : -1; };
}

}  // namespace tandem::apps
