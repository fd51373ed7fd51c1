#include "live_view.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <thread>

#include "xp/priority_ranker.h"

namespace xpmarl {
namespace {

constexpr SumoColor kLinkColor{0, 0, 0, 230};
constexpr double kLinkWidth = 0.012;  // m; a CAV is 0.08 m wide
constexpr int kLinkLayer = 110;       // above roads and vehicles

std::string linkId(int agent, int slot) { return "xpmarl_link_" + std::to_string(agent) + "_" + std::to_string(slot); }

}  // namespace

SumoColor priorityColor(int position, int agents) {
  // Hue from 0 (red) to 240 degrees (blue), full saturation and value.
  const double t = agents > 1 ? static_cast<double>(position) / (agents - 1) : 0.0;
  const double h = 240.0 * std::clamp(t, 0.0, 1.0) / 60.0;
  const double x = 1.0 - std::fabs(std::fmod(h, 2.0) - 1.0);
  double r = 0, g = 0, b = 0;
  if (h < 1) r = 1, g = x;
  else if (h < 2) r = x, g = 1;
  else if (h < 3) g = 1, b = x;
  else b = 1, g = x;  // h in [3, 4]
  auto byte = [](double v) { return static_cast<unsigned char>(std::lround(255.0 * v)); };
  return {byte(r), byte(g), byte(b), 255};
}

LiveView::LiveView(const LiveViewDef& def, SumoBridge& sumo) : def_(def), sumo_(sumo) {}

void LiveView::start(const XpEnv& env) {
  sumo_.fitViewToNetwork();
  update(env, 0, {}, env.last().neighbours);
  next_step_ = std::chrono::steady_clock::now();
}

void LiveView::update(const XpEnv& env, int step, const std::vector<int>& rank,
                      const std::vector<std::array<int, 2>>& decision_neighbours) {
  const std::vector<int> position = rank.empty() ? std::vector<int>(env.agentCount(), -1) : priorityPosition(rank);
  colourVehicles(env, position);
  drawLinks(env, position, decision_neighbours);
  if (!def_.screenshot_dir.empty() && step % std::max(1, def_.screenshot_every) == 0) {
    char name[32];
    std::snprintf(name, sizeof name, "/frame_%06d.png", step);
    sumo_.screenshot(def_.screenshot_dir + name);
  }
  if (def_.realtime && step > 0) {
    next_step_ += std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(def_.step_seconds));
    std::this_thread::sleep_until(next_step_);
  }
}

void LiveView::colourVehicles(const XpEnv& env, const std::vector<int>& position) {
  const CoSimulation& sim = env.sim();
  const int n = env.agentCount();
  for (int i = 0; i < n; ++i)
    sumo_.setVehicleColor(sim.agentSumoId(i), position[i] < 0 ? kUnrankedCavColor : priorityColor(position[i], n));
  std::set<std::string> present;
  for (const BackgroundVehicle& v : sim.background()) {
    present.insert(v.id);
    if (coloured_sumo_.insert(v.id).second) sumo_.setVehicleColor(v.id, kSumoVehicleColor);
  }
  // Forget the ones that left, so a later vehicle with the same id is coloured again.
  for (auto it = coloured_sumo_.begin(); it != coloured_sumo_.end();)
    it = present.count(*it) ? std::next(it) : coloured_sumo_.erase(it);
}

void LiveView::drawLinks(const XpEnv& env, const std::vector<int>& position,
                         const std::vector<std::array<int, 2>>& neighbours) {
  const CoSimulation& sim = env.sim();
  const int n = env.agentCount();
  std::set<std::string> drawn;
  for (int i = 0; i < n && i < static_cast<int>(neighbours.size()); ++i) {
    if (position[i] < 0) continue;
    for (int k = 0; k < 2; ++k) {
      const int j = neighbours[i][k];
      if (j < 0 || j >= n || position[j] >= position[i]) continue;
      const std::string id = linkId(i, k);
      sumo_.setPolyline(id, {sim.agentBox(i).center_world, sim.agentBox(j).center_world}, kLinkColor, kLinkWidth, kLinkLayer);
      drawn.insert(id);
    }
  }
  for (const std::string& id : links_)
    if (!drawn.count(id)) sumo_.removePolyline(id, kLinkLayer);
  links_ = std::move(drawn);
}

}  // namespace xpmarl
