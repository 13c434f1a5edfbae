// The `safety` member of a site file: which states the verifier reports as unsafe.

#include "site/site_sections.hpp"

namespace tandem::site {

void parse_safety(common::JsonReader& in, const nlohmann::json& root, Site& site) {
  const nlohmann::json* safety = in.member(root, "", "safety", false);
  if (safety == nullptr) return;
  const std::string here = "/safety";
  if (!in.expect_object(*safety, here)) return;
  in.check_keys(*safety, here,
                {"truck_moves_need_initial_pose", "release_needs_truck", "dump_needs_load",
                 "level_needs_load", "exclusive_places", "description"});
  SafetyRules& r = site.safety;
  r.truck_moves_need_initial_pose =
      in.boolean(*safety, here, "truck_moves_need_initial_pose", false)
          .value_or(r.truck_moves_need_initial_pose);
  r.release_needs_truck =
      in.boolean(*safety, here, "release_needs_truck", false).value_or(r.release_needs_truck);
  r.dump_needs_load =
      in.boolean(*safety, here, "dump_needs_load", false).value_or(r.dump_needs_load);
  r.level_needs_load =
      in.boolean(*safety, here, "level_needs_load", false).value_or(r.level_needs_load);
  if (auto places = in.strings(*safety, here, "exclusive_places", false)) {
    const std::string at = common::pointer_append(here, "exclusive_places");
    for (std::size_t i = 0; i < places->size(); ++i) {
      if (site.find_place((*places)[i]) == nullptr) {
        in.error(common::pointer_append(at, i), "unknown place '" + (*places)[i] + "'");
      }
    }
    r.exclusive_places = std::move(*places);
  }
}

}  // namespace tandem::site
