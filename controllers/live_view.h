#pragma once
// The live view of `xpmarl-sumo --gui`: what sumo-gui draws besides SUMO's own picture, updated every step.
// - At start the view is fitted to the network.
// - CAVs are coloured by priority position (priorityColor: red acts first, through yellow, green and cyan, to
//   blue, which acts last); without priorities (m2, m3, rule) every CAV is magenta. SUMO-driven vehicles are
//   light grey.
// - A line joins each CAV to every higher-ranked observed neighbour whose actions it receives in its action
//   slots (the neighbours its decision was made with).
// - realtime: each step lasts at least 50 ms of wall time. screenshot_dir: a PNG frame every
//   screenshot_every steps, frame_<step>.png (sumo-gui writes it after it has drawn the step).
#include <chrono>
#include <set>
#include <string>
#include <vector>

#include "env/xp_env.h"
#include "sim/sumo_bridge.h"

namespace xpmarl {

struct LiveViewDef {
  bool realtime = false;
  double step_seconds = 0.05;
  std::string screenshot_dir;  // empty: no frames
  int screenshot_every = 1;
};

// The colour of the agent acting `position`-th (0 = first) of `agents`.
SumoColor priorityColor(int position, int agents);
inline constexpr SumoColor kUnrankedCavColor{255, 0, 255, 255};
inline constexpr SumoColor kSumoVehicleColor{200, 200, 200, 255};

class LiveView {
 public:
  LiveView(const LiveViewDef& def, SumoBridge& sumo);
  // After the reset: fits the view and draws the first state.
  void start(const XpEnv& env);
  // After step `step` (1 = the first): rank of the decision just executed (rank[0] acted first; empty: no
  // priorities) and the neighbours that decision saw (EnvStep::neighbours before the step).
  void update(const XpEnv& env, int step, const std::vector<int>& rank,
              const std::vector<std::array<int, 2>>& decision_neighbours);

 private:
  void colourVehicles(const XpEnv& env, const std::vector<int>& position);
  void drawLinks(const XpEnv& env, const std::vector<int>& position,
                 const std::vector<std::array<int, 2>>& neighbours);

  LiveViewDef def_;
  SumoBridge& sumo_;
  std::set<std::string> links_;            // polyline ids drawn last step
  std::set<std::string> coloured_sumo_;    // SUMO vehicles already coloured
  std::chrono::steady_clock::time_point next_step_;
};

}  // namespace xpmarl
