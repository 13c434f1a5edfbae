#include "executor/fresh_flags.hpp"

#include <utility>

namespace tandem::executor {

FreshFlags::FreshFlags(GlobalBlackboard& inner, const hal::Clock& clock,
                       std::map<std::string, double, std::less<>> max_age_s)
    : inner_(inner), clock_(clock), max_age_s_(std::move(max_age_s)) {}

void FreshFlags::confirm(std::string_view flag, double at_s) {
  const auto it = confirmed_at_.find(flag);
  if (it == confirmed_at_.end()) {
    confirmed_at_.emplace(std::string(flag), at_s);
  } else if (at_s > it->second) {
    it->second = at_s;
  }
}

bool FreshFlags::stale(std::string_view flag) const {
  const auto bound = max_age_s_.find(flag);
  if (bound == max_age_s_.end()) return false;
  const auto at = confirmed_at_.find(flag);
  return at == confirmed_at_.end() || clock_.now() - at->second > bound->second;
}

std::optional<FlagRecord> FreshFlags::read(std::string_view flag) {
  if (stale(flag)) return std::nullopt;
  return inner_.read(flag);
}

std::optional<std::string> FreshFlags::write(std::string_view flag, const Value& value,
                                             std::string_view writer, double sim_time) {
  return inner_.write(flag, value, writer, sim_time);
}

}  // namespace tandem::executor
