#include "executor/flag_writers.hpp"

#include <algorithm>

#include "executor/ros2tms/ros2tms_nodes.hpp"
#include "executor/tree.hpp"

namespace tandem::executor {
namespace {

bool is_reference(const std::string& text) { return text.find('{') != std::string::npos; }

}  // namespace

TreeFlagWrites flag_writes(const Tree& tree, const std::string& writer) {
  TreeFlagWrites out;
  for (const TreeNode* node : tree.nodes()) {
    if (dynamic_cast<const ros2tms::FlagWriterNode*>(node) == nullptr) continue;
    const std::map<std::string, std::string>& ports = node->config().ports;
    auto port = [&](const char* name) {
      auto it = ports.find(name);
      return it == ports.end() ? std::string() : it->second;
    };
    const std::string record = port("mongo_record_name"), param = port("mongo_param_name");
    if (is_reference(record) || is_reference(param)) {
      out.unnamed.push_back(node->path());
      continue;
    }
    const std::string flag = ros2tms::flag_key(record, param);
    if (flag.find('*') != std::string::npos) {  // would read as a pattern of many flags
      out.unnamed.push_back(node->path());
      continue;
    }
    const std::string text = port("input_value");
    auto rule = std::find_if(out.rules.begin(), out.rules.end(),
                             [&](const site::WriteRule& r) { return r.patterns[0] == flag; });
    if (rule == out.rules.end()) {
      out.rules.push_back({writer, {flag}, std::vector<common::FlagValue>{}});
      rule = out.rules.end() - 1;
    }
    if (is_reference(text)) {
      rule->values.reset();
    } else if (rule->values) {
      const common::FlagValue value = common::parse_flag_value(text);
      if (std::find(rule->values->begin(), rule->values->end(), value) == rule->values->end())
        rule->values->push_back(value);
    }
  }
  return out;
}

std::unique_ptr<site::Site> with_tree_writers(const site::Site& site,
                                              const std::map<std::string, TreeFlagWrites>& writes) {
  auto out = std::make_unique<site::Site>(site);
  auto derived = [&](const std::string& writer) {
    auto it = writes.find(writer);
    return it != writes.end() && it->second.unnamed.empty() ? &it->second : nullptr;
  };
  std::erase_if(out->write_rules,
                [&](const site::WriteRule& r) { return derived(r.writer) != nullptr; });
  for (const auto& [writer, w] : writes) {
    if (derived(writer) == nullptr) continue;
    out->write_rules.insert(out->write_rules.end(), w.rules.begin(), w.rules.end());
  }
  return out;
}

}  // namespace tandem::executor
