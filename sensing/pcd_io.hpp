#pragma once
// PCD files through PCL (ascii, binary, binary_compressed). The header is checked
// before PCL reads the data, so a corrupt or truncated file is an error that says
// what is wrong with it, never a crash or a silently short cloud.

#include <filesystem>

#include "sensing/cloud.hpp"

namespace tandem::sensing {

enum class PcdFormat { kAscii, kBinary, kBinaryCompressed };

/// Reads x, y, z, a `sensor` field (which sensor saw each point; its names from a
/// "# sensors: a b" header comment, else the site's sensors in order) and VIEWPOINT as
/// the sensor position; other fields are ignored. Throws SensingError naming the file.
[[nodiscard]] Cloud read_pcd(const std::filesystem::path& path);

/// Writes x, y, z (and `sensor` with the names comment when the cloud has them)
/// atomically (a temporary file renamed into place). Throws SensingError.
void write_pcd(const std::filesystem::path& path, const Cloud& cloud, PcdFormat format);

}  // namespace tandem::sensing
