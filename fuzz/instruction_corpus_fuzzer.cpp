// Fuzzes the corpus file reader with arbitrary bytes: it must report, never crash or
// throw (the sites it names are read from the repository's assets).

#include <cstdint>
#include <string_view>

#include "rehearsal/corpus_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const tandem::rehearsal::CorpusLoadResult r = tandem::rehearsal::parse_corpus(text, "fuzz.json");
  for (const auto& e : r.entries) (void)e.instruction.size();
  for (const auto& d : r.diagnostics) (void)d.format();
  return 0;
}
