#include "plant_models/extraction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace sampleline::plant {
namespace {

TEST(Extraction, HandComputed) {
  // Lot 10 kg: 2.5 kg fines (25 %), 7.5 kg coarse (75 %). Sample 1 kg with 0.3 kg fines
  // (30 %) and 0.7 kg coarse (70 %): E_fines = 30 / 25 * 100 = 120 %,
  // E_coarse = 70 / 75 * 100 = 93.333... %.
  const Extraction e = ComputeExtraction({0.3, 0.7}, {2.5, 7.5});
  ASSERT_TRUE(e[0] && e[1]);
  EXPECT_NEAR(*e[0], 120.0, 1e-12);
  EXPECT_NEAR(*e[1], 280.0 / 3.0, 1e-12);
  EXPECT_TRUE(HasExtraction(e));
}

TEST(Extraction, UnbiasedSampleIsHundredPercentForEveryClass) {
  // A sample in the lot's proportions (any size) has no bias: E = 100 % by definition.
  const Extraction e = ComputeExtraction({0.025, 0.05, 0.025}, {25.0, 50.0, 25.0});
  for (const auto& v : e) {
    ASSERT_TRUE(v);
    EXPECT_NEAR(*v, 100.0, 1e-12);
  }
}

TEST(Extraction, EmptySampleHasNoExtraction) {
  // The study: an empty sample has no extraction (never 0 % or NaN).
  const Extraction e = ComputeExtraction({0.0, 0.0}, {1.0, 2.0});
  EXPECT_FALSE(e[0].has_value());
  EXPECT_FALSE(e[1].has_value());
  EXPECT_FALSE(HasExtraction(e));
  const PerClass bus = ExtractionOrNaN(e);
  EXPECT_TRUE(std::isnan(bus[0]));
}

TEST(Extraction, ClassAbsentFromLotHasNoneAbsentFromSampleIsZero) {
  // Class 2 is not in the lot: m_gl = 0, E undefined. Class 1 is in the lot but not in
  // the (non-empty) sample: E = 0 %, a real and total bias.
  const Extraction e = ComputeExtraction({0.0, 1.0, 0.0}, {1.0, 1.0, 0.0});
  ASSERT_TRUE(e[0]);
  EXPECT_EQ(*e[0], 0.0);
  ASSERT_TRUE(e[1]);
  EXPECT_NEAR(*e[1], 200.0, 1e-12);  // (1 / 1) / (1 / 2) * 100
  EXPECT_FALSE(e[2].has_value());
}

TEST(Extraction, RejectsMismatchedOrNegativeInput) {
  EXPECT_THROW(ComputeExtraction({1.0}, {1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(ComputeExtraction({-1.0, 1.0}, {1.0, 2.0}), std::invalid_argument);
}

}  // namespace
}  // namespace sampleline::plant
