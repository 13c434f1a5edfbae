#include "executor/global_blackboard.hpp"
#include "site/site.hpp"

namespace tandem::executor {

MemoryGlobalBlackboard::MemoryGlobalBlackboard(const site::Site* site) : site_(site) {
  if (site_ == nullptr) return;
  for (const site::DefaultFlag& f : site_->default_flags) {
    flags_[f.name] = FlagRecord{f.initial, 1, 0.0, "site"};
    audit_.push_back({f.name, f.initial, 1, 0.0, "site", true, ""});
  }
}

std::optional<FlagRecord> MemoryGlobalBlackboard::read(std::string_view flag) {
  auto it = flags_.find(flag);
  if (it == flags_.end()) return std::nullopt;
  return it->second;
}

std::optional<std::string> MemoryGlobalBlackboard::write(std::string_view flag, const Value& value,
                                                         std::string_view writer, double sim_time) {
  if (site_ != nullptr) {
    if (auto refusal = site_->write_refusal(writer, flag, value)) {
      audit_.push_back(
          {std::string(flag), value, 0, sim_time, std::string(writer), false, *refusal});
      return refusal;
    }
  }
  FlagRecord& r = flags_[std::string(flag)];
  r.value = value;
  r.version += 1;
  r.sim_time = sim_time;
  r.writer = std::string(writer);
  audit_.push_back({std::string(flag), value, r.version, sim_time, std::string(writer), true, ""});
  return std::nullopt;
}

}  // namespace tandem::executor
