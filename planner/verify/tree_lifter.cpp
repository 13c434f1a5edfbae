#include "planner/verify/tree_lifter.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <string_view>

#include <tinyxml2.h>

#include "executor/nodes/machine_action_node.hpp"
#include "executor/xml_loader.hpp"
#include "planner/verify/gate_expression.hpp"

namespace tandem::planner {
namespace {

using tinyxml2::XMLElement;

// A leaf that moves a machine (or only checks that it could: plan_only).
struct Action {
  std::string command;  ///< hal command name
  std::string record;
  bool plan_only = false;
};

struct Block {
  std::optional<FlagExpr> gate;
  std::vector<Effect> on_start, on_done;
  std::vector<Action> actions;
  int line = 0;
};

std::string_view tag(const XMLElement& e) {
  // ROS2-TMS writes <Action ID="X"/>, v4 writes <X/>; <SubTree ID=...> is a SubTree.
  const std::string_view name = e.Name();
  const char* id = e.Attribute("ID");
  const bool generic =
      name == "Action" || name == "Condition" || name == "Decorator" || name == "Control";
  return generic && id != nullptr ? id : name;
}

// The gate's readers below `e`: local key -> the global flag copied into it.
void collect_readers(const XMLElement& e, std::map<std::string, std::string>& out) {
  for (const XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) {
    const char* key = c->Attribute("output_port");
    const char* flag = c->Attribute("mongo_param_name");
    if (key && flag) out[key] = flag;
    collect_readers(*c, out);
  }
}

const XMLElement* find_condition(const XMLElement& e) {
  if (tag(e) == "ConditionalExpression") return &e;
  for (const XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (const XMLElement* f = find_condition(*c)) return f;
  }
  return nullptr;
}

// RetryUntilSuccessful(-1) over readers and a ConditionalExpression: a flag gate.
bool is_gate(const XMLElement& e) {
  return tag(e) == "RetryUntilSuccessful" && e.Attribute("num_attempts", "-1") &&
         find_condition(e) && !e.FirstChildElement()->FirstChildElement("Delay");
}

// A SetLocalBlackboard below `e` sets local key `key` to true.
bool sets_key(const XMLElement& e, const char* key) {
  for (const XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (tag(*c) == "SetLocalBlackboard" && c->Attribute("output_key", key) &&
        c->Attribute("value", "true"))
      return true;
    if (sets_key(*c, key)) return true;
  }
  return false;
}

// Why the model cannot follow `e`, or empty when it can. The model runs each gated
// block once, in order; nodes that choose, repeat, run children side by side, include
// other trees or carry scripted pre/post conditions would make it another program.
std::string unmodelled(const XMLElement& e) {
  for (const tinyxml2::XMLAttribute* a = e.FirstAttribute(); a; a = a->Next()) {
    const std::string_view name = a->Name();
    if (!name.empty() && name[0] == '_' && name != "_description" && name != "_uid")
      return "its pre/post condition " + std::string(name);
  }
  if (std::string_view(e.Name()) == "BehaviorTree") return "";
  const std::string_view t = tag(e);
  static const std::set<std::string_view> kLeaves = {
      "MongoValueWriter", "DBWriter",     "LeafNodeZx200", "LeafNodeMst110cr",
      "MachineCommand",   "WaitForClick", "AlwaysSuccess"};
  if (t == "Sequence" || t == "Delay" || kLeaves.count(t)) return "";
  if (t == "ReactiveSequence") {
    return e.FirstChildElement() && is_gate(*e.FirstChildElement())
               ? ""
               : "a ReactiveSequence whose first child is not a flag gate";
  }
  if (t == "RetryUntilSuccessful") {
    // The compiler's reachability check: a few attempts at a plan-only command.
    const XMLElement* delay = e.FirstChildElement("Delay");
    const XMLElement* leaf = delay ? delay->FirstChildElement() : nullptr;
    const bool check =
        leaf && leaf->NextSiblingElement() == nullptr &&
        (leaf->BoolAttribute("plan_only") ||
         std::string_view(leaf->Attribute("subtask_name") ? leaf->Attribute("subtask_name") : "")
             .ends_with("_plan"));
    return check ? "" : "a retry that is not a flag gate or a plan-only check";
  }
  if (t == "KeepRunningUntilFlgup") {
    // The authors' loop: a body of sequences that sets its key ends it after one pass.
    const char* key = e.Attribute("key");
    return key && sets_key(e, key) ? "" : "a loop whose body never sets its key";
  }
  if (t == "SetLocalBlackboard") return "";
  return "the verifier has no model of this node";
}

// "MST110CR_BT/Sequence/KeepRunningUntilFlgup/Sequence", from the tree down.
std::string path_of(const XMLElement& e) {
  std::string out;
  for (const XMLElement* p = &e; p != nullptr;
       p = p->Parent() ? p->Parent()->ToElement() : nullptr) {
    if (std::string_view(p->Name()) == "root") break;
    const bool tree = std::string_view(p->Name()) == "BehaviorTree" && p->Attribute("ID");
    const std::string part(tree ? std::string_view(p->Attribute("ID")) : tag(*p));
    out = out.empty() ? part : part + "/" + out;
  }
  return out;
}

class Lifter {
 public:
  Lifter(const site::Site& site, const std::string& file, std::vector<common::Diagnostic>& out)
      : site_(site), file_(file), out_(out) {}

  // Leaves of `e` in order into `block`; a gated ReactiveSequence closes the block.
  void walk(const XMLElement& e, std::vector<Block>& blocks) {
    const std::string_view t = tag(e);
    if (const std::string why = unmodelled(e); !why.empty()) {
      error(e.GetLineNum(), "cannot model " + std::string(t) + " at " + path_of(e) + ": " + why +
                                "; no verdict on this tree");
      return;
    }
    if (t == "ReactiveSequence" && e.FirstChildElement() && is_gate(*e.FirstChildElement())) {
      close(blocks);
      Block gated;
      gated.line = e.GetLineNum();
      const XMLElement& retry = *e.FirstChildElement();
      const XMLElement& condition = *find_condition(retry);
      std::map<std::string, std::string> readers;
      collect_readers(retry, readers);
      const char* text = condition.Attribute("conditional_expression");
      auto gate = internal::gate_expression(text ? text : "", readers);
      if (auto* expr = std::get_if<FlagExpr>(&gate)) {
        gated.gate = std::move(*expr);
      } else {
        error(condition.GetLineNum(), "cannot model the gate '" + std::string(text ? text : "") +
                                          "' at " + path_of(condition) + ": " +
                                          std::get<std::string>(gate) +
                                          "; no verdict on this tree");
      }
      open_ = &gated;
      for (const XMLElement* c = e.FirstChildElement()->NextSiblingElement(); c;
           c = c->NextSiblingElement()) {
        walk(*c, blocks);
      }
      open_ = nullptr;
      blocks.push_back(std::move(gated));
      return;
    }
    if (e.Attribute("mongo_param_name") && e.Attribute("input_value")) {
      Block& b = current(e);
      const bool moved = std::any_of(b.actions.begin(), b.actions.end(),
                                     [](const Action& a) { return !a.plan_only; });
      (moved ? b.on_done : b.on_start)
          .push_back({e.Attribute("mongo_param_name"),
                      common::parse_flag_value(e.Attribute("input_value")),
                      {}});
      return;
    }
    if (const char* subtask = e.Attribute("subtask_name")) {
      const executor::SubtaskSpec* spec = executor::find_subtask(subtask);
      if (spec == nullptr) {
        error(e.GetLineNum(), std::string("unknown subtask '") + subtask + "'");
        return;
      }
      note_model(e);
      add_action(e, {std::string(spec->command), attr(e, "record_name"), spec->plan_only}, blocks);
      return;
    }
    if (const char* command = e.Attribute("command"); command && e.Attribute("record_name")) {
      note_model(e);
      add_action(e, {command, attr(e, "record_name"), e.BoolAttribute("plan_only")}, blocks);
      return;
    }
    for (const XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement())
      walk(*c, blocks);
  }

  // An ungated action starts the next step after an ungated step's closing writes (so
  // the writes keep their place between the two), and when it begins a skill and the
  // run already holds one: three digs in a row, with no flag between them, are three
  // steps (and three loads), not one.
  void add_action(const XMLElement& e, Action action, std::vector<Block>& blocks) {
    if (open_ == nullptr && loose_) {
      const bool begun =
          std::any_of(loose_->actions.begin(), loose_->actions.end(),
                      [&](const Action& a) { return !a.plan_only && begins_skill(a); });
      if (!loose_->on_done.empty() || (begun && begins_skill(action))) close(blocks);
    }
    current(e).actions.push_back(std::move(action));
  }

  // The first motion of a skill: a dig (of excavate_and_release, level, gather), a
  // drive, the bed raised to dump, the excavator's initial pose. What follows one within
  // its skill (turning, releasing, the swing at the end of a drive, the bed lowered)
  // does not begin one.
  bool begins_skill(const Action& a) const {
    if (a.command == "excavate" || a.command == "follow_waypoints") return true;
    if (machine_ == nullptr) return false;
    const auto record = [&](const char* role) {
      const auto it = machine_->records.find(role);
      return it != machine_->records.end() && it->second == a.record;
    };
    return (a.command == "set_vessel_angle" && record("dump_raise")) ||
           (a.command == "change_pose" && record("initial_pose"));
  }

  void close(std::vector<Block>& blocks) {
    if (loose_) {
      blocks.push_back(std::move(*loose_));
      loose_.reset();
    }
  }

  const site::Machine* machine() const { return machine_; }

  ModelStep step_of(const Block& b, int number) const {
    ModelStep s;
    s.number = number;
    s.machine = machine_ ? machine_->id : "";
    s.gate = b.gate;
    s.on_start = b.on_start;
    s.on_done = b.on_done;
    s.location = {b.line, 1};
    classify(b, s);
    s.label += " [" + file_ + ":" + std::to_string(b.line) + "]";
    return s;
  }

 private:
  static std::string attr(const XMLElement& e, const char* name) {
    const char* v = e.Attribute(name);
    return v ? v : "";
  }
  Block& current(const XMLElement& e) {
    if (open_ != nullptr) return *open_;
    if (!loose_) {
      loose_.emplace();
      loose_->line = e.GetLineNum();
    }
    return *loose_;
  }
  void note_model(const XMLElement& e) {
    const char* model = e.Attribute("model_name");
    if (model == nullptr || machine_ != nullptr) return;
    machine_ = site_.find_machine_by_model(model);
    if (machine_ == nullptr)
      error(e.GetLineNum(), std::string("no machine of model '") + model + "' on this site");
  }
  void error(int line, const std::string& message) {
    out_.push_back({common::Severity::kError, file_, line, 0, "", message});
  }

  // The place whose `role` record is `record` (for this machine standing anywhere).
  std::string place_with(const std::string& role, const std::string& record) const {
    for (const site::Place& p : site_.places) {
      for (const auto& [key, name] : p.records) {
        if (name == record && (key == role || key.rfind(role + "@", 0) == 0)) return p.name;
      }
    }
    return "";
  }

  // The skill a block performs, from its commands and the roles of their records.
  void classify(const Block& b, ModelStep& s) const {
    s.skill = ModelSkill::kOther;
    std::string what = "block";
    auto has = [&](const char* command) {
      return std::any_of(b.actions.begin(), b.actions.end(),
                         [&](const Action& a) { return !a.plan_only && a.command == command; });
    };
    const bool releases = has("release_bucket");
    for (const Action& a : b.actions) {
      if (a.plan_only) continue;
      if (a.command == "excavate" && releases) {
        s.skill = ModelSkill::kExcavateAndRelease;
        s.place = place_with("excavate", a.record);
        what = "excavate_and_release";
      } else if (a.command == "excavate" && !place_with("level", a.record).empty()) {
        s.skill = ModelSkill::kLevel;
        s.place = place_with("level", a.record);
        what = "level";
      } else if (a.command == "excavate" && !place_with("gather", a.record).empty()) {
        s.skill = ModelSkill::kGather;
        s.place = place_with("gather", a.record);
        what = "gather";
      } else if (a.command == "change_pose" && s.skill == ModelSkill::kExcavateAndRelease &&
                 s.release_place.empty()) {
        s.release_place = place_with("release", a.record);
      } else if (a.command == "follow_waypoints" && machine_) {
        for (const site::Path& p : site_.paths) {
          if (p.machine == machine_->id && p.record == a.record) s.place = p.to;
        }
        s.skill = ModelSkill::kMove;
        what = "move";
      } else if (a.command == "set_vessel_angle" && machine_ && s.skill == ModelSkill::kOther) {
        auto raise = machine_->records.find("dump_raise");
        if (raise != machine_->records.end() && raise->second == a.record) {
          s.skill = ModelSkill::kDumpSoil;
          what = "dump_soil";
        }
      } else if (a.command == "change_pose" && machine_ && s.skill == ModelSkill::kOther) {
        auto initial = machine_->records.find("initial_pose");
        if (initial != machine_->records.end() && initial->second == a.record) {
          s.skill = ModelSkill::kInitialPose;
          what = "initial_pose";
        }
      }
    }
    s.label = what + "(" + s.machine + (s.place.empty() ? "" : ", " + s.place) +
              (s.release_place.empty() ? "" : ", " + s.release_place) + ")";
  }

  const site::Site& site_;
  std::string file_;
  std::vector<common::Diagnostic>& out_;
  const site::Machine* machine_ = nullptr;
  Block* open_ = nullptr;
  std::optional<Block> loose_;
};

}  // namespace

PlanModel lift_trees(const std::vector<TreeSource>& trees, const site::Site& site,
                     std::vector<common::Diagnostic>& diagnostics) {
  PlanModel model;
  for (const TreeSource& t : trees) {
    // A tree the executor would not load (an unknown node, a missing or unknown port, a
    // bad value) gets no verdict: the model would be of a program that never runs.
    const executor::TreeLoadResult loaded = executor::load_tree_xml(t.xml, t.file);
    if (!loaded.tree) {
      for (const common::Diagnostic& d : loaded.diagnostics) {
        if (d.severity == common::Severity::kError) diagnostics.push_back(d);
      }
      continue;
    }
    tinyxml2::XMLDocument doc;
    if (doc.Parse(t.xml.c_str(), t.xml.size()) != tinyxml2::XML_SUCCESS) {
      diagnostics.push_back({common::Severity::kError, t.file, doc.ErrorLineNum(), 0, "",
                             std::string("invalid XML: ") + doc.ErrorStr()});
      continue;
    }
    const XMLElement* root = doc.FirstChildElement("root");
    const char* main = root ? root->Attribute("main_tree_to_execute") : nullptr;
    const XMLElement* tree = root ? root->FirstChildElement("BehaviorTree") : nullptr;
    while (tree && main &&
           std::string_view(tree->Attribute("ID") ? tree->Attribute("ID") : "") != main) {
      tree = tree->NextSiblingElement("BehaviorTree");
    }
    if (tree == nullptr) {
      diagnostics.push_back({common::Severity::kError, t.file, 0, 0, "", "no main BehaviorTree"});
      continue;
    }
    Lifter lifter(site, t.file, diagnostics);
    std::vector<Block> blocks;
    lifter.walk(*tree, blocks);
    lifter.close(blocks);
    if (lifter.machine() == nullptr) {
      diagnostics.push_back(
          {common::Severity::kError, t.file, tree->GetLineNum(), 0, "",
           "no machine action names a model of this site: cannot tell whose tree it is"});
      continue;
    }
    // The writes a tree makes before anything else are its flags' initial values.
    std::size_t first = 0;
    if (!blocks.empty() && !blocks[0].gate && blocks[0].actions.empty()) {
      for (const auto* list : {&blocks[0].on_start, &blocks[0].on_done}) {
        model.initial_writes.insert(model.initial_writes.end(), list->begin(), list->end());
      }
      first = 1;
    }
    // The executor runs v3 trees with 3.8's semantics: a gate blocks, nothing halts.
    const GateSemantics semantics = executor::detect_dialect(t.xml) == executor::Dialect::kRos2Tms
                                        ? GateSemantics::kBlock
                                        : GateSemantics::kHalt;
    int number = 0;
    for (std::size_t k = first; k < blocks.size(); ++k) {
      model.steps.push_back(lifter.step_of(blocks[k], ++number));
      model.steps.back().semantics = semantics;
    }
  }
  return model;
}

}  // namespace tandem::planner
