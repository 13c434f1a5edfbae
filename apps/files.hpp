#pragma once
// Writing result files so that a failed write never leaves a half-written file where
// a good one was.

#include <filesystem>
#include <string>

namespace tandem::apps {

/// Writes through `path`.tmp and a rename; false when either step fails.
[[nodiscard]] bool write_file_atomically(const std::filesystem::path& path,
                                         const std::string& text);

}  // namespace tandem::apps
