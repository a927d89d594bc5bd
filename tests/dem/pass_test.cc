#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include "dem/bullet_pass_model.h"
#include "dem/stream_generator.h"
#include "plant_models/stations/vezin.h"
#include "tests/dem/homogeneity.h"
#include "tests/dem/pass_fixtures.h"

namespace sampleline::dem {
namespace {

using testing::MakePass;
using testing::PassSpec;

double Sum(const plant::PerClass& v) { return std::accumulate(v.begin(), v.end(), 0.0); }

plant::MaterialConfig OneClass(double diameter_m) {
  plant::MaterialConfig m;
  m.classes = {{diameter_m, 1.0}};
  return m;
}

TEST(BulletPassModelTest, MassAccountingIsExactAndBladeTopsHoldFines) {
  // gamma = 1 deg: flat lip tops (tan 1 deg << mu = 0.5, and at 0.45 m/s the centripetal
  // 2.1 m/s^2 is well under the friction's mu g (1 + 0.58) = 7.8 m/s^2) keep the particles
  // that come to rest on them, and those persist into the later passes.
  BulletPassModel model;
  PassSpec spec;
  spec.edge_angle_deg = 1.0;
  plant::PerClass resting(spec.material.classes.size(), 0.0);
  plant::PerClass flying(spec.material.classes.size(), 0.0);
  double max_resting = 0.0;
  for (int i = 0; i < 3; ++i) {
    spec.seed = 100 + static_cast<std::uint64_t>(i);
    spec.increment = i;
    const plant::CutterPassResult r = model.Pass(MakePass(spec));
    ASSERT_EQ(r.model, "dem");
    for (std::size_t c = 0; c < r.fed_kg.size(); ++c) {
      // Conservation: what fell in the window plus what the cutter held before went to the
      // sample, the reject, or is still held / still falling.
      const double in = r.fed_kg[c] + resting[c] + flying[c];
      const double out = r.sample_kg[c] + r.reject_kg[c] + r.resting_kg[c] + r.in_flight_kg[c];
      EXPECT_NEAR(in, out, 1e-12 * in) << "pass " << i << " class " << c;
    }
    // Real particles (issue 12 item 2): the sample is a sum of sphere masses, no weights.
    for (std::size_t c = 0; c < r.fed_kg.size(); ++c) {
      EXPECT_EQ(r.sample_kg[c], static_cast<double>(r.sample_count[c]) *
                                    plant::ClassParticleMasses(spec.material)[c]);
    }
    resting = r.resting_kg;
    flying = r.in_flight_kg;
    max_resting = std::max(max_resting, Sum(r.resting_kg));
    // Real particles: what rests is a sum of sphere masses.
    const std::vector<double> m = plant::ClassParticleMasses(spec.material);
    double held = 0.0;
    for (const auto& p : model.resting(plant::CutterKind::kVezinRotary)) {
      held += m[static_cast<std::size_t>(p.class_index)];
    }
    EXPECT_NEAR(held, Sum(r.resting_kg), 1e-15);
    // The diagnostic of what is left (pass_leftovers.h) names the same resting particles,
    // each slow for the rest duration, on the 1 deg blade tops or the knife edges.
    const auto& left = model.last_diagnostics().left;
    const DemConfig defaults;  // the model's: rest_steps 100 of 0.16 ms, rest speed 0.02 m/s
    std::size_t rests = 0;
    for (const LeftParticle& p : left) {
      if (!p.resting) continue;
      ++rests;
      EXPECT_GE(p.slow_s, defaults.rest_steps * defaults.time_step_s - 1e-12);
      EXPECT_LT(p.speed_m_per_s, defaults.rest_speed_m_per_s);
      EXPECT_NE(p.place, CutterPlace::kElsewhere)
          << p.class_index << " at " << p.local[0] << " " << p.local[1] << " " << p.local[2];
    }
    EXPECT_EQ(rests, model.resting(plant::CutterKind::kVezinRotary).size());
  }
  EXPECT_GT(max_resting, 0.0);
}

TEST(BulletPassModelTest, SteepEdgesHoldNothing) {
  // gamma = 70 deg is above both critical angles of a sphere on the lip (sliding 41.6 deg
  // with mu = 0.5 and the adhesion; rolling lower): nothing can stay on a bevel.
  BulletPassModel model;
  PassSpec spec;
  for (int i = 0; i < 2; ++i) {
    spec.seed = 200 + static_cast<std::uint64_t>(i);
    const plant::CutterPassResult r = model.Pass(MakePass(spec));
    EXPECT_EQ(Sum(r.resting_kg), 0.0);
    // The settle phase lets (nearly) everything land: at most a particle or two may still
    // be bouncing in a corner after settle_max_s. In flight also counts the stream's
    // remainder, less than one sphere of each class.
    EXPECT_LT(Sum(r.in_flight_kg),
              1e-3 * Sum(r.fed_kg) + Sum(plant::ClassParticleMasses(spec.material)));
  }
}

TEST(BulletPassModelTest, SameSeedGivesTheSameResultForAnyThreadCount) {
  PassSpec spec;
  spec.seed = 42;
  auto run = [&](int threads) {
    DemConfig config;
    config.threads = threads;
    config.parallel_min_pairs_per_thread = 1;  // exercise the threaded pair loop
    BulletPassModel model(config);
    std::vector<plant::CutterPassResult> out;
    out.reserve(2);
    for (int i = 0; i < 2; ++i) out.push_back(model.Pass(MakePass(spec)));
    return out;
  };
  const auto a = run(2);
  const auto b = run(2);
  const auto c = run(1);
  for (std::size_t i = 0; i < a.size(); ++i) {
    // Bit-identical: Bullet's own loops are serial and ours use fixed chunks with ordered
    // reductions.
    EXPECT_EQ(a[i].sample_kg, b[i].sample_kg);
    EXPECT_EQ(a[i].reject_kg, b[i].reject_kg);
    EXPECT_EQ(a[i].sample_count, b[i].sample_count);
    EXPECT_EQ(a[i].sample_kg, c[i].sample_kg);
    EXPECT_EQ(a[i].resting_kg, c[i].resting_kg);
  }
}

TEST(BulletPassModelTest, NoSphereWiderThanTheApertureEntersBetweenParallelEdges) {
  // Linear cutter: parallel edges, so the narrowest opening is the opening everywhere.
  // A 15 mm sphere against A = 14.9 mm: passing needs the lips to overlap it by 50 um on
  // each side (60 um with the 10 um wall margin) at once. Not at A = D exactly: there the
  // interference is the 2 x 10 um margin only, and about one sphere in 20 is pressed
  // through (measured, 4 seeds, 10 and 40 solver iterations), as the study's soft spheres
  // would be: E* = E / (1 - nu^2) = 1.07e7 Pa gives a Hertz overlap
  // (9 F^2 / (16 R E*^2))^(1/3) = 20 um under F = 0.1 N on R = 7.5 mm (docs/dem.md).
  BulletPassModel model;
  PassSpec spec;
  spec.kind = plant::CutterKind::kPrimaryLinear;
  spec.aperture_m = 0.0149;
  spec.material = OneClass(0.015);
  spec.stream_depth_m = 0.04;
  spec.flow_kg_per_s = 2.0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    spec.seed = seed;
    const plant::CutterPassResult r = model.Pass(MakePass(spec));
    EXPECT_GT(r.reject_count[0], 15);  // the test saw enough particles to mean something
    EXPECT_EQ(r.sample_count[0], 0);
    EXPECT_EQ(r.sample_kg[0], 0.0);
  }
}

TEST(BulletPassModelTest, RadialEdgesAdmitASphereOnlyWhereTheyAreWideEnough) {
  // Vezin at the plant's footprint (40 x 40 mm stream, inner edge r_e = 97.08 mm, config.h):
  // the opening grows from A at the stream's inner edge to A x 157.08 / 97.08 at the lips'
  // outer end (r_e + 40 mm + the 20 mm margin), where a sphere squeezed outward between the
  // edges can still go. With A = 15 mm x 97.08 / 157.08 = 9.27 mm the widest opening anywhere is
  // 15 mm: no 15 mm sphere enters. At A = D = 15 mm the edges open to 21.2 mm at the
  // stream's outer edge: 15 mm spheres enter there (the edges do open outward), though not
  // all of them (the inner part of the stream meets less than 15 mm plus the lips' width).
  PassSpec spec;
  spec.material = OneClass(0.015);
  spec.flow_kg_per_s = 2.0;
  const double r_e = 0.060 / (2.0 * std::sin(std::numbers::pi / 10.0));  // pass_fixtures.h
  spec.aperture_m = 0.015 * r_e / (r_e + 0.060);
  {
    BulletPassModel model;
    const plant::CutterPassResult r = model.Pass(MakePass(spec));
    EXPECT_GT(r.reject_count[0], 20);
    EXPECT_EQ(r.sample_count[0], 0);
  }
  spec.aperture_m = 0.015;
  BulletPassModel model;
  const plant::CutterPassResult r = model.Pass(MakePass(spec));
  EXPECT_GT(r.sample_count[0], 0);
}

TEST(BulletPassModelTest, ApertureOfOneTopSizeAtTheStreamsOuterEdge) {
  // Issue 30 item 4 (the particle stage's half): A = D = 15 mm stated at the stream's outer
  // edge (vezin.aperture_at: outer) is 15 x 97.08 / 137.08 = 10.62 mm at the inner edge. The
  // cutter's lips reach 20 mm beyond the stream (pass_fixtures.h), where the edges open to
  // 15 x 157.08 / 137.08 = 17.2 mm; a 15 mm sphere pushed outward there can still enter.
  // Measured (seeds 1-4, 2 kg/s): 3 of 250 enter (1.2 %), where the geometric model, whose
  // stream ends at its outer edge, admits none; stated at the inner edge (the default)
  // A = D admits 31 of 271 (11 %; the edges open to 21.2 mm at the stream's outer edge).
  const double r_e = 0.060 / (2.0 * std::sin(std::numbers::pi / 10.0));  // pass_fixtures.h
  auto sampled_share = [](double aperture_m) {
    PassSpec spec;
    spec.material = OneClass(0.015);
    spec.flow_kg_per_s = 2.0;
    spec.aperture_m = aperture_m;
    int sampled = 0, total = 0;
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      spec.seed = seed;
      BulletPassModel model;
      const plant::CutterPassResult r = model.Pass(MakePass(spec));
      sampled += r.sample_count[0];
      total += r.sample_count[0] + r.reject_count[0];
    }
    EXPECT_GT(total, 80);  // enough particles to mean something
    std::printf("A = %.2f mm at the inner edge: %d of %d 15 mm spheres sampled\n", aperture_m * 1e3,
                sampled, total);
    return static_cast<double>(sampled) / std::max(total, 1);
  };
  const double outer = sampled_share(0.015 * r_e / (r_e + 0.040));
  const double inner = sampled_share(0.015);
  EXPECT_LT(outer, 0.03);
  EXPECT_GT(inner, 4.0 * outer);
}

TEST(BulletPassModelTest, TheChuteInclinationChangesWhatTheChuteReturns) {
  // The sample chute under the throat (cutter.h) is a floor inclined at alpha. At the
  // plant's 70 deg it is far steeper than both critical angles of a sphere on the sampler
  // surface (sliding: tan g = mu = 0.5, 26.6 deg; rolling: the lever arm mu_r R s = 0.24 R,
  // about 14 deg; docs/dem.md), so nothing stays in it. At 5 deg, below both, spheres that
  // land on it lose their speed and rest there: held by the stage (resting), not returned
  // as sample in this pass. Same seed, same stream of 10 mm spheres (about 60 in the
  // window); the lips steep (70 deg) in both, so whatever rests is in the chute or on the
  // heap it forms there, below the knife edges.
  PassSpec spec;
  spec.material = OneClass(0.010);
  spec.flow_kg_per_s = 0.3;
  spec.seed = 41;
  // A sphere may also come to rest balanced on a knife edge (a point contact whose lever
  // arm is inside the rolling-resistance cone, about 14 deg off the vertical): that is not
  // in the chute, so the chute's spheres are those resting below the knife edges.
  plant::PerClass sample_at;
  std::vector<int> in_chute, on_edges;
  for (double alpha : {70.0, 5.0}) {
    BulletPassModel model;
    // The geometry as the line builds it (plant_models/stations/vezin.cc) from the field
    // `vezin.inclination_deg` sets (schema_keys_test.cc): the key reaches the chute.
    plant::VezinConfig vezin;
    vezin.inclination_rad = plant::DegToRad(alpha);
    plant::CutterPassRequest request = MakePass(spec);
    request.geometry = plant::VezinCutterGeometry(vezin);
    ASSERT_NEAR(request.geometry.centre_radius_m, MakePass(spec).geometry.centre_radius_m, 1e-12);
    const plant::CutterPassResult r = model.Pass(request);
    sample_at.push_back(Sum(r.sample_kg));
    int chute = 0, edges = 0;
    for (const RestingParticle& p : model.resting(plant::CutterKind::kVezinRotary)) {
      if (static_cast<double>(p.local.getOrigin().z()) < -0.005) {
        ++chute;
      } else {
        // Balanced on a knife edge: its centre one radius (5 mm) from the edge, above z = 0.
        EXPECT_GT(static_cast<double>(p.local.getOrigin().z()), 0.0);
        ++edges;
      }
    }
    in_chute.push_back(chute);
    on_edges.push_back(edges);
  }
  EXPECT_EQ(in_chute[0], 0);
  EXPECT_GT(in_chute[1], 0);
  EXPECT_LT(sample_at[1], sample_at[0]);
  std::printf(
      "alpha 70 deg: sample %.4f kg, %d spheres rest in the chute, %d on a knife edge; 5 deg: "
      "sample %.4f kg, %d in the chute, %d on a knife edge\n",
      sample_at[0], in_chute[0], on_edges[0], sample_at[1], in_chute[1], on_edges[1]);
}

TEST(BulletPassModelTest, EndCycleDrainsWhatFliesAndCarriesWhatRests) {
  // After a pass at gamma = 1 deg (fines rest on the flat blade tops) the stage holds
  // resting spheres, spheres in flight and each class's part-sphere remainder. EndCycle:
  // the in-flight spheres to reject, the rest carried over; what it returns is what it
  // held, and after it nothing is in flight.
  BulletPassModel model;
  PassSpec spec;
  spec.edge_angle_deg = 1.0;
  spec.seed = 100;
  const plant::CutterPassResult r = model.Pass(MakePass(spec));
  const std::size_t n = r.fed_kg.size();
  const plant::CycleEndResult end = model.EndCycle(plant::CutterKind::kVezinRotary, n);
  const std::vector<double> m = plant::ClassParticleMasses(spec.material);
  for (std::size_t c = 0; c < n; ++c) {
    const double held = r.resting_kg[c] + r.in_flight_kg[c];
    EXPECT_NEAR(end.sample_kg[c] + end.reject_kg[c] + end.carried_kg[c], held, 1e-15);
    EXPECT_EQ(end.sample_kg[c], 0.0);
    // The reject is whole spheres.
    EXPECT_NEAR(std::fmod(end.reject_kg[c] / m[c] + 0.5, 1.0), 0.5, 1e-9);
  }
  EXPECT_GT(Sum(end.carried_kg), 0.0);
  // Nothing more to drain: a second end returns only the carried material again.
  const plant::CycleEndResult again = model.EndCycle(plant::CutterKind::kVezinRotary, n);
  EXPECT_EQ(Sum(again.reject_kg), 0.0);
  EXPECT_EQ(again.carried_kg, end.carried_kg);
  EXPECT_THROW(model.EndCycle(plant::CutterKind::kVezinRotary, n + 1), std::invalid_argument);
}

TEST(BulletPassModelTest, NoParticleTunnelsThroughABladeAtTopSpeed) {
  // The study's fastest cutter (105 cm/s) and the smallest class (2.5 mm) against the
  // sharpest knife edge (gamma = 70 deg leaves a 20 deg wedge). A particle's centre inside
  // a lip (penetration >= one radius) is the only way through it: the lips are solid down
  // to the classification plane.
  BulletPassModel model;
  PassSpec spec;
  spec.speed_m_per_s = 1.05;
  spec.material = OneClass(0.0025);
  spec.flow_kg_per_s = 0.3;
  const plant::CutterPassResult r = model.Pass(MakePass(spec));
  const PassDiagnostics& d = model.last_diagnostics();
  EXPECT_GT(d.particles_generated, 800);
  EXPECT_GT(r.reject_count[0], 100);  // many hit or missed the lips
  EXPECT_LT(d.max_wall_penetration_fraction, 1.0);
}

// Sampled and rejected spheres per class over `passes` passes of `spec` (seeds from
// `first_seed`), and the extraction E_j = (m_js / m_s) / (m_jl / m_l) per class; prints both.
struct ClassCounts {
  std::vector<double> sampled, rejected, extraction;
};

ClassCounts CountOverPasses(PassSpec spec, int passes, std::uint64_t first_seed) {
  DemConfig config;
  config.threads = 2;
  BulletPassModel model(config);
  const std::size_t n = spec.material.classes.size();
  ClassCounts out{std::vector<double>(n, 0.0), std::vector<double>(n, 0.0), {}};
  std::vector<double> ms(n, 0.0), ml(n, 0.0);
  for (int i = 0; i < passes; ++i) {
    spec.seed = first_seed + static_cast<std::uint64_t>(i);
    const plant::CutterPassResult r = model.Pass(MakePass(spec));
    for (std::size_t c = 0; c < n; ++c) {
      out.sampled[c] += static_cast<double>(r.sample_count[c]);
      out.rejected[c] += static_cast<double>(r.reject_count[c]);
      ms[c] += r.sample_kg[c];
      ml[c] += r.fed_kg[c];
    }
  }
  for (std::size_t c = 0; c < n; ++c) {
    out.extraction.push_back((ms[c] / Sum(ms)) / (ml[c] / Sum(ml)));
    std::printf("class %zu: %g sampled of %g, extraction %.1f %%\n", c, out.sampled[c],
                out.sampled[c] + out.rejected[c], 100 * out.extraction.back());
  }
  return out;
}

// Row totals and the overall sampled fraction of a 2 x K table.
std::vector<double> Rows(const ClassCounts& t) {
  std::vector<double> rows;
  for (std::size_t c = 0; c < t.sampled.size(); ++c) rows.push_back(t.sampled[c] + t.rejected[c]);
  return rows;
}

double SampledFraction(const ClassCounts& t) {
  const std::vector<double> rows = Rows(t);
  return Sum(t.sampled) / std::accumulate(rows.begin(), rows.end(), 0.0);
}

// The homogeneity test of the 2 x 5 table at level alpha (homogeneity.h), and its power
// against one class sampled at 0.8 x the others' rate, from the observed counts: >= 0.8.
void ExpectEveryClassAlike(const PassSpec& spec, int passes, std::uint64_t first_seed,
                           double alpha) {
  const ClassCounts t = CountOverPasses(spec, passes, first_seed);
  const double p = SampledFraction(t);
  const double power = testing::HomogeneityPower(Rows(t), p, 0.8, alpha);
  const double chi2 = testing::PearsonChiSquare(t.sampled, t.rejected);
  const double critical = testing::ChiSquareCritical(alpha, 4);
  std::printf("chi-square %.2f (4 dof, reject above %.2f), power %.3f, p %.3f\n", chi2, critical,
              power, p);
  EXPECT_GE(power, 0.8);
  EXPECT_LT(chi2, critical);
}

TEST(BulletPassModelTest, WideApertureSteepEdgesExtractEveryClassAlike) {
  // Aperture 90 mm = 6 D, gamma = 80 deg, constant speed across a well-mixed steady stream:
  // every particle has the same chance p of the sample whatever its size, so the extraction
  // of every class is 100 %. Test of homogeneity on the 2 x 5 table of counts (sample /
  // reject per class, homogeneity.h): Pearson chi-square with 4 degrees of freedom at
  // alpha = 0.001 (critical 18.47). Equal-count feed, 12 passes, ~800 particles per class;
  // the power against one class sampled at 0.8 p is computed from the observed counts and
  // must be >= 0.8 (measured: 0.99, at p = 0.62; chi-square 2.1).
  PassSpec spec;
  spec.aperture_m = 0.09;
  spec.edge_angle_deg = 80.0;
  spec.material = testing::EqualCountMaterial();
  spec.flow_kg_per_s = 1.8;
  ExpectEveryClassAlike(spec, 12, 300, 0.001);
}

TEST(BulletPassModelTest, ApertureThreeTimesTheTopSizeExtractsEveryClassAlike) {
  // The theory-of-sampling rule A >= 3 D at its bound: the vezin as built (radial edges,
  // the narrowest opening A = 45 mm = 3 x 15 mm at the stream's inner edge, the plant's
  // gamma = 70 deg and alpha = 70 deg, 45 cm/s) across a steady well-mixed stream of the
  // plant's footprint: every class should have the same chance of the sample. Test of
  // homogeneity of the 2 x 5 table (sample / reject counts per class): Pearson chi-square,
  // 4 degrees of freedom, alpha = 0.01 (critical 13.28, homogeneity.h).
  // Power: against one class sampled at 0.8 p (a 20 % relative extraction deficit) with
  // n per class and p the sampled fraction, the noncentrality is 0.032 n p^2 / (p_bar
  // (1 - p_bar)), p_bar = 0.96 p. At p = 0.48 (the sector's 54.8 mm arc at the stream centre
  // against the ~114 mm the cutter travels in the window) the power is 0.83 at n = 600
  // (checked by a 4000-draw binomial simulation of the table: 0.829). Measured p is 0.456,
  // which needs n = 620 for 0.8: equal-count feed at 1.8 kg/s, 16 passes, about 700 spheres
  // per class (power 0.86). The power is computed again from the observed counts and p, and
  // must be >= 0.8. Measured: 704 spheres per class, p = 0.455, extractions 98.5-106.8 %,
  // chi-square 2.40, power 0.863.
  PassSpec spec;
  spec.aperture_m = 0.045;
  spec.material = testing::EqualCountMaterial();
  spec.flow_kg_per_s = 1.8;
  ExpectEveryClassAlike(spec, 16, 700, 0.01);
}

TEST(BulletPassModelTest, EmptyStreamLeavesTheLipsAlone) {
  BulletPassModel model;
  PassSpec spec;
  spec.edge_angle_deg = 1.0;  // flat tops: some fines stay on them
  model.Pass(MakePass(spec));
  const std::size_t held = model.resting(plant::CutterKind::kVezinRotary).size();
  ASSERT_GT(held, 0u);
  spec.flow_kg_per_s = 0.0;
  const plant::CutterPassResult r = model.Pass(MakePass(spec));
  EXPECT_EQ(Sum(r.fed_kg), 0.0);
  EXPECT_EQ(model.resting(plant::CutterKind::kVezinRotary).size(), held);
}

TEST(BulletPassModelTest, RejectsInconsistentRequests) {
  BulletPassModel model;
  PassSpec spec;
  plant::CutterPassRequest r = MakePass(spec);
  r.window_end_s = r.window_start_s;
  EXPECT_THROW(model.Pass(r), std::invalid_argument);
  r = MakePass(spec);
  r.motion.clear();
  EXPECT_THROW(model.Pass(r), std::invalid_argument);
  r = MakePass(spec);
  r.geometry.edge_angle_rad = 0.0;
  EXPECT_THROW(model.Pass(r), std::invalid_argument);
  DemConfig bad;
  bad.threads = 0;
  EXPECT_THROW(BulletPassModel{bad}, std::invalid_argument);
}

TEST(BulletPassModelTest, WritesVtkFramesParaViewCanRead) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("sampleline_dem_vtk_" + std::to_string(::getpid()));
  DemConfig config;
  config.vtk_dir = dir.string();
  config.vtk_every_steps = 200;
  BulletPassModel model(config);
  model.Pass(MakePass(PassSpec{}));
  int frames = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    ++frames;
    std::ifstream in(entry.path());
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "# vtk DataFile Version 3.0");
    std::getline(in, line);
    std::getline(in, line);
    EXPECT_EQ(line, "ASCII");
    std::getline(in, line);
    EXPECT_EQ(line, "DATASET POLYDATA");
  }
  EXPECT_GT(frames, 5);  // a pass is > 1000 steps
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sampleline::dem
