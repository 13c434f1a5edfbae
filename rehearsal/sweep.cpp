#include "rehearsal/sweep.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <random>
#include <set>

namespace tandem::rehearsal {
namespace {

// The outcome's words with numbers taken out ("nothing moved for 120 s" and "for 30 s"
// are one kind of failure).
std::string without_numbers(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (std::isdigit(c) || (c == '.' && i + 1 < text.size() && std::isdigit(text[i + 1]))) {
      if (out.empty() || out.back() != '#') out += '#';
      continue;
    }
    out += text[i];
  }
  return out;
}

}  // namespace

RehearsalOptions vary(const site::Site& site, RehearsalOptions o, std::uint64_t seed) {
  o.seed = seed;
  // A stream of its own, so that the twin's noise (from o.seed) does not shift when a
  // site gains a rule.
  std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ULL);
  const auto uniform = [&](double lo, double hi) {
    return lo + (hi - lo) * std::uniform_real_distribution<double>(0.0, 1.0)(rng);
  };
  for (const site::DefaultFlag& f : site.default_flags) {
    if (!f.rule) continue;
    const double period = 1.0 / f.rule->rate_hz;
    RuleTiming t;
    t.latency_s = uniform(f.rule->latency_bounds_s[0], f.rule->latency_bounds_s[1]);
    t.phase_s = std::min(uniform(0, period), std::nextafter(period, 0.0));
    o.sensing_timing[f.name] = t;
  }
  const double tick = 1.0 / o.tick_hz;
  for (const site::Machine& m : site.machines) {
    o.tick_phase_s[m.id] = std::min(uniform(0, tick), std::nextafter(tick, 0.0));
    o.speed_scale[m.id] = uniform(1 - kSpeedVariation, 1 + kSpeedVariation);
  }
  return o;
}

nlohmann::json variation_json(const RehearsalOptions& o) {
  nlohmann::json sensing = nlohmann::json::object(), machines = nlohmann::json::object();
  for (const auto& [flag, t] : o.sensing_timing)
    sensing[flag] = {{"latency_s", t.latency_s}, {"phase_s", t.phase_s}};
  for (const auto& [id, phase] : o.tick_phase_s) machines[id]["tick_phase_s"] = phase;
  for (const auto& [id, k] : o.speed_scale) machines[id]["speed_scale"] = k;
  return {{"seed", o.seed}, {"sensing", sensing}, {"machines", machines}};
}

std::string failure_kind(const RehearsalResult& r) {
  if (r.success) return "";
  std::set<std::string> parts;
  for (const twin::Event& e : r.events) {
    if (is_unsafe(e)) parts.insert(e.kind + " " + e.part_a + " " + e.part_b);
  }
  for (const Violation& v : r.violations) parts.insert("violation " + v.kind);
  std::string out = without_numbers(r.outcome);
  for (const std::string& p : parts) out += "; " + p;
  return out;
}

}  // namespace tandem::rehearsal
