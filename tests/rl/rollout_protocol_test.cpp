// The rollout stream's messages (training/rollout_protocol.h): every encoder/decoder pair round-trips, every
// malformed payload is refused with a ProtocolError that says why, and a decoder fuzzed with random and
// mutated payloads (bounded in count) never crashes and never accepts an inconsistent fragment.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "rollout_protocol.h"

namespace xpmarl {
namespace {

// A consistent fragment: 3 steps, 2 agents, M1 layout (36 + priority), an episode end at step 1.
Fragment sample() {
  Fragment f;
  f.policy_version = 7;
  f.iteration = 4;
  f.index = 2;
  f.steps = 3;
  f.agents = 2;
  f.decision_width = 36;
  f.has_priority = true;
  for (int i = 0; i < 3 * 2 * 36; ++i) f.decision_obs.push_back(0.01f * i);
  for (int i = 0; i < 3 * 2 * 2; ++i) f.decision_z.push_back(-0.5f + 0.1f * i);
  for (int i = 0; i < 3 * 2 * 32; ++i) f.priority_obs.push_back(0.02f * i);
  for (int i = 0; i < 3 * 2; ++i) f.priority_z.push_back(0.3f * i);
  for (int i = 0; i < 3 * 2; ++i) f.decision_logp.push_back(-1.0f - 0.1f * i);
  for (int i = 0; i < 3 * 2; ++i) f.priority_logp.push_back(-0.7f + 0.2f * i);
  for (int i = 0; i < 3 * 2; ++i) f.rewards.push_back(0.05f * i);
  for (int i = 0; i < 3 * 2 * 2; ++i) f.teacher_z.push_back(0.4f - 0.05f * i);
  f.terminated = {0, 1, 0};
  f.truncated = {0, 0, 1};
  f.bootstrap_steps = {2};
  f.bootstrap_decision_obs.assign(2 * 36, 0.5f);
  f.bootstrap_priority_obs.assign(2 * 32, 0.25f);
  f.scenario = 3;
  f.background = 12;
  f.episodes = {{1.5, true, 2, false, false, false, true}, {0.2, false, 60, true}};
  return f;
}

std::string whyRefused(const std::string& payload) {
  try {
    decodeFragment(payload);
  } catch (const ProtocolError& e) {
    return e.what();
  }
  return "";
}

TEST(RolloutProtocol, FragmentRoundTripsExactly) {
  const Fragment f = sample();
  const Fragment g = decodeFragment(encodeFragment(f));
  EXPECT_EQ(g.policy_version, 7u);
  EXPECT_EQ(g.iteration, 4);
  EXPECT_EQ(g.index, 2);
  EXPECT_EQ(g.decision_obs, f.decision_obs);
  EXPECT_EQ(g.decision_z, f.decision_z);
  EXPECT_EQ(g.priority_obs, f.priority_obs);
  EXPECT_EQ(g.priority_z, f.priority_z);
  EXPECT_EQ(g.decision_logp, f.decision_logp);
  EXPECT_EQ(g.priority_logp, f.priority_logp);
  EXPECT_EQ(g.rewards, f.rewards);
  EXPECT_EQ(g.teacher_z, f.teacher_z);
  Fragment unlabelled = f;
  unlabelled.teacher_z.clear();
  EXPECT_TRUE(decodeFragment(encodeFragment(unlabelled)).teacher_z.empty());
  EXPECT_EQ(g.terminated, f.terminated);
  EXPECT_EQ(g.truncated, f.truncated);
  EXPECT_EQ(g.bootstrap_steps, f.bootstrap_steps);
  EXPECT_EQ(g.bootstrap_decision_obs, f.bootstrap_decision_obs);
  ASSERT_EQ(g.episodes.size(), 2u);
  EXPECT_EQ(g.episodes[0].mean_agent_return, 1.5);
  EXPECT_TRUE(g.episodes[0].collided);
  EXPECT_FALSE(g.episodes[0].agent_agent);
  EXPECT_FALSE(g.episodes[0].agent_lane);
  EXPECT_TRUE(g.episodes[0].agent_vehicle);
  EXPECT_EQ(g.scenario, 3);
  EXPECT_EQ(g.background, 12);
  EXPECT_FALSE(g.episodes[0].played_on);
  EXPECT_EQ(g.episodes[1].length, 60);  // played on past the 3 steps: allowed
  EXPECT_TRUE(g.episodes[1].played_on);
}

TEST(RolloutProtocol, SmallMessagesRoundTripAndCheckTheirFields) {
  EXPECT_EQ(decodeHello(encodeHello({kProtocolVersion, 99})).pid, 99u);
  EXPECT_THROW(decodeHello(encodeHello({kProtocolVersion + 1, 99})), ProtocolError);
  const Task t = decodeTask(encodeTask({3, 10, 31}));
  EXPECT_EQ(t.version, 3u);
  EXPECT_EQ(t.iteration, 10);
  EXPECT_EQ(t.index, 31);
  EXPECT_THROW(decodeTask(encodeTask({3, -1, 0})), ProtocolError);
  EXPECT_THROW(decodeTask(encodeTask({3, 1, 0}) + "x"), ProtocolError);  // trailing byte
  const auto [v, bytes] = decodeWeights(encodeWeights(12, "policy"));
  EXPECT_EQ(v, 12u);
  EXPECT_EQ(bytes, "policy");
  EXPECT_THROW(decodeWeights(encodeWeights(12, "")), ProtocolError);
}

TEST(RolloutProtocol, HeaderChecksMagicTypeAndSize) {
  const std::string frame = encodeFrame(MessageType::Task, encodeTask({1, 2, 3}));
  ASSERT_EQ(frame.size(), kFrameHeader + 16);
  const auto* h = reinterpret_cast<const std::uint8_t*>(frame.data());
  EXPECT_EQ(decodeHeader(h).type, MessageType::Task);
  EXPECT_EQ(decodeHeader(h).length, 16u);
  std::string bad = frame;
  bad[0] = 'Y';
  EXPECT_THROW(decodeHeader(reinterpret_cast<const std::uint8_t*>(bad.data())), ProtocolError);
  bad = frame;
  bad[4] = 8;
  EXPECT_EQ(decodeHeader(reinterpret_cast<const std::uint8_t*>(bad.data())).type, MessageType::Done);
  bad[4] = 9;
  EXPECT_THROW(decodeHeader(reinterpret_cast<const std::uint8_t*>(bad.data())), ProtocolError);
  bad = frame;
  const std::uint32_t huge = kMaxPayload + 1;
  std::memcpy(&bad[5], &huge, 4);
  EXPECT_THROW(decodeHeader(reinterpret_cast<const std::uint8_t*>(bad.data())), ProtocolError);
}

TEST(RolloutProtocol, InconsistentFragmentsAreRefusedWithTheReason) {
  Fragment f = sample();
  f.rewards.pop_back();
  EXPECT_NE(whyRefused(encodeFragment(f)).find("'rewards' has 5 values"), std::string::npos);
  f = sample();
  f.decision_z[3] = std::nanf("");
  EXPECT_NE(whyRefused(encodeFragment(f)).find("NaN or Inf"), std::string::npos);
  f = sample();
  f.teacher_z.pop_back();
  EXPECT_NE(whyRefused(encodeFragment(f)).find("'teacher_z' has 11 values"), std::string::npos);
  f = sample();
  f.teacher_z[0] = std::nanf("");
  EXPECT_NE(whyRefused(encodeFragment(f)).find("NaN or Inf"), std::string::npos);
  f = sample();
  f.truncated = {0, 0, 0};
  EXPECT_NE(whyRefused(encodeFragment(f)).find("bootstrap steps"), std::string::npos);
  f = sample();
  f.terminated = {0, 1, 1};
  EXPECT_NE(whyRefused(encodeFragment(f)).find("end flags"), std::string::npos);
  f = sample();
  f.decision_width = 40;
  EXPECT_NE(whyRefused(encodeFragment(f)).find("implausible header"), std::string::npos);
  f = sample();
  f.episodes[0].length = 0;
  EXPECT_NE(whyRefused(encodeFragment(f)).find("episode record"), std::string::npos);
  f = sample();
  f.episodes[0].agent_vehicle = false;  // a collision of no kind
  EXPECT_NE(whyRefused(encodeFragment(f)).find("episode record"), std::string::npos);
  const std::string ok = encodeFragment(sample());
  EXPECT_NE(whyRefused(ok.substr(0, ok.size() - 1)).find("truncated message"), std::string::npos);
  EXPECT_NE(whyRefused(ok + "zz").find("trailing bytes"), std::string::npos);
}

// Bounded fuzzing: random payloads, and valid payloads with random bytes flipped, inserted or cut. Each either
// decodes to a fragment that passes the decoder's own consistency rules again, or is refused with a reason.
TEST(RolloutProtocol, FuzzedPayloadsNeverCrashAndAreRefusedWithAReason) {
  std::mt19937_64 rng(20261216);
  const std::string valid = encodeFragment(sample());
  int refused = 0, accepted = 0;
  for (int i = 0; i < 20000; ++i) {
    std::string p;
    if (i % 4 == 0) {
      p.resize(rng() % 600);
      for (char& c : p) c = static_cast<char>(rng());
    } else {
      p = valid;
      const int edits = 1 + static_cast<int>(rng() % 4);
      for (int e = 0; e < edits; ++e) {
        const std::size_t at = rng() % p.size();
        switch (rng() % 3) {
          case 0: p[at] = static_cast<char>(rng()); break;
          case 1: p.insert(at, 1, static_cast<char>(rng())); break;
          default: p.erase(at, 1 + rng() % 8); break;
        }
        if (p.empty()) p = "x";
      }
    }
    try {
      const Fragment f = decodeFragment(p);
      EXPECT_NO_THROW(decodeFragment(encodeFragment(f))) << "accepted a payload that does not round-trip";
      ++accepted;
    } catch (const ProtocolError& e) {
      EXPECT_GT(std::strlen(e.what()), 5u);
      ++refused;
    }
  }
  EXPECT_GT(refused, 15000);
  EXPECT_EQ(refused + accepted, 20000);
}

}  // namespace
}  // namespace xpmarl
