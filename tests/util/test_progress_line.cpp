#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "servotree/util/progress_line.hpp"

using servotree::util::formatDuration;
using servotree::util::ProgressLine;
using servotree::util::rateAndTimeLeft;

TEST(ProgressLine, DurationsReadAsAPersonWouldSayThem) {
  EXPECT_EQ(formatDuration(0), "0 s");
  EXPECT_EQ(formatDuration(59.4), "59 s");
  EXPECT_EQ(formatDuration(185), "3 min 05 s");
  EXPECT_EQ(formatDuration(7500), "2 h 05 min");
  EXPECT_EQ(formatDuration(-1), "?");
  EXPECT_EQ(formatDuration(std::nan("")), "?");
}

TEST(ProgressLine, RateAndTimeLeftFollowFromWhatIsDone) {
  // 4 done in 120 s: 2 per minute; 6 left take 180 s.
  EXPECT_EQ(rateAndTimeLeft(4, 6, 120, "demos"), ", 2.0 demos/min, about 3 min 00 s left");
  EXPECT_EQ(rateAndTimeLeft(4, 0, 120, "demos"), ", 2.0 demos/min");
  EXPECT_EQ(rateAndTimeLeft(0, 6, 12, "episodes"), ", 12 s so far");
}

TEST(ProgressLine, InALogEveryUpdateIsALineOfItsOwn) {
  std::ostringstream out;
  ProgressLine line(out, false);
  line.show("1/3");
  line.erase();
  line.show("2/3");
  EXPECT_EQ(out.str(), "1/3\n2/3\n");
}

TEST(ProgressLine, OnATerminalTheLineIsRedrawnAndErasedInPlace) {
  std::ostringstream out;
  ProgressLine line(out, true);
  line.show("1/3");
  line.show("2/3");
  line.erase();
  line.erase();  // nothing shown: nothing to erase
  EXPECT_EQ(out.str(), "\r\033[K1/3\r\033[K2/3\r\033[K");
}

TEST(ProgressLine, AKeptLineEndsAndStaysAboveWhatFollows) {
  std::ostringstream terminal, log;
  ProgressLine on_terminal(terminal, true), in_log(log, false);
  for (ProgressLine* line : {&on_terminal, &in_log}) {
    line->show("3/3");
    line->keep();
    line->keep();  // once only
  }
  EXPECT_EQ(terminal.str(), "\r\033[K3/3\n");
  EXPECT_EQ(log.str(), "3/3\n");
}
