// Fuzzes the PCD reader with arbitrary bytes as a file: a recorded cloud is untrusted,
// and a corrupt or truncated one must be a SensingError naming the file, never a crash.

#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "sensing/pcd_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path path =
      std::filesystem::temp_directory_path() /
      ("tandem_pcd_fuzz_" + std::to_string(getpid()) + ".pcd");
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    const tandem::sensing::Cloud cloud = tandem::sensing::read_pcd(path);
    for (const tandem::sensing::Point& p : cloud.points) {
      if (!(p.x == p.x && p.y == p.y && p.z == p.z)) __builtin_trap();  // NaNs are dropped
    }
  } catch (const tandem::sensing::SensingError&) {
  }
  return 0;
}
