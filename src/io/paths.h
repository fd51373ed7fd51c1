#pragma once
// Small path helpers shared by the config readers (run config, scenario files).
#include <string>

namespace xpmarl {

// The directory part of a path: "." for a bare file name, "/" for a file in the root.
std::string directoryOf(const std::string& path);

// True for an existing regular file (symlinks followed).
bool isRegularFile(const std::string& path);

}  // namespace xpmarl
