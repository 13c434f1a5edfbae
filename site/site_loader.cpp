#include "site/site_loader.hpp"

#include "common/file_io.hpp"
#include "site/site_sections.hpp"

namespace tandem::site {
namespace {

// Converts nlohmann's byte offset of a syntax error into line and column.
void locate_byte(std::string_view text, std::size_t byte, int& line, int& column) {
  line = 1;
  column = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) {
      ++column;
    }
  }
}

}  // namespace

SiteLoadResult parse_site(std::string_view text, const std::string& source) {
  SiteLoadResult result;
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::parse_error& e) {
    common::Diagnostic d{common::Severity::kError, source, 0, 0, "", "invalid JSON: "};
    locate_byte(text, e.byte > 0 ? e.byte - 1 : 0, d.line, d.column);
    std::string what = e.what();
    // nlohmann's message starts with "[json.exception.parse_error.101] parse error at ...".
    const auto colon = what.find("]: ");
    d.message += colon == std::string::npos ? what : what.substr(colon + 3);
    result.diagnostics.push_back(std::move(d));
    return result;
  } catch (const nlohmann::json::exception& e) {
    // Numbers too large for a double, and the like: nlohmann gives no position.
    std::string what = e.what();
    const auto colon = what.find("] ");
    result.diagnostics.push_back(
        {common::Severity::kError, source, 0, 0, "",
         "invalid JSON: " + (colon == std::string::npos ? what : what.substr(colon + 2))});
    return result;
  }

  common::JsonReader in(source, result.diagnostics);
  if (!in.expect_object(root, "")) return result;
  in.check_keys(root, "",
                {"name", "description", "conventions", "places", "machines", "records", "paths",
                 "default_flags", "write_permissions", "default_flag_resets", "terrain", "safety",
                 "sensors"});
  Site site;
  site.source = source;
  site.name = in.string(root, "", "name", true).value_or("");
  site.description = in.string(root, "", "description", false).value_or("");
  SitePointers where;
  parse_places(in, root, site, where);
  parse_machines(in, root, site, where);
  parse_records(in, root, site, where);
  parse_paths(in, root, site, where);
  parse_default_flags(in, root, site, where);
  parse_write_rules(in, root, site, where);
  parse_terrain(in, root, site, where);
  parse_safety(in, root, site);
  parse_sensors(in, root, site);
  check_site(in, site, where);
  if (!common::has_errors(result.diagnostics)) result.site = std::move(site);
  return result;
}

SiteLoadResult load_site_file(const std::filesystem::path& path) {
  const std::optional<std::string> text = common::read_text_file(path);
  if (!text) {
    SiteLoadResult result;
    result.diagnostics.push_back(
        {common::Severity::kError, path.string(), 0, 0, "", "cannot read the site file"});
    return result;
  }
  return parse_site(*text, path.string());
}

}  // namespace tandem::site
