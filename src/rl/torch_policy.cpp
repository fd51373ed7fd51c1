#include "rl/torch_policy.h"

#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <mutex>
#include <utility>

#include <torch/serialize.h>

#include "core/error.h"
#include "io/atomic_file.h"
#include "rl/policy_weights.h"
#include "rl/actor_forward.h"
#include "rl/tanh_normal.h"

namespace xpmarl {
namespace {

constexpr int kActionDims = 2;

// Reads "<prefix>layers.<i>.weight|bias" into an actor whose architecture the shapes give.
ActorNet actorFromTensors(const std::map<std::string, at::Tensor>& t, const std::string& prefix, int action_dim,
                          const std::string& file) {
  std::vector<std::pair<at::Tensor, at::Tensor>> linear;
  for (int i = 0;; i += 2) {
    auto w = t.find(prefix + "layers." + std::to_string(i) + ".weight");
    auto b = t.find(prefix + "layers." + std::to_string(i) + ".bias");
    if (w == t.end() && b == t.end()) break;
    if (w == t.end() || b == t.end() || w->second.dim() != 2 || b->second.dim() != 1 ||
        w->second.size(0) != b->second.size(0))
      throw Error("policy file '" + file + "': malformed layer " + std::to_string(i) + " of '" + prefix + "'");
    linear.push_back({w->second, b->second});
  }
  if (linear.size() < 2) throw Error("policy file '" + file + "': no actor '" + prefix + "' in it");
  NetworkConfig cfg;
  cfg.depth = static_cast<int>(linear.size()) - 1;
  cfg.hidden = static_cast<int>(linear[0].first.size(0));
  const int obs = static_cast<int>(linear[0].first.size(1));
  if (linear.back().first.size(0) != 2 * action_dim)
    throw Error("policy file '" + file + "': actor '" + prefix + "' has " +
                std::to_string(linear.back().first.size(0)) + " outputs, expected " + std::to_string(2 * action_dim));
  ActorNet actor(obs, action_dim, cfg);
  torch::NoGradGuard no_grad;
  for (auto& p : actor->named_parameters()) {
    auto it = t.find(prefix + p.key());
    if (it == t.end()) throw Error("policy file '" + file + "': missing '" + prefix + p.key() + "'");
    if (it->second.sizes() != p.value().sizes())
      throw Error("policy file '" + file + "': '" + prefix + p.key() + "' has the wrong shape");
    p.value().copy_(it->second.to(at::kFloat));
  }
  return actor;
}

void addActor(c10::Dict<std::string, at::Tensor>& d, const ActorNet& actor, const std::string& prefix) {
  for (const auto& p : actor->named_parameters()) d.insert(prefix + p.key(), p.value().detach().clone());
}

}  // namespace

ActorForward actorForward(const ActorNet& actor, ActorKernel kernel) {
  std::vector<std::pair<Eigen::MatrixXf, Eigen::VectorXf>> layers;
  std::map<std::string, at::Tensor> params;
  for (const auto& p : actor->named_parameters()) params[p.key()] = p.value().detach().to(at::kFloat).contiguous();
  for (int i = 0;; i += 2) {
    auto w = params.find("layers." + std::to_string(i) + ".weight");
    if (w == params.end()) break;
    const at::Tensor& b = params.at("layers." + std::to_string(i) + ".bias");
    // torch is row-major [out, in]: a row-major map of the same bytes.
    const Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> wm(
        w->second.data_ptr<float>(), w->second.size(0), w->second.size(1));
    layers.emplace_back(Eigen::MatrixXf(wm), Eigen::Map<const Eigen::VectorXf>(b.data_ptr<float>(), b.size(0)));
  }
  return ActorForward(layers, actor->config(), kernel);
}

namespace {

// The TanhNormal of an action box in float (tanh_normal.h), per dimension: a = tanh(z) * half + mid and
// log p(a) = sum_d [log N(z; loc, scale) - log(1 - tanh^2 z)] - sum_d log half (the stable form).
struct BoxMap {
  explicit BoxMap(const ActionBox& box) {
    for (int k = 0; k < box.dims(); ++k) {
      mid.push_back(static_cast<float>(0.5 * (box.high[k] + box.low[k])));
      half.push_back(static_cast<float>(0.5 * (box.high[k] - box.low[k])));
      log_half_sum += std::log(0.5 * (box.high[k] - box.low[k]));
    }
  }
  float action(float z, int k) const { return std::tanh(z) * half[k] + mid[k]; }
  float logProb(const float* z, const float* loc, const float* scale) const {
    static const double kLogSqrt2Pi = 0.5 * std::log(2.0 * M_PI), kLog2 = std::log(2.0);
    double sum = 0;
    for (std::size_t k = 0; k < mid.size(); ++k) {
      const double u = (double(z[k]) - loc[k]) / scale[k];
      const double m2z = -2.0 * z[k];
      const double softplus = m2z > 20.0 ? m2z : std::log1p(std::exp(m2z));
      sum += -0.5 * u * u - std::log(double(scale[k])) - kLogSqrt2Pi - 2.0 * (kLog2 - z[k] - softplus);
    }
    return static_cast<float>(sum - log_half_sum);
  }
  std::vector<float> mid, half;
  double log_half_sum = 0;
};

}  // namespace

PolicySet::PolicySet(std::unique_ptr<PolicyWeights> w) : weights_(std::move(w)) {}
PolicySet::PolicySet(PolicySet&&) noexcept = default;
PolicySet& PolicySet::operator=(PolicySet&&) noexcept = default;
PolicySet::~PolicySet() = default;

PolicySet PolicySet::random(int decision_obs, bool with_priority, std::uint64_t seed) {
  seedTorch(seed);
  auto w = std::make_unique<PolicyWeights>();
  w->decision = ActorNet(decision_obs, kActionDims, NetworkConfig{});
  if (with_priority) w->priority = ActorNet(32, 1, NetworkConfig{});
  return PolicySet(std::move(w));
}

PolicySet PolicySet::load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("policy file '" + path + "': cannot open it");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.empty()) throw Error("policy file '" + path + "': the file is empty");
  return fromBytes(bytes, path);
}

PolicySet PolicySet::fromBytes(const std::string& file_bytes, const std::string& path) {
  const std::vector<char> bytes(file_bytes.begin(), file_bytes.end());
  if (bytes.empty()) throw Error("policy file '" + path + "': no bytes");
  std::map<std::string, at::Tensor> tensors;
  try {
    const c10::IValue value = torch::pickle_load(bytes);
    if (!value.isGenericDict()) throw Error("policy file '" + path + "': not a dict of named tensors");
    for (const auto& item : value.toGenericDict()) {
      if (!item.key().isString() || !item.value().isTensor())
        throw Error("policy file '" + path + "': not a dict of named tensors");
      tensors[item.key().toStringRef()] = item.value().toTensor();
    }
  } catch (const c10::Error& e) {
    throw Error("policy file '" + path + "': not a readable policy (" + std::string(e.what_without_backtrace()) + ")");
  }
  auto w = std::make_unique<PolicyWeights>();
  w->decision = actorFromTensors(tensors, "decision.", kActionDims, path);
  bool has_priority = false;
  for (const auto& [k, v] : tensors) has_priority |= k.rfind("priority.", 0) == 0;
  if (has_priority) {
    w->priority = actorFromTensors(tensors, "priority.", 1, path);
    if (w->priority->obsDim() != 32) throw Error("policy file '" + path + "': the priority actor must read 32 values");
  }
  if (w->decision->obsDim() != 32 && w->decision->obsDim() != 36)
    throw Error("policy file '" + path + "': the decision actor reads " + std::to_string(w->decision->obsDim()) +
                " values, expected 32 or 36");
  return PolicySet(std::move(w));
}

PolicyShape PolicySet::shape() const { return {weights_->decision->obsDim(), !weights_->priority.is_empty()}; }

std::string PolicySet::bytes() const {
  c10::Dict<std::string, at::Tensor> d;
  addActor(d, weights_->decision, "decision.");
  if (!weights_->priority.is_empty()) addActor(d, weights_->priority, "priority.");
  const std::vector<char> bytes = torch::pickle_save(c10::IValue(d));
  return std::string(bytes.begin(), bytes.end());
}

void PolicySet::save(const std::string& path) const { writeFileAtomically(path, bytes()); }

struct ActorDecisionPolicy::State {
  State(ActorForward a, BoxMap b, bool s, at::Generator g)
      : actor(std::move(a)), box(std::move(b)), sample(s), generator(std::move(g)) {}
  ActorForward actor;
  BoxMap box;
  bool sample = false;
  at::Generator generator;
  int n = 0;
  std::vector<float> noise;  // [n * 2] standard normals of this step
  std::vector<float> latents, log_probs;
  std::vector<float> obs, loc, scale;  // scratch of a pass
};

ActorDecisionPolicy::ActorDecisionPolicy(PolicySet& set, bool sample, std::uint64_t seed)
    : state_(std::make_shared<State>(actorForward(set.weights().decision), BoxMap(set.weights().decision_box), sample,
                                     makeTorchGenerator(seed))) {}

int ActorDecisionPolicy::observationSize() const { return state_->actor.obsDim(); }

void ActorDecisionPolicy::beginStep(int n_agents) {
  State& s = *state_;
  s.n = n_agents;
  if (s.sample) {
    const at::Tensor noise = at::randn({n_agents, kActionDims}, s.generator, at::kFloat).contiguous();
    s.noise.assign(noise.data_ptr<float>(), noise.data_ptr<float>() + noise.numel());
  }
  s.latents.assign(static_cast<std::size_t>(n_agents) * kActionDims, 0.f);
  s.log_probs.assign(static_cast<std::size_t>(n_agents), 0.f);
}

const std::vector<float>& ActorDecisionPolicy::latents() const { return state_->latents; }
const std::vector<float>& ActorDecisionPolicy::logProbs() const { return state_->log_probs; }

Eigen::MatrixX2d ActorDecisionPolicy::act(const ObservationBatch& rows, const std::vector<int>& agents) {
  State& s = *state_;
  const int width = s.actor.obsDim(), k = static_cast<int>(agents.size());
  if (rows.rows() != k) throw Error("policy: one observation row per agent");
  if (rows.cols() != width)
    throw Error("policy: observation width " + std::to_string(rows.cols()) + ", the actor reads " +
                std::to_string(width));
  for (int a : agents)
    if (a < 0 || a >= s.n) throw Error("policy: agent index " + std::to_string(a) + " outside this step's batch");
  s.obs.resize(static_cast<std::size_t>(k) * width);
  for (int r = 0; r < k; ++r)
    for (int c = 0; c < width; ++c) s.obs[static_cast<std::size_t>(r) * width + c] = static_cast<float>(rows(r, c));
  s.loc.resize(static_cast<std::size_t>(k) * kActionDims);
  s.scale.resize(s.loc.size());
  s.actor.forward(s.obs.data(), k, s.loc.data(), s.scale.data());
  Eigen::MatrixX2d out(k, 2);
  for (int r = 0; r < k; ++r) {
    const int i = agents[static_cast<std::size_t>(r)];
    float* z = &s.latents[static_cast<std::size_t>(i) * kActionDims];
    const float* loc = &s.loc[static_cast<std::size_t>(r) * kActionDims];
    const float* scale = &s.scale[static_cast<std::size_t>(r) * kActionDims];
    for (int d = 0; d < kActionDims; ++d) {
      z[d] = s.sample ? loc[d] + scale[d] * s.noise[static_cast<std::size_t>(i) * kActionDims + d] : loc[d];
      out(r, d) = s.box.action(z[d], d);
    }
    s.log_probs[static_cast<std::size_t>(i)] = s.box.logProb(z, loc, scale);
  }
  return out;
}

struct ActorPriorityPolicy::State {
  State(ActorForward a, BoxMap b, bool s, at::Generator g)
      : actor(std::move(a)), box(std::move(b)), sample(s), generator(std::move(g)) {}
  ActorForward actor;
  BoxMap box;
  bool sample = false;
  at::Generator generator;
  std::vector<float> latents, log_probs;
  std::vector<float> obs, loc, scale;  // scratch of a pass
};

namespace {
const ActorNet& priorityActorOf(PolicySet& set) {
  if (set.weights().priority.is_empty()) throw Error("this policy has no priority actor (needed by M1 and M5)");
  return set.weights().priority;
}
}  // namespace

ActorPriorityPolicy::ActorPriorityPolicy(PolicySet& set, bool sample, std::uint64_t seed)
    : state_(std::make_shared<State>(actorForward(priorityActorOf(set)), BoxMap(set.weights().priority_box), sample,
                                     makeTorchGenerator(seed))) {}

int ActorPriorityPolicy::observationSize() const { return state_->actor.obsDim(); }

std::vector<double> ActorPriorityPolicy::scores(const ObservationBatch& observations) {
  State& s = *state_;
  const int width = s.actor.obsDim(), n = static_cast<int>(observations.rows());
  if (observations.cols() != width) throw Error("priority policy: observations must have 32 values");
  s.obs.resize(static_cast<std::size_t>(n) * width);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < width; ++c)
      s.obs[static_cast<std::size_t>(r) * width + c] = static_cast<float>(observations(r, c));
  s.loc.resize(static_cast<std::size_t>(n));
  s.scale.resize(s.loc.size());
  s.actor.forward(s.obs.data(), n, s.loc.data(), s.scale.data());
  s.latents = s.loc;
  if (s.sample) {
    const at::Tensor noise = at::randn({n, 1}, s.generator, at::kFloat).contiguous();
    for (int r = 0; r < n; ++r) s.latents[static_cast<std::size_t>(r)] += s.scale[r] * noise.data_ptr<float>()[r];
  }
  s.log_probs.resize(static_cast<std::size_t>(n));
  std::vector<double> score(static_cast<std::size_t>(n));
  for (int r = 0; r < n; ++r) {
    s.log_probs[r] = s.box.logProb(&s.latents[r], &s.loc[r], &s.scale[r]);
    score[r] = s.box.action(s.latents[r], 0);
  }
  return score;
}

const std::vector<float>& ActorPriorityPolicy::latents() const { return state_->latents; }
const std::vector<float>& ActorPriorityPolicy::logProbs() const { return state_->log_probs; }

void useTorchThreads(int n) { configureTorchThreads(n); }

}  // namespace xpmarl
