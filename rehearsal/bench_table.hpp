#pragma once
// The paper's Table II for one planner, from scenario outcomes (outcome.json of
// `tandem scenario`): SR, NN, NRF, TU and GT for single and coordinated tasks, with
// the failed scenarios and why, and the real-time factor of each rehearsal.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace tandem::rehearsal {

struct CategoryRow {
  std::string category;
  int scenarios = 0, successes = 0;  ///< scenarios whose every run succeeded
  int runs = 0, run_successes = 0;   ///< rehearsals over the category's sweeps
  /// SR: the fraction of all runs that succeeded (a plan that does not verify fails
  /// every run it was to have); the rest are means over the category.
  double sr = 0, nn = 0, nrf = 0, tu = 0, gt_s = 0;
};

struct BenchTable {
  std::string planner;
  std::vector<CategoryRow> rows;         ///< single, coordinated
  std::vector<nlohmann::json> outcomes;  ///< as given, in id order
  std::vector<nlohmann::json> broken;    ///< deliberately broken scenarios
  double wall_s = 0;                     ///< the whole benchmark
  double peak_rss_mb = 0;                ///< the largest of one rehearsal
  std::string worst;                     ///< the scenario with the fewest runs succeeding
  /// Set when any plan came from hand-written cassettes: the table is then no model's
  /// result, and its title says so.
  bool hand_written = false;

  [[nodiscard]] nlohmann::json to_json() const;
  [[nodiscard]] std::string to_markdown() const;
};

/// Aggregates outcomes (each an outcome.json, with "peak_rss_mb" when measured).
[[nodiscard]] BenchTable make_table(std::string planner, std::vector<nlohmann::json> outcomes,
                                    double wall_s);

}  // namespace tandem::rehearsal
