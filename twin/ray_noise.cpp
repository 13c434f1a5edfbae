#include "twin/ray_noise.hpp"

namespace tandem::twin {
namespace {

constexpr double kTail = 3.442619855899;       // where the base layer's tail begins
constexpr double kArea = 9.91256303526217e-3;  // of each layer, under exp(-x^2 / 2)

}  // namespace

namespace detail {

Ziggurat::Ziggurat() {
  double f = std::exp(-0.5 * kTail * kTail);
  x[0] = kArea / f;
  x[1] = kTail;
  x[kLayers] = 0;
  for (int i = 2; i < kLayers; ++i) {
    x[static_cast<std::size_t>(i)] =
        std::sqrt(-2 * std::log(kArea / x[static_cast<std::size_t>(i - 1)] + f));
    f = std::exp(-0.5 * x[static_cast<std::size_t>(i)] * x[static_cast<std::size_t>(i)]);
  }
  for (std::size_t i = 0; i < kLayers; ++i) ratio[i] = x[i + 1] / x[i];
}

const Ziggurat kZiggurat;

}  // namespace detail

double RayStream::normal_beyond(int i, double u) {
  const detail::Ziggurat& t = detail::kZiggurat;
  for (;;) {
    const std::size_t k = static_cast<std::size_t>(i);
    if (std::abs(u) < t.ratio[k]) return u * t.x[k];
    if (i == 0) {
      // The tail beyond kTail, by Marsaglia's exponential rejection.
      double a = 0, b = 0;
      do {
        a = std::log(uniform()) / kTail;
        b = std::log(uniform());
      } while (-2 * b < a * a);
      return u < 0 ? a - kTail : kTail - a;
    }
    const double x = u * t.x[k];
    const double f0 = std::exp(-0.5 * (t.x[k] * t.x[k] - x * x));
    const double f1 = std::exp(-0.5 * (t.x[k + 1] * t.x[k + 1] - x * x));
    if (f1 + uniform() * (f0 - f1) < 1.0) return x;
    const std::uint64_t bits = next();
    i = static_cast<int>(bits & (detail::Ziggurat::kLayers - 1));
    u = 2 * ((static_cast<double>(bits >> 11) + 0.5) * 0x1.0p-53) - 1;
  }
}

}  // namespace tandem::twin
