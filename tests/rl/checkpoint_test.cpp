#include "rl/checkpoint.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <unistd.h>

#include <ATen/ATen.h>
#include <ATen/CPUGeneratorImpl.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <torch/optim/adam.h>

#include "core/error.h"
#include "rl/networks.h"
#include "rl/ppo_loss.h"
#include "rl/tanh_normal.h"

namespace xpmarl {
namespace {

namespace fs = std::filesystem;

class Checkpoint : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("xpmarl_ckpt_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string file(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

// A small actor + critic with an optimiser that has taken a few steps, so Adam holds moments.
struct Learner {
  NetworkConfig net;
  ActorNet actor{nullptr};
  CentralCritic critic{nullptr};
  std::unique_ptr<PpoOptimizer> opt;
  at::Generator gen = makeTorchGenerator(0);

  explicit Learner(std::uint64_t seed, int obs_dim = 6) {
    net.hidden = 16;
    seedTorch(seed);
    actor = ActorNet(obs_dim, 2, net);
    critic = CentralCritic(3, obs_dim, net);
    std::vector<at::Tensor> params = actor->parameters();
    for (const at::Tensor& p : critic->parameters()) params.push_back(p);
    opt = std::make_unique<PpoOptimizer>(params, PpoConfig{});
    gen = makeTorchGenerator(seed + 100);
  }
  void train(int steps) {
    for (int i = 0; i < steps; ++i) {
      const at::Tensor obs = at::randn({8, 3, actor->obsDim()}, gen);
      const NormalParams p = actor->forward(obs);
      opt->step(p.loc.pow(2).mean() + p.scale.mean() + critic->forward(obs).pow(2).mean());
    }
    opt->endIteration();
  }
  CheckpointContents contents() {
    return CheckpointContents{{{"actor", actor.get()}, {"critic", critic.get()}}, {{"decision", opt.get()}},
                              {{"collector", &gen}}, true, 0};
  }
};

void expectSameTensors(const std::vector<at::Tensor>& a, const std::vector<at::Tensor>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(at::equal(a[i], b[i])) << "tensor " << i;
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no Error thrown)";
}

TEST_F(Checkpoint, RoundTripIsBitIdenticalAndResumesIdentically) {
  Learner a(1);
  a.train(3);
  CheckpointContents saved = a.contents();
  saved.iteration = 17;
  at::manual_seed(1234);
  saveCheckpoint(file("run.ckpt"), saved);
  const at::Tensor global_next = at::randn({4});

  Learner b(2);  // different weights, no optimiser state
  CheckpointContents loaded = b.contents();
  loadCheckpoint(file("run.ckpt"), loaded);
  EXPECT_EQ(loaded.iteration, 17);
  EXPECT_FALSE(fs::exists(file("run.ckpt.tmp")));
  expectSameTensors(a.actor->parameters(), b.actor->parameters());
  expectSameTensors(a.critic->parameters(), b.critic->parameters());
  EXPECT_EQ(b.opt->iteration(), 1);
  EXPECT_DOUBLE_EQ(b.opt->learningRate(), a.opt->learningRate());
  const auto& params_a = a.opt->parameters();
  const auto& params_b = b.opt->parameters();
  for (size_t i = 0; i < params_a.size(); ++i) {
    const auto& sa = static_cast<const torch::optim::AdamParamState&>(
        *a.opt->adam().state().at(c10::guts::to_string(params_a[i].unsafeGetTensorImpl())));
    const auto& sb = static_cast<const torch::optim::AdamParamState&>(
        *b.opt->adam().state().at(c10::guts::to_string(params_b[i].unsafeGetTensorImpl())));
    EXPECT_EQ(sa.step(), sb.step());
    EXPECT_TRUE(at::equal(sa.exp_avg(), sb.exp_avg()));
    EXPECT_TRUE(at::equal(sa.exp_avg_sq(), sb.exp_avg_sq()));
  }
  EXPECT_TRUE(at::equal(at::randn({4}), global_next));  // the global generator was restored too

  // Resuming: the same further training from both gives the same weights, bit for bit.
  a.train(2);
  b.train(2);
  expectSameTensors(a.actor->parameters(), b.actor->parameters());
  expectSameTensors(a.critic->parameters(), b.critic->parameters());
}

TEST_F(Checkpoint, TruncatedOrCorruptFilesThrowNamingTheFile) {
  Learner a(1);
  a.train(1);
  const std::string path = file("run.ckpt");
  saveCheckpoint(path, a.contents());
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  Learner b(2);
  CheckpointContents target = b.contents();
  auto writeAndLoad = [&](const std::string& name, const std::string& content) {
    std::ofstream(file(name), std::ios::binary) << content;
    return errorOf([&] { loadCheckpoint(file(name), target); });
  };
  const std::string truncated = writeAndLoad("truncated.ckpt", bytes.substr(0, bytes.size() / 2));
  EXPECT_NE(truncated.find(file("truncated.ckpt")), std::string::npos) << truncated;
  EXPECT_NE(truncated.find("truncated"), std::string::npos) << truncated;
  std::string flipped = bytes;
  flipped[flipped.size() - 100] ^= 0x5a;
  const std::string corrupt = writeAndLoad("corrupt.ckpt", flipped);
  EXPECT_NE(corrupt.find(file("corrupt.ckpt")), std::string::npos) << corrupt;
  EXPECT_NE(corrupt.find("checksum"), std::string::npos) << corrupt;
  const std::string empty = writeAndLoad("empty.ckpt", "");
  EXPECT_NE(empty.find("not an xpmarl checkpoint"), std::string::npos) << empty;
  const std::string missing = errorOf([&] { loadCheckpoint(file("missing.ckpt"), target); });
  EXPECT_NE(missing.find(file("missing.ckpt")), std::string::npos) << missing;
}

TEST_F(Checkpoint, WrongShapesOrMissingPartsThrowNamingTheMismatch) {
  Learner six(1, 6);
  six.train(1);
  const std::string path = file("six.ckpt");
  saveCheckpoint(path, six.contents());

  Learner seven(2, 7);  // obs 7 instead of 6: the first Linear of actor and critic differ
  CheckpointContents wrong = seven.contents();
  const std::string msg = errorOf([&] { loadCheckpoint(path, wrong); });
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("module 'actor' entry 'param:layers.0.weight' has shape [16, 6]"), std::string::npos) << msg;
  EXPECT_NE(msg.find("expected [16, 7]"), std::string::npos) << msg;

  Learner deeper(3);
  deeper.net.depth = 3;
  deeper.actor = ActorNet(6, 2, deeper.net);
  CheckpointContents extra_layer = deeper.contents();
  extra_layer.optimizers.clear();
  const std::string missing_layer = errorOf([&] { loadCheckpoint(path, extra_layer); });
  EXPECT_NE(missing_layer.find("sections"), std::string::npos) << missing_layer;
  extra_layer.optimizers = {{"decision", six.opt.get()}};
  const std::string missing_param = errorOf([&] { loadCheckpoint(path, extra_layer); });
  EXPECT_NE(missing_param.find("module 'actor' is missing 'param:layers.6."), std::string::npos)
      << missing_param;
}

// Python must read the export with torch.load and compute the same actor outputs from it.
TEST_F(Checkpoint, ExportedActorWeightsLoadInPythonTorch) {
  if (std::system("/usr/bin/python3 -c 'import torch' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "/usr/bin/python3 cannot import torch (apt-get install -y python3-torch to run this test)";
  seedTorch(5);
  NetworkConfig net;
  net.hidden = 32;
  ActorNet actor(36, 2, net);
  const std::string path = file("actor.pt");
  exportWeights(path, *actor);
  const at::Tensor obs = at::linspace(-1, 1, 36);
  const NormalParams p = actor->forward(obs);

  const std::string script = file("check.py");
  std::ofstream(script) << R"(import json, math, sys, torch
d = torch.load(sys.argv[1])
x = torch.linspace(-1, 1, 36)
names = sorted({k.rsplit('.', 1)[0] for k in d}, key=lambda n: int(n.split('.')[1]))
for i, n in enumerate(names):
    x = x @ d[n + '.weight'].T + d[n + '.bias']
    if i + 1 < len(names):
        x = torch.tanh(x)
loc, raw = x.chunk(2)
b = math.log(math.expm1(1.0 - 0.01))
scale = (torch.nn.functional.softplus(raw + b) + 0.01).clamp_min(1e-4)
print(json.dumps({"keys": sorted(d.keys()), "loc": loc.tolist(), "scale": scale.tolist()}))
)";
  const std::string cmd = "/usr/bin/python3 " + script + " " + path + " 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  ASSERT_TRUE(pipe);
  std::string out;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, pipe.get())) out.append(buf, n);
  nlohmann::json j;
  ASSERT_NO_THROW(j = nlohmann::json::parse(out.substr(out.rfind('{')))) << out;
  EXPECT_EQ(j["keys"], (nlohmann::json{"layers.0.bias", "layers.0.weight", "layers.2.bias", "layers.2.weight",
                                       "layers.4.bias", "layers.4.weight"}));
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(j["loc"][i].get<double>(), p.loc[i].item<double>(), 1e-5);
    EXPECT_NEAR(j["scale"][i].get<double>(), p.scale[i].item<double>(), 1e-5);
  }
}

}  // namespace
}  // namespace xpmarl
