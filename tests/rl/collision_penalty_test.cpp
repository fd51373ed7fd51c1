// collision_penalty (training/train_config.h): the rewards the PPO update learns from cost a step in a
// collision (collision_penalty - 1) more than SPEC §5's clamped reward, and nothing else changes: the same
// fragment collected with penalty 1 and 5 has the same observations and actions, rewards that differ by
// exactly -4 on the collision steps of the agents in the collision (only on steps that end an episode, as a
// collision does under the training rules) and nowhere else, and the same logged episode returns.
#include <gtest/gtest.h>

#include <cmath>

#include "fragment_collector.h"
#include "mappo_trainer.h"

namespace xpmarl {
namespace {

TEST(CollisionPenalty, CostsTheCollisionStepsExactlyTheExtraAndChangesNothingElse) {
  TrainConfig base;
  base.model = "m2";
  base.seed = 13;
  base.fragment_steps = 128;
  base.frames_per_iteration = 128;
  TrainConfig harsh = base;
  harsh.collision_penalty = 5.0;
  MappoTrainer trainer(base, 4, 1);  // fresh networks: they collide often
  Fragment a = FragmentCollector(base).collect(trainer.policies(), 0, 0, 0);
  Fragment b = FragmentCollector(harsh).collect(trainer.policies(), 0, 0, 0);
  ASSERT_EQ(a.decision_obs, b.decision_obs);
  ASSERT_EQ(a.decision_z, b.decision_z);
  ASSERT_EQ(a.terminated, b.terminated);
  ASSERT_EQ(a.rewards.size(), b.rewards.size());
  const int n = a.agents;
  int penalised = 0;
  for (std::size_t k = 0; k < a.rewards.size(); ++k) {
    const float d = b.rewards[k] - a.rewards[k];
    if (d == 0.f) continue;
    EXPECT_NEAR(d, -4.0f, 1e-5f) << "row " << k;
    EXPECT_TRUE(a.terminated[k / n]) << "a penalised step that ends no episode, step " << k / n;
    ++penalised;
  }
  EXPECT_GT(penalised, 0) << "no collision in the fragment: the test would prove nothing";
  ASSERT_EQ(a.episodes.size(), b.episodes.size());
  for (std::size_t e = 0; e < a.episodes.size(); ++e)
    EXPECT_EQ(a.episodes[e].mean_agent_return, b.episodes[e].mean_agent_return) << "episode " << e;
}

}  // namespace
}  // namespace xpmarl
