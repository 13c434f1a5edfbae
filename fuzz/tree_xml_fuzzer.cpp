// Fuzzes the behavior-tree XML loader (trees come from LLMs and from files): loading
// must report, never crash; a tree that loads is ticked a few times against
// scripted machines and must end each tick or report a RuntimeError.

#include <cstdint>
#include <memory>
#include <string_view>

#include "executor/global_blackboard.hpp"
#include "executor/services.hpp"
#include "executor/xml_loader.hpp"
#include "hal/scripted_machine.hpp"
#include "site/site_loader.hpp"

namespace {

const tandem::site::Site* paper_site() {
  static const auto loaded = tandem::site::load_site_file("assets/sites/paper_site.json");
  return loaded.site ? &*loaded.site : nullptr;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tandem;
  const std::string_view xml(reinterpret_cast<const char*>(data), size);
  executor::TreeLoadResult r = executor::load_tree_xml(xml, "fuzz.xml");
  if (!r.tree) return 0;
  hal::ManualClock clock;
  executor::MemoryGlobalBlackboard flags(paper_site());
  executor::AutoConfirmGate gate;
  hal::ScriptedMachine zx200("zx200", clock, 0.3);
  hal::ScriptedMachine mst("mst110cr_2", clock, 0.3);
  executor::ExecutorServices services;
  services.flags = &flags;
  services.site = paper_site();
  services.gate = &gate;
  services.writer = "excavator";
  services.machines = {{"zx200", &zx200}, {"mst110cr_2", &mst}};
  r.tree->context().clock = &clock;
  r.tree->context().services = &services;
  try {
    for (int i = 0; i < 20; ++i) {
      (void)r.tree->tick();
      clock.advance(0.1);
    }
    r.tree->halt();
  } catch (const executor::RuntimeError&) {
  }
  return 0;
}
