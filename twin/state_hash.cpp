// World::state_hash: every field of WorldState, in a fixed order, through FNV-1a.

#include <cstring>
#include <sstream>

#include "twin/world.hpp"

namespace tandem::twin {
namespace {

class Fnv {
 public:
  void bytes(const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) {
      h_ ^= b[i];
      h_ *= 0x100000001b3ULL;
    }
  }
  void f(double v) { bytes(&v, sizeof v); }
  void u(std::uint64_t v) { bytes(&v, sizeof v); }
  void s(const std::string& v) {
    u(v.size());
    bytes(v.data(), v.size());
  }
  void axis(const AxisState& a) {
    f(a.position);
    f(a.velocity);
  }
  void tracks(const TrackState& t) {
    for (double v : {t.x, t.y, t.yaw, t.speed, t.yaw_rate, t.z, t.pitch, t.roll}) f(v);
  }
  void field(const terrain::Heightfield& g) {
    u(static_cast<std::uint64_t>(g.nx()));
    u(static_cast<std::uint64_t>(g.ny()));
    bytes(g.data(),
          sizeof(double) * static_cast<std::size_t>(g.nx()) * static_cast<std::size_t>(g.ny()));
  }
  void goal(const TrackGoal& g) {
    u(g.next);
    u(g.final_turn);
    for (const hal::Pose3& p : g.waypoints) {
      for (double v : {p.x, p.y, p.z, p.qx, p.qy, p.qz, p.qw}) f(v);
    }
  }
  void command(const std::optional<hal::CommandId>& c) { u(c ? *c : 0); }
  [[nodiscard]] std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ULL;
};

void hash_motion(Fnv& h, const ExcavatorMotion& m) {
  h.u(m.index());
  if (const auto* j = std::get_if<JointMotion>(&m)) {
    h.u(j->index);
    h.u(j->releases);
    for (const hal::JointTargets& t : j->stages) {
      for (double v : {t.swing, t.boom, t.arm, t.bucket}) h.f(v);
    }
  } else if (const auto* d = std::get_if<DigMotion>(&m)) {
    h.u(d->index);
    h.f(d->s);
    for (const TipSegment& g : d->segments) {
      for (double v : {g.from.phi, g.from.r, g.from.z, g.to.phi, g.to.r, g.to.z, g.theta_from,
                       g.theta_to, g.speed}) {
        h.f(v);
      }
    }
  } else if (const auto* g = std::get_if<TrackGoal>(&m)) {
    h.goal(*g);
  }
}

void hash_motion(Fnv& h, const CarrierMotion& m) {
  h.u(m.index());
  if (const auto* g = std::get_if<TrackGoal>(&m)) h.goal(*g);
  if (const auto* s = std::get_if<SwingMotion>(&m)) h.f(s->target);
  if (const auto* v = std::get_if<VesselMotion>(&m)) h.f(v->target);
}

}  // namespace

std::uint64_t World::state_hash() const {
  Fnv h;
  h.f(state_.time);
  h.u(state_.steps);
  h.field(state_.ground);
  for (const ExcavatorState& e : state_.excavators) {
    h.tracks(e.tracks);
    for (const AxisState* a : {&e.swing, &e.boom, &e.arm, &e.bucket}) h.axis(*a);
    h.f(e.soil.volume());
    h.command(e.command);
    hash_motion(h, e.motion);
    h.u(e.off_site);
  }
  for (const CarrierState& c : state_.carriers) {
    h.tracks(c.tracks);
    h.axis(c.swing);
    h.axis(c.vessel);
    h.field(c.bed.surface());
    h.command(c.command);
    hash_motion(h, c.motion);
    h.u(c.off_site);
  }
  for (const auto& [id, st] : state_.commands) {
    h.u(id);
    h.u(static_cast<std::uint64_t>(st.state));
    h.s(st.reason);
  }
  h.u(state_.next_command);
  std::ostringstream rng;
  rng << state_.rng;
  h.s(rng.str());
  for (const Event& e : state_.events) {
    h.f(e.time);
    for (const std::string* s : {&e.kind, &e.part_a, &e.part_b, &e.detail}) h.s(*s);
    h.f(e.m3);
    h.f(e.until);
  }
  for (const auto& [a, b] : state_.contacts) {
    h.s(a);
    h.s(b);
  }
  return h.value();
}

}  // namespace tandem::twin
