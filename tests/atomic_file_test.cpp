// writeFileAtomically (io/atomic_file.h): whole files or nothing, and a failure names the path.
#include "io/atomic_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace xpmarl {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(AtomicFile, WritesAndReplacesWithoutLeavingATemporaryFile) {
  const fs::path dir = fs::temp_directory_path() / ("xpmarl_atomic_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path f = dir / "out.json";
  writeFileAtomically(f.string(), "first");
  EXPECT_EQ(read(f), "first");
  writeFileAtomically(f.string(), std::string("second\0binary", 13));
  EXPECT_EQ(read(f), std::string("second\0binary", 13));
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir)) entries += e.is_regular_file();
  EXPECT_EQ(entries, 1);
  fs::remove_all(dir);
}

TEST(AtomicFile, AFailureNamesThePathAndLeavesTheOldFile) {
  try {
    writeFileAtomically("/nonexistent-dir/out.json", "x");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/out.json"), std::string::npos) << e.what();
  }
  const fs::path dir = fs::temp_directory_path() / ("xpmarl_atomic_dir_" + std::to_string(::getpid()));
  fs::create_directories(dir / "target");  // a directory cannot be replaced by the file
  EXPECT_THROW(writeFileAtomically((dir / "target").string(), "x"), Error);
  EXPECT_TRUE(fs::is_directory(dir / "target"));
  EXPECT_FALSE(fs::exists(dir / "target.tmp"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace xpmarl
