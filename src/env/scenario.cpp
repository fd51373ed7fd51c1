#include "env/scenario.h"


#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "io/paths.h"

namespace xpmarl {
namespace {

std::string besides(const std::string& dir, const std::string& file) {
  if (!file.empty() && file[0] == '/') return file;
  return (std::filesystem::path(dir) / file).lexically_normal().string();
}

}  // namespace

Scenario loadScenario(const std::string& name_or_file, const std::string& scenario_dir) {
  const std::string file = isRegularFile(name_or_file) ? name_or_file : scenario_dir + "/" + name_or_file + ".json";
  const std::string where = "scenario '" + file + "'";
  if (!isRegularFile(file)) throw ConfigError({"--scenario '" + name_or_file + "': no such scenario file or name"});
  nlohmann::json j;
  try {
    std::ifstream in(file);
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw ConfigError({where + ": not valid JSON (" + e.what() + ")"});
  }
  if (!j.is_object()) throw ConfigError({where + ": expected a JSON object"});
  Scenario s;
  std::vector<std::string> problems;
  const std::string dir = directoryOf(file);
  auto text = [&](const char* key, std::string& out, bool required) {
    if (!j.contains(key)) {
      if (required) problems.push_back(where + ": missing field '" + key + "'");
      return;
    }
    if (!j[key].is_string() || j[key].get<std::string>().empty())
      problems.push_back(where + ": field '" + key + "' must be a non-empty string");
    else
      out = j[key].get<std::string>();
  };
  auto files = [&](const char* key, std::vector<std::string>& out, bool required) {
    if (!j.contains(key)) {
      if (required) problems.push_back(where + ": missing field '" + key + "'");
      return;
    }
    if (!j[key].is_array()) return problems.push_back(where + ": field '" + key + "' must be a list of files");
    for (const auto& f : j[key]) {
      if (!f.is_string()) return problems.push_back(where + ": field '" + key + "' must be a list of files");
      out.push_back(besides(dir, f.get<std::string>()));
    }
  };
  auto count = [&](const char* key, int& out) {
    if (!j.contains(key)) return;
    if (!j[key].is_number_integer() || j[key].get<long long>() < 1 || j[key].get<long long>() > 100000)
      problems.push_back(where + ": field '" + key + "' must be an integer in [1, 100000]");
    else
      out = j[key].get<int>();
  };
  text("name", s.name, true);
  std::string net;
  text("net", net, true);
  if (!net.empty()) s.net = besides(dir, net);
  files("routes", s.routes, true);
  files("additional", s.additional, false);
  count("agents", s.agents);
  count("episode_steps", s.episode_steps);
  if (s.episode_steps < 2) problems.push_back(where + ": field 'episode_steps' must be at least 2");
  std::string spawn = "away_from_ends", rules = "testing";
  text("spawn", spawn, false);
  text("rules", rules, false);
  text("vehicle_type", s.vehicle_type, false);
  if (spawn == "first_half")
    s.spawn = SpawnRule::Range::FirstHalf;
  else if (spawn != "away_from_ends")
    problems.push_back(where + ": field 'spawn' must be \"first_half\" or \"away_from_ends\"");
  if (rules == "training")
    s.rules = EpisodeRules::Training;
  else if (rules != "testing")
    problems.push_back(where + ": field 'rules' must be \"training\" or \"testing\"");
  for (const auto& [key, value] : j.items()) {
    static const std::vector<std::string> known{"name",  "net",   "routes",        "additional", "agents",
                                                "spawn", "rules", "episode_steps", "vehicle_type", "comment"};
    if (std::find(known.begin(), known.end(), key) == known.end())
      problems.push_back(where + ": unknown field '" + key + "'");
  }
  if (!problems.empty()) throw ConfigError(problems);
  return s;
}

Scenario genericScenario(const std::string& net, const std::vector<std::string>& routes,
                         const std::vector<std::string>& additional, int agents, int episode_steps) {
  Scenario s;
  s.name = "generic";
  s.net = net;
  s.routes = routes;
  s.additional = additional;
  s.agents = agents;
  s.episode_steps = episode_steps;
  return s;
}

}  // namespace xpmarl
