// Fuzzes the scripting language: parsing reports, never crashes; a script that
// parses is evaluated on a blackboard with a few entries and may only throw
// ScriptError.

#include <cstdint>
#include <string_view>

#include "executor/script.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tandem::executor;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  Script script;
  try {
    script = Script::parse(text);
  } catch (const ScriptError&) {
    return 0;
  }
  Blackboard root;
  Blackboard bb(&root);
  bb.set("a", std::int64_t{1});
  bb.set("s", std::string("text"));
  bb.set("f", 2.5);
  bb.set("b", true);
  const EnumTable enums = {{"RED", 1}, {"GREEN", 2}};
  try {
    (void)script.evaluate(bb, enums);
  } catch (const ScriptError&) {
  }
  return 0;
}
