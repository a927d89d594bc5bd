#include "kernel/sim_time.h"

#include <gtest/gtest.h>

namespace sampleline::kernel {
namespace {

TEST(SimTime, DelaysAreExactIntegers) {
  // The plant's 2-minute delay is 120 s = 120'000'000 us, exactly.
  EXPECT_EQ(Minutes(2).micros(), 120'000'000);
  EXPECT_EQ(Seconds(120), Minutes(2));
  // Summing 1'000'000 steps of 1 us gives exactly 1 s (a double sum of 1e-6 would not).
  SimTime t;
  for (int i = 0; i < 1'000'000; ++i) t += Micros(1);
  EXPECT_EQ(t, Seconds(1));
}

TEST(SimTime, RoundsSecondsToNearestMicrosecond) {
  EXPECT_EQ(SimTime::FromSecondsRounded(1.0000004).micros(), 1'000'000);
  EXPECT_EQ(SimTime::FromSecondsRounded(1.0000006).micros(), 1'000'001);
  EXPECT_EQ(SimTime::FromSecondsRounded(-0.5e-6 - 1e-9).micros(), -1);
}

TEST(SimTime, RejectsNonFiniteAndOutOfRange) {
  EXPECT_THROW(SimTime::FromSecondsRounded(std::nan("")), std::invalid_argument);
  EXPECT_THROW(SimTime::FromSecondsRounded(1e300), std::invalid_argument);
}

TEST(SimTime, PrintsExactly) {
  EXPECT_EQ(ToString(Micros(120'000'001)), "120.000001 s");
  EXPECT_EQ(ToString(Micros(-1)), "-0.000001 s");
}

}  // namespace
}  // namespace sampleline::kernel
