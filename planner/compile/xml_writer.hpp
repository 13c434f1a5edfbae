#pragma once
// A small XML element tree and its text, for emitting behavior trees.

#include <string>
#include <utility>
#include <vector>

namespace tandem::planner {

struct XmlElement {
  std::string tag;
  std::vector<std::pair<std::string, std::string>> attributes;
  std::vector<XmlElement> children;

  XmlElement& attr(std::string name, std::string value) {
    attributes.emplace_back(std::move(name), std::move(value));
    return *this;
  }
  XmlElement& add(XmlElement child) {
    children.push_back(std::move(child));
    return *this;
  }
};

/// Indented XML, two spaces per level, attribute values escaped.
[[nodiscard]] std::string render_xml(const XmlElement& root);

}  // namespace tandem::planner
