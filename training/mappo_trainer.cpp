#include "mappo_trainer.h"

#include <chrono>
#include <cmath>
#include <exception>
#include <thread>

#include <ATen/ATen.h>
#include <torch/types.h>

#include "batch_stats.h"
#include "core/error.h"
#include "core/seed.h"
#include "env/observation.h"
#include "rl/checkpoint.h"
#include "rl/gae.h"
#include "rl/networks.h"
#include "rl/policy_weights.h"
#include "rl/ppo_loss.h"
#include "rl/tanh_normal.h"
#include "rl/torch_policy.h"

namespace xpmarl {
namespace {

constexpr int kPriorityWidth = kObservationSize;  // the priority actor sees the base observation

std::vector<at::Tensor> parametersOf(std::initializer_list<torch::nn::Module*> modules) {
  std::vector<at::Tensor> out;
  for (torch::nn::Module* m : modules)
    for (const at::Tensor& p : m->parameters()) out.push_back(p);
  return out;
}

// Concatenates one float field of all fragments into a tensor of the given (whole) shape.
at::Tensor stack(const std::vector<Fragment>& batch, std::vector<float> Fragment::*field,
                 std::vector<int64_t> shape) {
  std::size_t total = 0;
  for (const Fragment& f : batch) total += (f.*field).size();
  at::Tensor t = at::empty({static_cast<int64_t>(total)}, at::kFloat);
  float* dst = t.data_ptr<float>();
  for (const Fragment& f : batch) dst = std::copy((f.*field).begin(), (f.*field).end(), dst);
  int64_t expected = 1;
  for (int64_t d : shape) expected *= d;
  if (expected != static_cast<int64_t>(total)) throw Error("training: a fragment field has the wrong size");
  return t.view(shape);
}

at::Tensor flags(const std::vector<Fragment>& batch, std::vector<std::uint8_t> Fragment::*field) {
  const int64_t F = static_cast<int64_t>(batch.size()), L = batch.front().steps;
  at::Tensor t = at::empty({F, L}, at::kBool);
  bool* dst = t.data_ptr<bool>();
  for (const Fragment& f : batch)
    for (std::uint8_t v : f.*field) *dst++ = v != 0;
  return t;
}

// Runs a() and b(): side by side (b on a second thread with `intra` LibTorch threads) or one after the other.
template <class A, class B>
void runStages(bool side_by_side, int intra, A&& a, B&& b) {
  if (!side_by_side) {
    a();
    b();
    return;
  }
  std::exception_ptr failure;
  std::thread second([&] {
    try {
      at::set_num_threads(intra);
      b();
    } catch (...) {
      failure = std::current_exception();
    }
  });
  try {
    a();
  } catch (...) {
    second.join();
    throw;
  }
  second.join();
  if (failure) std::rethrow_exception(failure);
}

// Sets LibTorch's intra-op thread count of the calling thread for a scope.
class IntraOpThreads {
 public:
  IntraOpThreads(int during, int after) : after_(after) { at::set_num_threads(during); }
  ~IntraOpThreads() { at::set_num_threads(after_); }
  IntraOpThreads(const IntraOpThreads&) = delete;
  IntraOpThreads& operator=(const IntraOpThreads&) = delete;

 private:
  int after_;
};

// One stage's data for the update, flattened over (fragment, step): [N, agents, ...].
struct StageData {
  at::Tensor obs, z, logp_old, advantages, value_targets;
  at::Tensor z_rollout, logp_rollout;  // the latents as collected and their log-probs under the rollout's policy
  at::Tensor teacher_z;                // teacher guidance (decision stage only): the teacher's latents; else undefined
};

// The mean -log p of a teacher's latents z under dist, each agent-step weighted 1, or stop_weight where the
// teacher's speed command is a stop (a weighted mean; stop_weight 1: the plain mean).
at::Tensor teacherNll(const TanhNormal& dist, const at::Tensor& z, double stop_weight) {
  const at::Tensor logp = dist.logProbOfLatent(z);
  if (stop_weight == 1.0) return -logp.mean();
  const at::Tensor weight = at::where(dist.toAction(z).select(-1, 0).lt(kStopSpeed), at::full_like(logp, stop_weight),
                                      at::ones_like(logp));
  return -(weight * logp).sum() / weight.sum();
}

}  // namespace

struct MappoTrainer::Impl {
  TrainConfig config;
  int n_agents, threads;
  PolicySet policies;
  CentralCritic decision_critic{nullptr}, priority_critic{nullptr};
  std::unique_ptr<PpoOptimizer> decision_opt, priority_opt;
  at::Generator generator;  // minibatch order and entropy samples
  std::unique_ptr<PpoOptimizer> imitation_opt;  // imitate(): the decision actor alone, built at its first call

  Impl(const TrainConfig& c, int n, int t)
      : config(c),
        n_agents(n),
        threads(t),
        policies(PolicySet::random(decisionObservationSize(c.variant()), usesPriorityPolicy(c.variant()), c.seed)) {
    // Networks in a fixed order from the run seed: decision actor, priority actor, decision critic,
    // priority critic (the PolicySet's own actors are replaced so the config's network settings apply).
    seedTorch(c.seed);
    PolicyWeights& w = policies.weights();
    const int width = decisionObservationSize(c.variant());
    w.decision = ActorNet(width, 2, c.network);
    if (usesPriorityPolicy(c.variant())) w.priority = ActorNet(kPriorityWidth, 1, c.network);
    decision_critic = CentralCritic(n, width, c.network);
    if (usesPriorityPolicy(c.variant())) priority_critic = CentralCritic(n, kPriorityWidth, c.network);
    decision_opt = std::make_unique<PpoOptimizer>(parametersOf({w.decision.get(), decision_critic.get()}), c.ppo);
    if (usesPriorityPolicy(c.variant())) {
      PpoConfig pc = c.ppo;
      if (c.priority_lr_constant) pc.decay_lr = false;
      priority_opt = std::make_unique<PpoOptimizer>(parametersOf({w.priority.get(), priority_critic.get()}), pc);
    }
    generator = makeTorchGenerator(deriveSeed(c.seed, {0x7570646174ULL}));
    if (!c.initial_policy.empty()) startFrom(c.initial_policy);
  }

  // The actors start from a policy file; its architecture must be this run's.
  void startFrom(const std::string& file) {
    PolicySet start = PolicySet::load(file);
    PolicyWeights& w = policies.weights();
    auto copy = [&](ActorNet& into, ActorNet& from, const char* which) {
      torch::NoGradGuard no_grad;
      auto dst = into->named_parameters();
      auto src = from->named_parameters();
      for (const auto& p : dst) {
        const at::Tensor* t = src.find(p.key());
        if (!t || !t->sizes().equals(p.value().sizes()))
          throw Error("initial policy '" + file + "': its " + which + " actor does not fit this run's network ('" +
                      p.key() + "')");
        p.value().copy_(*t);
      }
    };
    copy(w.decision, start.weights().decision, "decision");
    if (usesPriorityPolicy(config.variant())) {
      if (start.weights().priority.is_empty())
        throw Error("initial policy '" + file + "': " + modelVariantName(config.variant()) + " needs a priority actor");
      copy(w.priority, start.weights().priority, "priority");
    }
  }

  // GAE for one stage. obs [F, L, n, W]; boot_obs [B, n, W] at the truncated steps in (fragment, step) order.
  // zero_slots: the next-state values are taken with the action slots (the columns after the base
  // observation) zeroed, as the reference's GAE reads them from the env's next observation.
  std::pair<at::Tensor, at::Tensor> gae(CentralCritic& critic, const at::Tensor& obs, const at::Tensor& boot_obs,
                                        const std::vector<Fragment>& batch, const at::Tensor& rewards,
                                        const at::Tensor& terminated, const at::Tensor& truncated, bool zero_slots) {
    torch::NoGradGuard no_grad;
    const bool has_slots = zero_slots && obs.size(-1) > kObservationSize;
    auto withoutSlots = [&](const at::Tensor& o) {
      at::Tensor z = o.clone();
      z.narrow(-1, kObservationSize, o.size(-1) - kObservationSize).zero_();
      return z;
    };
    const at::Tensor values = critic->forward(obs);  // [F, L, n]
    const at::Tensor next_source = has_slots ? critic->forward(withoutSlots(obs)) : values;
    at::Tensor next = at::zeros_like(values);
    next.narrow(1, 0, values.size(1) - 1).copy_(next_source.narrow(1, 1, values.size(1) - 1));
    if (boot_obs.numel() > 0) {
      const at::Tensor boot = critic->forward(has_slots ? withoutSlots(boot_obs) : boot_obs);  // [B, n]
      int64_t b = 0;
      for (std::size_t fi = 0; fi < batch.size(); ++fi)
        for (int t : batch[fi].bootstrap_steps) next[static_cast<int64_t>(fi)][t].copy_(boot[b++]);
    }
    // computeGae wants time first: [L, F, n] and flags [L, F].
    const GaeResult g = computeGae(rewards.transpose(0, 1), values.transpose(0, 1), next.transpose(0, 1),
                                   terminated.transpose(0, 1), truncated.transpose(0, 1), config.ppo.gamma,
                                   config.ppo.lambda);
    return {g.advantages.transpose(0, 1).contiguous(), g.value_targets.transpose(0, 1).contiguous()};
  }

  // What a checkpoint holds: every network, optimiser and generator of the run, by name.
  CheckpointContents checkpointContents() {
    CheckpointContents c;
    c.modules = {{"decision_actor", policies.weights().decision.get()}, {"decision_critic", decision_critic.get()}};
    c.optimizers = {{"decision", decision_opt.get()}};
    if (priority_opt) {
      c.modules.push_back({"priority_actor", policies.weights().priority.get()});
      c.modules.push_back({"priority_critic", priority_critic.get()});
      c.optimizers.push_back({"priority", priority_opt.get()});
    }
    c.generators = {{"update", &generator}};
    c.global_generator = true;
    return c;
  }

  // first: the update's first minibatch, before any gradient step: measures first_ratio_deviation.
  // teacher_coef > 0 (with d.teacher_z): the teacher's weighted -log p joins the loss with that weight.
  StageStats step(ActorNet& actor, CentralCritic& critic, PpoOptimizer& opt, const ActionBox& box,
                  const StageData& d, const at::Tensor& idx, const at::Tensor& entropy_noise, bool first,
                  double teacher_coef, StageStats& acc) {
    const at::Tensor obs = d.obs.index_select(0, idx);
    const NormalParams p = actor->forward(obs);
    const TanhNormal dist(p.loc, p.scale, box);
    if (first) {
      torch::NoGradGuard no_grad;
      const at::Tensor ratio =
          (dist.logProbOfLatent(d.z_rollout.index_select(0, idx)) - d.logp_rollout.index_select(0, idx)).exp();
      acc.first_ratio_deviation = (ratio - 1).abs().max().item<double>();
      acc.scale = p.scale.mean().item<double>();
    }
    const at::Tensor logp = dist.logProbOfLatent(d.z.index_select(0, idx));
    const at::Tensor entropy = dist.entropyEstimateFromNoise(entropy_noise);
    const at::Tensor values = critic->forward(obs);
    const PpoLossTerms terms = ppoLoss(logp, d.logp_old.index_select(0, idx), d.advantages.index_select(0, idx),
                                       entropy, values, d.value_targets.index_select(0, idx), config.ppo);
    if (teacher_coef > 0) {
      const at::Tensor nll =
          teacherNll(dist, d.teacher_z.index_select(0, idx), config.teacher_guidance.stop_weight);
      acc.teacher_nll += nll.item<double>();
      acc.grad_norm += opt.step(terms.total + teacher_coef * nll);
    } else {
      acc.grad_norm += opt.step(terms.total);
    }
    acc.objective += terms.objective.item<double>();
    acc.critic += terms.critic.item<double>();
    acc.entropy += terms.entropy.item<double>();
    return acc;
  }
};

MappoTrainer::MappoTrainer(const TrainConfig& config, int n_agents, int threads)
    : impl_(std::make_unique<Impl>(config, n_agents, threads)) {
  if (threads < 1) throw Error("training: need at least 1 LibTorch thread");
}
MappoTrainer::~MappoTrainer() = default;

PolicySet& MappoTrainer::policies() { return impl_->policies; }
std::int64_t MappoTrainer::iteration() const { return impl_->decision_opt->iteration(); }
double MappoTrainer::decisionLearningRate() const { return impl_->decision_opt->learningRate(); }
double MappoTrainer::priorityLearningRate() const {
  return impl_->priority_opt ? impl_->priority_opt->learningRate() : 0.0;
}

void MappoTrainer::endIteration() {
  impl_->decision_opt->endIteration();
  if (impl_->priority_opt) impl_->priority_opt->endIteration();
}

UpdateStats MappoTrainer::update(const std::vector<Fragment>& batch) {
  Impl& m = *impl_;
  const auto start = std::chrono::steady_clock::now();
  if (batch.empty()) throw Error("training: an empty batch");
  const int64_t F = static_cast<int64_t>(batch.size()), L = batch.front().steps, n = m.n_agents;
  const int64_t W = batch.front().decision_width;
  for (const Fragment& f : batch)
    if (f.steps != L || f.agents != n || f.decision_width != W || f.has_priority != usesPriorityPolicy(m.config.variant()))
      throw Error("training: fragments of different shapes in one batch");
  PolicyWeights& w = m.policies.weights();
  const at::Tensor rewards = stack(batch, &Fragment::rewards, {F, L, n});
  const at::Tensor terminated = flags(batch, &Fragment::terminated);
  const at::Tensor truncated = flags(batch, &Fragment::truncated);
  int64_t boots = 0;
  for (const Fragment& f : batch) boots += static_cast<int64_t>(f.bootstrap_steps.size());
  const int64_t N = F * L;

  auto prepare = [&](ActorNet& actor, CentralCritic& critic, const ActionBox& box, at::Tensor obs, at::Tensor z,
                     at::Tensor logp_rollout, at::Tensor boot, bool zero_slots) {
    StageData d;
    d.z_rollout = z.reshape({N, n, z.size(-1)});
    d.logp_rollout = logp_rollout.reshape({N, n});
    auto [adv, vt] = m.gae(critic, obs, boot, batch, rewards, terminated, truncated, zero_slots);
    torch::NoGradGuard no_grad;
    const NormalParams p = actor->forward(obs);
    const TanhNormal dist(p.loc, p.scale, box);
    // The reference evaluates log-probs at the stored squashed action (atanh of the clamped action, in float32):
    // a latent beyond the clamp (|z| > 7.25) counts as the clamp.
    if (m.config.logprob_from_action) z = dist.toLatent(dist.toAction(z));
    d.logp_old = dist.logProbOfLatent(z).reshape({N, n});
    d.obs = obs.reshape({N, n, obs.size(-1)});
    d.z = z.reshape({N, n, z.size(-1)});
    d.advantages = adv.reshape({N, n});
    d.value_targets = vt.reshape({N, n});
    return d;
  };
  const bool prio = usesPriorityPolicy(m.config.variant());
  const bool side_by_side = prio && m.threads >= 2;
  const int intra = side_by_side ? m.threads / 2 : m.threads;
  IntraOpThreads scope(intra, m.threads);
  StageData dec, pri;
  runStages(
      side_by_side, intra,
      [&] {
        dec = prepare(w.decision, m.decision_critic, w.decision_box, stack(batch, &Fragment::decision_obs, {F, L, n, W}),
                      stack(batch, &Fragment::decision_z, {F, L, n, 2}), stack(batch, &Fragment::decision_logp, {F, L, n}),
                      stack(batch, &Fragment::bootstrap_decision_obs, {boots, n, W}),
                      m.config.decision_next_value_zero_slots);
      },
      [&] {
        if (!prio) return;
        pri = prepare(w.priority, m.priority_critic, w.priority_box,
                      stack(batch, &Fragment::priority_obs, {F, L, n, kPriorityWidth}),
                      stack(batch, &Fragment::priority_z, {F, L, n, 1}), stack(batch, &Fragment::priority_logp, {F, L, n}),
                      stack(batch, &Fragment::bootstrap_priority_obs, {boots, n, kPriorityWidth}), false);
      });
  const double teacher_coef =
      m.config.teacher_guidance.enabled()
          ? m.config.teacher_guidance.coefAt(m.decision_opt->iteration(), m.config.ppo.iterations)
          : 0.0;
  if (m.config.teacher_guidance.enabled()) {
    for (const Fragment& f : batch)
      if (f.teacher_z.empty()) throw Error("training: teacher guidance needs fragments labelled by the teacher");
    dec.teacher_z = stack(batch, &Fragment::teacher_z, {N, n, 2});
  }
  if (prio && m.config.reference_shared_advantage) {
    dec.advantages = pri.advantages;
    dec.value_targets = pri.value_targets;
  }

  UpdateStats stats;
  const int64_t mb = m.config.ppo.minibatch;
  int64_t steps = 0;
  const at::TensorOptions noise_options = at::TensorOptions().dtype(at::kFloat);
  for (int e = 0; e < m.config.ppo.epochs; ++e) {
    const at::Tensor perm = at::randperm(N, m.generator, at::TensorOptions().dtype(at::kLong));
    for (int64_t s = 0; s + mb <= N; s += mb) {
      const at::Tensor idx = perm.narrow(0, s, mb);
      // The entropy samples, in the order a sequential update draws them: decision, then priority.
      const at::Tensor dec_noise = at::randn({mb, n, 2}, m.generator, noise_options);
      const at::Tensor pri_noise = prio ? at::randn({mb, n, 1}, m.generator, noise_options) : at::Tensor();
      runStages(
          side_by_side, intra,
          [&] {
            m.step(w.decision, m.decision_critic, *m.decision_opt, w.decision_box, dec, idx, dec_noise, steps == 0,
                   teacher_coef, stats.decision);
          },
          [&] {
            if (prio)
              m.step(w.priority, m.priority_critic, *m.priority_opt, w.priority_box, pri, idx, pri_noise, steps == 0,
                     0.0, stats.priority);
          });
      ++steps;
    }
  }
  if (steps == 0)  // ppo.epochs 0: collect only
    stats.decision.first_ratio_deviation = stats.priority.first_ratio_deviation = stats.decision.scale =
        stats.priority.scale = std::nan("");
  for (StageStats* s : {&stats.decision, &stats.priority}) {
    if (steps == 0) break;
    s->objective /= steps;
    s->critic /= steps;
    s->entropy /= steps;
    s->grad_norm /= steps;
    s->teacher_nll /= steps;
  }
  stats.teacher_coef = teacher_coef;
  if (!(teacher_coef > 0) || steps == 0) stats.decision.teacher_nll = std::nan("");
  stats.priority.teacher_nll = std::nan("");
  if (!usesPriorityPolicy(m.config.variant())) stats.priority.scale = std::nan("");  // no priority actor
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return stats;
}

namespace {

// The decision observations and teacher latents of labelled fragments as agent-step rows, [R, W] and [R, 2] in
// (fragment, step, agent) order, and the row where each (fragment, step) begins: first_row[S] = R. The fragments
// may differ in their agent counts and lengths (AgentCounts::Mixed); a step's agents stay together.
struct TeacherRows {
  at::Tensor obs, z;
  std::vector<int64_t> first_row;
  int64_t steps() const { return static_cast<int64_t>(first_row.size()) - 1; }
  // The rows of the given steps, in their order.
  at::Tensor rowsOf(const at::Tensor& steps) const {
    const int64_t* s = steps.data_ptr<int64_t>();
    std::vector<int64_t> rows;
    for (int64_t k = 0; k < steps.numel(); ++k)
      for (int64_t r = first_row[s[k]]; r < first_row[s[k] + 1]; ++r) rows.push_back(r);
    return at::tensor(rows, at::TensorOptions().dtype(at::kLong));
  }
};

TeacherRows teacherRows(const std::vector<Fragment>& data) {
  if (data.empty()) throw Error("imitation: no fragments");
  const int64_t W = data.front().decision_width;
  TeacherRows out;
  int64_t row = 0;
  for (const Fragment& f : data) {
    if (f.decision_width != W) throw Error("imitation: fragments of different decision widths");
    if (f.teacher_z.empty()) throw Error("imitation: a fragment without the teacher's labels");
    for (int t = 0; t < f.steps; ++t, row += f.agents) out.first_row.push_back(row);
  }
  out.first_row.push_back(row);
  out.obs = stack(data, &Fragment::decision_obs, {row, W});
  out.z = stack(data, &Fragment::teacher_z, {row, 2});
  return out;
}

}  // namespace

ImitationStats MappoTrainer::imitationFit(const std::vector<Fragment>& batch) {
  Impl& m = *impl_;
  IntraOpThreads scope(m.threads, m.threads);
  const TeacherRows d = teacherRows(batch);
  PolicyWeights& w = m.policies.weights();
  torch::NoGradGuard no_grad;
  const NormalParams p = w.decision->forward(d.obs);
  const TanhNormal dist(p.loc, p.scale, w.decision_box);
  const at::Tensor mode = dist.mode(), teacher = dist.toAction(d.z);
  const at::Tensor error = (mode - teacher).abs().mean(0);
  ImitationStats stats;
  stats.nll = -dist.logProbOfLatent(d.z).mean().item<double>();
  stats.speed_error = error[0].item<double>();
  stats.steering_error = error[1].item<double>();
  const at::Tensor teacher_speed = teacher.select(-1, 0);
  const at::Tensor stops = teacher_speed.lt(kStopSpeed);
  stats.stop_speed_error = stops.any().item<bool>()
                               ? (mode.select(-1, 0) - teacher_speed).abs().masked_select(stops).mean().item<double>()
                               : std::nan("");
  stats.scale = p.scale.mean().item<double>();
  return stats;
}

double MappoTrainer::imitate(const std::vector<Fragment>& data, int minibatches, double lr, double stop_weight) {
  Impl& m = *impl_;
  const auto start = std::chrono::steady_clock::now();
  if (minibatches < 1 || !(lr > 0) || !(stop_weight > 0))
    throw Error("imitation: need minibatches >= 1, lr > 0 and stop_weight > 0");
  PolicyWeights& w = m.policies.weights();
  if (!m.imitation_opt) {
    PpoConfig pc = m.config.ppo;
    pc.lr_start = pc.lr_end = lr;
    pc.decay_lr = false;
    m.imitation_opt = std::make_unique<PpoOptimizer>(parametersOf({w.decision.get()}), pc);
  }
  IntraOpThreads scope(m.threads, m.threads);
  const TeacherRows d = teacherRows(data);
  const int64_t N = d.steps(), mb = std::min<int64_t>(m.config.ppo.minibatch, N);
  at::Tensor perm;
  int64_t next = N;  // the next unused position of perm
  for (int s = 0; s < minibatches; ++s) {
    if (next + mb > N) {
      perm = at::randperm(N, m.generator, at::TensorOptions().dtype(at::kLong));
      next = 0;
    }
    const at::Tensor rows = d.rowsOf(perm.narrow(0, next, mb));
    next += mb;
    const NormalParams p = w.decision->forward(d.obs.index_select(0, rows));
    const TanhNormal dist(p.loc, p.scale, w.decision_box);
    m.imitation_opt->step(teacherNll(dist, d.z.index_select(0, rows), stop_weight));
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void MappoTrainer::saveCheckpoint(const std::string& path) const {
  CheckpointContents c = impl_->checkpointContents();
  c.iteration = iteration();
  xpmarl::saveCheckpoint(path, c);
}

void MappoTrainer::loadCheckpoint(const std::string& path) {
  CheckpointContents c = impl_->checkpointContents();
  xpmarl::loadCheckpoint(path, c);
  if (c.iteration != iteration())
    throw Error("checkpoint '" + path + "': iteration " + std::to_string(c.iteration) +
                " does not match its optimiser's schedule (" + std::to_string(iteration()) + ")");
}

}  // namespace xpmarl
