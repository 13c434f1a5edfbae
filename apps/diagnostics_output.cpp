#include "apps/diagnostics_output.hpp"

namespace tandem::apps {

void print_diagnostics(std::ostream& out, const std::vector<common::Diagnostic>& diagnostics) {
  for (const common::Diagnostic& d : diagnostics) out << d.format() << "\n";
}

nlohmann::json diagnostics_json(const std::vector<common::Diagnostic>& diagnostics) {
  nlohmann::json out = nlohmann::json::array();
  for (const common::Diagnostic& d : diagnostics) out.push_back(d);
  return out;
}

std::string dump_json(const nlohmann::json& value) {
  return value.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace tandem::apps
