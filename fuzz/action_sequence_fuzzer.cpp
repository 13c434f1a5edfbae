// Fuzzes the Action Sequence parser with arbitrary bytes (LLM replies are untrusted).
// Beyond "no crash", checks the round trip: a parsed sequence prints to text that
// parses back to the same sequence and prints identically; and the checker runs on it.

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "planner/sequence/action_sequence_parser.hpp"
#include "planner/sequence/action_sequence_printer.hpp"
#include "planner/sequence/plan_checker.hpp"
#include "site/site_loader.hpp"

namespace {

const tandem::site::Site* paper_site() {
  static const auto loaded = tandem::site::load_site_file("assets/sites/paper_site.json");
  return loaded.site ? &*loaded.site : nullptr;
}

[[noreturn]] void fail(const char* what, const std::string& text) {
  std::fprintf(stderr, "%s\n--- text ---\n%s\n", what, text.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tandem::planner;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  ParseResult parsed = parse_action_sequence(text, "fuzz");
  if (!parsed.sequence) {
    if (parsed.diagnostics.empty()) fail("parse failed without a diagnostic", std::string(text));
    return 0;
  }
  const std::string printed = print_action_sequence(*parsed.sequence);
  ParseResult again = parse_action_sequence(printed, "printed");
  if (!again.sequence) fail("printed sequence does not parse", printed);
  if (!(*again.sequence == *parsed.sequence)) fail("round trip changed the sequence", printed);
  if (print_action_sequence(*again.sequence) != printed) fail("printing is not stable", printed);
  if (const tandem::site::Site* site = paper_site()) {
    (void)check_plan(*parsed.sequence, *site, "fuzz");
  }
  return 0;
}
