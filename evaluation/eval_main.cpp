// xpmarl-eval: the paper's evaluation protocol (SPEC §6.2, §8) for one or more models.
// Each model runs `--runs` independent episodes of the testing scenario (default cpm_full: 15 agents, 1,199
// recorded steps of a 1,200-step episode, colliding agents re-spawned), seeds 0..runs-1. Per metric, the
// single largest and smallest run are dropped and the median (and mean) of the rest is reported.
// usage: xpmarl-eval --model rule --model m1:models/m1.pt [--model m2:models/m2.pt] [--runs 32]
//                    [--scenario cpm_full] [--background N] [--sample-actions] [--stale-respawn-observation]
//                    [--json FILE] [--markdown FILE]
// --sample-actions draws the learned models' actions from their distributions (seeded per run) instead of
// the mode; the reference's evaluation may have sampled (SPEC §7.1), so both are worth reporting.
// --stale-respawn-observation uses the reference's step order (SPEC §9.2) for every model.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/atomic_file.h"
#include "io/option_int.h"
#include "learned_controllers.h"
#include "rule_based_controller.h"
#include "run_session.h"

namespace {

struct ModelSpec {
  std::string controller;  // rule, m1..m5
  std::string policy;      // for m1..m5: a file or "random"
  std::string label() const { return policy.empty() ? controller : controller + ":" + policy; }
};

std::unique_ptr<xpmarl::Controller> makeController(const ModelSpec& m, std::uint64_t seed, bool sample) {
  if (m.controller == "rule") return std::make_unique<xpmarl::RuleBasedController>();
  xpmarl::LearnedControllerDef def;
  def.variant = xpmarl::parseModelVariant(m.controller);
  def.policy = m.policy;
  def.seed = seed;
  def.sample_actions = sample;
  return std::make_unique<xpmarl::LearnedController>(def);
}

// SPEC §6.2: drop the single max and min, then the median of the rest.
struct Stat {
  double median = 0, mean = 0;
};
Stat trimmed(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  if (v.size() > 2) v = std::vector<double>(v.begin() + 1, v.end() - 1);
  Stat s;
  if (v.empty()) return s;
  const std::size_t n = v.size();
  s.median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  for (double x : v) s.mean += x / static_cast<double>(n);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<ModelSpec> models;
  int runs = 32, background = 0;
  bool sample = false, stale = false;
  std::string scenario = "cpm_full", json_out, md_out;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw xpmarl::Error("option '" + a + "' needs a value");
        return argv[++i];
      };
      if (a == "--model") {
        const std::string v = value();
        const std::size_t colon = v.find(':');
        models.push_back({v.substr(0, colon), colon == std::string::npos ? "" : v.substr(colon + 1)});
      } else if (a == "--runs") {
        runs = xpmarl::parseOptionInt(a, value(), 0);
      } else if (a == "--background") {
        background = xpmarl::parseOptionInt(a, value(), 0);
      } else if (a == "--sample-actions") {
        sample = true;
      } else if (a == "--stale-respawn-observation") {
        stale = true;
      } else if (a == "--scenario") {
        scenario = value();
      } else if (a == "--json") {
        json_out = value();
      } else if (a == "--markdown") {
        md_out = value();
      } else {
        throw xpmarl::Error("unknown option '" + a + "'");
      }
    }
    if (models.empty()) throw xpmarl::Error("give at least one --model (rule, or m1..m5:POLICY)");
    if (runs < 3) throw xpmarl::Error("--runs must be at least 3 (the max and min are dropped)");
    for (const ModelSpec& m : models)
      if (m.controller != "rule" && m.policy.empty())
        throw xpmarl::Error("--model " + m.controller + " needs a policy: " + m.controller + ":FILE");
    xpmarl::useTorchThreads(1);

    const std::vector<std::string> keys{"collision_rate_agent_agent", "collision_rate_agent_lane",
                                        "collision_rate_total", "relative_average_speed",
                                        "centerline_deviation", "collision_rate_agent_vehicle"};
    nlohmann::json report{{"scenario", scenario}, {"runs", runs}, {"background", background},
                          {"sample_actions", sample},
                          {"stale_respawn_observation", stale},
                          {"protocol", "seeds 0..runs-1; per metric drop the max and min run, median of the rest"},
                          {"models", nlohmann::json::array()}};
    for (const ModelSpec& m : models) {
      std::vector<std::vector<double>> values(keys.size());
      nlohmann::json per_run = nlohmann::json::array();
      std::string name;
      bool learned = false;
      for (int seed = 0; seed < runs; ++seed) {
        xpmarl::RunConfig c;
        c.scenario = scenario;
        c.agents = 0;
        c.steps = 0;
        c.seed = static_cast<std::uint64_t>(seed);
        c.background = background;
        c.controller = m.controller;
        c.policy = m.policy;
        c.sample_actions = sample && m.controller != "rule";
        c.stale_respawn_observation = stale;
        c.progress = false;
        auto controller = makeController(m, c.seed, sample);
        name = controller->name();
        learned = controller->isLearned();
        const nlohmann::json r = xpmarl::toJson(xpmarl::runSession(c, *controller, nullptr));
        for (std::size_t k = 0; k < keys.size(); ++k) values[k].push_back(r[keys[k]].get<double>());
        per_run.push_back({{"seed", seed}, {"steps", r["steps"]}, {"collision_rate_total", r["collision_rate_total"]},
                           {"relative_average_speed", r["relative_average_speed"]}});
        std::fprintf(stderr, "\r%s: run %d/%d", m.label().c_str(), seed + 1, runs);
      }
      std::fprintf(stderr, "\n");
      nlohmann::json entry{{"model", m.label()}, {"controller", name}, {"learned_policy", learned}, {"runs", per_run}};
      for (std::size_t k = 0; k < keys.size(); ++k) {
        const Stat s = trimmed(values[k]);
        entry[keys[k]] = {{"median", s.median}, {"mean", s.mean}};
      }
      report["models"].push_back(entry);
    }

    std::string md = "| model | CR A-A (%) | CR A-L (%) | CR total (%) | rel. avg. speed (%) | CD (%) | learned |\n"
                     "|---|---|---|---|---|---|---|\n";
    for (const auto& e : report["models"]) {
      char row[512];
      std::snprintf(row, sizeof row, "| %s | %.3f | %.3f | %.3f | %.2f | %.2f | %s |\n",
                    e["model"].get<std::string>().c_str(), e["collision_rate_agent_agent"]["median"].get<double>(),
                    e["collision_rate_agent_lane"]["median"].get<double>(),
                    e["collision_rate_total"]["median"].get<double>(),
                    e["relative_average_speed"]["median"].get<double>(),
                    e["centerline_deviation"]["median"].get<double>(), e["learned_policy"].get<bool>() ? "yes" : "no");
      md += row;
    }
    std::cout << md;
    if (!json_out.empty()) xpmarl::writeFileAtomically(json_out, report.dump(2) + "\n");
    if (!md_out.empty()) xpmarl::writeFileAtomically(md_out, md);
  } catch (const std::exception& e) {
    std::cerr << "xpmarl-eval: error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
