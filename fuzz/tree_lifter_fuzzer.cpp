// Fuzzes lifting trees into the verifier's model (trees come from LLMs and files):
// every input is reported or lifted, and a lifted model is verified, never a crash.

#include <cstdint>
#include <string>

#include "planner/verify/model_checker.hpp"
#include "planner/verify/tree_lifter.hpp"
#include "site/site_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tandem;
  static const auto loaded = site::load_site_file("assets/sites/paper_site.json");
  if (!loaded.site) return 0;
  std::vector<common::Diagnostic> diagnostics;
  const planner::PlanModel model =
      planner::lift_trees({{"fuzz.xml", std::string(reinterpret_cast<const char*>(data), size)}},
                          *loaded.site, diagnostics);
  planner::VerifyOptions options;
  options.max_states = 20000;
  (void)planner::verify_model(model, *loaded.site, options);
  return 0;
}
