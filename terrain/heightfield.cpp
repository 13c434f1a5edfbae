#include "terrain/heightfield.hpp"

#include <algorithm>
#include <atomic>
#include <cassert>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace tandem::terrain {
namespace {

// Serials are unique in the process, so that one heightfield's serial never names
// another's heights (a snapshot restored, a copy edited apart).
std::uint64_t next_serial() {
  static std::atomic<std::uint64_t> last{0};
  return last.fetch_add(1, std::memory_order_relaxed) + 1;
}

}  // namespace

void CellWindow::include(int i, int j) {
  if (empty()) {
    *this = {i, j, i + 1, j + 1};
    return;
  }
  i0 = std::min(i0, i);
  j0 = std::min(j0, j);
  i1 = std::max(i1, i + 1);
  j1 = std::max(j1, j + 1);
}

void CellWindow::include(const CellWindow& other) {
  if (other.empty()) return;
  include(other.i0, other.j0);
  include(other.i1 - 1, other.j1 - 1);
}

CellWindow CellWindow::grown(int cells, int nx, int ny) const {
  if (empty()) return *this;
  return {std::max(0, i0 - cells), std::max(0, j0 - cells), std::min(nx, i1 + cells),
          std::min(ny, j1 + cells)};
}

Heightfield::Heightfield(double x0, double y0, int nx, int ny, double cell_size, double height)
    : x0_(x0), y0_(y0), nx_(nx), ny_(ny), cell_(cell_size) {
  if (nx <= 0 || ny <= 0 || !(cell_size > 0)) {
    throw std::invalid_argument("a heightfield needs a positive size and cell size");
  }
  h_.assign(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny), height);
  serial_ = next_serial();
  journal_.push_back({serial_, {}});
}

void Heightfield::record(const CellWindow& changed) {
  if (changed.empty()) return;
  serial_ = next_serial();
  journal_.push_back({serial_, changed});
  if (journal_.size() > kJournal) journal_.pop_front();
}

std::optional<CellWindow> Heightfield::changed_since(std::uint64_t serial) const {
  if (serial == serial_) return CellWindow{};
  for (auto it = journal_.rbegin(); it != journal_.rend(); ++it) {
    if (it->serial != serial) continue;
    CellWindow since;
    for (auto later = it.base(); later != journal_.end(); ++later) {
      since.include(later->cells);
    }
    return since;
  }
  return std::nullopt;
}

void Heightfield::set_height(int i, int j, double h) {
  dirty_.include(i, j);
  if (h_[index(i, j)] == h) return;
  h_[index(i, j)] = h;
  record({i, j, i + 1, j + 1});
}

bool Heightfield::cell_of(double x, double y, int& i, int& j) const {
  const double fi = std::floor((x - x0_) / cell_);
  const double fj = std::floor((y - y0_) / cell_);
  if (fi < 0 || fj < 0 || fi >= nx_ || fj >= ny_) return false;
  i = static_cast<int>(fi);
  j = static_cast<int>(fj);
  return true;
}

double Heightfield::height_at(double x, double y, double outside) const {
  int i = 0, j = 0;
  return cell_of(x, y, i, j) ? height(i, j) : outside;
}

double Heightfield::volume() const {
  // Kahan summation: millions of cells must not cost the accounting its precision.
  double sum = 0, carry = 0;
  for (double h : h_) {
    const double y = h - carry;
    const double t = sum + y;
    carry = (t - sum) - y;
    sum = t;
  }
  return sum * cell_ * cell_;
}

double Heightfield::deposit(double x, double y, double radius, double volume) {
  int ci = 0, cj = 0;
  if (!cell_of(x, y, ci, cj)) return 0;
  const int reach = static_cast<int>(std::ceil(radius / cell_));
  std::vector<std::size_t> cells;
  for (int j = std::max(0, cj - reach); j <= std::min(ny_ - 1, cj + reach); ++j) {
    for (int i = std::max(0, ci - reach); i <= std::min(nx_ - 1, ci + reach); ++i) {
      if (std::hypot(cell_x(i) - x, cell_y(j) - y) <= radius) cells.push_back(index(i, j));
    }
  }
  if (cells.empty()) cells.push_back(index(ci, cj));
  const double rise = volume / (static_cast<double>(cells.size()) * cell_ * cell_);
  CellWindow changed;
  for (std::size_t k : cells) {
    h_[k] += rise;
    changed.include(static_cast<int>(k % static_cast<std::size_t>(nx_)),
                    static_cast<int>(k / static_cast<std::size_t>(nx_)));
  }
  dirty_.include(changed);
  record(changed);
  return volume;
}

double Heightfield::cut(double ax, double ay, double az, double bx, double by, double bz,
                        double half_width, double max_volume) {
  const double minx = std::min(ax, bx) - half_width, maxx = std::max(ax, bx) + half_width;
  const double miny = std::min(ay, by) - half_width, maxy = std::max(ay, by) + half_width;
  const int i0 = std::max(0, static_cast<int>(std::floor((minx - x0_) / cell_)));
  const int j0 = std::max(0, static_cast<int>(std::floor((miny - y0_) / cell_)));
  const int i1 = std::min(nx_ - 1, static_cast<int>(std::floor((maxx - x0_) / cell_)));
  const int j1 = std::min(ny_ - 1, static_cast<int>(std::floor((maxy - y0_) / cell_)));
  const double dx = bx - ax, dy = by - ay;
  const double length2 = dx * dx + dy * dy;
  const double area = cell_ * cell_;
  // Calls f(i, j, edge) for every cell under the edge's ground track standing above it.
  const auto for_each_above = [&](auto&& f) {
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        const double px = cell_x(i), py = cell_y(j);
        // Closest point of the edge's ground track to the cell centre.
        const double t =
            length2 > 0 ? std::clamp(((px - ax) * dx + (py - ay) * dy) / length2, 0.0, 1.0) : 0.0;
        if (std::hypot(px - (ax + t * dx), py - (ay + t * dy)) > half_width) continue;
        const double edge = az + t * (bz - az);
        if (h_[index(i, j)] > edge) f(i, j, edge);
      }
    }
  };
  if (!(max_volume > 0)) return 0;
  double excess = 0;
  for_each_above([&](int i, int j, double edge) { excess += (h_[index(i, j)] - edge) * area; });
  // Over the cap, the offset over the edge that leaves max_volume above it: the excesses
  // sorted high to low, it lies between the m-th and the (m+1)-th, where the top m cells
  // alone hold more than max_volume over it.
  double raise = 0;
  if (excess > max_volume) {
    std::vector<double> depth;
    for_each_above([&](int i, int j, double edge) { depth.push_back(h_[index(i, j)] - edge); });
    std::sort(depth.begin(), depth.end(), std::greater<>());
    const double wanted = max_volume / area;
    double sum = 0;
    for (std::size_t m = 0; m < depth.size(); ++m) {
      sum += depth[m];
      const double offset = (sum - wanted) / static_cast<double>(m + 1);
      const double next = m + 1 < depth.size() ? depth[m + 1] : 0.0;
      if (offset >= next) {
        raise = offset;
        break;
      }
    }
  }
  double removed = 0;
  CellWindow changed;
  for_each_above([&](int i, int j, double edge) {
    double& h = h_[index(i, j)];
    const double to = edge + raise;
    if (h > to) {
      removed += (h - to) * area;
      h = to;
      changed.include(i, j);
    }
  });
  dirty_.include(changed);
  record(changed);
  return removed;
}

int Heightfield::relax(double repose_rad, double tolerance_m, int max_iterations) {
  const double slope = std::tan(repose_rad);
  static constexpr int kDi[] = {1, 0, 1, -1};
  static constexpr int kDj[] = {0, 1, 1, 1};
  const double limits[] = {slope * cell_, slope * cell_, slope * cell_ * std::sqrt(2.0),
                           slope * cell_ * std::sqrt(2.0)};
  CellWindow window = dirty_.grown(1, nx_, ny_);
  CellWindow changed;
  int passes = 0;
  while (!window.empty() && passes < max_iterations) {
    // Gauss-Seidel: each pair steeper than the angle is levelled to it at once (half
    // the excess moves down), in place. Alternating the scan direction every pass
    // keeps the result from leaning one way; the fixed order keeps it deterministic.
    // Every transfer subtracts and adds the same amount, so volume is conserved.
    const bool forward = passes % 2 == 0;
    ++passes;
    CellWindow moved;
    const int rows = window.j1 - window.j0, cols = window.i1 - window.i0;
    for (int r = 0; r < rows; ++r) {
      const int j = forward ? window.j0 + r : window.j1 - 1 - r;
      for (int c = 0; c < cols; ++c) {
        const int i = forward ? window.i0 + c : window.i1 - 1 - c;
        const std::size_t a = index(i, j);
        for (int k = 0; k < 4; ++k) {
          const int ni = i + kDi[k], nj = j + kDj[k];
          if (ni < 0 || nj < 0 || ni >= nx_ || nj >= ny_) continue;
          const std::size_t b = index(ni, nj);
          const double diff = h_[a] - h_[b];
          const double excess = std::abs(diff) - limits[k];
          if (excess <= tolerance_m) continue;
          const double amount = std::copysign(excess / 2.0, diff);
          h_[a] -= amount;
          h_[b] += amount;
          moved.include(i, j);
          moved.include(ni, nj);
        }
      }
    }
    if (moved.empty()) break;
    changed.include(moved);
    window = moved.grown(1, nx_, ny_);
  }
  dirty_ = {};
  record(changed);
  return passes;
}

}  // namespace tandem::terrain
