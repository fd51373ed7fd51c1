// Tests for the CPM map conversion (sumo_net/commonroad_to_sumo.py, docs/MAP.md):
// regeneration is byte-identical, the geometry is within 2 mm of the lanelet centre lines,
// and a SUMO-driven cpm_lab vehicle drives every route without teleport, collision or error.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

const std::string kSource = XPMARL_SOURCE_DIR;
const std::string kBinary = XPMARL_BINARY_DIR;
const std::string kMap = kSource + "/../shared/maps/cpm.xml";
const std::string kNetDir = kSource + "/sumo_net";
const std::string kConverter = kNetDir + "/commonroad_to_sumo.py";
const std::string kEnv = "SUMO_HOME=/usr/share/sumo ";

const std::vector<std::string> kGenerated = {
    "cpm.net.xml",          "cpm.lanes.json",        "cpm_loops.rou.xml",
    "cpm_intersection.rou.xml", "cpm_merge_in.rou.xml", "cpm_merge_out.rou.xml",
    "cpm_vtypes.add.xml",   "cpm.sumocfg"};

#define SKIP_WITHOUT_MAP()                                                       \
  do {                                                                           \
    if (!fs::exists(kMap)) GTEST_SKIP() << "../shared/maps/cpm.xml not found: " << kMap; \
  } while (0)

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// netconvert's header comment holds the date and the option set with absolute paths.
std::string stripHeaderComment(const std::string& text) {
  const std::size_t start = text.find("<!-- generated on");
  if (start == std::string::npos) return text;
  const std::size_t end = text.find("-->", start);
  if (end == std::string::npos) return text;
  return text.substr(0, start) + text.substr(end + 3);
}

int exitCode(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : -1; }

int run(const std::string& cmd) { return exitCode(std::system(cmd.c_str())); }

fs::path freshDir(const std::string& name) {
  fs::path dir = fs::path(kBinary) / (name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string sumoBinary() { return fs::exists("/usr/bin/sumo") ? "/usr/bin/sumo" : "sumo"; }

struct Route {
  std::string id;
  std::vector<std::string> edges;
};

std::vector<Route> readRoutes(const std::string& path) {
  const std::string text = readFile(path);
  const std::regex re("<route id=\"([^\"]+)\" edges=\"([^\"]+)\"");
  std::vector<Route> routes;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it) {
    Route r;
    r.id = (*it)[1];
    std::istringstream es((*it)[2].str());
    for (std::string e; es >> e;) r.edges.push_back(e);
    routes.push_back(r);
  }
  return routes;
}

// A loop route closes on its first edge when it starts or ends inside J105; repeat the lap.
std::vector<std::string> repeatLaps(const std::vector<std::string>& edges, int laps) {
  std::vector<std::string> lap = edges;
  const bool closes = edges.size() > 1 && edges.front() == edges.back();
  if (closes) lap.pop_back();
  std::vector<std::string> out;
  for (int k = 0; k < laps; ++k) out.insert(out.end(), lap.begin(), lap.end());
  if (closes) out.push_back(edges.back());
  return out;
}

int countMatches(const std::string& text, const std::string& pattern) {
  const std::regex re(pattern);
  return static_cast<int>(std::distance(std::sregex_iterator(text.begin(), text.end(), re), std::sregex_iterator()));
}

double attrOf(const std::string& text, const std::string& element, const std::string& attr) {
  const std::regex re("<" + element + "[^>]*\\s" + attr + "=\"([0-9.]+)\"");
  std::smatch m;
  if (!std::regex_search(text, m, re)) return -1.0;
  return std::stod(m[1]);
}

// Drives every route of a file with one cpm_lab vehicle each, departing `spacing` s apart.
void driveRoutes(const std::string& routeFile, int laps, double spacing) {
  const std::vector<Route> routes = readRoutes(kNetDir + "/" + routeFile);
  ASSERT_FALSE(routes.empty()) << routeFile;
  const fs::path dir = freshDir("map_drive_" + routeFile.substr(0, routeFile.find('.')) + "_x" + std::to_string(laps));
  {
    std::ofstream veh(dir / "vehicles.rou.xml");
    veh << "<routes>\n";
    for (std::size_t i = 0; i < routes.size(); ++i) {
      std::string edges;
      for (const std::string& e : repeatLaps(routes[i].edges, laps)) edges += (edges.empty() ? "" : " ") + e;
      veh << "  <vehicle id=\"" << routes[i].id << "\" type=\"cpm_lab\" depart=\"" << spacing * laps * i
          << "\" departLane=\"0\" departPos=\"0\" departSpeed=\"0\"><route edges=\"" << edges << "\"/></vehicle>\n";
    }
    veh << "</routes>\n";
  }
  const std::string cmd = kEnv + sumoBinary() + " -n " + kNetDir + "/cpm.net.xml -a " + kNetDir +
                          "/cpm_vtypes.add.xml -r " + (dir / "vehicles.rou.xml").string() +
                          " --step-length 0.05 --collision.check-junctions true --collision.action warn" +
                          " --no-step-log true --duration-log.disable true --tripinfo-output " +
                          (dir / "tripinfo.xml").string() + " --statistic-output " + (dir / "stats.xml").string() +
                          " > " + (dir / "sumo.log").string() + " 2>&1";
  const int rc = run(cmd);
  const std::string log = readFile((dir / "sumo.log").string());
  EXPECT_EQ(rc, 0) << log;
  EXPECT_EQ(log.find("Error"), std::string::npos) << log;
  EXPECT_EQ(log.find("Warning"), std::string::npos) << log;
  EXPECT_EQ(log.find("eleport"), std::string::npos) << log;
  const std::string trips = readFile((dir / "tripinfo.xml").string());
  EXPECT_EQ(countMatches(trips, "<tripinfo "), static_cast<int>(routes.size())) << routeFile << " laps " << laps;
  const std::string stats = readFile((dir / "stats.xml").string());
  EXPECT_EQ(attrOf(stats, "teleports", "total"), 0.0) << stats;
  EXPECT_EQ(attrOf(stats, "safety", "collisions"), 0.0) << stats;
  EXPECT_EQ(attrOf(stats, "vehicles", "inserted"), static_cast<double>(routes.size())) << stats;
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

}  // namespace

TEST(MapConversion, RegenerationIsIdentical) {
  SKIP_WITHOUT_MAP();
  const fs::path dir = freshDir("map_regen");
  const std::string cmd = kEnv + "/usr/bin/python3 " + kConverter + " --input " + kMap + " --out-dir " +
                          dir.string() + " > " + (dir / "convert.log").string() + " 2>&1";
  ASSERT_EQ(run(cmd), 0) << readFile((dir / "convert.log").string());
  for (const std::string& name : kGenerated) {
    const std::string committed = kNetDir + "/" + name;
    ASSERT_TRUE(fs::exists(committed)) << committed;
    ASSERT_TRUE(fs::exists(dir / name)) << name << " was not generated";
    EXPECT_TRUE(stripHeaderComment(readFile(committed)) == stripHeaderComment(readFile((dir / name).string())))
        << name << " differs from the committed file";
  }
  if (!HasFailure()) fs::remove_all(dir);
}

TEST(MapConversion, MissingInputIsExitCode2) {
  const fs::path dir = freshDir("map_missing");
  const std::string cmd = kEnv + "/usr/bin/python3 " + kConverter + " --input " + (dir / "nope.xml").string() +
                          " --out-dir " + dir.string() + " 2> " + (dir / "err.txt").string();
  EXPECT_EQ(run(cmd), 2);
  const std::string err = readFile((dir / "err.txt").string());
  EXPECT_NE(err.find("nope.xml"), std::string::npos) << err;
  EXPECT_EQ(countMatches(err, "\n"), 1) << err;
  fs::remove_all(dir);
}

TEST(MapConversion, FidelityWithin2mm) {
  SKIP_WITHOUT_MAP();
  const std::string cmd = kEnv + "/usr/bin/python3 " + kConverter + " --input " + kMap + " --check --net " +
                          kNetDir + "/cpm.net.xml 2>&1";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string out;
  char buf[512];
  while (std::fgets(buf, sizeof buf, pipe) != nullptr) out += buf;
  const int rc = exitCode(::pclose(pipe));
  EXPECT_EQ(rc, 0) << out;
  const std::regex re("(lanelet->lane|lane->lanelet) max deviation: ([0-9.]+) mm");
  int found = 0;
  for (auto it = std::sregex_iterator(out.begin(), out.end(), re); it != std::sregex_iterator(); ++it) {
    ++found;
    EXPECT_LE(std::stod((*it)[2]), 2.0) << (*it)[0];
  }
  EXPECT_EQ(found, 2) << out;
}

TEST(MapConversion, DrivesLoopRoutes) { driveRoutes("cpm_loops.rou.xml", 1, 30.0); }
TEST(MapConversion, DrivesLoopRoutesThreeLaps) { driveRoutes("cpm_loops.rou.xml", 3, 30.0); }
TEST(MapConversion, DrivesIntersectionRoutes) { driveRoutes("cpm_intersection.rou.xml", 1, 15.0); }
TEST(MapConversion, DrivesMergeInRoutes) { driveRoutes("cpm_merge_in.rou.xml", 1, 15.0); }
TEST(MapConversion, DrivesMergeOutRoutes) { driveRoutes("cpm_merge_out.rou.xml", 1, 15.0); }
