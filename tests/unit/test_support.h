// Shared helpers of the unit tests of the law core.
#pragma once

#include <cmath>

#include <gtest/gtest.h>

namespace sinter_test {

// Relative tolerance of the hand-computed expectations. The law is a handful
// of multiplications, so the core must reproduce them to a few ulps.
constexpr double kRel = 1e-12;

}  // namespace sinter_test

// |actual - expected| <= rel * |expected|  (expected must be non-zero).
#define EXPECT_REL_NEAR(actual, expected, rel) \
  EXPECT_NEAR((actual), (expected), (rel) * std::fabs(expected))
