#pragma once
// The value of a flag on the Global Blackboard. Flags are mostly booleans, but
// ROS2-TMS stores ints, doubles and strings too, so the value is a small variant.

#include <cstdint>
#include <string>
#include <string_view>
#include <variant>

namespace tandem::common {

using FlagValue = std::variant<bool, std::int64_t, double, std::string>;

/// Text form: `true`/`false`, decimal integers, shortest round-trip doubles, raw strings.
[[nodiscard]] std::string to_string(const FlagValue& value);

/// Parses text the way ROS2-TMS's MongoValueWriter types it: "true"/"false" give a
/// bool, a number containing '.' a double, an integer an int, anything else a string.
[[nodiscard]] FlagValue parse_flag_value(std::string_view text);

}  // namespace tandem::common
