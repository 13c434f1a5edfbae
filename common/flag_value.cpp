#include "common/flag_value.hpp"

#include <charconv>
#include <cmath>

namespace tandem::common {

std::string to_string(const FlagValue& value) {
  struct Visitor {
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(std::int64_t i) const { return std::to_string(i); }
    std::string operator()(double d) const {
      char buffer[64];
      auto result = std::to_chars(buffer, buffer + sizeof buffer, d);
      std::string text(buffer, result.ptr);
      // Keep a '.' so that the text parses back to a double, not an int.
      if (std::isfinite(d) && text.find_first_of(".e") == std::string::npos) text += ".0";
      return text;
    }
    std::string operator()(const std::string& s) const { return s; }
  };
  return std::visit(Visitor{}, value);
}

FlagValue parse_flag_value(std::string_view text) {
  if (text == "true") return true;
  if (text == "false") return false;
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (text.find('.') != std::string_view::npos) {
    double d = 0;
    auto result = std::from_chars(begin, end, d);
    if (result.ec == std::errc() && result.ptr == end) return d;
  } else {
    std::int64_t i = 0;
    auto result = std::from_chars(begin, end, i);
    if (result.ec == std::errc() && result.ptr == end && !text.empty()) return i;
  }
  return std::string(text);
}

}  // namespace tandem::common
