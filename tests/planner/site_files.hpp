#pragma once
// A site file loaded once per test binary, by its path (tests run from the project root).

#include <map>
#include <string>

#include "site/site_loader.hpp"

namespace tandem::planner {

inline const site::Site& site_named(const std::string& file) {
  static std::map<std::string, site::Site> cache;
  auto it = cache.find(file);
  if (it == cache.end()) it = cache.emplace(file, *site::load_site_file(file).site).first;
  return it->second;
}

}  // namespace tandem::planner
