#pragma once
// The parts of site loading, one per section of the site file. Internal to site/.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/json_reader.hpp"
#include "site/site.hpp"

namespace tandem::site {

/// JSON pointer of each element kept in the Site, in the same order, so that later
/// cross-reference checks can name the element they complain about.
struct SitePointers {
  std::vector<std::string> places, machines, records, paths, default_flags, write_rules, piles;
};

void parse_places(common::JsonReader& in, const nlohmann::json& root, Site& site,
                  SitePointers& where);
void parse_machines(common::JsonReader& in, const nlohmann::json& root, Site& site,
                    SitePointers& where);
void parse_records(common::JsonReader& in, const nlohmann::json& root, Site& site,
                   SitePointers& where);
void parse_paths(common::JsonReader& in, const nlohmann::json& root, Site& site,
                 SitePointers& where);
void parse_default_flags(common::JsonReader& in, const nlohmann::json& root, Site& site,
                         SitePointers& where);
void parse_write_rules(common::JsonReader& in, const nlohmann::json& root, Site& site,
                       SitePointers& where);
/// The optional `terrain` member; piles are checked against places in check_site.
void parse_terrain(common::JsonReader& in, const nlohmann::json& root, Site& site,
                   SitePointers& where);
/// The optional `sensors` member (after machines and default flags, which it names).
void parse_sensors(common::JsonReader& in, const nlohmann::json& root, Site& site);
/// The optional `safety` member (after places, which it names).
void parse_safety(common::JsonReader& in, const nlohmann::json& root, Site& site);

/// Cross-references: unknown places, machines and records; duplicates; geometry.
void check_site(common::JsonReader& in, const Site& site, const SitePointers& where);

}  // namespace tandem::site
