#pragma once
// Closed forms of the phase integrals of docs/theory.md §1 for Davis resistance.
// Each function returns distance, time and traction energy of one phase between two speeds;
// the integrals are signed (swapping the speeds negates them), which keeps the Newton
// residuals smooth while a trial point is not yet valid.

#include <cmath>

#include "inner/rational_integrals.hpp"
#include "inner/train.hpp"

namespace ttsep {

struct ArcIntegrals {
  double distance_m = 0.0;
  double time_s = 0.0;
  double energy = 0.0;  // J/kg
};

// The integrands of a phase at one speed: d(distance)/dv [s] and d(time)/dv [s^2/m]. They are
// the derivatives of the closed forms by the speed at the arc's upper end (and minus those by
// its lower end), exact where the closed forms are.
struct ArcRates {
  double distance_s = 0.0;
  double time_s2_per_m = 0.0;
};

class PhaseIntegrals {
 public:
  explicit PhaseIntegrals(const Train& train);
  // The closed forms on a constant gradient of acceleration a (Train::gradient_accel_mps2):
  // the train with r0 replaced by r0 - a (negative on a downhill steeper than r0, where a coast
  // has the equilibrium speed r(v) = a; the coast and brake forms hold for speeds on one side
  // of it) and the top speed where phi(v) - a v = P. a = 0 is the level train exactly.
  // train().resistance() is then r(v) - a. Used by inner/graded_journey.cpp.
  static PhaseIntegrals on_gradient(const Train& train, double gradient_accel_mps2);

  const Train& train() const { return train_; }
  double top_speed_mps() const { return v_top_; }

  // Full power from v0 to v1 (< top speed): dx = v^2 dv/(P - phi), dt = v dv/(P - phi).
  ArcIntegrals power(double v0_mps, double v1_mps) const { return power(v0_mps, v1_mps, -1.0, -1.0); }
  // The same with the gaps top_speed_mps() - v of the ends where the caller knows them
  // exactly (negative: unknown). Near the top speed the distance grows like
  // -log(v_top - v), and v_top - v computed from a rounded v loses most of its digits.
  ArcIntegrals power(double v0_mps, double v1_mps, double gap0_mps, double gap1_mps) const;
  // The same with the ends given by the logarithms of their true gaps ln(v_top - v) (NaN:
  // unknown), where v_top is the exact top speed. A power arc from rest reaches within
  // e^-(x / A) of the top speed in a distance x (A = v_top^2 / phi'(v_top), a few km): on a
  // long tight line that is far below what a gap held as a double resolves.
  ArcIntegrals power_log_gap(double v0_mps, double v1_mps, double log_gap0, double log_gap1) const;
  // ln of the exact top speed (the double top_speed_mps() plus its rounding error).
  double log_top_speed() const { return std::log(v_top_) + v_top_lo_ / v_top_; }
  // The exact top speed is top_speed_mps() + this (its rounding error, ~1e-16 of it).
  double top_speed_low_mps() const { return v_top_lo_; }
  // Coast from v0 down to v1: dx = v dv / r(v), dt = dv / r(v).
  ArcIntegrals coast(double v0_mps, double v1_mps) const;
  // Full brake from v0 down to v1: dx = v dv/(Q + r), dt = dv/(Q + r).
  ArcIntegrals brake(double v0_mps, double v1_mps) const;
  // Integrands at v: power v^2 / (P - phi), v / (P - phi) (with ln of v's true gap to the top
  // speed, NaN: unknown, as for power_log_gap); coast v / r, 1 / r; brake v / (Q + r), 1 / (Q + r).
  ArcRates power_rates(double v_mps, double log_gap) const {
    const double margin = std::isfinite(log_gap) ? power_margin_log_gap(v_mps, log_gap)
                                                 : train_.power_w_per_kg - train_.phi(v_mps);
    return {v_mps * v_mps / margin, v_mps / margin};
  }
  ArcRates coast_rates(double v_mps) const {
    const double r = train_.resistance(v_mps);
    return {v_mps / r, 1.0 / r};
  }
  ArcRates brake_rates(double v_mps) const {
    const double r = train_.brake_mps2 + train_.resistance(v_mps);
    return {v_mps / r, 1.0 / r};
  }
  // Hold at v for a distance.
  ArcIntegrals hold(double v_mps, double distance_m) const;
  // P - phi(v) from ln of the true gap (see power_log_gap): computed from v it is all
  // rounding error within ~1e-8 of the top speed, where a power arc's costate ~ 1/(P - phi).
  double power_margin_log_gap(double v_mps, double log_gap) const {
    return std::exp(log_gap) * ((c2_ * v_mps + c1_) * v_mps + c0_);
  }

 private:
  ArcIntegrals power_impl(double v0_mps, double v1_mps, double gap0_mps, double gap1_mps,
                          double log_gap0, double log_gap1) const;
  PhaseIntegrals(const Train& train, double top_speed_mps, bool shifted);

  Train train_;
  double v_top_;
  // P - phi(v) = (v_top - v) (c2 v^2 + c1 v + c0), c_i > 0 on v >= 0.
  double c2_, c1_, c0_;

  // Precomputed pieces of the closed forms (see phase_integrals.cpp).
  // Power: v^k/(P - phi) = A_k/(v_top - v) + g_k(v), g_k = (B_k v + C_k)/q(v), k = 1 (time),
  // 2 (distance); below v_top/8 the whole integrand is integrated by its Taylor series.
  double a_time_ = 0.0, a_dist_ = 0.0;
  // v_top + v_top_lo_ is the top speed to ~1e-19 relative: near v_top the pole term
  // ln((v_top - v0)/(v_top - v1)) would otherwise inherit v_top's rounding / (v_top - v1).
  double v_top_lo_ = 0.0;
  detail::Quadratic q_power_;
  detail::LinearOverQuadratic g_time_, g_dist_;
  detail::PowerSeries g_time_series_, g_dist_series_;  // limit: radius of q / 8
  detail::PowerSeries f_time_series_, f_dist_series_;  // limit: v_top / 8
  // Coast and brake: v/r(v) and v/(Q + r(v)) (distance), 1/r and 1/(Q + r) (time).
  detail::RationalIntegral coast_dist_, brake_dist_;
};

}  // namespace ttsep
