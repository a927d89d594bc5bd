// check-timing --log's reading (twin/timeline.h) is bounded by the timelines it keeps, not
// by the log (issue 33): a log of nothing but vezin cuts is refused past the increment cap.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "messaging/codec.h"
#include "messaging/log_file.h"
#include "twin/timeline.h"

namespace sampleline::twin {
namespace {

std::filesystem::path CutsLog(int cuts) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("log_timelines_test_" + std::to_string(::getpid()) + ".lcm");
  messaging::LogWriter log(path.string());
  std::vector<std::uint8_t> bytes;
  for (int i = 0; i < cuts; ++i) {
    messaging::lcmt::vezin_cut_t cut{};
    cut.seq = i;
    cut.index = i;
    cut.enter_s = i;
    cut.leave_s = i + 0.1;
    messaging::EncodeInto(cut, &bytes);
    log.Write("SAMPLELINE_VEZIN_CUT", bytes, i);
  }
  return path;
}

TEST(LogTimelines, IncrementsUpToTheCapAreReadBeyondItTheLogIsRefused) {
  const auto path = CutsLog(11);
  const LogTimelines read = TimelinesFromLog(path.string(), "SAMPLELINE_", 11);
  ASSERT_EQ(read.timelines.size(), 1u);  // every cut is in cycle 0
  EXPECT_EQ(read.timelines[0].increments.size(), 11u);
  try {
    TimelinesFromLog(path.string(), "SAMPLELINE_", 10);
    ADD_FAILURE() << "11 increments read with a cap of 10";
  } catch (const std::invalid_argument& e) {
    // The 11th cut is the 11th record, the first over the cap.
    EXPECT_NE(std::string(e.what()).find("record 11 at byte"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("more than 10 vezin increments"), std::string::npos)
        << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace sampleline::twin
