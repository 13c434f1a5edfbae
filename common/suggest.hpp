#pragma once
// "did you mean" for misspelt names in user input.

#include <string>
#include <string_view>
#include <vector>

namespace tandem::common {

/// Levenshtein distance, case-insensitive.
[[nodiscard]] std::size_t edit_distance(std::string_view a, std::string_view b);

/// The closest candidate within a distance of a third of the word (at least 1, at
/// most 3), or empty when none is that close or two are equally close.
[[nodiscard]] std::string closest_name(std::string_view word,
                                       const std::vector<std::string>& candidates);

/// "a, b, c".
[[nodiscard]] std::string join(const std::vector<std::string>& names);

}  // namespace tandem::common
