#pragma once
// Small pieces of HTML and SVG writing shared by the report's parts.

#include <cstdio>
#include <string>
#include <string_view>

namespace tandem::render {

/// Text made safe inside an element or a quoted attribute.
[[nodiscard]] inline std::string escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

/// A number with `digits` after the point, for coordinates and labels.
[[nodiscard]] inline std::string fixed(double v, int digits = 1) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace tandem::render
