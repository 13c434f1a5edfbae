#pragma once
// The random numbers of one LiDAR ray: a stream that depends only on a key drawn once
// per scan and on the ray's index. Whether other rays are cast, reused or skipped then
// changes no ray's numbers, and a ray that returns nothing draws none.
//
// A scan draws two numbers for each of tens of thousands of points: the common paths
// are inline here, the ziggurat's rare ones out of line.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace tandem::twin {

namespace detail {
/// The ziggurat's layers: x[i] the right edge of layer i (x[0] the base layer's width
/// as a rectangle of the same area), ratio[i] = x[i + 1] / x[i], under which a point is
/// inside at once.
struct Ziggurat {
  static constexpr int kLayers = 128;
  std::array<double, kLayers + 1> x{};
  std::array<double, kLayers> ratio{};
  Ziggurat();
};
extern const Ziggurat kZiggurat;
}  // namespace detail

class RayStream {
 public:
  RayStream(std::uint64_t key, std::size_t ray)
      : state_(key ^ (static_cast<std::uint64_t>(ray) * 0xD1B54A32D192ED03ULL)) {}

  /// Uniform in (0, 1).
  [[nodiscard]] double uniform() { return (static_cast<double>(next() >> 11) + 0.5) * 0x1.0p-53; }
  /// Standard normal (the ziggurat method of Marsaglia and Tsang, in Doornik's form:
  /// 128 layers, exact in the tail).
  [[nodiscard]] double normal() {
    const std::uint64_t bits = next();
    const int i = static_cast<int>(bits & (detail::Ziggurat::kLayers - 1));
    const double u = 2 * ((static_cast<double>(bits >> 11) + 0.5) * 0x1.0p-53) - 1;
    if (std::abs(u) < detail::kZiggurat.ratio[static_cast<std::size_t>(i)])
      return u * detail::kZiggurat.x[static_cast<std::size_t>(i)];
    return normal_beyond(i, u);
  }
  /// No normal() is larger in magnitude: the tail's draw is at most kTail - ln(2^-54) /
  /// kTail = 3.44 + 10.87, the smallest uniform() being 2^-54.
  static constexpr double kNormalBound = 14.5;

 private:
  [[nodiscard]] std::uint64_t next() {
    // SplitMix64: every state a distinct output, well mixed from consecutive states.
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  /// normal() once the draw (layer i, u) fell outside its layer's inner rectangle:
  /// the tail or the wedge, then drawing again until one is accepted.
  [[nodiscard]] double normal_beyond(int i, double u);
  std::uint64_t state_;
};

}  // namespace tandem::twin
