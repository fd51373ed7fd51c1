#pragma once
// Small path helpers shared by the config readers and the command lines: what a path is, and whether a
// program can read (or write) it. The checks run before any work starts, so that a bad path is reported
// with the other problems instead of ending a run half-way.
#include <string>
#include <vector>

namespace xpmarl {

// The directory part of a path: "." for a bare file name, "/" for a file in the root.
std::string directoryOf(const std::string& path);

// True for an existing regular file (symlinks followed).
bool isRegularFile(const std::string& path);

// Why `path` cannot serve as an input file (it must exist, be a readable regular file and hold something),
// e.g. "No such file or directory", "the file is empty"; "" if it can.
std::string inputFileProblem(const std::string& path);
// Why `path` cannot be written as an output file (its directory must exist and be writable, and the path
// must not be a directory), e.g. "directory 'out' does not exist"; "" if it can.
std::string outputFileProblem(const std::string& path);

// Append "WHAT 'PATH': <problem>" to problems if there is one.
void checkReadableFile(const std::string& what, const std::string& path, std::vector<std::string>& problems);
void checkOutputFile(const std::string& what, const std::string& path, std::vector<std::string>& problems);

}  // namespace xpmarl
