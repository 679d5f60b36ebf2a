#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "rfid_tag_mapper/ChiSquareQuantile.h"

using rfid_tag_mapper::chiSquareQuantile;
using rfid_tag_mapper::regularizedLowerGamma;

// Upper 1 % and 5 % points from the standard chi-square tables (e.g. NIST/SEMATECH e-Handbook 1.3.6.7.4).
TEST(ChiSquareQuantile, MatchesTabulatedValues) {
  struct Row { double dof, p, expected; };
  const Row rows[] = {
      {1, 0.99, 6.635},  {2, 0.99, 9.210},   {3, 0.99, 11.345},  {4, 0.99, 13.277},
      {10, 0.99, 23.209}, {30, 0.99, 50.892}, {50, 0.99, 76.154}, {100, 0.99, 135.807},
      {1, 0.95, 3.841},  {5, 0.95, 11.070},  {20, 0.95, 31.410}, {100, 0.95, 124.342},
      {1, 0.50, 0.455},  {10, 0.10, 4.865},
  };
  for (const auto& r : rows) {
    EXPECT_NEAR(chiSquareQuantile(r.dof, r.p), r.expected, 6e-4) << "dof " << r.dof << " p " << r.p;
  }
}

TEST(ChiSquareQuantile, ClosedFormsHoldToFullPrecision) {
  // dof = 2 is exponential: x = -2 ln(1 - p). dof = 1 is a squared normal: z_{0.995} = 2.5758293035489004.
  for (double p : {0.1, 0.5, 0.9, 0.99, 0.999, 0.999999}) {
    EXPECT_NEAR(chiSquareQuantile(2, p), -2.0 * std::log(1.0 - p), 1e-10 * (1.0 - 2.0 * std::log(1.0 - p)));
  }
  const double z = 2.5758293035489004;
  EXPECT_NEAR(chiSquareQuantile(1, 0.99), z * z, 1e-10);
}

TEST(ChiSquareQuantile, InvertsTheCdfForLargeDegreesOfFreedom) {
  for (double dof : {7.0, 99.0, 999.0, 12999.0, 47999.0}) {
    const double x = chiSquareQuantile(dof, 0.99);
    EXPECT_NEAR(regularizedLowerGamma(0.5 * dof, 0.5 * x), 0.99, 1e-10) << dof;
    // The 99 % point lies above the mean dof and below dof + 4 sqrt(2 dof).
    EXPECT_GT(x, dof);
    EXPECT_LT(x, dof + 4.0 * std::sqrt(2.0 * dof));
  }
}

TEST(ChiSquareQuantile, RegularizedGammaKnownValues) {
  // P(1, x) = 1 - e^-x; P(0.5, x) = erf(sqrt(x)).
  EXPECT_NEAR(regularizedLowerGamma(1.0, 2.0), 1.0 - std::exp(-2.0), 1e-14);
  EXPECT_NEAR(regularizedLowerGamma(0.5, 0.3), std::erf(std::sqrt(0.3)), 1e-14);
  EXPECT_NEAR(regularizedLowerGamma(0.5, 9.0), std::erf(3.0), 1e-14);
  EXPECT_DOUBLE_EQ(regularizedLowerGamma(3.0, 0.0), 0.0);
}

TEST(ChiSquareQuantile, RejectsInvalidArguments) {
  EXPECT_THROW(chiSquareQuantile(0.0, 0.5), std::invalid_argument);
  EXPECT_THROW(chiSquareQuantile(3.0, 1.0), std::invalid_argument);
  EXPECT_THROW(chiSquareQuantile(3.0, -0.1), std::invalid_argument);
  EXPECT_DOUBLE_EQ(chiSquareQuantile(3.0, 0.0), 0.0);
}
