#include "eval_jobs.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include "core/error.h"
#include "io/atomic_file.h"
#include "io/paths.h"
#include "io/progress.h"
#include "run_session.h"

namespace xpmarl {
namespace {

namespace fs = std::filesystem;

std::string runFileName(std::size_t model, int seed) {
  return "run-" + std::to_string(model) + "-" + std::to_string(seed) + ".json";
}

nlohmann::json readJson(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error("cannot read '" + path + "'");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw Error("'" + path + "': not valid JSON (" + e.what() + ")");
  }
}

// A private scratch directory, removed with everything in it.
struct ScratchDir {
  ScratchDir() {
    std::string pattern = (fs::temp_directory_path() / "xpmarl-eval-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) throw Error("cannot create a temporary directory '" + pattern + "'");
    path = pattern;
  }
  ~ScratchDir() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
  std::string path;
};

// The worker processes; any still running when this goes (an error) are killed and reaped.
struct Workers {
  ~Workers() {
    for (pid_t pid : running)
      if (pid > 0) ::kill(pid, SIGKILL);
    for (pid_t pid : running)
      if (pid > 0) ::waitpid(pid, nullptr, 0);
  }
  std::vector<pid_t> running;  // 0 once reaped
};

int finishedRuns(const std::string& dir) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("run-", 0) == 0 && name.size() > 5 && name.compare(name.size() - 5, 5, ".json") == 0) ++n;
  }
  return n;
}

// The recorded steps of one run (all runs of a protocol have the same), for the progress line's rate.
int stepsPerRun(const EvalProtocol& p) {
  RunConfig c = runConfigFor(p, p.models.front(), 0);
  resolveScenario(c);
  return c.steps;
}

std::string programPath() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw Error("cannot find this program's executable (/proc/self/exe): " + ec.message());
  return self.string();
}

}  // namespace

std::vector<std::vector<EvalRun>> runEvaluation(const EvalProtocol& p, const EvalRunner& runner, int jobs,
                                                std::ostream* progress) {
  const int total = static_cast<int>(p.models.size()) * p.runs;
  ProgressDef def;
  def.what = "runs";
  def.total = total;
  def.rate_unit = "steps";
  def.rate_per_item = stepsPerRun(p);
  std::vector<std::vector<EvalRun>> results(p.models.size());
  jobs = std::max(1, std::min(jobs, total));
  if (jobs == 1) {
    ProgressLine line(progress, def);
    int done = 0;
    for (std::size_t m = 0; m < p.models.size(); ++m)
      for (int seed = 0; seed < p.runs; ++seed) {
        results[m].push_back(runner.run(static_cast<int>(m), static_cast<std::uint64_t>(seed)));
        line.update(++done, p.models[m].label);
      }
    line.finish(done);
    return results;
  }

  const ScratchDir dir;
  const std::string program = programPath();
  Workers workers;
  for (int k = 0; k < jobs; ++k) {
    const std::string spec = dir.path + "/worker-" + std::to_string(k) + ".json";
    writeFileAtomically(spec, nlohmann::json{{"protocol", toJson(p)}, {"worker", k}, {"workers", jobs}}.dump());
    const pid_t pid = ::fork();
    if (pid < 0) throw Error("cannot start an evaluation worker (fork failed)");
    if (pid == 0) {
      ::execl(program.c_str(), program.c_str(), "--run-jobs", spec.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    workers.running.push_back(pid);
  }
  ProgressLine line(progress, def);
  for (int left = jobs; left > 0;) {
    for (int k = 0; k < jobs; ++k) {
      pid_t& pid = workers.running[static_cast<std::size_t>(k)];
      int status = 0;
      if (pid == 0 || ::waitpid(pid, &status, WNOHANG) != pid) continue;
      pid = 0;
      --left;
      if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        throw Error("evaluation worker " + std::to_string(k + 1) + " of " + std::to_string(jobs) +
                    (WIFSIGNALED(status) ? " was killed by signal " + std::to_string(WTERMSIG(status))
                                         : " failed with exit status " + std::to_string(WEXITSTATUS(status))) +
                    " (its messages are above)");
    }
    line.update(finishedRuns(dir.path));
    if (left > 0) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  for (std::size_t m = 0; m < p.models.size(); ++m)
    for (int seed = 0; seed < p.runs; ++seed) {
      const std::string path = dir.path + "/" + runFileName(m, seed);
      try {
        results[m].push_back(evalRunFromJson(readJson(path)));
      } catch (const Error& e) {
        throw Error("'" + path + "': " + e.what());
      }
    }
  line.finish(total);
  return results;
}

int runEvaluationWorker(const std::string& spec_path) {
  const nlohmann::json spec = readJson(spec_path);
  const EvalProtocol p = evalProtocolFromJson(spec.at("protocol"));
  const int worker = spec.at("worker").get<int>(), workers = spec.at("workers").get<int>();
  const std::string dir = directoryOf(spec_path);
  const EvalRunner runner(p);
  int index = 0;
  for (std::size_t m = 0; m < p.models.size(); ++m)
    for (int seed = 0; seed < p.runs; ++seed, ++index) {
      if (index % workers != worker) continue;
      const EvalRun r = runner.run(static_cast<int>(m), static_cast<std::uint64_t>(seed));
      writeFileAtomically(dir + "/" + runFileName(m, seed), toJson(r).dump());
    }
  return 0;
}

}  // namespace xpmarl
