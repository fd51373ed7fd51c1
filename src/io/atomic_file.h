#pragma once
// Writes a whole file so that readers never see half of it: to a temporary file beside it, then rename.
#include <string>

namespace xpmarl {

// Throws Error naming the path if the file cannot be written.
void writeFileAtomically(const std::string& path, const std::string& content);

}  // namespace xpmarl
