#pragma once
// Running the built xpmarl-train from tests: the helpers every training test shares.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace xpmarl::test {

inline const std::string kTrain = XPMARL_BINARY_DIR "/xpmarl-train";

inline std::string readFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// `xpmarl-train ARGS` (ARGS as shell words) to its end, stdout and stderr into `log`; the exit code (-1: killed).
inline int runTrain(const std::string& args, const std::filesystem::path& log) {
  const int rc = std::system((kTrain + " " + args + " > '" + log.string() + "' 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

// Starts argv[0] with argv (stdout and stderr into `log`), searched on PATH; returns its pid.
inline pid_t startProgram(std::vector<std::string> argv, const std::filesystem::path& log) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    std::vector<char*> args;
    for (std::string& a : argv) args.push_back(a.data());
    args.push_back(nullptr);
    ::execvp(args[0], args.data());
    ::_exit(127);
  }
  return pid;
}

// train.csv without its 4 timing columns (rollout_seconds, update_seconds, seconds, frames_per_second).
inline std::vector<std::string> learningColumns(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  std::vector<std::string> rows;
  for (std::string line; std::getline(in, line);) {
    std::size_t cut = line.size();
    for (int k = 0; k < 4 && cut != std::string::npos; ++k) cut = line.rfind(',', cut - 1);
    rows.push_back(line.substr(0, cut));
  }
  return rows;
}

}  // namespace xpmarl::test
