#include "executor/xml_loader.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "common/suggest.hpp"
#include "executor/nodes/decorator_nodes.hpp"
#include "executor/port_types.hpp"
#include "site/site.hpp"

namespace tandem::executor {
namespace {

using tinyxml2::XMLElement;

constexpr int kMaxDepth = 256;

struct LoadError {
  int line;
  std::string message;
};

bool generic_tag(std::string_view tag) {
  return tag == "Action" || tag == "Condition" || tag == "Decorator" || tag == "Control";
}

// "_skipIf" -> index into NodeConfig::preconditions; -1 when not one.
int precondition_index(std::string_view attr) {
  static const char* const kNames[] = {"_failureIf", "_successIf", "_skipIf", "_while"};
  for (int i = 0; i < 4; ++i) {
    if (attr == kNames[i]) return i;
  }
  return -1;
}
int postcondition_index(std::string_view attr) {
  static const char* const kNames[] = {"_onHalted", "_onFailure", "_onSuccess", "_post"};
  for (int i = 0; i < 4; ++i) {
    if (attr == kNames[i]) return i;
  }
  return -1;
}

}  // namespace

// Builds a Tree from a parsed document. A friend of Tree.
class TreeBuilder {
 public:
  TreeBuilder(const tinyxml2::XMLDocument& doc, const std::string& file, const LoadOptions& options)
      : doc_(doc),
        file_(file),
        options_(options),
        registry_(options.registry != nullptr ? *options.registry : builtin_registry()) {}

  TreeLoadResult build(Dialect dialect) {
    TreeLoadResult result;
    const XMLElement* root = doc_.RootElement();
    try {
      if (root == nullptr || std::string_view(root->Name()) != "root") {
        throw LoadError{root ? root->GetLineNum() : 1, "the document element must be <root>"};
      }
      collect_trees(*root);
      std::string main = options_.main_tree;
      if (main.empty() && root->Attribute("main_tree_to_execute")) {
        main = root->Attribute("main_tree_to_execute");
      }
      if (main.empty()) {
        if (trees_.size() != 1) {
          throw LoadError{root->GetLineNum(),
                          "several BehaviorTrees and no main_tree_to_execute: say which to run"};
        }
        main = trees_.begin()->first;
      }
      auto it = trees_.find(main);
      if (it == trees_.end()) {
        throw LoadError{root->GetLineNum(),
                        "main tree '" + main + "' is not defined" + hint(main, tree_ids())};
      }
      tree_.reset(new Tree());
      tree_->context_ = std::make_unique<TreeContext>();
      tree_->context_->dialect = dialect;
      tree_->main_tree_id_ = main;
      tree_->blackboards_.push_back(std::make_unique<Blackboard>());
      stack_.push_back(main);
      tree_->root_ = build_node(tree_root(*it->second), main, *tree_->blackboards_.front(), 1);
      result.tree = std::move(tree_);
    } catch (const LoadError& e) {
      result.diagnostics.push_back({common::Severity::kError, file_, e.line, 0, "", e.message});
    }
    return result;
  }

 private:
  std::vector<std::string> tree_ids() const {
    std::vector<std::string> out;
    for (const auto& [id, e] : trees_) out.push_back(id);
    return out;
  }
  static std::string hint(const std::string& word, const std::vector<std::string>& names) {
    const std::string close = common::closest_name(word, names);
    return close.empty() ? "" : "; did you mean '" + close + "'?";
  }

  void collect_trees(const XMLElement& root) {
    for (const XMLElement* e = root.FirstChildElement(); e; e = e->NextSiblingElement()) {
      const std::string_view tag = e->Name();
      if (tag == "TreeNodesModel") {
        collect_models(*e);
        continue;
      }
      if (tag == "include") {
        throw LoadError{e->GetLineNum(), "<include> is not supported: put every tree in one file"};
      }
      if (tag != "BehaviorTree") {
        throw LoadError{e->GetLineNum(), "unexpected <" + std::string(tag) +
                                             "> under <root>: expected <BehaviorTree ID=...>"};
      }
      const char* id = e->Attribute("ID");
      if (id == nullptr || *id == '\0') {
        throw LoadError{e->GetLineNum(), "<BehaviorTree> needs an ID attribute"};
      }
      if (!trees_.emplace(id, e).second) {
        throw LoadError{e->GetLineNum(), "BehaviorTree '" + std::string(id) + "' defined twice"};
      }
    }
    if (trees_.empty()) throw LoadError{root.GetLineNum(), "no <BehaviorTree> in the document"};
  }

  // The port types a TreeNodesModel (Groot2's, or a hand-written one) states, by node ID:
  // checked against literal values as the registered ones are. BehaviorTree.CPP itself
  // only reads the model in Groot2; stating a type there and writing a value that cannot
  // be one is a mistake worth failing on before anything runs.
  void collect_models(const XMLElement& model) {
    for (const XMLElement* n = model.FirstChildElement(); n; n = n->NextSiblingElement()) {
      const char* id = n->Attribute("ID");
      if (id == nullptr) continue;
      std::vector<ModelPort>& ports = models_[id];
      for (const XMLElement* p = n->FirstChildElement(); p; p = p->NextSiblingElement()) {
        const std::string_view kind = p->Name();
        const char* name = p->Attribute("name");
        const char* type = p->Attribute("type");
        if (name == nullptr || type == nullptr || kind == "output_port") continue;
        ports.push_back({name, type, p->GetLineNum()});
      }
    }
  }

  static const XMLElement& tree_root(const XMLElement& tree) {
    const XMLElement* first = tree.FirstChildElement();
    if (first == nullptr || first->NextSiblingElement() != nullptr) {
      throw LoadError{tree.GetLineNum(), "BehaviorTree '" + std::string(tree.Attribute("ID")) +
                                             "' must have exactly one root node"};
    }
    return *first;
  }

  // The substitute manifest and its ports for a node, if a rule matches.
  const NodeManifest* substitute(const std::string& id, const std::string& path,
                                 std::map<std::string, std::string>& ports, int line) {
    for (const Substitution& s : options_.substitutions) {
      if (!site::glob_match(s.pattern, id) && !site::glob_match(s.pattern, path)) continue;
      const std::size_t colon = s.node.find(':');
      const std::string node_id = s.node.substr(0, colon);
      const NodeManifest* m = registry_.find(node_id);
      if (m == nullptr)
        throw LoadError{line, "substitute node '" + node_id + "' is not registered"};
      ports.clear();
      if (colon != std::string::npos) {
        std::stringstream list(s.node.substr(colon + 1));
        std::string item;
        while (std::getline(list, item, ',')) {
          const std::size_t eq = item.find('=');
          if (eq == std::string::npos) throw LoadError{line, "bad substitute port '" + item + "'"};
          ports[item.substr(0, eq)] = item.substr(eq + 1);
        }
      }
      return m;
    }
    return nullptr;
  }

  TreeNode* build_node(const XMLElement& e, const std::string& parent_path, Blackboard& bb,
                       int depth) {
    const int line = e.GetLineNum();
    if (depth > kMaxDepth) throw LoadError{line, "tree nested deeper than 256 levels"};
    const std::string tag = e.Name();
    std::string id = tag;
    if (generic_tag(tag)) {
      const char* attr = e.Attribute("ID");
      if (attr == nullptr) throw LoadError{line, "<" + tag + "> needs an ID attribute"};
      id = attr;
    }
    const bool is_subtree = tag == "SubTree" || tag == "SubTreePlus";
    NodeConfig config;
    config.id = is_subtree ? "SubTree" : id;
    config.name = e.Attribute("name") ? e.Attribute("name") : id;
    if (is_subtree) {
      const char* attr = e.Attribute("ID");
      if (attr == nullptr) throw LoadError{line, "<SubTree> needs the ID of the tree it includes"};
      config.name = e.Attribute("name") ? e.Attribute("name") : attr;
    }
    config.path = parent_path + "/" + config.name;
    config.uid = next_uid_++;
    config.blackboard = &bb;
    config.context = tree_->context_.get();

    std::map<std::string, std::string> ports;
    for (const tinyxml2::XMLAttribute* a = e.FirstAttribute(); a; a = a->Next()) {
      const std::string name = a->Name();
      if (name == "name" || (name == "ID" && (generic_tag(tag) || is_subtree))) continue;
      if (int i = precondition_index(name); i >= 0) {
        config.preconditions[static_cast<std::size_t>(i)] =
            parse_script(a->Value(), name, line, config.path);
      } else if (int k = postcondition_index(name); k >= 0) {
        config.postconditions[static_cast<std::size_t>(k)] =
            parse_script(a->Value(), name, line, config.path);
      } else {
        ports[name] = a->Value();
      }
    }
    if (is_subtree) return build_subtree(e, std::move(config), std::move(ports), bb, depth);

    const NodeManifest* manifest = substitute(id, config.path, ports, line);
    if (manifest == nullptr) manifest = registry_.find(id);
    if (manifest == nullptr) {
      throw LoadError{line,
                      config.path + ": unknown node '" + id + "'" + hint(id, registry_.ids())};
    }
    check_ports(*manifest, ports, line, config.path);
    std::vector<const XMLElement*> children;
    for (const XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) {
      children.push_back(c);
    }
    check_children(*manifest, children.size(), line, config.path);
    config.id = manifest->id;  // the substitute's, when one was made
    config.kind = manifest->kind;
    config.ports = std::move(ports);
    config.port_info = &manifest->ports;
    const std::string path = config.path;
    TreeNode* node = create(*manifest, std::move(config), line);
    for (const XMLElement* c : children) {
      TreeNode* child = build_node(*c, path, bb, depth + 1);
      if (auto* control = dynamic_cast<ControlNode*>(node)) {
        control->add_child(child);
      } else if (auto* decorator = dynamic_cast<DecoratorNode*>(node)) {
        decorator->set_child(child);
      }
    }
    return node;
  }

  TreeNode* build_subtree(const XMLElement& e, NodeConfig config,
                          std::map<std::string, std::string> ports, Blackboard& parent, int depth) {
    const int line = e.GetLineNum();
    const std::string target = e.Attribute("ID");
    auto it = trees_.find(target);
    if (it == trees_.end()) {
      throw LoadError{line, config.path + ": SubTree '" + target + "' is not defined" +
                                hint(target, tree_ids())};
    }
    if (std::find(stack_.begin(), stack_.end(), target) != stack_.end()) {
      throw LoadError{line, config.path + ": SubTree '" + target + "' includes itself"};
    }
    if (e.FirstChildElement() != nullptr) {
      throw LoadError{line, config.path + ": <SubTree> takes no child elements"};
    }
    Blackboard* bb = &parent;
    const auto flag = [&](const char* key) {
      auto p = ports.find(key);
      if (p == ports.end()) return false;
      const bool on = p->second == "true" || p->second == "1";
      ports.erase(p);
      return on;
    };
    // Both spellings are taken off the port list, whichever is set.
    const bool autoremap_v4 = flag("_autoremap");
    const bool autoremap_v3 = flag("__autoremap");
    const bool autoremap = autoremap_v4 || autoremap_v3;
    const bool shared = flag("__shared_blackboard");
    if (!shared) {
      tree_->blackboards_.push_back(std::make_unique<Blackboard>(&parent));
      bb = tree_->blackboards_.back().get();
      bb->enable_autoremap(autoremap);
      // In 4.x a `{key}` value remaps the port to the parent's key and any other is a
      // literal; in 3.x every value is the parent's key (3.8's SubTree remaps each
      // attribute; only its SubTreePlus took literals).
      const bool v3 = tree_->context_->dialect == Dialect::kRos2Tms;
      for (const auto& [port, value] : ports) {
        const bool braced = value.size() >= 2 && value.front() == '{' && value.back() == '}';
        if (braced || v3) {
          const std::string key = braced ? value.substr(1, value.size() - 2) : value;
          bb->add_remapping(port, key == "=" ? port : key);
        } else {
          bb->set(port, common::parse_flag_value(value));
        }
      }
    }
    const NodeManifest* manifest = registry_.find("SubTree");
    config.kind = NodeKind::kSubTree;
    config.port_info = &manifest->ports;
    config.ports = {};
    const std::string path = config.path;
    auto* node = static_cast<DecoratorNode*>(create(*manifest, std::move(config), line));
    stack_.push_back(target);
    node->set_child(build_node(tree_root(*it->second), path, *bb, depth + 1));
    stack_.pop_back();
    return node;
  }

  void check_ports(const NodeManifest& m, const std::map<std::string, std::string>& ports, int line,
                   const std::string& path) {
    std::vector<std::string> known;
    for (const PortInfo& p : m.ports) known.push_back(p.name);
    for (const auto& [name, value] : ports) {
      if (std::find(known.begin(), known.end(), name) == known.end()) {
        throw LoadError{line, path + ": " + m.id + " has no port '" + name + "'" +
                                  (known.empty() ? std::string(" (it has no ports)")
                                                 : " (ports: " + common::join(known) + ")") +
                                  hint(name, known)};
      }
    }
    for (const PortInfo& p : m.ports) {
      const auto given = ports.find(p.name);
      if (given != ports.end()) check_type(p.name, p.type, given->second, line, path, "");
      if (p.required && ports.find(p.name) == ports.end()) {
        throw LoadError{line,
                        path + ": " + m.id + " is missing its required port '" + p.name + "'"};
      }
    }
    if (const auto model = models_.find(m.id); model != models_.end()) {
      for (const ModelPort& p : model->second) {
        const auto given = ports.find(p.name);
        if (given == ports.end()) continue;
        check_type(p.name, p.type, given->second, line, path,
                   " (the type the TreeNodesModel at line " + std::to_string(p.line) + " states)");
      }
    }
  }

  // A literal port value of the port's type, read by BehaviorTree.CPP's convertFromString
  // rules (port_types.hpp) when the tree loads; a {key} (or a bare "=") is read when ticked.
  static void check_type(const std::string& port, const std::string& type, const std::string& value,
                         int line, const std::string& path, const std::string& source) {
    if (value.find('{') != std::string::npos || value == "=") return;
    if (const std::optional<std::string> why = literal_type_error(type, value)) {
      throw LoadError{line, "a type mismatch at " + path + ", port " + port + ": expected " + type +
                                source + ", got \"" + value + "\": " + *why};
    }
  }

  static void check_children(const NodeManifest& m, std::size_t n, int line,
                             const std::string& path) {
    const auto count = static_cast<int>(n);
    if (count < m.min_children || (m.max_children >= 0 && count > m.max_children)) {
      std::string expected = m.max_children == m.min_children ? std::to_string(m.min_children)
                             : m.max_children < 0 ? "at least " + std::to_string(m.min_children)
                                                  : std::to_string(m.min_children) + " to " +
                                                        std::to_string(m.max_children);
      throw LoadError{line, path + ": " + m.id + " takes " + expected + " child node" +
                                (expected == "1" ? "" : "s") + ", found " + std::to_string(n)};
    }
  }

  static Script parse_script(const char* text, const std::string& attr, int line,
                             const std::string& path) {
    try {
      return Script::parse(text);
    } catch (const ScriptError& e) {
      throw LoadError{
          line, path + ": " + attr + ": column " + std::to_string(e.column()) + ": " + e.what()};
    }
  }

  TreeNode* create(const NodeManifest& m, NodeConfig config, int line) {
    const std::string path = config.path;
    std::unique_ptr<TreeNode> node;
    try {
      node = m.create(std::move(config));
    } catch (const ScriptError& e) {
      throw LoadError{line,
                      path + ": " +
                          (e.column() > 0 ? "column " + std::to_string(e.column()) + ": " : "") +
                          e.what()};
    } catch (const std::exception& e) {
      throw LoadError{line, path + ": " + e.what()};
    }
    TreeNode* raw = node.get();
    tree_->owned_.push_back(std::move(node));
    tree_->preorder_.push_back(raw);
    return raw;
  }

  const tinyxml2::XMLDocument& doc_;
  std::string file_;
  const LoadOptions& options_;
  const NodeRegistry& registry_;
  std::map<std::string, const XMLElement*> trees_;
  struct ModelPort {
    std::string name;
    std::string type;
    int line;
  };
  std::map<std::string, std::vector<ModelPort>, std::less<>> models_;
  std::vector<std::string> stack_;
  std::unique_ptr<Tree> tree_;
  int next_uid_ = 1;
};

DialectChoice choose_dialect(std::string_view xml) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS || doc.RootElement() == nullptr) {
    return {Dialect::kBtcpp4, "not a readable document"};
  }
  const XMLElement* root = doc.RootElement();
  if (const char* format = root->Attribute("BTCPP_format")) {
    return {std::string_view(format) == "4" ? Dialect::kBtcpp4 : Dialect::kRos2Tms,
            std::string("BTCPP_format=\"") + format + "\""};
  }
  static const std::set<std::string_view> kOnlyIn3 = {
      "SubTreePlus", "BlackboardCheckInt", "BlackboardCheckDouble", "BlackboardCheckString"};
  // In document order, so that the reason names the first such element.
  std::vector<const XMLElement*> todo;
  for (const XMLElement* t = root->LastChildElement("BehaviorTree"); t;
       t = t->PreviousSiblingElement("BehaviorTree"))
    todo.push_back(t);
  while (!todo.empty()) {
    const XMLElement* e = todo.back();
    todo.pop_back();
    const std::string_view tag = e->Name();
    if (generic_tag(tag) && e->Attribute("ID"))
      return {Dialect::kRos2Tms,
              "<" + std::string(tag) + " ID=...> at line " + std::to_string(e->GetLineNum())};
    if (kOnlyIn3.count(tag))
      return {Dialect::kRos2Tms, std::string(tag) + " (BehaviorTree.CPP 3.x) at line " +
                                     std::to_string(e->GetLineNum())};
    for (const XMLElement* c = e->LastChildElement(); c; c = c->PreviousSiblingElement()) {
      todo.push_back(c);
    }
  }
  return {Dialect::kBtcpp4, "no BTCPP_format and nothing of 3.x"};
}

Dialect detect_dialect(std::string_view xml) { return choose_dialect(xml).dialect; }

TreeLoadResult load_tree_xml(std::string_view xml, const std::string& file,
                             const LoadOptions& options) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) {
    TreeLoadResult r;
    r.diagnostics.push_back({common::Severity::kError, file, doc.ErrorLineNum(), 0, "",
                             std::string("invalid XML: ") + doc.ErrorStr()});
    return r;
  }
  const Dialect dialect = options.dialect.value_or(detect_dialect(xml));
  return TreeBuilder(doc, file, options).build(dialect);
}

TreeLoadResult load_tree_file(const std::filesystem::path& path, const LoadOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    TreeLoadResult r;
    r.diagnostics.push_back(
        {common::Severity::kError, path.string(), 0, 0, "", "cannot read the file"});
    return r;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return load_tree_xml(text.str(), path.string(), options);
}

}  // namespace tandem::executor
