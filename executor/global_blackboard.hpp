#pragma once
// The Global Blackboard: flags shared by every machine's tree and by sensing. Each
// write is versioned, stamped with simulated time and writer, checked against the
// site's write permissions, and kept in an audit log (refused writes too).

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "executor/blackboard.hpp"

namespace tandem::site {
class Site;
}

namespace tandem::executor {

struct FlagRecord {
  Value value;
  std::int64_t version = 0;
  double sim_time = 0;
  std::string writer;
};

struct AuditEntry {
  std::string flag;
  Value value;
  std::int64_t version = 0;  ///< version after the write; 0 when refused
  double sim_time = 0;
  std::string writer;
  bool accepted = true;
  std::string reason;  ///< why it was refused
};

/// How a backend's refusal begins when the write never reached the store (a server out
/// of reach), as opposed to the store refusing it: the writer may try again.
inline constexpr std::string_view kNotWritten = "not written: ";
[[nodiscard]] inline bool is_not_written(std::string_view refusal) {
  return refusal.substr(0, kNotWritten.size()) == kNotWritten;
}

class GlobalBlackboard {
 public:
  virtual ~GlobalBlackboard() = default;
  [[nodiscard]] virtual std::optional<FlagRecord> read(std::string_view flag) = 0;
  /// nullopt when written; otherwise why the write was refused (also audited).
  [[nodiscard]] virtual std::optional<std::string> write(std::string_view flag, const Value& value,
                                                         std::string_view writer,
                                                         double sim_time) = 0;
  [[nodiscard]] virtual std::vector<AuditEntry> audit() const = 0;
  /// How many writes the audit holds; what a watcher asks every step, so a backend that
  /// keeps the audit at hand answers it without copying it.
  [[nodiscard]] virtual std::size_t audit_size() const { return audit().size(); }
};

/// In-memory backend: deterministic, for rehearsal and tests.
class MemoryGlobalBlackboard final : public GlobalBlackboard {
 public:
  /// With a site: writes are checked against its permissions, and its default
  /// flags start at their initial values (writer "site", version 1).
  explicit MemoryGlobalBlackboard(const site::Site* site = nullptr);

  [[nodiscard]] std::optional<FlagRecord> read(std::string_view flag) override;
  [[nodiscard]] std::optional<std::string> write(std::string_view flag, const Value& value,
                                                 std::string_view writer, double sim_time) override;
  [[nodiscard]] std::vector<AuditEntry> audit() const override { return audit_; }
  [[nodiscard]] std::size_t audit_size() const override { return audit_.size(); }
  /// Checks later writes against `site`'s permissions instead (a run that goes on with
  /// other trees, which may write what their own trees write).
  void set_permissions(const site::Site* site) { site_ = site; }
  /// Every flag as it stands, by name.
  [[nodiscard]] const std::map<std::string, FlagRecord, std::less<>>& records() const {
    return flags_;
  }

 private:
  const site::Site* site_;
  std::map<std::string, FlagRecord, std::less<>> flags_;
  std::vector<AuditEntry> audit_;
};

}  // namespace tandem::executor
