#include "xp/communication_noise.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "core/error.h"

namespace xpmarl {
namespace {

constexpr int kDraws = 100000;
constexpr double kSigmaV = 0.1;
constexpr double kSigmaDelta = 0.1 * 0.6108652381980153;  // 0.0611 rad

struct SlotStats {
  std::array<double, 4> mean{}, stddev{};
  std::array<int, 4> untouched{};  // draws that left the slot exactly at 0
};

SlotStats measure(const CommunicationNoiseDef& def, const std::array<bool, 2>& communicated) {
  SlotNoise noise(def, 12345);
  std::array<double, 4> sum{}, sum2{};
  SlotStats s;
  Eigen::RowVectorXd slots(4);
  for (int i = 0; i < kDraws; ++i) {
    slots.setZero();
    noise.apply(slots, communicated);
    for (int k = 0; k < 4; ++k) {
      sum[k] += slots[k];
      sum2[k] += slots[k] * slots[k];
      if (slots[k] == 0.0) ++s.untouched[k];
    }
  }
  for (int k = 0; k < 4; ++k) {
    s.mean[k] = sum[k] / kDraws;
    s.stddev[k] = std::sqrt(sum2[k] / kDraws - s.mean[k] * s.mean[k]);
  }
  return s;
}

void expectGaussian(const SlotStats& s, int k, double sigma) {
  EXPECT_NEAR(s.mean[k], 0.0, 4.0 * sigma / std::sqrt(kDraws)) << "slot " << k;
  EXPECT_NEAR(s.stddev[k], sigma, 0.02 * sigma) << "slot " << k;
  EXPECT_EQ(s.untouched[k], 0) << "slot " << k;
}

TEST(CommunicationNoise, CorrectLayoutStatistics) {
  const SlotStats s = measure(CommunicationNoiseDef{}, {true, true});
  expectGaussian(s, 0, kSigmaV);
  expectGaussian(s, 1, kSigmaDelta);
  expectGaussian(s, 2, kSigmaV);
  expectGaussian(s, 3, kSigmaDelta);
}

TEST(CommunicationNoise, CorrectLayoutLeavesPlaceholdersUntouched) {
  const SlotStats s = measure(CommunicationNoiseDef{}, {false, true});
  EXPECT_EQ(s.untouched[0], kDraws);
  EXPECT_EQ(s.untouched[1], kDraws);
  expectGaussian(s, 2, kSigmaV);
  expectGaussian(s, 3, kSigmaDelta);
  const SlotStats none = measure(CommunicationNoiseDef{}, {false, false});
  for (int k = 0; k < 4; ++k) EXPECT_EQ(none.untouched[k], kDraws);
}

TEST(CommunicationNoise, ReferenceQuirkLayoutAndPlaceholders) {
  CommunicationNoiseDef def;
  def.reference_layout_quirk = true;
  // Nobody communicated, yet all 4 slots get noise, laid out [sv, sv, sd, sd].
  const SlotStats s = measure(def, {false, false});
  expectGaussian(s, 0, kSigmaV);
  expectGaussian(s, 1, kSigmaV);      // delta_nb1 gets the speed std
  expectGaussian(s, 2, kSigmaDelta);  // v_nb2 gets the steering std
  expectGaussian(s, 3, kSigmaDelta);
  SlotNoise n(def, 1);
  EXPECT_EQ(n.slotStddev(), (std::array<double, 4>{kSigmaV, kSigmaV, kSigmaDelta, kSigmaDelta}));
  SlotNoise c(CommunicationNoiseDef{}, 1);
  EXPECT_EQ(c.slotStddev(), (std::array<double, 4>{kSigmaV, kSigmaDelta, kSigmaV, kSigmaDelta}));
}

TEST(CommunicationNoise, NoiseIsAddedToTheSlotValues) {
  SlotNoise a(CommunicationNoiseDef{}, 3), b(CommunicationNoiseDef{}, 3);
  Eigen::RowVectorXd zero = Eigen::RowVectorXd::Zero(4), shifted(4);
  shifted << 0.5, -0.2, 0.8, 0.1;
  const Eigen::RowVectorXd before = shifted;
  a.apply(zero, {true, true});
  b.apply(shifted, {true, true});
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(shifted[k] - before[k], zero[k], 1e-15);
}

TEST(CommunicationNoise, StepDrawsAreInAgentIndexOrderWhateverTheApplyOrder) {
  SlotNoise step(CommunicationNoiseDef{}, 77), fresh(CommunicationNoiseDef{}, 77);
  constexpr int kN = 5;
  step.beginStep(kN);
  Eigen::MatrixXd expected(kN, 4);
  for (int a = 0; a < kN; ++a) {
    Eigen::RowVectorXd s = Eigen::RowVectorXd::Zero(4);
    fresh.apply(s, {true, true});
    expected.row(a) = s;
  }
  for (int a : {3, 0, 4, 1, 2}) {
    Eigen::RowVectorXd s = Eigen::RowVectorXd::Zero(4);
    step.apply(a, s, {true, true});
    for (int k = 0; k < 4; ++k) EXPECT_EQ(s[k], expected(a, k)) << "agent " << a << " slot " << k;
  }
}

TEST(CommunicationNoise, StepValuesServeOneApply) {
  SlotNoise n(CommunicationNoiseDef{}, 1);
  Eigen::RowVectorXd s = Eigen::RowVectorXd::Zero(4);
  EXPECT_THROW(n.apply(0, s, {true, true}), Error);  // no beginStep yet
  n.beginStep(2);
  n.apply(1, s, {true, true});
  EXPECT_THROW(n.apply(1, s, {true, true}), Error);  // forgotten beginStep
  EXPECT_THROW(n.apply(2, s, {true, true}), Error);  // out of range
  n.beginStep(2);
  EXPECT_NO_THROW(n.apply(1, s, {true, true}));
}

TEST(CommunicationNoise, SameSeedSameNoise) {
  SlotNoise a(CommunicationNoiseDef{}, 9), b(CommunicationNoiseDef{}, 9), c(CommunicationNoiseDef{}, 10);
  Eigen::RowVectorXd x = Eigen::RowVectorXd::Zero(4), y = x, z = x;
  a.apply(x, {true, true});
  b.apply(y, {true, true});
  c.apply(z, {true, true});
  EXPECT_EQ(x, y);
  EXPECT_NE(x, z);
}

TEST(CommunicationNoise, WrongSlotCountThrows) {
  SlotNoise n(CommunicationNoiseDef{}, 1);
  Eigen::RowVectorXd s = Eigen::RowVectorXd::Zero(3);
  EXPECT_THROW(n.apply(s, {true, true}), Error);
}

TEST(CommunicationNoise, InvalidDefReportsEveryProblem) {
  CommunicationNoiseDef def;
  def.level = -0.1;
  def.max_steering = 0.0;
  try {
    SlotNoise n(def, 1);
    FAIL() << "expected Error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("level"), std::string::npos);
    EXPECT_NE(what.find("max_steering"), std::string::npos);
  }
  def = CommunicationNoiseDef{};
  def.level = 0.0;  // zero noise is allowed
  EXPECT_NO_THROW(SlotNoise(def, 1));
}

}  // namespace
}  // namespace xpmarl
