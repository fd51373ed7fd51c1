#include "rollout_auth.h"

#include <sys/stat.h>

#include <fstream>
#include <sstream>

#include <boost/asio/ip/address.hpp>
#include <openssl/crypto.h>
#include <openssl/evp.h>
#include <openssl/hmac.h>
#include <openssl/rand.h>

#include "core/error.h"
#include "rollout_protocol.h"

namespace xpmarl {

std::string readSecretFile(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw Error("--secret-file '" + path + "': no such file");
  if (st.st_mode & S_IROTH)
    throw Error("--secret-file '" + path + "': readable by others (chmod o-r, or create it with umask 077)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("--secret-file '" + path + "': cannot read it");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string s = ss.str();
  const auto first = s.find_first_not_of(" \t\r\n"), last = s.find_last_not_of(" \t\r\n");
  s = first == std::string::npos ? "" : s.substr(first, last - first + 1);
  if (s.size() < 16) throw Error("--secret-file '" + path + "': holds " + std::to_string(s.size()) +
                                 " bytes, a secret needs at least 16");
  return s;
}

std::string randomNonce() {
  std::string n(kNonceBytes, '\0');
  if (RAND_bytes(reinterpret_cast<unsigned char*>(n.data()), static_cast<int>(n.size())) != 1)
    throw Error("rollout handshake: no random bytes from OpenSSL");
  return n;
}

std::string hmacSha256(const std::string& key, const std::string& data) {
  unsigned char out[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  if (!HMAC(EVP_sha256(), key.data(), static_cast<int>(key.size()), reinterpret_cast<const unsigned char*>(data.data()),
            data.size(), out, &len))
    throw Error("rollout handshake: HMAC-SHA256 failed");
  return std::string(reinterpret_cast<const char*>(out), len);
}

std::string handshakeResponse(const std::string& secret, const std::string& nonce) {
  return hmacSha256(secret, "xpmarl-rollout/" + std::to_string(kProtocolVersion) + "/" + nonce);
}

bool handshakeResponseMatches(const std::string& secret, const std::string& nonce, const std::string& response) {
  const std::string expected = handshakeResponse(secret, nonce);
  return response.size() == expected.size() && CRYPTO_memcmp(response.data(), expected.data(), expected.size()) == 0;
}

bool isLoopbackAddress(const std::string& address) {
  boost::system::error_code ec;
  const auto a = boost::asio::ip::make_address(address, ec);
  if (ec) return false;
  if (a.is_v6() && a.to_v6().is_v4_mapped()) return a.to_v6().to_v4().is_loopback();
  return a.is_loopback();
}

}  // namespace xpmarl
