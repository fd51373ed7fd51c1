#include "batch_stats.h"

#include <string>

#include <ATen/ATen.h>

#include "core/error.h"
#include "rl/mappo_config.h"
#include "rl/tanh_normal.h"
#include "xp/priority_ranker.h"

namespace xpmarl {
namespace {

// The share of the speed commands below kStopSpeed: the box transform of the latents in `field` (rl/tanh_normal.h).
// NaN where no fragment carries them.
double stopShare(const std::vector<Fragment>& batch, std::vector<float> Fragment::*field) {
  const ActionBox box = ActionBox::cpmDecision();
  const TanhNormal transform(at::zeros({1, box.dims()}), at::ones({1, box.dims()}), box);
  long rows = 0, stops = 0;
  for (const Fragment& f : batch) {
    const std::vector<float>& z = f.*field;
    if (z.empty()) continue;
    const std::int64_t n = static_cast<std::int64_t>(f.steps) * f.agents;
    if (static_cast<std::int64_t>(z.size()) != n * box.dims())
      throw Error("training: a fragment's latents do not match its steps and agents");
    const at::Tensor t = at::from_blob(const_cast<float*>(z.data()), {n, box.dims()}, at::kFloat);
    stops += transform.toAction(t).select(1, 0).lt(kStopSpeed).sum().item<std::int64_t>();
    rows += n;
  }
  return rows > 0 ? static_cast<double>(stops) / static_cast<double>(rows) : std::nan("");
}

void summarisePriorities(const std::vector<Fragment>& batch, BatchStats& s) {
  double spread = 0;
  long steps = 0, compared = 0, changed = 0;
  for (const Fragment& f : batch) {
    if (!f.has_priority || f.agents < 1) continue;
    std::vector<int> previous;
    std::vector<double> scores(static_cast<std::size_t>(f.agents));
    for (int t = 0; t < f.steps; ++t) {
      double mean = 0, sq = 0;
      for (int a = 0; a < f.agents; ++a) {
        scores[a] = std::tanh(f.priority_z[static_cast<std::size_t>(t) * f.agents + a]);  // the score box (-1, 1)
        mean += scores[a] / f.agents;
      }
      for (double v : scores) sq += (v - mean) * (v - mean);
      spread += std::sqrt(sq / f.agents);
      ++steps;
      std::vector<int> rank = rankByPriority(scores);
      const bool continues = t > 0 && !f.terminated[static_cast<std::size_t>(t - 1)] &&
                             !f.truncated[static_cast<std::size_t>(t - 1)];
      if (continues) {
        ++compared;
        changed += rank != previous;
      }
      previous = std::move(rank);
    }
  }
  if (steps > 0) s.score_spread = spread / static_cast<double>(steps);
  if (compared > 0) s.rank_changes = static_cast<double>(changed) / static_cast<double>(compared);
}

}  // namespace

BatchStats summarise(const std::vector<Fragment>& batch, std::size_t members) {
  BatchStats s;
  s.fragments_per_scenario.assign(members, 0);
  int inside = 0;
  for (const Fragment& f : batch) {
    if (f.scenario < 0 || static_cast<std::size_t>(f.scenario) >= members)
      throw Error("training: a fragment of scenario " + std::to_string(f.scenario) + ", the mixture has " +
                  std::to_string(members));
    ++s.fragments_per_scenario[static_cast<std::size_t>(f.scenario)];
    s.background += static_cast<double>(f.background) / static_cast<double>(batch.size());
    for (const EpisodeStat& e : f.episodes) {
      ++s.episodes;
      s.mean_reward += e.mean_agent_return;
      s.collision_rate += e.collided ? 1.0 : 0.0;
      s.agent_agent += e.agent_agent ? 1.0 : 0.0;
      s.agent_lane += e.agent_lane ? 1.0 : 0.0;
      s.agent_vehicle += e.agent_vehicle ? 1.0 : 0.0;
      s.mean_length += e.length;
      if (!e.played_on) {
        ++inside;
        s.mean_reward_inside += e.mean_agent_return;
      }
    }
  }
  if (s.episodes > 0) {
    s.mean_reward /= s.episodes;
    s.collision_rate /= s.episodes;
    s.agent_agent /= s.episodes;
    s.agent_lane /= s.episodes;
    s.agent_vehicle /= s.episodes;
    s.mean_length /= s.episodes;
  }
  if (inside > 0) s.mean_reward_inside /= inside;
  summarisePriorities(batch, s);
  s.stop_share = stopShare(batch, &Fragment::decision_z);
  s.teacher_stop_share = stopShare(batch, &Fragment::teacher_z);
  return s;
}

}  // namespace xpmarl
