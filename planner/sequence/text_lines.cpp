#include "planner/sequence/text_lines.hpp"

#include <cstdint>

namespace tandem::planner {
namespace {

// Decodes one UTF-8 sequence at `s[i]`; returns its length, or 0 if malformed.
std::size_t decode_utf8(std::string_view s, std::size_t i, std::uint32_t& cp) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char b0 = byte(i);
  std::size_t len = 0;
  if (b0 < 0x80) {
    cp = b0;
    return 1;
  } else if ((b0 & 0xE0) == 0xC0) {
    len = 2;
    cp = b0 & 0x1F;
  } else if ((b0 & 0xF0) == 0xE0) {
    len = 3;
    cp = b0 & 0x0F;
  } else if ((b0 & 0xF8) == 0xF0) {
    len = 4;
    cp = b0 & 0x07;
  } else {
    return 0;
  }
  if (i + len > s.size()) return 0;
  for (std::size_t k = 1; k < len; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (byte(i + k) & 0x3F);
  }
  // Overlong encodings, surrogates and out-of-range code points are malformed.
  static constexpr std::uint32_t kMin[] = {0, 0, 0x80, 0x800, 0x10000};
  if (cp < kMin[len] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
  return len;
}

// The ASCII replacement of `cp`: nullptr keeps it, "" drops it.
const char* fold(std::uint32_t cp) {
  // Control characters (a NUL in a model's reply) read as spaces, so that a sequence
  // prints as it was read.
  if ((cp < 0x20 && cp != '\n' && cp != '\r') || cp == 0x7F) return " ";
  switch (cp) {
    case '\t':
      return " ";
    case 0x00A0:
    case 0x202F:
    case 0x205F:
    case 0x3000:
      return " ";
    case 0x200B:
    case 0x200C:
    case 0x200D:
    case 0x2060:
    case 0xFEFF:
      return "";
    case 0x2018:
    case 0x2019:
    case 0x201A:
    case 0x201B:
    case 0x2032:
      return "'";
    case 0x201C:
    case 0x201D:
    case 0x201E:
    case 0x201F:
    case 0x2033:
      return "\"";
    case 0x2212:
      return "-";
    case 0x2227:
      return "&&";
    case 0x2228:
      return "||";
    case 0x00AC:
      return "!";
    case 0x2260:
      return "!=";
    default:
      break;
  }
  if (cp >= 0x2000 && cp <= 0x200A) return " ";
  if (cp >= 0x2010 && cp <= 0x2015) return "-";
  return nullptr;
}

void append_utf8(std::uint32_t cp, std::string& out) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

TextLine fold_line(std::string_view raw, int number) {
  TextLine line;
  line.number = number;
  int column = 1;
  for (std::size_t i = 0; i < raw.size(); ++column) {
    std::uint32_t cp = 0;
    const std::size_t len = decode_utf8(raw, i, cp);
    if (len == 0) {
      if (line.invalid_utf8_column == 0) line.invalid_utf8_column = column;
      cp = 0xFFFD;
      i += 1;
    } else {
      i += len;
    }
    std::string piece;
    if (cp >= 0xFF01 && cp <= 0xFF5E) {
      piece = static_cast<char>(cp - 0xFEE0);  // full-width ASCII forms
    } else if (const char* folded = fold(cp)) {
      piece = folded;
    } else {
      append_utf8(cp, piece);
    }
    for (char c : piece) {
      line.text += c;
      line.columns.push_back(column);
    }
  }
  return line;
}

}  // namespace

int TextLine::column_at(std::size_t i) const {
  if (i < columns.size()) return columns[i];
  return columns.empty() ? 1 : columns.back() + 1;
}

std::vector<TextLine> split_and_fold_lines(std::string_view text) {
  std::vector<TextLine> lines;
  std::size_t start = 0;
  int number = 1;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    if (i == text.size() || text[i] == '\n' || text[i] == '\r') {
      if (i == text.size() && start == i && !lines.empty()) break;  // no empty last line
      lines.push_back(fold_line(text.substr(start, i - start), number++));
      if (i < text.size() && text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      start = i + 1;
    }
  }
  return lines;
}

}  // namespace tandem::planner
