#include "rehearsal/loaded_trees.hpp"

#include <map>
#include <stdexcept>

#include "executor/flag_writers.hpp"
#include "executor/xml_loader.hpp"

namespace tandem::rehearsal {

LoadedTrees load_trees(const site::Site& site, const std::vector<TreeSource>& trees) {
  LoadedTrees out;
  std::map<std::string, executor::TreeFlagWrites> writes;
  for (const TreeSource& t : trees) {
    const std::string machine = machine_of_tree(t, site);
    if (machine.empty())
      throw std::runtime_error(t.file + ": cannot tell which machine this tree drives");
    executor::TreeLoadResult loaded = executor::load_tree_xml(t.xml, t.file);
    if (!loaded.tree) {
      std::string why;
      for (const auto& d : loaded.diagnostics) why += "\n  " + d.format();
      throw std::runtime_error(t.file + ": the tree does not load:" + why);
    }
    writes[machine] = executor::flag_writes(*loaded.tree, machine);
    out.trees.push_back({machine, std::move(loaded.tree)});
  }
  out.permissions = executor::with_tree_writers(site, writes);
  return out;
}

}  // namespace tandem::rehearsal
