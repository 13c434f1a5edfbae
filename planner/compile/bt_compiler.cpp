#include "planner/compile/bt_compiler.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "executor/node_registry.hpp"
#include "executor/nodes/machine_action_node.hpp"
#include "executor/xml_loader.hpp"
#include "planner/compile/xml_writer.hpp"
#include "planner/sequence/action_sequence_printer.hpp"

namespace tandem::planner {
namespace {

using site::MachineType;

// --- gate expressions -------------------------------------------------------------

std::string literal(const common::FlagValue& v) {
  if (const auto* s = std::get_if<std::string>(&v)) return "'" + *s + "'";
  return common::to_string(v);
}

// A FlagExpr with every `not` pushed down onto comparisons.
struct Condition {
  enum class Kind { kCompare, kAnd, kOr } kind = Kind::kCompare;
  std::string flag;
  bool equal = true;
  common::FlagValue value = true;
  std::vector<Condition> parts;
};

Condition lower(const FlagExpr& e, bool negate) {
  Condition c;
  switch (e.kind) {
    case FlagExpr::Kind::kFlag:
      c.flag = e.flag;
      c.equal = !negate;
      return c;
    case FlagExpr::Kind::kCompare:
      c.flag = e.flag;
      c.equal = e.equal != negate;
      c.value = e.value;
      return c;
    case FlagExpr::Kind::kNot:
      return lower(e.operands.front(), !negate);
    case FlagExpr::Kind::kAnd:
    case FlagExpr::Kind::kOr: {
      const bool is_and = (e.kind == FlagExpr::Kind::kAnd) != negate;  // De Morgan
      c.kind = is_and ? Condition::Kind::kAnd : Condition::Kind::kOr;
      for (const FlagExpr& o : e.operands) c.parts.push_back(lower(o, negate));
      return c;
    }
  }
  return c;
}

std::string render_condition(const Condition& c, bool inside_and) {
  if (c.kind == Condition::Kind::kCompare) {
    return c.flag + (c.equal ? " == " : " != ") + literal(c.value);
  }
  const bool is_and = c.kind == Condition::Kind::kAnd;
  std::string out;
  for (std::size_t i = 0; i < c.parts.size(); ++i) {
    if (i > 0) out += is_and ? " and " : " or ";
    out += render_condition(c.parts[i], is_and);
  }
  return !is_and && inside_and ? "(" + out + ")" : out;
}

// --- emitting nodes ---------------------------------------------------------------

class Emitter {
 public:
  explicit Emitter(const CompileOptions& options) : options_(options) {}

  /// A node of a ROS2-TMS custom type: `<Action ID=...>` in v3, `<ID .../>` in v4.
  XmlElement custom(const std::string& id, const char* generic = "Action") {
    used_.insert(id);
    if (options_.dialect == TreeDialect::kRos2Tms) return XmlElement{generic, {{"ID", id}}, {}};
    return XmlElement{id, {}, {}};
  }

  XmlElement write_flag(const std::string& flag, const common::FlagValue& value) {
    return custom(v3() ? "MongoValueWriter" : "DBWriter")
        .attr("input_value", common::to_string(value))
        .attr("mongo_param_name", flag)
        .attr("mongo_record_name", "GLOBAL_BLACKBOARD");
  }

  XmlElement gate(const FlagExpr& expr) {
    std::set<std::string> flags;
    collect_flags(expr, flags);
    XmlElement seq{"Sequence", {}, {}};
    for (const std::string& f : flags) {
      seq.add(custom(v3() ? "BlackboardValueReaderMongo" : "DBReader")
                  .attr("mongo_param_name", f)
                  .attr("mongo_record_name", "GLOBAL_BLACKBOARD")
                  .attr("output_port", f));
    }
    seq.add(custom("ConditionalExpression")
                .attr("conditional_expression", conditional_expression_text(expr)));
    return XmlElement{"RetryUntilSuccessful", {{"num_attempts", "-1"}}, {std::move(seq)}};
  }

  /// One primitive on a machine, with its human gate when asked for.
  XmlElement primitive(const site::Machine& m, std::string_view command, const std::string& record,
                       bool plan_only) {
    XmlElement leaf;
    if (v3()) {
      const bool excavator = m.type == MachineType::kExcavator;
      leaf = custom(excavator ? "LeafNodeZx200" : "LeafNodeMst110cr")
                 .attr("model_name", m.model_name)
                 .attr("record_name", record)
                 .attr("subtask_name", subtask(excavator, command, plan_only));
    } else {
      leaf = custom("MachineCommand")
                 .attr("model_name", m.model_name)
                 .attr("record_name", record)
                 .attr("command", std::string(command));
      if (plan_only) leaf.attr("plan_only", "true");
    }
    if (plan_only) {
      XmlElement delay{"Delay", {{"delay_msec", "1000"}}, {std::move(leaf)}};
      return XmlElement{"RetryUntilSuccessful",
                        {{"num_attempts", std::to_string(options_.plan_attempts)}},
                        {std::move(delay)}};
    }
    if (!options_.human_gates) return leaf;
    XmlElement confirm = custom("WaitForClick")
                             .attr("button_info", record + " (" + m.id + ")")
                             .attr("window_title", m.id);
    return XmlElement{"Sequence", {}, {std::move(confirm), std::move(leaf)}};
  }

  [[nodiscard]] bool v3() const { return options_.dialect == TreeDialect::kRos2Tms; }
  [[nodiscard]] const std::set<std::string>& used() const { return used_; }

 private:
  // The ROS2-TMS subtask for a command, from the executor's table (one source of truth).
  static std::string subtask(bool excavator, std::string_view command, bool plan_only) {
    const std::string_view family = excavator ? "zx200" : "mst110cr";
    for (const executor::SubtaskSpec& s : executor::ros2tms_subtasks()) {
      if (s.command == command && s.plan_only == plan_only &&
          s.name.find(family) != std::string_view::npos) {
        return std::string(s.name);
      }
    }
    return "unknown_subtask";
  }

  const CompileOptions& options_;
  std::set<std::string> used_;
};

// --- skills to primitives ---------------------------------------------------------

struct Primitive {
  std::string command;
  std::string record;
  bool plan_only = false;
};

class Compiler {
 public:
  Compiler(const ActionSequence& seq, const site::Site& site, const CompileOptions& options,
           const std::string& file)
      : seq_(seq), site_(site), options_(options), file_(file) {
    for (const site::Machine& m : site_.machines) place_[m.id] = m.initial_place;
  }

  CompileResult run() {
    std::map<std::string, std::vector<XmlElement>> steps;
    std::map<std::string, std::set<std::string>> written;
    std::map<std::string, Emitter> emitters;
    for (const site::Machine& m : site_.machines) emitters.emplace(m.id, Emitter(options_));
    for (const Step& step : seq_.steps) {
      const site::Machine* m = site_.find_machine(step.machine());
      if (m == nullptr) {
        error(step, "unknown machine '" + step.machine() + "'");
        continue;
      }
      Emitter& emit = emitters.at(m->id);
      const std::vector<Primitive> primitives = expand(step, *m);
      XmlElement action{"Sequence", {}, {}};
      for (const Effect& e : step.on_start) action.add(emit.write_flag(e.flag, e.value));
      for (const Primitive& p : primitives)
        action.add(emit.primitive(*m, p.command, p.record, p.plan_only));
      for (const Effect& e : step.on_done) action.add(emit.write_flag(e.flag, e.value));
      for (const auto* effects : {&step.on_start, &step.on_done}) {
        for (const Effect& e : *effects) written[m->id].insert(e.flag);
      }
      if (step.depends_on) {
        steps[m->id].push_back(
            XmlElement{"ReactiveSequence", {}, {emit.gate(*step.depends_on), std::move(action)}});
      } else {
        steps[m->id].push_back(std::move(action));
      }
    }
    CompileResult result;
    result.diagnostics = std::move(diagnostics_);
    if (common::has_errors(result.diagnostics)) return result;
    for (const site::Machine& m : site_.machines) {
      auto it = steps.find(m.id);
      if (it == steps.end()) continue;
      result.trees.push_back(assemble(m, std::move(it->second), written[m.id], emitters.at(m.id)));
    }
    return result;
  }

 private:
  void error(const Step& step, const std::string& message) {
    diagnostics_.push_back(
        {common::Severity::kError, file_, step.location.line, step.location.column, "",
         "step " + std::to_string(step.number) + " (" + step.skill + "): " + message});
  }

  // The record a role needs: from a place (performed standing at `stand`) or a machine.
  std::string role_record(const Step& step, const site::Machine& m, const site::Place* place,
                          const std::string& role) {
    std::string record;
    if (place != nullptr) {
      record = place->record_for(role, place_[m.id]);
      if (record.empty()) {
        error(step, "place '" + place->name + "' has no '" + role + "' record for " + m.id +
                        " standing at " + place_[m.id] + " (add \"records\": {\"" + role +
                        "\": ...} to the place in the site file)");
        return "";
      }
    } else {
      auto it = m.records.find(role);
      if (it == m.records.end()) {
        error(step, m.id + " has no '" + role + "' record in the site file");
        return "";
      }
      record = it->second;
    }
    if (site_.find_record(m.model_name, record) == nullptr) {
      error(step, "record '" + record + "' of " + m.model_name + " is not in the site database");
      return "";
    }
    return record;
  }

  // Where a place-or-truck argument points: the truck's current place for a truck.
  const site::Place* target_place(const Step& step, const std::string& arg) {
    if (const site::Machine* truck = site_.find_machine(arg)) {
      const site::Place* p = site_.find_place(place_[truck->id]);
      if (p == nullptr) error(step, arg + " is at no known place");
      return p;
    }
    const site::Place* p = site_.find_place(arg);
    if (p == nullptr) error(step, "unknown place '" + arg + "'");
    return p;
  }

  std::vector<Primitive> move(const Step& step, const site::Machine& m, const std::string& to) {
    const std::string from = place_[m.id];
    const site::Path* path = site_.find_path(m.id, from, to);
    if (path == nullptr) {
      error(step, "the site has no path for " + m.id + " from " + from + " to " + to);
      return {};
    }
    place_[m.id] = to;
    std::vector<Primitive> out = {{"follow_waypoints", path->record, false}};
    if (!path->swing_record.empty()) out.push_back({"swing", path->swing_record, false});
    return out;
  }

  std::vector<Primitive> expand(const Step& step, const site::Machine& m) {
    const auto arg = [&](std::size_t i) {
      return i < step.arguments.size() ? step.arguments[i].value : std::string();
    };
    if (step.skill == "move") return move(step, m, arg(1));
    if (m.type == MachineType::kDumpTruck) {
      if (step.skill == "dump_soil") {
        return {{"set_vessel_angle", role_record(step, m, nullptr, "dump_raise"), false},
                {"set_vessel_angle", role_record(step, m, nullptr, "dump_lower"), false}};
      }
    } else if (step.skill == "initial_pose") {
      return {{"change_pose", role_record(step, m, nullptr, "initial_pose"), false}};
    } else if (step.skill == "excavate_and_release") {
      const site::Place* from = target_place(step, arg(1));
      const site::Place* to = target_place(step, arg(2));
      if (from == nullptr || to == nullptr) return {};
      const std::string dig = role_record(step, m, from, "excavate");
      const std::string release = role_record(step, m, to, "release");
      return {{"excavate", dig, true},
              {"excavate", dig, false},
              {"change_pose", role_record(step, m, nullptr, "hold_soil_while_elevating"), false},
              {"change_pose", role_record(step, m, nullptr, "hold_soil_while_turning"), false},
              {"change_pose", release, true},
              {"change_pose", release, false},
              {"release_bucket", role_record(step, m, nullptr, "release_bucket"), false}};
    } else if (step.skill == "level" || step.skill == "gather") {
      // A stroke of the bucket edge from the place's pose: level drags along the
      // surface, gather pulls soil in; then the bucket is lifted clear.
      const site::Place* at = target_place(step, arg(1));
      if (at == nullptr) return {};
      return {{"excavate", role_record(step, m, at, step.skill), true},
              {"excavate", role_record(step, m, at, step.skill), false},
              {"change_pose", role_record(step, m, nullptr, "hold_soil_while_elevating"), false}};
    }
    error(step, "no expansion of " + step.skill + " for a " + std::string(site::to_string(m.type)));
    return {};
  }

  CompiledTree assemble(const site::Machine& m, std::vector<XmlElement> steps,
                        const std::set<std::string>& written, Emitter& emit) {
    CompiledTree out;
    out.machine = m.id;
    out.model_name = m.model_name;
    out.tree_id = m.id + "_BT";
    XmlElement body{"Sequence", {}, {}};
    // Flags this machine sets start cleared, as the authors' trees do.
    for (const std::string& f : written) body.add(emit.write_flag(f, false));
    if (emit.v3()) {
      // The authors' shape: re-run the steps until they finish, then stop.
      XmlElement inner{"Sequence", {}, std::move(steps)};
      inner.add(emit.custom("SetLocalBlackboard")
                    .attr("output_key", "TERMINATE_FLG")
                    .attr("value", "true"));
      XmlElement loop =
          emit.custom("KeepRunningUntilFlgup", "Decorator").attr("key", "TERMINATE_FLG");
      loop.add(std::move(inner));
      body.add(std::move(loop));
    } else {
      for (XmlElement& s : steps) body.add(std::move(s));
    }
    XmlElement root{"root", {}, {}};
    if (!emit.v3()) root.attr("BTCPP_format", "4");
    root.attr("main_tree_to_execute", out.tree_id);
    root.add(XmlElement{"BehaviorTree", {{"ID", out.tree_id}}, {std::move(body)}});
    root.add(nodes_model(emit.used()));
    out.xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n" + render_xml(root);
    return out;
  }

  // <TreeNodesModel> of the custom nodes a tree uses, from the executor's registry,
  // so that Groot2 and ROS2-TMS load the file as it is.
  static XmlElement nodes_model(const std::set<std::string>& ids) {
    XmlElement model{"TreeNodesModel", {}, {}};
    for (const std::string& id : ids) {
      const executor::NodeManifest* m = executor::builtin_registry().find(id);
      if (m == nullptr) continue;
      XmlElement e{std::string(executor::to_string(m->kind)), {{"ID", id}}, {}};
      for (const executor::PortInfo& p : m->ports) {
        const char* tag = p.direction == executor::PortDirection::kInput    ? "input_port"
                          : p.direction == executor::PortDirection::kOutput ? "output_port"
                                                                            : "inout_port";
        XmlElement port{tag, {{"name", p.name}, {"type", p.type}}, {}};
        if (p.default_value) port.attr("default", *p.default_value);
        e.add(std::move(port));
      }
      model.add(std::move(e));
    }
    return model;
  }

  const ActionSequence& seq_;
  const site::Site& site_;
  const CompileOptions& options_;
  std::string file_;
  std::map<std::string, std::string> place_;  // where each machine is, in step order
  std::vector<common::Diagnostic> diagnostics_;
};

}  // namespace

std::string conditional_expression_text(const FlagExpr& expr) {
  return render_condition(lower(expr, false), false);
}

CompileResult compile_trees(const ActionSequence& sequence, const site::Site& site,
                            const CompileOptions& options, const std::string& file) {
  CompileResult result = Compiler(sequence, site, options, file).run();
  // Every emitted tree must load in our executor; NN is counted on the loaded tree.
  for (CompiledTree& t : result.trees) {
    executor::TreeLoadResult loaded = executor::load_tree_xml(t.xml, t.machine + ".xml");
    for (common::Diagnostic& d : loaded.diagnostics) {
      d.message = "internal: the emitted tree does not load: " + d.message;
      result.diagnostics.push_back(std::move(d));
    }
    if (loaded.tree) t.node_count = static_cast<int>(loaded.tree->nodes().size());
  }
  return result;
}

}  // namespace tandem::planner
