#include <algorithm>
#include <cctype>
#include <istream>
#include <ostream>
#include <string>

#include "executor/services.hpp"

namespace tandem::executor {

bool TerminalGate::confirm(const std::string& button_info, const std::string& window_title) {
  out_ << "[" << window_title << "] " << button_info << " -- go on? [Y/n] " << std::flush;
  std::string line;
  if (!std::getline(in_, line)) return false;
  std::transform(line.begin(), line.end(), line.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  line.erase(
      std::remove_if(line.begin(), line.end(), [](unsigned char c) { return std::isspace(c); }),
      line.end());
  return line.empty() || line == "y" || line == "yes";
}

}  // namespace tandem::executor
