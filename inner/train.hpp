#pragma once
// A train, per unit effective mass m(1+rho) (SI units throughout; docs/real-lines.md). A train
// with no force limit, no speed limit and rho = 0 is the seed's per-unit-mass model.

#include <limits>
#include <string>

namespace ttsep {

struct Train {
  double power_w_per_kg = 3.0;  // P: power limit per unit mass (m^2/s^3)
  double brake_mps2 = 0.3;      // Q: braking force limit per unit mass (m/s^2)
  // Davis resistance r(v) = r0 + r1 v + r2 v^2 (m/s^2); all >= 0, r1 + r2 > 0.
  double r0_mps2 = 6.75e-3;
  double r1_per_s = 0.0;
  double r2_per_m = 5e-5;
  // Real-train data. F: the traction force limit per unit effective mass, so that the traction
  // is p <= min(P, F v); +inf: none.
  double force_limit_mps2 = std::numeric_limits<double>::infinity();
  double max_speed_mps = std::numeric_limits<double>::infinity();  // +inf: none
  // rho: rotating-mass allowance. It turns a gradient into an acceleration per unit effective
  // mass, a = -g gamma / (1000 (1 + rho)).
  double rotating_mass_factor = 0.0;
  // Static mass m (kg) for energies of the whole train (kWh); 0: not given.
  double mass_kg = 0.0;

  static constexpr double kGravity_mps2 = 9.81;
  double gradient_accel_mps2(double permille) const {
    return -kGravity_mps2 * permille / (1000.0 * (1.0 + rotating_mass_factor));
  }
  // Traction energy of the whole train (kWh) from J per unit effective mass; NaN when no mass.
  double energy_kwh(double j_per_kg) const;
  // True when the force and speed limits are absent: the seed's model.
  bool is_power_limited_only() const {
    return force_limit_mps2 == std::numeric_limits<double>::infinity() &&
           max_speed_mps == std::numeric_limits<double>::infinity();
  }

  double resistance(double v_mps) const { return r0_mps2 + v_mps * (r1_per_s + r2_per_m * v_mps); }
  double resistance_slope(double v_mps) const { return r1_per_s + 2.0 * r2_per_m * v_mps; }
  // phi(v) = v r(v): the power needed to hold speed v.
  double phi(double v_mps) const { return v_mps * resistance(v_mps); }
  double phi_slope(double v_mps) const {
    return r0_mps2 + v_mps * (2.0 * r1_per_s + 3.0 * r2_per_m * v_mps);
  }
  // psi(v) = v^2 r'(v) = v phi'(v) - phi(v): the price of time at hold speed v.
  double psi(double v_mps) const { return v_mps * v_mps * resistance_slope(v_mps); }
  // Top speed on level track at full power alone: phi(v_top) = P. Unique because phi is
  // increasing from 0. Ignores the force limit (it binds only at low speed) and max_speed.
  double top_speed_mps() const;
  bool operator==(const Train&) const = default;

  // Empty when valid, otherwise a message naming the field and its value.
  std::string validate(const std::string& prefix = "train") const;
};

}  // namespace ttsep
