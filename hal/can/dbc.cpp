#include "hal/can/dbc.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace tandem::hal::can {

std::string_view embedded_dbc();  // dbc_embedded.cpp, generated from tandem.dbc

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r'))
    s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

bool starts_with(std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; }

bool to_number(std::string_view s, double& out) {
  const std::string text(trim(s));
  if (text.empty()) return false;
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(out);
}

bool to_int(std::string_view s, long long& out) {
  const std::string text(trim(s));
  if (text.empty()) return false;
  char* end = nullptr;
  out = std::strtoll(text.c_str(), &end, 10);
  return end == text.c_str() + text.size();
}

// " SG_ name : start|length@1+ (factor,offset) [min|max] "unit" receivers"
std::optional<std::string> parse_signal(std::string_view line, DbcSignal& s) {
  line = trim(line.substr(3));
  const std::size_t colon = line.find(':');
  if (colon == std::string_view::npos) return "a signal needs 'name : layout'";
  s.name = std::string(trim(line.substr(0, colon)));
  if (s.name.empty() || s.name.find(' ') != std::string::npos) return "a signal needs one name";
  std::string_view rest = trim(line.substr(colon + 1));
  const std::size_t bar = rest.find('|'), at = rest.find('@');
  if (bar == std::string_view::npos || at == std::string_view::npos || at < bar ||
      at + 2 >= rest.size())
    return "signal " + s.name + ": expected start|length@order sign";
  long long start = 0, length = 0;
  if (!to_int(rest.substr(0, bar), start) || !to_int(rest.substr(bar + 1, at - bar - 1), length))
    return "signal " + s.name + ": start and length must be integers";
  if (rest[at + 1] != '1')
    return "signal " + s.name + ": big-endian signals (@0) are not supported";
  if (rest[at + 2] != '+' && rest[at + 2] != '-')
    return "signal " + s.name + ": the sign must be + or -";
  if (start < 0 || length < 1 || length > 64 || start + length > 8 * 1785)
    return "signal " + s.name + ": start " + std::to_string(start) + ", length " +
           std::to_string(length) + " out of range";
  s.start = static_cast<int>(start);
  s.length = static_cast<int>(length);
  s.is_signed = rest[at + 2] == '-';
  rest = trim(rest.substr(at + 3));
  const std::size_t open = rest.find('('), comma = rest.find(','), close = rest.find(')');
  const std::size_t lo = rest.find('['),
                    sep = rest.find('|', lo == std::string_view::npos ? 0 : lo),
                    hi = rest.find(']');
  if (open != 0 || comma == std::string_view::npos || close == std::string_view::npos ||
      comma > close || lo == std::string_view::npos || sep == std::string_view::npos ||
      hi == std::string_view::npos || lo < close || sep > hi)
    return "signal " + s.name + ": expected (factor,offset) [min|max]";
  if (!to_number(rest.substr(1, comma - 1), s.factor) ||
      !to_number(rest.substr(comma + 1, close - comma - 1), s.offset) ||
      !to_number(rest.substr(lo + 1, sep - lo - 1), s.minimum) ||
      !to_number(rest.substr(sep + 1, hi - sep - 1), s.maximum))
    return "signal " + s.name + ": factor, offset, minimum and maximum must be numbers";
  if (s.factor == 0) return "signal " + s.name + ": the factor must not be 0";
  if (s.minimum > s.maximum) return "signal " + s.name + ": its minimum is above its maximum";
  rest = trim(rest.substr(hi + 1));
  if (!rest.empty() && rest.front() == '"') {
    const std::size_t end = rest.find('"', 1);
    if (end == std::string_view::npos)
      return "signal " + s.name + ": the unit's quote is not closed";
    s.unit = std::string(rest.substr(1, end - 1));
  }
  return std::nullopt;
}

// "BO_ id name: size sender"
std::optional<std::string> parse_message(std::string_view line, DbcMessage& m) {
  std::istringstream in{std::string(line.substr(3))};
  std::string id, name, sender;
  long long size = -1;
  if (!(in >> id >> name >> size >> sender) || name.size() < 2 || name.back() != ':')
    return "expected 'BO_ id name: size sender'";
  long long number = 0;
  if (!to_int(id, number) || number < 0 || number > 0xFFFFFFFFLL)
    return "the message id must be a number";
  if (size < 1 || size > 1785)
    return "message " + name + ": size " + std::to_string(size) + " out of range";
  m.id = static_cast<std::uint32_t>(number) & 0x1FFFFFFFu;
  m.name = name.substr(0, name.size() - 1);
  m.size = static_cast<int>(size);
  m.sender = sender;
  return std::nullopt;
}

std::uint64_t raw_bits(const std::vector<std::uint8_t>& bytes, std::size_t offset, int start,
                       int length) {
  std::uint64_t raw = 0;
  for (int k = 0; k < length; ++k) {
    const std::size_t bit = offset * 8 + static_cast<std::size_t>(start + k);
    if ((bytes[bit / 8] >> (bit % 8)) & 1u) raw |= std::uint64_t{1} << k;
  }
  return raw;
}

}  // namespace

const DbcSignal* DbcMessage::signal(std::string_view wanted) const {
  for (const DbcSignal& s : signals) {
    if (s.name == wanted) return &s;
  }
  return nullptr;
}

const DbcMessage* DbcCatalog::message(std::string_view wanted) const {
  for (const DbcMessage& m : messages) {
    if (m.name == wanted) return &m;
  }
  return nullptr;
}

DbcParse parse_dbc(std::string_view text) {
  DbcParse out;
  DbcCatalog catalog;
  int line_number = 0;
  bool in_ns = false;
  std::size_t at = 0;
  while (at <= text.size()) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    const std::string_view raw = text.substr(at, end - at);
    at = end + 1;
    ++line_number;
    const std::string_view line = trim(raw);
    const auto error = [&](const std::string& message) {
      out.errors.push_back("line " + std::to_string(line_number) + ": " + message);
    };
    if (line.empty()) {
      in_ns = false;
      continue;
    }
    if (in_ns && raw.size() > line.size() && (raw[0] == ' ' || raw[0] == '\t')) continue;
    in_ns = false;
    if (starts_with(line, "VERSION") || starts_with(line, "BS_:") || starts_with(line, "BU_:") ||
        starts_with(line, "CM_")) {
      continue;
    }
    if (starts_with(line, "NS_")) {
      in_ns = true;
      continue;
    }
    if (starts_with(line, "BO_ ")) {
      DbcMessage m;
      if (auto e = parse_message(line, m)) {
        error(*e);
        continue;
      }
      if (catalog.message(m.name)) error("message " + m.name + " is defined twice");
      catalog.messages.push_back(std::move(m));
      continue;
    }
    if (starts_with(line, "SG_ ")) {
      if (catalog.messages.empty()) {
        error("a signal before any message");
        continue;
      }
      DbcSignal s;
      if (auto e = parse_signal(line, s)) {
        error(*e);
        continue;
      }
      DbcMessage& m = catalog.messages.back();
      if (s.start + s.length > 8 * m.size)
        error("signal " + s.name + " ends past the " + std::to_string(m.size) + " bytes of " +
              m.name);
      if (m.signal(s.name)) error("signal " + s.name + " is defined twice in " + m.name);
      m.signals.push_back(std::move(s));
      continue;
    }
    error("not a line of the DBC subset tandem reads: '" + std::string(line.substr(0, 40)) + "'");
  }
  if (out.errors.empty()) out.catalog = std::move(catalog);
  return out;
}

std::string_view protocol_text() { return embedded_dbc(); }

const DbcCatalog& protocol() {
  static const DbcCatalog catalog = [] {
    DbcParse parsed = parse_dbc(embedded_dbc());
    if (!parsed.catalog)
      throw std::logic_error("hal/can/tandem.dbc as built in: " + parsed.errors.front());
    return std::move(*parsed.catalog);
  }();
  return catalog;
}

std::optional<std::string> pack_signal(const DbcSignal& s, double value,
                                       std::vector<std::uint8_t>& bytes, std::size_t offset) {
  if (!std::isfinite(value)) return "signal " + s.name + ": not a finite number";
  // Half a step of slack: a value that rounds into the range is in it.
  const double slack = std::abs(s.factor) / 2;
  if (value < s.minimum - slack || value > s.maximum + slack) {
    std::ostringstream m;
    m << "signal " << s.name << " = " << value << " is outside [" << s.minimum << ", " << s.maximum
      << "]";
    return m.str();
  }
  const double scaled = std::round((value - s.offset) / s.factor);
  const double lowest = s.is_signed ? -std::ldexp(1.0, s.length - 1) : 0.0;
  const double highest =
      s.is_signed ? std::ldexp(1.0, s.length - 1) - 1 : std::ldexp(1.0, s.length) - 1;
  if (scaled < lowest || scaled > highest) return "signal " + s.name + ": does not fit its bits";
  const std::size_t end_bit = offset * 8 + static_cast<std::size_t>(s.start + s.length);
  if (bytes.size() * 8 < end_bit) bytes.resize((end_bit + 7) / 8, 0);
  const auto raw = static_cast<std::uint64_t>(static_cast<std::int64_t>(scaled));
  for (int k = 0; k < s.length; ++k) {
    const std::size_t bit = offset * 8 + static_cast<std::size_t>(s.start + k);
    const auto mask = static_cast<std::uint8_t>(1u << (bit % 8));
    if ((raw >> k) & 1u) {
      bytes[bit / 8] = static_cast<std::uint8_t>(bytes[bit / 8] | mask);
    } else {
      bytes[bit / 8] = static_cast<std::uint8_t>(bytes[bit / 8] & ~mask);
    }
  }
  return std::nullopt;
}

std::optional<double> unpack_signal(const DbcSignal& s, const std::vector<std::uint8_t>& bytes,
                                    std::size_t offset) {
  const std::size_t end_bit = offset * 8 + static_cast<std::size_t>(s.start + s.length);
  if (bytes.size() * 8 < end_bit) return std::nullopt;
  std::uint64_t raw = raw_bits(bytes, offset, s.start, s.length);
  double value = 0;
  if (s.is_signed && s.length < 64 && ((raw >> (s.length - 1)) & 1u)) {
    value = static_cast<double>(static_cast<std::int64_t>(raw) -
                                static_cast<std::int64_t>(std::uint64_t{1} << s.length));
  } else if (s.is_signed) {
    value = static_cast<double>(static_cast<std::int64_t>(raw));
  } else {
    value = static_cast<double>(raw);
  }
  return value * s.factor + s.offset;
}

std::optional<std::string> pack(const DbcMessage& message, const SignalValues& values,
                                std::vector<std::uint8_t>& bytes) {
  if (bytes.size() < static_cast<std::size_t>(message.size))
    bytes.resize(static_cast<std::size_t>(message.size), 0);
  for (const auto& [name, value] : values) {
    const DbcSignal* s = message.signal(name);
    if (s == nullptr) return message.name + " has no signal " + name;
    if (auto e = pack_signal(*s, value, bytes)) return message.name + ": " + *e;
  }
  return std::nullopt;
}

SignalValues unpack(const DbcMessage& message, const std::vector<std::uint8_t>& bytes,
                    std::size_t offset) {
  SignalValues out;
  for (const DbcSignal& s : message.signals) {
    if (auto v = unpack_signal(s, bytes, offset)) out[s.name] = *v;
  }
  return out;
}

}  // namespace tandem::hal::can
