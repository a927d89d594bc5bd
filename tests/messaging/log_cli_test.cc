// `sampleline check-timing --log` and `sampleline replay` on what is not a whole
// recording (issue #15 item 1, issue #17 items 2 and 4): exit 2 saying what was found,
// exit 1 "recording incomplete", a located error for a corrupt cycle; never a signal or
// exit 3.

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "messaging/codec.h"
#include "messaging/log_file.h"
#include "tests/address_sanitizer.h"

namespace sampleline::messaging {
namespace {

namespace fs = std::filesystem;
using Bytes = std::vector<std::uint8_t>;

struct Outcome {
  int exit_code = -1;  // -1: ended by a signal
  std::string output;  // stdout and stderr
};

/// The program under test: this build's, or another build's (SAMPLELINE_PROGRAM_UNDER_TEST,
/// to show that a test fails on the code before a fix).
const char* Program() {
  const char* other = std::getenv("SAMPLELINE_PROGRAM_UNDER_TEST");
  return other != nullptr ? other : SAMPLELINE_PROGRAM;
}

Outcome Sampleline(const std::string& args) {
  const std::string command =
      "LCM_DEFAULT_URL=memq:// " + std::string(Program()) + " " + args + " 2>&1";
  Outcome out;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  char buffer[4096];
  while (std::fgets(buffer, sizeof(buffer), pipe) != nullptr) out.output += buffer;
  const int status = ::pclose(pipe);
  out.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

/// Runs the program with `args` (stdout and stderr to /dev/null); its exit code and its
/// peak resident set (the kernel's counter, getrusage's ru_maxrss: KiB).
std::pair<int, long> SamplelinePeakRss(const std::vector<std::string>& args) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::vector<char*> argv = {const_cast<char*>(Program())};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    std::FILE* null = std::fopen("/dev/null", "w");
    ::dup2(::fileno(null), 1);
    ::dup2(::fileno(null), 2);
    ::setenv("LCM_DEFAULT_URL", "memq://", 1);
    ::execv(Program(), argv.data());
    ::_exit(127);
  }
  int status = 0;
  rusage usage{};
  ::wait4(pid, &status, 0, &usage);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, usage.ru_maxrss};
}

Bytes ReadBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), {});
}

void WriteBytes(const fs::path& path, const Bytes& bytes) {
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
}

class LogCliTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("log_cli_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // A real recording: the original plant, 2 cycles, geometric pass model (0.4 s), its
    // 0.6 m/s rule relaxed to 0.65 (the vezin meets the stream's outer edge at 0.635 m/s,
    // issue 30), so that the run and the checks of its recording pass.
    const Outcome run =
        Sampleline("run " SAMPLELINE_CLI_SOURCE_DIR
                   "/scenarios/cds_original.yaml --cycles 2 --replicates 1 "
                   "--pass-model geometric --set rules.max_cutter_speed_cm_per_s=65 "
                   "--out " +
                   dir_.string());
    ASSERT_EQ(run.exit_code, 0) << run.output;
    for (const auto& entry : fs::recursive_directory_iterator(dir_)) {
      if (entry.path().extension() == ".lcmlog") log_ = entry.path();
    }
    ASSERT_FALSE(log_.empty());
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  /// The first record on `channel` and the byte offset of its data.
  static std::size_t DataOf(const Bytes& log, const std::string& channel) {
    for (const LogRecord& r : ReadAllRecords(log_.string())) {
      if (r.channel == channel) return r.offset + kEventlogHeaderBytes + r.channel.size();
    }
    ADD_FAILURE() << "no " << channel << " in the log";
    return log.size();
  }

  static fs::path dir_;
  static fs::path log_;
};
fs::path LogCliTest::dir_;
fs::path LogCliTest::log_;

TEST_F(LogCliTest, AWholeRecordingPasses) {
  const Outcome check = Sampleline("check-timing --log " + log_.string());
  EXPECT_EQ(check.exit_code, 0) << check.output;
  EXPECT_NE(check.output.find("Timing of 2 recorded cycle(s)"), std::string::npos) << check.output;
  EXPECT_NE(check.output.find(", 0 could not be read"), std::string::npos) << check.output;
  const Outcome replay = Sampleline("replay --speed 0 " + log_.string());
  EXPECT_EQ(replay.exit_code, 0) << replay.output;
}

TEST_F(LogCliTest, EmptyTextAndForeignFilesAreRefusedSayingWhatTheyAre) {
  WriteBytes(dir_ / "empty.lcm", {});
  const std::string text = "cycle,increments\n1,8\n";
  WriteBytes(dir_ / "text.lcm", Bytes(text.begin(), text.end()));
  // One record on another system's channel (an LCM log, but not ours).
  Bytes foreign = {0xED, 0xA1, 0xDA, 0x01};
  foreign.resize(4 + 8 + 8, 0);
  for (std::uint8_t b : {0, 0, 0, 4, 0, 0, 0, 1}) foreign.push_back(b);
  for (char c : std::string("POSE")) foreign.push_back(static_cast<std::uint8_t>(c));
  foreign.push_back(42);
  WriteBytes(dir_ / "foreign.lcm", foreign);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"empty.lcm", "is empty (0 bytes)"},
      {"text.lcm", "is not an LCM log: it starts with \"cycle,increments"},
      {"foreign.lcm", "no channel under the prefix SAMPLELINE_ (channels: POSE)"}};
  for (const auto& [name, says] : cases) {
    for (const char* command : {"check-timing --log ", "replay --speed 0 "}) {
      const Outcome o = Sampleline(command + (dir_ / name).string());
      EXPECT_EQ(o.exit_code, 2) << command << name << ": " << o.output;
      EXPECT_NE(o.output.find(says), std::string::npos) << command << name << ": " << o.output;
    }
  }
}

TEST_F(LogCliTest, ATruncatedRecordingIsIncomplete) {
  Bytes bytes = ReadBytes(log_);
  // Cut 5 bytes into the record after cycle 2's primary cut: its summary never comes.
  std::size_t cut = 0;
  int primary_cuts = 0;
  for (const LogRecord& r : ReadAllRecords(log_.string())) {
    if (primary_cuts == 2) {
      cut = r.offset + 5;
      break;
    }
    if (r.channel == "SAMPLELINE_PRIMARY_CUT") ++primary_cuts;
  }
  ASSERT_GT(cut, 0u);
  bytes.resize(cut);
  WriteBytes(dir_ / "cut.lcm", bytes);
  for (const char* command : {"check-timing --log ", "replay --speed 0 "}) {
    const Outcome o = Sampleline(command + (dir_ / "cut.lcm").string());
    EXPECT_EQ(o.exit_code, 1) << command << o.output;
    EXPECT_NE(o.output.find("recording incomplete: the log is cut short (record "),
              std::string::npos)
        << command << o.output;
  }
  // The cycle cut short is not judged on missing data ("0 vezin increments").
  const Outcome o = Sampleline("check-timing --log " + (dir_ / "cut.lcm").string());
  EXPECT_NE(o.output.find("not checked: the recording ends before its summary"), std::string::npos)
      << o.output;
  EXPECT_EQ(o.output.find("0 vezin increments"), std::string::npos) << o.output;
}

TEST_F(LogCliTest, Issue17Reproducer2TheCraftedRecordIsIncompleteNotACrash) {
  // struct.pack('>Iqqii', 0xEDA1DA01, 0, 0, 16, 0x7fffffff) + b'SAMPLELINE_CYCLEx'
  Bytes r = {0xED, 0xA1, 0xDA, 0x01};
  r.resize(20, 0);
  for (std::uint8_t b : {0, 0, 0, 16, 0x7f, 0xff, 0xff, 0xff}) r.push_back(b);
  for (char c : std::string("SAMPLELINE_CYCLEx")) r.push_back(static_cast<std::uint8_t>(c));
  ASSERT_EQ(r.size(), 45u);
  WriteBytes(dir_ / "repro2.lcm", r);
  for (const char* command : {"check-timing --log ", "replay --speed 0 "}) {
    const Outcome o = Sampleline(command + (dir_ / "repro2.lcm").string());
    EXPECT_EQ(o.exit_code, 1) << command << o.output;
    EXPECT_NE(o.output.find("recording incomplete"), std::string::npos) << o.output;
  }
}

TEST_F(LogCliTest, Issue17Reproducer4CorruptCycleFieldsAreLocatedInputErrors) {
  const Bytes clean = ReadBytes(log_);
  // primary_cut_t: fingerprint, utime, seq (24 bytes), then int32 cycle.
  const std::size_t at = DataOf(clean, "SAMPLELINE_PRIMARY_CUT") + 24;
  for (const std::uint32_t cycle : {50000000U, 0xFFFFFFFDU /* -3 */}) {
    Bytes b = clean;
    for (int i = 0; i < 4; ++i)
      b[at + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(cycle >> (24 - 8 * i));
    WriteBytes(dir_ / "cycle.lcm", b);
    const Outcome o = Sampleline("check-timing --log " + (dir_ / "cycle.lcm").string());
    // Was: bad_alloc, exit 3 (50 000 000) and exit 2 without a location (-3).
    EXPECT_EQ(o.exit_code, 2) << o.output;
    const std::string value = cycle == 50000000U ? "cycle 50000000" : "cycle -3";
    EXPECT_NE(o.output.find(value + " out of range"), std::string::npos) << o.output;
    EXPECT_NE(o.output.find("channel SAMPLELINE_PRIMARY_CUT"), std::string::npos) << o.output;
    EXPECT_NE(
        o.output.find("at byte " + std::to_string(at - 24 - kEventlogHeaderBytes -
                                                  std::string("SAMPLELINE_PRIMARY_CUT").size())),
        std::string::npos)
        << o.output;
  }
}

TEST_F(LogCliTest, UndecodableMessagesAreCountedAndMakeTheRecordingIncomplete) {
  Bytes b = ReadBytes(log_);
  // A string length of INT32_MIN in the first vezin phase (issue #17 item 3): after
  // fingerprint, utime, seq, cycle (int32) and phase (int8).
  const std::size_t at = DataOf(b, "SAMPLELINE_VEZIN_PHASE") + 24 + 4 + 1;
  b[at] = 0x80;
  b[at + 1] = b[at + 2] = b[at + 3] = 0;
  WriteBytes(dir_ / "bad_message.lcm", b);
  const Outcome o = Sampleline("check-timing --log " + (dir_ / "bad_message.lcm").string());
  EXPECT_EQ(o.exit_code, 1) << o.output;
  EXPECT_NE(o.output.find("1 could not be read (malformed 1"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("vezin_phase_t.phase_name: string length -2147483648"), std::string::npos)
      << o.output;
}

}  // namespace
}  // namespace sampleline::messaging

namespace sampleline::messaging {
namespace {

// A log of station states (what a state-sampled run's log is, 99.8 %) that reached its
// size cap: written until LogWriter refuses the event that would pass `cap_bytes`.
fs::path StateLogAtCap(const fs::path& path, std::uint64_t cap_bytes) {
  LogWriter log(path.string());
  log.set_max_bytes(cap_bytes);
  std::vector<std::uint8_t> bytes;
  lcmt::station_state_t m{};
  m.station = "vezin";
  m.mode_name = "running";
  try {
    for (std::int64_t seq = 0;; ++seq) {
      m.seq = seq;
      m.utime = 100'000 * seq;
      EncodeInto(m, &bytes);
      log.Write("SAMPLELINE_STATE_VEZIN", bytes, m.utime);
    }
  } catch (const LogFullError&) {
  }
  return path;
}

TEST_F(LogCliTest, CheckTimingMemoryDoesNotGrowWithTheLog) {
  // Issue 33 finding 5: check-timing held every message (RSS about 3.5 x the log: a log at
  // the 1 GB cap needed ~3.5 GB). Two logs at their caps, 8 and 32 MB (--max-log-mb's
  // write-side cap, scaled down: the reader's bound is what is measured).
  const fs::path small = StateLogAtCap(dir_ / "cap_8mb.lcm", 8u << 20);
  const fs::path large = StateLogAtCap(dir_ / "cap_32mb.lcm", 32u << 20);
  const auto [small_exit, small_kib] = SamplelinePeakRss({"check-timing", "--log", small.string()});
  const auto [large_exit, large_kib] = SamplelinePeakRss({"check-timing", "--log", large.string()});
  EXPECT_EQ(small_exit, 0);
  EXPECT_EQ(large_exit, 0);
  const long growth_kib = large_kib - small_kib;
  std::cout << "[ figures  ] check-timing peak RSS " << small_kib << " KiB (8 MB log), "
            << large_kib << " KiB (32 MB log)\n";
  if (build_info::kAddressSanitizer) {
    GTEST_SKIP() << "RSS bound not checked under ASan (its quarantine holds freed memory)";
  }
  // Holding the messages grew it by ~3.5 x the 24 MB more of log (~84 MB); streamed, the
  // allocator's margin only: at most 1/8 of the extra log (3 MB).
  EXPECT_LT(growth_kib, 3 * 1024) << "peak RSS grows with the log";
}

TEST_F(LogCliTest, ReplayCutsALongSilenceAndSaysSo) {
  // Issue 33 finding 5: a second record 1e12 us after the first made replay sleep 11.6
  // days without a word. A twin recording (status, then its ended status) with that gap.
  const fs::path path = dir_ / "silence.lcm";
  {
    LogWriter log(path.string());
    std::vector<std::uint8_t> bytes;
    lcmt::twin_status_t status{};
    status.state_name = "running";
    EncodeInto(status, &bytes);
    log.Write("SAMPLELINE_STATUS", bytes, 0);
    status.seq = 1;
    status.utime = 1'000'000'000'000;
    status.state = lcmt::twin_status_t::STATE_ENDED;
    status.state_name = "ended";
    EncodeInto(status, &bytes);
    log.Write("SAMPLELINE_STATUS", bytes, status.utime);
  }
  const Outcome o = Sampleline("replay --max-gap 0.01 " + path.string());
  EXPECT_EQ(o.exit_code, 0) << o.output;
  EXPECT_NE(o.output.find("replayed 2 message(s)"), std::string::npos) << o.output;
  // 1e12 us at speed 1 is 1e6 s: said as it is cut, and counted at the end.
  EXPECT_NE(o.output.find("waits 1e+06 s between two records; waiting 0.01 s (--max-gap)"),
            std::string::npos)
      << o.output;
  EXPECT_NE(o.output.find("1 wait(s) longer than --max-gap 0.01 s cut to it"), std::string::npos)
      << o.output;
  const Outcome bad = Sampleline("replay --max-gap 0 " + path.string());
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
}

}  // namespace
}  // namespace sampleline::messaging
