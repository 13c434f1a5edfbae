#include "twin/ray_noise.hpp"

#include <array>
#include <cmath>

namespace tandem::twin {
namespace {

constexpr int kLayers = 128;
constexpr double kTail = 3.442619855899;       // where the base layer's tail begins
constexpr double kArea = 9.91256303526217e-3;  // of each layer, under exp(-x^2 / 2)

// x[i]: the right edge of layer i (x[0] the base layer's width as a rectangle of the
// same area); ratio[i] = x[i + 1] / x[i], under which a point is inside at once.
struct Layers {
  std::array<double, kLayers + 1> x{};
  std::array<double, kLayers> ratio{};
  Layers() {
    double f = std::exp(-0.5 * kTail * kTail);
    x[0] = kArea / f;
    x[1] = kTail;
    x[kLayers] = 0;
    for (int i = 2; i < kLayers; ++i) {
      x[i] = std::sqrt(-2 * std::log(kArea / x[i - 1] + f));
      f = std::exp(-0.5 * x[i] * x[i]);
    }
    for (int i = 0; i < kLayers; ++i) ratio[i] = x[i + 1] / x[i];
  }
};

const Layers& layers() {
  static const Layers table;
  return table;
}

}  // namespace

RayStream::RayStream(std::uint64_t key, std::size_t ray)
    : state_(key ^ (static_cast<std::uint64_t>(ray) * 0xD1B54A32D192ED03ULL)) {}

std::uint64_t RayStream::next() {
  // SplitMix64: every state a distinct output, well mixed from consecutive states.
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

double RayStream::uniform() { return (static_cast<double>(next() >> 11) + 0.5) * 0x1.0p-53; }

double RayStream::normal() {
  const Layers& t = layers();
  for (;;) {
    const std::uint64_t bits = next();
    const int i = static_cast<int>(bits & (kLayers - 1));
    const double u = 2 * ((static_cast<double>(bits >> 11) + 0.5) * 0x1.0p-53) - 1;
    if (std::abs(u) < t.ratio[i]) return u * t.x[i];
    if (i == 0) {
      // The tail beyond kTail, by Marsaglia's exponential rejection.
      double a = 0, b = 0;
      do {
        a = std::log(uniform()) / kTail;
        b = std::log(uniform());
      } while (-2 * b < a * a);
      return u < 0 ? a - kTail : kTail - a;
    }
    const double x = u * t.x[i];
    const double f0 = std::exp(-0.5 * (t.x[i] * t.x[i] - x * x));
    const double f1 = std::exp(-0.5 * (t.x[i + 1] * t.x[i + 1] - x * x));
    if (f1 + uniform() * (f0 - f1) < 1.0) return x;
  }
}

}  // namespace tandem::twin
