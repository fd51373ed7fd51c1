#pragma once
// Integer values of command-line options, for the programs that parse their own arguments.
#include <string>

namespace xpmarl {

// `value` as an integer in [min, 1e9); otherwise throws Error "FLAG: expected an integer >= MIN, got 'VALUE'".
int parseOptionInt(const std::string& flag, const std::string& value, int min);

}  // namespace xpmarl
