#include "planner/llm/prompt.hpp"

#include <stdexcept>

#include "common/file_io.hpp"
#include "planner/llm/structured_plan.hpp"
#include "planner/sequence/action_sequence_printer.hpp"
#include "planner/sequence/skills.hpp"
#include "planner/sync/task.hpp"

namespace tandem::planner::llm {

PromptSet embedded_prompts();  // prompts_embedded.cpp, generated from prompts/*.txt

namespace {

std::string machines_text(const site::Site& site) {
  std::string out;
  for (const site::Machine& m : site.machines) {
    out += "- " + m.id + ": " + std::string(site::to_string(m.type)) + " (model " + m.model_name +
           "), starts at " + m.initial_place + "\n";
  }
  return out;
}

std::string skills_text(const site::Site& site) {
  std::string out;
  for (const SkillSpec& s : skill_table()) {
    if (site.machines_of_type(s.machine_type).empty()) continue;
    out += "- " + std::string(site::to_string(s.machine_type)) + ": " + s.signature() + ": " +
           std::string(s.description) + "\n";
  }
  return out;
}

std::string places_text(const site::Site& site) {
  std::string out;
  for (const site::Place& p : site.places) {
    out += "- " + p.name + " (" + std::string(site::to_string(p.kind)) + ")";
    if (!p.synonyms.empty()) {
      out += " [";
      for (std::size_t i = 0; i < p.synonyms.size(); ++i) out += (i ? ", " : "") + p.synonyms[i];
      out += "]";
    }
    out += "\n";
  }
  return out;
}

std::string default_flags_text(const site::Site& site) {
  std::string out;
  for (const site::DefaultFlag& f : site.default_flags) {
    out += "- " + f.name + " (initially " + common::to_string(f.initial) + "): " + f.description +
           "\n";
  }
  return out.empty() ? "(none)\n" : out;
}

// The sensing flag that sees a truck in a loading site, if the site has one.
std::string arrival_flag(const site::Site& site) {
  for (const site::DefaultFlag& f : site.default_flags) {
    if (!f.rule || f.rule->kind != site::SensingRuleKind::kObjectInZone) continue;
    const site::Place* p = site.find_place(f.rule->place);
    if (p && p->kind == site::PlaceKind::kLoadingSite) return f.name;
  }
  return "";
}

std::string safety_text(const site::Site& site) {
  const site::SafetyRules& r = site.safety;
  std::string out = "Safety, which the verifier checks on every interleaving:";
  if (r.truck_moves_need_initial_pose)
    out +=
        "\n   - A dump truck drives into or out of a loading site only while every excavator "
        "is in its initial pose.";
  if (r.release_needs_truck) {
    const std::string sensed = arrival_flag(site);
    out +=
        "\n   - An excavator releases soil into a truck only once the truck has stopped at "
        "the loading site: wait for a flag the truck sets on_done of its move" +
        (sensed.empty() ? std::string(".") : " and for " + sensed + ".");
  }
  if (r.dump_needs_load) out += "\n   - A dump truck dumps only when it carries soil.";
  if (r.level_needs_load)
    out += "\n   - An excavator levels the soil on a truck's bed only once a load is in it.";
  std::string exclusive;
  for (const site::Place& p : site.places) {
    if (site.is_exclusive(p)) exclusive += (exclusive.empty() ? "" : ", ") + p.name;
  }
  if (!exclusive.empty())
    out += "\n   - These places hold one machine at a time: " + exclusive + ".";
  return out;
}

// One worked example from the site's own names: a truck loaded once and sent to dump,
// or, on a site with no truck, one bucket dug to its temporary site.
struct Example {
  std::string instruction;
  Task task;
};

Example example_for(const site::Site& site) {
  Example e;
  const auto trucks = site.machines_of_type(site::MachineType::kDumpTruck);
  const auto dump = first_place_of_kind(site, site::PlaceKind::kDumpingSite);
  if (!trucks.empty() && dump) {
    const std::string& truck = trucks.front()->id;
    e.instruction = "Load " + truck + " with one bucket and send it to " + *dump + " to dump it.";
    e.task.steps = {{TaskStep::Kind::kLoad, truck, "", 1, ""},
                    {TaskStep::Kind::kTransport, truck, *dump, 1, ""}};
    return e;
  }
  const auto temporary = first_place_of_kind(site, site::PlaceKind::kTemporarySite);
  if (temporary && !site.machines_of_type(site::MachineType::kExcavator).empty()) {
    e.instruction =
        "Dig one bucket and put it at " + *temporary + ", then return to the initial pose.";
    e.task.steps = {{TaskStep::Kind::kExcavateTo, "", *temporary, 1, ""},
                    {TaskStep::Kind::kInitialPose, "", "", 1, ""}};
  }
  return e;
}

std::string example_text(const site::Site& site, const Example& e, FlagMode mode, bool structured) {
  if (e.task.steps.empty()) return "(this site has no example)";
  if (mode == FlagMode::kDerive) return task_to_json(e.task).dump(2);
  const CoordinatedPlan plan = coordinate(e.task, site);
  if (!plan.sequence) return "(this site has no example: " + plan.error + ")";
  return structured ? sequence_to_json(*plan.sequence).dump(2)
                    : print_action_sequence(*plan.sequence);
}

const std::string& get(const PromptSet& set, const std::string& name) {
  const auto it = set.find(name);
  if (it == set.end()) throw std::runtime_error("no prompt template '" + name + "'");
  return it->second;
}

std::string reply_format(const PromptSet& set, FlagMode mode, bool structured) {
  if (mode == FlagMode::kDerive) return get(set, "reply_task");
  return get(set, structured ? "reply_json" : "reply_text");
}

}  // namespace

PromptSet builtin_prompts() { return embedded_prompts(); }

std::optional<ActionSequence> example_plan(const site::Site& site) {
  const Example example = example_for(site);
  if (example.task.steps.empty()) return std::nullopt;
  CoordinatedPlan plan = coordinate(example.task, site);
  return std::move(plan.sequence);
}

PromptSet prompts_with_overrides(const std::filesystem::path& dir) {
  PromptSet set = builtin_prompts();
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    if (entry.path().extension() != ".txt") continue;
    const std::string name = entry.path().stem().string();
    if (!set.count(name)) {
      std::string known;
      for (const auto& [n, _] : set) known += (known.empty() ? "" : ", ") + n;
      throw std::runtime_error(entry.path().string() + ": no prompt is called '" + name +
                               "' (the prompts are " + known + ")");
    }
    const std::optional<std::string> text = common::read_text_file(entry.path());
    if (!text) throw std::runtime_error(entry.path().string() + ": cannot read the file");
    set[name] = *text;
  }
  if (ec) throw std::runtime_error(dir.string() + ": cannot list the directory: " + ec.message());
  return set;
}

std::string fill(const std::string& text, const std::map<std::string, std::string>& values) {
  std::string out;
  std::size_t at = 0;
  while (true) {
    const std::size_t open = text.find("{{", at);
    if (open == std::string::npos) break;
    const std::size_t close = text.find("}}", open + 2);
    if (close == std::string::npos) break;
    const std::string name = text.substr(open + 2, close - open - 2);
    const auto it = values.find(name);
    if (it == values.end())
      throw std::runtime_error("the prompt's placeholder {{" + name + "}} has no value");
    out += text.substr(at, open - at) + it->second;
    at = close + 2;
  }
  return out + text.substr(at);
}

Prompts plan_prompts(const PromptSet& set, const site::Site& site, const std::string& instruction,
                     FlagMode mode, bool structured) {
  const Example example = example_for(site);
  const std::string intro =
      mode == FlagMode::kDerive
          ? "You write the work each machine must do, in the order it is to happen; the "
            "coordination between the machines is added for you."
          : "You write an Action Sequence: numbered steps, each one skill of one machine, "
            "synchronized between machines by flags on a shared blackboard.";
  const std::map<std::string, std::string> values = {
      {"mode_intro", intro},
      {"site_name", site.name},
      {"site_description", site.description},
      {"machines", machines_text(site)},
      {"skills", skills_text(site)},
      {"places", places_text(site)},
      {"default_flags", default_flags_text(site)},
      {"safety_rules", safety_text(site)},
      {"example_instruction", example.instruction},
      {"example", example_text(site, example, mode, structured)},
      {"reply_format", reply_format(set, mode, structured)},
      {"instruction", instruction}};
  Prompts p;
  p.system = fill(get(set, "site"), values) + "\n" +
             fill(get(set, mode == FlagMode::kDerive ? "task" : "sequence"), values);
  p.user = fill(get(set, "user"), values);
  return p;
}

std::string repair_prompt(const PromptSet& set, const std::string& findings, FlagMode mode,
                          bool structured) {
  return fill(get(set, "repair"),
              {{"findings", findings}, {"reply_format", reply_format(set, mode, structured)}});
}

Prompts tree_prompts(const PromptSet& set, const site::Site& site, const std::string& sequence,
                     const TreePromptInputs& inputs, bool structured) {
  const std::map<std::string, std::string> values = {
      {"dialect", inputs.dialect == "ros2-tms"
                      ? "in the 3.x form ROS2-TMS writes (main_tree_to_execute, <Action ID=...>)"
                      : "version 4 (BTCPP_format=\"4\", a node's name as its element)"},
      {"site_name", site.name},
      {"site_description", site.description},
      {"machines", machines_text(site)},
      {"places", places_text(site)},
      {"default_flags", default_flags_text(site)},
      {"catalog", inputs.catalog},
      {"safety_rules", safety_text(site)},
      {"example_sequence", inputs.example_sequence},
      {"example_trees", inputs.example_trees},
      {"reply_format", get(set, structured ? "reply_trees_json" : "reply_trees_text")},
      {"sequence", sequence}};
  return {fill(get(set, "trees"), values), fill(get(set, "trees_user"), values)};
}

std::string tree_repair_prompt(const PromptSet& set, const std::string& findings, bool structured) {
  return fill(get(set, "repair_trees"),
              {{"findings", findings},
               {"reply_format", get(set, structured ? "reply_trees_json" : "reply_trees_text")}});
}

}  // namespace tandem::planner::llm
