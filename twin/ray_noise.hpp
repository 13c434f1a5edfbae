#pragma once
// The random numbers of one LiDAR ray: a stream that depends only on a key drawn once
// per scan and on the ray's index. Whether other rays are cast, reused or skipped then
// changes no ray's numbers, and a ray that returns nothing draws none.

#include <cstddef>
#include <cstdint>

namespace tandem::twin {

class RayStream {
 public:
  RayStream(std::uint64_t key, std::size_t ray);

  /// Uniform in (0, 1).
  [[nodiscard]] double uniform();
  /// Standard normal (the ziggurat method of Marsaglia and Tsang, in Doornik's form:
  /// 128 layers, exact in the tail).
  [[nodiscard]] double normal();

 private:
  [[nodiscard]] std::uint64_t next();
  std::uint64_t state_;
};

}  // namespace tandem::twin
