#pragma once
// A small bitmap font for labels in frames (place names): 5 x 7 pixel glyphs.

#include <array>
#include <cstdint>

namespace tandem::render {

/// The glyph of `c` (rows top first, bit 4 the leftmost column), or null for a
/// character the font does not have.
[[nodiscard]] const std::array<std::uint8_t, 7>* glyph(char c);

}  // namespace tandem::render
