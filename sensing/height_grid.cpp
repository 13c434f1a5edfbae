#include "sensing/height_grid.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <utility>

#include "sensing/plane_fit.hpp"

namespace tandem::sensing {

HeightGrid::HeightGrid(int nx, int ny) : nx_(nx), ny_(ny), start_(cells(), 0), end_(cells(), 0) {}

void HeightGrid::add(int i, int j, double fx, double fy, double z) {
  if (i < 0 || j < 0 || i >= nx_ || j >= ny_) return;
  added_.push_back({static_cast<std::uint32_t>(index(i, j)),
                    {static_cast<float>(fx), static_cast<float>(fy), static_cast<float>(z)}});
}

void HeightGrid::pack() const {
  // Counting sort: each cell's kept returns, then those added since, in their order.
  std::vector<std::uint32_t> count(cells() + 1, 0);
  for (std::size_t k = 0; k < cells(); ++k) count[k + 1] = end_[k] - start_[k];
  for (const auto& [k, r] : added_) ++count[k + 1];
  for (std::size_t k = 0; k < cells(); ++k) count[k + 1] += count[k];
  std::vector<Return> flat(count[cells()]);
  std::vector<std::uint32_t> at(count.begin(), count.end() - 1);
  for (std::size_t k = 0; k < cells(); ++k) {
    for (std::uint32_t n = start_[k]; n < end_[k]; ++n) flat[at[k]++] = flat_[n];
  }
  for (const auto& [k, r] : added_) flat[at[k]++] = r;
  flat_ = std::move(flat);
  start_.assign(count.begin(), count.end() - 1);
  end_ = std::move(at);
  added_.clear();
}

double HeightGrid::median(std::size_t k) const {
  std::vector<float> v;
  const std::span<const Return> here = cell(k);
  v.reserve(here.size());
  for (const Return& r : here) v.push_back(r.z);
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  if (v.size() % 2 == 1) return *mid;
  return 0.5 * (double(*std::max_element(v.begin(), mid)) + double(*mid));
}

std::vector<double> HeightGrid::medians(std::vector<char>& known,
                                        const std::vector<char>& inside) const {
  std::vector<double> h(cells(), 0.0);
  known.assign(cells(), 0);
  for (std::size_t k = 0; k < cells(); ++k) {
    if (!counts(inside, k) || cell(k).empty()) continue;
    h[k] = median(k);
    known[k] = 1;
  }
  return h;
}

void HeightGrid::fill_onion(std::vector<double>& h, std::vector<char> known,
                            const std::vector<char>& inside) const {
  constexpr std::array<std::pair<int, int>, 4> kSides{{{1, 0}, {-1, 0}, {0, 1}, {0, -1}}};
  for (bool changed = true; changed;) {
    changed = false;
    std::vector<char> next = known;
    for (int j = 0; j < ny_; ++j) {
      for (int i = 0; i < nx_; ++i) {
        if (known[index(i, j)] || !counts(inside, index(i, j))) continue;
        double s = 0;
        int n = 0;
        for (const auto& [di, dj] : kSides) {
          const int a = i + di, b = j + dj;
          if (a < 0 || b < 0 || a >= nx_ || b >= ny_ || !known[index(a, b)]) continue;
          s += h[index(a, b)];
          ++n;
        }
        if (n == 0) continue;
        h[index(i, j)] = s / n;
        next[index(i, j)] = 1;
        changed = true;
      }
    }
    known.swap(next);
  }
}

std::vector<double> HeightGrid::surface(const std::vector<char>& inside) const {
  std::vector<char> known;
  std::vector<double> h = medians(known, inside);
  fill_onion(h, known, inside);
  return h;
}

struct HeightGrid::FitScratch {
  std::vector<PlaneSample> near, far, all, flank;
  // Sums of the returns' heights and counts over cells [0, i) x [0, j), at
  // j * (nx + 1) + i: any block's in four lookups.
  std::vector<double> height_sums, counts;
};

namespace {

constexpr std::size_t kFewest = 6;  // returns to fit a plane to
constexpr double kSpread = 0.2;     // cells across a line of returns that fix a tilt, at least
constexpr double kWidest = 3.5;     // cells: the farthest a cell's plane reaches

// The samples of `near` (squared distances in `w`) within `radius`, weighted by
// (1 - d^2 / r^2)^2.
void weigh(const std::vector<PlaneSample>& near, double radius, std::vector<PlaneSample>& out) {
  out.clear();
  for (const PlaneSample& p : near) {
    if (p.w >= radius * radius) continue;
    const double q = 1 - p.w / (radius * radius);
    out.push_back({p.x, p.y, p.z, q * q});
  }
}

}  // namespace

void HeightGrid::returns_around(int i, int j, double radius, std::vector<PlaneSample>& out) const {
  out.clear();
  const double cx = i + 0.5, cy = j + 0.5, r2 = radius * radius;
  const int reach = static_cast<int>(std::ceil(radius));
  // The returns of the cell `k` cells off the centre lie from |k| - 0.5 to |k| + 0.5 of
  // it (0 to 0.5 for k = 0): a cell all of whose returns are out of reach is passed
  // over, and one all of whose are within reach is taken whole (rounding is monotonic,
  // so no return's distance computed exceeds its far corner's).
  const auto nearest = [](int k) { return k == 0 ? 0.0 : std::abs(k) - 0.5; };
  const auto farthest = [](int k) { return std::abs(k) + 0.5; };
  if (!added_.empty()) pack();
  const Return* flat = flat_.data();
  for (int b = std::max(0, j - reach); b <= std::min(ny_ - 1, j + reach); ++b) {
    const double dy = nearest(b - j), fy = farthest(b - j);
    if (dy * dy >= r2) continue;
    // The columns whose nearest point may be in reach (one more each way than the
    // circle needs: each is still tested), and none when the row holds no returns there.
    const int across = static_cast<int>(std::sqrt(r2 - dy * dy)) + 2;
    const int a0 = std::max(0, std::max(i - reach, i - across)),
              a1 = std::min(nx_ - 1, std::min(i + reach, i + across));
    const std::size_t row = index(0, b);
    if (a0 > a1 ||
        start_[row + static_cast<std::size_t>(a0)] == end_[row + static_cast<std::size_t>(a1)])
      continue;
    for (int a = a0; a <= a1; ++a) {
      const double dx = nearest(a - i), fx = farthest(a - i);
      if (dx * dx + dy * dy >= r2) continue;
      const bool whole = fx * fx + fy * fy < r2;
      const std::size_t k = row + static_cast<std::size_t>(a);
      for (const Return* r = flat + start_[k]; r != flat + end_[k]; ++r) {
        const double x = a + r->fx - cx, y = b + r->fy - cy;
        const double d2 = x * x + y * y;
        if (whole || d2 < r2) out.push_back({x, y, r->z, d2});
      }
    }
  }
}

bool HeightGrid::floor_around(int i, int j, double floor, double noise,
                              const FitScratch& scratch) const {
  constexpr int kAround = 3;
  const int i0 = std::max(0, i - kAround), i1 = std::min(nx_, i + kAround + 1),
            j0 = std::max(0, j - kAround), j1 = std::min(ny_, j + kAround + 1);
  const auto block = [&](const std::vector<double>& t) {
    const auto at = [&](int a, int b) {
      return t[static_cast<std::size_t>(b) * static_cast<std::size_t>(nx_ + 1) +
               static_cast<std::size_t>(a)];
    };
    return at(i1, j1) - at(i0, j1) - at(i1, j0) + at(i0, j0);
  };
  const double n = block(scratch.counts);
  return n >= kFewest &&
         std::abs(block(scratch.height_sums) / n - floor) <= 3 * noise / std::sqrt(n);
}

struct HeightGrid::FitLimits {
  double floor, noise;
  double band;    // a return this close to the floor may be floor
  double stray;   // a return this far off a plane is not on it
  double spread;  // cells across a line of returns that fix a tilt
};

namespace {

// The flank's own plane at the centre, where `samples` hold returns on the floor and at
// least `fewest` above it; those above are left in `flank`.
std::optional<double> toe_level(const std::vector<PlaneSample>& samples, double floor, double band,
                                std::size_t fewest, double spread, double stray,
                                std::vector<PlaneSample>& flank) {
  flank.clear();
  bool on_floor = false;
  for (const PlaneSample& p : samples) {
    if (p.z - floor <= band) {
      on_floor = true;
    } else {
      flank.push_back(p);
    }
  }
  if (!on_floor || flank.size() < fewest) return std::nullopt;
  const std::optional<Plane> face = fit_plane_robustly(flank, spread, stray);
  if (!face) return std::nullopt;
  return face->at;
}

}  // namespace

bool HeightGrid::fitted_height(int i, int j, const FitLimits& limits, FitScratch& scratch,
                               double& h) const {
  constexpr double kRadii[] = {1.5, 2.0, 2.5, 3.0, kWidest};
  const double floor = limits.floor;
  if (floor_around(i, j, floor, limits.noise, scratch)) {
    h = floor;
    return true;
  }
  std::vector<PlaneSample>&near = scratch.near, &all = scratch.all;
  returns_around(i, j, kWidest, near);
  for (const double radius : kRadii) {
    weigh(near, radius, all);
    if (all.size() < kFewest) continue;
    const std::optional<Plane> around = fit_plane_robustly(all, limits.spread, limits.stray);
    if (!around) continue;
    // The plane's standard error at the centre: about that of its returns' mean.
    double sw = 0, sw2 = 0, top = -1e18;
    for (const PlaneSample& p : all) sw += p.w, sw2 += p.w * p.w, top = std::max(top, p.z);
    const double se = limits.noise / std::sqrt(sw * sw / sw2);
    double z = std::min(around->at, top);
    if (std::abs(z - floor) <= 3 * se) {
      z = floor;
    } else if (const std::optional<double> toe = toe_level(
                   all, floor, limits.band, 3, limits.spread, limits.stray, scratch.flank)) {
      z = std::min(z, *toe);
    }
    h = std::max(z, floor - 3 * se);
    return true;
  }
  return height_across_gap(i, j, limits, scratch, h);
}

bool HeightGrid::height_across_gap(int i, int j, const FitLimits& limits, FitScratch& scratch,
                                   double& h) const {
  // A strip along a wall hidden behind a heap, seen past only by one ring: the tilt
  // from the returns within 8 cells, the level from those within reach. Filling from
  // the nearest cells instead carries the ring's height unchanged across the strip,
  // which on a heap sloping down to the wall reads it high.
  const std::vector<PlaneSample>& near = scratch.near;
  if (near.empty()) return false;
  const double floor = limits.floor;
  if (std::all_of(near.begin(), near.end(),
                  [&](const PlaneSample& p) { return p.z - floor <= limits.band; })) {
    h = floor;  // a plane from farther off would bring a heap's flank into it
    return true;
  }
  constexpr double kFarthest = 8;
  std::vector<PlaneSample>& all = scratch.all;
  returns_around(i, j, kFarthest, scratch.far);
  weigh(scratch.far, kFarthest, all);
  if (all.size() < kFewest) return false;
  const std::optional<Plane> wide = fit_plane_robustly(all, limits.spread, limits.stray);
  if (!wide) return false;
  weigh(near, kWidest, scratch.flank);
  double sw = 0, offset = 0, top = -1e18;
  for (const PlaneSample& p : scratch.flank) {
    sw += p.w;
    offset += p.w * (p.z - (wide->at + wide->dx * p.x + wide->dy * p.y));
    top = std::max(top, p.z);
  }
  if (sw <= 0) return false;
  double z = std::min(top, wide->at + offset / sw);
  // Across a toe the wide plane spans the crease too.
  if (const std::optional<double> toe =
          toe_level(all, floor, limits.band, kFewest, limits.spread, limits.stray, scratch.flank))
    z = std::min(z, *toe);
  h = std::max(floor, z);
  return true;
}

std::vector<double> HeightGrid::surface_over_floor(double floor, double noise,
                                                   double cell_m) const {
  // Off a plane by more than three sigma is a stray, but no closer than 5 cm: a plane
  // across a heap's crest or toe misses its returns by that much.
  const FitLimits limits{floor, noise, 3 * noise, std::max(3 * noise, 0.05),
                         std::max(kSpread, 1.5 * noise / cell_m)};
  std::vector<double> h(cells(), 0.0);
  std::vector<char> done(cells(), 0);
  FitScratch scratch;
  const std::size_t stride = static_cast<std::size_t>(nx_ + 1);
  scratch.height_sums.assign(stride * static_cast<std::size_t>(ny_ + 1), 0.0);
  scratch.counts.assign(stride * static_cast<std::size_t>(ny_ + 1), 0.0);
  for (int j = 0; j < ny_; ++j) {
    for (int i = 0; i < nx_; ++i) {
      double z = 0;
      const std::span<const Return> here = cell(index(i, j));
      for (const Return& r : here) z += r.z;
      const std::size_t at =
          static_cast<std::size_t>(j + 1) * stride + static_cast<std::size_t>(i + 1);
      scratch.height_sums[at] = z + scratch.height_sums[at - 1] + scratch.height_sums[at - stride] -
                                scratch.height_sums[at - stride - 1];
      scratch.counts[at] = static_cast<double>(here.size()) + scratch.counts[at - 1] +
                           scratch.counts[at - stride] - scratch.counts[at - stride - 1];
    }
  }
  for (int j = 0; j < ny_; ++j) {
    for (int i = 0; i < nx_; ++i)
      done[index(i, j)] = fitted_height(i, j, limits, scratch, h[index(i, j)]);
  }
  fill_onion(h, done, {});
  return h;
}

double HeightGrid::scatter_about_planes() const {
  constexpr int kStep = 2;
  constexpr double kRadius = 1.5;
  std::vector<PlaneSample> near;
  std::vector<double> off;
  for (int j = kStep / 2; j < ny_; j += kStep) {
    for (int i = kStep / 2; i < nx_; i += kStep) {
      returns_around(i, j, kRadius, near);
      if (near.size() < 2 * kFewest) continue;
      for (PlaneSample& p : near) p.w = 1;
      const std::optional<Plane> plane = fit_plane(near, kSpread);
      if (!plane) continue;
      const double dof = std::sqrt(double(near.size()) / double(near.size() - 3));
      for (const PlaneSample& p : near)
        off.push_back(dof * std::abs(p.z - (plane->at + plane->dx * p.x + plane->dy * p.y)));
    }
  }
  if (off.size() < 50) return -1;
  const auto mid = off.begin() + static_cast<std::ptrdiff_t>(off.size() / 2);
  std::nth_element(off.begin(), mid, off.end());
  return *mid / 0.6745;
}

void HeightGrid::drop_spikes(double max_rise_per_cell, double tolerance) {
  std::vector<char> known;
  const std::vector<double> med = medians(known, {});
  constexpr int kReach = 2;
  std::vector<double> around;
  std::vector<std::size_t> spikes;
  for (int j = 0; j < ny_; ++j) {
    for (int i = 0; i < nx_; ++i) {
      if (!known[index(i, j)]) continue;
      around.clear();
      for (int dj = -kReach; dj <= kReach; ++dj) {
        for (int di = -kReach; di <= kReach; ++di) {
          const int a = i + di, b = j + dj;
          if ((di == 0 && dj == 0) || a < 0 || b < 0 || a >= nx_ || b >= ny_) continue;
          if (known[index(a, b)]) around.push_back(med[index(a, b)]);
        }
      }
      if (around.empty()) {
        spikes.push_back(index(i, j));
        continue;
      }
      if (around.size() < 3) continue;  // too little around to tell
      const auto mid = around.begin() + static_cast<std::ptrdiff_t>(around.size() / 2);
      std::nth_element(around.begin(), mid, around.end());
      if (med[index(i, j)] > *mid + kReach * max_rise_per_cell + tolerance)
        spikes.push_back(index(i, j));
    }
  }
  for (std::size_t k : spikes) clear_cell(k);
}

double HeightGrid::coarse_seen(int n) const {
  int blocks = 0, seen = 0;
  for (int bj = 0; bj < ny_; bj += n) {
    for (int bi = 0; bi < nx_; bi += n) {
      ++blocks;
      bool any = false;
      for (int j = bj; j < std::min(ny_, bj + n) && !any; ++j) {
        for (int i = bi; i < std::min(nx_, bi + n) && !any; ++i) any = known(i, j);
      }
      seen += any;
    }
  }
  return blocks ? static_cast<double>(seen) / blocks : 0.0;
}

void HeightGrid::keep_connected_to_ground(const std::vector<char>& inside, double ground,
                                          double step) {
  std::vector<char> known;
  const std::vector<double> mean = medians(known, inside);
  std::vector<char> reach(cells(), 0);
  std::vector<std::pair<int, int>> stack;
  for (int j = 0; j < ny_; ++j) {
    for (int i = 0; i < nx_; ++i) {
      if (known[index(i, j)] && mean[index(i, j)] < ground) {
        reach[index(i, j)] = 1;
        stack.push_back({i, j});
      }
    }
  }
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    stack.pop_back();
    for (int dj = -1; dj <= 1; ++dj) {
      for (int di = -1; di <= 1; ++di) {
        const int a = i + di, b = j + dj;
        if (a < 0 || b < 0 || a >= nx_ || b >= ny_) continue;
        const std::size_t k = index(a, b);
        if (reach[k] || !known[k]) continue;
        if (std::abs(mean[k] - mean[index(i, j)]) > step) continue;
        reach[k] = 1;
        stack.push_back({a, b});
      }
    }
  }
  for (std::size_t k = 0; k < cells(); ++k) {
    if (!reach[k]) clear_cell(k);
  }
}

}  // namespace tandem::sensing
