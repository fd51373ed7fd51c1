#include "xp/communication_noise.h"

#include <cmath>
#include <string>

#include "core/error.h"

namespace xpmarl {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

// Uniform in (0, 1]: the top 53 bits, shifted off zero so that log() is finite.
double uniformOpenClosed(std::mt19937_64& rng) { return (static_cast<double>(rng() >> 11) + 1.0) * 0x1.0p-53; }

}  // namespace

SlotNoise::SlotNoise(CommunicationNoiseDef def, std::uint64_t seed) : def_(def), rng_(seed) {
  std::string problems;
  if (!(def.level >= 0.0) || !std::isfinite(def.level))
    problems += " level must be finite and >= 0 (got " + std::to_string(def.level) + ");";
  if (!(def.max_speed > 0.0) || !std::isfinite(def.max_speed))
    problems += " max_speed must be finite and > 0 (got " + std::to_string(def.max_speed) + ");";
  if (!(def.max_steering > 0.0) || !std::isfinite(def.max_steering))
    problems += " max_steering must be finite and > 0 (got " + std::to_string(def.max_steering) + ");";
  if (!problems.empty()) throw Error("CommunicationNoiseDef:" + problems);
  const double sv = def.level * def.max_speed, sd = def.level * def.max_steering;
  stddev_ = def.reference_layout_quirk ? std::array<double, 4>{sv, sv, sd, sd} : std::array<double, 4>{sv, sd, sv, sd};
}

void SlotNoise::drawFour(double* out) {
  // Box-Muller, two normals per pair of uniforms.
  for (int k = 0; k < 4; k += 2) {
    const double r = std::sqrt(-2.0 * std::log(uniformOpenClosed(rng_)));
    const double phi = kTwoPi * uniformOpenClosed(rng_);
    out[k] = r * std::cos(phi);
    out[k + 1] = r * std::sin(phi);
  }
}

void SlotNoise::add(const double* z, Eigen::Ref<Eigen::RowVectorXd> slots,
                    const std::array<bool, 2>& communicated) const {
  if (slots.size() != 4) throw Error("SlotNoise: expected 4 action slots, got " + std::to_string(slots.size()));
  for (int k = 0; k < 4; ++k)
    if (def_.reference_layout_quirk || communicated[k / 2]) slots[k] += stddev_[k] * z[k];
}

void SlotNoise::apply(Eigen::Ref<Eigen::RowVectorXd> slots, const std::array<bool, 2>& communicated) {
  double z[4];
  drawFour(z);
  add(z, slots, communicated);
}

void SlotNoise::beginStep(int n_agents) {
  if (n_agents < 0) throw Error("SlotNoise::beginStep: negative agent count");
  step_normals_.resize(4 * static_cast<std::size_t>(n_agents));
  step_used_.assign(static_cast<std::size_t>(n_agents), 0);
  for (int a = 0; a < n_agents; ++a) drawFour(&step_normals_[4 * static_cast<std::size_t>(a)]);
}

void SlotNoise::apply(int agent, Eigen::Ref<Eigen::RowVectorXd> slots, const std::array<bool, 2>& communicated) const {
  if (agent < 0 || 4 * static_cast<std::size_t>(agent) >= step_normals_.size())
    throw Error("SlotNoise::apply: agent " + std::to_string(agent) + " has no noise drawn for this step");
  if (step_used_[agent])
    throw Error("SlotNoise::apply: the noise of agent " + std::to_string(agent) +
                " was already used; call beginStep(n_agents) once per step");
  step_used_[agent] = 1;
  add(&step_normals_[4 * static_cast<std::size_t>(agent)], slots, communicated);
}

}  // namespace xpmarl
