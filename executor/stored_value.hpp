#pragma once
// How a flag's value is kept in a database row: its type's name and its text. Shared by
// the SQLite and PostgreSQL backends, so a value reads back as the type it was written.

#include <string>
#include <string_view>

#include "executor/blackboard.hpp"

namespace tandem::executor {

/// "bool", "int", "double" or "string".
[[nodiscard]] const char* stored_type(const Value& value);
/// The value a row of `type` holding `text` stands for.
[[nodiscard]] Value stored_value(std::string_view type, const std::string& text);

}  // namespace tandem::executor
