#pragma once
// The one comparison helper of the suite: |a - b| <= abs_tol + rel_tol * max(|a|, |b|).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace ttsep::testing {

inline ::testing::AssertionResult close(double a, double b, double rel_tol, double abs_tol = 0.0) {
  if (!std::isfinite(a) || !std::isfinite(b)) {
    return ::testing::AssertionFailure() << "non-finite value: " << a << " vs " << b;
  }
  const double diff = std::abs(a - b);
  const double allowed = abs_tol + rel_tol * std::max(std::abs(a), std::abs(b));
  if (diff <= allowed) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << a << " vs " << b << ": |diff| = " << diff
                                       << " > allowed " << allowed;
}

}  // namespace ttsep::testing

#define EXPECT_CLOSE(a, b, rel, ...) EXPECT_TRUE(::ttsep::testing::close((a), (b), (rel), ##__VA_ARGS__))
#define ASSERT_CLOSE(a, b, rel, ...) ASSERT_TRUE(::ttsep::testing::close((a), (b), (rel), ##__VA_ARGS__))
