// The one exception family of the library: every layer throws (subclasses of) xpmarl::Error,
// and the programs catch it in main to print a clear message and exit non-zero.
#pragma once

#include <stdexcept>

namespace xpmarl {

struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace xpmarl
