// The reference engine's virtual lab, run by hand (issue 31 item 3; docs/dem.md, "The
// reference engine on the study's parameters"): one LIGGGHTS heap with the study's
// parameters as published (dem/lab/liggghts_heap.h), its angle by the Bullet lab's estimator,
// one row appended to a journal when it ends, so that a later session can resume:
//
//   liggghts_lab_run heap COUNT SEED JOURNAL.csv COMMIT [COMMAND-AS-RUN [WORK_DIR]]
//
// (WORK_DIR: keep the script, the log and the end state there.)
// Columns: when (UTC), commit, command, test, count, seed, particles, angle (deg), its
// standard error (deg), height and foot radius (mm), pour time (s), inlet waits, LIGGGHTS
// CPU (s), wall (s), load average at the end, result.

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <fstream>
#include <numbers>
#include <string>

#include "dem/lab/liggghts_heap.h"

int main(int argc, char** argv) {
  using namespace sampleline::dem;
  if (argc < 6 || std::string(argv[1]) != "heap") {
    std::fprintf(stderr, "usage: %s heap COUNT SEED JOURNAL.csv COMMIT [COMMAND [WORK_DIR]]\n",
                 argv[0]);
    return 2;
  }
  const int count = std::atoi(argv[2]);
  const auto seed = static_cast<std::uint64_t>(std::strtoull(argv[3], nullptr, 10));
  const std::string journal = argv[4], commit = argv[5];
  const std::string command = argc > 6 ? argv[6] : "";
  LiggghtsHeapOptions options;
  if (argc > 7) options.work_dir = argv[7];
  std::string row_tail = ",,,,,,,,,";  // the nine figures, empty when the run failed
  std::string result = "ok";
  int code = 0;
  const std::time_t start = std::time(nullptr);
  try {
    const DemConfig config;  // the study's parameters (DemMaterial); LIGGGHTS has no knobs
    const sampleline::plant::MaterialConfig material;
    const LiggghtsHeapResult r = RunLiggghtsHeapTest(config, material, count, seed, options);
    const double deg = 180.0 / std::numbers::pi;
    char buf[512];
    std::snprintf(buf, sizeof buf, "%d,%.2f,%.2f,%.1f,%.1f,%.3f,%d,%.1f,%.1f", r.heap.particles,
                  r.heap.angle_rad * deg, r.heap.surface.standard_error_rad * deg,
                  r.heap.height_m * 1e3, r.heap.radius_m * 1e3, r.heap.pour_s, r.waits, r.cpu_s,
                  r.heap.wall_s);
    row_tail = std::string(buf) + ",";
    std::printf(
        "heap: %d particles, angle %.2f deg (se %.2f), height %.1f mm, foot %.1f mm, "
        "CPU %.1f s, wall %.1f s\n",
        r.heap.particles, r.heap.angle_rad * deg, r.heap.surface.standard_error_rad * deg,
        r.heap.height_m * 1e3, r.heap.radius_m * 1e3, r.cpu_s, r.heap.wall_s);
  } catch (const std::exception& e) {
    std::string what = e.what();
    for (char& ch : what) {
      if (ch == ',' || ch == '\n') ch = ';';
    }
    result = "failed: " + what;
    std::fprintf(stderr, "%s\n", e.what());
    code = 1;
  }
  double load = 0.0;
  if (FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf", &load) != 1) load = 0.0;
    std::fclose(f);
  }
  char when[32];
  std::strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&start));
  char load_s[32];
  std::snprintf(load_s, sizeof load_s, "%.1f", load);
  const bool fresh = !std::ifstream(journal).good();
  std::ofstream out(journal, std::ios::app);
  if (fresh) {
    out << "when,commit,command,test,count,seed,particles,angle_deg,angle_se_deg,height_mm,"
           "foot_radius_mm,pour_s,inlet_waits,cpu_s,wall_s,load_avg,result\n";
  }
  out << when << "," << commit << ",\"" << command << "\",heap," << count << "," << seed << ","
      << row_tail << load_s << "," << result << "\n";
  return code;
}
