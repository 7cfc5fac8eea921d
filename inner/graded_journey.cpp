#include "inner/graded_journey.hpp"

// The exact run on graded track without a binding window (docs/inner-solver.md "Graded
// track"). For a hold speed V the run is built forward segment by segment: full power from
// rest until v = V; hold V up to the coast point x_c; coast until alpha = 0 (the line of the
// segment reaches zero, v = mu / lambda); full brake to rest. x_c is the root of "the brake
// stops at x_n", and V the root of "the run takes the journey time" (decreasing in V). Both are
// bracketed one-dimensional roots of continuous monotone functions (TOMS 748), so no Newton
// system is needed; the closed forms are those of the level track with r0 replaced by r0 - a.
//
// The costate line L_k(v) = lambda_k v - mu has one mu = psi(V) on the whole run (t does not
// appear in the dynamics) and a lambda per segment: on the hold lambda_k = phi'(V) - a_k (the
// tangent of phi_a at V), and where an arc crosses a gradient change at speed u, alpha is
// continuous and lambda jumps by -(alpha / u) (a+ - a-) (docs/theory.md §6, from the jump of
// H at a state-independent discontinuity of the dynamics in x).

#include <algorithm>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <vector>

#include "inner/active_set.hpp"
#include "inner/phase_integrals.hpp"

namespace ttsep::detail {

namespace {

constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();
// The sign conditions of eta are checked on values of phi_a - L (W/kg); the tangency at the
// hold makes that 0 up to rounding of terms of size P, so a margin of 1e-9 P separates a
// rounding error (~1e-15 P) from a broken condition by six orders either way.
constexpr double kSignMargin = 1e-9;

struct Segment {
  double x0_m = 0.0, x1_m = 0.0;
  double permille = 0.0;
  double accel_mps2 = 0.0;  // a = Train::gradient_accel_mps2(permille)
  int integrals = 0;        // index into Line::integrals
};

struct Arc {
  PhaseKind kind = PhaseKind::kPower;
  int segment = 0;
  double x0_m = 0.0, x1_m = 0.0, v0_mps = 0.0, v1_mps = 0.0;
  double time_s = 0.0, energy = 0.0;
  double lambda = 0.0;  // the costate line's slope on a coast or brake arc (mu is psi(V))
};

// The line cut at every gradient change and every signal, with the closed forms per gradient.
struct Line {
  std::vector<Segment> segments;
  std::vector<PhaseIntegrals> integrals;
  const PhaseIntegrals& of(const Segment& s) const { return integrals[s.integrals]; }

  Line(const Train& train, const Track& track) {
    std::vector<double> cuts = track.signals_m;
    for (const GradientChange& g : track.gradients)
      if (g.start_m > track.signals_m.front() && g.start_m < track.signals_m.back())
        cuts.push_back(g.start_m);
    std::sort(cuts.begin(), cuts.end());
    cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
    std::map<double, int> by_accel;
    for (size_t i = 0; i + 1 < cuts.size(); ++i) {
      Segment s;
      s.x0_m = cuts[i];
      s.x1_m = cuts[i + 1];
      s.permille = track.permille_at(s.x0_m);
      s.accel_mps2 = train.gradient_accel_mps2(s.permille);
      auto [it, inserted] = by_accel.emplace(s.accel_mps2, static_cast<int>(integrals.size()));
      if (inserted) integrals.push_back(PhaseIntegrals::on_gradient(train, s.accel_mps2));
      s.integrals = it->second;
      segments.push_back(s);
    }
  }
};

// A root of f on [lo, hi] with f(lo), f(hi) of opposite signs (or one of them 0), to adjacent
// doubles; the end with the smaller |f|. nullopt when the signs do not bracket.
template <class F>
std::optional<double> root(const F& f, double lo, double hi, double f_lo, double f_hi) {
  if (f_lo == 0.0) return lo;
  if (f_hi == 0.0) return hi;
  if (hi < lo) {
    std::swap(lo, hi);
    std::swap(f_lo, f_hi);
  }
  if (!(std::isfinite(f_lo) && std::isfinite(f_hi)) || (f_lo < 0.0) == (f_hi < 0.0))
    return std::nullopt;
  std::uintmax_t max_iter = 200;
  try {
    const auto r = boost::math::tools::toms748_solve(
        f, lo, hi, f_lo, f_hi,
        boost::math::tools::eps_tolerance<double>(std::numeric_limits<double>::digits), max_iter);
    return std::abs(f(r.first)) <= std::abs(f(r.second)) ? r.first : r.second;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// The positive speed where r(v) = a on a segment (the coast's equilibrium), 0 where none.
double equilibrium_speed(const PhaseIntegrals& I) {
  const Train& t = I.train();  // shifted: resistance is r - a
  if (t.r0_mps2 >= 0.0) return 0.0;
  auto f = [&](double v) { return t.resistance(v); };
  double hi = 1.0;
  while (f(hi) <= 0.0) hi *= 2.0;
  return root(f, 0.0, hi, f(0.0), f(hi)).value_or(kNoValue);
}

// The run for one hold speed V.
class Run {
 public:
  Run(const Line& line, const Train& train, double v_hold) : line_(&line), train_(&train), V_(v_hold) {}

  // Power from rest to V; false when the line ends first.
  bool power() {
    power_.clear();
    double x = line_->segments.front().x0_m, v = 0.0;
    for (int k = 0; k < static_cast<int>(line_->segments.size()); ++k) {
      const Segment& s = line_->segments[k];
      if (x >= s.x1_m) continue;
      const PhaseIntegrals& I = line_->of(s);
      const double len = s.x1_m - x;
      const ArcIntegrals full = I.power(v, V_);
      if (full.distance_m <= len) {
        power_.push_back({PhaseKind::kPower, k, x, x + full.distance_m, v, V_, full.time_s, full.energy});
        x_power_end_ = x + full.distance_m;
        power_end_segment_ = k;
        return true;
      }
      auto g = [&](double w) { return I.power(v, w).distance_m - len; };
      const auto w = root(g, v, V_, -len, full.distance_m - len);
      if (!w) return false;
      const ArcIntegrals a = I.power(v, *w);
      power_.push_back({PhaseKind::kPower, k, x, s.x1_m, v, *w, a.time_s, a.energy});
      x = s.x1_m;
      v = *w;
    }
    return false;
  }
  double x_power_end_m() const { return x_power_end_; }

  // Hold from the end of the power to x_c, coast until alpha = 0, brake to rest. The result is
  // the stop position minus x_n (> 0 also when the coast passes x_n).
  double finish(double x_coast) {
    tail_.clear();
    brake_speed_ = kNoValue;
    const double x_end = line_->segments.back().x1_m;
    const int n_seg = static_cast<int>(line_->segments.size());
    int k = power_end_segment_;
    double x = x_power_end_;
    // Hold.
    while (x < x_coast) {
      const Segment& s = line_->segments[k];
      const double x1 = std::min(s.x1_m, x_coast);
      if (x1 > x) {
        const ArcIntegrals h = line_->of(s).hold(V_, x1 - x);
        tail_.push_back({PhaseKind::kHold, k, x, x1, V_, V_, h.time_s, h.energy});
      }
      x = x1;
      if (x >= s.x1_m && x < x_coast) ++k;
    }
    // The coast begins on the segment that starts at or contains x_c.
    while (k + 1 < n_seg && line_->segments[k].x1_m <= x) ++k;
    if (x >= x_end) return x_end - line_->segments.front().x0_m + 1.0;
    const double mu = train_->psi(V_);
    double lambda = train_->phi_slope(V_) - line_->segments[k].accel_mps2;
    lambda_coast_start_ = lambda;
    double v = V_;
    // Coast. alpha is carried across segments: where the speed has not moved (a coast that
    // begins at a gradient change) it is still V, and L / r_a is 0 / 0 at a hold speed equal to
    // a downhill's equilibrium speed.
    double alpha = V_;
    for (;; ++k) {
      if (k >= n_seg) return x_end - line_->segments.front().x0_m + 1.0;  // passed x_n
      const Segment& s = line_->segments[k];
      const PhaseIntegrals& I = line_->of(s);
      const double len = s.x1_m - x;
      const double r_in = I.train().resistance(v);
      std::optional<double> switch_speed;
      if (!(alpha > 0.0)) {
        switch_speed = v;
      } else if (lambda > 0.0 && r_in != 0.0) {
        const double u = mu / lambda;
        const double v_eq = equilibrium_speed(I);
        const bool reachable = r_in > 0.0 ? (u <= v && u > v_eq) : (u >= v && u < v_eq);
        if (reachable && I.coast(v, u).distance_m <= len) switch_speed = u;
      }
      if (switch_speed) {
        const ArcIntegrals c = I.coast(v, *switch_speed);
        if (c.distance_m > 0.0)
          tail_.push_back({PhaseKind::kCoast, k, x, x + c.distance_m, v, *switch_speed, c.time_s,
                           0.0, lambda});
        x += c.distance_m;
        v = *switch_speed;
        break;
      }
      double w = v;
      if (r_in != 0.0) {
        const double v_eq = equilibrium_speed(I);
        auto g = [&](double z) { return I.coast(v, z).distance_m - len; };
        // The far end of the bracket: towards the equilibrium speed (never reached) or rest.
        double far = v_eq, g_far = kNoValue;
        if (v_eq == 0.0 && r_in > 0.0) {
          g_far = g(0.0);
        } else {
          for (int i = 1; i <= 60; ++i) {
            far = v_eq + (v - v_eq) * std::ldexp(1.0, -i);
            g_far = g(far);
            if (g_far > 0.0) break;
          }
        }
        const auto z = root(g, far, v, g_far, -len);
        if (!z) return kNoValue;
        w = *z;
      }
      const ArcIntegrals c = I.coast(v, w);
      tail_.push_back({PhaseKind::kCoast, k, x, s.x1_m, v, w, r_in != 0.0 ? c.time_s : len / v,
                       0.0, lambda});
      if (w != v) alpha = (lambda * w - mu) / I.train().resistance(w);
      x = s.x1_m;
      v = w;
      if (k + 1 < n_seg) lambda -= alpha / w * (line_->segments[k + 1].accel_mps2 - s.accel_mps2);
    }
    brake_speed_ = v;
    // Brake: alpha = L / (Q + r_a).
    for (;; ++k) {
      const Segment& s = line_->segments[k];
      const PhaseIntegrals& I = line_->of(s);
      const double len = s.x1_m - x;
      const ArcIntegrals full = I.brake(v, 0.0);
      if (full.distance_m <= len || k + 1 == n_seg) {
        tail_.push_back({PhaseKind::kBrake, k, x, std::min(x + full.distance_m, s.x1_m), v, 0.0,
                         full.time_s, 0.0, lambda});
        return x + full.distance_m - x_end;
      }
      auto g = [&](double z) { return I.brake(v, z).distance_m - len; };
      const auto w = root(g, 0.0, v, full.distance_m - len, -len);
      if (!w) return kNoValue;
      const ArcIntegrals b = I.brake(v, *w);
      tail_.push_back({PhaseKind::kBrake, k, x, s.x1_m, v, *w, b.time_s, 0.0, lambda});
      const double alpha_b = (lambda * *w - mu) / (train_->brake_mps2 + I.train().resistance(*w));
      lambda -= alpha_b / *w * (line_->segments[k + 1].accel_mps2 - s.accel_mps2);
      x = s.x1_m;
      v = *w;
    }
  }

  double time_s() const {
    double t = 0.0;
    for (const Arc& a : power_) t += a.time_s;
    for (const Arc& a : tail_) t += a.time_s;
    return t;
  }
  std::vector<Arc> arcs() const {
    std::vector<Arc> all = power_;
    all.insert(all.end(), tail_.begin(), tail_.end());
    return all;
  }
  double brake_speed_mps() const { return brake_speed_; }
  double lambda_coast_start() const { return lambda_coast_start_; }

 private:
  const Line* line_;
  const Train* train_;
  double V_;
  std::vector<Arc> power_, tail_;
  double x_power_end_ = 0.0;
  int power_end_segment_ = 0;
  double brake_speed_ = kNoValue;
  double lambda_coast_start_ = kNoValue;
};

enum class RunStatus { kOk, kNoHold, kFailed };

struct RunResult {
  RunStatus status = RunStatus::kFailed;
  double x_coast_m = kNoValue;
  double time_s = kNoValue;
};

// The run at V whose brake stops at x_n.
RunResult run_at(const Line& line, Run& run) {
  RunResult out;
  if (!run.power()) {
    out.status = RunStatus::kNoHold;
    return out;
  }
  const double x_end = line.segments.back().x1_m;
  const double x_p = run.x_power_end_m();
  auto f = [&](double xc) { return run.finish(xc); };
  const double f_lo = f(x_p);
  if (!(f_lo < 0.0)) {
    out.status = std::isnan(f_lo) ? RunStatus::kFailed : RunStatus::kNoHold;
    return out;
  }
  const auto xc = root(f, x_p, x_end, f_lo, f(x_end));
  if (!xc) return out;
  const double miss = run.finish(*xc);
  if (!(std::abs(miss) <= 1e-9 * (x_end - line.segments.front().x0_m))) return out;
  out.status = RunStatus::kOk;
  out.x_coast_m = *xc;
  out.time_s = run.time_s();
  return out;
}

std::string fmt(double v, int precision = 6) {
  std::ostringstream o;
  o.precision(precision);
  o << v;
  return o.str();
}

// min and max of g(v) = phi_a(v) - (lambda v - mu) on [lo, hi] (a cubic: the ends and the
// roots of g' in between).
std::pair<double, double> gap_range(const Train& shifted, double lambda, double mu, double lo,
                                    double hi) {
  if (lo > hi) std::swap(lo, hi);
  auto g = [&](double v) { return shifted.phi(v) - (lambda * v - mu); };
  double mn = std::min(g(lo), g(hi)), mx = std::max(g(lo), g(hi));
  // g' = 3 r2 v^2 + 2 r1 v + (r0 - lambda).
  const double A = 3.0 * shifted.r2_per_m, B = 2.0 * shifted.r1_per_s, C = shifted.r0_mps2 - lambda;
  std::vector<double> crit;
  if (A == 0.0) {
    if (B != 0.0) crit.push_back(-C / B);
  } else {
    const double disc = B * B - 4.0 * A * C;
    if (disc >= 0.0) {
      const double s = std::sqrt(disc);
      crit.push_back((-B - s) / (2.0 * A));
      crit.push_back((-B + s) / (2.0 * A));
    }
  }
  for (double v : crit) {
    if (v > lo && v < hi) {
      mn = std::min(mn, g(v));
      mx = std::max(mx, g(v));
    }
  }
  return {mn, mx};
}

}  // namespace

Strategy solve_graded_journey(const SingleTrainSolver::Options& options, const Train& train,
                              const Track& track, const TimeWindows& windows) {
  const int n = track.n_sections();
  const Line line(train, track);
  const double P = train.power_w_per_kg;
  const double T = windows.arrive_s - windows.depart_s;
  const std::string refuse_tail = "; the exact solver does not yet solve it (`ttsep reference` does)";

  // The brake must stop the train on every downhill.
  for (const Segment& s : line.segments) {
    if (!(train.brake_mps2 + train.r0_mps2 - s.accel_mps2 > 0.0))
      return failed(SolveStatus::kInvalidInput,
                    "track.gradient: the downhill of " + fmt(s.permille) + " per mille from x = " +
                        fmt(s.x0_m) + " m is steeper than the brake can hold (train.brake = " +
                        fmt(train.brake_mps2) + " m/s^2)");
  }
  // The hold at V is possible on every segment for V in (v_lo, v_hi): above the downhills'
  // equilibrium speeds (r(V) > a) and below the uphills' top speeds (phi_a(V) < P).
  double v_lo = 0.0, v_hi = std::numeric_limits<double>::infinity();
  const Segment *steep_down = nullptr, *steep_up = nullptr;
  for (const Segment& s : line.segments) {
    const PhaseIntegrals& I = line.of(s);
    const double eq = equilibrium_speed(I);
    if (eq > v_lo) {
      v_lo = eq;
      steep_down = &s;
    }
    if (I.top_speed_mps() < v_hi) {
      v_hi = I.top_speed_mps();
      steep_up = &s;
    }
  }
  if (!(v_lo < v_hi) || std::isnan(v_lo))
    return failed(SolveStatus::kInvalidInput,
                  "track.gradient: no hold speed is non-steep on the whole line (the downhill from "
                  "x = " + fmt(steep_down ? steep_down->x0_m : 0.0) + " m and the uphill from x = " +
                      fmt(steep_up ? steep_up->x0_m : 0.0) +
                      " m): steep sections are not yet solved exactly (`ttsep reference` does)");

  // Bisection in V (T(V) decreasing; a V without a hold counts as too fast) down to adjacent
  // doubles.
  Run run(line, train, 0.0);
  // A hold speed within 1e-6 of a limit is refused as steep: there the coast's costate
  // L / r_a is 0 / 0 to rounding, and the answer is not certifiable.
  constexpr double kSteepMargin = 1e-6;
  double lo = v_lo * (1.0 + kSteepMargin), hi = v_hi * (1.0 - kSteepMargin);
  v_lo = lo;
  v_hi = hi;
  // T(V) >= T: lo moves up (slower than needed); T(V) < T or no hold: hi moves down.
  bool any_slow = false, any_fast = false, no_hold_hi = false;
  double t_lo = kNoValue;
  for (int it = 0; it < 200; ++it) {
    const double V = 0.5 * (lo + hi);
    if (!(V > lo && V < hi)) break;
    run = Run(line, train, V);
    const RunResult r = run_at(line, run);
    if (r.status == RunStatus::kFailed)
      return failed(SolveStatus::kNotConverged,
                    "graded track: the run at the hold speed " + fmt(V, 17) + " m/s did not close");
    if (r.status == RunStatus::kNoHold || r.time_s < T) {
      hi = V;
      no_hold_hi = r.status == RunStatus::kNoHold;
      any_fast = any_fast || r.status == RunStatus::kOk;
    } else {
      lo = V;
      t_lo = r.time_s;
      any_slow = true;
    }
  }
  const std::string too_short =
      "windows.arrive_s: the journey time " + fmt(T) +
      " s is too short for a run with a hold on this graded line (power would meet coast, or "
      "the journey is faster than the fastest run)" + refuse_tail;
  if (!any_slow && !any_fast) return failed(SolveStatus::kInvalidInput, too_short);
  if (!any_slow) {
    // Even the lowest non-steep hold speed arrives early: the run needs a slower hold, which
    // coasting on the steepest downhill would exceed.
    return failed(SolveStatus::kInvalidInput,
                  "track.gradient: the downhill of " +
                      fmt(steep_down ? steep_down->permille : 0.0) + " per mille from x = " +
                      fmt(steep_down ? steep_down->x0_m : 0.0) + " m is steep for the journey time " +
                      fmt(T) + " s (its hold speed is below " + fmt(v_lo) +
                      " m/s, where coasting there accelerates): steep sections are not yet solved "
                      "exactly (`ttsep reference` does)");
  }
  if (no_hold_hi && t_lo - T > options.residual_tolerance * T + 1e-9)
    return failed(SolveStatus::kInvalidInput, too_short);
  if (!any_fast && !no_hold_hi) {
    // Even a hold speed just below the steepest uphill's top speed arrives late.
    return failed(SolveStatus::kInvalidInput,
                  "track.gradient: the uphill of " + fmt(steep_up ? steep_up->permille : 0.0) +
                      " per mille from x = " + fmt(steep_up ? steep_up->x0_m : 0.0) +
                      " m is steep for the journey time " + fmt(T) +
                      " s (its hold speed is above " + fmt(v_hi) +
                      " m/s, which full power cannot hold there): steep sections are not yet "
                      "solved exactly (`ttsep reference` does)");
  }
  // Of the two adjacent hold speeds, the one whose time is nearer T.
  double V = lo;
  run = Run(line, train, V);
  RunResult r = run_at(line, run);
  {
    Run other(line, train, hi);
    const RunResult rh = run_at(line, other);
    if (rh.status == RunStatus::kOk && std::abs(rh.time_s - T) < std::abs(r.time_s - T)) {
      V = hi;
      run = Run(line, train, V);
      r = run_at(line, run);
    }
  }
  if (r.status != RunStatus::kOk || !(std::abs(r.time_s - T) <= options.residual_tolerance * T + 1e-9))
    return failed(SolveStatus::kNotConverged,
                  "graded track: the hold speed's run misses the journey time by " +
                      fmt(r.time_s - T) + " s");

  // Pontryagin's conditions on every arc (docs/theory.md §2.2 with phi_a, §6).
  const std::vector<Arc> arcs = run.arcs();
  const double mu = train.psi(V);
  const double tol = kSignMargin * P;
  auto broken = [&](const std::string& what, const Arc& a) {
    return failed(SolveStatus::kNotConverged,
                  "graded track: " + what + " on the " + to_string(a.kind) + " arc from x = " +
                      fmt(a.x0_m) + " m (hold speed " + fmt(V) + " m/s)");
  };
  // The line on each power arc, back from the hold: the tangent on the power's last segment.
  {
    int last = -1;
    for (size_t i = 0; i < arcs.size(); ++i)
      if (arcs[i].kind == PhaseKind::kPower) last = static_cast<int>(i);
    double lambda = last >= 0 ? train.phi_slope(V) - line.segments[arcs[last].segment].accel_mps2 : 0.0;
    for (int i = last; i >= 0; --i) {
      const Arc& a = arcs[i];
      const Train& sh = line.of(line.segments[a.segment]).train();
      if (gap_range(sh, lambda, mu, a.v0_mps, a.v1_mps).first < -tol)
        return broken("eta < 0 (power where the line is above phi_a)", a);
      if (i > 0) {
        const double u = a.v0_mps;  // the speed at the gradient change before this arc
        const double alpha = u * (P - (lambda * u - mu)) / (P - sh.phi(u));
        lambda += alpha / u * (line.segments[a.segment].accel_mps2 -
                               line.segments[arcs[i - 1].segment].accel_mps2);
      }
    }
  }
  // Coast and brake on the lines the run carried across the gradient changes.
  for (const Arc& a : arcs) {
    if (a.kind != PhaseKind::kCoast && a.kind != PhaseKind::kBrake) continue;
    const Train& sh = line.of(line.segments[a.segment]).train();
    const double lambda = a.lambda;
    const double L0 = lambda * a.v0_mps - mu, L1 = lambda * a.v1_mps - mu;
    if (a.kind == PhaseKind::kCoast) {
      const auto [gmin, gmax] = gap_range(sh, lambda, mu, a.v0_mps, a.v1_mps);
      const bool resisting = sh.resistance(0.5 * (a.v0_mps + a.v1_mps)) > 0.0;
      // alpha = L / r_a in [0, v]: L >= 0 and L <= phi_a where r_a > 0, both reversed where not.
      const bool ok = resisting ? (std::min(L0, L1) >= -tol && gmin >= -tol)
                                : (std::max(L0, L1) <= tol && gmax <= tol);
      if (!ok) return broken("eta outside [-1, 0]", a);
    } else if (std::max(L0, L1) > tol) {
      return broken("eta > -1 (brake where the line is above zero)", a);
    }
  }

  // The strategy.
  Strategy st;
  st.signal_times_s.assign(n + 1, kNoValue);
  st.signal_speeds_mps.assign(n + 1, kNoValue);
  st.signal_times_s[0] = windows.depart_s;
  st.signal_speeds_mps[0] = 0.0;
  double t = windows.depart_s, energy = 0.0, hold_length = 0.0;
  int next = 1;
  for (const Arc& a : arcs) {
    Phase ph;
    ph.kind = a.kind;
    ph.x_start_m = a.x0_m;
    ph.x_end_m = a.x1_m;
    ph.v_start_mps = a.v0_mps;
    ph.v_end_mps = a.v1_mps;
    ph.t_start_s = t;
    t += a.time_s;
    ph.t_end_s = t;
    ph.energy = a.energy;
    energy += a.energy;
    if (a.kind == PhaseKind::kHold) hold_length += a.x1_m - a.x0_m;
    st.phases.push_back(ph);
    while (next < n && a.x1_m >= track.signals_m[next]) {
      if (a.x1_m == track.signals_m[next] || a.kind == PhaseKind::kHold) {
        // Phases end at every segment end, so a signal is the end of one.
        const double frac = a.kind == PhaseKind::kHold
                                ? (track.signals_m[next] - a.x0_m) / (a.x1_m - a.x0_m)
                                : 1.0;
        st.signal_times_s[next] = ph.t_start_s + frac * a.time_s;
        st.signal_speeds_mps[next] = a.kind == PhaseKind::kHold ? V : a.v1_mps;
      }
      ++next;
    }
  }
  st.phases.back().x_end_m = track.signals_m.back();
  st.signal_times_s[n] = windows.arrive_s;
  st.signal_speeds_mps[n] = 0.0;
  for (int j = 1; j < n; ++j) {
    if (std::isnan(st.signal_times_s[j]))
      return failed(SolveStatus::kNotConverged, "graded track: signal " + std::to_string(j) + " not passed");
    const double tj = st.signal_times_s[j];
    const bool late = windows.has_latest(j) && tj > windows.latest_s[j] + options.window_tolerance_s;
    const bool early = windows.has_earliest(j) && tj < windows.earliest_s[j] - options.window_tolerance_s;
    if (late || early)
      return failed(SolveStatus::kInvalidInput,
                    std::string("windows.") + (late ? "latest_s[" : "earliest_s[") +
                        std::to_string(j) + "] = " + fmt(late ? windows.latest_s[j] : windows.earliest_s[j], 10) +
                        ": binds on graded track (the train alone passes at " + fmt(tj, 10) +
                        " s); binding windows on graded track are not yet solved exactly "
                        "(`ttsep reference` solves them)");
  }
  st.status = SolveStatus::kOptimal;
  st.energy = energy;
  st.hold_speeds_mps.assign(n, V);
  st.brake_speed_mps = run.brake_speed_mps();
  st.d_energy_d_earliest.assign(n + 1, 0.0);
  st.d_energy_d_latest.assign(n + 1, 0.0);
  st.d_energy_d_depart = mu;
  st.d_energy_d_arrive = -mu;
  Block b;
  b.first_section = 0;
  b.last_section = n - 1;
  b.lambda = run.lambda_coast_start();
  b.mu = mu;
  b.has_hold = true;
  b.shape = "tangent";
  b.hold_speed_mps = V;
  b.hold_length_m = hold_length;
  st.blocks.push_back(b);
  st.message = "graded track: power, hold, coast, brake with one hold speed on " +
               std::to_string(line.segments.size()) + " segments";
  return st;
}

}  // namespace ttsep::detail
