// `sampleline calibrate segregation` (twin/cli/calibrate_segregation.h): the discharge CSV's
// reader and its errors, and the command end to end on synthetic runs written as a user's
// data file. The fit procedure itself is tested in tests/plant_models/segregation_fit_test.cc.

#include "twin/cli/calibrate_segregation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <random>
#include <string>

#include "plant_models/pile/segregation_landing.h"
#include "tests/twin/cli_util.h"
#include "twin/analysis/landing_csv.h"

namespace sampleline::twin {
namespace {

using sampleline::testing::RunProgram;
using sampleline::testing::Slurp;
using sampleline::testing::TempDir;

constexpr const char* kHeader = "seed,bin_start_s,bin_end_s,class,diameter_m,mass_kg\n";

std::string Error(const std::filesystem::path& file, const std::string& text) {
  std::ofstream(file) << text;
  try {
    ReadDischargeCsv(file, plant::MaterialConfig{});
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(CalibrateSegregationTest, ReadsTheDischargeCsv) {
  const auto dir = TempDir("seg_csv");
  const auto file = dir / "runs.csv";
  // Two seeds, two bins of 0.5 s, class 0 (2.5 mm) only: the other classes read as zero.
  std::ofstream(file) << kHeader << "4,0,0.5,0,0.0025,0.1\n4,0.5,1.0,0,0.0025,0.2\n"
                      << "9,0.5,1.0,0,0.0025,0.3\n9,0,0.5,0,0.0025,0.4\n";
  const plant::DischargeRuns runs = ReadDischargeCsv(file, plant::MaterialConfig{});
  ASSERT_EQ(runs.runs.size(), 2u);
  EXPECT_EQ(runs.seeds[0], 4);
  EXPECT_EQ(runs.seeds[1], 9);
  EXPECT_DOUBLE_EQ(runs.runs[0].bin_s, 0.5);
  EXPECT_DOUBLE_EQ(runs.runs[1].mass_kg[0][0], 0.4);
  EXPECT_DOUBLE_EQ(runs.runs[1].mass_kg[1][0], 0.3);
  EXPECT_DOUBLE_EQ(runs.runs[1].mass_kg[1][4], 0.0);
}

// Every error names the file and line, the column, the value and what is allowed.
TEST(CalibrateSegregationTest, RejectsBadRowsNamingFileLineAndValue) {
  const auto dir = TempDir("seg_bad");
  const auto file = dir / "bad.csv";
  EXPECT_NE(Error(file, "seed,t,class\n").find("bad.csv:1: header"), std::string::npos);
  EXPECT_NE(
      Error(file, std::string(kHeader) + "1,0,0.5,0,0.0030,0.1\n")
          .find("bad.csv:2: diameter_m '0.0030': class 0 of the scenario's material is 0.0025"),
      std::string::npos);
  EXPECT_NE(
      Error(file, std::string(kHeader) + "1,0,0.5,7,0.0025,0.1\n").find("bad.csv:2: class '7'"),
      std::string::npos);
  EXPECT_NE(Error(file, std::string(kHeader) + "1,0,0.5,0,0.0025,0.1\n1,0.5,0.75,0,0.0025,0.1\n")
                .find("bad.csv:3: bin_end_s '0.75': every bin must be 0.5 s wide"),
            std::string::npos);
  EXPECT_NE(Error(file, std::string(kHeader) + "1,0,0.5,0,0.0025,-1\n").find("mass_kg '-1'"),
            std::string::npos);
  EXPECT_NE(Error(file, std::string(kHeader) + "1,0,0.5,0,0.0025,0.1\n1,0,0.5,0,0.0025,0.1\n")
                .find("bad.csv:3: class '0': a second row"),
            std::string::npos);
  EXPECT_NE(Error(file, kHeader).find("no data rows"), std::string::npos);
}

// End to end: two synthetic runs of the built-in plant at belt_surface_speed_ratio 3
// (default 5) with noise of sd 1 g per bin and class, fitting only that parameter from its
// default: the command exits 0 (converged), the truth lies in the reported interval, and
// the report and curves are written.
TEST(CalibrateSegregationTest, CommandFitsADataFile) {
  const auto dir = TempDir("seg_cmd");
  const plant::LineConfig line;
  const plant::SegregationTrip trip = plant::SegregationTrip::Nominal(line);
  const plant::PerClass& increment = trip.increment_kg;
  plant::SegregationOptions options;
  options.belt_surface_speed_ratio = 3.0;
  const plant::DischargeCurves clean =
      plant::SimulateDischarge(trip, line.belts.segregation, options, 0.5);
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, 0.001);
  {
    std::ofstream csv(dir / "runs.csv");
    csv << kHeader << std::setprecision(12);
    for (int seed : {1, 2}) {
      for (std::size_t b = 0; b < clean.mass_kg.size(); ++b) {
        for (std::size_t c = 0; c < increment.size(); ++c) {
          csv << seed << "," << b * 0.5 << "," << (b + 1) * 0.5 << "," << c << ","
              << line.material.classes[c].diameter_m << ","
              << std::max(0.0, clean.mass_kg[b][c] + noise(rng)) << "\n";
        }
      }
    }
  }
  const auto o =
      RunProgram("calibrate segregation runs.csv --fit belt_surface_speed_ratio --out fit", dir);
  ASSERT_EQ(o.status, 0) << o.out << o.err;
  const std::string report = Slurp(dir / "fit" / "segregation_fit.md");
  EXPECT_NE(report.find("`belt_surface_speed_ratio`"), std::string::npos) << report;
  EXPECT_NE(report.find("converged"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir / "fit" / "segregation_fit_curves.csv"));
  // "belt_surface_speed_ratio: <estimate> (95 % <lower> .. <upper>, start 5)"
  const auto at = o.out.find("(95 % ");
  ASSERT_NE(at, std::string::npos) << o.out;
  const double lower = std::stod(o.out.substr(at + 6));
  const double upper = std::stod(o.out.substr(o.out.find(" .. ", at) + 4));
  EXPECT_LE(lower, 3.0) << o.out;
  EXPECT_GE(upper, 3.0) << o.out;
  // A bad data file is bad input: exit status 2; so are scenarios not matching the files.
  std::ofstream(dir / "bad.csv") << "nonsense\n";
  EXPECT_EQ(RunProgram("calibrate segregation bad.csv --out fit", dir).status, 2);
  std::ofstream(dir / "plant.yaml") << "name: plant\n";
  const auto mismatch =
      RunProgram("calibrate segregation runs.csv runs.csv --scenario plant.yaml --out fit", dir);
  EXPECT_EQ(mismatch.status, 2);
  EXPECT_NE(mismatch.err.find("1 --scenario files for 2 data files"), std::string::npos)
      << mismatch.err;
}

// --evaluate compares the model at the given values with the runs and exits 0 only when it
// lies within their seed-to-seed spread (twin/analysis/segregation_fit_plot.h). Synthetic runs of
// the model at the defaults, each bin and class a Poisson count of whole particles around it (3
// runs, the counting noise of a particle run; the draw is fixed, rng seed 5). At the defaults the
// variance ratio scatters about 1 (200 simulated draws of these Poisson cells: mean 1.03, 5-95 %
// 0.62-1.53); this draw reads 0.55, p 0.99: exit 0. The model at a belt shear rate of 1 / s instead
// of 0.05 reads 2.02 (p 0.0025; the fines 219, p 0.0005, the least the 2000 null draws can give):
// exit 1.
TEST(CalibrateSegregationTest, EvaluateSaysWhetherTheModelLiesWithinTheRunsSpread) {
  const auto dir = TempDir("seg_eval");
  // The runs are drawn around the model `calibrate segregation` evaluates without a
  // --scenario: the default scenario's line (the rigid stream at the transfer).
  const plant::LineConfig line{};
  const plant::SegregationTrip trip = plant::SegregationTrip::Nominal(line);
  const plant::DischargeCurves clean =
      plant::SimulateDischarge(trip, line.belts.segregation, {}, 0.5);
  const plant::PerClass particle_kg = plant::ClassParticleMasses(line.material);
  std::mt19937_64 rng(5);
  {
    std::ofstream csv(dir / "runs.csv");
    csv << kHeader << std::setprecision(12);
    for (int seed : {1, 2, 3}) {
      for (std::size_t b = 0; b < clean.mass_kg.size(); ++b) {
        for (std::size_t c = 0; c < trip.increment_kg.size(); ++c) {
          std::poisson_distribution<long> count(clean.mass_kg[b][c] / particle_kg[c]);
          csv << seed << "," << b * 0.5 << "," << (b + 1) * 0.5 << "," << c << ","
              << line.material.classes[c].diameter_m << ","
              << static_cast<double>(count(rng)) * particle_kg[c] << "\n";
        }
      }
    }
  }
  const auto good = RunProgram(
      "calibrate segregation runs.csv --fit belt_surface_speed_ratio --evaluate --out ev", dir);
  EXPECT_EQ(good.status, 0) << good.out << good.err;
  EXPECT_NE(Slurp(dir / "ev" / "segregation_fit.md").find("Evaluated, not fitted"),
            std::string::npos);
  // A wrong model: the belt shear rate 20 x its default (the pile segregates through on
  // the belt).
  std::ofstream(dir / "wrong.yaml")
      << "name: wrong\nbelts: {segregation: {belt_shear_rate_1_per_s: 1}}\n";
  const auto bad = RunProgram(
      "calibrate segregation runs.csv --scenario wrong.yaml --fit diffusion_scale --evaluate "
      "--out ev2",
      dir);
  EXPECT_EQ(bad.status, 1) << bad.out << bad.err;
  EXPECT_NE(bad.out.find("does NOT lie within"), std::string::npos) << bad.out;
}

// The landings CSV (twin/analysis/landing_csv.h): the grains in the pile that were on belt 1 when
// the transfer started; every bad field named with file and line.
TEST(CalibrateSegregationTest, ReadsTheLandingsAndRejectsBadRows) {
  const auto dir = TempDir("seg_land");
  const auto file = dir / "landings.csv";
  const std::string header = std::string(kLandingHeader) + "\n";
  std::ofstream(file) << header << "3,0,0,0.0025,-0.1,0.00125,0.5,0.00125,-0.02,on_belt_2\n"
                      << "3,1,1,0.0063,-0.1,0.003,0.5,0.003,0.04,splashed\n"
                      << "3,2,0,0.0025,-0.1,0.00125,nan,nan,nan,spilled\n"
                      << "3,3,0,0.0025,0.1,-1.225,0.5,0.00125,0.3,on_belt_2\n";
  const auto samples = ReadLandingCsv(file, plant::MaterialConfig{}, 1.226, 100);
  ASSERT_EQ(samples.size(), 1u);  // splashed, spilled and the grain already on belt 2 left out
  EXPECT_EQ(samples[0].run, 103);
  EXPECT_DOUBLE_EQ(samples[0].displacement_m, -0.02);
  auto error = [&](const std::string& rows) {
    std::ofstream(file) << header << rows;
    try {
      ReadLandingCsv(file, plant::MaterialConfig{}, 1.226, 0);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("3,0,0,0.0025,-0.1,0.00125,0.5,0.00125,-0.02,landed\n")
                .find("landings.csv:2: fate 'landed': expected on_belt_2, splashed or spilled"),
            std::string::npos);
  EXPECT_NE(error("3,0,9,0.0025,-0.1,0.00125,0.5,0.00125,-0.02,on_belt_2\n")
                .find("landings.csv:2: class '9'"),
            std::string::npos);
  EXPECT_NE(error("3,0,0,0.0025,-0.1,0.00125,0.5,0.00125,nan,on_belt_2\n")
                .find("landings.csv:2: displacement_m 'nan': expected a finite number"),
            std::string::npos);
  EXPECT_NE(error("3,0,0\n").find("landings.csv:2: row"), std::string::npos);
  EXPECT_NE(error("3,0,0,0.0025,-0.1,0.00125,0.5,0.00125,1e300,on_belt_2\n")
                .find("landings.csv:2: displacement_m '1e300': expected a displacement within"),
            std::string::npos);
}

}  // namespace
}  // namespace sampleline::twin
