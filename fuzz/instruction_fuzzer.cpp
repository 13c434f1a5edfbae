// Fuzzes the offline planner's reading of English instructions (untrusted text) on the
// three sites: it must plan or report, never crash; and a plan it returns must pass its
// own check, compile and verify (the planner returns an error instead of a plan that
// fails any of them).

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "planner/offline/offline_planner.hpp"
#include "planner/plan_pipeline.hpp"
#include "site/site_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tandem;
  static const site::SiteLoadResult kSites[] = {
      site::load_site_file("assets/sites/paper_site.json"),
      site::load_site_file("assets/sites/two_trucks.json"),
      site::load_site_file("assets/sites/three_carriers.json")};
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (const site::SiteLoadResult& loaded : kSites) {
    if (!loaded.site) continue;
    const planner::OfflinePlan plan = planner::plan_offline(text, *loaded.site);
    if (!plan.sequence) continue;
    const planner::PipelineResult r =
        planner::check_compile_verify(*plan.sequence, *loaded.site, {}, "fuzz");
    if (!r.compiled_ok() || !r.verified || !r.verified->ok()) {
      std::fprintf(stderr, "the offline planner returned a plan that fails its own %s on %s\n",
                   !r.compiled_ok() ? "check or compiler" : "verification",
                   loaded.site->name.c_str());
      std::abort();
    }
  }
  return 0;
}
