#pragma once
// Whether a literal port value converts to its port's type, by BehaviorTree.CPP 4.10's
// convertFromString rules (basic_types.cpp, loop_node.h): scalars as the nodes read them
// when ticked, `std::vector<T>` as "1;2;3" or as JSON after a `json:` prefix, and
// `SharedQueue<T>` / `std::deque<T>` as "1;2;3" only (BT.CPP has no JSON form for queues).
// Checked when a tree loads, so that a typo fails before any machine moves.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tandem::executor {

/// Why `text` does not convert to `type` ("element 2, 'x', is not an int"), or nullopt
/// when it does. Types this does not know (strings, a user's own structs) always pass:
/// their conversion is the node's business.
[[nodiscard]] std::optional<std::string> literal_type_error(std::string_view type,
                                                            std::string_view text);

/// BehaviorTree.CPP's splitString on ';': the pieces between them, a trailing empty one
/// left out ("1;2;" is two pieces, "1;;3" three).
[[nodiscard]] std::vector<std::string_view> split_semicolons(std::string_view text);

}  // namespace tandem::executor
