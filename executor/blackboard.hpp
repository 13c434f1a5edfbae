#pragma once
// The local blackboard of a tree or subtree (BehaviorTree.CPP semantics): typed
// entries, SubTree port remapping to the parent, `_autoremap`, and `@key` for the
// root blackboard. Values are the flag variant; ports convert from strings.

#include <cstdint>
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
  /// An entry: its value, and how many times it was set (BehaviorTree.CPP's
  /// sequence_id, which WasEntryUpdated and the entry-updated decorators compare). An
  /// unset entry (UnsetBlackboard) reads as absent until it is set again.
  class Entry {
   public:
    explicit Entry(Value value) : value_(std::move(value)) {}
    [[nodiscard]] const Value& value() const { return value_; }
    [[nodiscard]] std::uint64_t sequence() const { return sequence_; }
    [[nodiscard]] bool present() const { return present_; }
    void assign(Value value) {
      value_ = std::move(value);
      ++sequence_;
      present_ = true;
    }
    void unset() { present_ = false; }

   private:
    Value value_;
    std::uint64_t sequence_ = 1;
    bool present_ = true;
  };

  /// `parent` outlives this blackboard (the Tree owns both).
  explicit Blackboard(Blackboard* parent = nullptr);

  [[nodiscard]] std::optional<Value> get(std::string_view key) const;
  /// The value `key` resolves to (here or where it is remapped), or nullptr. No copy:
  /// the pointer is valid while the entry is set.
  [[nodiscard]] const Value* find(std::string_view key) const;
  /// The entry `key` resolves to, set or not (nullptr when there has never been one).
  /// The pointer stays valid: entries are never erased (an unset one is marked so).
  [[nodiscard]] Entry* find_entry(std::string_view key);
  /// Unique for the life of the process: lets callers cache find_entry() results, which
  /// stay valid because entries are never erased and a key, once resolved, always
  /// resolves to the same entry.
  [[nodiscard]] std::uint64_t id() const { return id_; }
  void set(std::string_view key, Value value);
  /// The entry reads as absent until it is set again (UnsetBlackboard).
  void unset(std::string_view key);
  /// How many times the entry was set; nullopt when it is absent.
  [[nodiscard]] std::optional<std::uint64_t> sequence(std::string_view key) const;
  /// Whether `key` resolves to an entry that is set (here or where it is remapped to).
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
  std::map<std::string, Entry, std::less<>> entries_;
  std::map<std::string, std::string, std::less<>> remapping_;
  bool autoremap_ = false;
};

/// Value conversions as BehaviorTree.CPP's convertFromString does them.
[[nodiscard]] std::optional<bool> to_bool(const Value& value);
[[nodiscard]] std::optional<double> to_number(const Value& value);
[[nodiscard]] std::optional<std::int64_t> to_integer(const Value& value);

}  // namespace tandem::executor
