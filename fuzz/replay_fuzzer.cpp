// Fuzzes the reader of replay.json (what `tandem render` and the report read back) with
// arbitrary bytes: a malformed file is a std::runtime_error naming the field, never a
// crash, another exception or a read out of bounds when the replay is then used.

#include <cstdint>
#include <stdexcept>
#include <string_view>

#include <nlohmann/json.hpp>

#include "rehearsal/replay.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded()) return 0;
  try {
    const tandem::rehearsal::Replay r = tandem::rehearsal::Replay::from_json(j);
    for (const double t : {0.0, r.end_time / 2, r.end_time}) {
      (void)r.terrain_at(t);
      for (const auto& [id, samples] : r.poses) {
        if (!samples.empty()) (void)r.pose_at(id, t);
      }
    }
  } catch (const std::runtime_error&) {
    // a refusal naming what is wrong
  }
  return 0;
}
