#include "rollout_protocol.h"

#include <cmath>
#include <cstring>

#include "core/error.h"

namespace xpmarl {
namespace {

constexpr char kMagic[4] = {'X', 'P', 'M', 'T'};

class Writer {
 public:
  template <typename T>
  void put(T v) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));  // the wire is little endian, as every host this runs on
    out.append(b, sizeof(T));
  }
  template <typename T>
  void array(const std::vector<T>& v) {
    put<std::uint32_t>(static_cast<std::uint32_t>(v.size()));
    out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  std::string out;
};

class Reader {
 public:
  explicit Reader(const std::string& s) : s_(s) {}
  template <typename T>
  T get(const char* what) {
    need(sizeof(T), what);
    T v;
    std::memcpy(&v, s_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  template <typename T>
  std::vector<T> array(const char* what) {
    const std::uint32_t n = get<std::uint32_t>(what);
    need(static_cast<std::size_t>(n) * sizeof(T), what);
    std::vector<T> v(n);
    std::memcpy(v.data(), s_.data() + pos_, n * sizeof(T));
    pos_ += n * sizeof(T);
    return v;
  }
  std::string rest() { return s_.substr(pos_); }
  void end(const char* what) {
    if (pos_ != s_.size()) throw ProtocolError(std::string(what) + ": " + std::to_string(s_.size() - pos_) + " trailing bytes");
  }

 private:
  void need(std::size_t n, const char* what) {
    if (n > s_.size() - pos_) throw ProtocolError(std::string("truncated message (") + what + ")");
  }
  const std::string& s_;
  std::size_t pos_ = 0;
};

void expectSize(const char* what, std::size_t got, std::size_t want) {
  if (got != want)
    throw ProtocolError(std::string("fragment: '") + what + "' has " + std::to_string(got) + " values, its shape needs " +
                        std::to_string(want));
}

void expectFinite(const char* what, const std::vector<float>& v) {
  for (float x : v)
    if (!std::isfinite(x)) throw ProtocolError(std::string("fragment: '") + what + "' holds a NaN or Inf");
}

}  // namespace

std::pair<std::string, std::string> splitHostPort(const std::string& s, const char* what) {
  const auto colon = s.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == s.size())
    throw Error(std::string(what) + ": expected ADDR:PORT, got '" + s + "'");
  return {s.substr(0, colon), s.substr(colon + 1)};
}

FrameHeader decodeHeader(const std::uint8_t* h) {
  if (std::memcmp(h, kMagic, 4) != 0) throw ProtocolError("bad magic (not an xpmarl rollout frame)");
  const std::uint8_t type = h[4];
  if (type < 1 || type > static_cast<std::uint8_t>(MessageType::Done)) throw ProtocolError("unknown message type " + std::to_string(type));
  std::uint32_t len;
  std::memcpy(&len, h + 5, 4);
  if (len > kMaxPayload)
    throw ProtocolError("frame too large (" + std::to_string(len) + " bytes, limit " + std::to_string(kMaxPayload) + ")");
  return {static_cast<MessageType>(type), len};
}

std::string encodeFrame(MessageType type, const std::string& payload) {
  if (payload.size() > kMaxPayload) throw ProtocolError("message too large to send");
  Writer w;
  w.out.append(kMagic, 4);
  w.put<std::uint8_t>(static_cast<std::uint8_t>(type));
  w.put<std::uint32_t>(static_cast<std::uint32_t>(payload.size()));
  return w.out + payload;
}

std::string encodeHello(const Hello& h) {
  Writer w;
  w.put(h.version);
  w.put(h.pid);
  return w.out;
}
Hello decodeHello(const std::string& p) {
  Reader r(p);
  Hello h;
  h.version = r.get<std::uint32_t>("hello");
  h.pid = r.get<std::uint32_t>("hello");
  r.end("hello");
  if (h.version != kProtocolVersion)
    throw ProtocolError("protocol version " + std::to_string(h.version) + ", expected " + std::to_string(kProtocolVersion));
  return h;
}

std::string encodeTask(const Task& t) {
  Writer w;
  w.put(t.version);
  w.put(t.iteration);
  w.put(t.index);
  return w.out;
}
Task decodeTask(const std::string& p) {
  Reader r(p);
  Task t;
  t.version = r.get<std::uint64_t>("task");
  t.iteration = r.get<std::int32_t>("task");
  t.index = r.get<std::int32_t>("task");
  r.end("task");
  if (t.iteration < 0 || t.index < 0) throw ProtocolError("task: negative iteration or index");
  return t;
}

std::string encodeWeights(std::uint64_t version, const std::string& bytes) {
  Writer w;
  w.put(version);
  return w.out + bytes;
}
std::pair<std::uint64_t, std::string> decodeWeights(const std::string& p) {
  Reader r(p);
  const std::uint64_t v = r.get<std::uint64_t>("weights");
  std::string rest = r.rest();
  if (rest.empty()) throw ProtocolError("weights: no policy bytes");
  return {v, rest};
}

std::string encodeFragment(const Fragment& f) {
  Writer w;
  w.put<std::uint64_t>(f.policy_version);
  for (std::int32_t v : {f.iteration, f.index, f.scenario, f.background, f.steps, f.agents, f.decision_width}) w.put(v);
  w.put<std::uint8_t>(f.has_priority ? 1 : 0);
  w.array(f.decision_obs);
  w.array(f.decision_z);
  w.array(f.priority_obs);
  w.array(f.priority_z);
  w.array(f.decision_logp);
  w.array(f.priority_logp);
  w.array(f.teacher_z);
  w.array(f.rewards);
  w.array(f.terminated);
  w.array(f.truncated);
  w.array(f.bootstrap_steps);
  w.array(f.bootstrap_decision_obs);
  w.array(f.bootstrap_priority_obs);
  w.put<std::uint32_t>(static_cast<std::uint32_t>(f.episodes.size()));
  for (const EpisodeStat& e : f.episodes) {
    w.put(e.mean_agent_return);
    w.put<std::uint8_t>((e.collided ? 1 : 0) | (e.played_on ? 2 : 0) | (e.agent_agent ? 4 : 0) |
                        (e.agent_lane ? 8 : 0) | (e.agent_vehicle ? 16 : 0));
    w.put<std::int32_t>(e.length);
  }
  return w.out;
}

Fragment decodeFragment(const std::string& p) {
  Reader r(p);
  Fragment f;
  f.policy_version = r.get<std::uint64_t>("fragment header");
  f.iteration = r.get<std::int32_t>("fragment header");
  f.index = r.get<std::int32_t>("fragment header");
  f.scenario = r.get<std::int32_t>("fragment header");
  f.background = r.get<std::int32_t>("fragment header");
  f.steps = r.get<std::int32_t>("fragment header");
  f.agents = r.get<std::int32_t>("fragment header");
  f.decision_width = r.get<std::int32_t>("fragment header");
  const std::uint8_t prio = r.get<std::uint8_t>("fragment header");
  if (f.iteration < 0 || f.index < 0 || f.scenario < 0 || f.background < 0 || f.background > 10000 || f.steps < 1 || f.steps > 100000 || f.agents < 1 || f.agents > 1000 ||
      (f.decision_width != 32 && f.decision_width != 36) || prio > 1)
    throw ProtocolError("fragment: implausible header");
  f.has_priority = prio == 1;
  f.decision_obs = r.array<float>("decision_obs");
  f.decision_z = r.array<float>("decision_z");
  f.priority_obs = r.array<float>("priority_obs");
  f.priority_z = r.array<float>("priority_z");
  f.decision_logp = r.array<float>("decision_logp");
  f.priority_logp = r.array<float>("priority_logp");
  f.teacher_z = r.array<float>("teacher_z");
  f.rewards = r.array<float>("rewards");
  f.terminated = r.array<std::uint8_t>("terminated");
  f.truncated = r.array<std::uint8_t>("truncated");
  f.bootstrap_steps = r.array<std::int32_t>("bootstrap_steps");
  f.bootstrap_decision_obs = r.array<float>("bootstrap_decision_obs");
  f.bootstrap_priority_obs = r.array<float>("bootstrap_priority_obs");
  const std::uint32_t episodes = r.get<std::uint32_t>("episodes");
  // At most one episode per step, plus the one played on past the end.
  if (episodes > static_cast<std::uint32_t>(f.steps) + 1) throw ProtocolError("fragment: more episodes than steps");
  for (std::uint32_t i = 0; i < episodes; ++i) {
    EpisodeStat e;
    e.mean_agent_return = r.get<double>("episode");
    const std::uint8_t flags = r.get<std::uint8_t>("episode");
    e.collided = (flags & 1) != 0;
    e.played_on = (flags & 2) != 0;
    e.agent_agent = (flags & 4) != 0;
    e.agent_lane = (flags & 8) != 0;
    e.agent_vehicle = (flags & 16) != 0;
    e.length = r.get<std::int32_t>("episode");
    if (!std::isfinite(e.mean_agent_return) || e.length < 1 || flags > 31 || e.collided != (e.agent_agent || e.agent_lane || e.agent_vehicle) || (!e.played_on && e.length > f.steps) ||
        e.length > 100000)
      throw ProtocolError("fragment: implausible episode record");
    f.episodes.push_back(e);
  }
  r.end("fragment");

  const std::size_t L = f.steps, n = f.agents, W = f.decision_width, B = f.bootstrap_steps.size();
  expectSize("decision_obs", f.decision_obs.size(), L * n * W);
  expectSize("decision_z", f.decision_z.size(), L * n * 2);
  expectSize("priority_obs", f.priority_obs.size(), f.has_priority ? L * n * 32 : 0);
  expectSize("priority_z", f.priority_z.size(), f.has_priority ? L * n : 0);
  expectSize("decision_logp", f.decision_logp.size(), L * n);
  expectSize("priority_logp", f.priority_logp.size(), f.has_priority ? L * n : 0);
  if (!f.teacher_z.empty()) expectSize("teacher_z", f.teacher_z.size(), L * n * 2);  // empty: no teacher
  expectSize("rewards", f.rewards.size(), L * n);
  expectSize("terminated", f.terminated.size(), L);
  expectSize("truncated", f.truncated.size(), L);
  expectSize("bootstrap_decision_obs", f.bootstrap_decision_obs.size(), B * n * W);
  expectSize("bootstrap_priority_obs", f.bootstrap_priority_obs.size(), f.has_priority ? B * n * 32 : 0);
  std::size_t truncated = 0;
  for (std::size_t t = 0; t < L; ++t) {
    if (f.terminated[t] > 1 || f.truncated[t] > 1 || (f.terminated[t] && f.truncated[t]))
      throw ProtocolError("fragment: invalid end flags at step " + std::to_string(t));
    truncated += f.truncated[t];
  }
  if (truncated != B) throw ProtocolError("fragment: bootstrap steps do not match the truncated flags");
  for (std::size_t b = 0; b < B; ++b)
    if (f.bootstrap_steps[b] < 0 || f.bootstrap_steps[b] >= f.steps || !f.truncated[f.bootstrap_steps[b]] ||
        (b > 0 && f.bootstrap_steps[b] <= f.bootstrap_steps[b - 1]))
      throw ProtocolError("fragment: invalid bootstrap step list");
  expectFinite("decision_obs", f.decision_obs);
  expectFinite("decision_z", f.decision_z);
  expectFinite("priority_obs", f.priority_obs);
  expectFinite("priority_z", f.priority_z);
  expectFinite("decision_logp", f.decision_logp);
  expectFinite("priority_logp", f.priority_logp);
  expectFinite("teacher_z", f.teacher_z);
  expectFinite("rewards", f.rewards);
  expectFinite("bootstrap_decision_obs", f.bootstrap_decision_obs);
  expectFinite("bootstrap_priority_obs", f.bootstrap_priority_obs);
  return f;
}

}  // namespace xpmarl
