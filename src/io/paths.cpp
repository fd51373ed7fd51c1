#include "io/paths.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace xpmarl {

std::string directoryOf(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  return slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
}

bool isRegularFile(const std::string& path) {
  struct stat st{};
  return stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

std::string inputFileProblem(const std::string& path) {
  struct stat st{};
  if (stat(path.c_str(), &st) != 0) return std::strerror(errno);
  if (!S_ISREG(st.st_mode)) return "not a regular file";
  if (access(path.c_str(), R_OK) != 0) return "not readable";
  if (st.st_size == 0) return "the file is empty";
  return "";
}

std::string outputFileProblem(const std::string& path) {
  struct stat st{};
  const std::string dir = directoryOf(path);
  if (stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) return "is a directory";
  if (stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) return "directory '" + dir + "' does not exist";
  if (access(dir.c_str(), W_OK) != 0 || (isRegularFile(path) && access(path.c_str(), W_OK) != 0))
    return "not writable";
  return "";
}

void checkReadableFile(const std::string& what, const std::string& path, std::vector<std::string>& problems) {
  const std::string p = inputFileProblem(path);
  if (!p.empty()) problems.push_back(what + " '" + path + "': " + p);
}

void checkOutputFile(const std::string& what, const std::string& path, std::vector<std::string>& problems) {
  const std::string p = outputFileProblem(path);
  if (!p.empty()) problems.push_back(what + " '" + path + "': " + p);
}

}  // namespace xpmarl
