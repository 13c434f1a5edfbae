#include "twin/excavator_motion.hpp"

#include "twin/ground_contact.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace tandem::twin {
namespace {

// The dig motion's own parameters are the machine's (ExcavatorSpec::dig); these are
// the controller's.
constexpr double kTrackingLag = 0.08;  // rad: the path waits for joints lagging more
constexpr int kSamples = 12;           // IK checks per tip segment
constexpr double kSwingInPlace = 0.1;  // rad: smaller swings move all joints at once

Vec3 site_point(const Base& b, const Cylindrical& c) {
  return {b.x + c.r * std::cos(c.phi), b.y + c.r * std::sin(c.phi), b.z + c.z};
}

Cylindrical cylindrical(const Base& b, const Vec3& p) {
  return {std::atan2(p.y - b.y, p.x - b.x), std::hypot(p.x - b.x, p.y - b.y), p.z - b.z};
}

Cylindrical lerp(const Cylindrical& a, const Cylindrical& b, double s) {
  return {a.phi + (b.phi - a.phi) * s, a.r + (b.r - a.r) * s, a.z + (b.z - a.z) * s};
}

double segment_length(const TipSegment& g) {
  const double arc = 0.5 * (g.from.r + g.to.r) * std::abs(g.to.phi - g.from.phi);
  return std::hypot(std::hypot(g.to.r - g.from.r, g.to.z - g.from.z), arc);
}

// Joint targets along a segment; the swing taken nearest to where it is now.
IkSolution ik_at(const ExcavatorSpec& spec, const Base& base, const TipSegment& g, double s,
                 double current_swing) {
  const Cylindrical c = lerp(g.from, g.to, s);
  IkSolution ik =
      solve_tip(spec, base, site_point(base, c), g.theta_from + (g.theta_to - g.theta_from) * s);
  if (ik.joints) ik.joints->swing = nearest_equivalent(ik.joints->swing, current_swing);
  return ik;
}

double highest_ground(const SoilContext& soil, const Base& base, const Cylindrical& a,
                      const Cylindrical& b) {
  double h = -1e9;
  for (int k = 0; k <= 20; ++k) {
    const Vec3 p = site_point(base, lerp(a, b, k / 20.0));
    h = std::max(h, soil.ground_height(p.x, p.y));
  }
  return h;
}

Planned plan_dig(const ExcavatorSpec& spec, const ExcavatorState& st, const hal::Excavate& e,
                 const SoilContext& soil) {
  const Base base = base_of(st);
  const hal::JointTargets q = joints_of(st);
  const Cylindrical tip_now = cylindrical(base, to_site(base, q.swing, bucket_tip(spec, q)));
  Cylindrical start = cylindrical(base, {e.x, e.y, e.z});
  start.phi = nearest_equivalent(start.phi, tip_now.phi);
  if (start.r < spec.dig.min_radius_m) {
    char buf[120];
    std::snprintf(buf, sizeof buf,
                  "dig start (%.2f, %.2f) is %.2f m from the swing axis, closer than %.1f m", e.x,
                  e.y, start.r, spec.dig.min_radius_m);
    return std::string(buf);
  }
  if (IkSolution at = solve_tip(spec, base, {e.x, e.y, e.z}, e.theta_w); !at.joints) {
    return "dig start: " + at.why;
  }
  Cylindrical end = start;
  end.r =
      std::max(spec.dig.min_radius_m, start.r - (e.stroke_m > 0 ? e.stroke_m : spec.dig_stroke_m));
  // Clear everything between the bucket now and above the start, then go down.
  Cylindrical over = start;
  over.z = std::max({tip_now.z, highest_ground(soil, base, tip_now, start) + spec.dig.clearance_m,
                     start.z + spec.dig.clearance_m});
  Cylindrical raised = tip_now;
  raised.z = over.z;
  Cylindrical lifted = end;
  lifted.z = std::max(end.z, highest_ground(soil, base, end, end)) + spec.dig.lift_height_m;
  const double theta_now = bucket_angle(q);
  // Curl as far toward the target angle as the bucket joint allows at that point.
  auto feasible_curl = [&](const Cylindrical& at, double wanted, double floor) {
    for (double theta = wanted; theta > floor; theta -= 0.05) {
      if (solve_tip(spec, base, site_point(base, at), theta).joints) return theta;
    }
    return floor;
  };
  const double drag_end =
      e.theta_end_w ? *e.theta_end_w : feasible_curl(end, spec.dig.drag_end_angle, e.theta_w);
  const double carried = feasible_curl(lifted, spec.dig.lifted_angle, drag_end);
  DigMotion m;
  if (raised.z > tip_now.z + 1e-3) {
    // Raise holding the bucket's angle; where the joint cannot (an open bucket high
    // over a truck), turn it to the dig angle on the way up instead.
    TipSegment raise{tip_now, raised, theta_now, theta_now, spec.dig.move_speed, false};
    for (int k = 0; k <= kSamples; ++k) {
      if (!ik_at(spec, base, raise, k / double(kSamples), q.swing).joints) {
        raise.theta_to = e.theta_w;
        break;
      }
    }
    m.segments.push_back(raise);
  }
  m.segments.push_back({raised, over, m.segments.empty() ? theta_now : m.segments.back().theta_to,
                        e.theta_w, spec.dig.move_speed, false});
  m.segments.push_back({over, start, e.theta_w, e.theta_w, spec.dig.dig_speed, false});
  m.segments.push_back({start, end, e.theta_w, drag_end, spec.dig.dig_speed, true});
  m.segments.push_back({end, lifted, drag_end, drag_end, spec.dig.move_speed, false});
  m.segments.push_back({lifted, lifted, drag_end, carried, spec.dig.move_speed, false});
  static const char* kNames[] = {"raise", "reach", "penetrate", "drag", "lift", "curl"};
  const std::size_t first_name = m.segments.size() == 6 ? 0 : 1;
  for (std::size_t i = 0; i < m.segments.size(); ++i) {
    for (int k = 0; k <= kSamples; ++k) {
      IkSolution ik = ik_at(spec, base, m.segments[i], k / double(kSamples), q.swing);
      if (!ik.joints) return std::string(kNames[i + first_name]) + " stroke: " + ik.why;
    }
  }
  return ExcavatorMotion{std::move(m)};
}

// Soil above the cut line of a drag from `e`'s start toward the machine, m³.
double soil_on_stroke(const ExcavatorSpec& spec, const Base& base, const hal::Excavate& e,
                      const SoilContext& soil) {
  const Cylindrical start = cylindrical(base, {e.x, e.y, e.z});
  const double stroke = e.stroke_m > 0 ? e.stroke_m : spec.dig_stroke_m;
  const double length = std::min(stroke, start.r - spec.dig.min_radius_m);
  if (!(length > 0)) return 0;
  constexpr int kSteps = 16;
  double sum = 0;
  for (int k = 0; k < kSteps; ++k) {
    Cylindrical c = start;
    c.r -= length * (k + 0.5) / kSteps;
    const Vec3 p = site_point(base, c);
    sum += std::max(0.0, soil.ground_height(p.x, p.y) - e.z);
  }
  return sum * length / kSteps * spec.bucket_width_m;
}

// Dig starts within e.search_m of the record's start, one bucket width apart across the
// stroke, half a stroke along it and, where the layer at the record's depth is dug out,
// deeper in 0.3 m steps (down to half the search distance, and not below grade unless
// the record itself is): those that fill the bucket first, nearest first, then the
// others, the most soil first.
std::vector<hal::Excavate> dig_candidates(const ExcavatorSpec& spec, const ExcavatorState& st,
                                          const hal::Excavate& e, const SoilContext& soil) {
  const Base base = base_of(st);
  const Cylindrical nominal = cylindrical(base, {e.x, e.y, e.z});
  const double across = std::max(spec.bucket_width_m, 0.2);
  const double along = std::max(0.5 * (e.stroke_m > 0 ? e.stroke_m : spec.dig_stroke_m), 0.2);
  struct Scored {
    long fill;  // soil on the stroke, capped at a full bucket, in hundredths of a bucket
    double offset;
    hal::Excavate at;
  };
  const double capacity = std::max(spec.bucket_capacity_m3, 1e-3);
  std::vector<Scored> out;
  constexpr double kDepthStep = 0.3, kGrade = -0.05;
  const int n_across = static_cast<int>(e.search_m / across);
  const int n_along = static_cast<int>(e.search_m / along);
  const int n_down = static_cast<int>(0.5 * e.search_m / kDepthStep);
  const double floor = std::min(e.z, kGrade);
  for (int d = 0; d <= n_down && e.z - d * kDepthStep >= floor - 1e-9; ++d) {
    for (int i = -n_along; i <= n_along; ++i) {
      for (int j = -n_across; j <= n_across; ++j) {
        const double dr = i * along, lateral = j * across, dz = d * kDepthStep;
        if (std::hypot(dr, lateral) > e.search_m + 1e-9) continue;
        Cylindrical c = nominal;
        c.r += dr;
        if (c.r <= spec.dig.min_radius_m) continue;
        c.phi += lateral / c.r;
        const Vec3 p = site_point(base, c);
        hal::Excavate at = e;
        at.x = p.x;
        at.y = p.y;
        at.z = e.z - dz;
        at.search_m = 0;
        const double v = std::min(soil_on_stroke(spec, base, at, soil), capacity);
        out.push_back(
            {std::lround(100 * v / capacity), std::hypot(std::hypot(dr, lateral), dz), at});
      }
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const Scored& a, const Scored& b) {
    return a.fill != b.fill ? a.fill > b.fill : a.offset < b.offset;
  });
  std::vector<hal::Excavate> starts;
  for (const Scored& s : out) starts.push_back(s.at);
  return starts;
}

// Raise before swinging, lower after: the bucket crosses what stands around the
// machine (a truck's cab and bed) at the higher of its two heights.
JointMotion pose_change(const ExcavatorSpec& spec, const hal::JointTargets& from,
                        const hal::JointTargets& to) {
  if (std::abs(to.swing - from.swing) < kSwingInPlace) return {{to}, 0};
  hal::JointTargets mid = to;
  if (bucket_tip(spec, to).z >= bucket_tip(spec, from).z) {
    mid.swing = from.swing;  // arm first, then swing
  } else {
    mid = from;  // swing first, then arm
    mid.swing = to.swing;
  }
  return {{mid, to}, 0};
}

// Moves the joints toward `target`; true when all rest there.
bool drive_joints(const ExcavatorSpec& spec, ExcavatorState& st, const hal::JointTargets& target,
                  double dt) {
  bool done = step_axis(st.swing, spec.swing, target.swing, dt);
  done = step_axis(st.boom, spec.boom_joint, target.boom, dt) && done;
  done = step_axis(st.arm, spec.arm_joint, target.arm, dt) && done;
  done = step_axis(st.bucket, spec.bucket_joint, target.bucket, dt) && done;
  return done;
}

double lag(const ExcavatorState& st, const hal::JointTargets& t) {
  return std::max({std::abs(st.swing.position - t.swing), std::abs(st.boom.position - t.boom),
                   std::abs(st.arm.position - t.arm), std::abs(st.bucket.position - t.bucket)});
}

bool step_dig(const ExcavatorSpec& spec, ExcavatorState& st, DigMotion& m, double dt,
              std::string& failure) {
  const Base base = base_of(st);
  const TipSegment& g = m.segments[m.index];
  const bool last = m.index + 1 == m.segments.size();
  const bool full = st.soil.volume() >= spec.dig.full_share * st.soil.capacity();
  if (g.ends_when_full && full && m.s < 1) {
    // Curl out where the bucket filled: the lift starts from here and curls on to the
    // drag's end angle, so that the full bucket is not tipped by the joints' lag.
    const double theta = g.theta_from + (g.theta_to - g.theta_from) * m.s;
    TipSegment& lift = m.segments[m.index + 1];
    lift.from = lerp(g.from, g.to, m.s);
    lift.theta_from = theta;
    lift.theta_to = std::max(theta, g.theta_to);
    m.segments[m.index + 2].theta_from = lift.theta_to;
    ++m.index;
    m.s = 0;
    return false;
  }
  IkSolution ik = ik_at(spec, base, g, m.s, st.swing.position);
  if (!ik.joints) {
    failure = ik.why;
    return false;
  }
  const bool rested = drive_joints(spec, st, *ik.joints, dt);
  if (m.s >= 1) {
    if (!rested) return false;
    if (last) return true;
    ++m.index;
    m.s = 0;
    return false;
  }
  if (lag(st, *ik.joints) < kTrackingLag) {
    const double length = std::max(segment_length(g), 1e-6);
    m.s = std::min(1.0, m.s + g.speed * dt / length);
  }
  return false;
}

// Soil follows the bucket: its edge cuts what it passes under, up to what the bucket
// can still hold at its angle (it takes the top of the soil it meets, as an operator
// keeps the cut to a bucketful), and once it is out of the soil, what its angle no
// longer holds falls from its mouth: meant in a release, a spill in any other motion.
void move_soil(const std::string& id, const ExcavatorSpec& spec, ExcavatorState& st,
               SoilContext& soil, const Vec3& tip_before) {
  const Base base = base_of(st);
  const hal::JointTargets q = joints_of(st);
  const Vec3 tip = to_site(base, q.swing, bucket_tip(spec, q));
  const Vec3 pin = to_site(base, q.swing, arm_pin(spec, q));
  const Vec3 mouth{0.5 * (pin.x + tip.x), 0.5 * (pin.y + tip.y), 0.5 * (pin.z + tip.z)};
  const double theta = bucket_angle(q);
  const double holds = st.soil.capacity() * bucket_retention(spec, theta);
  const double room = holds - st.soil.volume();
  if (room > 0 && (tip.z < soil.soil_height(tip.x, tip.y) ||
                   tip_before.z < soil.soil_height(tip_before.x, tip_before.y))) {
    const double cut = soil.cut(tip_before, tip, spec.bucket_width_m / 2, room);
    // What rounding leaves over the capacity goes back where it was cut.
    if (const double over = cut - st.soil.fill(cut); over > 0) soil.drop(tip, over);
  }
  if (st.soil.volume() <= holds) return;
  const auto* joints = std::get_if<JointMotion>(&st.motion);
  if (joints != nullptr && joints->releases) {
    soil.drop(mouth, st.soil.take_above(holds));
    return;
  }
  // While its edge or mouth is in the soil, the soil around the bucket holds what it took.
  if (tip.z < soil.soil_height(tip.x, tip.y) || mouth.z < soil.soil_height(mouth.x, mouth.y))
    return;
  const double falls = st.soil.take_above(holds);
  constexpr double kRounding = 1e-9;  // m³: what a cut's rounding leaves over `room`
  if (falls < kRounding) {
    soil.drop(mouth, falls);
    return;
  }
  char why[120];
  std::snprintf(why, sizeof why,
                "the bucket opened to %.2f rad, where it holds %.0f%% of its %.2f m3 heap", theta,
                100 * holds / st.soil.capacity(), st.soil.capacity());
  soil.spill(id + "/bucket", mouth, falls, why);
}

}  // namespace

double bucket_retention(const ExcavatorSpec& spec, double theta) {
  return std::clamp((theta - spec.dig.open_angle) / (spec.dig.hold_angle - spec.dig.open_angle),
                    0.0, 1.0);
}

hal::JointTargets joints_of(const ExcavatorState& s) {
  return {s.swing.position, s.boom.position, s.arm.position, s.bucket.position};
}

Base base_of(const ExcavatorState& s) {
  return {s.tracks.x, s.tracks.y, s.tracks.z, s.tracks.yaw, s.tracks.pitch, s.tracks.roll};
}

Planned plan_excavator(const ExcavatorSpec& spec, const ExcavatorState& st,
                       const hal::CommandBody& body, const SoilContext& soil) {
  if (const auto* c = std::get_if<hal::ChangePose>(&body)) {
    hal::JointTargets t = c->targets;
    if (auto why = limit_violation(spec, t)) return *why;
    t.swing = nearest_equivalent(t.swing, st.swing.position);
    return ExcavatorMotion{pose_change(spec, joints_of(st), t)};
  }
  if (const auto* r = std::get_if<hal::ReleaseBucket>(&body)) {
    hal::JointTargets t = joints_of(st);
    t.bucket = r->bucket_angle;
    if (auto why = limit_violation(spec, t)) return *why;
    return ExcavatorMotion{JointMotion{{t}, 0, true}};
  }
  if (const auto* e = std::get_if<hal::Excavate>(&body)) {
    if (e->search_m > 0) {
      for (const hal::Excavate& at : dig_candidates(spec, st, *e, soil)) {
        Planned p = plan_dig(spec, st, at, soil);
        if (std::holds_alternative<ExcavatorMotion>(p)) return p;
      }
    }
    return plan_dig(spec, st, *e, soil);
  }
  if (const auto* w = std::get_if<hal::FollowWaypoints>(&body)) {
    if (w->waypoints.empty()) return std::string("no waypoints");
    for (std::size_t i = 0; i < w->waypoints.size(); ++i) {
      const std::string why = soil.off_site(w->waypoints[i].x, w->waypoints[i].y);
      if (!why.empty()) return "waypoint " + std::to_string(i) + " " + why;
    }
    return ExcavatorMotion{TrackGoal{w->waypoints, 0, false}};
  }
  if (std::holds_alternative<hal::Stop>(body)) return ExcavatorMotion{BrakeMotion{}};
  return std::string("an excavator cannot ") + std::string(hal::command_name(body));
}

bool step_excavator(const std::string& id, const ExcavatorSpec& spec, ExcavatorState& st,
                    SoilContext& soil, double dt, double slip, std::mt19937_64& rng,
                    std::string& failure) {
  const hal::JointTargets before = joints_of(st);
  const Vec3 tip_before = to_site(base_of(st), before.swing, bucket_tip(spec, before));
  bool done = false;
  if (auto* j = std::get_if<JointMotion>(&st.motion)) {
    if (drive_joints(spec, st, j->stages[j->index], dt)) done = ++j->index == j->stages.size();
  } else if (auto* d = std::get_if<DigMotion>(&st.motion)) {
    done = step_dig(spec, st, *d, dt, failure);
  } else if (auto* g = std::get_if<TrackGoal>(&st.motion)) {
    done = drive_on_ground(st.tracks, *g, spec.tracks, soil, dt, slip, rng, failure);
  } else if (std::holds_alternative<BrakeMotion>(st.motion)) {
    done = brake_on_ground(st.tracks, spec.tracks, soil, dt);
    // Joints stop where they are, under their acceleration limits.
    for (auto [axis, limits] : {std::pair{&st.swing, &spec.swing},
                                {&st.boom, &spec.boom_joint},
                                {&st.arm, &spec.arm_joint},
                                {&st.bucket, &spec.bucket_joint}}) {
      const double a = limits->max_acceleration * dt;
      axis->velocity =
          std::abs(axis->velocity) <= a ? 0 : axis->velocity - std::copysign(a, axis->velocity);
      axis->position += axis->velocity * dt;
      done = done && axis->velocity == 0;
    }
  } else {
    done = brake_on_ground(st.tracks, spec.tracks, soil, dt);
  }
  move_soil(id, spec, st, soil, tip_before);
  return done && failure.empty();
}

}  // namespace tandem::twin
