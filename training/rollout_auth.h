#pragma once
// Who may connect to a learner (DESIGN "Strangers never reach the protocol"): a shared secret and a
// challenge-response. The learner sends each new connection a fresh 32-byte random nonce (Challenge); the peer
// answers HMAC-SHA256(secret, "xpmarl-rollout/<protocol version>/" + nonce) (Response), and nothing else is read
// from it, nor any task sent, before the answer checks out. A fresh nonce per connection makes a recorded answer
// worthless on the next one. Loopback without a secret needs no handshake.
//
// The secret file holds at least 16 bytes (surrounding whitespace is dropped) and must not be readable by
// others (mode o-r): create one with
//   (umask 077; head -c 32 /dev/urandom | base64 > run.secret)
#include <string>

namespace xpmarl {

inline constexpr std::size_t kNonceBytes = 32, kResponseBytes = 32;

// Throws Error naming the file: missing, unreadable, readable by others, or shorter than 16 bytes.
std::string readSecretFile(const std::string& path);
std::string randomNonce();  // kNonceBytes from OpenSSL's RAND_bytes; throws Error if it fails
std::string hmacSha256(const std::string& key, const std::string& data);  // 32 raw bytes
std::string handshakeResponse(const std::string& secret, const std::string& nonce);
// Constant-time comparison with the expected response.
bool handshakeResponseMatches(const std::string& secret, const std::string& nonce, const std::string& response);
// True for 127.0.0.0/8 and ::1 (also IPv4-mapped loopback); the address as Boost.Asio parses it.
bool isLoopbackAddress(const std::string& address);

}  // namespace xpmarl
