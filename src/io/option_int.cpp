#include "io/option_int.h"

#include "geometry/error.h"

namespace xpmarl {

int parseOptionInt(const std::string& flag, const std::string& value, int min) {
  try {
    std::size_t used = 0;
    const long x = std::stol(value, &used);
    if (used == value.size() && x >= min && x < 1'000'000'000) return static_cast<int>(x);
  } catch (const std::exception&) {
  }
  throw Error(flag + ": expected an integer >= " + std::to_string(min) + ", got '" + value + "'");
}

}  // namespace xpmarl
