#include "inner/fastest_run.hpp"

// The seed's case (level, no limits): full power from rest, full brake to rest at x_n,
// switching where the two curves meet.
//
// Times on the power arc are not taken as power(0, v).time: near the top speed the speed at a
// given distance is only known to an ulp, and x(v) is so steep there (dx/dv ~ 1/(v_top - v))
// that an ulp in v is metres in x.  Instead, with dt - dx/v_top = v dv/(v_top q(v)) on a power
// arc (P - phi = (v_top - v) q),
//     t(x) = x / v_top + (1/v_top) int_0^{v(x)} u/q(u) du,
// whose second term is insensitive to v.  Likewise the switch position is taken from the brake
// side, X - brake(u, 0).distance, which is well conditioned in u.
//
// Graded and limited lines.  The line is cut into pieces of constant gradient a and constant cap
// V = min(V(x), v_max).  The brake envelope B(x) comes first, backwards from rest at x_n: on each
// piece B is the cap, then (towards the piece's end) the full-brake curve into the smaller of the
// two caps that meet at the end and the envelope beyond.  The run then goes forward from rest
// under the most traction, p = min(P, F v), never above B: it holds at the cap where it reaches
// it (unless the gradient is too steep to hold it), and it follows B from where it meets a brake
// curve (braking decelerates harder than traction at every speed, so they cross once).
//
// Each arc is autonomous on its piece, so everything is an integral in the speed.  Traction:
// dx/dv = v/n(v), dt/dv = 1/n(v), n(v) = min(P/v, F) - r(v) + a, strictly decreasing with at most
// one zero, the equilibrium speed V_e.  Near it dx/dv has a simple pole, taken out in closed form:
// v/n = c/(V_e - v) + h(v) with h written without the cancellation (P - phi_a = (V_e - v) q(v),
// or F + a - r = (V_e - v) m(v) on the force-limited branch), and, as on level track,
// t = x/V_e + int (V_e - v)/(V_e n(v)) dv, whose integrand has no pole.  The smooth remainders are
// integrated by Gauss-Kronrod quadrature (61 points: exact to rounding for these rational
// functions), split at the branch point v_c = P/F.  Brake arcs have the closed forms of the
// phase integrals with r0 shifted to r0 - a (which needs Q + r0 - a > 0: the brake can stop the
// train on the gradient).  Computed once per solve, so the quadrature's cost is acceptable here.

#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <cstdint>
#include <limits>

#include <algorithm>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <charconv>
#include <string>

#include "inner/rational_integrals.hpp"

namespace ttsep {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Root of an increasing f on [a, b] with f(a) < 0 < f(b), to adjacent doubles.
template <class F>
double increasing_root(const F& f, double a, double b, double fa, double fb) {
  std::uintmax_t max_iter = 200;
  const auto bracket = boost::math::tools::toms748_solve(
      f, a, b, fa, fb,
      boost::math::tools::eps_tolerance<double>(std::numeric_limits<double>::digits), max_iter);
  a = bracket.first;
  b = bracket.second;
  fa = f(a);
  fb = f(b);
  if (fa == 0.0) return a;
  if (fb == 0.0) return b;
  for (int i = 0; i < 64 && fa < 0.0 && fb > 0.0; ++i) {
    const double mid = 0.5 * (a + b);
    if (mid <= a || mid >= b) break;
    const double fm = f(mid);
    if (fm == 0.0) return mid;
    if (fm < 0.0) {
      a = mid;
      fa = fm;
    } else {
      b = mid;
      fb = fm;
    }
  }
  return std::abs(fa) <= std::abs(fb) ? a : b;
}

// increasing_root where rounding may have moved a bracket's end to the root's other side:
// then that end is the root to within the rounding.
template <class F>
double guarded_root(const F& f, double a, double b, double fa, double fb) {
  if (!(a < b) || fa >= 0.0) return a;
  if (fb <= 0.0) return b;
  return increasing_root(f, a, b, fa, fb);
}

FastestRun fastest_run_seed(const PhaseIntegrals& integrals, const Track& track) {
  FastestRun run;
  const auto& xs = track.signals_m;
  const std::size_t count = xs.size();
  const double vt = integrals.top_speed_mps();
  if (!track.validate().empty() || !(std::isfinite(vt) && vt > 0.0)) {
    run.status = FastestRunStatus::kInvalidInput;
    run.message = track.validate();
    if (run.message.empty()) run.message = "the train has no finite top speed";
    run.switch_position_m = run.switch_speed_mps = kNaN;
    run.signal_times_s.assign(count, kNaN);
    run.signal_speeds_mps.assign(count, kNaN);
    return run;
  }
  const double x0 = xs.front();
  const double length = xs.back() - x0;

  // Switch speed u: power(0,u).distance + brake(u,0).distance = X.
  auto excess = [&](double u) {
    return integrals.power(0.0, u).distance_m + integrals.brake(u, 0.0).distance_m - length;
  };
  double gap = vt / 1024.0;
  double hi = vt - gap;
  double f_hi = excess(hi);
  while (!(f_hi > 0.0)) {  // a very long track: the switch speed is extremely close to v_top
    gap /= 1024.0;
    const double next = vt - gap;
    if (!(next > hi && next < vt)) break;  // stays below the top speed, where power() is finite
    hi = next;
    f_hi = excess(hi);
  }
  const double u = f_hi > 0.0 ? increasing_root(excess, 0.0, hi, -length, f_hi) : hi;
  const double brake_length = integrals.brake(u, 0.0).distance_m;
  const double x_switch = length - brake_length;  // relative to x0

  const Train& train = integrals.train();
  const auto factor =
      detail::PowerFactor::make(train.r0_mps2, train.r1_per_s, train.r2_per_m, vt);
  const auto excess_time = detail::RationalIntegral::make(
      detail::Quadratic::make(factor.c2, factor.c1, factor.c0), 1.0, 0.0);
  // Time after departure at distance x (relative) on the power arc, speed v there.
  auto power_time = [&](double x, double v) { return (x + excess_time(0.0, v)) / vt; };
  const double t_switch = power_time(x_switch, u);

  run.switch_position_m = x0 + x_switch;
  run.switch_speed_mps = u;
  run.signal_times_s.resize(count);
  run.signal_speeds_mps.resize(count);
  for (std::size_t j = 0; j < count; ++j) {
    const double x = xs[j] - x0;
    double v, t;
    if (j == 0) {
      v = 0.0;
      t = 0.0;
    } else if (j + 1 == count) {
      v = 0.0;
      t = t_switch + integrals.brake(u, 0.0).time_s;
    } else if (x <= x_switch) {
      auto f = [&](double w) { return integrals.power(0.0, w).distance_m - x; };
      const double fu = f(u);
      v = fu > 0.0 ? increasing_root(f, 0.0, u, -x, fu) : u;
      t = power_time(x, v);
    } else {
      const double to_go = length - x;
      auto f = [&](double w) { return integrals.brake(w, 0.0).distance_m - to_go; };
      const double fu = f(u);
      v = fu > 0.0 ? increasing_root(f, 0.0, u, -to_go, fu) : u;
      t = t_switch + integrals.brake(u, v).time_s;
    }
    run.signal_speeds_mps[j] = v;
    run.signal_times_s[j] = t;
  }
  run.arcs.push_back({FastestArcKind::kTraction, x0, x0 + x_switch, 0.0, u, 0.0, t_switch, 0.0,
                      kInf});
  run.arcs.push_back({FastestArcKind::kBrake, x0 + x_switch, xs.back(), u, 0.0, t_switch,
                      run.signal_times_s.back(), 0.0, kInf});
  return run;
}


std::string format(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

// Signed int_lo^hi f, split at the branch point (the integrands have a kink there).
template <class F>
double integrate(const F& f, double lo, double hi, double split) {
  if (lo == hi) return 0.0;
  const bool swap = hi < lo;
  const double a = swap ? hi : lo, b = swap ? lo : hi;
  auto gk = [&](double x0, double x1) {
    if (x0 >= x1) return 0.0;
    return boost::math::quadrature::gauss_kronrod<double, 61>::integrate(f, x0, x1, 4, 1e-15);
  };
  const double r = (split > a && split < b) ? gk(a, split) + gk(split, b) : gk(a, b);
  return swap ? -r : r;
}

// The motion on one piece of constant gradient acceleration a.
class PieceDynamics {
 public:
  PieceDynamics(const Train& train, double a)
      : P_(train.power_w_per_kg),
        F_(train.force_limit_mps2),
        Q_(train.brake_mps2),
        r0_(train.r0_mps2),
        r1_(train.r1_per_s),
        r2_(train.r2_per_m),
        a_(a),
        v_c_(std::isfinite(train.force_limit_mps2) ? train.power_w_per_kg / train.force_limit_mps2
                                                   : 0.0) {
    find_equilibrium();
    if (can_brake()) {
      brake_q_ = detail::Quadratic::make(r2_, r1_, r0_ + Q_ - a_);
      brake_dist_ = detail::RationalIntegral::make(brake_q_, 1.0, 0.0);
    }
  }

  double accel() const { return a_; }
  // The brake decelerates the train at every speed (Q + r(v) - a > 0 for v >= 0).
  bool can_brake() const { return Q_ + r0_ - a_ > 0.0; }
  bool has_equilibrium() const { return has_eq_; }
  double equilibrium_mps() const { return v_eq_; }
  double resistance(double v) const { return r0_ + v * (r1_ + r2_ * v); }

  // n(v) = min(P/v, F) - r(v) + a: the traction's net acceleration.
  double net_traction(double v) const {
    if (v <= 0.0) return std::isfinite(F_) ? F_ - r0_ + a_ : kInf;
    const double p_over_v = v < v_c_ ? F_ : P_ / v;
    return p_over_v - resistance(v) + a_;
  }
  // The train can hold v with its traction and brake.
  bool can_hold(double v) const {
    return net_traction(v) >= 0.0 && a_ - resistance(v) <= Q_;
  }

  // int_{v0}^{v1} v/n(v) dv: the distance of a traction arc between two speeds.
  double traction_distance(double v0, double v1) const {
    if (v0 == v1) return 0.0;
    if (!has_eq_) return integrate([&](double u) { return u / net_traction(u); }, v0, v1, v_c_);
    const double pole = c_ * std::log1p((v1 - v0) / (v_eq_ - v1));
    return pole + integrate([&](double u) { return smooth_distance(u); }, v0, v1, v_c_);
  }
  // The same from v0 to the speed at the gap g = |V_e - v| on v0's side.
  double traction_distance_gap(double v0, double log_gap0, double log_gap) const {
    const double sigma = v_eq_ > v0 ? 1.0 : -1.0;
    const double v = v_eq_ - sigma * std::exp(log_gap);
    return c_ * (log_gap0 - log_gap) +
           integrate([&](double u) { return smooth_distance(u); }, v0, v, v_c_);
  }
  // Time of a traction arc of length dx from v0 to v1.
  double traction_time(double v0, double v1, double dx) const {
    if (!has_eq_) return integrate([&](double u) { return 1.0 / net_traction(u); }, v0, v1, v_c_);
    if (v0 == v1) return dx / v_eq_;
    return dx / v_eq_ + integrate([&](double u) { return excess_time(u); }, v0, v1, v_c_);
  }
  // The speed after a traction arc of length d from v0; NaN when the train stalls first.
  double traction_speed_after(double v0, double d) const {
    if (d <= 0.0) return v0;
    if (has_eq_) {
      if (v0 == v_eq_) return v0;
      const double sigma = v_eq_ > v0 ? 1.0 : -1.0;
      const double gap0 = std::abs(v_eq_ - v0);
      // Within a few ulps of V_e the speed is V_e to the precision a double holds.
      const double floor_gap = 4.0 * v_eq_ * std::numeric_limits<double>::epsilon();
      if (gap0 <= floor_gap) return v0;
      const double s_hi = std::log(gap0), s_lo = std::log(floor_gap);
      auto f = [&](double s) { return d - traction_distance_gap(v0, s_hi, s); };  // increasing
      const double f_lo = f(s_lo);
      if (f_lo >= 0.0) return v_eq_ - sigma * floor_gap;
      const double s = guarded_root(f, s_lo, s_hi, f_lo, d);
      return v_eq_ - sigma * std::exp(s);
    }
    // No equilibrium: traction cannot keep any speed, the train slows to a stall.
    const double to_stall = traction_distance(v0, 0.0);
    if (to_stall < d) return kNaN;
    auto f = [&](double v) { return d - traction_distance(v0, v); };  // increasing in v
    return guarded_root(f, 0.0, v0, d - to_stall, d);
  }

  // Full brake from v_hi down to v_lo: distance and time (v_lo <= v_hi).
  double brake_distance(double v_lo, double v_hi) const { return brake_dist_(v_lo, v_hi); }
  double brake_time(double v_lo, double v_hi) const {
    return v_hi < v_lo ? -brake_q_.reciprocal_integral(v_hi, v_lo)
                       : brake_q_.reciprocal_integral(v_lo, v_hi);
  }
  // The speed from which a full brake over distance d ends at v_end.
  double brake_speed_before(double v_end, double d) const {
    if (d <= 0.0) return v_end;
    auto f = [&](double v) { return brake_distance(v_end, v) - d; };  // increasing
    double hi = std::max(2.0 * v_end, 1.0);
    double f_hi = f(hi);
    while (f_hi <= 0.0 && hi < 1e15) {
      hi *= 2.0;
      f_hi = f(hi);
    }
    return guarded_root(f, v_end, hi, -d, f_hi);
  }

 private:
  void find_equilibrium() {
    const bool force = std::isfinite(F_);
    if (force && !(F_ - resistance(v_c_) + a_ > 0.0)) {
      // On the force-limited branch, if at all: r(V_e) = F + a.
      const double e = F_ + a_ - r0_;
      if (e > 0.0) {
        has_eq_ = true;
        on_power_branch_ = false;
        v_eq_ = 2.0 * e / (r1_ + std::sqrt(r1_ * r1_ + 4.0 * r2_ * e));
        m_eq_ = r1_ + 2.0 * r2_ * v_eq_;
        c_ = v_eq_ / m_eq_;
      }
      return;
    }
    // On the power branch: phi(V_e) - a V_e = P, the only positive root (one sign change).
    has_eq_ = true;
    on_power_branch_ = true;
    auto f = [&](double v) { return v * (resistance(v) - a_) - P_; };
    double hi = std::max(1.0, 2.0 * v_c_);
    double f_hi = f(hi);
    while (f_hi <= 0.0) {
      hi *= 2.0;
      f_hi = f(hi);
    }
    v_eq_ = increasing_root(f, 0.0, hi, -P_, f_hi);
    q1_ = r1_ + r2_ * v_eq_;
    q0_ = P_ / v_eq_;
    q_eq_ = (r2_ * v_eq_ + q1_) * v_eq_ + q0_;
    c_ = v_eq_ * v_eq_ / q_eq_;
  }
  // P - phi_a(u) = (V_e - u) q(u) and F + a - r(u) = (V_e - u) m(u).
  double q(double u) const { return (r2_ * u + q1_) * u + q0_; }
  double m(double u) const { return r1_ + r2_ * (u + v_eq_); }
  bool power_branch(double u) const { return !(u < v_c_); }
  // h(u) = u/n(u) - c/(V_e - u), without the cancellation on the pole's branch.
  double smooth_distance(double u) const {
    if (power_branch(u) == on_power_branch_) {
      if (on_power_branch_)
        return -(q_eq_ * (u + v_eq_) - v_eq_ * v_eq_ * (r2_ * (u + v_eq_) + q1_)) / (q(u) * q_eq_);
      return -(r1_ + r2_ * v_eq_) / (m(u) * m_eq_);
    }
    return u / net_traction(u) - c_ / (v_eq_ - u);
  }
  // (V_e - u) / (V_e n(u)).
  double excess_time(double u) const {
    if (power_branch(u) == on_power_branch_)
      return on_power_branch_ ? u / (v_eq_ * q(u)) : 1.0 / (v_eq_ * m(u));
    return (v_eq_ - u) / (v_eq_ * net_traction(u));
  }

  double P_, F_, Q_, r0_, r1_, r2_, a_, v_c_;
  bool has_eq_ = false, on_power_branch_ = true;
  double v_eq_ = kNaN, c_ = 0.0;
  double q1_ = 0.0, q0_ = 0.0, q_eq_ = 0.0, m_eq_ = 0.0;
  detail::Quadratic brake_q_;
  detail::RationalIntegral brake_dist_;
};

struct Piece {
  double x0_m, x1_m, cap_mps;
  PieceDynamics dyn;
};

FastestRun failed_run(std::size_t count, FastestRunStatus status, std::string message) {
  FastestRun run;
  run.status = status;
  run.message = std::move(message);
  run.switch_position_m = run.switch_speed_mps = kNaN;
  run.signal_times_s.assign(count, kNaN);
  run.signal_speeds_mps.assign(count, kNaN);
  return run;
}

FastestRun fastest_run_general(const Train& train, const Track& track) {
  const auto& xs = track.signals_m;
  const std::size_t count = xs.size();
  const double X = xs.back();
  auto infeasible = [&](const std::string& why) {
    return failed_run(count, FastestRunStatus::kInfeasible, why);
  };

  // Pieces of constant gradient and cap, adjacent equal ones merged.
  std::vector<double> cuts = {xs.front(), X};
  for (const auto& g : track.gradients) cuts.push_back(g.start_m);
  for (const auto& l : track.speed_limits) cuts.push_back(l.start_m);
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  std::vector<Piece> pieces;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    if (!(cuts[i] >= xs.front() && cuts[i + 1] <= X)) continue;
    const double a = train.gradient_accel_mps2(track.permille_at(cuts[i]));
    const double cap = std::min(track.speed_limit_mps_at(cuts[i]), train.max_speed_mps);
    if (!pieces.empty() && pieces.back().dyn.accel() == a && pieces.back().cap_mps == cap) {
      pieces.back().x1_m = cuts[i + 1];
      continue;
    }
    pieces.push_back({cuts[i], cuts[i + 1], cap, PieceDynamics(train, a)});
  }
  const std::size_t K = pieces.size();
  for (const Piece& p : pieces) {
    if (!p.dyn.can_brake())
      return infeasible("the brake Q = " + format(train.brake_mps2) +
                        " m/s^2 cannot stop the train on the gradient at x = " + format(p.x0_m) +
                        " m (gradient acceleration " + format(p.dyn.accel()) + " m/s^2)");
  }

  // The brake envelope, backwards: its value at each piece's end, where on the piece it leaves
  // the cap (brake_from), and its value at the piece's start.
  std::vector<double> b_end(K), b_start(K), brake_from(K);
  b_end[K - 1] = 0.0;
  for (std::size_t k = K; k-- > 0;) {
    const Piece& p = pieces[k];
    const double right = b_end[k];
    double from = p.x0_m, left;
    if (std::isfinite(p.cap_mps) && p.x1_m - p.dyn.brake_distance(right, p.cap_mps) > p.x0_m) {
      from = p.x1_m - p.dyn.brake_distance(right, p.cap_mps);
      left = p.cap_mps;
    } else {
      left = std::min(p.cap_mps, p.dyn.brake_speed_before(right, p.x1_m - p.x0_m));
    }
    brake_from[k] = from;
    b_start[k] = left;
    if (k > 0) b_end[k - 1] = std::min({pieces[k - 1].cap_mps, p.cap_mps, left});
  }

  FastestRun run;
  double t = 0.0, v = 0.0;
  auto push = [&](FastestArcKind kind, const Piece& p, double x0, double x1, double v0,
                  double v1) {
    if (!(x1 > x0)) return;
    double dt = 0.0;
    switch (kind) {
      case FastestArcKind::kTraction: dt = p.dyn.traction_time(v0, v1, x1 - x0); break;
      case FastestArcKind::kHold: dt = (x1 - x0) / v0; break;
      case FastestArcKind::kBrake: dt = p.dyn.brake_time(v1, v0); break;
    }
    run.arcs.push_back({kind, x0, x1, v0, v1, t, t + dt, p.dyn.accel(), p.cap_mps});
    t += dt;
  };
  auto stalls = [&](double x) {
    return infeasible("the train stalls under full traction before x = " + format(x) +
                      " m (too steep a gradient for its traction)");
  };
  auto cannot_hold = [&](const Piece& p) {
    return infeasible("the brake Q = " + format(train.brake_mps2) +
                      " m/s^2 cannot hold the speed cap " + format(p.cap_mps) +
                      " m/s on the gradient at x = " + format(p.x0_m) + " m");
  };

  for (std::size_t k = 0; k < K; ++k) {
    const Piece& p = pieces[k];
    const PieceDynamics& d = p.dyn;
    const double V = p.cap_mps;
    double xa = p.x0_m;
    if (v == 0.0 && !(d.net_traction(0.0) > 0.0))
      return infeasible("the train cannot start at x = " + format(xa) +
                        " m: its force limit does not overcome resistance and gradient");
    // The cap region [x0, brake_from]: traction, holding at the cap where it is reached.
    if (brake_from[k] > xa) {
      const double xb = brake_from[k];
      if (v >= V) {
        v = V;
        if (d.can_hold(V)) {
          push(FastestArcKind::kHold, p, xa, xb, V, V);
        } else if (d.net_traction(V) < 0.0) {  // steep uphill: traction slows the train
          const double v1 = d.traction_speed_after(V, xb - xa);
          if (std::isnan(v1)) return stalls(xb);
          push(FastestArcKind::kTraction, p, xa, xb, V, v1);
          v = v1;
        } else {
          return cannot_hold(p);
        }
      } else {
        const bool reaches = d.has_equilibrium() && v < d.equilibrium_mps() &&
                             d.equilibrium_mps() > V;
        const double to_cap = reaches ? d.traction_distance(v, V) : kInf;
        if (xa + to_cap < xb) {
          push(FastestArcKind::kTraction, p, xa, xa + to_cap, v, V);
          if (!d.can_hold(V)) return cannot_hold(p);
          push(FastestArcKind::kHold, p, xa + to_cap, xb, V, V);
          v = V;
        } else {
          const double v1 = std::min(d.traction_speed_after(v, xb - xa), V);
          if (std::isnan(v1)) return stalls(xb);
          push(FastestArcKind::kTraction, p, xa, xb, v, v1);
          v = v1;
        }
      }
      xa = xb;
    }
    // The brake region [brake_from, x1]: traction until it meets the brake curve into
    // (x1, b_end), then that curve.
    if (p.x1_m > xa) {
      const double xb = p.x1_m, ve = b_end[k];
      const double b_a = brake_from[k] > p.x0_m ? V : b_start[k];
      if (v >= b_a * (1.0 - 4.0 * std::numeric_limits<double>::epsilon())) {
        push(FastestArcKind::kBrake, p, xa, xb, b_a, ve);
        v = ve;
        continue;
      }
      const double vt = d.traction_speed_after(v, xb - xa);
      if (std::isnan(vt)) return stalls(xb);
      if (vt <= ve) {
        push(FastestArcKind::kTraction, p, xa, xb, v, vt);
        v = vt;
        continue;
      }
      double xm, um;
      if (d.has_equilibrium() && v < d.equilibrium_mps()) {
        // Accelerating: the meeting speed, where the traction curve's position catches the
        // brake curve's (one increasing in the speed, the other decreasing).
        auto f = [&](double u) {
          return (xa + d.traction_distance(v, u)) - (xb - d.brake_distance(ve, u));
        };
        um = guarded_root(f, v, vt, f(v), f(vt));
        xm = std::clamp(xb - d.brake_distance(ve, um), xa, xb);
      } else {
        // Slowing under traction (uphill): the meeting position.
        auto f = [&](double x) {
          return d.traction_speed_after(v, x - xa) - d.brake_speed_before(ve, xb - x);
        };
        xm = guarded_root(f, xa, xb, v - b_a, vt - ve);
        um = d.brake_speed_before(ve, xb - xm);
      }
      push(FastestArcKind::kTraction, p, xa, xm, v, um);
      push(FastestArcKind::kBrake, p, xm, xb, um, ve);
      v = ve;
    }
  }

  // Times and speeds at the signals, from the arc each is on.
  run.signal_times_s.assign(count, 0.0);
  run.signal_speeds_mps.assign(count, 0.0);
  std::size_t i = 0;
  for (std::size_t j = 1; j < count; ++j) {
    const double x = xs[j];
    while (i + 1 < run.arcs.size() && run.arcs[i].x_end_m < x) ++i;
    const FastestArc& arc = run.arcs[i];
    const PieceDynamics* d = nullptr;
    for (const Piece& p : pieces)
      if (p.x0_m <= arc.x_start_m && arc.x_start_m < p.x1_m) d = &p.dyn;
    double tj, vj;
    if (j + 1 == count || x >= arc.x_end_m) {
      tj = arc.t_end_s;
      vj = arc.v_end_mps;
    } else if (arc.kind == FastestArcKind::kHold) {
      vj = arc.v_start_mps;
      tj = arc.t_start_s + (x - arc.x_start_m) / vj;
    } else if (arc.kind == FastestArcKind::kTraction) {
      vj = d->traction_speed_after(arc.v_start_mps, x - arc.x_start_m);
      tj = arc.t_start_s + d->traction_time(arc.v_start_mps, vj, x - arc.x_start_m);
    } else {
      vj = d->brake_speed_before(arc.v_end_mps, arc.x_end_m - x);
      tj = arc.t_end_s - d->brake_time(arc.v_end_mps, vj);
    }
    run.signal_times_s[j] = tj;
    run.signal_speeds_mps[j] = vj;
  }
  run.signal_speeds_mps.back() = 0.0;
  std::size_t s = run.arcs.size() - 1;
  while (s > 0 && run.arcs[s - 1].kind == FastestArcKind::kBrake) --s;
  run.switch_position_m = run.arcs[s].x_start_m;
  run.switch_speed_mps = run.arcs[s].v_start_mps;
  return run;
}

}  // namespace

const char* to_string(FastestArcKind kind) {
  switch (kind) {
    case FastestArcKind::kTraction: return "traction";
    case FastestArcKind::kHold: return "hold";
    case FastestArcKind::kBrake: return "brake";
  }
  return "unknown";
}

const char* to_string(FastestRunStatus status) {
  switch (status) {
    case FastestRunStatus::kOk: return "ok";
    case FastestRunStatus::kInvalidInput: return "invalid_input";
    case FastestRunStatus::kInfeasible: return "infeasible";
  }
  return "unknown";
}

bool fastest_run_is_seed_case(const Train& train, const Track& track) {
  return track.is_level() && !track.has_speed_limits() &&
         train.force_limit_mps2 == kInf && !(train.max_speed_mps < train.top_speed_mps());
}

FastestRun fastest_run(const PhaseIntegrals& integrals, const Track& track) {
  const Train& train = integrals.train();
  // integrals' top speed, not train.top_speed_mps(): this is on the inner solver's path.
  if (track.is_level() && !track.has_speed_limits() && train.force_limit_mps2 == kInf &&
      !(train.max_speed_mps < integrals.top_speed_mps()))
    return fastest_run_seed(integrals, track);
  const std::size_t count = track.signals_m.size();
  if (std::string e = track.validate(); !e.empty())
    return failed_run(count, FastestRunStatus::kInvalidInput, e);
  if (std::string e = train.validate(); !e.empty())
    return failed_run(count, FastestRunStatus::kInvalidInput, e);
  return fastest_run_general(train, track);
}

}  // namespace ttsep
