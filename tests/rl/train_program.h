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

// train.csv's cells, row by row (the header first), without its 4 timing columns (rollout_seconds,
// update_seconds, seconds, frames_per_second), found by name.
inline std::vector<std::vector<std::string>> learningCells(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  std::vector<std::vector<std::string>> rows;
  std::vector<bool> timing;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    if (timing.empty())
      for (const std::string& c : cells)
        timing.push_back(c == "rollout_seconds" || c == "update_seconds" || c == "seconds" || c == "frames_per_second");
    std::vector<std::string> kept;
    for (std::size_t i = 0; i < cells.size(); ++i)
      if (i >= timing.size() || !timing[i]) kept.push_back(cells[i]);
    rows.push_back(kept);
  }
  return rows;
}

// The same rows joined again with commas.
inline std::vector<std::string> learningColumns(const std::filesystem::path& csv) {
  std::vector<std::string> rows;
  for (const auto& cells : learningCells(csv)) {
    std::string row;
    for (std::size_t i = 0; i < cells.size(); ++i) row += (i ? "," : "") + cells[i];
    rows.push_back(row);
  }
  return rows;
}

}  // namespace xpmarl::test
