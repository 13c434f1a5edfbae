#pragma once
// An OpenGL context with no display (OSMesa on llvmpipe) drawing into memory. OSMesa
// exports the gl* functions itself: nothing else of GL is linked. One context per
// thread at a time; the context is current between the constructor and read_image().

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "render/image.hpp"

namespace tandem::render {

class Offscreen {
 public:
  /// Throws std::runtime_error when OSMesa cannot make a context of this size.
  Offscreen(int width, int height);
  ~Offscreen();
  Offscreen(const Offscreen&) = delete;
  Offscreen& operator=(const Offscreen&) = delete;

  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }
  /// Makes this context current (after another was).
  void make_current();
  /// What was drawn, the top row first (OSMesa's buffer is bottom-up).
  [[nodiscard]] Image read_image();
  /// "OpenGL 4.5 (Compatibility Profile) Mesa ..., llvmpipe": what renders.
  [[nodiscard]] std::string describe() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int width_, height_;
  std::vector<std::uint8_t> buffer_;
};

}  // namespace tandem::render
