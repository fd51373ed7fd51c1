// The rollout handshake's pieces (rollout_auth.h): HMAC-SHA256 against RFC 4231, the response bound to its
// nonce, the secret file's checks, loopback addresses.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "rollout_auth.h"

namespace xpmarl {
namespace {

namespace fs = std::filesystem;

std::string hex(const std::string& bytes) {
  static const char* digits = "0123456789abcdef";
  std::string out;
  for (unsigned char c : bytes) {
    out += digits[c >> 4];
    out += digits[c & 15];
  }
  return out;
}

TEST(RolloutAuth, HmacSha256MatchesRfc4231) {
  EXPECT_EQ(hex(hmacSha256("Jefe", "what do ya want for nothing?")),
            "5bdcc146bf60754e6a042426089575c75a003f089d2739839dec58b964ec3843");  // RFC 4231 test case 2
  EXPECT_EQ(hex(hmacSha256(std::string(20, '\x0b'), "Hi There")),
            "b0344c61d8db38535ca8afceaf0bf12b881dc200c9833da726e9376c2e32cff7");  // test case 1
}

TEST(RolloutAuth, AResponseAnswersOnlyItsOwnNonceAndSecret) {
  const std::string a = randomNonce(), b = randomNonce();
  ASSERT_EQ(a.size(), kNonceBytes);
  EXPECT_NE(a, b);
  const std::string r = handshakeResponse("a secret of 16+ bytes", a);
  EXPECT_EQ(r.size(), kResponseBytes);
  EXPECT_TRUE(handshakeResponseMatches("a secret of 16+ bytes", a, r));
  EXPECT_FALSE(handshakeResponseMatches("a secret of 16+ bytes", b, r));  // a replay on another challenge
  EXPECT_FALSE(handshakeResponseMatches("another secret, 16+ bytes", a, r));
  EXPECT_FALSE(handshakeResponseMatches("a secret of 16+ bytes", a, r.substr(0, 31)));
}

TEST(RolloutAuth, TheSecretFileMustExistBeLongEnoughAndPrivate) {
  const fs::path dir = fs::temp_directory_path() / ("xpmarl_secret_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path ok = dir / "ok", open = dir / "open", shortish = dir / "short";
  std::ofstream(ok) << "  0123456789abcdef0123\n";
  std::ofstream(open) << "0123456789abcdef0123\n";
  std::ofstream(shortish) << "0123456789\n";
  ::chmod(ok.c_str(), 0600);
  ::chmod(open.c_str(), 0644);
  ::chmod(shortish.c_str(), 0600);
  EXPECT_EQ(readSecretFile(ok.string()), "0123456789abcdef0123");
  auto why = [](const fs::path& p) {
    try {
      readSecretFile(p.string());
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(why(open).find("readable by others"), std::string::npos) << why(open);
  EXPECT_NE(why(shortish).find("at least 16"), std::string::npos) << why(shortish);
  EXPECT_NE(why(dir / "missing").find("no such file"), std::string::npos);
  fs::remove_all(dir);
}

TEST(RolloutAuth, LoopbackAddresses) {
  EXPECT_TRUE(isLoopbackAddress("127.0.0.1"));
  EXPECT_TRUE(isLoopbackAddress("127.3.2.1"));
  EXPECT_TRUE(isLoopbackAddress("::1"));
  EXPECT_TRUE(isLoopbackAddress("::ffff:127.0.0.1"));
  EXPECT_FALSE(isLoopbackAddress("0.0.0.0"));
  EXPECT_FALSE(isLoopbackAddress("10.1.2.3"));
  EXPECT_FALSE(isLoopbackAddress("::"));
  EXPECT_FALSE(isLoopbackAddress("not an address"));
}

}  // namespace
}  // namespace xpmarl
