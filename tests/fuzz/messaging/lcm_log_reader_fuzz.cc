// Fuzz target: an LCM log file through everything check-timing --log and replay do with it
// (LogReader, decoding, the recording's assessment, the cycle checks, the timeline
// recorder). Must never crash, hang or allocate past the caps; input errors are
// std::invalid_argument (exit 2 in the program).

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "messaging/replay.h"
#include "plant_models/checks/checks.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // LogReader reads files (it bounds lengths by the file's size): one per process, in RAM.
  static const std::string path = "/dev/shm/sampleline_log_fuzz_" + std::to_string(::getpid());
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  struct Remove {
    ~Remove() { std::remove(path.c_str()); }  // nothing left in /dev/shm after a run
  } remove_after;
  using namespace sampleline;  // NOLINT(google-build-using-namespace): a fuzz target
  const messaging::RecordedLog log = messaging::ReadRecordedLog(path);
  const messaging::RecordingAssessment recording = messaging::AssessRecording(log, path);
  (void)messaging::DescribeReading(log);
  if (recording.state == messaging::RecordingState::kNotARecording) return 0;
  plant::TimelineRecorder recorder;
  try {
    messaging::FeedToObserver(log.messages, &recorder);
  } catch (const std::invalid_argument&) {
    return 0;  // a cycle field out of range: refused with its location
  }
  for (const plant::CycleTimeline& t : recorder.timelines()) {
    if (t.cycle < 0 || t.cycle >= messaging::kMaxLogCycle) __builtin_trap();
  }
  return 0;
}
