#include "executor/btlog.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "common/file_io.hpp"
namespace tandem::executor {
namespace {

std::uint8_t status_byte(NodeStatus s) {
  switch (s) {
    case NodeStatus::kIdle:
      return 0;
    case NodeStatus::kRunning:
      return 1;
    case NodeStatus::kSuccess:
      return 2;
    case NodeStatus::kFailure:
      return 3;
    case NodeStatus::kSkipped:
      return 4;
  }
  return 0;
}

// Little-endian, whatever the host.
void put(std::string& out, std::uint64_t value, int bytes) {
  for (int k = 0; k < bytes; ++k) out.push_back(static_cast<char>((value >> (8 * k)) & 0xff));
}

class XmlWriter {
 public:
  explicit XmlWriter(tinyxml2::XMLDocument& doc) : doc_(doc) {}

  // A node and what is below it; a SubTree's tree goes into a BehaviorTree of its own.
  void node(const TreeNode& n, tinyxml2::XMLElement& parent, tinyxml2::XMLElement& root) {
    const bool subtree = n.config().kind == NodeKind::kSubTree;
    tinyxml2::XMLElement* e = doc_.NewElement(subtree ? "SubTree" : n.config().id.c_str());
    parent.InsertEndChild(e);
    const auto id = n.config().ports.find("ID");
    const std::string subtree_id = id != n.config().ports.end() ? id->second : n.name();
    if (subtree) {
      e->SetAttribute("ID", subtree_id.c_str());
      e->SetAttribute("_fullpath", n.path().c_str());
    }
    e->SetAttribute("name", n.name().c_str());
    e->SetAttribute("_uid", n.uid());
    for (const auto& [port, value] : n.config().ports) {
      if (port != "ID" && port != "name") e->SetAttribute(port.c_str(), value.c_str());
    }
    if (subtree) {
      tinyxml2::XMLElement* tree = doc_.NewElement("BehaviorTree");
      tree->SetAttribute("ID", subtree_id.c_str());
      tree->SetAttribute("_fullpath", n.path().c_str());
      root.InsertEndChild(tree);
      for (const TreeNode* c : n.children()) node(*c, *tree, root);
      return;
    }
    for (const TreeNode* c : n.children()) node(*c, *e, root);
  }

 private:
  tinyxml2::XMLDocument& doc_;
};

}  // namespace

std::string btlog_tree_xml(const Tree& tree) {
  tinyxml2::XMLDocument doc;
  tinyxml2::XMLElement* root = doc.NewElement("root");
  root->SetAttribute("BTCPP_format", 4);
  root->SetAttribute("main_tree_to_execute", tree.main_tree_id().c_str());
  doc.InsertFirstChild(root);
  tinyxml2::XMLElement* main = doc.NewElement("BehaviorTree");
  main->SetAttribute("ID", tree.main_tree_id().c_str());
  root->InsertEndChild(main);
  XmlWriter(doc).node(tree.root(), *main, *root);
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return std::string(printer.CStr(), static_cast<std::size_t>(printer.CStrSize() - 1));
}

std::optional<std::string> write_btlog(const Tree& tree, const std::vector<TraceEvent>& events,
                                       const std::string& path, std::int64_t start_epoch_us) {
  const std::string suffix = ".btlog";
  if (path.size() < suffix.size() ||
      path.compare(path.size() - suffix.size(), suffix.size(), suffix) != 0)
    return path + ": a FileLogger2 log must be named *.btlog (Groot2 reads only those)";
  const std::string xml = btlog_tree_xml(tree);
  std::string out = "BTCPP4-FileLogger2";
  out.push_back(1);  // protocol
  put(out, static_cast<std::uint32_t>(xml.size()), 4);
  out += xml;
  put(out, static_cast<std::uint64_t>(start_epoch_us), 8);
  for (const TraceEvent& e : events) {
    if (e.halted) continue;
    const auto usec = static_cast<std::uint64_t>(std::llround(std::max(0.0, e.time) * 1e6));
    put(out, usec, 6);
    put(out, static_cast<std::uint16_t>(e.uid), 2);
    put(out, status_byte(e.to), 1);
  }
  // Atomically: a log from an earlier run is replaced whole or left as it was.
  if (!common::write_file_atomically(path, out)) return path + ": cannot be written";
  return std::nullopt;
}

BtlogFiles write_btlogs(const MultiTreeRunner& runner, const std::string& dir) {
  BtlogFiles out;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    out.error = dir + ": cannot be created (" + ec.message() + ")";
    return out;
  }
  for (std::size_t i = 0; i < runner.size(); ++i) {
    std::vector<TraceEvent> events;
    for (const TraceEvent& e : runner.trace()) {
      if (e.tree == runner.machine(i)) events.push_back(e);
    }
    const std::string path = (std::filesystem::path(dir) / (runner.machine(i) + ".btlog")).string();
    if (auto error = write_btlog(runner.tree(i), events, path, 0)) {
      out.error = *error;
      return out;
    }
    out.paths.push_back(path);
  }
  return out;
}

}  // namespace tandem::executor
