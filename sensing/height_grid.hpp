#pragma once
// A height grid over a cloud's returns, and the surface read from it: in a pile's
// zone the median height of each cell with the gaps filled from around them; over a
// container's floor a plane fitted to the returns around each cell. Volumes are sums
// over its cells.

#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace tandem::sensing {

struct PlaneSample;

class HeightGrid {
 public:
  HeightGrid(int nx, int ny);

  /// One return at height `z` in cell (i, j), at its centre; ignored off the grid.
  void add(int i, int j, double z) { add(i, j, 0.5, 0.5, z); }
  /// One return at height `z` in cell (i, j), at (fx, fy) across it (0..1 each way).
  void add(int i, int j, double fx, double fy, double z);

  /// Each cell's median height (a few returns off a wall's edge or a step's riser do
  /// not move it), the gaps filled onion-wise: each pass gives the cells next to known
  /// ones the mean of those, until every cell in `inside` (one flag per cell, or empty
  /// for all) that touches a known cell is filled. Cells outside count as unknown.
  [[nodiscard]] std::vector<double> surface(const std::vector<char>& inside = {}) const;

  /// Heights over a container's floor at height `floor`, from returns whose heights
  /// scatter by `noise` (one sigma, m) on cells `cell_m` wide. Each cell's height is
  /// that of a plane fitted to the returns around its centre (moving least squares,
  /// within 1.5 cells, or up to 3.5 in half-cell steps where too few returns fix a
  /// plane): a cell's median lies wherever its returns happened to fall, on a 35-degree
  /// flank 3.5 cm off for half a cell, and a gap filled from two such cells tilts the
  /// wrong way. Besides:
  /// - Where the returns of the 7 x 7 cells around average to the floor within three
  ///   standard errors, either way, the cell is the floor: its height is known, and a
  ///   few noisy returns fitted one cell at a time would each stand off it.
  /// - A tilt is fixed only by returns whose positions spread across their line by
  ///   more than 1.5 sigma (one standard deviation; a fifth of a cell at least): a
  ///   range error moves a return along its ray, so one ring's returns scatter across
  ///   it by about the noise, and a plane through them alone carries that noise,
  ///   amplified, across the gap beside the ring.
  /// - At a heap's toe (returns on the floor and on a flank around the cell) the
  ///   flank's own plane, when lower: a plane across the crease where a slope meets
  ///   the floor lies above it, and along the whole toe line that is most of the
  ///   error on a small load.
  /// - No plane rises above the highest return it was fitted to, nor reaches further
  ///   below the floor than its noise (a flank carried past its toe).
  /// - Where too few returns lie within 3.5 cells to fix a plane: the floor when all
  ///   of those lie on it, else the tilt of the returns within 8 cells at the level of
  ///   the nearest (with the same toe rule).
  /// Cells with no return within 3.5 cells fill onion-wise.
  [[nodiscard]] std::vector<double> surface_over_floor(double floor, double noise,
                                                       double cell_m) const;

  /// How far the returns scatter about the surface (one sigma, m): the median of their
  /// distances in height from planes fitted to those within 1.5 cells of every other
  /// cell's centre, over 0.6745 (corrected for the three a plane takes). It reads
  /// high on a curved surface (a plane misses a crest). -1 with too few returns.
  [[nodiscard]] double scatter_about_planes() const;

  /// Clears cells whose median stands above the median of the cells around them (up
  /// to two cells away) by more than `max_rise_per_cell` per cell plus `tolerance`
  /// (soil cannot stand steeper than its angle of repose, so such a cell holds returns
  /// off something else: a wall's face pushed inward by range noise, a machine part),
  /// and cells with nothing known within two cells (a lone stray return cannot be
  /// told from soil).
  void drop_spikes(double max_rise_per_cell, double tolerance);

  /// Share of blocks of `n` x `n` cells with any return.
  [[nodiscard]] double coarse_seen(int n) const;

  /// Drops the returns of cells not joined to cells below `ground` by steps of at most
  /// `step` m between 8-neighbours (machine parts standing over the soil): they count as
  /// unseen.
  void keep_connected_to_ground(const std::vector<char>& inside, double ground, double step);

  [[nodiscard]] std::size_t index(int i, int j) const {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) +
           static_cast<std::size_t>(i);
  }
  [[nodiscard]] bool known(int i, int j) const { return !cell(index(i, j)).empty(); }

 private:
  struct Return {
    float fx, fy, z;
  };
  // The returns of cell k, in the order added.
  [[nodiscard]] std::span<const Return> cell(std::size_t k) const {
    if (!added_.empty()) pack();
    return {flat_.data() + start_[k], flat_.data() + end_[k]};
  }
  // Moves the returns added since into `flat_`, cell by cell, each cell's in order.
  void pack() const;
  void clear_cell(std::size_t k) {
    if (!added_.empty()) pack();
    end_[k] = start_[k];
  }

  [[nodiscard]] std::size_t cells() const {
    return static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  }
  [[nodiscard]] bool counts(const std::vector<char>& inside, std::size_t k) const {
    return inside.empty() || inside[k];
  }
  [[nodiscard]] double median(std::size_t k) const;
  // The median of each cell with returns in `inside`, and which those are.
  [[nodiscard]] std::vector<double> medians(std::vector<char>& known,
                                            const std::vector<char>& inside) const;
  // Fills the cells of `inside` not `known` onion-wise (see `surface`).
  void fill_onion(std::vector<double>& h, std::vector<char> known,
                  const std::vector<char>& inside) const;
  // Buffers `fitted_height` reuses from cell to cell.
  struct FitScratch;
  // The returns within `radius` of cell (i, j)'s centre, relative to it (in cells),
  // each with its squared distance as `w`.
  void returns_around(int i, int j, double radius, std::vector<PlaneSample>& out) const;
  // Whether the returns of the 7 x 7 cells around (i, j) average to the floor.
  [[nodiscard]] bool floor_around(int i, int j, double floor, double noise,
                                  const FitScratch& scratch) const;
  // What fitting a cell's height takes: the floor, the noise, and thresholds from it.
  struct FitLimits;
  // The height over the floor at cell (i, j) from the returns around it, if they fix it.
  [[nodiscard]] bool fitted_height(int i, int j, const FitLimits& limits, FitScratch& scratch,
                                   double& h) const;
  // The height at cell (i, j) where the returns in `scratch.near` (within 3.5 cells)
  // are too few to fix a plane, if those within 8 cells do.
  [[nodiscard]] bool height_across_gap(int i, int j, const FitLimits& limits, FitScratch& scratch,
                                       double& h) const;

  int nx_, ny_;
  // Every cell's returns in one array (cell k's in [start_[k], end_[k])): a plane fit
  // reads up to 17 x 17 cells around each cell, and one vector per cell scattered them
  // over the heap. Returns are added to `added_` and packed when first read (so a grid
  // is read from one thread at a time, as every grid sensing builds is its own).
  mutable std::vector<Return> flat_;
  mutable std::vector<std::uint32_t> start_, end_;
  mutable std::vector<std::pair<std::uint32_t, Return>> added_;
};

}  // namespace tandem::sensing
