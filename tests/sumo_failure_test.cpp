// SUMO failing under a running xpmarl-sumo / xpmarl-eval (issue 19 part 4), on real SUMO and the CPM net: a route
// that SUMO rejects when it inserts the vehicle (an invalid departLane is checked at insertion, not at load), and
// a CAV removed by another TraCI client. The program ends with one line naming the step, the vehicle and SUMO's
// message, exits 2, and keeps its outputs: FCD closed and valid up to the last full step, the events CSV with a
// last "failed" row, the metrics JSON of the steps before the failure marked "complete": false. xpmarl-eval
// reports a failed run by its seed and finishes the others.
#include <gtest/gtest.h>
#include <libsumo/libtraci.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

namespace {

namespace fs = std::filesystem;

const std::string kNetDir = XPMARL_SOURCE_DIR "/sumo_net/";
const std::string kSumo = XPMARL_BINARY_DIR "/xpmarl-sumo";
const std::string kEval = XPMARL_BINARY_DIR "/xpmarl-eval";

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(XPMARL_BINARY_DIR) / "test-tmp" / "sumo-failure" /
                       ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::create_directories(dir);
  return dir / name;
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

int exitCode(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : -1; }

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// A route file whose one vehicle SUMO loads and then cannot insert (lane 3 of a one-lane edge) at 2.0 s, i.e.
// in control step 40 of 50 ms.
fs::path badDepartLaneRoutes() {
  const fs::path f = scratch("bad_depart_lane.rou.xml");
  std::ofstream(f) << "<routes>\n  <vehicle id=\"bad\" depart=\"2\" departLane=\"3\">\n"
                      "    <route edges=\"L4 L6 L8\"/>\n  </vehicle>\n</routes>\n";
  return f;
}

TEST(SumoFailure, ARouteSumoRejectsMidRunEndsInOneLineAndKeepsEveryOutput) {
  const fs::path fcd = scratch("fcd.xml"), events = scratch("events.csv"), metrics = scratch("metrics.json"),
                 err = scratch("stderr.txt");
  for (const fs::path& f : {fcd, events, metrics}) fs::remove(f);
  const std::string command = kSumo + " --net " + kNetDir + "cpm.net.xml --routes " + kNetDir + "cpm_loops.rou.xml," +
                              badDepartLaneRoutes().string() + " --agents 4 --steps 200 --fcd-output " +
                              fcd.string() + " --events-output " + events.string() + " --metrics-output " +
                              metrics.string() + " --quiet > /dev/null 2> " + err.string();
  ASSERT_EQ(exitCode(std::system(command.c_str())), 2) << slurp(err);

  // One line: the step, SUMO's call and message, which names the vehicle.
  const std::vector<std::string> said = lines(slurp(err));
  ASSERT_EQ(said.size(), 1u) << slurp(err);
  EXPECT_EQ(said[0],
            "xpmarl-sumo: error: step 40 of 200 failed: SUMO Simulation.step: Invalid departlane definition for "
            "vehicle 'bad'.");

  // FCD: SUMO closed it; 40 complete time steps (0 .. 1.95 s) and the closing tag.
  const std::string xml = slurp(fcd);
  EXPECT_EQ(count(xml, "<timestep "), 40u);
  EXPECT_EQ(count(xml, "</timestep>"), 40u);
  EXPECT_NE(xml.find("</fcd-export>"), std::string::npos) << xml.substr(xml.size() > 300 ? xml.size() - 300 : 0);
  EXPECT_EQ(xml.find("time=\"2.00\""), std::string::npos);

  // Events: the spawns of the first reset, then the failed row as the last one.
  const std::vector<std::string> rows = lines(slurp(events));
  ASSERT_GE(rows.size(), 6u);
  EXPECT_EQ(rows[0].rfind("step,episode_step,episode,event,", 0), 0u) << rows[0];
  EXPECT_EQ(rows.back(), "40,,,failed,,,,,,,,,,,,,,,,,,,,,,");
  EXPECT_EQ(count(slurp(events), ",end,"), 0u);

  // Metrics: the 40 steps before the failure, marked incomplete, with the failure.
  const nlohmann::json j = nlohmann::json::parse(slurp(metrics));
  EXPECT_EQ(j.at("complete"), false);
  EXPECT_EQ(j.at("steps"), 40);
  EXPECT_EQ(j.at("failure").at("step"), 40);
  EXPECT_EQ(j.at("failure").at("message"), "SUMO Simulation.step: Invalid departlane definition for vehicle 'bad'.");
  EXPECT_GT(j.at("mean_speed").get<double>(), 0.1);  // the CAVs drove until then
}

TEST(SumoFailure, ACompleteRunIsMarkedComplete) {
  const fs::path metrics = scratch("metrics.json"), events = scratch("events.csv");
  const std::string command = kSumo + " --net " + kNetDir + "cpm.net.xml --agents 4 --steps 50 --events-output " +
                              events.string() + " --metrics-output " + metrics.string() + " --quiet > /dev/null";
  ASSERT_EQ(exitCode(std::system(command.c_str())), 0);
  const nlohmann::json j = nlohmann::json::parse(slurp(metrics));
  EXPECT_EQ(j.at("complete"), true);
  EXPECT_TRUE(j.at("failure").is_null());
  EXPECT_EQ(lines(slurp(events)).back(), "49,,,end,,,,,,,,,,,,,,,,,,,,,,");
}

// xpmarl-sumo as client 1 of a server for two; this test is client 2 and removes a CAV at its 100th step.
TEST(SumoFailure, ACavRemovedByAnotherTraciClientEndsInOneLineNamingIt) {
  const int port = 20000 + static_cast<int>((getpid() * 7) % 20000);
  const fs::path server_log = scratch("server.log"), err = scratch("stderr.txt"), metrics = scratch("metrics.json"),
                 rc = scratch("rc.txt");
  for (const fs::path& f : {metrics, rc}) fs::remove(f);
  // timeout: neither the server nor the program outlives the test, whatever happens.
  const std::string server = "timeout 120 sumo --net-file " + kNetDir + "cpm.net.xml --route-files " + kNetDir +
                             "cpm_loops.rou.xml --additional-files " + kNetDir +
                             "cpm_vtypes.add.xml --step-length 0.05 --no-step-log true --num-clients 2 --remote-port " +
                             std::to_string(port) + " > " + server_log.string() + " 2>&1 &";
  ASSERT_EQ(std::system(server.c_str()), 0);
  const std::string program = "(timeout 120 " + kSumo + " --sumo-port " + std::to_string(port) +
                              " --sumo-order 1 --net " + kNetDir + "cpm.net.xml --agents 4 --steps 400 " +
                              "--metrics-output " + metrics.string() + " --quiet > /dev/null 2> " + err.string() +
                              "; echo $? > " + rc.string() + ") &";
  ASSERT_EQ(std::system(program.c_str()), 0);

  libtraci::Simulation::init(port, 60, "localhost", "intruder");
  libtraci::Simulation::setOrder(2);
  std::string removed;
  try {
    for (int step = 0; step < 400; ++step) {
      libtraci::Simulation::step();
      if (step == 99) {
        for (const std::string& id : libtraci::Vehicle::getIDList())
          if (id.rfind("cav", 0) == 0) {
            removed = id;
            break;
          }
        ASSERT_FALSE(removed.empty()) << "no CAV in the simulation at step 100";
        libtraci::Vehicle::remove(removed);
      }
    }
    libtraci::Simulation::close();
  } catch (const std::exception& e) {
    FAIL() << "the second client: " << e.what() << "\n" << slurp(server_log);
  }
  for (int i = 0; i < 600 && !fs::exists(rc); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ASSERT_TRUE(fs::exists(rc)) << "xpmarl-sumo did not end";
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // the echo finished writing
  EXPECT_EQ(slurp(rc), "2\n") << slurp(err);

  const std::vector<std::string> said = lines(slurp(err));
  ASSERT_EQ(said.size(), 1u) << slurp(err);
  // Client 1 goes first in each SUMO step: our step 100 placed the CAV before client 2 removed it, step 101 cannot.
  const std::string expected_start = "xpmarl-sumo: error: step 101 of 400 failed: agent ";
  EXPECT_EQ(said[0].rfind(expected_start, 0), 0u) << said[0];
  EXPECT_NE(said[0].find("SUMO Vehicle.moveToXY '" + removed + "'"), std::string::npos) << said[0];
  EXPECT_NE(said[0].find("not known"), std::string::npos) << said[0];
  const nlohmann::json j = nlohmann::json::parse(slurp(metrics));
  EXPECT_EQ(j.at("complete"), false);
  EXPECT_EQ(j.at("steps"), 101);
  EXPECT_EQ(j.at("failure").at("step"), 101);
}

// A flow of vehicles that SUMO cannot insert (a fixed departLane 3 on a one-lane edge), drawn per second with
// probability 0.1 from SUMO's seed: in the 6.35 s of a cpm_intersection episode it sends one on some seeds only
// (on seeds 1 and 5 of 0..5 with SUMO 1.15). Those runs fail; the others finish and make the medians.
fs::path scenarioWithBadFlow() {
  const fs::path routes = scratch("bad_flow.rou.xml");
  std::ofstream(routes) << "<routes>\n  <flow id=\"bad\" begin=\"0\" end=\"3600\" probability=\"0.1\" "
                           "departLane=\"3\">\n    <route edges=\"L4 L6 L8\"/>\n  </flow>\n</routes>\n";
  const fs::path scenario = scratch("bad_flow.json");
  std::ofstream(scenario) << nlohmann::json{{"name", "cpm_intersection_bad_flow"},
                                            {"net", kNetDir + "cpm.net.xml"},
                                            {"routes", {kNetDir + "cpm_intersection.rou.xml", routes.string()}},
                                            {"additional", {kNetDir + "cpm_vtypes.add.xml"}},
                                            {"agents", 4},
                                            {"episode_steps", 128},
                                            {"spawn", "first_half"},
                                            {"rules", "training"}}
                                 .dump();
  return scenario;
}

TEST(SumoFailure, XpmarlEvalReportsAFailedRunBySeedAndFinishesTheOthers) {
  const fs::path scenario = scenarioWithBadFlow();
  auto evaluate = [&](int jobs) {
    const std::string tag = "jobs" + std::to_string(jobs);
    const fs::path err = scratch(tag + ".err");
    const std::string command = kEval + " --controller rule --runs 6 --scenario " + scenario.string() + " --jobs " +
                                std::to_string(jobs) + " --metrics-output " + scratch(tag + ".json").string() +
                                " --markdown " + scratch(tag + ".md").string() + " --runs-output " +
                                scratch(tag + ".csv").string() + " --quiet > /dev/null 2> " + err.string();
    EXPECT_EQ(exitCode(std::system(command.c_str())), 2) << slurp(err);
    return tag;
  };
  const std::string one = evaluate(1), two = evaluate(2);
  for (const char* ext : {".json", ".md", ".csv", ".err"})
    EXPECT_EQ(slurp(scratch(one + ext)), slurp(scratch(two + ext))) << ext;

  const nlohmann::json report = nlohmann::json::parse(slurp(scratch(one + ".json")));
  const nlohmann::json& model = report.at("models").at(0);
  const nlohmann::json& failed = model.at("failed_runs");
  ASSERT_GE(failed.size(), 1u);
  ASSERT_LE(failed.size(), 4u) << "too few runs finished for this test to say anything";
  EXPECT_EQ(report.at("failed_runs"), failed.size());
  EXPECT_EQ(model.at("runs").size() + failed.size(), 6u);
  std::vector<std::string> expected_lines;
  for (const auto& f : failed) {
    const std::string message = f.at("message").get<std::string>();
    EXPECT_EQ(message.rfind("SUMO Simulation.step: Invalid departlane definition for vehicle 'bad.", 0), 0u) << message;
    EXPECT_GT(f.at("step").get<int>(), 0);
    EXPECT_LT(f.at("step").get<int>(), 127);
    expected_lines.push_back("xpmarl-eval: error: rule seed " + f.at("seed").dump() + ": step " + f.at("step").dump() +
                             " failed: " + message);
    for (const auto& r : model.at("runs")) EXPECT_NE(r.at("seed"), f.at("seed"));
  }
  EXPECT_EQ(lines(slurp(scratch(one + ".err"))), expected_lines);
  // The finished runs are whole and make the medians; the CSV holds them only.
  for (const auto& r : model.at("runs")) EXPECT_EQ(r.at("steps"), 127);
  EXPECT_EQ(lines(slurp(scratch(one + ".csv"))).size(), 1 + model.at("runs").size());
  EXPECT_TRUE(model.at("collision_rate_total").at("median").is_number());
  const std::string md = slurp(scratch(one + ".md"));
  EXPECT_NE(md.find("Failed runs, not in the medians:"), std::string::npos) << md;
  EXPECT_NE(md.find("- rule seed " + failed.at(0).at("seed").dump() + ": step "), std::string::npos) << md;
}

}  // namespace
