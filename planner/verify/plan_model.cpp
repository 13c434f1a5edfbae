#include "planner/verify/plan_model.hpp"

#include <algorithm>
#include <set>

namespace tandem::planner {

PlanModel model_of_plan(const ActionSequence& sequence, const site::Site& site,
                        const std::string& source, std::vector<common::Diagnostic>& diagnostics,
                        GateSemantics semantics) {
  PlanModel model;
  model.source = source;
  for (const Step& s : sequence.steps) {
    ModelStep m;
    m.number = s.number;
    m.machine = s.machine();
    m.gate = s.depends_on;
    m.semantics = semantics;
    m.on_start = s.on_start;
    m.on_done = s.on_done;
    m.location = s.location;
    m.label = s.skill + "(";
    for (std::size_t i = 0; i < s.arguments.size(); ++i)
      m.label += (i ? ", " : "") + s.arguments[i].value;
    m.label += ")";
    auto arg = [&](std::size_t i) {
      return i < s.arguments.size() ? s.arguments[i].value : std::string();
    };
    if (site.find_machine(m.machine) == nullptr) {
      diagnostics.push_back(
          {common::Severity::kError, source, s.location.line, s.location.column, "",
           "step " + std::to_string(s.number) + ": unknown machine '" + m.machine + "'"});
      continue;
    }
    if (s.skill == "initial_pose") {
      m.skill = ModelSkill::kInitialPose;
    } else if (s.skill == "excavate_and_release") {
      m.skill = ModelSkill::kExcavateAndRelease;
      m.place = arg(1);
      if (site.find_machine(arg(2)) != nullptr) {
        m.release_truck = arg(2);
      } else {
        m.release_place = arg(2);
      }
    } else if (s.skill == "level" || s.skill == "gather") {
      m.skill = s.skill == "level" ? ModelSkill::kLevel : ModelSkill::kGather;
      m.place = arg(1);
    } else if (s.skill == "move") {
      m.skill = ModelSkill::kMove;
      m.place = arg(1);
    } else if (s.skill == "dump_soil") {
      m.skill = ModelSkill::kDumpSoil;
    }
    model.steps.push_back(std::move(m));
  }
  return model;
}

std::optional<PlanModel> model_without_flag(const PlanModel& model, const std::string& flag) {
  PlanModel out = model;
  const auto drop_writes = [&](std::vector<Effect>& effects) {
    effects.erase(std::remove_if(effects.begin(), effects.end(),
                                 [&](const Effect& e) { return e.flag == flag; }),
                  effects.end());
  };
  drop_writes(out.initial_writes);
  for (ModelStep& s : out.steps) {
    if (s.gate) {
      s.gate = without_flag(*s.gate, flag);
      std::set<std::string> left;
      if (s.gate) collect_flags(*s.gate, left);
      if (left.count(flag)) return std::nullopt;
    }
    drop_writes(s.on_start);
    drop_writes(s.on_done);
  }
  return out;
}

}  // namespace tandem::planner
