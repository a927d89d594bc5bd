#include "kernel/random.h"

#include <gtest/gtest.h>

#include <set>

namespace sampleline::kernel {
namespace {

TEST(RandomStreams, SameSeedAndNameGiveTheSameStream) {
  RandomStreams a(42), b(42);
  auto ea = a.Stream("feeder.1");
  auto eb = b.Stream("feeder.1");
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(ea(), eb());
}

TEST(RandomStreams, StreamsDoNotDependOnRequestOrder) {
  RandomStreams a(7);
  auto first = a.Stream("vezin");
  a.Stream("feeder.1");  // asking for another stream in between changes nothing
  auto again = a.Stream("vezin");
  EXPECT_EQ(first(), again());
}

TEST(RandomStreams, NamesAndSeedsSeparateStreams) {
  // 64-bit seeds from a bijective mixer: a collision among these would be a bug, not luck
  // (birthday odds for 2000 draws from 2^64 are ~1e-13).
  std::set<std::uint64_t> seeds;
  for (int s = 0; s < 20; ++s) {
    for (int c = 0; c < 100; ++c) {
      // Built with append: GCC 12 gives a false -Wrestrict on "c" + std::to_string(c).
      std::string name = "component.";
      name.append(std::to_string(c));
      seeds.insert(RandomStreams(static_cast<std::uint64_t>(s)).StreamSeed(name));
    }
  }
  EXPECT_EQ(seeds.size(), 2000u);
}

TEST(RandomStreams, ReplicateSeedsDiffer) {
  std::set<std::uint64_t> seeds;
  for (int i = 0; i < 100; ++i) seeds.insert(RandomStreams::ReplicateSeed(1, i));
  EXPECT_EQ(seeds.size(), 100u);
  EXPECT_EQ(RandomStreams::ReplicateSeed(1, 3), RandomStreams::ReplicateSeed(1, 3));
}

}  // namespace
}  // namespace sampleline::kernel
