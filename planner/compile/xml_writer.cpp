#include "planner/compile/xml_writer.hpp"

namespace tandem::planner {
namespace {

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) {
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
      default:
        out += c;
    }
  }
  return out;
}

void render(const XmlElement& e, int depth, std::string& out) {
  out.append(static_cast<std::size_t>(depth) * 2, ' ');
  out += "<" + e.tag;
  for (const auto& [name, value] : e.attributes) out += " " + name + "=\"" + escape(value) + "\"";
  if (e.children.empty()) {
    out += "/>\n";
    return;
  }
  out += ">\n";
  for (const XmlElement& c : e.children) render(c, depth + 1, out);
  out.append(static_cast<std::size_t>(depth) * 2, ' ');
  out += "</" + e.tag + ">\n";
}

}  // namespace

std::string render_xml(const XmlElement& root) {
  std::string out;
  render(root, 0, out);
  return out;
}

}  // namespace tandem::planner
