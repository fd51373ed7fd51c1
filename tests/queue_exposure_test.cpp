// evaluation/queue_exposure.py on a hand-made FCD file: a CAV counts as behind a standing (or slower) SUMO
// vehicle only when that vehicle is within --ahead metres along its heading and --side metres across it.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

TEST(QueueExposure, CountsOnlyTheVehicleJustAheadAndWhetherItStands) {
  const fs::path dir = fs::temp_directory_path() / ("xpmarl_queue_exposure_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  // SUMO angles: 0 = north, clockwise; 90 = east. The CAV at (0, 0) heads east at 0.8 m/s.
  std::ofstream(dir / "f.xml") << R"(<fcd-export>
  <timestep time="0.00">
    <vehicle id="cav0.0" x="0" y="0" angle="90" speed="0.8"/>
    <vehicle id="bg0" x="0.5" y="0.05" angle="90" speed="0.0"/>
  </timestep>
  <timestep time="0.05">
    <vehicle id="cav0.0" x="0" y="0" angle="90" speed="0.8"/>
    <vehicle id="bg0" x="0.5" y="0.4" angle="90" speed="0.0"/>
  </timestep>
  <timestep time="0.10">
    <vehicle id="cav0.0" x="0" y="0" angle="90" speed="0.8"/>
    <vehicle id="bg0" x="-0.5" y="0" angle="90" speed="0.0"/>
  </timestep>
  <timestep time="0.15">
    <vehicle id="cav0.0" x="0" y="0" angle="90" speed="0.8"/>
    <vehicle id="bg0" x="0.7" y="0" angle="90" speed="0.3"/>
  </timestep>
</fcd-export>
)";
  const std::string cmd = "/usr/bin/python3 " XPMARL_SOURCE_DIR "/evaluation/queue_exposure.py " +
                          (dir / "f.xml").string() + " --json " + (dir / "out.json").string() + " > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream in(dir / "out.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j.size(), 1u);
  EXPECT_EQ(j[0].at("cav_steps"), 4);
  // Step 0: standing just ahead. Step 1: beside (0.4 m across). Step 2: behind. Step 3: ahead, slower, moving.
  EXPECT_DOUBLE_EQ(j[0].at("standing_ahead_share").get<double>(), 0.25);
  EXPECT_DOUBLE_EQ(j[0].at("slower_ahead_share").get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(j[0].at("sumo_vehicles_per_step").get<double>(), 1.0);
  fs::remove_all(dir);
}

}  // namespace
