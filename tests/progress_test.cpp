// The progress line: durations, the log form (one line per update), the terminal form (one line redrawn at
// most once per interval, ended before anything else is printed) and the rate and ETA of a resumed job.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <sstream>
#include <string>
#include <thread>

#include "io/progress.h"

namespace {

using xpmarl::formatDuration;
using xpmarl::ProgressDef;
using xpmarl::ProgressLine;

std::size_t count(const std::string& s, char c) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), c)); }

TEST(Progress, DurationsAreSecondsMinutesOrHoursAndUnknownIsAQuestionMark) {
  EXPECT_EQ(formatDuration(0), "0.0 s");
  EXPECT_EQ(formatDuration(4.25), "4.2 s");
  EXPECT_EQ(formatDuration(59.94), "59.9 s");
  EXPECT_EQ(formatDuration(187), "3m07s");
  EXPECT_EQ(formatDuration(3599.4), "59m59s");
  EXPECT_EQ(formatDuration(3727), "1h02m07s");
  EXPECT_EQ(formatDuration(-1), "?");
  EXPECT_EQ(formatDuration(1.0 / 0.0), "?");
}

TEST(Progress, InALogEveryUpdateIsALineWithCountsRateAndEta) {
  std::ostringstream out;
  ProgressDef def;
  def.what = "iter";
  def.total = 10;
  def.rate_unit = "frames";
  def.rate_per_item = 4096;
  def.redraw = false;
  {
    ProgressLine line(&out, def);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    line.update(1, "reward 1.5");
    line.update(2);
    line.finish(10);
  }
  const std::string s = out.str();
  EXPECT_EQ(count(s, '\n'), 3u) << s;
  EXPECT_EQ(count(s, '\r'), 0u) << s;
  EXPECT_NE(s.find("iter 1/10  "), std::string::npos) << s;
  EXPECT_NE(s.find(" frames/s  elapsed "), std::string::npos) << s;
  EXPECT_NE(s.find("  reward 1.5\n"), std::string::npos) << s;
  EXPECT_NE(s.find("iter 10/10  "), std::string::npos) << s;
  EXPECT_NE(s.find("ETA 0.0 s\n"), std::string::npos) << "a finished job has no time left: " << s;
}

TEST(Progress, OnATerminalTheLineIsRedrawnAtMostOncePerIntervalAndEndedByTheDestructor) {
  std::ostringstream out;
  ProgressDef def;
  def.total = 100;
  def.interval_s = 3600;  // no redraw within this test
  {
    ProgressLine line(&out, def);
    for (int k = 1; k <= 50; ++k) line.update(k);
    EXPECT_EQ(out.str(), "") << "updated before the interval passed";
  }
  EXPECT_EQ(out.str(), "");
  {
    def.interval_s = 0;
    ProgressLine line(&out, def);
    line.update(5);
    line.update(6);
    EXPECT_EQ(count(out.str(), '\r'), 2u);
    EXPECT_EQ(count(out.str(), '\n'), 0u) << "a redrawn line stays open";
  }
  EXPECT_EQ(out.str().back(), '\n') << "the destructor ends an open line";
}

TEST(Progress, AResumedJobsRateAndEtaCountOnlyWhatThisLineDid) {
  std::ostringstream out;
  ProgressDef def;
  def.what = "iter";
  def.total = 250;
  def.first = 200;   // resumed at 200
  def.eta_to = 210;  // --stop-after 210
  def.redraw = false;
  ProgressLine line(&out, def);
  line.update(200);  // nothing done yet: no rate, unknown ETA
  EXPECT_NE(out.str().find("iter 200/250  0 iter/s"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("ETA ?"), std::string::npos) << out.str();
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  out.str("");
  line.update(205);  // 5 done in t seconds, 5 to go to 210: the ETA is t again
  const std::string s = out.str();
  EXPECT_GT(std::stod(s.substr(s.find("  ") + 2)), 0) << s;
  const std::size_t e = s.find("elapsed ") + 8, a = s.find("  ETA ");
  ASSERT_NE(a, std::string::npos) << s;
  EXPECT_EQ(s.substr(e, a - e), s.substr(a + 6, s.size() - a - 7)) << s;
}

TEST(Progress, WithoutAStreamNothingIsPrinted) {
  ProgressLine line(nullptr, ProgressDef{});
  line.update(1);
  line.finish(2);
  EXPECT_GE(line.elapsedSeconds(), 0);
}

}  // namespace
