#include "core/error.h"

namespace xpmarl {
namespace {

std::string joinLines(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += (out.empty() ? "" : "\n") + l;
  return out;
}

}  // namespace

ConfigError::ConfigError(std::vector<std::string> p) : Error(joinLines(p)), problems(std::move(p)) {}

}  // namespace xpmarl
