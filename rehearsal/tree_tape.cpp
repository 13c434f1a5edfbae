#include "rehearsal/tree_tape.hpp"

#include <cstring>
#include <type_traits>

#include "site/site.hpp"

namespace tandem::rehearsal {
namespace {

void put(std::string& out, double x) {
  char bytes[sizeof x];
  std::memcpy(bytes, &x, sizeof x);
  out.append(bytes, sizeof x);
}

void put(std::string& out, std::uint64_t x) {
  char bytes[sizeof x];
  std::memcpy(bytes, &x, sizeof x);
  out.append(bytes, sizeof x);
}

void put(std::string& out, std::string_view text) {
  put(out, static_cast<std::uint64_t>(text.size()));
  out.append(text);
}

void put(std::string& out, const hal::Pose3& p) {
  for (const double x : {p.x, p.y, p.z, p.qx, p.qy, p.qz, p.qw}) put(out, x);
}

void put(std::string& out, const hal::CommandBody& body) {
  put(out, static_cast<std::uint64_t>(body.index()));
  std::visit(
      [&](const auto& c) {
        using T = std::decay_t<decltype(c)>;
        if constexpr (std::is_same_v<T, hal::ChangePose>) {
          for (const double x : {c.targets.swing, c.targets.boom, c.targets.arm, c.targets.bucket})
            put(out, x);
        } else if constexpr (std::is_same_v<T, hal::Excavate>) {
          for (const double x : {c.x, c.y, c.z, c.theta_w, c.stroke_m, c.search_m}) put(out, x);
          put(out, static_cast<std::uint64_t>(c.theta_end_w.has_value()));
          if (c.theta_end_w) put(out, *c.theta_end_w);
        } else if constexpr (std::is_same_v<T, hal::ReleaseBucket>) {
          put(out, c.bucket_angle);
        } else if constexpr (std::is_same_v<T, hal::FollowWaypoints>) {
          put(out, static_cast<std::uint64_t>(c.waypoints.size()));
          for (const hal::Pose3& p : c.waypoints) put(out, p);
        } else if constexpr (std::is_same_v<T, hal::Swing> ||
                             std::is_same_v<T, hal::SetVesselAngle>) {
          put(out, c.angle);
        } else {
          static_assert(std::is_same_v<T, hal::Stop>, "every command has its key");
        }
      },
      body);
}

}  // namespace

std::string key_of(double number) {
  std::string out;
  put(out, number);
  return out;
}

std::string key_of(const executor::Value& value) {
  std::string out;
  put(out, static_cast<std::uint64_t>(value.index()));
  std::visit(
      [&](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, bool>) {
          put(out, static_cast<std::uint64_t>(v));
        } else if constexpr (std::is_same_v<T, std::int64_t>) {
          put(out, static_cast<std::uint64_t>(v));
        } else if constexpr (std::is_same_v<T, double>) {
          put(out, v);
        } else {
          put(out, std::string_view(v));
        }
      },
      value);
  return out;
}

std::string key_of(const hal::Command& command) {
  std::string out;
  put(out, command.body);
  put(out, static_cast<std::uint64_t>(command.plan_only));
  return out;
}

namespace {

bool same(const hal::CommandStatus& a, const hal::CommandStatus& b) {
  return a.state == b.state && a.reason == b.reason;
}
template <typename T>
bool same(const T& a, const T& b) {
  return a == b;
}

}  // namespace

const TapeEntry& TapedServices::expect(TapeEntry::Kind kind, const std::string& key) {
  if (cursor_ >= tape_.entries.size())
    throw TapeDiverged("the trees went on after the recorded run ended");
  const TapeEntry& e = tape_.entries[cursor_];
  if (e.kind != kind || e.key != key)
    throw TapeDiverged("call " + std::to_string(cursor_) + " differs from the recorded one");
  ++cursor_;
  return e;
}

template <typename Answer, typename Real, typename Key>
Answer TapedServices::call(TapeEntry::Kind kind, const Key& key, const Real& real) {
  switch (mode_) {
    case Mode::kLive:
      return real();
    case Mode::kRecord: {
      Answer a = real();
      recording_->entries.push_back({kind, key(), a});
      return a;
    }
    case Mode::kCheck: {
      Answer a = real();
      try {
        if (!same(std::get<Answer>(expect(kind, key()).answer), a))
          throw TapeDiverged("answered otherwise");
      } catch (const TapeDiverged& e) {
        throw std::logic_error(std::string("a run repeated on its own record went otherwise (") +
                               e.what() + "): it is not repeatable");
      }
      return a;
    }
    case Mode::kReplay:
      break;
  }
  return std::get<Answer>(expect(kind, key()).answer);
}

namespace {

using Kind = TapeEntry::Kind;
using Mode = TapedServices::Mode;

}  // namespace

class TapedServices::Flags final : public executor::GlobalBlackboard {
 public:
  Flags(TapedServices& owner, executor::GlobalBlackboard& real) : owner_(owner), real_(real) {}

  std::optional<executor::FlagRecord> read(std::string_view flag) override {
    return owner_.mode() == Mode::kReplay ? owner_.replayed_flag(flag) : real_.read(flag);
  }

  std::optional<std::string> write(std::string_view flag, const executor::Value& value,
                                   std::string_view writer, double sim_time) override {
    using Answer = std::optional<std::string>;
    const Answer answer = owner_.call<Answer>(
        Kind::kWrite,
        [&] {
          std::string key;
          put(key, flag);
          key += key_of(value);
          put(key, writer);
          put(key, sim_time);
          return key;
        },
        [&] { return real_.write(flag, value, writer, sim_time); });
    // The recorded run checked the write against its trees' permissions; the replayed
    // trees' own run would check it against theirs, and must be answered the same.
    if (owner_.mode() != Mode::kReplay) return answer;
    if (owner_.permissions() != nullptr &&
        owner_.permissions()->write_refusal(writer, flag, value) != answer)
      throw TapeDiverged("a write the replayed trees' permissions answer otherwise");
    if (!answer) owner_.replayed_write(flag, value, writer, sim_time);
    return answer;
  }

  std::vector<executor::AuditEntry> audit() const override {
    if (owner_.mode() == Mode::kReplay)
      throw TapeDiverged("a tree read the audit, which the tape does not hold");
    return real_.audit();
  }

 private:
  TapedServices& owner_;
  executor::GlobalBlackboard& real_;
};

class TapedServices::Machine final : public hal::Machine {
 public:
  Machine(TapedServices& owner, std::string model, hal::Machine* real)
      : owner_(owner), model_(std::move(model)), real_(real) {}

  const std::string& model_name() const override { return model_; }

  hal::CommandId send(const hal::Command& command) override {
    return owner_.call<hal::CommandId>(
        Kind::kSend, [&] { return model_ + '\0' + key_of(command); },
        [&] { return real().send(command); });
  }

  hal::CommandStatus status(hal::CommandId id) const override {
    return owner_.call<hal::CommandStatus>(
        Kind::kStatus, [&] { return id_key(id); }, [&] { return real().status(id); });
  }

  void cancel(hal::CommandId id) override {
    (void)owner_.call<std::monostate>(
        Kind::kCancel, [&] { return id_key(id); },
        [&] {
          real().cancel(id);
          return std::monostate{};
        });
  }

  hal::MachineState state() const override {
    // What a machine reports changes with every physics step, and no node of ours asks
    // for it; a tree that does is not replayed.
    if (owner_.mode() == Mode::kReplay)
      throw TapeDiverged("a tree read a machine's state, which the tape does not hold");
    return real().state();
  }

 private:
  hal::Machine& real() const {
    if (real_ == nullptr) throw std::logic_error(model_ + ": no real machine behind its proxy");
    return *real_;
  }
  std::string id_key(hal::CommandId id) const {
    std::string key = model_ + '\0';
    put(key, static_cast<std::uint64_t>(id));
    return key;
  }

  TapedServices& owner_;
  std::string model_;
  hal::Machine* real_;
};

class TapedServices::Gate final : public executor::HumanGate {
 public:
  Gate(TapedServices& owner, executor::HumanGate& real) : owner_(owner), real_(real) {}

  bool confirm(const std::string& button_info, const std::string& window_title) override {
    return owner_.call<bool>(
        Kind::kConfirm,
        [&] {
          std::string key;
          put(key, button_info);
          put(key, window_title);
          return key;
        },
        [&] { return real_.confirm(button_info, window_title); });
  }

 private:
  TapedServices& owner_;
  executor::HumanGate& real_;
};

TapedServices::TapedServices(Mode mode, const TreeTape& tape, executor::GlobalBlackboard& flags,
                             const std::map<std::string, hal::Machine*>& machines,
                             executor::HumanGate& gate, const site::Site* permissions)
    : mode_(mode),
      tape_(tape),
      permissions_(permissions),
      flags_(std::make_unique<Flags>(*this, flags)),
      gate_(std::make_unique<Gate>(*this, gate)) {
  for (const auto& [model, machine] : machines) {
    machines_.push_back(std::make_unique<Machine>(*this, model, machine));
    by_model_[model] = machines_.back().get();
  }
}

std::unique_ptr<TapedServices> TapedServices::recording(
    TreeTape& tape, executor::MemoryGlobalBlackboard& flags,
    const std::map<std::string, hal::Machine*>& machines, executor::HumanGate& gate) {
  auto out = std::make_unique<TapedServices>(Mode::kRecord, tape, flags, machines, gate);
  out->recording_ = &tape;
  out->memory_ = &flags;
  return out;
}

TapedServices::~TapedServices() = default;

executor::ExecutorServices TapedServices::services(const site::Site& site) const {
  executor::ExecutorServices s;
  s.flags = flags_.get();
  s.site = &site;
  s.gate = gate_.get();
  s.machines = by_model_;
  return s;
}

std::optional<executor::FlagRecord> TapedServices::replayed_flag(std::string_view flag) const {
  const auto it = flags_seen_.find(flag);
  if (it == flags_seen_.end()) return std::nullopt;
  return it->second;
}

void TapedServices::replayed_write(std::string_view flag, const executor::Value& value,
                                   std::string_view writer, double sim_time) {
  auto it = flags_seen_.find(flag);
  if (it == flags_seen_.end())
    it = flags_seen_.emplace(std::string(flag), executor::FlagRecord{}).first;
  executor::FlagRecord& r = it->second;
  r.value = value;
  r.version += 1;
  r.sim_time = sim_time;
  r.writer = std::string(writer);
}

void TapedServices::begin_step(double time) {
  using Changes = std::vector<std::pair<std::string, executor::FlagRecord>>;
  switch (mode_) {
    case Mode::kLive:
      return;
    case Mode::kRecord: {
      Changes changed;
      for (const auto& [flag, record] : memory_->records()) {
        auto seen = flags_seen_.find(flag);
        if (seen != flags_seen_.end() && seen->second.version == record.version) continue;
        changed.emplace_back(flag, record);
        flags_seen_[flag] = record;
      }
      recording_->steps.push_back(recording_->entries.size());
      recording_->entries.push_back({Kind::kStep, key_of(time), std::move(changed)});
      return;
    }
    case Mode::kCheck:
      try {
        (void)expect(Kind::kStep, key_of(time));
      } catch (const TapeDiverged& e) {
        throw std::logic_error(std::string("a run repeated on its own record went otherwise (") +
                               e.what() + "): it is not repeatable");
      }
      return;
    case Mode::kReplay:
      for (const auto& [flag, record] : std::get<Changes>(expect(Kind::kStep, key_of(time)).answer))
        flags_seen_[flag] = record;
      return;
  }
}

void TapedServices::end_step(const std::vector<executor::NodeStatus>& results) {
  std::string key;
  for (const executor::NodeStatus s : results) key += static_cast<char>(s);
  (void)call<std::monostate>(
      Kind::kResults, [&] { return key; }, [] { return std::monostate{}; });
}

}  // namespace tandem::rehearsal
