#pragma once
// Random trains for the tests: each parameter uniform in [lo, lo + span), r1 and r2 zero with
// the given probabilities (r2 = 0 gives top speeds of 40-250 m/s, r1 = 0 the seed's case).

#include <random>

#include "inner/train.hpp"

namespace ttsep::testing {

struct TrainRanges {
  double power_lo, power_span;  // W/kg
  double brake_lo, brake_span;  // m/s^2
  double r0_lo, r0_span;        // m/s^2
  double r1_lo, r1_span;        // 1/s
  double r2_lo, r2_span;        // 1/m
  double p_r1_zero = 0.0;
  double p_r2_zero = 0.0;
};

inline Train random_train(std::mt19937_64& rng, const TrainRanges& r) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Train t;
  t.power_w_per_kg = r.power_lo + r.power_span * u(rng);
  t.brake_mps2 = r.brake_lo + r.brake_span * u(rng);
  t.r0_mps2 = r.r0_lo + r.r0_span * u(rng);
  t.r1_per_s = r.p_r1_zero > 0.0 && u(rng) < r.p_r1_zero ? 0.0 : r.r1_lo + r.r1_span * u(rng);
  t.r2_per_m = r.p_r2_zero > 0.0 && u(rng) < r.p_r2_zero ? 0.0 : r.r2_lo + r.r2_span * u(rng);
  return t;
}

}  // namespace ttsep::testing
