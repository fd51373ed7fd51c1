// xpmarl-bench-env: environment throughput with random actions (docs/BENCHMARKS.md).
// For each scenario, P worker processes (each with its own embedded SUMO and XpEnv) step with uniformly
// random actions for a fixed wall-clock budget; episodes that end are reset. Reported: env-steps/s and
// agent-steps/s summed over the processes.
// usage: xpmarl-bench-env [--seconds S] [--processes 1,2] [--scenario cpm_intersection,cpm_full]
//                         [--metrics-output FILE]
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

#include "cli.h"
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

int benchmark(int argc, char** argv) {
  double seconds = 10;
  std::vector<std::string> scenarios{"cpm_intersection", "cpm_full"};
  std::vector<int> processes{1, 2};
  std::string metrics_output;
  CLI::App app("Environment throughput: XpEnv steps with uniformly random actions for a wall-clock budget, in 1 "
               "or more processes (one embedded SUMO each); env-steps/s and agent-steps/s summed over them.",
               "xpmarl-bench-env");
  xpmarl::configureApp(app);
  app.add_option("--seconds", seconds, "wall-clock budget per measurement")
      ->type_name("S")
      ->transform(xpmarl::numberAbove(0));
  app.add_option("--processes", processes, "process counts to measure, comma-separated")
      ->type_name("N,...")
      ->delimiter(',')
      ->transform(xpmarl::integerAtLeast(1));
  app.add_option("--scenario", scenarios, "scenarios to measure (names or files), comma-separated or repeated")
      ->type_name("NAME,...")
      ->delimiter(',');
  app.add_option("--metrics-output", metrics_output, "the rows as JSON")
      ->type_name("FILE")
      ->check(xpmarl::outputFile());
  if (!xpmarl::parseArguments(app, argc, argv, std::cout)) return 0;
  // Every scenario is loaded (and so checked) before the first measurement.
  std::vector<int> agents;
  for (const std::string& sc : scenarios) agents.push_back(xpmarl::loadScenario(sc, XPMARL_SCENARIO_DIR).agents);

  nlohmann::json rows = nlohmann::json::array();
  std::printf("%-18s %9s %7s %14s %16s\n", "scenario", "processes", "agents", "env-steps/s", "agent-steps/s");
  for (std::size_t s = 0; s < scenarios.size(); ++s) {
    for (int p : processes) {
      const Count c = runParallel(scenarios[s], seconds, p);
      const double rate = c.steps / c.seconds;
      std::printf("%-18s %9d %7d %14.0f %16.0f\n", scenarios[s].c_str(), p, agents[s], rate, rate * agents[s]);
      rows.push_back({{"scenario", scenarios[s]}, {"processes", p}, {"agents", agents[s]}, {"env_steps", c.steps},
                      {"seconds", c.seconds}, {"env_steps_per_s", rate}, {"agent_steps_per_s", rate * agents[s]}});
    }
  }
  if (!metrics_output.empty()) xpmarl::writeFileAtomically(metrics_output, rows.dump(2) + "\n");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return xpmarl::runProgram("xpmarl-bench-env", [&] { return benchmark(argc, argv); });
}
