#include "rl/torch_policy.h"

#include <fstream>
#include <iterator>
#include <map>
#include <mutex>

#include <torch/serialize.h>

#include "core/error.h"
#include "io/atomic_file.h"
#include "rl/policy_weights.h"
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

// Rows placed at their agents' positions in an n-row float batch (others zero).
at::Tensor agentBatch(const ObservationBatch& rows, const std::vector<int>& agents, int n, int width) {
  at::Tensor batch = at::zeros({n, width}, at::kFloat);
  float* dst = batch.data_ptr<float>();
  for (std::size_t k = 0; k < agents.size(); ++k) {
    const int a = agents[k];
    if (a < 0 || a >= n) throw Error("policy: agent index " + std::to_string(a) + " outside this step's batch");
    for (int c = 0; c < width; ++c) dst[a * width + c] = static_cast<float>(rows(static_cast<long>(k), c));
  }
  return batch;
}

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

struct TorchDecisionPolicy::State {
  ActorNet actor{nullptr};
  ActionBox box;
  bool sample = false;
  at::Generator generator;
  int n = 0;
  at::Tensor noise;  // [n, 2] standard normals of this step
  std::vector<float> latents, log_probs;
};

TorchDecisionPolicy::TorchDecisionPolicy(PolicySet& set, bool sample, std::uint64_t seed)
    : state_(std::make_shared<State>()) {
  state_->actor = set.weights().decision;
  state_->box = set.weights().decision_box;
  state_->sample = sample;
  state_->generator = makeTorchGenerator(seed);
}

int TorchDecisionPolicy::observationSize() const { return state_->actor->obsDim(); }

void TorchDecisionPolicy::beginStep(int n_agents) {
  state_->n = n_agents;
  if (state_->sample) state_->noise = at::randn({n_agents, kActionDims}, state_->generator, at::kFloat);
  state_->latents.assign(static_cast<std::size_t>(n_agents) * kActionDims, 0.f);
  state_->log_probs.assign(static_cast<std::size_t>(n_agents), 0.f);
}

const std::vector<float>& TorchDecisionPolicy::latents() const { return state_->latents; }
const std::vector<float>& TorchDecisionPolicy::logProbs() const { return state_->log_probs; }

Eigen::MatrixX2d TorchDecisionPolicy::act(const ObservationBatch& rows, const std::vector<int>& agents) {
  State& s = *state_;
  if (rows.rows() != static_cast<long>(agents.size())) throw Error("policy: one observation row per agent");
  if (rows.cols() != s.actor->obsDim())
    throw Error("policy: observation width " + std::to_string(rows.cols()) + ", the actor reads " +
                std::to_string(s.actor->obsDim()));
  torch::NoGradGuard no_grad;
  const NormalParams params = s.actor->forward(agentBatch(rows, agents, s.n, s.actor->obsDim()));
  at::Tensor z = params.loc;
  if (s.sample) z = params.loc + params.scale * s.noise;
  z = z.contiguous();
  const TanhNormal dist(params.loc, params.scale, s.box);
  const at::Tensor action = dist.toAction(z).contiguous();
  const at::Tensor logp = dist.logProbOfLatent(z).contiguous();
  const float* a = action.data_ptr<float>();
  const float* zp = z.data_ptr<float>();
  const float* lp = logp.data_ptr<float>();
  Eigen::MatrixX2d out(static_cast<long>(agents.size()), 2);
  for (std::size_t k = 0; k < agents.size(); ++k) {
    const int i = agents[k];
    out(static_cast<long>(k), 0) = a[i * 2];
    out(static_cast<long>(k), 1) = a[i * 2 + 1];
    s.latents[i * 2] = zp[i * 2];
    s.latents[i * 2 + 1] = zp[i * 2 + 1];
    s.log_probs[i] = lp[i];
  }
  return out;
}

struct TorchPriorityPolicy::State {
  ActorNet actor{nullptr};
  ActionBox box;
  bool sample = false;
  at::Generator generator;
  std::vector<float> latents, log_probs;
};

TorchPriorityPolicy::TorchPriorityPolicy(PolicySet& set, bool sample, std::uint64_t seed)
    : state_(std::make_shared<State>()) {
  if (set.weights().priority.is_empty()) throw Error("this policy has no priority actor (needed by M1 and M5)");
  state_->actor = set.weights().priority;
  state_->box = set.weights().priority_box;
  state_->sample = sample;
  state_->generator = makeTorchGenerator(seed);
}

int TorchPriorityPolicy::observationSize() const { return state_->actor->obsDim(); }

std::vector<double> TorchPriorityPolicy::scores(const ObservationBatch& observations) {
  State& s = *state_;
  if (observations.cols() != s.actor->obsDim()) throw Error("priority policy: observations must have 32 values");
  torch::NoGradGuard no_grad;
  std::vector<int> all(observations.rows());
  for (int i = 0; i < observations.rows(); ++i) all[i] = i;
  const NormalParams params =
      s.actor->forward(agentBatch(observations, all, static_cast<int>(observations.rows()), s.actor->obsDim()));
  at::Tensor z = params.loc;
  if (s.sample) z = params.loc + params.scale * at::randn(params.loc.sizes(), s.generator, at::kFloat);
  z = z.contiguous();
  s.latents.assign(z.data_ptr<float>(), z.data_ptr<float>() + observations.rows());
  const TanhNormal dist(params.loc, params.scale, s.box);
  const at::Tensor logp = dist.logProbOfLatent(z).contiguous();
  s.log_probs.assign(logp.data_ptr<float>(), logp.data_ptr<float>() + observations.rows());
  const at::Tensor score = dist.toAction(z).contiguous();
  const float* p = score.data_ptr<float>();
  return std::vector<double>(p, p + observations.rows());
}

const std::vector<float>& TorchPriorityPolicy::latents() const { return state_->latents; }
const std::vector<float>& TorchPriorityPolicy::logProbs() const { return state_->log_probs; }

void useTorchThreads(int n) { configureTorchThreads(n); }

}  // namespace xpmarl
