// evaluation/contact_analysis.py on hand-made run files: the struck vehicle counts as observed in a step only when
// its centre distance (from the FCD's front bumpers) is at most the larger of the two observed neighbour
// distances of the row the agent acted on; the commanded speeds are read from the observation rows, of one run or
// several.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

// An --obs-output row whose neighbour distances (features 20 and 31, divided by 0.45) are d1, d2 and whose
// distance to the right bound (feature 9) is right.
std::string obsRow(int step, int agent, double d1, double d2, double speed, double steering = 0.0,
                   double right = 0.0) {
  nlohmann::json o = nlohmann::json::array();
  for (int i = 0; i < 32; ++i) o.push_back(i == 20 ? d1 / 0.45 : i == 31 ? d2 / 0.45 : i == 9 ? right / 0.45 : 0.0);
  return nlohmann::json{{"step", step}, {"agent", agent}, {"rank", nullptr}, {"observation", o},
                        {"action", {speed, steering}}}
             .dump() +
         "\n";
}

TEST(ContactAnalysis, AStruckVehicleIsObservedOnlyWithinTheObservedDistances) {
  const fs::path dir = fs::temp_directory_path() / ("xpmarl_contact_analysis_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  // Agent 0 heads east (SUMO angle 90): its centre at x = 0.1 t (front bumper 0.08 m ahead); bg0 stands with
  // its centre at x = 0.4. Centre distances at timesteps 0, 1, 2: 0.40, 0.30, 0.20; the contact is at step 3.
  std::ostringstream fcd;
  fcd << "<fcd-export>\n";
  for (int t = 0; t <= 3; ++t)
    fcd << "<timestep time=\"" << 0.05 * t << "\"><vehicle id=\"cav0.0\" x=\"" << 0.08 + 0.1 * t
        << "\" y=\"0\" angle=\"90\" speed=\"2\"/><vehicle id=\"cav1.0\" x=\"5\" y=\"5\" angle=\"0\" speed=\"0.5\"/>"
        << "<vehicle id=\"bg0\" x=\"0.48\" y=\"0\" angle=\"90\" speed=\"0\"/></timestep>\n";
  fcd << "</fcd-export>\n";
  std::ofstream(dir / "fcd.xml") << fcd.str();
  std::ofstream(dir / "ev.csv") << "step,event,agent,vehicle,contact\n-1,spawn,0,,\n3,collision,0,bg0,cav_into_vehicle\n"
                                   "3,collision,1,bg1,vehicle_into_cav\n";
  // Step s acts on timestep s - 1: step 1 sees 0.40 within 0.6 (observed), step 2 sees 0.30 beyond 0.2 (not),
  // step 3 sees 0.20 within 0.2 (observed) and commands 0.02 m/s.
  std::ofstream(dir / "obs.jsonl") << obsRow(1, 0, 0.5, 0.6, 0.8) << obsRow(1, 1, 1, 1, 0.5) << obsRow(2, 0, 0.1, 0.2, 0.7)
                                   << obsRow(2, 1, 1, 1, 0.5) << obsRow(3, 0, 0.2, 0.3, 0.02) << obsRow(3, 1, 1, 1, 0.5);
  const std::string cmd = "/usr/bin/python3 " XPMARL_SOURCE_DIR "/evaluation/contact_analysis.py " +
                          (dir / "obs.jsonl").string() + " --events " + (dir / "ev.csv").string() + " --fcd " +
                          (dir / "fcd.xml").string() + " --before 3 --json " + (dir / "out.json").string() +
                          " > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream in(dir / "out.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("contacts"), 1);  // the vehicle_into_cav row is not one
  EXPECT_EQ(j.at("steps_checked"), 3);
  EXPECT_NEAR(j.at("struck_observed_share").get<double>(), 2.0 / 3.0, 1e-12);
  EXPECT_EQ(j.at("struck_standing_at_step_before"), 1);
  EXPECT_NEAR(j.at("commanded_speed_at_step_before_median").get<double>(), 0.02, 1e-12);
  EXPECT_NEAR(j.at("commanded_below_standing_share").get<double>(), 1.0 / 6.0, 1e-12);
  EXPECT_EQ(j.at("agent_steps"), 6);
  EXPECT_NEAR(j.at("commanded_speed_percentiles").at("50").get<double>(), 0.5, 1e-12);
  // Without --events and --fcd: the commanded speeds alone, over every file given.
  const std::string speeds = "/usr/bin/python3 " XPMARL_SOURCE_DIR "/evaluation/contact_analysis.py " +
                             (dir / "obs.jsonl").string() + " " + (dir / "obs.jsonl").string() + " --json " +
                             (dir / "speeds.json").string() + " > /dev/null";
  ASSERT_EQ(std::system(speeds.c_str()), 0);
  std::ifstream in2(dir / "speeds.json");
  const nlohmann::json k = nlohmann::json::parse(in2);
  EXPECT_EQ(k.at("agent_steps"), 12);
  EXPECT_FALSE(k.contains("contacts"));
  EXPECT_NEAR(k.at("commanded_below_standing_share").get<double>(), 1.0 / 6.0, 1e-12);
  fs::remove_all(dir);
}

TEST(ContactAnalysis, TightRightTurnsGiveTheMarginToTheRightBound) {
  const fs::path dir = fs::temp_directory_path() / ("xpmarl_contact_tight_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  // Steering -0.4 and -0.35 count as tight right turns (below -0.3); -0.2 and a left turn of 0.5 do not.
  std::ofstream(dir / "obs.jsonl") << obsRow(1, 0, 1, 1, 0.6, -0.4, 0.001) << obsRow(1, 1, 1, 1, 0.6, -0.35, 0.011)
                                   << obsRow(2, 0, 1, 1, 0.6, -0.2, 0.0005) << obsRow(2, 1, 1, 1, 0.6, 0.5, 0.0);
  const auto analyse = [&](const std::string& options) {
    const std::string cmd = "/usr/bin/python3 " XPMARL_SOURCE_DIR "/evaluation/contact_analysis.py " +
                            (dir / "obs.jsonl").string() + options + " --json " + (dir / "out.json").string() +
                            " > /dev/null";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    std::ifstream in(dir / "out.json");
    return nlohmann::json::parse(in).at("tight_right_turns");
  };
  const nlohmann::json t = analyse("");
  EXPECT_EQ(t.at("agent_steps"), 2);
  EXPECT_NEAR(t.at("right_bound_mean").get<double>(), 0.006, 1e-12);
  EXPECT_NEAR(t.at("right_bound_min").get<double>(), 0.001, 1e-12);
  EXPECT_NEAR(t.at("right_bound_within_2mm_share").get<double>(), 0.5, 1e-12);
  const nlohmann::json wider = analyse(" --tight -0.1");
  EXPECT_EQ(wider.at("agent_steps"), 3);
  EXPECT_NEAR(wider.at("right_bound_min").get<double>(), 0.0005, 1e-12);
  fs::remove_all(dir);
}

}  // namespace
