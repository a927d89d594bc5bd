#include "dem/liggghts/dump_reader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace sampleline::dem::liggghts {
namespace {

std::filesystem::path Write(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / ("sampleline_dump_test_" + name);
  std::ofstream(p) << text;
  return p;
}

std::string Frame(int step, const std::string& count, const std::string& rows) {
  return "ITEM: TIMESTEP\n" + std::to_string(step) + "\nITEM: NUMBER OF ATOMS\n" + count +
         "\nITEM: BOX BOUNDS ff ff ff\n-1 1\n-1 1\n-1 1\nITEM: ATOMS f_pid type x y z vx vy vz\n" +
         rows;
}

const DumpLimits kLimits{3, 3, 2};

std::vector<DumpFrame> ReadAll(const std::filesystem::path& p) {
  std::vector<DumpFrame> frames;
  ReadDump(p, kLimits, [&](const DumpFrame& f) { frames.push_back(f); });
  return frames;
}

TEST(DumpReaderTest, ReadsFrames) {
  const auto p = Write("ok", Frame(0, "1", "1 2 0.1 0.2 0.3 -1 0 2.5e-1\n") +
                                 Frame(100, "2", "2 1 0 0 0 0 0 0\n3 1 1 1 1 1 1 1\n"));
  const auto frames = ReadAll(p);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].atoms[0].pid, 1);
  EXPECT_EQ(frames[0].atoms[0].type, 2);
  EXPECT_DOUBLE_EQ(frames[0].atoms[0].v[2], 0.25);
  EXPECT_EQ(frames[1].timestep, 100);
  EXPECT_EQ(frames[1].atoms.size(), 2u);
}

// Damaged or hostile files: an error naming the file and line, no crash, no allocation
// beyond the limits.
TEST(DumpReaderTest, RefusesMalformedFiles) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"count", Frame(0, "4", "")},                      // more than max_atoms
      {"huge", Frame(0, "99999999999999999999", "")},    // absurd count
      {"pid", Frame(0, "1", "4 1 0 0 0 0 0 0\n")},       // pid past max_pid
      {"pid0", Frame(0, "1", "0 1 0 0 0 0 0 0\n")},      // unset pid
      {"frac", Frame(0, "1", "1.5 1 0 0 0 0 0 0\n")},    // not a whole id
      {"type", Frame(0, "1", "1 3 0 0 0 0 0 0\n")},      // type past max_type
      {"nan", Frame(0, "1", "1 1 nan 0 0 0 0 0\n")},     // not finite
      {"short", Frame(0, "1", "1 1 0 0 0 0 0\n")},       // 7 columns
      {"long", Frame(0, "1", "1 1 0 0 0 0 0 0 9\n")},    // 9 columns
      {"cut", Frame(0, "2", "1 1 0 0 0 0 0 0\n")},       // truncated
      {"back", Frame(10, "0", "") + Frame(5, "0", "")},  // time goes back
      {"junk", "hello\n"},                               // not a dump
      {"cols",
       "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n0\nITEM: BOX BOUNDS\na\nb\nc\n"
       "ITEM: ATOMS id type x y z\n"},                         // other columns
      {"line", Frame(0, "1", std::string(5000, '1') + "\n")},  // absurd line
  };
  for (const auto& [name, text] : bad) {
    try {
      ReadAll(Write(name, text));
      ADD_FAILURE() << name << ": accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("line"), std::string::npos) << name << ": " << e.what();
    }
  }
}

}  // namespace
}  // namespace sampleline::dem::liggghts
