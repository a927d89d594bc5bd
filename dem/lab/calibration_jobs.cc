#include "dem/lab/calibration_jobs.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <deque>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace sampleline::dem {
namespace {

static_assert(std::is_trivially_copyable_v<DropTestResult>);
static_assert(std::is_trivially_copyable_v<DrawDownResult>);
static_assert(std::is_trivially_copyable_v<SettledGrain>);

void WriteAll(int fd, const void* data, std::size_t n) {
  const auto* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) ::_exit(3);
    p += w;
    n -= static_cast<std::size_t>(w);
  }
}

bool ReadAll(int fd, void* data, std::size_t n) {
  auto* p = static_cast<char*>(data);
  while (n > 0) {
    const ssize_t r = ::read(fd, p, n);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    p += r;
    n -= static_cast<std::size_t>(r);
  }
  return true;
}

// The child's message: drop, incline, draw-down, box flow, the heap's scalars, then its
// grains. The first four go as bytes: plain structs of numbers.
static_assert(std::is_trivially_copyable_v<DropTestResult> &&
              std::is_trivially_copyable_v<InclineTestResult> &&
              std::is_trivially_copyable_v<DrawDownResult> &&
              std::is_trivially_copyable_v<BoxFlowResult>);
struct HeapScalars {
  int particles = 0;
  double simulated_s = 0.0;
  std::int64_t particle_steps = 0;
  double wall_s = 0.0;
  int overlapping_pours = 0;
  double deepest_pour_overlap_m = 0.0;
  double poured_mass_kg = 0.0;
  std::int64_t pour_wait_steps = 0;
  double pour_s = 0.0;
  double cpu_s = 0.0;
  std::uint64_t grains = 0;
};

void Send(int fd, const LabRun& run) {
  WriteAll(fd, &run.drop, sizeof run.drop);
  WriteAll(fd, &run.incline, sizeof run.incline);
  WriteAll(fd, &run.draw_down, sizeof run.draw_down);
  WriteAll(fd, &run.box_flow, sizeof run.box_flow);
  const HeapScalars h{run.heap.particles,
                      run.heap.simulated_s,
                      run.heap.particle_steps,
                      run.heap.wall_s,
                      run.heap.overlapping_pours,
                      run.heap.deepest_pour_overlap_m,
                      run.heap.poured_mass_kg,
                      run.heap.pour_wait_steps,
                      run.heap.pour_s,
                      run.cpu_s,
                      run.heap.grains.size()};
  WriteAll(fd, &h, sizeof h);
  WriteAll(fd, run.heap.grains.data(), run.heap.grains.size() * sizeof(SettledGrain));
}

LabRun Receive(int fd, const LabPlan& plan, const DesignOptions& o) {
  LabRun run;
  run.knobs = plan.knobs;
  run.coded = plan.coded;
  run.seed = plan.seed;
  run.role = plan.role;
  HeapScalars h;
  if (!ReadAll(fd, &run.drop, sizeof run.drop) || !ReadAll(fd, &run.incline, sizeof run.incline) ||
      !ReadAll(fd, &run.draw_down, sizeof run.draw_down) ||
      !ReadAll(fd, &run.box_flow, sizeof run.box_flow) || !ReadAll(fd, &h, sizeof h)) {
    throw std::runtime_error("calibration: a lab run's worker (seed " + std::to_string(plan.seed) +
                             ") ended without its results");
  }
  run.heap.grains.resize(h.grains);
  if (!ReadAll(fd, run.heap.grains.data(), h.grains * sizeof(SettledGrain))) {
    throw std::runtime_error("calibration: a lab run's worker sent a partial heap");
  }
  run.heap.particles = h.particles;
  run.heap.simulated_s = h.simulated_s;
  run.heap.particle_steps = h.particle_steps;
  run.heap.wall_s = h.wall_s;
  run.heap.overlapping_pours = h.overlapping_pours;
  run.heap.deepest_pour_overlap_m = h.deepest_pour_overlap_m;
  run.heap.poured_mass_kg = h.poured_mass_kg;
  run.heap.pour_wait_steps = h.pour_wait_steps;
  run.heap.pour_s = h.pour_s;
  run.cpu_s = h.cpu_s;
  if (o.heap_particles > 0) {
    MeasureHeap(run.heap, HeapSurfaceOptionsFor(o.material, o.heap_particles));
  }
  return run;
}

struct Child {
  pid_t pid = -1;
  int fd = -1;
  std::size_t index = 0;
};

}  // namespace

std::vector<LabRun> RunLabs(const DemConfig& base, const DesignOptions& o,
                            const std::vector<LabPlan>& plans, int jobs,
                            const std::function<void(const LabRun&)>& done) {
  std::vector<LabRun> out;
  if (jobs <= 1) {
    for (const auto& p : plans) {
      out.push_back(RunLabTests(base, o, p.knobs, p.coded, p.seed, p.role));
      if (done) done(out.back());
    }
    return out;
  }
  std::deque<Child> running;
  std::size_t next = 0;
  const auto start = [&] {
    int fds[2];
    if (::pipe(fds) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
    if (pid == 0) {
      ::close(fds[0]);
      // The child must never return into the parent's code: any failure ends it here.
      try {
        const LabPlan& p = plans[next];
        Send(fds[1], RunLabTests(base, o, p.knobs, p.coded, p.seed, p.role));
      } catch (...) {
        ::_exit(4);
      }
      ::close(fds[1]);
      ::_exit(0);
    }
    ::close(fds[1]);
    running.push_back({pid, fds[0], next});
    ++next;
  };
  while (next < plans.size() && static_cast<int>(running.size()) < jobs) start();
  // Collected in the plans' order: the oldest child first (its pipe blocks until it is done;
  // the others keep running meanwhile), then the next plan is started in its place.
  while (!running.empty()) {
    const Child c = running.front();
    running.pop_front();
    LabRun run = Receive(c.fd, plans[c.index], o);
    ::close(c.fd);
    int status = 0;
    ::waitpid(c.pid, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      throw std::runtime_error("calibration: a lab run's worker failed");
    }
    out.push_back(std::move(run));
    if (done) done(out.back());
    while (next < plans.size() && static_cast<int>(running.size()) < jobs) start();
  }
  return out;
}

}  // namespace sampleline::dem
