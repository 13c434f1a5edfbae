#pragma once
// The skill table (paper, Table I): which skills each machine type has, and what
// their arguments must name.

#include <span>
#include <string_view>
#include <vector>

#include "site/site.hpp"

namespace tandem::planner {

enum class ArgumentKind {
  kSelf,          ///< the machine performing the skill
  kPlace,         ///< a place of the site
  kPlaceOrTruck,  ///< a place, or a dump truck (its bed)
};

struct SkillParameter {
  std::string_view name;
  ArgumentKind kind;
  /// Place kinds that make sense here; another kind is a warning, not an error.
  std::vector<site::PlaceKind> usual_kinds;
};

struct SkillSpec {
  std::string_view name;
  site::MachineType machine_type;
  std::vector<SkillParameter> parameters;
  std::string_view description;

  /// `move(machine, destination)` as the paper writes it.
  [[nodiscard]] std::string signature() const;
};

[[nodiscard]] std::span<const SkillSpec> skill_table();
[[nodiscard]] const SkillSpec* find_skill(std::string_view name, site::MachineType type);
/// Whether any machine type has a skill of that name.
[[nodiscard]] bool is_skill_name(std::string_view name);

}  // namespace tandem::planner
