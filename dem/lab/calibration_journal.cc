#include "dem/lab/calibration_journal.h"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace sampleline::dem {
namespace {

std::string Num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// Writes each visited field as text (17 digits for doubles: they read back exactly).
struct Writer {
  std::vector<std::string> cells;
  void operator()(const char*, const std::string& v) { cells.push_back(v); }
  void operator()(const char*, double v) { cells.push_back(Num(v)); }
  void operator()(const char*, int v) { cells.push_back(std::to_string(v)); }
  void operator()(const char*, std::int64_t v) { cells.push_back(std::to_string(v)); }
  void operator()(const char*, std::uint64_t v) { cells.push_back(std::to_string(v)); }
  void operator()(const char*, bool v) { cells.push_back(v ? "1" : "0"); }
  template <class T>
  void operator()(const char*, const std::vector<T>& v) {
    std::string s;
    for (const auto& x : v) {
      if (!s.empty()) s += ' ';
      s += Num(static_cast<double>(x));
    }
    cells.push_back(s);
  }
  void operator()(const char*, const std::vector<std::vector<double>>& v) {
    std::string s;
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (i > 0) s += ";";
      for (std::size_t j = 0; j < v[i].size(); ++j) {
        if (j > 0) s += ' ';
        s += Num(v[i][j]);
      }
    }
    cells.push_back(s);
  }
};

struct Names {
  std::vector<std::string> names;
  template <class T>
  void operator()(const char* name, const T&) {
    names.emplace_back(name);
  }
};

bool ParseDouble(const std::string& s, double& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return *end == '\0';
}

std::vector<std::string> Split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(s);
  while (std::getline(in, cell, sep)) out.push_back(cell);
  if (!s.empty() && s.back() == sep) out.emplace_back();
  return out;
}

// Reads the visited fields back from cells in the same order; ok turns false on any bad cell.
struct Reader {
  const std::vector<std::string>& cells;
  std::size_t next = 0;
  bool ok = true;
  const std::string* Take() {
    if (next >= cells.size()) {
      ok = false;
      return nullptr;
    }
    return &cells[next++];
  }
  void operator()(const char*, std::string& v) {
    if (const auto* c = Take()) v = *c;
  }
  void operator()(const char*, double& v) {
    if (const auto* c = Take()) ok = ParseDouble(*c, v) && ok;
  }
  template <class I>
  void Integer(I& v) {
    if (const auto* c = Take()) {
      char* end = nullptr;
      const long long parsed = std::strtoll(c->c_str(), &end, 10);
      ok = ok && !c->empty() && *end == '\0';
      v = static_cast<I>(parsed);
    }
  }
  void operator()(const char*, int& v) { Integer(v); }
  void operator()(const char*, std::int64_t& v) { Integer(v); }
  void operator()(const char*, std::uint64_t& v) {
    if (const auto* c = Take()) {
      char* end = nullptr;
      v = std::strtoull(c->c_str(), &end, 10);
      ok = ok && !c->empty() && *end == '\0';
    }
  }
  void operator()(const char*, bool& v) {
    if (const auto* c = Take()) {
      ok = ok && (*c == "0" || *c == "1");
      v = *c == "1";
    }
  }
  template <class T>
  void operator()(const char*, std::vector<T>& v) {
    v.clear();
    if (const auto* c = Take()) {
      if (c->empty()) return;
      for (const auto& x : Split(*c, ' ')) {
        double d = 0.0;
        ok = ParseDouble(x, d) && ok;
        v.push_back(static_cast<T>(d));
      }
    }
  }
  void operator()(const char* name, std::vector<std::vector<double>>& v) {
    v.clear();
    if (const auto* c = Take()) {
      if (c->empty()) return;
      for (const auto& ring : Split(*c, ';')) {
        std::vector<std::string> one{ring};
        Reader r{one};
        v.emplace_back();
        r(name, v.back());
        ok = ok && r.ok;
      }
    }
  }
};

// The key's columns: what determines a run.
template <class V, class K>
void VisitKey(V& v, std::string& law, std::uint64_t& seed, std::array<int, 3>& counts, K& k,
              std::string& setup) {
  v("law", law);
  v("seed", seed);
  v("heap_particles", counts[0]);
  v("draw_down_particles", counts[1]);
  v("box_flow_particles", counts[2]);
  v("restitution_scale", k.restitution_scale);
  v("rolling_scale", k.rolling_scale);
  v("friction_scale", k.friction_scale);
  v("soft_restitution_scale", k.soft_restitution_scale);
  v("soft_rolling_scale", k.soft_rolling_scale);
  v("soft_friction_scale", k.soft_friction_scale);
  v("adhesion_scale", k.adhesion_scale);
  v("soft_contacts", k.soft_contacts);
  v("reference_impact_speed_m_per_s", k.reference_impact_speed_m_per_s);
  v("setup", setup);
}

// The results' columns (heap_surface.h, calibration.h, draw_down.h).
template <class V, class R>
void VisitResults(V& v, R& r) {
  v("cpu_s", r.cpu_s);
  v("drop_impact_m_per_s", r.drop.impact_speed_m_per_s);
  v("drop_rebound_m_per_s", r.drop.rebound_speed_m_per_s);
  v("drop_restitution", r.drop.restitution);
  v("incline_rest_angle_rad", r.incline.rest_angle_rad);
  v("incline_moves_at_rad", r.incline.moves_at_rad);
  v("incline_mapped_rad", r.incline.mapped_rad);
  v("incline_study_rad", r.incline.study_rad);
  v("incline_tilts_tried", r.incline.tilts_tried);
  auto& h = r.heap;
  v("heap_poured", h.particles);
  v("heap_angle_rad", h.angle_rad);
  v("heap_height_m", h.height_m);
  v("heap_foot_radius_m", h.radius_m);
  v("heap_overlapping_pours", h.overlapping_pours);
  v("heap_deepest_pour_overlap_m", h.deepest_pour_overlap_m);
  v("heap_poured_mass_kg", h.poured_mass_kg);
  v("heap_pour_wait_steps", h.pour_wait_steps);
  v("heap_pour_s", h.pour_s);
  v("heap_simulated_s", h.simulated_s);
  v("heap_particle_steps", h.particle_steps);
  v("heap_wall_s", h.wall_s);
  auto& s = h.surface;
  v("surface_height_m", s.height_m);
  v("surface_foot_radius_m", s.foot_radius_m);
  v("surface_angle_rad", s.angle_rad);
  v("surface_sector_sd_rad", s.sector_sd_rad);
  v("surface_standard_error_rad", s.standard_error_rad);
  v("surface_ring_max_angle_rad", s.ring_max_angle_rad);
  v("surface_ring_r_m", s.ring_r_m);
  v("surface_ring_z_m", s.ring_z_m);
  v("surface_cell_z_m", s.cell_z_m);
  v("surface_fitted_rings", s.fitted_rings);
  v("surface_sector_angle_rad", s.sector_angle_rad);
  auto& d = r.draw_down;
  v("draw_down_particles_filled", d.particles);
  v("draw_down_drained", d.drained);
  v("draw_down_fill_height_m", d.fill_height_m);
  v("draw_down_angle_rad", d.angle_rad);
  v("draw_down_left_angle_rad", d.left_angle_rad);
  v("draw_down_right_angle_rad", d.right_angle_rad);
  v("draw_down_left_bins", d.left_bins);
  v("draw_down_right_bins", d.right_bins);
  v("draw_down_left_bounded", d.left_bounded);
  v("draw_down_right_bounded", d.right_bounded);
  v("draw_down_at_rest", d.at_rest);
  v("draw_down_overlapping_fills", d.overlapping_fills);
  v("draw_down_filled_mass_kg", d.filled_mass_kg);
  v("draw_down_simulated_s", d.simulated_s);
  v("draw_down_particle_steps", d.particle_steps);
  v("draw_down_wall_s", d.wall_s);
  auto& b = r.box_flow;
  v("box_flow_particles_filled", b.particles);
  v("box_flow_flowed_out", b.flowed_out);
  v("box_flow_fill_height_m", b.fill_height_m);
  v("box_flow_angle_rad", b.slope.angle_rad);
  v("box_flow_bins", b.slope.bins);
  v("box_flow_bounded", b.slope.bounded_by_wall);
  v("box_flow_at_rest", b.at_rest);
  v("box_flow_overlapping_fills", b.overlapping_fills);
  v("box_flow_filled_mass_kg", b.filled_mass_kg);
  v("box_flow_simulated_s", b.simulated_s);
  v("box_flow_particle_steps", b.particle_steps);
  v("box_flow_wall_s", b.wall_s);
}

constexpr std::size_t kKeyColumns = 15;

std::string Join(const std::vector<std::string>& cells, std::size_t from, std::size_t to) {
  std::string s;
  for (std::size_t i = from; i < to; ++i) {
    if (i > from) s += ',';
    s += cells[i];
  }
  return s;
}

// FNV-1a, 64 bits, over the set-up's text (every figure with 17 digits).
std::string SetupFingerprint(const DemConfig& base, const DesignOptions& o) {
  std::string text;
  const auto add = [&](double v) {
    text += Num(v);
    text += ';';
  };
  for (const auto& c : o.material.classes) {
    add(c.diameter_m);
    add(c.mass_fraction);
  }
  add(o.material.particle_density_kg_per_m3);
  const DemMaterial& m = base.material;
  for (double v : {m.young_particle_pa, m.young_boundary_pa, m.poisson_ratio, m.restitution,
                   m.rolling_friction, m.friction_particle_belt, m.friction_particle_sampler,
                   m.friction_particle_particle, m.adhesion_distance_m, m.adhesion_fraction}) {
    add(v);
  }
  add(base.solver_iterations);
  add(o.lab_time_step_s);
  add(o.drop_diameter_m);
  add(o.drop_height_m);
  const HeapOptions& h = o.heap;
  for (double v : {h.pour_interval_s, h.settle_max_s, h.rest_speed_m_per_s, h.max_inlet_wait_s})
    add(v);
  const auto add_fill = [&](const LabBoxFill& f) {
    for (double v :
         {f.fill_interval_s, f.settle_s, f.drain_max_s, f.rest_speed_m_per_s, f.max_fill_wait_s}) {
      add(v);
    }
  };
  const DrawDownOptions& d = o.draw_down;
  for (double v : {d.box_length_m, d.box_depth_m, d.slot_width_m}) add(v);
  add_fill(d.fill);
  add(o.box_flow.box_length_m);
  add(o.box_flow.box_depth_m);
  add_fill(o.box_flow.fill);
  const InclineOptions& i = o.incline;
  for (double v : {i.diameter_m, static_cast<double>(i.surface), i.hold_s, i.moving_speed_m_per_s,
                   i.resolution_rad}) {
    add(v);
  }
  std::uint64_t hash = 14695981039346656037ull;
  for (unsigned char ch : text) {
    hash ^= ch;
    hash *= 1099511628211ull;
  }
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(hash));
  return buf;
}

std::string LawName(ContactLawKind law) {
  return law == ContactLawKind::kImpulse ? "impulse" : "hertz_mindlin";
}

}  // namespace

std::string LabRunKey(const DemConfig& base, const DesignOptions& o, const ContactKnobs& knobs,
                      std::uint64_t seed) {
  std::string law = LawName(base.contact_law);
  std::string setup = SetupFingerprint(base, o);
  std::array<int, 3> counts = {o.heap_particles, o.draw_down_particles, o.box_flow_particles};
  Writer w;
  VisitKey(w, law, seed, counts, knobs, setup);
  return Join(w.cells, 0, w.cells.size());
}

std::string LabJournalHeader() {
  Names n;
  std::string law;
  std::string setup;
  std::uint64_t seed = 0;
  std::array<int, 3> counts{};
  ContactKnobs k;
  LabRun r;
  VisitKey(n, law, seed, counts, k, setup);
  VisitResults(n, r);
  return Join(n.names, 0, n.names.size());
}

std::string LabJournalRow(const std::string& key, const LabRun& run) {
  Writer w;
  VisitResults(w, run);
  return key + "," + Join(w.cells, 0, w.cells.size());
}

bool ParseLabJournalRow(const std::string& row, std::string& key, LabRun& run) {
  const std::vector<std::string> cells = Split(row, ',');
  Names n;
  VisitResults(n, run);
  if (cells.size() != kKeyColumns + n.names.size()) return false;
  Reader r{cells};
  std::string law;
  std::string setup;
  std::array<int, 3> counts{};
  run = LabRun{};
  VisitKey(r, law, run.seed, counts, run.knobs, setup);
  VisitResults(r, run);
  if (!r.ok || r.next != cells.size()) return false;
  key = Join(cells, 0, kKeyColumns);
  return true;
}

LabJournal::LabJournal(std::filesystem::path path, const DemConfig& base,
                       const DesignOptions& options)
    : path_(std::move(path)), base_(base), options_(options) {
  const std::string mine = LabRunKey(base, options, ContactKnobs{}, 0);
  const std::string setup_column = mine.substr(mine.rfind(',') + 1);
  bool ends_with_newline = true;
  bool exists = std::filesystem::exists(path_) && std::filesystem::file_size(path_) > 0;
  if (exists) {
    std::ifstream in(path_, std::ios::binary);
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
      ++number;
      if (number == 1) {
        if (line != LabJournalHeader()) {
          throw std::runtime_error(path_.string() +
                                   ":1: not a lab-run journal of this version (its header "
                                   "differs from sampleline's): move it away or choose "
                                   "another --out");
        }
        continue;
      }
      std::string key;
      LabRun run;
      if (!ParseLabJournalRow(line, key, run)) {
        ++unreadable_;
        continue;
      }
      if (key.substr(key.rfind(',') + 1) != setup_column) {
        ++other_setup_;
        continue;
      }
      runs_.emplace(key, run);  // the first row of a key wins
    }
    in.clear();
    in.seekg(-1, std::ios::end);
    char last = '\n';
    in.get(last);
    ends_with_newline = last == '\n';
  }
  std::ofstream out(path_, std::ios::binary | std::ios::app);
  if (!exists) out << LabJournalHeader() << "\n";
  if (!ends_with_newline) out << "\n";  // a cut row stays on its own line, unreadable
  if (!out) throw std::runtime_error("cannot write the lab-run journal " + path_.string());
}

const LabRun* LabJournal::Find(const LabPlan& plan) const {
  const auto it = runs_.find(LabRunKey(base_, options_, plan.knobs, plan.seed));
  return it == runs_.end() ? nullptr : &it->second;
}

void LabJournal::Append(const LabRun& run) {
  const std::string key = LabRunKey(base_, options_, run.knobs, run.seed);
  const std::string row = LabJournalRow(key, run) + "\n";
  const int fd = ::open(path_.c_str(), O_WRONLY | O_APPEND | O_CREAT, 0644);
  if (fd < 0) {
    throw std::runtime_error("cannot append to " + path_.string() + ": " + std::strerror(errno));
  }
  const char* p = row.data();
  std::size_t left = row.size();
  while (left > 0) {
    const ssize_t w = ::write(fd, p, left);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      ::close(fd);
      throw std::runtime_error("cannot append to " + path_.string() + ": " + std::strerror(errno));
    }
    p += w;
    left -= static_cast<std::size_t>(w);
  }
  ::fsync(fd);
  ::close(fd);
  LabRun kept = run;
  kept.heap.grains.clear();  // as a run read back from the file
  runs_.emplace(key, std::move(kept));
}

}  // namespace sampleline::dem
