#include "planner/llm/structured_plan.hpp"

#include <array>
#include <string_view>
#include <utility>

#include "planner/sequence/action_sequence_printer.hpp"

namespace tandem::planner::llm {
namespace {

using nlohmann::json;

json strict_object(json properties) {
  json required = json::array();
  for (const auto& [name, _] : properties.items()) required.push_back(name);
  return {{"type", "object"},
          {"properties", std::move(properties)},
          {"required", std::move(required)},
          {"additionalProperties", false}};
}

json string_list() { return {{"type", "array"}, {"items", {{"type", "string"}}}}; }

constexpr std::array<std::pair<TaskStep::Kind, const char*>, 9> kKinds = {{
    {TaskStep::Kind::kExcavateTo, "excavate_to"},
    {TaskStep::Kind::kLoad, "load"},
    {TaskStep::Kind::kTransport, "transport"},
    {TaskStep::Kind::kDumpAt, "dump_at"},
    {TaskStep::Kind::kMove, "move"},
    {TaskStep::Kind::kInitialPose, "initial_pose"},
    {TaskStep::Kind::kLevelBed, "level_bed"},
    {TaskStep::Kind::kLevelPlace, "level_place"},
    {TaskStep::Kind::kGather, "gather"},
}};

json effects_json(const std::vector<Effect>& effects) {
  json out = json::array();
  for (const Effect& e : effects) out.push_back(e.flag + "=" + print_value(e.value));
  return out;
}

// A string member, or the error naming where it is missing.
bool read_string(const json& j, const char* name, const std::string& at, std::string& out,
                 std::string& error) {
  if (!j.contains(name)) {
    out.clear();
    return true;  // absent optional members read as empty
  }
  if (!j[name].is_string()) {
    error = at + "/" + name + ": expected a string";
    return false;
  }
  out = j[name].get<std::string>();
  return true;
}

bool read_strings(const json& j, const char* name, const std::string& at,
                  std::vector<std::string>& out, std::string& error) {
  out.clear();
  if (!j.contains(name)) return true;
  if (!j[name].is_array()) {
    error = at + "/" + name + ": expected a list of strings";
    return false;
  }
  for (std::size_t i = 0; i < j[name].size(); ++i) {
    if (!j[name][i].is_string()) {
      error = at + "/" + name + "/" + std::to_string(i) + ": expected a string";
      return false;
    }
    out.push_back(j[name][i].get<std::string>());
  }
  return true;
}

// One line of text must stay one line: a newline inside a member would start a step.
std::string one_line(std::string s) {
  for (char& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return s;
}

}  // namespace

json sequence_schema() {
  const json step = strict_object({{"skill", {{"type", "string"}}},
                                   {"arguments", string_list()},
                                   {"depends_on", {{"type", "string"}}},
                                   {"on_start", string_list()},
                                   {"on_done", string_list()},
                                   {"why", {{"type", "string"}}}});
  const json flag =
      strict_object({{"name", {{"type", "string"}}}, {"description", {{"type", "string"}}}});
  return strict_object({{"steps", {{"type", "array"}, {"items", step}}},
                        {"flags", {{"type", "array"}, {"items", flag}}}});
}

json task_schema() {
  json kinds = json::array();
  for (const auto& [_, name] : kKinds) kinds.push_back(name);
  const json step = strict_object({{"kind", {{"type", "string"}, {"enum", kinds}}},
                                   {"machine", {{"type", "string"}}},
                                   {"place", {{"type", "string"}}},
                                   {"count", {{"type", "integer"}}},
                                   {"source", {{"type", "string"}}}});
  return strict_object({{"steps", {{"type", "array"}, {"items", step}}}});
}

json sequence_to_json(const ActionSequence& sequence) {
  json steps = json::array(), flags = json::array();
  for (const Step& s : sequence.steps) {
    json args = json::array();
    for (const Argument& a : s.arguments)
      args.push_back(a.keyword.empty() ? a.value : a.keyword + "=" + a.value);
    steps.push_back({{"skill", s.skill},
                     {"arguments", args},
                     {"depends_on", s.depends_on ? print_expr(*s.depends_on) : ""},
                     {"on_start", effects_json(s.on_start)},
                     {"on_done", effects_json(s.on_done)},
                     {"why", s.reasoning}});
  }
  for (const FlagDescription& f : sequence.flags)
    flags.push_back({{"name", f.flag}, {"description", f.text}});
  return {{"steps", steps}, {"flags", flags}};
}

json task_to_json(const Task& task) {
  json steps = json::array();
  for (const TaskStep& s : task.steps) {
    const char* kind = "";
    for (const auto& [k, name] : kKinds) {
      if (k == s.kind) kind = name;
    }
    steps.push_back({{"kind", kind},
                     {"machine", s.machine},
                     {"place", s.place},
                     {"count", s.count},
                     {"source", s.source}});
  }
  return {{"steps", steps}};
}

std::optional<std::string> json_object_in(const std::string& reply) {
  const std::size_t open = reply.find('{');
  const std::size_t close = reply.rfind('}');
  if (open == std::string::npos || close == std::string::npos || close < open) return std::nullopt;
  return reply.substr(open, close - open + 1);
}

Converted<std::string> sequence_text_from_json(const std::string& reply) {
  Converted<std::string> out;
  const std::optional<std::string> object = json_object_in(reply);
  const json j = object ? json::parse(*object, nullptr, false) : json();
  if (!j.is_object()) {
    out.error = "the reply is not a JSON object";
    return out;
  }
  if (!j.contains("steps") || !j["steps"].is_array()) {
    out.error = "/steps: expected a list of steps";
    return out;
  }
  std::string text;
  for (std::size_t i = 0; i < j["steps"].size(); ++i) {
    const json& s = j["steps"][i];
    const std::string at = "/steps/" + std::to_string(i);
    if (!s.is_object()) {
      out.error = at + ": expected an object";
      return out;
    }
    std::string skill, depends, why;
    std::vector<std::string> args, on_start, on_done;
    if (!read_string(s, "skill", at, skill, out.error) ||
        !read_strings(s, "arguments", at, args, out.error) ||
        !read_string(s, "depends_on", at, depends, out.error) ||
        !read_strings(s, "on_start", at, on_start, out.error) ||
        !read_strings(s, "on_done", at, on_done, out.error) ||
        !read_string(s, "why", at, why, out.error)) {
      return out;
    }
    std::string line = std::to_string(i + 1) + ". " + one_line(skill) + "(";
    for (std::size_t k = 0; k < args.size(); ++k) line += (k ? ", " : "") + one_line(args[k]);
    line += ")";
    if (!depends.empty()) line += " depends_on " + one_line(depends);
    const auto list = [](const std::vector<std::string>& v) {
      std::string t;
      for (const std::string& e : v) t += (t.empty() ? "" : ", ") + one_line(e);
      return t;
    };
    if (!on_start.empty()) line += " on_start " + list(on_start);
    if (!on_done.empty()) line += " on_done " + list(on_done);
    if (!why.empty()) line += " # " + one_line(why);
    text += line + "\n";
  }
  if (j.contains("flags")) {
    if (!j["flags"].is_array()) {
      out.error = "/flags: expected a list of flags";
      return out;
    }
    text += "\n";
    for (std::size_t i = 0; i < j["flags"].size(); ++i) {
      const json& f = j["flags"][i];
      const std::string at = "/flags/" + std::to_string(i);
      std::string name, description;
      if (!f.is_object() || !read_string(f, "name", at, name, out.error) ||
          !read_string(f, "description", at, description, out.error)) {
        if (out.error.empty()) out.error = at + ": expected an object";
        return out;
      }
      text += one_line(name) + ": " + one_line(description) + "\n";
    }
  }
  out.value = std::move(text);
  return out;
}

Converted<Task> task_from_json(const std::string& reply) {
  Converted<Task> out;
  const std::optional<std::string> object = json_object_in(reply);
  const json j = object ? json::parse(*object, nullptr, false) : json();
  if (!j.is_object() || !j.contains("steps") || !j["steps"].is_array()) {
    out.error =
        j.is_object() ? "/steps: expected a list of steps" : "the reply is not a JSON object";
    return out;
  }
  Task task;
  for (std::size_t i = 0; i < j["steps"].size(); ++i) {
    const json& s = j["steps"][i];
    const std::string at = "/steps/" + std::to_string(i);
    std::string kind;
    TaskStep step;
    if (!s.is_object() || !read_string(s, "kind", at, kind, out.error) ||
        !read_string(s, "machine", at, step.machine, out.error) ||
        !read_string(s, "place", at, step.place, out.error)) {
      if (out.error.empty()) out.error = at + ": expected an object";
      return out;
    }
    bool known = false;
    for (const auto& [k, name] : kKinds) {
      if (kind == name) {
        step.kind = k;
        known = true;
      }
    }
    if (!known) {
      out.error = at + "/kind: unknown kind of work '" + kind + "'";
      return out;
    }
    // Where the excavator digs (excavate_to, load); absent or empty: where it works.
    if (!read_string(s, "source", at, step.source, out.error)) return out;
    if (s.contains("count")) {
      if (!s["count"].is_number_integer() || s["count"].get<long long>() < 1 ||
          s["count"].get<long long>() > 1000) {
        out.error = at + "/count: expected a whole number from 1 to 1000";
        return out;
      }
      step.count = s["count"].get<int>();
    }
    task.steps.push_back(std::move(step));
  }
  if (task.steps.empty()) {
    out.error = "/steps: the task has no work in it";
    return out;
  }
  out.value = std::move(task);
  return out;
}

json trees_schema() {
  const json tree =
      strict_object({{"machine", {{"type", "string"}}}, {"xml", {{"type", "string"}}}});
  return strict_object({{"trees", {{"type", "array"}, {"items", tree}}}});
}

Converted<std::vector<WrittenTree>> trees_from_json(const std::string& reply) {
  Converted<std::vector<WrittenTree>> out;
  const std::optional<std::string> object = json_object_in(reply);
  const json j = object ? json::parse(*object, nullptr, false) : json();
  if (!j.is_object()) {
    out.error = "the reply is not a JSON object";
    return out;
  }
  if (!j.contains("trees") || !j["trees"].is_array()) {
    out.error = "/trees: expected a list of trees";
    return out;
  }
  std::vector<WrittenTree> trees;
  for (std::size_t i = 0; i < j["trees"].size(); ++i) {
    const json& t = j["trees"][i];
    const std::string at = "/trees/" + std::to_string(i);
    if (!t.is_object()) {
      out.error = at + ": expected an object";
      return out;
    }
    WrittenTree w;
    if (!read_string(t, "machine", at, w.machine, out.error) ||
        !read_string(t, "xml", at, w.xml, out.error)) {
      return out;
    }
    if (w.xml.empty()) {
      out.error = at + "/xml: expected the tree's XML";
      return out;
    }
    trees.push_back(std::move(w));
  }
  out.value = std::move(trees);
  return out;
}

std::vector<WrittenTree> trees_from_text(const std::string& reply) {
  std::vector<WrittenTree> out;
  std::size_t at = 0;
  while (true) {
    const std::size_t open = reply.find("<root", at);
    if (open == std::string::npos) break;
    const std::size_t close = reply.find("</root>", open);
    if (close == std::string::npos) break;
    // An XML declaration just before the root belongs to the document.
    std::size_t start = open;
    const std::size_t declaration = reply.rfind("<?xml", open);
    if (declaration != std::string::npos && declaration >= at &&
        reply.find('>', declaration) < open)
      start = declaration;
    const std::size_t end = close + std::string_view("</root>").size();
    out.push_back({"", reply.substr(start, end - start)});
    at = end;
  }
  return out;
}

}  // namespace tandem::planner::llm
