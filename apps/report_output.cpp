#include "apps/report_output.hpp"

#include <algorithm>
#include <cstdio>
#include <iostream>

#include "apps/files.hpp"
#include "render/site_renderer.hpp"

namespace tandem::apps {
namespace {

// The report's frames: small, so that a long rehearsal's report is written in seconds.
constexpr int kFrameWidth = 640, kFrameHeight = 360;
constexpr std::size_t kMostFrames = 48;

struct Moment {
  double time;
  std::string caption, camera;
  std::vector<std::string> highlight;  ///< machines of a collision or broken rule
};

std::vector<Moment> moments_of(const rehearsal::RehearsalResult& r) {
  std::vector<Moment> out;
  for (const rehearsal::ActionRecord& a : r.actions) {
    if (a.plan_only) continue;
    out.push_back({a.start, a.machine + " starts " + a.command, "loading", {}});
    if (a.end >= 0)
      out.push_back(
          {a.end, a.machine + " ends " + a.command + " (" + a.status + ")", "loading", {}});
  }
  if (out.size() > kMostFrames) {
    // Evenly spread over the run, keeping the first and the last.
    std::vector<Moment> kept;
    for (std::size_t k = 0; k < kMostFrames; ++k)
      kept.push_back(out[k * (out.size() - 1) / (kMostFrames - 1)]);
    out = std::move(kept);
  }
  // A part is "machine/link": the machine is what comes before the slash.
  const auto machine_of = [](const std::string& part) { return part.substr(0, part.find('/')); };
  for (const twin::Event& e : r.events) {
    if (!rehearsal::is_unsafe(e)) continue;
    std::vector<std::string> machines = {machine_of(e.part_a)};
    if (!e.part_b.empty()) machines.push_back(machine_of(e.part_b));
    out.push_back({e.time, e.kind + ": " + e.part_a + (e.part_b.empty() ? "" : " / " + e.part_b),
                   "loading", machines});
  }
  for (const rehearsal::Violation& v : r.violations)
    out.push_back({v.time, v.kind + ": " + v.detail, "loading", v.machines});
  out.push_back({r.sim_time_s, "the end", "overview", {}});
  std::stable_sort(out.begin(), out.end(),
                   [](const Moment& a, const Moment& b) { return a.time < b.time; });
  // Moments within half a second look the same: one frame, every caption.
  std::vector<Moment> merged;
  for (Moment& m : out) {
    if (!merged.empty() && m.time - merged.back().time < 0.5 && m.camera == merged.back().camera) {
      merged.back().caption += "; " + m.caption;
      for (std::string& id : m.highlight) merged.back().highlight.push_back(std::move(id));
    } else {
      merged.push_back(std::move(m));
    }
  }
  return merged;
}

}  // namespace

bool write_report(const std::filesystem::path& dir, render::ReportInputs inputs,
                  const rehearsal::RehearsalResult& result, const site::Site& site,
                  const std::string& site_file) {
  std::error_code ec;
  std::filesystem::create_directories(dir / "frames", ec);
  // Frames of an earlier rehearsal in the same directory would be mistaken for these.
  std::vector<std::filesystem::path> stale;
  for (const auto& e : std::filesystem::directory_iterator(dir / "frames", ec)) {
    if (e.path().extension() == ".png") stale.push_back(e.path());
  }
  for (const std::filesystem::path& f : stale) std::filesystem::remove(f, ec);
  nlohmann::json replay = result.replay.to_json();
  replay["site"] = site_file;
  if (!write_file_atomically(dir / "replay.json", replay.dump() + "\n")) {
    std::cout << (dir / "replay.json").string() << ": error: cannot write the file\n";
    return false;
  }
  try {
    render::SiteRenderer renderer(site, result.replay, ".");
    render::FrameOptions frame;
    frame.width = kFrameWidth;
    frame.height = kFrameHeight;
    // A site without a loading zone is seen whole.
    const bool has_loading =
        std::any_of(site.places.begin(), site.places.end(),
                    [](const site::Place& p) { return p.kind == site::PlaceKind::kLoadingSite; });
    int n = 0;
    for (const Moment& m : moments_of(result)) {
      frame.camera = m.camera == "loading" && !has_loading ? "overview" : m.camera;
      frame.highlight = m.highlight;
      char name[64];
      std::snprintf(name, sizeof name, "frames/%03d_%07.2f.png", n++, m.time);
      std::string error;
      if (!render::write_png(dir / name, renderer.render(m.time, frame), &error)) {
        std::cout << "error: " << error << "\n";
        return false;
      }
      inputs.frames.push_back({name, m.time, m.caption});
    }
  } catch (const std::exception& e) {
    std::cout << "report: no frames (" << e.what() << ")\n";
  }
  const std::filesystem::path html = dir / "report.html";
  if (!write_file_atomically(html, render::report_html(inputs, result, site))) {
    std::cout << html.string() << ": error: cannot write the file\n";
    return false;
  }
  std::cout << "wrote " << html.string() << " (" << inputs.frames.size() << " frames)\n";
  return true;
}

}  // namespace tandem::apps
