#include "eval_figures.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "io/atomic_file.h"
#include "run_values.h"

namespace xpmarl {
namespace {

namespace fs = std::filesystem;

// Debian's interpreter, the one python3-matplotlib is installed for (not whatever python3 is first on PATH).
constexpr const char* kPython = "/usr/bin/python3";

// Runs the plot script with args; returns its exit status and, in `message`, the last line it wrote on stderr.
int runPlotScript(const std::vector<std::string>& args, std::string& message) {
  int fds[2];
  if (::pipe(fds) != 0) throw Error("cannot run the plot script (pipe failed)");
  std::vector<std::string> argv_text{kPython, XPMARL_PLOT_SCRIPT};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw Error("cannot run the plot script (fork failed)");
  if (pid == 0) {
    ::dup2(fds[1], 2);
    ::close(fds[0]);
    ::close(fds[1]);
    ::execv(kPython, argv.data());
    static const char msg[] = "cannot execute /usr/bin/python3\n";
    if (::write(2, msg, sizeof msg - 1) < 0) ::_exit(127);
    ::_exit(127);
  }
  ::close(fds[1]);
  std::string err;
  char buf[4096];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;) err.append(buf, static_cast<std::size_t>(n));
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  while (!err.empty() && err.back() == '\n') err.pop_back();
  const std::size_t nl = err.rfind('\n');
  message = nl == std::string::npos ? err : err.substr(nl + 1);
  if (message.empty()) message = "the plot script " XPMARL_PLOT_SCRIPT " failed";
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

}  // namespace

std::string figuresProblem(const std::string& reference_medians) {
  // The script checks the reference medians against the metric table: a medians file with the table and no models.
  std::string scratch = (fs::temp_directory_path() / "xpmarl-eval-table-XXXXXX").string();
  const int fd = ::mkstemp(scratch.data());
  if (fd < 0) throw Error("cannot create a temporary file '" + scratch + "'");
  ::close(fd);
  writeFileAtomically(scratch, nlohmann::json{{"metrics", runValueDefsJson()}, {"models", nlohmann::json::array()}}.dump());
  std::vector<std::string> args{"--check", "--medians", scratch};
  if (!reference_medians.empty()) args.insert(args.end(), {"--reference-medians", reference_medians});
  std::string message;
  const int status = runPlotScript(args, message);
  fs::remove(scratch);
  return status == 0 ? "" : message;
}

void drawFigures(const std::string& runs_csv, const std::string& report_json, const std::string& dir,
                 const std::string& reference_medians) {
  std::vector<std::string> args{"--runs", runs_csv, "--medians", report_json, "--out", dir};
  if (!reference_medians.empty()) args.insert(args.end(), {"--reference-medians", reference_medians});
  std::string message;
  if (runPlotScript(args, message) != 0) throw Error("--figures: " + message);
}

}  // namespace xpmarl
