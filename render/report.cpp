#include "render/report.hpp"

#include <cmath>
#include <map>

#include "render/html.hpp"
#include "render/timeline.hpp"

namespace tandem::render {
namespace {

// Inline, so that the page needs nothing beside it but its frames.
const char* const kStyle = R"(
body{font:14px/1.45 system-ui,sans-serif;margin:24px auto;max-width:1000px;color:#222}
h1{font-size:22px;margin:0 0 4px} h2{font-size:17px;margin:28px 0 8px;border-bottom:1px solid #ddd}
.verdict{font-weight:600;padding:6px 10px;border-radius:4px;display:inline-block}
.ok{background:#e3f4e1;color:#1d5e1a} .bad{background:#fbe3e1;color:#8a1c12}
pre{background:#f6f6f6;padding:8px;overflow-x:auto;font-size:12px}
table{border-collapse:collapse} td,th{border:1px solid #ddd;padding:3px 8px;text-align:left}
.grid{stroke:#eee} .tick{font-size:10px;fill:#666;text-anchor:middle} .tick.end{text-anchor:end}
.label{font-size:12px;fill:#222} .label.small{font-size:10px}
.action{stroke:#fff;stroke-width:.5} .action.failed{stroke:#c00;stroke-width:2}
.wait{fill:#ccc;fill-opacity:.6} .waitlabel{font-size:9px;fill:#333}
.unsafe{stroke:#d00;stroke-width:2}
.on{fill:#59a14f} .off{fill:#e6e6e6} .other{fill:#4e79a7}
.legend span{margin-right:12px;font-size:12px;white-space:nowrap}
.legend i{display:inline-block;width:10px;height:10px;margin-right:4px;vertical-align:middle}
.waitkey{background:#ccc} .unsafekey{background:#d00}
figure{display:inline-block;margin:6px;vertical-align:top;width:300px}
figure img{width:300px;border:1px solid #ccc} figcaption{font-size:11px}
@media print{body{margin:0;max-width:none} details{display:block} details>*{display:block}}
)";

std::string list(const std::vector<std::string>& items) {
  std::string s = "<ul>";
  for (const std::string& i : items) s += "<li>" + escape(i) + "</li>";
  return s + "</ul>";
}

std::string metrics(const rehearsal::RehearsalResult& r) {
  std::size_t collisions = 0;
  for (const twin::Event& e : r.events) collisions += rehearsal::is_unsafe(e);
  std::vector<std::pair<std::string, std::string>> rows = {
      {"outcome", r.outcome},
      {"simulated time", fixed(r.sim_time_s, 1) + " s"},
      {"wall time", fixed(r.wall_s, 2) + " s (" + fixed(r.real_time_factor(), 0) + "x real time)"},
      {"collisions and machines off the site", std::to_string(collisions)},
      {"broken safety rules", std::to_string(r.violations.size())},
      {"soil on the twin", fixed(r.soil_total_start, 3) + " m3 at the start, " +
                               fixed(r.soil_total_end, 3) + " m3 at the end"},
      {"LiDAR scans", std::to_string(r.scans) + " (" + std::to_string(r.rays_cast) + " of " +
                          std::to_string(r.rays_aimed) + " rays cast)"},
      {"tree events", std::to_string(r.trace_events)}};
  for (const auto& [truck, loads] : r.loads_m3) {
    std::string v;
    for (const double m3 : loads) v += (v.empty() ? "" : ", ") + fixed(m3, 3) + " m3";
    rows.push_back({"loads dumped by " + truck, v.empty() ? "none" : v});
  }
  for (const auto& [m, result] : r.tree_results) rows.push_back({"tree of " + m, result});
  std::string s = "<table>";
  for (const auto& [k, v] : rows)
    s += "<tr><th>" + escape(k) + "</th><td>" + escape(v) + "</td></tr>";
  return s + "</table>";
}

std::string unsafe_list(const rehearsal::RehearsalResult& r) {
  std::vector<std::string> items;
  for (const twin::Event& e : r.events) {
    if (rehearsal::is_unsafe(e))
      items.push_back(fixed(e.time, 2) + " s: " + e.kind + " " + e.part_a +
                      (e.part_b.empty() ? "" : " / " + e.part_b) +
                      (e.detail.empty() ? "" : " (" + e.detail + ")"));
  }
  for (const rehearsal::Violation& v : r.violations)
    items.push_back(fixed(v.time, 2) + " s: " + v.kind + ": " + v.detail);
  if (items.empty()) return "<p>None.</p>";
  return list(items);
}

}  // namespace

std::map<std::string, std::string> trees_by_machine(const std::vector<rehearsal::TreeSource>& trees,
                                                    const site::Site& site) {
  std::map<std::string, std::string> out;
  for (const rehearsal::TreeSource& t : trees) {
    const std::string m = rehearsal::machine_of_tree(t, site);
    if (!m.empty()) out[m] += t.xml;
  }
  return out;
}

std::string report_html(const ReportInputs& in, const rehearsal::RehearsalResult& r,
                        const site::Site& site) {
  const bool ok = in.verdict.rfind("SUCCESS", 0) == 0;
  std::string h = "<!DOCTYPE html>\n<html lang='en'><head><meta charset='utf-8'><title>" +
                  escape(in.title) + "</title><style>" + kStyle + "</style></head><body>\n";
  h += "<h1>" + escape(in.title) + "</h1>\n<p class='verdict " + (ok ? "ok" : "bad") + "'>" +
       escape(in.verdict) + "</p>\n";
  if (!in.instruction.empty()) h += "<h2>Instruction</h2><p>" + escape(in.instruction) + "</p>\n";
  if (!in.understood.empty()) h += "<h2>What the planner understood</h2>" + list(in.understood);
  if (!in.action_sequence.empty())
    h += "<h2>Action Sequence</h2><pre>" + escape(in.action_sequence) + "</pre>\n";
  if (!in.findings.empty()) {
    h += "<h2>Verifier</h2><ul>";
    for (const ReportFinding& f : in.findings) {
      h += "<li>" + escape(f.text);
      if (!f.counter_example.empty()) h += "<br>" + counter_example_svg(f.counter_example);
      h += "</li>";
    }
    h += "</ul>\n";
  }
  if (!in.criteria.empty()) {
    h += "<h2>Criteria</h2><table><tr><th></th><th>criterion</th><th>expected</th><th>measured</"
         "th></tr>";
    for (const rehearsal::CriterionResult& c : in.criteria) {
      h += std::string("<tr><td>") + (c.passed ? "ok" : "<b>FAIL</b>") + "</td><td>" +
           escape(c.name) + "</td><td>" + escape(c.expected) + "</td><td>" + escape(c.measured) +
           "</td></tr>";
    }
    h += "</table>\n";
  }
  h += "<h2>Collisions and broken safety rules</h2>" + unsafe_list(r);
  const std::vector<Wait> waits = waits_of(r, trees_by_machine(in.trees, site));
  h += "<h2>Timeline</h2>\n" + gantt_svg(r, waits) + "\n";
  h += "<h2>Flags</h2>\n" + flags_svg(r) + "\n";
  h += "<h2>Soil in each place</h2>\n" + soil_svg(soil_series(r.replay, site), r.sim_time_s) + "\n";
  if (!in.frames.empty()) {
    h += "<h2>Frames</h2>\n";
    for (const FrameRef& f : in.frames) {
      h += "<figure><img src='" + escape(f.file) + "' alt='" + escape(f.caption) +
           "'><figcaption>" + escape(fixed(f.time, 1) + " s: " + f.caption) +
           "</figcaption></figure>\n";
    }
  }
  h += "<h2>Metrics</h2>" + metrics(r);
  if (!in.sweep.empty()) {
    int passed = 0;
    for (const rehearsal::SweepRun& s : in.sweep) passed += s.success;
    h += "<h2>Sweep</h2><p>" + std::to_string(passed) + " of " + std::to_string(in.sweep.size()) +
         " runs met every criterion.</p><table><tr><th>seed</th><th>run</th><th>verdict</th></tr>";
    for (const rehearsal::SweepRun& s : in.sweep) {
      h += "<tr><td>" + std::to_string(s.seed) + "</td><td>" + (s.varied ? "varied" : "nominal") +
           "</td><td>" + (s.success ? "ok" : escape("FAILED: " + s.reason)) + "</td></tr>";
    }
    h += "</table>\n";
  }
  if (!in.trees.empty()) {
    h += "<h2>Behavior trees</h2>\n";
    for (const rehearsal::TreeSource& t : in.trees) {
      h += "<details><summary>" + escape(std::filesystem::path(t.file).filename().string()) +
           "</summary><pre>" + escape(t.xml) + "</pre></details>\n";
    }
  }
  h += "</body></html>\n";
  return h;
}

}  // namespace tandem::render
