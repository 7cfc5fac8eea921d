#pragma once
// Independent check of a strategy: integrate its controls forward in time with an adaptive
// Runge-Kutta (Boost.Odeint), not with the solver's closed forms. The state is kinetic
// energy per unit mass e = v^2/2, so that starting from rest is not singular:
//   de/dt = p - q v - v r(v) + a(x) v,  dx/dt = v,  dJ/dt = p
// (a: the gradient's acceleration, docs/real-lines.md).
// Each phase applies its control from its start position until its end position (found on
// the dense output by bisection); signal times are read the same way.

#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <vector>

#include "inner/strategy.hpp"
#include "inner/track.hpp"
#include "inner/train.hpp"

namespace ttsep::testing {

struct ForwardResult {
  std::vector<double> signal_times_s;  // absolute, x_0..x_n
  double stop_position_m = 0.0;        // where the speed reaches zero in the final brake
  double stop_time_s = 0.0;
  double energy = 0.0;
  bool ok = true;
};

inline ForwardResult integrate_forward(const Train& train, const Track& track,
                                       const Strategy& s, double depart_s) {
  namespace odeint = boost::numeric::odeint;
  using State = std::array<double, 3>;  // e, x, J
  ForwardResult out;
  const int n = track.n_sections();
  out.signal_times_s.assign(n + 1, std::nan(""));
  out.signal_times_s[0] = depart_s;
  State y{0.0, track.signals_m[0], 0.0};
  double t = depart_s;
  int next_signal = 1;
  size_t last_moving = 0;
  for (size_t k = 0; k < s.phases.size(); ++k) {
    if (s.phases[k].kind != PhaseKind::kWait && s.phases[k].x_end_m > s.phases[k].x_start_m)
      last_moving = k;
  }
  for (size_t k = 0; k < s.phases.size(); ++k) {
    const Phase& ph = s.phases[k];
    if (ph.kind == PhaseKind::kWait) {
      t += ph.t_end_s - ph.t_start_s;
      if (k > last_moving) out.stop_time_s = t;
      continue;
    }
    if (ph.x_end_m <= ph.x_start_m) continue;
    // The last motion (a brake, or a coast to rest before a wait) runs until the train stops.
    const bool last = k == last_moving;
    // The gradient's acceleration a (0 on level track): constant over a phase, because the
    // graded solver ends a phase at every gradient change. A hold at V then needs phi(V) - a V.
    const double a = track.is_level() ? 0.0 : train.gradient_accel_mps2(track.permille_at(ph.x_start_m));
    const double hold_power = train.phi(ph.v_start_mps) - a * ph.v_start_mps;
    auto rhs = [&](const State& st, State& d, double) {
      const double v = std::sqrt(2.0 * std::max(st[0], 0.0));
      double p = 0.0, q = 0.0;
      switch (ph.kind) {
        // Full traction is min(P, F v) (the force limit; without one, F = inf gives P).
        case PhaseKind::kPower:
          p = train.force_limit_mps2 * v < train.power_w_per_kg ? train.force_limit_mps2 * v
                                                                : train.power_w_per_kg;
          break;
        // A hold on a downhill steep at its speed (phi(V) - a V < 0) is held by the brake (a
        // braking hold at a speed limit), with no traction.
        case PhaseKind::kHold:
          if (hold_power >= 0.0)
            p = hold_power;
          else
            q = -hold_power / ph.v_start_mps;
          break;
        case PhaseKind::kCoast: break;
        case PhaseKind::kBrake: q = train.brake_mps2; break;
        case PhaseKind::kWait: break;
      }
      d[0] = p - q * v - train.phi(v) + a * v;
      d[1] = v;
      d[2] = p;
    };
    if (ph.kind == PhaseKind::kPower && y[0] == 0.0 && std::isfinite(train.force_limit_mps2)) {
      // From rest at the force limit de/dt = (F - r(0) + a) v vanishes at e = 0 (the ODE in e
      // does not leave rest); the first millisecond in closed form: dv/dt = F - r(0) + a (its
      // error, of order r1 F dt^2, is below 1e-9 m/s).
      const double acc = train.force_limit_mps2 - train.resistance(0.0) + a, dt0 = 1e-3;
      const double dx = 0.5 * acc * dt0 * dt0;
      y = {0.5 * acc * acc * dt0 * dt0, y[1] + dx, y[2] + train.force_limit_mps2 * dx};
      t += dt0;
    }
    auto stepper = odeint::make_dense_output(1e-13, 1e-13, odeint::runge_kutta_dopri5<State>());
    stepper.initialize(y, t, 0.05);
    // The brake of the last phase runs until the train stops; every other phase until x_end.
    auto done = [&](const State& st) { return last ? st[0] <= 0.0 : st[1] >= ph.x_end_m; };
    int guard = 0;
    while (true) {
      if (++guard > 2000000) {
        out.ok = false;
        return out;
      }
      auto [t0, t1] = stepper.do_step(rhs);
      State y1 = stepper.current_state();
      // Read off any signal crossed in this step.
      while (next_signal < n && y1[1] >= track.signals_m[next_signal] &&
             track.signals_m[next_signal] <= ph.x_end_m + 1e-9) {
        double lo = t0, hi = t1;
        State m;
        for (int it = 0; it < 200 && hi - lo > 1e-13 * std::max(1.0, std::abs(hi)); ++it) {
          const double mid = 0.5 * (lo + hi);
          stepper.calc_state(mid, m);
          (m[1] < track.signals_m[next_signal] ? lo : hi) = mid;
        }
        out.signal_times_s[next_signal] = 0.5 * (lo + hi);
        ++next_signal;
      }
      if (done(y1)) {
        double lo = t0, hi = t1;
        State m;
        for (int it = 0; it < 200 && hi - lo > 1e-13 * std::max(1.0, std::abs(hi)); ++it) {
          const double mid = 0.5 * (lo + hi);
          stepper.calc_state(mid, m);
          (done(m) ? hi : lo) = mid;
        }
        t = hi;
        stepper.calc_state(hi, y);
        break;
      }
    }
    if (last) {
      out.stop_position_m = y[1];
      out.stop_time_s = t;
    }
  }
  out.signal_times_s[n] = out.stop_time_s;
  out.energy = y[2];
  return out;
}

}  // namespace ttsep::testing
