#pragma once
// The rollout stream between the learner and its workers (TCP; DESIGN "One SUMO per process").
//
// Frame: "XPMT" | type (1 byte) | payload length (uint32, little endian) | payload, at most kMaxPayload bytes.
// Messages (all integers little endian):
//   Hello    worker -> learner  uint32 protocol version, uint32 worker pid
//   Config   learner -> worker  the resolved TrainConfig as JSON text
//   Weights  learner -> worker  uint64 version, the policy file bytes (PolicySet::save)
//   Task     learner -> worker  uint64 version, int32 iteration, int32 fragment index
//   Fragment worker -> learner  an encoded Fragment (fragment.h), tagged with the version it was collected with
//   Challenge learner -> peer   32 random bytes, the connection's first frame when the learner has a secret
//   Response  peer -> learner   HMAC-SHA256 of the challenge (rollout_auth.h), the peer's first frame then
// Every decoder checks sizes against the bytes present and the fragment's arrays against its shape and throws
// ProtocolError with the reason; the learner then closes that connection and logs the reason.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>

#include "fragment.h"

namespace xpmarl {

struct ProtocolError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline constexpr std::uint32_t kProtocolVersion = 5;  // 5: fragments carry teacher_z
inline constexpr std::uint32_t kMaxPayload = 16u << 20;  // 16 MiB: a 128-step fragment is ~100 kB, weights ~0.3 MB
inline constexpr std::size_t kFrameHeader = 9;

// Challenge (learner -> peer, the nonce) and Response (peer -> learner, the HMAC) open a connection when the
// learner has a secret (rollout_auth.h).
// "ADDR:PORT" -> (ADDR, PORT); throws Error naming `what` (the option) otherwise.
std::pair<std::string, std::string> splitHostPort(const std::string& s, const char* what);

// Done: the learner ends the run for this worker (an end of the stream without it is a lost connection).
enum class MessageType : std::uint8_t {
  Hello = 1, Config = 2, Weights = 3, Task = 4, Fragment = 5, Challenge = 6, Response = 7, Done = 8
};

struct FrameHeader {
  MessageType type;
  std::uint32_t length;
};

// Throws ProtocolError for a wrong magic, an unknown type or a payload over kMaxPayload.
FrameHeader decodeHeader(const std::uint8_t* header9);
std::string encodeFrame(MessageType type, const std::string& payload);

struct Hello {
  std::uint32_t version = kProtocolVersion, pid = 0;
};
struct Task {
  std::uint64_t version = 0;
  std::int32_t iteration = 0, index = 0;
};

std::string encodeHello(const Hello& h);
Hello decodeHello(const std::string& payload);
std::string encodeTask(const Task& t);
Task decodeTask(const std::string& payload);
std::string encodeWeights(std::uint64_t version, const std::string& policy_bytes);
std::pair<std::uint64_t, std::string> decodeWeights(const std::string& payload);
std::string encodeFragment(const Fragment& f);
Fragment decodeFragment(const std::string& payload);  // validated (shape, ranges, finite values)

}  // namespace xpmarl
