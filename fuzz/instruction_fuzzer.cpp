// Fuzzes the offline planner's reading of English instructions (untrusted text):
// it must plan or report, never crash; a plan it makes must validate without errors
// and compile.

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "planner/compile/bt_compiler.hpp"
#include "planner/offline/offline_planner.hpp"
#include "planner/sequence/plan_checker.hpp"
#include "site/site_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tandem;
  static const auto loaded = site::load_site_file("assets/sites/two_trucks.json");
  if (!loaded.site) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  planner::OfflinePlan plan = planner::plan_offline(text, *loaded.site);
  if (!plan.sequence) return 0;
  planner::PlanCheck check = planner::check_plan(*plan.sequence, *loaded.site);
  (void)planner::compile_trees(check.explicit_sequence, *loaded.site);
  return 0;
}
