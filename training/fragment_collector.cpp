#include "fragment_collector.h"

#include <cmath>

#include <ATen/ATen.h>
#include <torch/types.h>

#include "env/xp_env.h"
#include "geometry/error.h"
#include "rl/policy_weights.h"
#include "rl/tanh_normal.h"
#include "rl/torch_policy.h"
#include "xp/action_propagator.h"
#include "xp/communication_noise.h"
#include "xp/opponent_modeling.h"
#include "xp/priority_ranker.h"
#include "xp/random_priority.h"

namespace xpmarl {
namespace {

// Seed streams of one fragment (deriveSeed(run seed, {iteration, index, stream, ...})).
enum Stream : std::uint64_t { kDecisionNoise = 1, kPriorityNoise = 2, kRandomRank = 3, kSlotNoise = 4, kReset = 5 };

// The decision actor as a DecisionPolicy that samples: each agent's standard normals are drawn once per step
// (beginStep), so every pass of one step (propagation levels, M3's two passes) uses the agent's own noise,
// and the latent of the last pass that served an agent is its executed action's latent.
class SamplingActor final : public DecisionPolicy {
 public:
  SamplingActor(ActorNet actor, ActionBox box, std::uint64_t seed)
      : actor_(std::move(actor)), box_(std::move(box)), generator_(makeTorchGenerator(seed)) {}
  int observationSize() const override { return actor_->obsDim(); }
  void beginStep(int n) {
    n_ = n;
    noise_ = at::randn({n, 2}, generator_, at::kFloat);
    z_.assign(static_cast<std::size_t>(n) * 2, 0.f);
  }
  Eigen::MatrixX2d act(const ObservationBatch& rows, const std::vector<int>& agents) override {
    const int w = actor_->obsDim();
    at::Tensor batch = at::zeros({n_, w}, at::kFloat);
    float* dst = batch.data_ptr<float>();
    for (std::size_t k = 0; k < agents.size(); ++k)
      for (int c = 0; c < w; ++c) dst[agents[k] * w + c] = static_cast<float>(rows(static_cast<long>(k), c));
    torch::NoGradGuard no_grad;
    const NormalParams p = actor_->forward(batch);
    const at::Tensor z = (p.loc + p.scale * noise_).contiguous();
    const at::Tensor a = TanhNormal(p.loc, p.scale, box_).toAction(z).contiguous();
    const float* zp = z.data_ptr<float>();
    const float* ap = a.data_ptr<float>();
    Eigen::MatrixX2d out(static_cast<long>(agents.size()), 2);
    for (std::size_t k = 0; k < agents.size(); ++k) {
      const int i = agents[k];
      z_[i * 2] = zp[i * 2];
      z_[i * 2 + 1] = zp[i * 2 + 1];
      out(static_cast<long>(k), 0) = ap[i * 2];
      out(static_cast<long>(k), 1) = ap[i * 2 + 1];
    }
    return out;
  }
  const std::vector<float>& latents() const { return z_; }

 private:
  ActorNet actor_;
  ActionBox box_;
  at::Generator generator_;
  int n_ = 0;
  at::Tensor noise_;
  std::vector<float> z_;
};

struct Choice {
  std::vector<CavCommand> actions;
  ObservationBatch decision_obs;
  std::vector<float> decision_z, priority_z;
};

void append(std::vector<float>& dst, const ObservationBatch& m) {
  for (long r = 0; r < m.rows(); ++r)
    for (long c = 0; c < m.cols(); ++c) dst.push_back(static_cast<float>(m(r, c)));
}

}  // namespace

struct FragmentCollector::Impl {
  TrainConfig config;
  XpEnv env;
  Impl(const TrainConfig& c, const EnvDef& d) : config(c), env(d) {}

  // The fragment's random components.
  struct Sampling {
    std::unique_ptr<SamplingActor> decision;
    at::Generator priority;
    std::unique_ptr<RandomPriority> random_rank;
    std::unique_ptr<SlotNoise> noise;
  };

  Choice choose(const EnvStep& s, PolicySet& set, Sampling& smp) {
    const int n = env.agentCount();
    const TrainVariant v = config.variant();
    smp.decision->beginStep(n);
    Choice c;
    PropagationResult r;
    if (v == TrainVariant::M2) {
      std::vector<int> all(n);
      for (int i = 0; i < n; ++i) all[i] = i;
      r.actions = smp.decision->act(s.observations, all);
      r.observations = s.observations;
    } else {
      ObservationBatch base = ObservationBatch::Zero(n, kXpObservationSize);
      base.leftCols(kObservationSize) = s.observations;
      const std::vector<ObservedNeighbours> nb = agentNeighbours(s.neighbours, n);
      if (v == TrainVariant::M3) {
        r = actWithOpponentModeling(base, nb, *smp.decision);
      } else {
        std::vector<int> rank;
        if (v == TrainVariant::M4) {
          rank = smp.random_rank->rank(n);
        } else {
          torch::NoGradGuard no_grad;
          at::Tensor obs = at::empty({n, kObservationSize}, at::kFloat);
          float* o = obs.data_ptr<float>();
          for (int i = 0; i < n; ++i)
            for (int k = 0; k < kObservationSize; ++k) o[i * kObservationSize + k] = static_cast<float>(s.observations(i, k));
          const NormalParams p = set.weights().priority->forward(obs);
          const at::Tensor z = (p.loc + p.scale * at::randn(p.loc.sizes(), smp.priority, at::kFloat)).contiguous();
          const at::Tensor score = TanhNormal(p.loc, p.scale, set.weights().priority_box).toAction(z).contiguous();
          c.priority_z.assign(z.data_ptr<float>(), z.data_ptr<float>() + n);
          rank = rankByPriority(std::vector<double>(score.data_ptr<float>(), score.data_ptr<float>() + n));
        }
        if (smp.noise) smp.noise->beginStep(n);
        r = propagateLevelBatched(base, nb, rank, *smp.decision, smp.noise.get());
      }
    }
    c.decision_obs = r.observations;
    c.decision_z = smp.decision->latents();
    c.actions.resize(n);
    for (int i = 0; i < n; ++i) {
      if (!std::isfinite(r.actions(i, 0)) || !std::isfinite(r.actions(i, 1)))
        throw Error("training: the policy returned a non-finite action for agent " + std::to_string(i));
      c.actions[i] = {r.actions(i, 0), r.actions(i, 1)};
    }
    return c;
  }
};

FragmentCollector::FragmentCollector(const TrainConfig& config, const EnvDef& env)
    : impl_(std::make_unique<Impl>(config, env)) {}
FragmentCollector::~FragmentCollector() = default;

std::string FragmentCollector::sumoVersion() const { return impl_->env.sim().sumo().version(); }
int FragmentCollector::agentCount() const { return impl_->env.agentCount(); }

Fragment FragmentCollector::collect(PolicySet& policies, std::uint64_t policy_version, int iteration, int index) {
  Impl& m = *impl_;
  const TrainConfig& cfg = m.config;
  const std::uint64_t it = static_cast<std::uint64_t>(iteration), ix = static_cast<std::uint64_t>(index);
  Impl::Sampling smp;
  smp.decision = std::make_unique<SamplingActor>(policies.weights().decision, policies.weights().decision_box,
                                                 deriveSeed(cfg.seed, {it, ix, kDecisionNoise}));
  const bool prio = cfg.hasPriorityActor();
  if (prio) smp.priority = makeTorchGenerator(deriveSeed(cfg.seed, {it, ix, kPriorityNoise}));
  if (cfg.variant() == TrainVariant::M4)
    smp.random_rank = std::make_unique<RandomPriority>(deriveSeed(cfg.seed, {it, ix, kRandomRank}));
  if (cfg.variant() == TrainVariant::M5) {
    CommunicationNoiseDef nd;
    nd.reference_layout_quirk = cfg.noise_reference_layout;
    smp.noise = std::make_unique<SlotNoise>(nd, deriveSeed(cfg.seed, {it, ix, kSlotNoise}));
  }

  const int n = m.env.agentCount();
  Fragment f;
  f.policy_version = policy_version;
  f.iteration = iteration;
  f.index = index;
  f.steps = cfg.fragment_steps;
  f.agents = n;
  f.decision_width = cfg.usesActionSlots() ? kXpObservationSize : kObservationSize;
  f.has_priority = prio;
  const std::size_t L = static_cast<std::size_t>(f.steps);
  f.decision_obs.reserve(L * n * f.decision_width);
  f.decision_z.reserve(L * n * 2);
  f.rewards.reserve(L * n);
  f.terminated.assign(L, 0);
  f.truncated.assign(L, 0);

  std::uint64_t episode = 0;
  m.env.reset(deriveSeed(cfg.seed, {it, ix, kReset, episode}));
  std::vector<double> ret(n, 0.0);
  int length = 0;
  for (int t = 0; t < f.steps; ++t) {
    Choice c = m.choose(m.env.last(), policies, smp);
    append(f.decision_obs, c.decision_obs);
    f.decision_z.insert(f.decision_z.end(), c.decision_z.begin(), c.decision_z.end());
    if (prio) {
      append(f.priority_obs, m.env.last().observations);
      f.priority_z.insert(f.priority_z.end(), c.priority_z.begin(), c.priority_z.end());
    }
    const EnvStep& s = m.env.step(c.actions);
    ++length;
    for (int i = 0; i < n; ++i) {
      f.rewards.push_back(static_cast<float>(s.rewards[i]));
      ret[i] += s.rewards[i];
    }
    const bool collided =
        s.collisions.anyAgentAgent() || s.collisions.anyAgentLane() || s.collisions.anyAgentVehicle();
    bool bootstrap = false;
    if (s.done) {
      // A collision is a true end. A time limit is one only under the reference's semantics (gae.h).
      const bool terminal = collided || !s.truncated || !cfg.bootstrap_time_limit;
      f.terminated[t] = terminal;
      bootstrap = !terminal;
      EpisodeStat e;
      for (double r : ret) e.mean_agent_return += r / n;
      e.collided = collided;
      e.length = length;
      f.episodes.push_back(e);
    } else if (t == f.steps - 1) {
      bootstrap = true;  // the fragment ends inside an episode
    }
    if (bootstrap) {
      f.truncated[t] = 1;
      f.bootstrap_steps.push_back(t);
      // The observation the critic would have seen next: the same selection as a real step (slots filled by
      // propagation), not executed.
      Choice next = m.choose(s, policies, smp);
      append(f.bootstrap_decision_obs, next.decision_obs);
      if (prio) append(f.bootstrap_priority_obs, s.observations);
    }
    if (s.done && t + 1 < f.steps) {
      ++episode;
      m.env.reset(deriveSeed(cfg.seed, {it, ix, kReset, episode}));
      std::fill(ret.begin(), ret.end(), 0.0);
      length = 0;
    }
  }
  return f;
}

}  // namespace xpmarl
