#include "scenario_pool.h"

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "io/atomic_file.h"

namespace xpmarl {
namespace {

namespace fs = std::filesystem;

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string lastLine(const fs::path& file) {
  std::ifstream in(file);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;  // xpmarl-generate's error is its last line
  return last;
}

}  // namespace

void expandPools(TrainConfig& config, const std::string& run_dir, std::ostream* log) {
  if (config.pools.empty()) return;
  const fs::path root = fs::absolute(fs::path(run_dir) / "pools");
  fs::create_directories(root);
  nlohmann::json record = nlohmann::json::array();
  for (std::size_t p = 0; p < config.pools.size(); ++p) {
    const ScenarioPool& pool = config.pools[p];
    for (int k = 0; k < pool.count; ++k) {
      const std::uint64_t seed = pool.seed + static_cast<std::uint64_t>(k);
      const std::string name = pool.type + "_s" + std::to_string(seed);
      const fs::path dir = root / name, scenario = dir / (pool.type + ".json");
      if (!fs::exists(scenario)) {
        const fs::path tmp = root / (name + ".partial");
        fs::remove_all(tmp);
        const fs::path err = root / (name + ".log");
        std::ostringstream cmd;
        cmd << quoted(XPMARL_GENERATE) << " --type " << pool.type << " --out " << quoted(tmp.string()) << " --seed "
            << seed << " --agents " << pool.agents << " --size " << pool.size << " --steps " << pool.episode_steps
            << " --vehicles-per-hour 0 > " << quoted(err.string()) << " 2>&1";
        if (log) *log << "generating training network " << name << " (pool " << p << ")\n";
        const int rc = std::system(cmd.str().c_str());
        if (!WIFEXITED(rc) || WEXITSTATUS(rc) != 0) {
          const std::string why = lastLine(err);
          fs::remove_all(tmp);
          fs::remove(err);
          throw Error("training pool " + std::to_string(p) + " (" + pool.type + ", seed " + std::to_string(seed) +
                      "): xpmarl-generate failed: " + why);
        }
        fs::remove(err);
        fs::rename(tmp, dir);
      }
      TrainScenario s;
      s.scenario = scenario.string();
      s.weight = pool.weight / pool.count;
      s.agents = pool.agents;
      s.background_min = pool.background_min;
      s.background_max = pool.background_max;
      s.background_warmup = pool.background_warmup;
      s.episode_steps = pool.episode_steps;
      config.scenarios.push_back(s);
      record.push_back({{"pool", p}, {"type", pool.type}, {"seed", seed}, {"scenario", s.scenario}});
    }
  }
  nlohmann::json specs = toJson(config)["pools"];
  writeFileAtomically((root / "pools.json").string(),
                      nlohmann::json{{"pools", specs}, {"networks", record}}.dump(2) + "\n");
  config.pools.clear();
}

}  // namespace xpmarl
