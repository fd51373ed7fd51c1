#include "rl/checkpoint.h"

#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

#include <ATen/CPUGeneratorImpl.h>
#include <torch/nn/module.h>
#include <torch/optim/adam.h>
#include <torch/serialize.h>

#include "core/error.h"
#include "io/atomic_file.h"
#include "rl/ppo_loss.h"

namespace xpmarl {
namespace {

constexpr const char* kMagic = "xpmarl-checkpoint";
constexpr int kVersion = 1;

using TensorDict = c10::Dict<std::string, at::Tensor>;
using Sections = c10::Dict<std::string, TensorDict>;

std::uint64_t fnv1a(const char* data, size_t n) {
  std::uint64_t h = 1469598103934665603ull;
  for (size_t i = 0; i < n; ++i) h = (h ^ static_cast<unsigned char>(data[i])) * 1099511628211ull;
  return h;
}

std::string hex(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

std::string shapeText(const at::Tensor& t) { return c10::str(t.sizes()); }

// Independent copies, so the file never aliases live parameters.
at::Tensor snapshot(const at::Tensor& t) { return t.detach().clone().contiguous(); }

std::string adamKey(const at::Tensor& p) { return c10::guts::to_string(p.unsafeGetTensorImpl()); }

TensorDict moduleEntries(const torch::nn::Module& module) {
  TensorDict d;
  for (const auto& p : module.named_parameters(true)) d.insert("param:" + p.key(), snapshot(p.value()));
  for (const auto& b : module.named_buffers(true)) d.insert("buffer:" + b.key(), snapshot(b.value()));
  return d;
}

TensorDict optimizerEntries(PpoOptimizer& opt) {
  TensorDict d;
  d.insert("iteration", at::scalar_tensor(static_cast<int64_t>(opt.iteration()), at::kLong));
  d.insert("lr", at::scalar_tensor(opt.learningRate(), at::kDouble));
  const auto& state = opt.adam().state();
  const auto& params = opt.parameters();
  for (size_t i = 0; i < params.size(); ++i) {
    auto it = state.find(adamKey(params[i]));
    if (it == state.end()) continue;  // no step taken yet for this parameter
    const auto& s = static_cast<const torch::optim::AdamParamState&>(*it->second);
    const std::string k = std::to_string(i) + ":";
    d.insert(k + "step", at::scalar_tensor(static_cast<int64_t>(s.step()), at::kLong));
    d.insert(k + "exp_avg", snapshot(s.exp_avg()));
    d.insert(k + "exp_avg_sq", snapshot(s.exp_avg_sq()));
    if (s.max_exp_avg_sq().defined()) d.insert(k + "max_exp_avg_sq", snapshot(s.max_exp_avg_sq()));
  }
  return d;
}

at::Tensor generatorState(at::Generator g) {  // a handle: copies share the engine
  std::lock_guard<std::mutex> lock(g.mutex());
  return g.get_state();
}

// --- loading ---------------------------------------------------------------------------------------------

using FileDict = std::map<std::string, at::Tensor>;

struct Loader {
  std::string path;
  std::map<std::string, FileDict> sections;

  [[noreturn]] void fail(const std::string& what) const {
    throw Error("checkpoint '" + path + "': " + what);
  }

  const FileDict& section(const std::string& name) const {
    auto it = sections.find(name);
    if (it == sections.end()) fail("has no section '" + name + "' (saved with different contents?)");
    return it->second;
  }

  // The payload as {section: {entry: tensor}}; anything else is a damaged or foreign file.
  void parse(const c10::IValue& value) {
    if (!value.isGenericDict()) fail("corrupt payload: not a dictionary of sections");
    for (const auto& item : value.toGenericDict()) {
      if (!item.key().isString() || !item.value().isGenericDict()) fail("corrupt payload: malformed section");
      FileDict& d = sections[item.key().toStringRef()];
      for (const auto& e : item.value().toGenericDict()) {
        if (!e.key().isString() || !e.value().isTensor())
          fail("corrupt payload: malformed entry in section '" + item.key().toStringRef() + "'");
        d.emplace(e.key().toStringRef(), e.value().toTensor());
      }
    }
  }

  at::Tensor entry(const FileDict& d, const std::string& section_name, const std::string& key) const {
    auto it = d.find(key);
    if (it == d.end()) fail("section '" + section_name + "' has no entry '" + key + "'");
    return it->second;
  }

  void expectSameShape(const std::string& where, const at::Tensor& file, const at::Tensor& expected) const {
    if (!file.sizes().equals(expected.sizes()) || file.scalar_type() != expected.scalar_type())
      fail(where + " has shape " + shapeText(file) + " (" + std::string(c10::toString(file.scalar_type())) +
           ") in the file, expected " + shapeText(expected) + " (" +
           std::string(c10::toString(expected.scalar_type())) + ")");
  }

  std::int64_t scalarInt(const FileDict& d, const std::string& section_name, const std::string& key) const {
    const at::Tensor t = entry(d, section_name, key);
    if (t.numel() != 1 || t.scalar_type() != at::kLong) fail("'" + section_name + "/" + key + "' is not an integer");
    return t.item<int64_t>();
  }

  void loadModule(const std::string& name, torch::nn::Module& module) const {
    const std::string sec = "module:" + name;
    const FileDict& d = section(sec);
    std::map<std::string, at::Tensor> expected;
    for (const auto& p : module.named_parameters(true)) expected.emplace("param:" + p.key(), p.value());
    for (const auto& b : module.named_buffers(true)) expected.emplace("buffer:" + b.key(), b.value());
    for (const auto& item : d)
      if (!expected.count(item.first)) fail("module '" + name + "' has an unexpected entry '" + item.first + "'");
    for (const auto& item : expected)
      if (!d.count(item.first)) fail("module '" + name + "' is missing '" + item.first + "'");
    for (const auto& [key, target] : expected)
      expectSameShape("module '" + name + "' entry '" + key + "'", d.at(key), target);
    at::NoGradGuard no_grad;
    for (auto& [key, target] : expected) target.copy_(d.at(key));
  }

  void loadOptimizer(const std::string& name, PpoOptimizer& opt) const {
    const std::string sec = "optimizer:" + name;
    const FileDict& d = section(sec);
    const auto& params = opt.parameters();
    size_t known = 2;  // iteration, lr
    std::vector<std::unique_ptr<torch::optim::AdamParamState>> states(params.size());
    for (size_t i = 0; i < params.size(); ++i) {
      const std::string k = std::to_string(i) + ":";
      if (!d.count(k + "step")) continue;
      auto s = std::make_unique<torch::optim::AdamParamState>();
      s->step(scalarInt(d, sec, k + "step"));
      const std::string where = "optimizer '" + name + "' parameter " + std::to_string(i);
      for (const char* moment : {"exp_avg", "exp_avg_sq", "max_exp_avg_sq"}) {
        if (!d.count(k + moment)) {
          if (std::string(moment) == "max_exp_avg_sq") continue;
          fail(where + " is missing '" + moment + "'");
        }
        const at::Tensor t = d.at(k + moment);
        expectSameShape(where + " '" + moment + "'", t, params[i]);
        const at::Tensor copy = t.clone();
        if (std::string(moment) == "exp_avg") s->exp_avg(copy);
        else if (std::string(moment) == "exp_avg_sq") s->exp_avg_sq(copy);
        else s->max_exp_avg_sq(copy);
        ++known;
      }
      ++known;
      states[i] = std::move(s);
    }
    if (known != d.size())
      fail("optimizer '" + name + "' holds state for " + std::to_string(d.size()) +
           " entries, but only " + std::to_string(known) + " match its " + std::to_string(params.size()) +
           " parameters (saved for a different model?)");
    const std::int64_t iteration = scalarInt(d, sec, "iteration");
    auto& state = opt.adam().state();
    state.clear();
    for (size_t i = 0; i < params.size(); ++i)
      if (states[i]) state[adamKey(params[i])] = std::move(states[i]);
    opt.setIteration(iteration);
  }

  void loadGenerator(const std::string& name, at::Generator& g) const {
    const std::string sec = "generators";
    const at::Tensor t = entry(section(sec), sec, name);
    expectSameShape("generator '" + name + "'", t, generatorState(g));
    std::lock_guard<std::mutex> lock(g.mutex());
    g.set_state(t);
  }
};

std::string readWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("checkpoint '" + path + "': cannot open the file");
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

void saveCheckpoint(const std::string& path, const CheckpointContents& c) {
  Sections sections;
  TensorDict meta;
  meta.insert("iteration", at::scalar_tensor(static_cast<int64_t>(c.iteration), at::kLong));
  sections.insert("meta", meta);
  for (const auto& [name, module] : c.modules) sections.insert("module:" + name, moduleEntries(*module));
  for (const auto& [name, opt] : c.optimizers) sections.insert("optimizer:" + name, optimizerEntries(*opt));
  TensorDict gens;
  for (const auto& [name, g] : c.generators) gens.insert(name, generatorState(*g));
  if (c.global_generator) gens.insert("torch:global", generatorState(at::detail::getDefaultCPUGenerator()));
  sections.insert("generators", gens);

  const std::vector<char> payload = torch::pickle_save(c10::IValue(sections));
  std::string file = std::string(kMagic) + " " + std::to_string(kVersion) + " " + std::to_string(payload.size()) +
                     " " + hex(fnv1a(payload.data(), payload.size())) + "\n";
  file.append(payload.data(), payload.size());
  writeFileAtomically(path, file);
}

void loadCheckpoint(const std::string& path, CheckpointContents& c) {
  Loader loader{path, {}};
  const std::string file = readWholeFile(path);
  const size_t eol = file.find('\n');
  std::istringstream header(file.substr(0, eol == std::string::npos ? 0 : eol));
  std::string magic, sum;
  int version = 0;
  size_t size = 0;
  if (!(header >> magic >> version >> size >> sum) || magic != kMagic)
    loader.fail("not an xpmarl checkpoint (no '" + std::string(kMagic) + "' header)");
  if (version != kVersion)
    loader.fail("format version " + std::to_string(version) + ", this build reads " + std::to_string(kVersion));
  const size_t have = file.size() - eol - 1;
  if (have != size)
    loader.fail(have < size ? "truncated: " + std::to_string(have) + " of " + std::to_string(size) + " payload bytes"
                            : "has " + std::to_string(have - size) + " unexpected trailing bytes");
  const char* payload = file.data() + eol + 1;
  if (hex(fnv1a(payload, size)) != sum) loader.fail("corrupt: checksum mismatch");

  try {
    const c10::IValue value = torch::pickle_load(std::vector<char>(payload, payload + size));
    loader.parse(value);
  } catch (const c10::Error& e) {
    loader.fail(std::string("corrupt payload: ") + e.what_without_backtrace());
  }

  const FileDict& meta = loader.section("meta");
  size_t expected_sections = 2 + c.modules.size() + c.optimizers.size();
  if (loader.sections.size() != expected_sections)
    loader.fail("holds " + std::to_string(loader.sections.size()) + " sections, expected " +
                std::to_string(expected_sections) + " (saved with different contents?)");
  try {
    for (const auto& [name, module] : c.modules) loader.loadModule(name, *module);
    for (const auto& [name, opt] : c.optimizers) loader.loadOptimizer(name, *opt);
    const FileDict& gens = loader.section("generators");
    const size_t n_gens = c.generators.size() + (c.global_generator ? 1 : 0);
    if (gens.size() != n_gens)
      loader.fail("holds " + std::to_string(gens.size()) + " generator states, expected " + std::to_string(n_gens));
    for (const auto& [name, g] : c.generators) loader.loadGenerator(name, *g);
    if (c.global_generator) {
      at::Generator global = at::detail::getDefaultCPUGenerator();
      loader.loadGenerator("torch:global", global);
    }
  } catch (const c10::Error& e) {
    loader.fail(std::string("cannot restore: ") + e.what_without_backtrace());
  }
  c.iteration = loader.scalarInt(meta, "meta", "iteration");
}

void exportWeights(const std::string& path, const torch::nn::Module& module) {
  TensorDict d;
  for (const auto& p : module.named_parameters(true)) d.insert(p.key(), snapshot(p.value()));
  for (const auto& b : module.named_buffers(true)) d.insert(b.key(), snapshot(b.value()));
  const std::vector<char> bytes = torch::pickle_save(c10::IValue(d));
  writeFileAtomically(path, std::string(bytes.begin(), bytes.end()));
}

}  // namespace xpmarl
