#include "planner/sequence/skills.hpp"

namespace tandem::planner {

using site::MachineType;
using site::PlaceKind;

std::string SkillSpec::signature() const {
  std::string out = std::string(name) + "(";
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    if (i > 0) out += ", ";
    out += parameters[i].name;
  }
  return out + ")";
}

std::span<const SkillSpec> skill_table() {
  static const std::vector<SkillSpec> kTable = {
      {"move",
       MachineType::kExcavator,
       {{"machine", ArgumentKind::kSelf, {}},
        {"destination",
         ArgumentKind::kPlace,
         {PlaceKind::kExcavationPoint, PlaceKind::kParking, PlaceKind::kLevelingArea,
          PlaceKind::kTemporarySite, PlaceKind::kMound}}},
       "Move the specified machine to the destination."},
      {"initial_pose",
       MachineType::kExcavator,
       {{"machine", ArgumentKind::kSelf, {}}},
       "Change the pose of the machine to its initial pose."},
      {"excavate_and_release",
       MachineType::kExcavator,
       {{"machine", ArgumentKind::kSelf, {}},
        {"excavate_place",
         ArgumentKind::kPlace,
         {PlaceKind::kMound, PlaceKind::kExcavationPoint, PlaceKind::kTemporarySite}},
        {"release_place",
         ArgumentKind::kPlaceOrTruck,
         {PlaceKind::kTemporarySite, PlaceKind::kDumpingSite, PlaceKind::kMound,
          PlaceKind::kLoadingSite}}},
       "Excavate soil from excavate_place and release it to release_place."},
      {"level",
       MachineType::kExcavator,
       {{"machine", ArgumentKind::kSelf, {}},
        {"level_place",
         ArgumentKind::kPlaceOrTruck,
         {PlaceKind::kLevelingArea, PlaceKind::kTemporarySite, PlaceKind::kDumpingSite,
          PlaceKind::kLoadingSite}}},
       "Level the soil at the specified level_place."},
      {"gather",
       MachineType::kExcavator,
       {{"machine", ArgumentKind::kSelf, {}},
        {"gather_place",
         ArgumentKind::kPlace,
         {PlaceKind::kMound, PlaceKind::kTemporarySite, PlaceKind::kLevelingArea,
          PlaceKind::kExcavationPoint}}},
       "Gather soil at the specified gather_place."},
      {"move",
       MachineType::kDumpTruck,
       {{"machine", ArgumentKind::kSelf, {}},
        {"destination",
         ArgumentKind::kPlace,
         {PlaceKind::kLoadingSite, PlaceKind::kDumpingSite, PlaceKind::kParking,
          PlaceKind::kTemporarySite}}},
       "Move the specified machine to the destination."},
      {"dump_soil",
       MachineType::kDumpTruck,
       {{"machine", ArgumentKind::kSelf, {}}},
       "Dump the loaded soil at the current location."},
  };
  return kTable;
}

const SkillSpec* find_skill(std::string_view name, MachineType type) {
  for (const SkillSpec& s : skill_table()) {
    if (s.name == name && s.machine_type == type) return &s;
  }
  return nullptr;
}

bool is_skill_name(std::string_view name) {
  for (const SkillSpec& s : skill_table()) {
    if (s.name == name) return true;
  }
  return false;
}

}  // namespace tandem::planner
