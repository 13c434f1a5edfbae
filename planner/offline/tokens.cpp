#include "planner/offline/tokens.hpp"

#include <cctype>

namespace tandem::planner::offline {
namespace {

bool ends_with(const std::string& w, std::string_view s) {
  return w.size() > s.size() && w.compare(w.size() - s.size(), s.size(), s) == 0;
}

// A word with an apostrophe in it, as the words it stands for.
std::vector<std::string> spell_out(const std::string& w) {
  const std::size_t at = w.find('\'');
  if (at == std::string::npos) return {w};
  const std::string head = w.substr(0, at);
  const std::string tail = w.substr(at + 1);
  if (tail == "t" && ends_with(head, "n")) {
    const std::string base = head.substr(0, head.size() - 1);
    if (base == "wo") return {"will", "not"};
    if (base == "ca") return {"can", "not"};
    return {base, "not"};
  }
  if (tail == "s") {
    if (head == "let") return {"let", "us"};
    if (head == "it" || head == "that" || head == "there" || head == "here") return {head, "is"};
    return {head};  // possessive: "the truck's bed"
  }
  if (tail == "d") return {head, "would"};
  if (tail == "ll") return {head, "will"};
  if (tail == "re") return {head, "are"};
  if (tail == "ve") return {head, "have"};
  if (tail == "m") return {head, "am"};
  return {head, tail};
}

}  // namespace

std::vector<Token> tokenize(std::string_view instruction) {
  std::vector<Token> out;
  std::string word;
  const auto flush = [&] {
    while (!word.empty() && word.back() == '\'') word.pop_back();
    if (!word.empty()) {
      for (std::string& w : spell_out(word)) {
        if (!w.empty()) out.push_back({std::move(w), false});
      }
    }
    word.clear();
  };
  for (std::size_t i = 0; i < instruction.size(); ++i) {
    const auto c = static_cast<unsigned char>(instruction[i]);
    // U+2019 (right single quotation mark) is the apostrophe word processors write.
    const bool curly = c == 0xE2 && i + 2 < instruction.size() &&
                       static_cast<unsigned char>(instruction[i + 1]) == 0x80 &&
                       static_cast<unsigned char>(instruction[i + 2]) == 0x99;
    const bool minus = c == '-' && word.empty() && i + 1 < instruction.size() &&
                       std::isdigit(static_cast<unsigned char>(instruction[i + 1]));
    // "2.5 buckets": one number, refused by name, not a sentence ending after 2.
    const bool decimal_point =
        c == '.' && !word.empty() && std::isdigit(static_cast<unsigned char>(word.back())) &&
        i + 1 < instruction.size() && std::isdigit(static_cast<unsigned char>(instruction[i + 1]));
    if (minus) {
      word += '-';  // "-2 buckets": a negative count, refused by name, not read as 2
    } else if (decimal_point) {
      word += '.';
    } else if (c < 0x80 && std::isalnum(c)) {
      word += static_cast<char>(std::tolower(c));
    } else if ((c == '\'' || curly) && !word.empty()) {
      word += '\'';
      if (curly) i += 2;
    } else {
      flush();
      if (c == '.' || c == ',' || c == ';' || c == ':' || c == '!' || c == '?')
        out.push_back({std::string(1, static_cast<char>(c)), true});
    }
  }
  flush();
  return out;
}

}  // namespace tandem::planner::offline
