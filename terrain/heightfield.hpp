#pragma once
// The soil surface as a grid of heights, with the three edits the twin makes: cut
// (a bucket edge passing under the surface), deposit (soil landing), and relaxation
// of slopes steeper than the angle of repose. Volumes are kept in double and every
// edit reports exactly the volume it moved, so that soil can be accounted for.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <limits>
#include <optional>
#include <vector>

namespace tandem::terrain {

/// Cells [i0, i1) x [j0, j1); empty when i0 >= i1 or j0 >= j1.
struct CellWindow {
  int i0 = 0, j0 = 0, i1 = 0, j1 = 0;
  [[nodiscard]] bool empty() const { return i0 >= i1 || j0 >= j1; }
  void include(int i, int j);
  void include(const CellWindow& other);
  [[nodiscard]] CellWindow grown(int cells, int nx, int ny) const;
};

class Heightfield {
 public:
  /// nx x ny cells of `cell_size` m whose first cell's corner is (x0, y0); all at `height`.
  Heightfield(double x0, double y0, int nx, int ny, double cell_size, double height = 0);

  [[nodiscard]] int nx() const { return nx_; }
  [[nodiscard]] int ny() const { return ny_; }
  [[nodiscard]] double cell_size() const { return cell_; }
  [[nodiscard]] double height(int i, int j) const { return h_[index(i, j)]; }
  /// Sets one cell (for building initial terrain); marks it dirty.
  void set_height(int i, int j, double h);
  /// Centre of cell (i, j) in the site frame.
  [[nodiscard]] double cell_x(int i) const { return x0_ + (i + 0.5) * cell_; }
  [[nodiscard]] double cell_y(int j) const { return y0_ + (j + 0.5) * cell_; }
  /// Height of the cell containing (x, y); `outside` off the grid.
  [[nodiscard]] double height_at(double x, double y, double outside = 0) const;

  /// Soil volume above z = 0 (heights may be negative: cut below the datum).
  [[nodiscard]] double volume() const;

  /// Spreads `volume` m³ evenly over the cells whose centres lie within `radius` of
  /// (x, y) (at least the cell under the point). Returns the volume added: exactly
  /// `volume`, or 0 when the point is off the grid.
  double deposit(double x, double y, double radius, double volume);

  /// A straight bucket edge from (ax, ay, az) to (bx, by, bz): every cell whose centre
  /// lies within `half_width` of the edge's ground track is lowered to the edge height
  /// there, if it is above it. Where that would remove more than `max_volume` (what the
  /// bucket can still take), the edge rides higher by the one offset that removes
  /// exactly that much: it takes the top of what it passes under. Returns the volume
  /// removed (>= 0, <= max_volume up to rounding).
  double cut(double ax, double ay, double az, double bx, double by, double bz, double half_width,
             double max_volume = std::numeric_limits<double>::infinity());

  /// Relaxes slopes steeper than `repose_rad` between the 8 neighbours of each cell by
  /// mass-conserving transfer, only within the cells changed since the last relax (and
  /// the ring they spread to), until no slope exceeds the angle by more than
  /// `tolerance_m` or `max_iterations` passes are done. Returns the passes made.
  int relax(double repose_rad, double tolerance_m = 1e-4, int max_iterations = 2000);

  /// The heights, row-major with x fastest (index j * nx + i): the twin shares this
  /// buffer in place with Bullet's btHeightfieldTerrainShape (PHY_DOUBLE).
  [[nodiscard]] const double* data() const { return h_.data(); }

  /// Cells edited since the last relax().
  [[nodiscard]] const CellWindow& dirty() const { return dirty_; }

  /// Names the heights as they stand: every edit that changes a cell takes a serial no
  /// other edit in the process has taken, and a copy keeps its original's. Readers that
  /// keep what they derived from the heights (the ray caster's block bounds, a LiDAR's
  /// last returns) ask changed_since() instead of comparing every cell.
  [[nodiscard]] std::uint64_t serial() const { return serial_; }
  /// The cells edited since the heights stood at `serial`: an empty window when they are
  /// unchanged; std::nullopt when this heightfield's recent history does not reach back
  /// to it (another heightfield's serial, a snapshot restored over newer edits, or more
  /// than kJournal edits ago), and the reader must take every cell as changed.
  [[nodiscard]] std::optional<CellWindow> changed_since(std::uint64_t serial) const;
  static constexpr std::size_t kJournal = 1024;

 private:
  [[nodiscard]] std::size_t index(int i, int j) const {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) +
           static_cast<std::size_t>(i);
  }
  [[nodiscard]] bool cell_of(double x, double y, int& i, int& j) const;

  double x0_, y0_;
  int nx_, ny_;
  double cell_;
  /// Gives the heights a new serial and journals the cells the edit changed.
  void record(const CellWindow& changed);

  std::vector<double> h_;
  CellWindow dirty_;
  struct Edit {
    std::uint64_t serial = 0;
    CellWindow cells;
  };
  std::uint64_t serial_ = 0;
  std::deque<Edit> journal_;  ///< the last kJournal edits, oldest first
};

}  // namespace tandem::terrain
