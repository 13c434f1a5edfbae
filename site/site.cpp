#include "site/site.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <numbers>
#include <utility>

namespace tandem::site {
namespace {

constexpr std::array<std::pair<PlaceKind, std::string_view>, 7> kPlaceKinds{{
    {PlaceKind::kMound, "mound"},
    {PlaceKind::kLoadingSite, "loading_site"},
    {PlaceKind::kDumpingSite, "dumping_site"},
    {PlaceKind::kTemporarySite, "temporary_site"},
    {PlaceKind::kExcavationPoint, "excavation_point"},
    {PlaceKind::kLevelingArea, "leveling_area"},
    {PlaceKind::kParking, "parking"},
}};

constexpr std::array<std::pair<SensingRuleKind, std::string_view>, 3> kRuleKinds{{
    {SensingRuleKind::kObjectInZone, "object_in_zone"},
    {SensingRuleKind::kContainerVolume, "container_volume"},
    {SensingRuleKind::kPileVolume, "pile_volume"},
}};

template <typename Enum, std::size_t N>
std::string_view name_of(const std::array<std::pair<Enum, std::string_view>, N>& table, Enum e) {
  for (const auto& [value, name] : table) {
    if (value == e) return name;
  }
  return "?";
}

template <typename Enum, std::size_t N>
std::optional<Enum> value_of(const std::array<std::pair<Enum, std::string_view>, N>& table,
                             std::string_view text) {
  for (const auto& [value, name] : table) {
    if (name == text) return value;
  }
  return std::nullopt;
}

// Lower case, with spaces, dashes and underscores folded to one '_'.
std::string fold_word(std::string_view text) {
  std::string out;
  for (char c : text) {
    if (c == ' ' || c == '_' || c == '-') {
      if (!out.empty() && out.back() != '_') out += '_';
    } else {
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  return out;
}

}  // namespace

std::string_view to_string(PlaceKind kind) { return name_of(kPlaceKinds, kind); }
std::optional<PlaceKind> parse_place_kind(std::string_view text) {
  return value_of(kPlaceKinds, text);
}

bool accepts_soil_by_default(PlaceKind kind) {
  return kind == PlaceKind::kMound || kind == PlaceKind::kDumpingSite ||
         kind == PlaceKind::kTemporarySite || kind == PlaceKind::kLevelingArea;
}

std::string_view to_string(MachineType type) {
  return type == MachineType::kExcavator ? "excavator" : "dump_truck";
}
std::optional<MachineType> parse_machine_type(std::string_view text) {
  if (text == "excavator") return MachineType::kExcavator;
  if (text == "dump_truck") return MachineType::kDumpTruck;
  return std::nullopt;
}

std::string_view to_string(SensingRuleKind kind) { return name_of(kRuleKinds, kind); }
std::optional<SensingRuleKind> parse_sensing_rule_kind(std::string_view text) {
  return value_of(kRuleKinds, text);
}

std::string_view record_schema_name(const RecordValue& value) {
  struct Visitor {
    std::string_view operator()(const JointPose&) const { return "joint_pose"; }
    std::string_view operator()(const PositionWithAngle&) const { return "position_with_angle"; }
    std::string_view operator()(const Waypoints&) const { return "waypoints"; }
    std::string_view operator()(const TargetAngle&) const { return "target_angle"; }
  };
  return std::visit(Visitor{}, value);
}

double Pile::volume_m3() const { return std::numbers::pi * radius_m * radius_m * height_m / 3; }

double Site::bucket_m3() const {
  double largest = 0;
  for (const Machine& m : machines) largest = std::max(largest, m.bucket_m3.value_or(0));
  return largest;
}

double Site::pile_m3(std::string_view place) const {
  double m3 = 0;
  for (const Pile& pile : terrain.piles) {
    if (pile.place == place) m3 += pile.volume_m3();
  }
  return m3;
}

std::optional<int> Site::pile_buckets(std::string_view place) const {
  const Place* p = find_place(place);
  if (p != nullptr && p->kind == PlaceKind::kExcavationPoint) return std::nullopt;
  const double m3 = pile_m3(place);
  if (m3 <= 0) return 0;
  if (bucket_m3() <= 0) return std::nullopt;
  // Slack for a volume stated to the bucket: 1.6 m3 is two buckets of 0.8.
  return static_cast<int>(m3 / bucket_m3() + 1e-9);
}

std::string Site::why_dug_out(std::string_view place, int put, int dug) const {
  const double m3 = pile_m3(place);
  std::string why;
  if (m3 > 0) {
    char pile[160];
    std::snprintf(pile, sizeof pile, "its pile of %.1f m3 holds %d buckets of %.1f m3", m3,
                  pile_buckets(place).value_or(0), bucket_m3());
    why = pile;
  } else {
    why = "the site's terrain has no pile there";
  }
  if (put > 0) {
    why += ", earlier steps put " + std::to_string(put) + " there";
  } else if (m3 <= 0) {
    why += " and no earlier step puts soil there";
  }
  return why + ", and " + std::to_string(dug) + (dug == 1 ? " has" : " have") + " been dug";
}

std::optional<int> Site::bed_buckets(const Machine& truck) const {
  if (!truck.payload_t || !terrain.soil_density_t_m3 || bucket_m3() <= 0) return std::nullopt;
  // Slack for a payload stated to the bucket.
  return static_cast<int>(*truck.payload_t / (*terrain.soil_density_t_m3 * bucket_m3()) + 1e-9);
}

std::string Site::why_overloaded(const Machine& truck, int buckets) const {
  const double density = terrain.soil_density_t_m3.value_or(0);
  char why[200];
  std::snprintf(why, sizeof why,
                "%d buckets of %.1f m3 at %.1f t/m3 are %.1f t, over its payload of %.1f t (%d "
                "buckets)",
                buckets, bucket_m3(), density, buckets * bucket_m3() * density,
                truck.payload_t.value_or(0), bed_buckets(truck).value_or(0));
  return why;
}

const Place* Site::find_place(std::string_view place_name) const {
  for (const Place& p : places) {
    if (p.name == place_name) return &p;
  }
  return nullptr;
}

const Place* Site::find_place_by_word(std::string_view words) const {
  const std::string key = fold_word(words);
  for (const Place& p : places) {
    if (fold_word(p.name) == key) return &p;
    for (const std::string& s : p.synonyms) {
      if (fold_word(s) == key) return &p;
    }
  }
  return nullptr;
}

const Machine* Site::find_machine(std::string_view id) const {
  for (const Machine& m : machines) {
    if (m.id == id) return &m;
  }
  return nullptr;
}

const Machine* Site::find_machine_by_model(std::string_view model_name) const {
  for (const Machine& m : machines) {
    if (m.model_name == model_name) return &m;
  }
  return nullptr;
}

const Record* Site::find_record(std::string_view model_name, std::string_view record_name) const {
  for (const Record& r : records) {
    if (r.model_name == model_name && r.record_name == record_name) return &r;
  }
  return nullptr;
}

const Path* Site::find_path(std::string_view machine, std::string_view from,
                            std::string_view to) const {
  for (const Path& p : paths) {
    if (p.machine == machine && p.from == from && p.to == to) return &p;
  }
  return nullptr;
}

const DefaultFlag* Site::find_default_flag(std::string_view flag_name) const {
  for (const DefaultFlag& f : default_flags) {
    if (f.name == flag_name) return &f;
  }
  return nullptr;
}

std::vector<const Machine*> Site::machines_of_type(MachineType type) const {
  std::vector<const Machine*> out;
  for (const Machine& m : machines) {
    if (m.type == type) out.push_back(&m);
  }
  return out;
}

std::optional<std::string> Site::write_refusal(std::string_view writer, std::string_view flag,
                                               const common::FlagValue& value) const {
  if (find_default_flag(flag) != nullptr) return default_flag_refusal(writer, flag, value);
  bool name_matched = false;
  for (const WriteRule& rule : write_rules) {
    if (rule.writer != writer) continue;
    const bool matches = std::any_of(rule.patterns.begin(), rule.patterns.end(),
                                     [&](const std::string& p) { return glob_match(p, flag); });
    if (!matches) continue;
    name_matched = true;
    if (!rule.values ||
        std::find(rule.values->begin(), rule.values->end(), value) != rule.values->end()) {
      return std::nullopt;
    }
  }
  // Name what the writer may write freely, so the message says how to fix the plan.
  std::string own;
  for (const WriteRule& rule : write_rules) {
    if (rule.writer != writer || rule.values) continue;
    for (const std::string& p : rule.patterns) own += (own.empty() ? "" : ", ") + p;
  }
  const std::string hint = own.empty() ? "" : " (its own flags: " + own + ")";
  if (name_matched) {
    return "'" + std::string(writer) + "' may write " + std::string(flag) + " but not the value " +
           common::to_string(value) + hint;
  }
  return "no write rule lets '" + std::string(writer) + "' write " + std::string(flag) + hint;
}

std::optional<std::string> Site::default_flag_refusal(std::string_view writer,
                                                      std::string_view flag,
                                                      const common::FlagValue& value) const {
  const DefaultFlag* d = find_default_flag(flag);
  if (d == nullptr || d->owner == writer || is_allowed_reset(writer, flag, value))
    return std::nullopt;
  const bool reset = std::get_if<bool>(&value) != nullptr && !std::get<bool>(value);
  return std::string(flag) + " is a default flag owned by '" + d->owner + "'; '" +
         std::string(writer) + "' may not write it" +
         (reset && find_machine(writer) != nullptr
              ? " (a site whose trees reset default flags at their start says "
                "\"default_flag_resets\": \"allow_false\")"
              : "");
}

bool Site::is_allowed_reset(std::string_view writer, std::string_view flag,
                            const common::FlagValue& value) const {
  const DefaultFlag* d = find_default_flag(flag);
  return machines_reset_default_flags && d != nullptr && d->owner != writer &&
         find_machine(writer) != nullptr && std::get_if<bool>(&value) != nullptr &&
         !std::get<bool>(value);
}

bool glob_match(std::string_view pattern, std::string_view text) {
  // Iterative matcher with single-star backtracking: linear in practice.
  std::size_t p = 0, t = 0, star = std::string_view::npos, mark = 0;
  while (t < text.size()) {
    if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      mark = t;
    } else if (p < pattern.size() && pattern[p] == text[t]) {
      ++p;
      ++t;
    } else if (star != std::string_view::npos) {
      p = star + 1;
      t = ++mark;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

bool point_in_polygon(const std::vector<Point2>& polygon, Point2 p) {
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Point2& a = polygon[i];
    const Point2& b = polygon[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) {
      inside = !inside;
    }
  }
  return inside;
}

std::optional<std::string_view> role_schema(MachineType type, std::string_view role) {
  struct Role {
    MachineType type;
    std::string_view role;
    std::string_view schema;
  };
  static constexpr Role kRoles[] = {
      // Place roles, performed by an excavator at that place.
      {MachineType::kExcavator, "excavate", "position_with_angle"},
      {MachineType::kExcavator, "release", "joint_pose"},
      {MachineType::kExcavator, "level", "position_with_angle"},
      {MachineType::kExcavator, "gather", "position_with_angle"},
      // Machine roles.
      {MachineType::kExcavator, "initial_pose", "joint_pose"},
      {MachineType::kExcavator, "hold_soil_while_elevating", "joint_pose"},
      {MachineType::kExcavator, "hold_soil_while_turning", "joint_pose"},
      {MachineType::kExcavator, "release_bucket", "target_angle"},
      {MachineType::kDumpTruck, "dump_raise", "target_angle"},
      {MachineType::kDumpTruck, "dump_lower", "target_angle"},
  };
  for (const Role& r : kRoles) {
    if (r.type == type && r.role == role) return r.schema;
  }
  return std::nullopt;
}

std::string Place::record_for(std::string_view role, std::string_view stand) const {
  auto it = records.find(std::string(role) + "@" + std::string(stand));
  if (it == records.end()) it = records.find(std::string(role));
  return it == records.end() ? std::string() : it->second;
}

bool Site::is_exclusive(const Place& place) const {
  if (!safety.exclusive_places) {
    return place.kind == PlaceKind::kLoadingSite || place.kind == PlaceKind::kDumpingSite;
  }
  const auto& listed = *safety.exclusive_places;
  return std::find(listed.begin(), listed.end(), place.name) != listed.end();
}

}  // namespace tandem::site
