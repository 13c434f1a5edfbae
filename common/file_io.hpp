#pragma once
// Reading and writing whole files, so that a failed write never costs a good file.

#include <filesystem>
#include <optional>
#include <string>

namespace tandem::common {

/// Reads a whole file as bytes; nullopt when it cannot be opened or read.
[[nodiscard]] std::optional<std::string> read_text_file(const std::filesystem::path& path);

/// Writes through `path`.tmp and a rename, so a failed write never leaves a
/// half-written file where a good one was; false when either step fails.
[[nodiscard]] bool write_file_atomically(const std::filesystem::path& path,
                                         const std::string& text);

}  // namespace tandem::common
