// Fuzzes the site loader with arbitrary bytes: it must report, never crash or throw.

#include <cstdint>
#include <string_view>

#include "site/site_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const tandem::site::SiteLoadResult r = tandem::site::parse_site(text, "fuzz.json");
  if (r.site) {
    // Exercise the lookups a loaded site serves.
    for (const auto& m : r.site->machines) {
      for (const auto& p : r.site->places) {
        (void)r.site->find_path(m.id, m.initial_place, p.name);
        (void)r.site->write_refusal(m.id, p.name, true);
      }
    }
  }
  for (const auto& d : r.diagnostics) (void)d.format();
  return 0;
}
