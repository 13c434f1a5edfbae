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
  int scenarios = 0, successes = 0;
  double sr = 0, nn = 0, nrf = 0, tu = 0, gt_s = 0;  ///< means over the category
};

struct BenchTable {
  std::string planner;
  std::vector<CategoryRow> rows;         ///< single, coordinated
  std::vector<nlohmann::json> outcomes;  ///< as given, in id order
  std::vector<nlohmann::json> broken;    ///< deliberately broken scenarios
  double wall_s = 0;                     ///< the whole benchmark
  double peak_rss_mb = 0;                ///< the largest of one rehearsal

  [[nodiscard]] nlohmann::json to_json() const;
  [[nodiscard]] std::string to_markdown() const;
};

/// Aggregates outcomes (each an outcome.json, with "peak_rss_mb" when measured).
[[nodiscard]] BenchTable make_table(std::string planner, std::vector<nlohmann::json> outcomes,
                                    double wall_s);

}  // namespace tandem::rehearsal
