#include "executor/port_types.hpp"

#include <nlohmann/json.hpp>

#include <vector>

#include "executor/blackboard.hpp"
#include "executor/nodes/decorator_nodes.hpp"

namespace tandem::executor {
namespace {

enum class Scalar { kInteger, kUnsigned, kNumber, kBool, kStatus, kText, kUnknown };

Scalar scalar_of(std::string_view type) {
  static constexpr std::string_view kIntegers[] = {
      "int", "int8_t", "int16_t", "int32_t", "int64_t", "long", "short", "long long", "char"};
  static constexpr std::string_view kUnsigneds[] = {
      "unsigned", "unsigned int", "uint8_t",       "uint16_t",          "uint32_t",
      "uint64_t", "size_t",       "unsigned long", "unsigned long long"};
  for (const std::string_view t : kIntegers)
    if (type == t || type == "std::" + std::string(t)) return Scalar::kInteger;
  for (const std::string_view t : kUnsigneds)
    if (type == t || type == "std::" + std::string(t)) return Scalar::kUnsigned;
  if (type == "double" || type == "float") return Scalar::kNumber;
  if (type == "bool") return Scalar::kBool;
  if (type == "NodeStatus" || type == "BT::NodeStatus") return Scalar::kStatus;
  if (type == "std::string" || type == "string" || type == "BT::StringView" ||
      type == "std::basic_string<char, std::char_traits<char>, std::allocator<char> >")
    return Scalar::kText;
  return Scalar::kUnknown;
}

const char* name_of(Scalar s) {
  switch (s) {
    case Scalar::kInteger:
      return "an integer";
    case Scalar::kUnsigned:
      return "a non-negative integer";
    case Scalar::kNumber:
      return "a number";
    case Scalar::kBool:
      return "a bool (true/false/1/0)";
    case Scalar::kStatus:
      return "a NodeStatus (SUCCESS, FAILURE, RUNNING, SKIPPED, IDLE)";
    default:
      return "text";
  }
}

bool scalar_ok(Scalar s, std::string_view text) {
  const Value v{std::string(text)};
  switch (s) {
    case Scalar::kInteger:
      return to_integer(v).has_value();
    case Scalar::kUnsigned: {
      const auto n = to_integer(v);
      return n && *n >= 0;
    }
    case Scalar::kNumber:
      return to_number(v).has_value();
    case Scalar::kBool:
      return to_bool(v).has_value();
    case Scalar::kStatus:
      return parse_node_status(std::string(text)).has_value();
    default:
      return true;
  }
}

bool json_ok(Scalar s, const nlohmann::json& j) {
  switch (s) {
    case Scalar::kInteger:
      return j.is_number_integer();
    case Scalar::kUnsigned:
      return j.is_number_unsigned() || (j.is_number_integer() && j.get<std::int64_t>() >= 0);
    case Scalar::kNumber:
      return j.is_number();
    case Scalar::kBool:
      return j.is_boolean();
    case Scalar::kText:
      return j.is_string();
    default:
      return true;
  }
}

// "std::vector<int, std::allocator<int> >" -> "int"; empty when `type` is not `prefix...>`.
std::string_view element_type(std::string_view type, std::string_view prefix) {
  if (type.substr(0, prefix.size()) != prefix || type.back() != '>') return {};
  std::string_view inner = type.substr(prefix.size());
  inner = inner.substr(0, inner.find_first_of(",>"));
  while (!inner.empty() && inner.back() == ' ') inner.remove_suffix(1);
  return inner;
}

std::optional<std::string> elements_error(Scalar s, std::string_view text, bool json_allowed) {
  if (json_allowed && text.substr(0, 5) == "json:") {
    const nlohmann::json j = nlohmann::json::parse(text.substr(5), nullptr, false);
    if (j.is_discarded()) return std::string("the text after 'json:' is not JSON");
    if (!j.is_array()) return std::string("the JSON after 'json:' is not an array");
    for (std::size_t i = 0; i < j.size(); ++i) {
      if (!json_ok(s, j[i]))
        return "element " + std::to_string(i + 1) + ", " + j[i].dump() + ", is not " + name_of(s);
    }
    return std::nullopt;
  }
  const std::vector<std::string_view> parts = split_semicolons(text);
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (!scalar_ok(s, parts[i]))
      return "element " + std::to_string(i + 1) + ", '" + std::string(parts[i]) + "', is not " +
             name_of(s);
  }
  return std::nullopt;
}

}  // namespace

std::vector<std::string_view> split_semicolons(std::string_view text) {
  std::vector<std::string_view> out;
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t next = text.find(';', at);
    if (next == std::string_view::npos) next = text.size();
    out.push_back(text.substr(at, next - at));
    at = next + 1;
  }
  return out;
}

std::optional<std::string> literal_type_error(std::string_view type, std::string_view text) {
  if (type.empty()) return std::nullopt;
  const Scalar s = scalar_of(type);
  if (s != Scalar::kUnknown) {
    if (scalar_ok(s, text)) return std::nullopt;
    return std::string("not ") + name_of(s);
  }
  static constexpr std::string_view kVector = "std::vector<";
  static constexpr std::string_view kQueues[] = {"SharedQueue<", "BT::SharedQueue<", "std::deque<",
                                                 "std::shared_ptr<std::deque<"};
  if (const std::string_view e = element_type(type, kVector); !e.empty()) {
    const Scalar es = scalar_of(e);
    return es == Scalar::kUnknown ? std::nullopt : elements_error(es, text, true);
  }
  for (const std::string_view q : kQueues) {
    if (const std::string_view e = element_type(type, q); !e.empty()) {
      const Scalar es = scalar_of(e);
      return es == Scalar::kUnknown ? std::nullopt : elements_error(es, text, false);
    }
  }
  return std::nullopt;
}

}  // namespace tandem::executor
