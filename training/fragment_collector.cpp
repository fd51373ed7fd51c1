#include "fragment_collector.h"

#include <ATen/ATen.h>

#include "controller.h"
#include "rule_based_controller.h"
#include "core/seed.h"
#include "env/xp_env.h"
#include "rl/mappo_config.h"
#include "rl/tanh_normal.h"
#include "rl/torch_policy.h"
#include "scenario_mixture.h"
#include "teacher_policy.h"
#include "xp/decision_pipeline.h"

namespace xpmarl {
namespace {

constexpr std::uint64_t kBootstrapStream = 0x626f6f74ULL;

void append(std::vector<float>& dst, const ObservationBatch& m) {
  for (long r = 0; r < m.rows(); ++r)
    for (long c = 0; c < m.cols(); ++c) dst.push_back(static_cast<float>(m(r, c)));
}

// The sampling policies and the pipeline of one stream.
struct Sampler {
  ActorDecisionPolicy decision;
  std::unique_ptr<ActorPriorityPolicy> priority;
  DecisionPipeline pipeline;

  Sampler(PolicySet& set, const DecisionPipelineDef& def, std::uint64_t seed)
      : decision(set, true, decisionSeeds(seed).decision),
        priority(usesPriorityPolicy(def.variant)
                     ? std::make_unique<ActorPriorityPolicy>(set, true, decisionSeeds(seed).priority)
                     : nullptr),
        pipeline(def, decision, priority.get(), seed) {}
};

}  // namespace

std::uint64_t fragmentSeed(std::uint64_t run_seed, int iteration, int index) {
  return deriveSeed(run_seed, {static_cast<std::uint64_t>(iteration), static_cast<std::uint64_t>(index)});
}

struct FragmentCollector::Impl {
  TrainConfig config;
  std::vector<EnvDef> members;
  std::unique_ptr<XpEnv> env;
  int member = -1, background = 0;  // what env runs
  std::unique_ptr<RuleBasedController> guide;  // the labeller of config.teacher_guidance

  Impl(const TrainConfig& c, AgentCounts counts) : config(c), members(trainingEnvDefs(c, counts)) {
    if (c.teacher_guidance.enabled()) guide = std::make_unique<RuleBasedController>(c.teacher);
    use({0, 0}, 0);
  }

  // One SUMO per process: the old environment is closed before the next one starts. A member without traffic
  // of ours keeps its SUMO from fragment to fragment (a reset places every agent anew); one with traffic or a
  // warm-up starts a fresh SUMO seeded by the fragment, so that a fragment depends on its seed alone.
  XpEnv& use(const ScenarioDraw& d, std::uint64_t seed) {
    const bool fresh = d.background > 0 || members[static_cast<std::size_t>(d.member)].cosim.background_warmup_steps > 0;
    if (env && d.member == member && !fresh && background == 0) return *env;
    env.reset();
    EnvDef def = members[static_cast<std::size_t>(d.member)];
    def.cosim.background_vehicles = d.background;
    def.cosim.seed = seed;
    env = std::make_unique<XpEnv>(def);
    member = d.member;
    background = d.background;
    return *env;
  }
};

FragmentCollector::FragmentCollector(const TrainConfig& config, AgentCounts counts)
    : impl_(std::make_unique<Impl>(config, counts)) {}
FragmentCollector::~FragmentCollector() = default;

std::string FragmentCollector::sumoVersion() const { return impl_->env->sim().sumo().version(); }
std::vector<int> FragmentCollector::agentCounts() const {
  std::vector<int> out;
  for (const EnvDef& m : impl_->members) out.push_back(m.scenario.agents);
  return out;
}

namespace {

// The latents of a teacher's commands [steps * agents * 2] (fragment_collector.h: clamped to kTeacherTanhLimit).
std::vector<float> teacherLatents(const std::vector<double>& commands) {
  const ActionBox box = ActionBox::cpmDecision();
  at::Tensor a = at::empty({static_cast<int64_t>(commands.size() / 2), 2}, at::kDouble);
  std::copy(commands.begin(), commands.end(), a.data_ptr<double>());
  for (int64_t d = 0; d < 2; ++d) {
    const double mid = 0.5 * (box.high[d] + box.low[d]), half = 0.5 * (box.high[d] - box.low[d]);
    a.select(1, d).clamp_(mid - kTeacherTanhLimit * half, mid + kTeacherTanhLimit * half);
  }
  const TanhNormal unit(at::zeros({2}, at::kFloat), at::ones({2}, at::kFloat), box);
  const at::Tensor z = unit.toLatent(a.to(at::kFloat)).contiguous();
  return std::vector<float>(z.data_ptr<float>(), z.data_ptr<float>() + z.numel());
}

}  // namespace

Fragment FragmentCollector::collect(PolicySet& policies, std::uint64_t policy_version, int iteration, int index,
                                    Controller* given_teacher, bool given_teacher_drives) {
  Impl& m = *impl_;
  Controller* const teacher = given_teacher ? given_teacher : m.guide.get();
  const bool teacher_drives = given_teacher && given_teacher_drives;
  const TrainConfig& cfg = m.config;
  const std::uint64_t seed = fragmentSeed(cfg.seed, iteration, index);
  const ScenarioDraw draw = drawScenario(cfg, iteration, index);
  XpEnv& env = m.use(draw, seed);
  DecisionPipelineDef def;
  def.variant = cfg.variant();
  def.noise.reference_layout_quirk = cfg.noise_reference_layout;
  Sampler act(policies, def, seed), bootstrap(policies, def, deriveSeed(seed, {kBootstrapStream}));
  const bool prio = usesPriorityPolicy(def.variant);
  TeacherDecisionPolicy teacher_policy(decisionObservationSize(def.variant));
  std::unique_ptr<DecisionPipeline> teaching =
      teacher_drives ? std::make_unique<DecisionPipeline>(def, teacher_policy, act.priority.get(), seed) : nullptr;
  std::vector<double> teacher_commands;  // the labels, [steps, agents, 2]
  // The executed decision; with a teacher, its commands for this state are appended to teacher_commands when
  // `label` (the played-on steps after the fragment are not labelled, so a teacher that does not drive is not
  // asked there).
  auto decide = [&](const EnvStep& before, bool label) {
    if (!teacher || (!label && !teacher_drives)) return act.pipeline.decide(before.observations, before.neighbours);
    const std::vector<CavCommand> commands = teacher->act(env);
    if (label)
      for (const CavCommand& c : commands) teacher_commands.insert(teacher_commands.end(), {c.speed, c.steering});
    if (!teacher_drives) return act.pipeline.decide(before.observations, before.neighbours);
    teacher_policy.setCommands(commands);
    return teaching->decide(before.observations, before.neighbours);
  };

  const int n = env.agentCount();
  Fragment f;
  f.policy_version = policy_version;
  f.iteration = iteration;
  f.index = index;
  f.scenario = draw.member;
  f.background = draw.background;
  f.steps = cfg.fragment_steps;
  f.agents = n;
  f.decision_width = decisionObservationSize(def.variant);
  f.has_priority = prio;
  const std::size_t L = static_cast<std::size_t>(f.steps);
  f.decision_obs.reserve(L * n * f.decision_width);
  f.decision_z.reserve(L * n * 2);
  f.rewards.reserve(L * n);
  f.terminated.assign(L, 0);
  f.truncated.assign(L, 0);

  std::uint64_t episode = 0;
  env.forgetEpisodes();
  env.reset(episodeSeed(seed, episode));
  std::vector<double> ret(n, 0.0);
  int length = 0;
  for (int t = 0; t < f.steps; ++t) {
    const EnvStep& before = env.last();
    const Decision d = decide(before, true);
    append(f.decision_obs, d.observations);
    if (!teacher_drives) {
      f.decision_z.insert(f.decision_z.end(), act.decision.latents().begin(), act.decision.latents().end());
      f.decision_logp.insert(f.decision_logp.end(), act.decision.logProbs().begin(), act.decision.logProbs().end());
    }
    if (prio) {
      append(f.priority_obs, before.observations);
      f.priority_z.insert(f.priority_z.end(), act.priority->latents().begin(), act.priority->latents().end());
      f.priority_logp.insert(f.priority_logp.end(), act.priority->logProbs().begin(), act.priority->logProbs().end());
    }
    std::vector<CavCommand> actions(n);
    for (int i = 0; i < n; ++i) actions[i] = {d.actions(i, 0), d.actions(i, 1)};
    const EnvStep& s = env.step(actions);
    ++length;
    for (int i = 0; i < n; ++i) {
      const RewardTerms& terms = s.reward_terms[i];
      const bool in_collision = terms.collision_agent != 0 || terms.collision_lane != 0;
      const double extra = in_collision ? cfg.collision_penalty - 1.0 : 0.0;  // train_config.h
      f.rewards.push_back(static_cast<float>(s.rewards[i] - extra));
      ret[i] += s.rewards[i];
    }
    const bool collided =
        s.collisions.anyAgentAgent() || s.collisions.anyAgentLane() || s.collisions.anyAgentVehicle();
    bool needs_bootstrap = false;
    if (s.done) {
      // A collision is a true end. A time limit is one only under the reference's semantics (gae.h).
      const bool terminal = collided || !s.truncated || !cfg.bootstrap_time_limit;
      f.terminated[t] = terminal;
      needs_bootstrap = !terminal;
      EpisodeStat e;
      for (double r : ret) e.mean_agent_return += r / n;
      e.collided = collided;
      e.agent_agent = s.collisions.anyAgentAgent();
      e.agent_lane = s.collisions.anyAgentLane();
      e.agent_vehicle = s.collisions.anyAgentVehicle();
      e.length = length;
      f.episodes.push_back(e);
    } else if (t == f.steps - 1) {
      needs_bootstrap = true;  // the fragment ends inside an episode
    }
    if (needs_bootstrap) {
      f.truncated[t] = 1;
      f.bootstrap_steps.push_back(t);
      // The observation the critic would have seen next: chosen like a real step's (slots filled by
      // propagation), not executed.
      const Decision next = bootstrap.pipeline.decide(s.observations, s.neighbours);
      append(f.bootstrap_decision_obs, next.observations);
      if (prio) append(f.bootstrap_priority_obs, s.observations);
    }
    if (s.done && t + 1 < f.steps) {
      env.reset(episodeSeed(seed, ++episode));
      std::fill(ret.begin(), ret.end(), 0.0);
      length = 0;
    }
  }
  // The episode still running at the fragment's end is played to its end, for the episode statistics only (no
  // step of it is trained on): every episode that starts in a fragment is counted once, as the reference's
  // envs, carried across iterations, count every episode in the iteration it ends in. Counting only the
  // episodes that end inside the fragment would leave out the long ones.
  if (!env.last().done) {
    for (bool done = false; !done;) {
      const Decision d = decide(env.last(), false);
      std::vector<CavCommand> actions(n);
      for (int i = 0; i < n; ++i) actions[i] = {d.actions(i, 0), d.actions(i, 1)};
      const EnvStep& s = env.step(actions);
      ++length;
      for (int i = 0; i < n; ++i) ret[i] += s.rewards[i];
      done = s.done;
      if (done) {
        EpisodeStat e;
        for (double r : ret) e.mean_agent_return += r / n;
        e.agent_agent = s.collisions.anyAgentAgent();
        e.agent_lane = s.collisions.anyAgentLane();
        e.agent_vehicle = s.collisions.anyAgentVehicle();
        e.collided = e.agent_agent || e.agent_lane || e.agent_vehicle;
        e.length = length;
        e.played_on = true;
        f.episodes.push_back(e);
      }
    }
  }
  if (teacher) f.teacher_z = teacherLatents(teacher_commands);
  if (teacher_drives) {
    f.decision_z = f.teacher_z;
    f.decision_logp.assign(L * n, 0.0f);
  }
  return f;
}

}  // namespace xpmarl
