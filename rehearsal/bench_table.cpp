#include "rehearsal/bench_table.hpp"

#include <algorithm>
#include <cstdio>

namespace tandem::rehearsal {
namespace {

// Runs a scenario was to have and runs that succeeded; an outcome without a sweep is
// one run.
std::pair<int, int> runs_of(const nlohmann::json& o) {
  const int runs = std::max(1, o.value("run_count", 1));
  const int passed = o.contains("run_successes") ? o.value("run_successes", 0)
                                                 : (o.value("success", false) ? 1 : 0);
  return {runs, passed};
}

std::string fmt(const char* f, double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

}  // namespace

BenchTable make_table(std::string planner, std::vector<nlohmann::json> outcomes, double wall_s) {
  BenchTable t;
  t.planner = std::move(planner);
  t.wall_s = wall_s;
  std::sort(outcomes.begin(), outcomes.end(), [](const nlohmann::json& a, const nlohmann::json& b) {
    return a.value("id", "") < b.value("id", "");
  });
  for (const nlohmann::json& o : outcomes) {
    for (const char* stage : {"stage1", "stage2"}) {
      const nlohmann::json details =
          o.contains("plan") ? o["plan"].value(stage, nlohmann::json()) : nlohmann::json();
      if (details.is_object() && details.value("replayed_hand_written", false))
        t.hand_written = true;
    }
  }
  double worst_fraction = 1;
  for (const char* category : {"single", "coordinated"}) {
    CategoryRow row;
    row.category = category;
    for (const nlohmann::json& o : outcomes) {
      if (o.value("category", "") != category) continue;
      ++row.scenarios;
      row.successes += o.value("success", false) ? 1 : 0;
      const auto [runs, passed] = runs_of(o);
      row.runs += runs;
      row.run_successes += passed;
      const double fraction = static_cast<double>(passed) / runs;
      if (fraction < worst_fraction) {
        worst_fraction = fraction;
        t.worst = o.value("id", "") + " (" + std::to_string(passed) + " of " +
                  std::to_string(runs) + " runs)";
      }
      const nlohmann::json& p = o["plan"];
      row.nn += p.value("nodes", 0);
      row.nrf += p.value("redundant_flags", 0);
      row.tu += p.value("tokens", 0);
      row.gt_s += p.value("seconds", 0.0);
    }
    if (row.scenarios > 0) {
      const double n = row.scenarios;
      row.sr = row.runs > 0 ? static_cast<double>(row.run_successes) / row.runs : 0;
      row.nn /= n;
      row.nrf /= n;
      row.tu /= n;
      row.gt_s /= n;
    }
    t.rows.push_back(row);
  }
  for (nlohmann::json& o : outcomes) {
    t.peak_rss_mb = std::max(t.peak_rss_mb, o.value("peak_rss_mb", 0.0));
    (o.value("category", "") == "broken" ? t.broken : t.outcomes).push_back(std::move(o));
  }
  return t;
}

nlohmann::json BenchTable::to_json() const {
  nlohmann::json rows_json = nlohmann::json::array();
  for (const CategoryRow& r : rows) {
    rows_json.push_back({{"category", r.category},
                         {"scenarios", r.scenarios},
                         {"successes", r.successes},
                         {"runs", r.runs},
                         {"run_successes", r.run_successes},
                         {"SR", r.sr},
                         {"NN", r.nn},
                         {"NRF", r.nrf},
                         {"TU", r.tu},
                         {"GT_s", r.gt_s}});
  }
  nlohmann::json failed = nlohmann::json::array();
  for (const nlohmann::json& o : outcomes) {
    if (!o.value("success", false)) failed.push_back({{"id", o["id"]}, {"reason", o["reason"]}});
  }
  return {{"planner", planner},    {"hand_written_cassettes", hand_written},
          {"table", rows_json},    {"failed", failed},
          {"scenarios", outcomes}, {"broken", broken},
          {"wall_time_s", wall_s}, {"peak_rss_mb", peak_rss_mb},
          {"worst", worst}};
}

std::string BenchTable::to_markdown() const {
  std::string md = hand_written
                       ? "**Replayed from hand-written cassettes (origin \"hand\"): no model wrote "
                         "these replies; the table tests tandem's LLM path, not a model.**\n\n"
                       : "";
  md += "| Planner | Task | SR | NN | NRF | TU | GT (s) |\n|---|---|---|---|---|---|---|\n";
  for (const CategoryRow& r : rows) {
    md += "| " + planner + " | " + r.category + " (" + std::to_string(r.scenarios) + ") | " +
          fmt("%.2f", r.sr) + " | " + fmt("%.2f", r.nn) + " | " + fmt("%.2f", r.nrf) + " | " +
          fmt("%.0f", r.tu) + " | " + fmt("%.4f", r.gt_s) + " |\n";
  }
  int all_runs = 0, all_passed = 0;
  for (const CategoryRow& r : rows) {
    all_runs += r.runs;
    all_passed += r.run_successes;
  }
  md += "\nSR over " + std::to_string(all_runs) + " rehearsals (" + std::to_string(all_passed) +
        " succeeded); worst scenario: " + (worst.empty() ? "none failed" : worst) + ".\n";
  md +=
      "\n| Scenario | Task | Result | Runs | Simulated (s) | Wall (s) | Real-time factor | Peak "
      "RSS (MB) |\n"
      "|---|---|---|---|---|---|---|---|\n";
  for (const nlohmann::json& o : outcomes) {
    const auto [asked, passed] = runs_of(o);
    md += "| " + o.value("id", "") + " | " + o.value("category", "") + " | " +
          (o.value("success", false) ? "success" : "FAILED") + " | " + std::to_string(passed) +
          "/" + std::to_string(asked) + " | " + fmt("%.1f", o.value("sim_time_s", 0.0)) + " | " +
          fmt("%.1f", o.value("wall_time_s", 0.0)) + " | " +
          fmt("%.0fx", o.value("real_time_factor", 0.0)) + " | " +
          fmt("%.0f", o.value("peak_rss_mb", 0.0)) + " |\n";
  }
  bool any_failed = false;
  for (const nlohmann::json& o : outcomes) {
    if (o.value("success", false)) continue;
    if (!any_failed) md += "\nFailed scenarios:\n\n";
    any_failed = true;
    md += "- " + o.value("id", "") + ": " + o.value("reason", "") + "\n";
  }
  if (!broken.empty()) {
    md += "\nDeliberately broken plans (each must fail for its stated reason):\n\n";
    for (const nlohmann::json& o : broken) {
      md += "- " + o.value("id", "") + ": " +
            (o.value("failed_as_expected", false) ? "failed as expected" : "NOT as expected") +
            " — " + o.value("reason", "") + "\n";
    }
  }
  md += "\nWhole benchmark: " + fmt("%.1f", wall_s) + " s wall; largest rehearsal peak RSS " +
        fmt("%.0f", peak_rss_mb) + " MB.\n";
  return md;
}

}  // namespace tandem::rehearsal
