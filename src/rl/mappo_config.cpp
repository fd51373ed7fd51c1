#include "rl/mappo_config.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <variant>

#include <nlohmann/json.hpp>

#include "core/error.h"

namespace xpmarl {
namespace {

// One JSON field bound to a struct member; the table drives reading, writing and unknown-key checks.
template <typename T>
struct Field {
  const char* name;
  std::variant<double T::*, int T::*, bool T::*> member;
};

template <typename T>
const std::vector<Field<T>>& fields();

template <>
const std::vector<Field<PpoConfig>>& fields<PpoConfig>() {
  using C = PpoConfig;
  static const std::vector<Field<C>> f = {
      {"lr_start", &C::lr_start},   {"lr_end", &C::lr_end},
      {"iterations", &C::iterations}, {"epochs", &C::epochs},
      {"minibatch", &C::minibatch}, {"clip", &C::clip},
      {"gamma", &C::gamma},         {"lambda", &C::lambda},
      {"entropy_coef", &C::entropy_coef}, {"critic_coef", &C::critic_coef},
      {"max_grad_norm", &C::max_grad_norm}, {"decay_lr", &C::decay_lr},
      {"normalize_advantage", &C::normalize_advantage}};
  return f;
}

template <>
const std::vector<Field<NetworkConfig>>& fields<NetworkConfig>() {
  using C = NetworkConfig;
  static const std::vector<Field<C>> f = {{"hidden", &C::hidden},
                                          {"depth", &C::depth},
                                          {"scale_bias_softplus", &C::scale_bias_softplus},
                                          {"scale_min", &C::scale_min},
                                          {"scale_offset", &C::scale_offset}};
  return f;
}

std::string keyName(const std::string& where, const std::string& key) {
  return where.empty() ? "'" + key + "'" : where + ": '" + key + "'";
}

[[noreturn]] void throwAll(const std::vector<std::string>& problems) {
  std::string msg = problems.size() == 1 ? "" : std::to_string(problems.size()) + " configuration problems:";
  for (const std::string& p : problems) msg += (msg.empty() ? "" : "\n  ") + p;
  throw Error(msg);
}

template <typename T>
T readFields(const nlohmann::json& j, const std::string& where) {
  std::vector<std::string> bad;
  T c;
  if (!j.is_object()) throw Error(where + ": expected a JSON object");
  for (const auto& [key, value] : j.items()) {
    const Field<T>* field = nullptr;
    for (const Field<T>& f : fields<T>())
      if (key == f.name) field = &f;
    if (!field) {
      std::string known;
      for (const Field<T>& f : fields<T>()) known += (known.empty() ? "" : ", ") + std::string(f.name);
      bad.push_back(keyName(where, key) + " is not a known key (known: " + known + ")");
      continue;
    }
    std::visit(
        [&](auto member) {
          using V = std::remove_reference_t<decltype(c.*member)>;
          if constexpr (std::is_same_v<V, bool>) {
            if (!value.is_boolean()) return bad.push_back(keyName(where, key) + " must be true or false");
            c.*member = value.template get<bool>();
          } else if constexpr (std::is_same_v<V, int>) {
            if (!value.is_number_integer()) return bad.push_back(keyName(where, key) + " must be an integer");
            c.*member = value.template get<int>();
          } else {
            if (!value.is_number()) return bad.push_back(keyName(where, key) + " must be a number");
            c.*member = value.template get<double>();
          }
        },
        field->member);
  }
  for (const std::string& p : problems(c)) bad.push_back(where.empty() ? p : where + ": " + p);
  if (!bad.empty()) throwAll(bad);
  return c;
}

template <typename T>
nlohmann::json writeFields(const T& c) {
  nlohmann::json j = nlohmann::json::object();
  for (const Field<T>& f : fields<T>()) std::visit([&](auto member) { j[f.name] = c.*member; }, f.member);
  return j;
}

bool positiveFinite(double v) { return std::isfinite(v) && v > 0; }

}  // namespace

ActionBox ActionBox::cpmDecision() {
  const double steer = 35.0 * M_PI / 180.0;
  return ActionBox{{-1.0, -steer}, {1.0, steer}};
}

ActionBox ActionBox::priorityScore() { return ActionBox{{-1.0}, {1.0}}; }

std::vector<std::string> problems(const PpoConfig& c) {
  std::vector<std::string> p;
  if (!positiveFinite(c.lr_start)) p.push_back("'lr_start' must be > 0");
  if (!(std::isfinite(c.lr_end) && c.lr_end >= 0)) p.push_back("'lr_end' must be >= 0");
  if (c.iterations < 1) p.push_back("'iterations' must be >= 1");
  if (c.epochs < 0) p.push_back("'epochs' must be >= 0 (0: collect only, no update)");
  if (c.minibatch < 1) p.push_back("'minibatch' must be >= 1");
  if (!(c.clip > 0 && c.clip < 1)) p.push_back("'clip' must be in (0, 1)");
  if (!(c.gamma >= 0 && c.gamma <= 1)) p.push_back("'gamma' must be in [0, 1]");
  if (!(c.lambda >= 0 && c.lambda <= 1)) p.push_back("'lambda' must be in [0, 1]");
  if (!(std::isfinite(c.entropy_coef) && c.entropy_coef >= 0)) p.push_back("'entropy_coef' must be >= 0");
  if (!(std::isfinite(c.critic_coef) && c.critic_coef >= 0)) p.push_back("'critic_coef' must be >= 0");
  if (!positiveFinite(c.max_grad_norm)) p.push_back("'max_grad_norm' must be > 0");
  return p;
}

std::vector<std::string> problems(const NetworkConfig& c) {
  std::vector<std::string> p;
  if (c.hidden < 1) p.push_back("'hidden' must be >= 1");
  if (c.depth < 0) p.push_back("'depth' must be >= 0");
  if (!(std::isfinite(c.scale_offset) && c.scale_offset >= 0)) p.push_back("'scale_offset' must be >= 0");
  if (!(std::isfinite(c.scale_bias_softplus) && c.scale_bias_softplus > c.scale_offset))
    p.push_back("'scale_bias_softplus' must be > 'scale_offset' (sigma at raw 0 is offset + a softplus > 0)");
  if (!positiveFinite(c.scale_min)) p.push_back("'scale_min' must be > 0");
  return p;
}

std::vector<std::string> problems(const ActionBox& b) {
  std::vector<std::string> p;
  if (b.low.empty()) p.push_back("'low' and 'high' must hold at least one dimension");
  if (b.low.size() != b.high.size())
    p.push_back("'low' has " + std::to_string(b.low.size()) + " values but 'high' has " +
                std::to_string(b.high.size()));
  for (size_t i = 0; i < std::min(b.low.size(), b.high.size()); ++i)
    if (!(std::isfinite(b.low[i]) && std::isfinite(b.high[i]) && b.low[i] < b.high[i])) {
      std::ostringstream s;
      s << "dimension " << i << ": need finite low < high, got [" << b.low[i] << ", " << b.high[i] << "]";
      p.push_back(s.str());
    }
  return p;
}

PpoConfig ppoConfigFromJson(const nlohmann::json& j, const std::string& where) {
  return readFields<PpoConfig>(j, where);
}

NetworkConfig networkConfigFromJson(const nlohmann::json& j, const std::string& where) {
  return readFields<NetworkConfig>(j, where);
}

ActionBox actionBoxFromJson(const nlohmann::json& j, const std::string& where) {
  if (!j.is_object()) throw Error(where + ": expected a JSON object {\"low\": [...], \"high\": [...]}");
  std::vector<std::string> bad;
  ActionBox b;
  auto readList = [&](const char* key, std::vector<double>& out) {
    auto it = j.find(key);
    if (it == j.end()) return bad.push_back(keyName(where, key) + " is required");
    if (!it->is_array()) return bad.push_back(keyName(where, key) + " must be an array of numbers");
    for (const auto& v : *it) {
      if (!v.is_number()) return bad.push_back(keyName(where, key) + " must be an array of numbers");
      out.push_back(v.get<double>());
    }
  };
  for (const auto& [key, value] : j.items())
    if (key != "low" && key != "high") bad.push_back(keyName(where, key) + " is not a known key (known: low, high)");
  readList("low", b.low);
  readList("high", b.high);
  if (bad.empty())
    for (const std::string& p : problems(b)) bad.push_back(where + ": " + p);
  if (!bad.empty()) throwAll(bad);
  return b;
}

nlohmann::json toJson(const PpoConfig& c) { return writeFields(c); }
nlohmann::json toJson(const NetworkConfig& c) { return writeFields(c); }
nlohmann::json toJson(const ActionBox& b) { return nlohmann::json{{"low", b.low}, {"high", b.high}}; }

}  // namespace xpmarl
