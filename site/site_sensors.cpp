// The `sensors` member of a site file: the LiDARs sensing reads.

#include "site/site_sections.hpp"

namespace tandem::site {

void parse_sensors(common::JsonReader& in, const nlohmann::json& root, Site& site) {
  const nlohmann::json* list = in.array(root, "", "sensors", false);
  if (list == nullptr) return;
  for (std::size_t i = 0; i < list->size(); ++i) {
    const std::string here = common::pointer_append("/sensors", i);
    const nlohmann::json& o = (*list)[i];
    if (!in.expect_object(o, here)) continue;
    in.check_keys(
        o, here,
        {"name", "mount", "position", "yaw_deg", "pitch_deg", "channels", "columns", "vfov_deg",
         "hfov_deg", "range_m", "noise_m", "dropout", "rate_hz", "description"});
    LidarSpec s;
    auto name = in.string(o, here, "name", true);
    s.mount = in.string(o, here, "mount", false).value_or("");
    auto position = in.numbers(o, here, "position", 3, true);
    s.yaw_deg = in.number(o, here, "yaw_deg", false).value_or(0);
    s.pitch_deg = in.number(o, here, "pitch_deg", false).value_or(0);
    const double channels = in.number(o, here, "channels", false).value_or(32);
    const double columns = in.number(o, here, "columns", false).value_or(1024);
    if (auto v = in.numbers(o, here, "vfov_deg", 2, false)) {
      s.vfov_min_deg = (*v)[0];
      s.vfov_max_deg = (*v)[1];
    }
    s.hfov_deg = in.number(o, here, "hfov_deg", false).value_or(360);
    s.range_m = in.number(o, here, "range_m", false).value_or(60);
    s.noise_m = in.number(o, here, "noise_m", false).value_or(0.01);
    s.dropout = in.number(o, here, "dropout", false).value_or(0);
    s.rate_hz = in.number(o, here, "rate_hz", false).value_or(10);
    bool ok = name && position;
    auto bad = [&](const char* key, const std::string& why) {
      in.error(common::pointer_append(here, key), why);
      ok = false;
    };
    if (!(channels >= 1 && channels <= 512 && channels == static_cast<int>(channels)))
      bad("channels", "expected 1 to 512");
    if (!(columns >= 1 && columns <= 8192 && columns == static_cast<int>(columns)))
      bad("columns", "expected 1 to 8192");
    if (!(s.vfov_max_deg > s.vfov_min_deg && s.vfov_min_deg >= -90 && s.vfov_max_deg <= 90)) {
      bad("vfov_deg", "expected [min, max] within -90..90 degrees, min < max");
    }
    if (!(s.hfov_deg > 0 && s.hfov_deg <= 360)) bad("hfov_deg", "expected 0 to 360 degrees");
    if (!(s.range_m > 0)) bad("range_m", "must be positive");
    if (!(s.noise_m >= 0)) bad("noise_m", "must not be negative");
    if (!(s.dropout >= 0 && s.dropout < 1)) bad("dropout", "expected a share from 0 to below 1");
    if (!(s.rate_hz > 0)) bad("rate_hz", "must be positive");
    if (!s.mount.empty() && site.find_machine(s.mount) == nullptr)
      bad("mount", "unknown machine '" + s.mount + "'");
    if (!ok) continue;
    s.name = *name;
    s.x = (*position)[0];
    s.y = (*position)[1];
    s.z = (*position)[2];
    s.channels = static_cast<int>(channels);
    s.columns = static_cast<int>(columns);
    site.sensors.push_back(std::move(s));
  }
  for (const DefaultFlag& f : site.default_flags) {
    if (!f.rule) continue;
    for (const std::string& name : f.rule->sensors) {
      bool known = false;
      for (const LidarSpec& s : site.sensors) known = known || s.name == name;
      if (!known) in.error("/default_flags", f.name + ": unknown sensor '" + name + "'");
    }
  }
}

}  // namespace tandem::site
