#include "core/error.h"

#include <sstream>

namespace xpmarl {
namespace {

std::string joinLines(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += (out.empty() ? "" : "\n") + l;
  return out;
}

}  // namespace

std::string oneLine(const std::string& text) {
  std::string out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const std::size_t a = line.find_first_not_of(" \t\r");
    if (a == std::string::npos) continue;
    out += (out.empty() ? "" : "; ") + line.substr(a, line.find_last_not_of(" \t\r") - a + 1);
  }
  return out;
}

ConfigError::ConfigError(std::vector<std::string> p) : Error(joinLines(p)), problems(std::move(p)) {}

}  // namespace xpmarl
