#include "executor/blackboard.hpp"

#include <atomic>
#include <charconv>
#include <cmath>

namespace tandem::executor {

Blackboard::Blackboard(Blackboard* parent) : parent_(parent) {
  static std::atomic<std::uint64_t> next_id{1};
  id_ = next_id.fetch_add(1, std::memory_order_relaxed);
}

Blackboard::Entry* Blackboard::find_entry(std::string_view key) {
  if (key.empty()) return nullptr;
  if (key.front() == '@') return root().find_entry(key.substr(1));
  if (auto it = entries_.find(key); it != entries_.end()) return &it->second;
  if (parent_ != nullptr) {
    if (auto remap = remapping_.find(key); remap != remapping_.end()) {
      return parent_->find_entry(remap->second);
    }
    if (autoremap_ && key.front() != '_') return parent_->find_entry(key);
  }
  return nullptr;
}

const Value* Blackboard::find(std::string_view key) const {
  const Entry* e = const_cast<Blackboard*>(this)->find_entry(key);
  return e != nullptr && e->present() ? &e->value() : nullptr;
}

std::optional<Value> Blackboard::get(std::string_view key) const {
  const Value* v = find(key);
  if (v == nullptr) return std::nullopt;
  return *v;
}

bool Blackboard::contains(std::string_view key) const { return find(key) != nullptr; }

std::optional<std::uint64_t> Blackboard::sequence(std::string_view key) const {
  const Entry* e = const_cast<Blackboard*>(this)->find_entry(key);
  if (e == nullptr || !e->present()) return std::nullopt;
  return e->sequence();
}

void Blackboard::unset(std::string_view key) {
  if (Entry* e = find_entry(key)) e->unset();
}

void Blackboard::set(std::string_view key, Value value) {
  if (key.empty()) return;
  if (Entry* existing = find_entry(key)) {
    existing->assign(std::move(value));
    return;
  }
  if (key.front() == '@') {
    root().set(key.substr(1), std::move(value));
    return;
  }
  // A new entry: created where the key is remapped to, or here.
  if (parent_ != nullptr) {
    auto remap = remapping_.find(key);
    if (remap != remapping_.end()) {
      parent_->set(remap->second, std::move(value));
      return;
    }
    if (autoremap_ && key.front() != '_') {
      parent_->set(key, std::move(value));
      return;
    }
  }
  entries_.emplace(std::string(key), Entry(std::move(value)));
}

void Blackboard::add_remapping(std::string internal, std::string external) {
  remapping_[std::move(internal)] = std::move(external);
}

Blackboard& Blackboard::root() { return parent_ == nullptr ? *this : parent_->root(); }
const Blackboard& Blackboard::root() const { return parent_ == nullptr ? *this : parent_->root(); }

std::vector<std::string> Blackboard::local_keys() const {
  std::vector<std::string> out;
  for (const auto& [k, e] : entries_) {
    if (e.present()) out.push_back(k);
  }
  return out;
}

std::optional<bool> to_bool(const Value& value) {
  if (const bool* b = std::get_if<bool>(&value)) return *b;
  if (const auto* i = std::get_if<std::int64_t>(&value)) return *i != 0;
  if (const double* d = std::get_if<double>(&value)) return *d != 0.0;
  const std::string& s = std::get<std::string>(value);
  if (s == "true" || s == "True" || s == "TRUE" || s == "1") return true;
  if (s == "false" || s == "False" || s == "FALSE" || s == "0") return false;
  return std::nullopt;
}

std::optional<double> to_number(const Value& value) {
  if (const bool* b = std::get_if<bool>(&value)) return *b ? 1.0 : 0.0;
  if (const auto* i = std::get_if<std::int64_t>(&value)) return static_cast<double>(*i);
  if (const double* d = std::get_if<double>(&value)) return *d;
  const std::string& s = std::get<std::string>(value);
  double d = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), d);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size() || s.empty()) return std::nullopt;
  return d;
}

std::optional<std::int64_t> to_integer(const Value& value) {
  if (const auto* i = std::get_if<std::int64_t>(&value)) return *i;
  const auto d = to_number(value);
  if (!d || std::floor(*d) != *d || std::abs(*d) > 9.0e18) return std::nullopt;
  return static_cast<std::int64_t>(*d);
}

}  // namespace tandem::executor
