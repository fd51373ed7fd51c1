// xpmarl-test-env-trace: the C++ side of the Python module's equivalence test (tests/python). Builds the
// environment as xpmarl-sumo does (envDefFor), resets it with the run seed and steps it with the actions of
// ACTIONS_FILE (one line per step: speed and steering of agent 0, 1, ...), writing one JSON line per state:
// {"step", "observations": agents x 32, "rewards": agents (absent after the reset)}.
// usage: xpmarl-test-env-trace SCENARIO SEED ACTIONS_FILE
#include <fstream>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "run_session.h"

namespace {

nlohmann::json stateLine(const xpmarl::EnvStep& st, bool with_rewards) {
  nlohmann::json line{{"step", st.step}, {"observations", nlohmann::json::array()}};
  for (long i = 0; i < st.observations.rows(); ++i)
    line["observations"].push_back(
        std::vector<double>(st.observations.row(i).data(), st.observations.row(i).data() + st.observations.cols()));
  if (with_rewards) line["rewards"] = st.rewards;
  return line;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: xpmarl-test-env-trace SCENARIO SEED ACTIONS_FILE\n";
    return 2;
  }
  try {
    xpmarl::RunConfig config;
    config.scenario = argv[1];
    config.seed = std::stoull(argv[2]);
    config.agents = 0;
    config.steps = 0;
    config.controller = "rule";
    xpmarl::validateRunConfig(config);
    xpmarl::XpEnv env(xpmarl::envDefFor(config));
    std::cout << stateLine(env.reset(config.seed), false).dump() << "\n";
    std::ifstream in(argv[3]);
    std::string text;
    while (std::getline(in, text)) {
      std::istringstream row(text);
      std::vector<xpmarl::CavCommand> actions(env.agentCount());
      for (auto& a : actions) row >> a.speed >> a.steering;
      const xpmarl::EnvStep& st = env.step(actions);
      std::cout << stateLine(st, true).dump() << "\n";
      if (st.done) break;
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "xpmarl-test-env-trace: error: " << e.what() << "\n";
    return 2;
  }
}
