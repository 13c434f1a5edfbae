#include "executor/stored_value.hpp"

namespace tandem::executor {

const char* stored_type(const Value& value) {
  switch (value.index()) {
    case 0:
      return "bool";
    case 1:
      return "int";
    case 2:
      return "double";
    default:
      return "string";
  }
}

Value stored_value(std::string_view type, const std::string& text) {
  if (type == "bool") return text == "true";
  if (type == "string") return text;
  const Value parsed = common::parse_flag_value(text);
  if (type == "double") return to_number(parsed).value_or(0.0);
  return to_integer(parsed).value_or(0);
}

}  // namespace tandem::executor
