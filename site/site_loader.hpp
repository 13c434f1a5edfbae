#pragma once
// Loads a site file (JSON, schema in assets/sites/README.md) into a Site, reporting
// every problem found with its JSON pointer, not only the first.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/diagnostic.hpp"
#include "site/site.hpp"

namespace tandem::site {

struct SiteLoadResult {
  std::optional<Site> site;  ///< Set when there were no errors (warnings allowed).
  std::vector<common::Diagnostic> diagnostics;
};

/// Parses site JSON text; `source` names it in diagnostics.
[[nodiscard]] SiteLoadResult parse_site(std::string_view text, const std::string& source);

/// Reads and parses a site file. An unreadable file is a diagnostic, not an exception.
[[nodiscard]] SiteLoadResult load_site_file(const std::filesystem::path& path);

}  // namespace tandem::site
