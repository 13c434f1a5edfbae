#pragma once
// The rehearsal report: one self-contained HTML page (inline SVG charts, frames as PNG
// files beside it) that works from a file:// URL with no network and prints well. What
// was asked, what was planned, what the verifier found, and what the twin did: each
// machine's actions and waits, the flags, the soil, the frames, the metrics.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "rehearsal/rehearsal.hpp"
#include "rehearsal/scenario.hpp"
#include "rehearsal/scenario_run.hpp"
#include "site/site.hpp"

namespace tandem::render {

/// A frame of the rehearsal, as a PNG file relative to the report.
struct FrameRef {
  std::string file;
  double time = 0;
  std::string caption;
};

/// A verifier finding, with the interleaving that shows it (empty when none).
struct ReportFinding {
  std::string text;
  std::vector<std::string> counter_example;
};

struct ReportInputs {
  std::string title;
  std::string instruction;              ///< empty when the trees were given, not planned
  std::vector<std::string> understood;  ///< the planner's restatement
  std::string action_sequence;
  std::vector<ReportFinding> findings;  ///< the verifier's
  std::vector<rehearsal::TreeSource> trees;
  std::vector<rehearsal::CriterionResult> criteria;  ///< a scenario's, when judged
  std::vector<rehearsal::SweepRun> sweep;            ///< runs of a sweep, when there was one
  std::vector<FrameRef> frames;
  std::string verdict;  ///< "SUCCESS" or "FAILED: why"
};

[[nodiscard]] std::string report_html(const ReportInputs& in, const rehearsal::RehearsalResult& r,
                                      const site::Site& site);

/// Which machine each tree drives, and its XML (for waits_of).
[[nodiscard]] std::map<std::string, std::string> trees_by_machine(
    const std::vector<rehearsal::TreeSource>& trees, const site::Site& site);

}  // namespace tandem::render
