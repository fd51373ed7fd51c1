// xpmarl-bench-env: environment throughput with random actions (docs/BENCHMARKS.md).
// For each scenario, P worker processes (each with its own embedded SUMO and XpEnv) step with uniformly
// random actions for a fixed wall-clock budget; episodes that end are reset. Reported: env-steps/s and
// agent-steps/s summed over the processes.
// usage: xpmarl-bench-env [--seconds S] [--processes 1,2] [--scenarios cpm_intersection,cpm_full] [--json FILE]
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "env/xp_env.h"
#include "io/atomic_file.h"

namespace {

struct Count {
  long long steps = 0;
  double seconds = 0;
};

Count runWorker(const std::string& scenario, double seconds, std::uint64_t seed) {
  xpmarl::EnvDef def;
  def.scenario = xpmarl::loadScenario(scenario, XPMARL_SCENARIO_DIR);
  xpmarl::XpEnv env(def);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> speed(-1.0, 1.0), steer(-0.6109, 0.6109);
  std::vector<xpmarl::CavCommand> actions(env.agentCount());
  env.reset(seed);
  Count c;
  const auto t0 = std::chrono::steady_clock::now();
  while (true) {
    for (int k = 0; k < 64; ++k) {
      for (auto& a : actions) a = {speed(rng), steer(rng)};
      if (env.step(actions).done) env.reset(rng());
      ++c.steps;
    }
    c.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (c.seconds >= seconds) break;
  }
  return c;
}

// Runs `processes` workers in child processes and sums their counts (read back through pipes).
Count runParallel(const std::string& scenario, double seconds, int processes) {
  std::vector<std::pair<pid_t, int>> children;
  for (int p = 0; p < processes; ++p) {
    int fds[2];
    if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
    pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("fork failed");
    if (pid == 0) {
      close(fds[0]);
      Count c{};
      try {
        c = runWorker(scenario, seconds, 1000 + p);
      } catch (const std::exception& e) {
        std::cerr << "worker: " << e.what() << "\n";
        _exit(2);
      }
      std::string line = std::to_string(c.steps) + " " + std::to_string(c.seconds) + "\n";
      if (write(fds[1], line.data(), line.size()) < 0) _exit(3);
      _exit(0);
    }
    close(fds[1]);
    children.push_back({pid, fds[0]});
  }
  Count total;
  for (auto& [pid, fd] : children) {
    char buf[128] = {0};
    ssize_t n = read(fd, buf, sizeof buf - 1);
    close(fd);
    int status = 0;
    waitpid(pid, &status, 0);
    if (n <= 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error("a worker failed");
    std::istringstream in(buf);
    Count c;
    in >> c.steps >> c.seconds;
    total.steps += c.steps;
    total.seconds = std::max(total.seconds, c.seconds);
  }
  return total;
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string x; std::getline(in, x, ',');) out.push_back(x);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 10;
  std::vector<std::string> scenarios{"cpm_intersection", "cpm_full"};
  std::vector<std::string> processes{"1", "2"};
  std::string json_out;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--seconds" && i + 1 < argc) seconds = std::stod(argv[++i]);
    else if (a == "--processes" && i + 1 < argc) processes = split(argv[++i]);
    else if (a == "--scenarios" && i + 1 < argc) scenarios = split(argv[++i]);
    else if (a == "--json" && i + 1 < argc) json_out = argv[++i];
    else {
      std::cerr << "usage: xpmarl-bench-env [--seconds S] [--processes 1,2] [--scenarios A,B] [--json FILE]\n";
      return 2;
    }
  }
  try {
    nlohmann::json rows = nlohmann::json::array();
    std::printf("%-18s %9s %7s %14s %16s\n", "scenario", "processes", "agents", "env-steps/s", "agent-steps/s");
    for (const std::string& sc : scenarios) {
      const int agents = xpmarl::loadScenario(sc, XPMARL_SCENARIO_DIR).agents;
      for (const std::string& p : processes) {
        const Count c = runParallel(sc, seconds, std::stoi(p));
        const double rate = c.steps / c.seconds;
        std::printf("%-18s %9s %7d %14.0f %16.0f\n", sc.c_str(), p.c_str(), agents, rate, rate * agents);
        rows.push_back({{"scenario", sc}, {"processes", std::stoi(p)}, {"agents", agents}, {"env_steps", c.steps},
                        {"seconds", c.seconds}, {"env_steps_per_s", rate}, {"agent_steps_per_s", rate * agents}});
      }
    }
    if (!json_out.empty()) xpmarl::writeFileAtomically(json_out, rows.dump(2) + "\n");
  } catch (const std::exception& e) {
    std::cerr << "xpmarl-bench-env: error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
