#include "io/run_config.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/paths.h"

namespace xpmarl {
namespace {

std::string joinLines(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += (out.empty() ? "" : "\n") + l;
  return out;
}

}  // namespace

std::string defaultModelsDir() { return XPMARL_MODELS_DIR; }

// An input file must exist, be readable and hold something.
void checkReadableFile(const std::string& what, const std::string& path, std::vector<std::string>& problems) {
  struct stat st{};
  if (stat(path.c_str(), &st) != 0) {
    problems.push_back(what + " '" + path + "': " + std::strerror(errno));
  } else if (!S_ISREG(st.st_mode)) {
    problems.push_back(what + " '" + path + "': not a regular file");
  } else if (access(path.c_str(), R_OK) != 0) {
    problems.push_back(what + " '" + path + "': not readable");
  } else if (st.st_size == 0) {
    problems.push_back(what + " '" + path + "': the file is empty");
  }
}

namespace {

// An output file's directory must exist and be writable.
void checkOutputFile(const std::string& what, const std::string& path, std::vector<std::string>& problems) {
  struct stat st{};
  const std::string dir = directoryOf(path);
  if (stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) {
    problems.push_back(what + " '" + path + "': is a directory");
  } else if (stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) {
    problems.push_back(what + " '" + path + "': directory '" + dir + "' does not exist");
  } else if (access(dir.c_str(), W_OK) != 0 || (isRegularFile(path) && access(path.c_str(), W_OK) != 0)) {
    problems.push_back(what + " '" + path + "': not writable");
  }
}

bool parseInt(const std::string& text, long long lo, long long hi, long long& out) {
  if (text.empty()) return false;
  std::size_t used = 0;
  try {
    out = std::stoll(text, &used);
  } catch (const std::exception&) {
    return false;
  }
  return used == text.size() && out >= lo && out <= hi;
}

bool parseBool(const std::string& text, bool& out) {
  if (text == "true" || text == "on" || text == "1") return out = true, true;
  if (text == "false" || text == "off" || text == "0") return out = false, true;
  return false;
}

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

const std::vector<std::string>& knownControllers() {
  static const std::vector<std::string> names{"rule", "m1", "m2", "m3", "m4", "m5"};
  return names;
}

// One setting, settable from the command line (text) or JSON (value).
struct Setting {
  const char* name;     // long option without "--"
  const char* arg;      // argument name for --help, nullptr for a flag
  const char* help;
  std::function<std::string(RunConfig&, const std::string&)> set;  // returns a problem, "" if fine
};

std::string setCount(int& field, const std::string& v, long long lo, const char* what) {
  long long n = 0;
  if (!parseInt(v, lo, std::numeric_limits<int>::max(), n))
    return std::string("--") + what + " '" + v + "': expected an integer " + (lo > 0 ? "> 0" : ">= 0");
  field = static_cast<int>(n);
  return "";
}

const std::vector<Setting>& settings() {
  static const std::vector<Setting> table{
      {"net", "FILE", "SUMO network (.net.xml)", [](RunConfig& c, const std::string& v) { c.net = v; return std::string(); }},
      {"scenario", "NAME|FILE", "cpm_intersection, cpm_full, cpm_merge_in, cpm_merge_out, or a scenario JSON file",
       [](RunConfig& c, const std::string& v) { c.scenario = v; return std::string(); }},
      {"routes", "FILES", "route files (comma-separated); default: cpm_loops.rou.xml beside the net",
       [](RunConfig& c, const std::string& v) { c.routes = splitList(v); return std::string(); }},
      {"additional", "FILES", "SUMO additional files, e.g. vehicle types; default: cpm_vtypes.add.xml beside the net",
       [](RunConfig& c, const std::string& v) { c.additional = splitList(v); return std::string(); }},
      {"agents", "N", "number of CAVs (default 15)",
       [](RunConfig& c, const std::string& v) { return setCount(c.agents, v, 1, "agents"); }},
      {"steps", "N", "control steps of 50 ms (default 1200)",
       [](RunConfig& c, const std::string& v) { return setCount(c.steps, v, 1, "steps"); }},
      {"seed", "N", "run seed, 0 .. 2^64-1 (default 0)",
       [](RunConfig& c, const std::string& v) {
         std::size_t used = 0;
         try {
           if (v.empty() || v[0] == '-' || v[0] == '+') throw std::invalid_argument(v);
           c.seed = std::stoull(v, &used);
         } catch (const std::exception&) {
           used = 0;
         }
         if (used == 0 || used != v.size()) return "--seed '" + v + "': expected an integer in [0, 2^64)";
         return std::string();
       }},
      {"controller", "NAME", "a model: m1 XP-MARL (default), m2 MAPPO, m3 opponent modelling, m4 random priorities, m5 communication noise; or rule (rule-based baseline)",
       [](RunConfig& c, const std::string& v) {
         for (const auto& k : knownControllers())
           if (k == v) return c.controller = v, std::string();
         return "--controller '" + v + "': unknown controller (known: rule, m1, m2, m3, m4, m5)";
       }},
      {"policy", "FILE|random", "policy file of a model (m1..m5), or random: untrained networks; default: the trained <models-dir>/<controller>.pt",
       [](RunConfig& c, const std::string& v) { c.policy = v; return std::string(); }},
      {"models-dir", "DIR", "where the trained policies are looked up (default: the project's models/)",
       [](RunConfig& c, const std::string& v) { c.models_dir = v; return std::string(); }},
      {"sequential", nullptr, "XP-MARL: one policy pass per agent in rank order (default: one per dependency level)",
       [](RunConfig& c, const std::string&) { c.sequential = true; return std::string(); }},
      {"sample-actions", nullptr, "m1..m5: sample actions and priority scores (seeded by --seed) instead of the mode",
       [](RunConfig& c, const std::string&) { c.sample_actions = true; return std::string(); }},
      {"stale-respawn-observation", nullptr, "the reference's step order: a re-spawned agent acts once on its pre-reset observation",
       [](RunConfig& c, const std::string&) { c.stale_respawn_observation = true; return std::string(); }},
      {"noise-reference-layout", nullptr, "M5: the reference code's noise layout, with noise on zero placeholders",
       [](RunConfig& c, const std::string&) { c.noise_reference_layout = true; return std::string(); }},
      {"obs-output", "FILE", "per-step observations of every agent as JSON lines",
       [](RunConfig& c, const std::string& v) { c.obs_output = v; return std::string(); }},
      {"events-output", "FILE", "CSV of every spawn and every agent in a collision (position, path, bounds, actions)",
       [](RunConfig& c, const std::string& v) { c.events_output = v; return std::string(); }},
      {"background", "N", "SUMO-driven vehicles on the same net (default 0)",
       [](RunConfig& c, const std::string& v) { return setCount(c.background, v, 0, "background"); }},
      {"fcd-output", "FILE", "SUMO floating car data (positions with 6 decimals)",
       [](RunConfig& c, const std::string& v) { c.fcd_output = v; return std::string(); }},
      {"metrics-output", "FILE", "metrics of the run as JSON",
       [](RunConfig& c, const std::string& v) { c.metrics_output = v; return std::string(); }},
      {"sumo-log", "FILE", "SUMO's warnings and errors (default: warnings off)",
       [](RunConfig& c, const std::string& v) { c.sumo_log = v; return std::string(); }},
      {"gui", nullptr, "run in sumo-gui (over TraCI)",
       [](RunConfig& c, const std::string&) { c.gui = true; return std::string(); }},
      {"sumo-port", "PORT", "connect to a running SUMO server on this port (with --gui: the port for sumo-gui)",
       [](RunConfig& c, const std::string& v) {
         long long n = 0;
         if (!parseInt(v, 1, 65535, n)) return "--sumo-port '" + v + "': expected a port 1..65535";
         c.sumo_port = static_cast<int>(n);
         return std::string();
       }},
      {"sumo-host", "HOST", "host of the SUMO server (default 127.0.0.1)",
       [](RunConfig& c, const std::string& v) { c.sumo_host = v; return std::string(); }},
      {"vmas-drag", "on|off", "VMAS velocity filter of the CPM reproduction (default on)",
       [](RunConfig& c, const std::string& v) {
         return parseBool(v, c.vmas_drag) ? std::string() : "--vmas-drag '" + v + "': expected on or off";
       }},
      {"cav-type", "TYPE", "SUMO vehicle type of CAVs and background vehicles (default cpm_lab)",
       [](RunConfig& c, const std::string& v) { c.cav_type = v; return std::string(); }},
      {"time-to-teleport", "S", "SUMO teleports a background vehicle stuck this long (default -1: never)",
       [](RunConfig& c, const std::string& v) {
         try {
           std::size_t used = 0;
           const double t = std::stod(v, &used);
           if (used == v.size() && std::isfinite(t) && (t > 0 || t == -1)) return c.time_to_teleport = t, std::string();
         } catch (const std::exception&) {
         }
         return "--time-to-teleport '" + v + "': expected seconds > 0, or -1 for never";
       }},
      {"quiet", nullptr, "no progress line",
       [](RunConfig& c, const std::string&) { c.progress = false; return std::string(); }},
  };
  return table;
}

const Setting* findSetting(const std::string& name) {
  for (const Setting& s : settings())
    if (name == s.name) return &s;
  return nullptr;
}

// JSON value -> the text form the command line would give.
bool jsonToText(const nlohmann::json& v, const Setting& s, std::string& out) {
  if (!s.arg) {
    if (!v.is_boolean()) return false;
    out = v.get<bool>() ? "true" : "false";
    return true;
  }
  if (v.is_string()) return out = v.get<std::string>(), true;
  if (v.is_number_integer()) return out = std::to_string(v.get<long long>()), true;
  if (v.is_number_float()) return out = v.dump(), true;
  if (v.is_boolean()) return out = v.get<bool>() ? "on" : "off", true;
  if (v.is_array()) {
    out.clear();
    for (const auto& item : v) {
      if (!item.is_string()) return false;
      out += (out.empty() ? "" : ",") + item.get<std::string>();
    }
    return true;
  }
  return false;
}

void applyConfigFile(const std::string& path, RunConfig& config, std::vector<std::string>& problems,
                     std::vector<std::string>& explicit_names) {
  std::vector<std::string> file_problems;
  checkReadableFile("--config", path, file_problems);
  if (!file_problems.empty()) {
    problems.insert(problems.end(), file_problems.begin(), file_problems.end());
    return;
  }
  nlohmann::json j;
  try {
    std::ifstream in(path);
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    problems.push_back("--config '" + path + "': not valid JSON (" + e.what() + ")");
    return;
  }
  if (!j.is_object()) {
    problems.push_back("--config '" + path + "': expected a JSON object of settings");
    return;
  }
  for (const auto& [key, value] : j.items()) {
    std::string name = key;
    for (char& ch : name)
      if (ch == '_') ch = '-';
    const Setting* s = findSetting(name);
    if (!s || name == "config") {
      problems.push_back("--config '" + path + "': unknown setting '" + key + "'");
      continue;
    }
    explicit_names.push_back(name);
    if (name == "sumo-port" && value.is_number_integer() && value.get<long long>() == 0) {
      config.sumo_port = 0;  // a resolved config of an embedded run says 0: no server
      continue;
    }
    std::string text;
    if (!jsonToText(value, *s, text)) {
      problems.push_back("--config '" + path + "': setting '" + key + "' has the wrong type");
      continue;
    }
    if (!s->arg && text == "false") {
      if (name == "gui") config.gui = false;
      if (name == "quiet") config.progress = true;
      if (name == "sequential") config.sequential = false;
      if (name == "sample-actions") config.sample_actions = false;
      if (name == "stale-respawn-observation") config.stale_respawn_observation = false;
      if (name == "noise-reference-layout") config.noise_reference_layout = false;
      continue;
    }
    std::string p = s->set(config, text);
    if (!p.empty()) problems.push_back("--config '" + path + "': " + p);
  }
}

void validate(RunConfig& c, std::vector<std::string>& problems) {
  const bool remote = c.sumo_port > 0 && !c.gui;
  if (c.controller == "rule" && !c.policy.empty())
    problems.push_back("--policy: the rule-based controller uses no policy");
  if (c.controller == "rule" && c.sample_actions)
    problems.push_back("--sample-actions: the rule-based controller has no action distribution");
  if (c.controller != "rule" && c.policy.empty()) {
    const std::string shipped = c.models_dir + "/" + c.controller + ".pt";
    if (isRegularFile(shipped))
      c.policy = shipped;
    else
      problems.push_back("--controller " + c.controller + ": no trained policy '" + shipped +
                         "'; give --policy FILE (or --policy random for untrained networks)");
  } else if (!c.policy.empty() && c.policy != "random") {
    checkReadableFile("--policy", c.policy, problems);
  }
  if (!c.obs_output.empty()) checkOutputFile("--obs-output", c.obs_output, problems);
  if (!c.events_output.empty()) checkOutputFile("--events-output", c.events_output, problems);
  // With a scenario the files come from it (checked when it is loaded), unless given here.
  if (c.scenario.empty()) {
    if (c.net.empty() && !remote) {
      problems.push_back("--net is required (a SUMO .net.xml file)");
    } else if (!c.net.empty()) {
      checkReadableFile("--net", c.net, problems);
    }
    if (!c.net.empty()) {
      const std::string dir = directoryOf(c.net);
      if (c.routes.empty() && isRegularFile(dir + "/cpm_loops.rou.xml")) c.routes = {dir + "/cpm_loops.rou.xml"};
      if (c.additional.empty() && isRegularFile(dir + "/cpm_vtypes.add.xml")) c.additional = {dir + "/cpm_vtypes.add.xml"};
    }
    if (c.routes.empty() && !remote) problems.push_back("--routes is required for this network (SUMO route files)");
  } else if (!c.net.empty()) {
    checkReadableFile("--net", c.net, problems);
  }
  for (const auto& r : c.routes) checkReadableFile("--routes", r, problems);
  for (const auto& a : c.additional) checkReadableFile("--additional", a, problems);
  if (!c.fcd_output.empty()) checkOutputFile("--fcd-output", c.fcd_output, problems);
  if (!c.metrics_output.empty()) checkOutputFile("--metrics-output", c.metrics_output, problems);
  if (!c.sumo_log.empty()) checkOutputFile("--sumo-log", c.sumo_log, problems);
  if (c.cav_type.empty()) problems.push_back("--cav-type must not be empty");
  if (remote) {
    // A running server was started with its own options; ours cannot reach it.
    if (!c.fcd_output.empty()) problems.push_back("--fcd-output: not available with --sumo-port (start the server with --fcd-output)");
    if (!c.sumo_log.empty()) problems.push_back("--sumo-log: not available with --sumo-port (start the server with --error-log)");
  }
}

}  // namespace

ConfigError::ConfigError(std::vector<std::string> p) : Error(joinLines(p)), problems(std::move(p)) {}

ParsedCommandLine parseCommandLine(const std::vector<std::string>& args) {
  ParsedCommandLine parsed;
  std::vector<std::string> problems;
  // Split "--name=value", pair options with their values, and find --config first: the file is applied
  // before the command line so that the command line overrides it.
  std::vector<std::pair<std::string, std::string>> given;
  std::string config_file;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "-h" || a == "--help") {
      parsed.help = true;
      continue;
    }
    if (a.rfind("--", 0) != 0) {
      problems.push_back("unexpected argument '" + a + "' (options start with --; see --help)");
      continue;
    }
    std::string name = a.substr(2), value;
    bool has_value = false;
    if (std::size_t eq = name.find('='); eq != std::string::npos) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
      has_value = true;
    }
    const Setting* s = findSetting(name);
    if (name != "config" && !s) {
      problems.push_back("unknown option '--" + name + "' (see --help)");
      continue;
    }
    const bool takes_value = name == "config" || s->arg;
    if (takes_value && !has_value) {
      if (i + 1 >= args.size()) {
        problems.push_back("option '--" + name + "' needs a value");
        continue;
      }
      value = args[++i];
    } else if (!takes_value && has_value) {
      problems.push_back("option '--" + name + "' takes no value");
      continue;
    }
    if (name == "config")
      config_file = value;
    else
      given.emplace_back(name, value);
  }
  if (parsed.help) return parsed;
  std::vector<std::string> explicit_names;
  if (!config_file.empty()) applyConfigFile(config_file, parsed.config, problems, explicit_names);
  for (const auto& [name, value] : given) {
    explicit_names.push_back(name);
    std::string p = findSetting(name)->set(parsed.config, value);
    if (!p.empty()) problems.push_back(p);
  }
  // With a scenario, what is not given explicitly comes from it (0 = "the scenario's").
  auto given_explicitly = [&](const char* n) {
    return std::find(explicit_names.begin(), explicit_names.end(), n) != explicit_names.end();
  };
  if (!parsed.config.scenario.empty()) {
    if (!given_explicitly("agents")) parsed.config.agents = 0;
    if (!given_explicitly("steps")) parsed.config.steps = 0;
  }
  validate(parsed.config, problems);
  if (!problems.empty()) throw ConfigError(problems);
  return parsed;
}

std::string usage() {
  std::ostringstream out;
  out << "usage: xpmarl-sumo --net FILE [options]\n"
         "Runs CAVs on a SUMO network: every 50 ms each CAV's command goes through the kinematic bicycle model\n"
         "and is placed in SUMO, which runs background traffic and collision bookkeeping.\n\noptions:\n";
  for (const Setting& s : settings()) {
    std::string left = std::string("  --") + s.name + (s.arg ? std::string(" ") + s.arg : "");
    out << left << std::string(left.size() < 26 ? 26 - left.size() : 1, ' ') << s.help << "\n";
  }
  out << "  --config FILE           JSON file with the same settings (keys: option names with _)\n"
         "  --help                  this text\n";
  return out.str();
}

nlohmann::json toJson(const RunConfig& c) {
  return nlohmann::json{{"net", c.net},
                        {"scenario", c.scenario},
                        {"routes", c.routes},
                        {"additional", c.additional},
                        {"agents", c.agents},
                        {"steps", c.steps},
                        {"seed", c.seed},
                        {"controller", c.controller},
                        {"policy", c.policy},
                        {"models_dir", c.models_dir},
                        {"obs_output", c.obs_output},
                        {"events_output", c.events_output},
                        {"sequential", c.sequential},
                        {"sample_actions", c.sample_actions},
                        {"stale_respawn_observation", c.stale_respawn_observation},
                        {"noise_reference_layout", c.noise_reference_layout},
                        {"background", c.background},
                        {"fcd_output", c.fcd_output},
                        {"metrics_output", c.metrics_output},
                        {"sumo_log", c.sumo_log},
                        {"gui", c.gui},
                        {"sumo_port", c.sumo_port},
                        {"sumo_host", c.sumo_host},
                        {"vmas_drag", c.vmas_drag},
                        {"cav_type", c.cav_type},
                        {"time_to_teleport", c.time_to_teleport},
                        {"quiet", !c.progress}};
}

}  // namespace xpmarl
