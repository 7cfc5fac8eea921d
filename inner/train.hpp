#pragma once
// A train on level track, per unit mass (SI units throughout).

#include <string>

namespace ttsep {

struct Train {
  double power_w_per_kg = 3.0;  // P: power limit per unit mass (m^2/s^3)
  double brake_mps2 = 0.3;      // Q: braking force limit per unit mass (m/s^2)
  // Davis resistance r(v) = r0 + r1 v + r2 v^2 (m/s^2); all >= 0, r1 + r2 > 0.
  double r0_mps2 = 6.75e-3;
  double r1_per_s = 0.0;
  double r2_per_m = 5e-5;

  double resistance(double v_mps) const { return r0_mps2 + v_mps * (r1_per_s + r2_per_m * v_mps); }
  double resistance_slope(double v_mps) const { return r1_per_s + 2.0 * r2_per_m * v_mps; }
  // phi(v) = v r(v): the power needed to hold speed v.
  double phi(double v_mps) const { return v_mps * resistance(v_mps); }
  double phi_slope(double v_mps) const {
    return r0_mps2 + v_mps * (2.0 * r1_per_s + 3.0 * r2_per_m * v_mps);
  }
  // psi(v) = v^2 r'(v) = v phi'(v) - phi(v): the price of time at hold speed v.
  double psi(double v_mps) const { return v_mps * v_mps * resistance_slope(v_mps); }
  // Top speed: phi(v_top) = P. Unique because phi is increasing from 0.
  double top_speed_mps() const;
  bool operator==(const Train&) const = default;

  // Empty when valid, otherwise a message naming the field and its value.
  std::string validate(const std::string& prefix = "train") const;
};

}  // namespace ttsep
