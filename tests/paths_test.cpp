// The path helpers of src/io/paths.h.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/paths.h"

namespace {

TEST(PathsTest, DirectoryOf) {
  EXPECT_EQ(xpmarl::directoryOf("sumo_net/cpm.net.xml"), "sumo_net");
  EXPECT_EQ(xpmarl::directoryOf("/a/b/c.json"), "/a/b");
  EXPECT_EQ(xpmarl::directoryOf("c.json"), ".");
  EXPECT_EQ(xpmarl::directoryOf("/c.json"), "/");
}

TEST(PathsTest, IsRegularFile) {
  EXPECT_TRUE(xpmarl::isRegularFile(XPMARL_SOURCE_DIR "/CMakeLists.txt"));
  EXPECT_FALSE(xpmarl::isRegularFile(XPMARL_SOURCE_DIR));  // a directory
  EXPECT_FALSE(xpmarl::isRegularFile(XPMARL_SOURCE_DIR "/no-such-file"));
}

}  // namespace
