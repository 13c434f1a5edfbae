#pragma once
// The local blackboard of a tree or subtree (BehaviorTree.CPP semantics): typed
// entries, SubTree port remapping to the parent, `_autoremap`, and `@key` for the
// root blackboard. Values are the flag variant; ports convert from strings.

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/flag_value.hpp"

namespace tandem::executor {

using Value = common::FlagValue;

class Blackboard {
 public:
  /// `parent` outlives this blackboard (the Tree owns both).
  explicit Blackboard(Blackboard* parent = nullptr);

  [[nodiscard]] std::optional<Value> get(std::string_view key) const;
  /// The entry `key` resolves to (here or where it is remapped), or nullptr. No copy:
  /// the pointer is valid until the entry is erased (entries never are).
  [[nodiscard]] const Value* find(std::string_view key) const;
  [[nodiscard]] Value* find_mutable(std::string_view key);
  /// Unique for the life of the process: lets callers cache find() results, which stay
  /// valid because entries are never erased and a key, once resolved, always resolves
  /// to the same entry.
  [[nodiscard]] std::uint64_t id() const { return id_; }
  void set(std::string_view key, Value value);
  /// Whether `key` resolves to an existing entry (here or where it is remapped to).
  [[nodiscard]] bool contains(std::string_view key) const;

  /// SubTree port `internal` refers to the parent's `external` key.
  void add_remapping(std::string internal, std::string external);
  /// Keys not found here are looked up (and created) in the parent; keys starting with
  /// '_' stay private.
  void enable_autoremap(bool on) { autoremap_ = on; }

  [[nodiscard]] Blackboard& root();
  [[nodiscard]] const Blackboard& root() const;
  [[nodiscard]] std::vector<std::string> local_keys() const;

 private:
  Blackboard* parent_;
  std::uint64_t id_;
  std::map<std::string, Value, std::less<>> entries_;
  std::map<std::string, std::string, std::less<>> remapping_;
  bool autoremap_ = false;
};

/// Value conversions as BehaviorTree.CPP's convertFromString does them.
[[nodiscard]] std::optional<bool> to_bool(const Value& value);
[[nodiscard]] std::optional<double> to_number(const Value& value);
[[nodiscard]] std::optional<std::int64_t> to_integer(const Value& value);

}  // namespace tandem::executor
