#include "terrain/containers.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tandem::terrain {

Bucket::Bucket(double heaped_capacity_m3) : capacity_(heaped_capacity_m3) {
  if (!(capacity_ > 0)) throw std::invalid_argument("bucket capacity must be positive");
}

double Bucket::fill(double offered) {
  const double taken = std::clamp(offered, 0.0, capacity_ - volume_);
  volume_ += taken;
  return taken;
}

double Bucket::empty() {
  const double out = volume_;
  volume_ = 0;
  return out;
}

Bed::Bed(double length, double width, double wall_height, double cell_size, double repose_rad)
    : length_(length),
      width_(width),
      wall_(wall_height),
      repose_(repose_rad),
      surface_(-length / 2, -width / 2, static_cast<int>(std::lround(length / cell_size)),
               static_cast<int>(std::lround(width / cell_size)), cell_size, 0.0) {}

double Bed::receive(double x, double y, double radius, double volume, std::vector<Overflow>* over) {
  if (std::abs(x) > length_ / 2 || std::abs(y) > width_ / 2) return volume;  // missed the bed
  surface_.deposit(x, y, radius, volume);
  // What went over at each cell, over all the rounds (only when asked where).
  std::vector<double> per_cell;
  if (over != nullptr)
    per_cell.assign(static_cast<std::size_t>(surface_.nx()) * surface_.ny(), 0.0);
  double spilled = 0;
  // Settle, take off what stands above the walls at the rim, and settle again, until
  // nothing more falls over.
  for (int round = 0; round < 100; ++round) {
    surface_.relax(repose_);
    const double off = spill_over_walls(over != nullptr ? &per_cell : nullptr);
    spilled += off;
    if (off <= 1e-12) break;
  }
  for (std::size_t k = 0; k < per_cell.size(); ++k) {
    if (per_cell[k] <= 0) continue;
    const int i = static_cast<int>(k % static_cast<std::size_t>(surface_.nx()));
    const int j = static_cast<int>(k / static_cast<std::size_t>(surface_.nx()));
    over->push_back({surface_.cell_x(i), surface_.cell_y(j), per_cell[k]});
  }
  volume_ = surface_.volume();
  return spilled;
}

double Bed::spill_over_walls(std::vector<double>* per_cell) {
  const double area = surface_.cell_size() * surface_.cell_size();
  double over = 0;
  const int nx = surface_.nx(), ny = surface_.ny();
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const bool rim = i == 0 || j == 0 || i == nx - 1 || j == ny - 1;
      const double h = surface_.height(i, j);
      if (rim && h > wall_) {
        const double off = (h - wall_) * area;
        over += off;
        if (per_cell != nullptr) (*per_cell)[static_cast<std::size_t>(j * nx + i)] += off;
        surface_.set_height(i, j, wall_);
      }
    }
  }
  return over;
}

double Bucket::take_above(double keep) {
  if (volume_ <= keep) return 0;
  const double out = volume_ - std::max(keep, 0.0);
  volume_ -= out;
  return out;
}

double Bed::pour(double volume) {
  const double before = volume_;
  if (!(volume > 0) || before <= 0) return 0;
  if (volume >= before) return pour_all();
  const double keep = 1 - volume / before;
  for (int j = 0; j < surface_.ny(); ++j) {
    for (int i = 0; i < surface_.nx(); ++i) surface_.set_height(i, j, surface_.height(i, j) * keep);
  }
  surface_.relax(repose_);
  volume_ = surface_.volume();
  return before - volume_;
}

double Bed::cut(double ax, double ay, double az, double bx, double by, double bz, double half_width,
                double max_volume) {
  const double cut =
      surface_.cut(ax, ay, std::max(az, 0.0), bx, by, std::max(bz, 0.0), half_width, max_volume);
  volume_ = surface_.volume();
  return cut;
}

double Bed::pour_all() {
  const double out = volume_;
  for (int j = 0; j < surface_.ny(); ++j) {
    for (int i = 0; i < surface_.nx(); ++i) surface_.set_height(i, j, 0.0);
  }
  surface_.relax(repose_);  // clears the dirty window; nothing to move
  volume_ = 0;
  return out;
}

}  // namespace tandem::terrain
