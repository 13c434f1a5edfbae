#include "common/json_reader.hpp"

#include <algorithm>
#include <cmath>

namespace tandem::common {

using nlohmann::json;

std::string pointer_append(const std::string& base, std::string_view token) {
  std::string out = base + "/";
  for (char c : token) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out += c;
    }
  }
  return out;
}

std::string pointer_append(const std::string& base, std::size_t index) {
  return base + "/" + std::to_string(index);
}

std::string json_type_name(const json& value) {
  switch (value.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::boolean:
      return "a boolean";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float:
      return "a number";
    case json::value_t::string:
      return "a string";
    case json::value_t::array:
      return "an array";
    case json::value_t::object:
      return "an object";
    default:
      return "an unsupported value";
  }
}

void JsonReader::error(const std::string& pointer, std::string message) {
  out_.push_back(
      {Severity::kError, file_, 0, 0, pointer.empty() ? "/" : pointer, std::move(message)});
}

void JsonReader::warning(const std::string& pointer, std::string message) {
  out_.push_back(
      {Severity::kWarning, file_, 0, 0, pointer.empty() ? "/" : pointer, std::move(message)});
}

bool JsonReader::expect_object(const json& value, const std::string& pointer) {
  if (value.is_object()) return true;
  error(pointer, "expected an object, found " + json_type_name(value));
  return false;
}

const json* JsonReader::member(const json& object, const std::string& pointer, const char* key,
                               bool required) {
  if (!object.is_object()) return nullptr;
  auto it = object.find(key);
  if (it == object.end()) {
    if (required) error(pointer_append(pointer, key), "missing required member");
    return nullptr;
  }
  return &*it;
}

std::optional<std::string> JsonReader::string(const json& object, const std::string& pointer,
                                              const char* key, bool required) {
  const json* v = member(object, pointer, key, required);
  if (v == nullptr) return std::nullopt;
  if (!v->is_string()) {
    error(pointer_append(pointer, key), "expected a string, found " + json_type_name(*v));
    return std::nullopt;
  }
  std::string s = v->get<std::string>();
  if (s.empty() && required) {
    error(pointer_append(pointer, key), "must not be empty");
    return std::nullopt;
  }
  return s;
}

std::optional<double> JsonReader::number(const json& object, const std::string& pointer,
                                         const char* key, bool required) {
  const json* v = member(object, pointer, key, required);
  if (v == nullptr) return std::nullopt;
  if (!v->is_number()) {
    error(pointer_append(pointer, key), "expected a number, found " + json_type_name(*v));
    return std::nullopt;
  }
  const double d = v->get<double>();
  if (!std::isfinite(d)) {
    error(pointer_append(pointer, key), "expected a finite number");
    return std::nullopt;
  }
  return d;
}

std::optional<bool> JsonReader::boolean(const json& object, const std::string& pointer,
                                        const char* key, bool required) {
  const json* v = member(object, pointer, key, required);
  if (v == nullptr) return std::nullopt;
  if (!v->is_boolean()) {
    error(pointer_append(pointer, key), "expected true or false, found " + json_type_name(*v));
    return std::nullopt;
  }
  return v->get<bool>();
}

const json* JsonReader::array(const json& object, const std::string& pointer, const char* key,
                              bool required) {
  const json* v = member(object, pointer, key, required);
  if (v == nullptr) return nullptr;
  if (!v->is_array()) {
    error(pointer_append(pointer, key), "expected an array, found " + json_type_name(*v));
    return nullptr;
  }
  return v;
}

std::optional<std::vector<double>> JsonReader::numbers(const json& object,
                                                       const std::string& pointer, const char* key,
                                                       std::size_t exact, bool required) {
  const json* v = member(object, pointer, key, required);
  if (v == nullptr) return std::nullopt;
  const std::string here = pointer_append(pointer, key);
  const std::string expectation =
      exact > 0 ? "expected " + std::to_string(exact) + " numbers" : "expected an array of numbers";
  if (!v->is_array() || (exact > 0 && v->size() != exact)) {
    error(here, expectation + ", found " +
                    (v->is_array() ? std::to_string(v->size()) + " elements" : json_type_name(*v)));
    return std::nullopt;
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < v->size(); ++i) {
    const json& e = (*v)[i];
    if (!e.is_number() || !std::isfinite(e.get<double>())) {
      error(pointer_append(here, i), expectation + "; element is " + json_type_name(e));
      return std::nullopt;
    }
    out.push_back(e.get<double>());
  }
  return out;
}

std::optional<std::vector<std::string>> JsonReader::strings(const json& object,
                                                            const std::string& pointer,
                                                            const char* key, bool required) {
  const json* v = array(object, pointer, key, required);
  if (v == nullptr) return std::nullopt;
  const std::string here = pointer_append(pointer, key);
  std::vector<std::string> out;
  for (std::size_t i = 0; i < v->size(); ++i) {
    if (!(*v)[i].is_string()) {
      error(pointer_append(here, i), "expected a string, found " + json_type_name((*v)[i]));
      return std::nullopt;
    }
    out.push_back((*v)[i].get<std::string>());
  }
  return out;
}

void JsonReader::check_keys(const json& object, const std::string& pointer,
                            std::initializer_list<const char*> known) {
  if (!object.is_object()) return;
  for (auto it = object.begin(); it != object.end(); ++it) {
    const bool ok =
        std::any_of(known.begin(), known.end(), [&](const char* k) { return it.key() == k; });
    if (!ok) warning(pointer_append(pointer, it.key()), "unknown member (ignored)");
  }
}

}  // namespace tandem::common
