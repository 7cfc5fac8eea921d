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
#include <Eigen/Dense>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <vector>

#include "inner/active_set.hpp"
#include "inner/fastest_run.hpp"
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
  double lambda = 0.0;  // the costate line's slope on the arc (mu is psi(V))
  bool force = false;   // full traction at the force limit, p = F v (below P / F)
  double mu = kNoValue;  // a pinned run's block mu (NaN: the run's one mu, psi(V))
  // A hold at a speed cap on a segment steep at it: the brake keeps the speed (q = a - r(W)),
  // no traction energy (docs/inner-solver.md "Graded track", "a braking hold at a limit").
  bool braking = false;
};

// The line cut at every gradient change and every signal, with the closed forms per gradient.
// Full traction at the force limit on a constant gradient: v dv/dx = F - (r(v) - a), so
// dx = v dv / (F - r_a), dt = dv / (F - r_a): the brake's forms with Q = -F. Their denominator
// q = r_a - F is negative from rest up to the force equilibrium speed (q's positive root, where
// F no longer outgrows the resistance), the partial-fraction form of rational_integrals.hpp.
struct ForceArcForms {
  detail::RationalIntegral dist;  // int v / q
  double equilibrium_mps = 0.0;   // the positive root of q
  ArcIntegrals operator()(double force_mps2, double v0, double v1) const {
    const double t = v1 < v0 ? dist.q.reciprocal_integral(v1, v0) : -dist.q.reciprocal_integral(v0, v1);
    const double x = -dist(v0, v1);
    return {x, t, force_mps2 * x};
  }
};

double equilibrium_speed(const PhaseIntegrals& I);

struct Line {
  std::vector<Segment> segments;
  std::vector<PhaseIntegrals> integrals;
  std::vector<double> coast_equilibrium;  // parallel to integrals: equilibrium_speed (a root) once
  double equilibrium_of(const Segment& s) const { return coast_equilibrium[s.integrals]; }
  std::vector<ForceArcForms> force;  // parallel to integrals; empty without a force limit
  const PhaseIntegrals& of(const Segment& s) const { return integrals[s.integrals]; }
  const ForceArcForms& force_of(const Segment& s) const { return force[s.integrals]; }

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
      if (inserted) {
        integrals.push_back(PhaseIntegrals::on_gradient(train, s.accel_mps2));
        coast_equilibrium.push_back(equilibrium_speed(integrals.back()));
        const double F = train.force_limit_mps2;
        if (std::isfinite(F)) {
          const Train& sh = integrals.back().train();
          ForceArcForms f;
          const auto q = detail::Quadratic::make(sh.r2_per_m, sh.r1_per_s, sh.r0_mps2 - F);
          f.dist = detail::RationalIntegral::make(q, 1.0, 0.0);
          f.equilibrium_mps = q.partial ? q.rho_plus : kNoValue;
          force.push_back(f);
        }
      }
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
  // TOMS748 ends on points it evaluated (or lo, hi): the last few values are kept, so that the
  // choice of the end does not evaluate f there again (f is a whole arc or run: most of a root's
  // cost is its evaluations). Recorded values are f's own, so the choice is unchanged.
  constexpr int kKept = 8;
  double kept_x[kKept], kept_f[kKept];
  int n_kept = 0;
  auto g = [&](double x) {
    const double y = f(x);
    kept_x[n_kept % kKept] = x;
    kept_f[n_kept % kKept] = y;
    ++n_kept;
    return y;
  };
  auto value_at = [&](double x) {
    if (x == lo) return f_lo;
    if (x == hi) return f_hi;
    for (int i = std::min(n_kept, kKept) - 1; i >= 0; --i)
      if (kept_x[i] == x) return kept_f[i];
    return f(x);
  };
  try {
    const auto r = boost::math::tools::toms748_solve(
        g, lo, hi, f_lo, f_hi,
        boost::math::tools::eps_tolerance<double>(std::numeric_limits<double>::digits), max_iter);
    return std::abs(value_at(r.first)) <= std::abs(value_at(r.second)) ? r.first : r.second;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// A sign change of F below x_start, where F(x_start) = f_start is defined but F may be undefined
// (nullopt) further back: back from x_start by doubling steps down to x_floor; where F turns
// undefined, bisect (at most max_bisections times) towards the last point where it is defined.
// found is false when no sign change lies in what was searched.
struct BackBracket {
  double x_in, f_in;                        // the side of x_start
  double x_out = kNoValue, f_out = kNoValue;  // the other sign
  double x_undefined = kNoValue;  // where no sign change was found: the nearest undefined point
  bool found() const { return !std::isnan(x_out); }
};

template <class F>
BackBracket bracket_backwards(const F& f_at, double x_start, double f_start, double x_floor,
                              int max_bisections) {
  BackBracket b{x_start, f_start};
  for (double d = 1.0;; d *= 2.0) {
    const double x_a = std::max(x_start - d, x_floor);
    const auto f = f_at(x_a);
    if (f && (*f < 0.0) != (b.f_in < 0.0)) {
      b.x_out = x_a;
      b.f_out = *f;
      return b;
    }
    if (!f) {
      double bad = x_a;
      b.x_undefined = bad;
      for (int i = 0; i < max_bisections && !b.found(); ++i) {
        const double mid = 0.5 * (b.x_in + bad);
        const auto fm = f_at(mid);
        if (!fm) {
          bad = mid;
          b.x_undefined = bad;
        } else if ((*fm < 0.0) != (b.f_in < 0.0)) {
          b.x_out = mid;
          b.f_out = *fm;
        } else {
          b.x_in = mid;
          b.f_in = *fm;
        }
      }
      return b;
    }
    b.x_in = x_a;
    b.f_in = *f;
    if (x_a <= x_floor) return b;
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

std::string fmt(double v, int precision = 6) {
  std::ostringstream o;
  o.precision(precision);
  o << v;
  return o.str();
}

enum class RunStatus { kOk, kNoHold, kUnsupported, kFailed };

// An interruption of the hold at a steep stretch: a coast (steep downhill) or full power (steep
// uphill) from x_a, where the speed is V, to x_b beyond the stretch, where it is V again and
// alpha = V (the hold resumes with its tangent line). A coast still above V where the next steep
// stretch begins crosses that one too (one coast across several stretches, alpha and lambda
// carried across every change), until the speed is V again on a segment that is not steep.
struct Interruption {
  PhaseKind kind = PhaseKind::kCoast;
  double x_a_m = 0.0, x_b_m = 0.0;
  int stretch_first = 0, stretch_last = 0;  // its (first) steep stretch
  int crossed_last = 0;  // the last steep segment the arc crosses before x_b (>= stretch_last)
  double x_free_m = 0.0;  // where the hold before it resumed (the earliest x_a)
  std::vector<Arc> arcs;
  // A hold at a cap W < V on [cap_x0, cap_x1) instead of a steep stretch: coast (then brake) from
  // x_a to W at cap_x0, hold W, full power from cap_x1 to V at x_b.
  bool at_cap = false;
  double cap_x0_m = 0.0, cap_x1_m = 0.0, cap_mps = 0.0;
  // A coast that reaches a cap W >= V from below on a segment steep at W (a steep downhill under
  // a speed limit): it ends at x = cap_entry_m (v = W) with alpha = cap_alpha_in there, the brake
  // holds W to the end of the stretch steep at W, and a coast from there returns to V (or, held
  // at the line's highest cap, the hold at W resumes there). `capped` marks it; the residual of
  // such a coast is alpha at its end, which the hold at W needs to be 0 (its entry inside a
  // segment); where alpha > 0 at every entry the coast just touches W (touch: the hold at W has
  // zero length, and alpha jumps up there).
  bool capped = false, touch = false;
  double cap_entry_m = 0.0, cap_alpha_in = 0.0;
  // How far the coast is from the first one that reaches a cap: capped, the length of the
  // braking hold (the end of the stretch steep at W minus cap_entry_m, >= 0); else its highest
  // speed minus the cap there (< 0; NaN where it does not speed up under a cap). Continuous in
  // x_a across the first coast that touches the cap, where it is 0.
  double cap_margin = kNoValue;
  int cap_segment = 0;
  // A coast that enters a limit drop from above (Run::brake_into_drop): it switches to the full
  // brake where alpha = 0 on the full brake's curve back from (x1, W), so that the speed is W
  // exactly where the lower limit W begins (cap_entry_m = x1); alpha on the brake at x1 (<= 0) is
  // brake_alpha_m, which the costate's jump there (the limit's atom) must not lower.
  bool brake_entry = false;
  double brake_alpha_m = kNoValue;
};

// The full brake's speeds back from (x1, W) where a cap W begins below the cap before it (a
// limit drop): v_b at the segment starts before x1 (xs descending from x1, vs rising from W),
// until the curve passes the cap before the drop (its last point then where it meets it).
struct BrakeCurve {
  double x1_m = 0.0, limit_mps = 0.0;
  std::vector<double> xs, vs;
};

// A stretch of constant speed cap: the lower of the track's limit and the train's maximum speed
// on [x0, x1) (the cap is +inf where neither limits the speed).
struct CapStretch {
  double x0_m = 0.0, x1_m = 0.0, limit_mps = 0.0;
};

// The caps along the line, adjacent stretches of one value merged.
std::vector<CapStretch> cap_stretches(const Train& train, const Track& track) {
  std::vector<CapStretch> out;
  const double x_begin = track.signals_m.front(), x_end = track.signals_m.back();
  auto add = [&](double x0, double x1, double w) {
    x0 = std::max(x0, x_begin);
    x1 = std::min(x1, x_end);
    if (!(x1 > x0)) return;
    w = std::min(w, train.max_speed_mps);
    if (!out.empty() && out.back().limit_mps == w && out.back().x1_m == x0)
      out.back().x1_m = x1;
    else
      out.push_back({x0, x1, w});
  };
  const auto& L = track.speed_limits;
  if (L.empty() || L.front().start_m > x_begin)
    add(x_begin, L.empty() ? x_end : L.front().start_m, std::numeric_limits<double>::infinity());
  for (size_t i = 0; i < L.size(); ++i)
    add(L[i].start_m, i + 1 < L.size() ? L[i + 1].start_m : x_end, L[i].limit_mps);
  return out;
}

// The run for one hold speed V.
class Run {
 public:
  Run(const Line& line, const Train& train, double v_hold)
      : line_(&line), train_(&train), V_(v_hold), mu_(train.psi(v_hold)) {}
  // With the line's caps: a stretch whose cap W is below V after the power from rest is held at
  // W, entered by a coast (and brake) from the hold at V and left by full power back to V.
  Run(const Line& line, const Train& train, double v_hold, const std::vector<CapStretch>* caps)
      : Run(line, train, v_hold) {
    caps_ = caps;
  }
  // Held at the line's highest cap W = v_held below the speed whose psi is mu (the price of time
  // is then free, mu > psi(W)): the hold's line is not the tangent of phi_a at W but the line
  // through phi_a(W) with slope (phi_a(W) + mu) / W (alpha = W where a coast or power arc leaves
  // or joins the hold: the Hamiltonian is continuous at such a junction inside a segment).
  Run(const Line& line, const Train& train, double v_held, double mu,
      const std::vector<CapStretch>* caps)
      : Run(line, train, v_held, caps) {
    mu_ = mu;
    capped_ = true;
  }
  // The line's slope on the hold at V_ on segment k.
  double hold_lambda(const Segment& s) const {
    if (!capped_) return train_->phi_slope(V_) - s.accel_mps2;
    return (line_->of(s).train().phi(V_) + mu_) / V_;
  }

  // Where the hold at V cannot be kept: coasting accelerates (r(V) <= a) or full power cannot
  // hold it (phi_a(V) >= P).
  bool steep_down(const Segment& s) const { return !(line_->of(s).train().resistance(V_) > 0.0); }
  bool steep_up(const Segment& s) const { return !(line_->of(s).train().phi(V_) < traction(V_)); }
  // The most traction at v: min(P, F v).
  double traction(double v) const {
    return std::min(train_->power_w_per_kg, train_->force_limit_mps2 * v);
  }
  // P / F: below it the force limit binds (0 without one).
  double force_speed() const { return train_->power_w_per_kg / train_->force_limit_mps2; }
  bool steep(const Segment& s) const { return steep_down(s) || steep_up(s); }

  // Power from rest to V, then the interruptions of the hold at the steep stretches after it.
  RunStatus prepare() {
    power_.clear();
    uncut_power_.clear();
    interruptions_.clear();
    coast_limit_ = line_->segments.back().x1_m;
    const int n_seg = static_cast<int>(line_->segments.size());
    double x = line_->segments.front().x0_m, v = 0.0;
    bool reached = false;
    const double v_force = force_speed();  // below it the force limit binds
    for (int k = 0; k < n_seg && !reached; ++k) {
      const Segment& s = line_->segments[k];
      const PhaseIntegrals& I = line_->of(s);
      // At the force limit up to min(P / F, V), then at full power.
      if (v < v_force) {
        const ForceArcForms& f = line_->force_of(s);
        const double F = train_->force_limit_mps2;
        const double target = std::min(v_force, V_);
        if (!(f.equilibrium_mps > target)) {
          message_ = "the force limit cannot accelerate the train past " +
                     fmt(f.equilibrium_mps) + " m/s on the segment from x = " + fmt(s.x0_m) + " m";
          return RunStatus::kUnsupported;
        }
        const double len = s.x1_m - x;
        const ArcIntegrals full = f(F, v, target);
        if (full.distance_m <= len) {
          power_.push_back({PhaseKind::kPower, k, x, x + full.distance_m, v, target, full.time_s,
                            full.energy, 0.0, true});
          x += full.distance_m;
          v = target;
          if (v == V_) {
            x_power_end_ = x;
            power_end_segment_ = k;
            reached = true;
            break;
          }
        } else {
          auto g = [&](double z) { return f(F, v, z).distance_m - len; };
          const auto w = root(g, v, target, -len, full.distance_m - len);
          if (!w) return RunStatus::kFailed;
          const ArcIntegrals a = f(F, v, *w);
          power_.push_back({PhaseKind::kPower, k, x, s.x1_m, v, *w, a.time_s, a.energy, 0.0, true});
          x = s.x1_m;
          v = *w;
          continue;
        }
      }
      if (I.top_speed_mps() < v_force) {
        message_ = "the force limit binds on full power on the steep uphill from x = " + fmt(s.x0_m) + " m";
        return RunStatus::kUnsupported;
      }
      const double len = s.x1_m - x;
      if (V_ < I.top_speed_mps() && v < V_) {
        const ArcIntegrals full = I.power(v, V_);
        if (full.distance_m <= len) {
          power_.push_back({PhaseKind::kPower, k, x, x + full.distance_m, v, V_, full.time_s,
                            full.energy});
          x_power_end_ = x + full.distance_m;
          power_end_segment_ = k;
          reached = true;
          break;
        }
      }
      const auto w = arc_end_speed(I, PhaseKind::kPower, v, len, line_->equilibrium_of(s));
      if (!w) return RunStatus::kFailed;
      const ArcIntegrals a = I.power(v, *w);
      power_.push_back({PhaseKind::kPower, k, x, s.x1_m, v, *w, a.time_s, a.energy});
      x = s.x1_m;
      v = *w;
    }
    if (!reached) return RunStatus::kNoHold;
    set_power_lines(hold_lambda(line_->segments[power_end_segment_]));
    if (steep_up(line_->segments[power_end_segment_])) {
      message_ = "the power from rest ends on a segment steep at the hold speed (x = " +
                 fmt(line_->segments[power_end_segment_].x0_m) + " m)";
      return RunStatus::kUnsupported;
    }
    if (caps_) {
      const RunStatus st = cap_power_from_rest();
      if (st != RunStatus::kOk) return st;
    }
    // The steep stretches after the power, each interrupted.
    double x_free = x_power_end_;  // the hold resumes here
    auto seg = [&](int k) -> const Segment& { return line_->segments[k]; };
    // The stretch of adjacent steep segments from k0 (all downhill or all uphill at V).
    auto group = [&](int k0, int& last) {
      const bool down = steep_down(seg(k0));
      for (last = k0; last + 1 < n_seg && steep(seg(last + 1)); ++last) {
        if (steep_down(seg(last + 1)) != down) {
          message_ = "a steep downhill next to a steep uphill at x = " + fmt(seg(last + 1).x0_m) + " m";
          return false;
        }
      }
      return true;
    };
    auto commit = [&](Interruption& in) {
      if (in.x_a_m < x_power_end_) {
        uncut_power_ = power_;
        uncut_power_end_ = {x_power_end_, static_cast<double>(power_end_segment_)};
        cut_power(in.x_a_m);
      }
      x_free = in.x_b_m;
      interruptions_.push_back(in);
    };
    // A steep downhill where the power ends is interrupted from a point of the power arc.
    for (int k = power_end_segment_ + (steep_down(seg(power_end_segment_)) ? 0 : 1); k < n_seg;) {
      if (!steep(seg(k))) {
        ++k;
        continue;
      }
      int last = k;
      if (!group(k, last)) return RunStatus::kUnsupported;
      if (held_cap(seg(k).x0_m, seg(last).x1_m) != nullptr) {
        // Inside a cap below V that add_caps() holds: the train is at W there, not at V (a
        // stretch steep at W is crossed by a dip and a braking hold, hold_zone()).
        k = last + 1;
        continue;
      }
      if (last + 1 >= n_seg) {
        // The hold cannot resume before x_n: the final coast must begin before the stretch.
        coast_limit_ = seg(k).x0_m;
        break;
      }
      Interruption in;
      in.kind = steep_down(seg(k)) ? PhaseKind::kCoast : PhaseKind::kPower;
      in.stretch_first = k;
      in.stretch_last = last;
      in.x_free_m = x_free;
      RunStatus st = interrupt(in, x_free);
      if (st != RunStatus::kOk && power_capped_ && interruptions_.empty()) {
        // The coast (or power) before it would have to begin on the power after the limit the
        // power from rest holds: not yet a solved shape.
        message_ = "track.speed_limit: the limit of " + fmt(capped_power_w_) + " m/s from x = " +
                   fmt(capped_power_x0_) + " m: the steep " + (in.kind == PhaseKind::kCoast ? "downhill" : "uphill") +
                   " from x = " + fmt(seg(k).x0_m) +
                   " m needs an interruption that begins on the power after the hold at the limit (a hold at "
                   "the limit, not yet solved here)";
        return RunStatus::kUnsupported;
      }
      const std::string first_message = message_;
      // Where the hold cannot resume between two steep downhills, one coast crosses both: the
      // coast before this one crosses this stretch too where this one would have to begin
      // before the previous one resumes; otherwise this one crosses the next stretch. The
      // coast then returns to V (alpha = V) only after the last stretch it crosses.
      bool final_coast = false;
      for (int tries = 0; st == RunStatus::kUnsupported && in.kind == PhaseKind::kCoast && tries < n_seg; ++tries) {
        if (blocked_by_previous_ && !interruptions_.empty() &&
            interruptions_.back().kind == PhaseKind::kCoast) {
          Interruption prev = interruptions_.back();
          interruptions_.pop_back();
          if (interruptions_.empty() && !uncut_power_.empty()) {
            power_ = uncut_power_;
            x_power_end_ = uncut_power_end_.first;
            power_end_segment_ = static_cast<int>(uncut_power_end_.second);
            uncut_power_.clear();
            set_power_lines(hold_lambda(seg(power_end_segment_)));
          }
          prev.stretch_last = in.stretch_last;
          in = prev;
        } else {
          int k2 = in.stretch_last + 1;
          while (k2 < n_seg && !steep(seg(k2))) ++k2;
          int last2 = k2;
          // No steep stretch after it (or only one that ends at x_n): the hold does not resume
          // before x_n, and the final coast begins before this stretch and crosses the rest.
          if (k2 >= n_seg) {
            final_coast = true;
            break;
          }
          if (!steep_down(seg(k2)) || !group(k2, last2)) break;
          if (last2 + 1 >= n_seg) {
            final_coast = true;
            break;
          }
          in.stretch_last = last2;
        }
        x_free = in.x_free_m;
        st = interrupt(in, x_free);
      }
      if (final_coast) {
        coast_limit_ = seg(in.stretch_first).x0_m;
        break;
      }
      if (st != RunStatus::kOk) {
        message_ = first_message;
        return st;
      }
      if (in.x_b_m <= seg(in.stretch_last).x0_m) {
        // Merged for a later stretch, the coast that keeps a cap resumes the hold before it (and
        // the stretch's own coast would have to begin before that): no progress, refused.
        message_ = first_message + "; the coast before it that keeps the speed limits resumes the hold at x = " +
                   fmt(in.x_b_m) + " m, before it (not yet solved here)";
        return RunStatus::kUnsupported;
      }
      commit(in);
      k = in.crossed_last + 1;
    }
    x_free_ = x_free;
    if (caps_) coast_into_zones();
    if (caps_) {
      const RunStatus st = add_caps();
      if (st != RunStatus::kOk) return st;
    }
    return RunStatus::kOk;
  }
  // The earliest point of the final coast: after the power and every interruption.
  double x_free_m() const { return x_free_; }
  // The latest: x_n, or the start of a steep stretch the hold cannot resume after.
  double coast_limit_m() const { return coast_limit_; }
  // The final coast begins before the last interruption instead (it coasts, or powers, through
  // that stretch and never resumes the hold).
  void drop_last_interruption() {
    const Interruption& in = interruptions_.back();
    if (in.at_cap) {
      // The final coast begins before the cap (and passes it below W, or the certificate
      // refuses the run as exceeding it).
      interruptions_.pop_back();
      x_free_ = interruptions_.empty() ? x_power_end_ : interruptions_.back().x_b_m;
      return;
    }
    coast_limit_ = line_->segments[in.stretch_first].x0_m;
    if (interruptions_.size() == 1 && !uncut_power_.empty()) {
      power_ = uncut_power_;
      x_power_end_ = uncut_power_end_.first;
      power_end_segment_ = static_cast<int>(uncut_power_end_.second);
      uncut_power_.clear();
    }
    interruptions_.pop_back();
    x_free_ = interruptions_.empty() ? x_power_end_ : interruptions_.back().x_b_m;
  }
  bool interrupted() const { return !interruptions_.empty(); }
  double x_power_end_m() const { return x_power_end_; }
  const std::vector<Arc>& power_arcs() const { return power_; }
  // The second block of a pinned run: the arcs before its hold (the first block and the
  // junction through the pin) are `head`, the hold at V begins at x_hold and nothing is steep
  // after it (the caller checked), so finish() holds from x_hold.
  void start_hold_at(std::vector<Arc> head, double x_hold) {
    power_ = std::move(head);
    interruptions_.clear();
    uncut_power_.clear();
    x_power_end_ = x_free_ = x_hold;
    coast_limit_ = line_->segments.back().x1_m;
    power_end_segment_ = segment_from(x_hold);
  }
  const std::string& message() const { return message_; }
  const std::vector<Interruption>& interruptions() const { return interruptions_; }

  // A pinned block's hold at V from x_hold (after start_hold_at, or on a Run without power from
  // rest) to x_stop (its pin, or x_n), interrupted at every steep stretch in between as
  // prepare() interrupts the unpinned hold: a coast or full power from the hold back to V with
  // alpha = V, resuming before x_stop. A stretch that reaches x_stop, or that no interruption
  // resumes from before x_stop, ends the block's holds: coast_limit_m() is its start (the
  // junction through the pin, or the final coast, begins before it and crosses it). Additive
  // (pinsteep): prepare() and interrupt() are unchanged.
  RunStatus interrupt_block(double x_hold, double x_stop) {
    interruptions_.clear();
    coast_limit_ = x_stop;
    x_free_ = x_hold;
    const int n_seg = static_cast<int>(line_->segments.size());
    auto seg = [&](int k) -> const Segment& { return line_->segments[k]; };
    int k = segment_from(x_hold);
    if (steep(seg(k))) {
      message_ = "the hold at " + fmt(V_) + " m/s after a pin begins on a segment steep at it (x = " +
                 fmt(seg(k).x0_m) + " m)";
      return RunStatus::kUnsupported;
    }
    double x_free = x_hold;
    while (k < n_seg && seg(k).x0_m < x_stop) {
      if (!steep(seg(k))) {
        ++k;
        continue;
      }
      const bool down = steep_down(seg(k));
      int last = k;
      while (last + 1 < n_seg && seg(last + 1).x0_m < x_stop && steep(seg(last + 1))) {
        if (steep_down(seg(last + 1)) != down) {
          message_ = "a steep downhill next to a steep uphill at x = " + fmt(seg(last + 1).x0_m) + " m";
          return RunStatus::kUnsupported;
        }
        ++last;
      }
      if (!(seg(last).x1_m < x_stop)) {
        coast_limit_ = seg(k).x0_m;
        break;
      }
      Interruption in;
      in.kind = down ? PhaseKind::kCoast : PhaseKind::kPower;
      in.stretch_first = k;
      in.stretch_last = last;
      in.x_free_m = x_free;
      const RunStatus st = interrupt_before(in, x_free, x_stop);
      if (st != RunStatus::kOk) return st;
      x_free = in.x_b_m;
      interruptions_.push_back(in);
      k = in.crossed_last + 1;
    }
    x_free_ = x_free;
    return RunStatus::kOk;
  }

  // After interrupt_block(x_hold, x_stop): the caps below V on the block's hold, each held as
  // add_caps() holds one on the unpinned hold (coast, then brake, to W at the cap's start, hold
  // W, full power back to V before x_stop), with the block's mu = psi(V). Only the caps that end
  // before x_stop are seen: one that reaches a pin is the pinned run's (its junction may leave the
  // hold at W, approach_cap), and a cap the block does not reach at V (on the junction's arc) is
  // left to the certificate.
  RunStatus interrupt_block_at_caps(const std::vector<CapStretch>& caps, double x_stop) {
    block_caps_.clear();
    for (const CapStretch& c : caps) {
      if (!(c.x0_m < x_stop)) break;
      if (c.x1_m <= x_stop) block_caps_.push_back(c);
    }
    const std::vector<CapStretch>* before = caps_;
    caps_ = &block_caps_;
    const RunStatus st = add_caps();
    caps_ = before;
    return st;
  }

  // The coast (then brake) from the hold at V to the cap W < V at x_cap, beginning at or after
  // x_lo: its arcs (mu = psi(V)) and x_a, as add_caps() approaches a cap, but the hold at W after
  // it is the caller's (a cap that reaches a pin: the junction leaves the hold at W). false with
  // message() where no coast point after x_lo reaches W at x_cap.
  bool approach_cap(double x_cap, double W, double x_lo, Interruption& in) {
    const std::string where = "track.speed_limit: the limit of " + fmt(W) + " m/s from x = " + fmt(x_cap) + " m";
    if (!(x_lo < x_cap) || !(W < V_)) {
      message_ = where + ": the hold at " + fmt(V_) + " m/s does not reach it (a hold at the limit, not yet solved here)";
      return false;
    }
    std::vector<Arc> arcs;
    auto F = [&](double x_a) { return approach_residual(arcs, x_a, x_cap, W); };
    const auto f0 = F(x_cap);
    const BackBracket br = f0 && *f0 > 0.0 ? bracket_backwards(F, x_cap, *f0, x_lo, 60) : BackBracket{x_cap, kNoValue};
    auto Fv = [&](double x_a) { return F(x_a).value_or(kNoValue); };
    const auto x_a = br.found() ? root(Fv, br.x_out, br.x_in, br.f_out, br.f_in) : std::nullopt;
    const auto f_root = x_a ? F(*x_a) : std::nullopt;
    if (!f_root || !(std::abs(*f_root) <= 1e-6) || arcs.empty()) {
      message_ = where + ": the coast from the hold at " + fmt(V_) +
                 " m/s cannot reach it at the limit after x = " + fmt(x_lo) + " m (a hold at the limit, not yet solved here)";
      return false;
    }
    arcs.back().x1_m = x_cap;  // W exactly where the cap begins (the root's rounding)
    in = Interruption{};
    in.at_cap = true;
    in.kind = PhaseKind::kCoast;
    in.x_a_m = *x_a;
    in.x_b_m = in.cap_x0_m = x_cap;
    in.cap_mps = W;
    in.arcs = std::move(arcs);
    return true;
  }

  // Hold (with its interruptions) from the end of the power to x_c >= x_free_m(), coast until
  // alpha = 0, brake to rest. The result is the stop position minus x_n (> 0 also when the coast
  // passes x_n).
  double finish(double x_coast) {
    tail_.clear();
    brake_speed_ = kNoValue;
    const double x_end = line_->segments.back().x1_m;
    const int n_seg = static_cast<int>(line_->segments.size());
    double x = x_power_end_;
    for (const Interruption& in : interruptions_) {
      hold(x, in.x_a_m);
      tail_.insert(tail_.end(), in.arcs.begin(), in.arcs.end());
      x = in.x_b_m;
    }
    hold(x, x_coast);
    x = std::max(x, x_coast);
    if (x >= x_end) return x_end - line_->segments.front().x0_m + 1.0;
    int k = segment_from(x);
    const double mu = mu_;
    double lambda = hold_lambda(line_->segments[k]);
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
        const double v_eq = line_->equilibrium_of(s);
        const bool reachable = r_in > 0.0 ? (u <= v && u > v_eq) : (u >= v && u < v_eq);
        if (reachable && I.coast(v, u).distance_m <= len) switch_speed = u;
      }
      if (caps_ && final_caps_ && alpha > 0.0 && r_in < 0.0) {
        // The final coast meets a cap from below on a downhill steep at it before its line
        // reaches zero: the braking hold there and the tail after it; where that
        // does not close, the coast goes on as before (the certificate refuses a run that
        // passes the cap).
        double W = cap_on(x, s.x1_m);
        if (std::isnan(W)) W = cap_met_inside(I, x, s.x1_m, v);
        if (std::isfinite(W) && v < W && I.train().resistance(W) < 0.0 && !(switch_speed && *switch_speed <= W) &&
            I.coast(v, W).distance_m <= len) {
          final_caps_met_ = true;
          const size_t n_tail = tail_.size();
          const double r = final_coast_into_cap(k, x, v, lambda, W);
          if (!std::isnan(r)) return r;
          tail_.resize(n_tail);
        }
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
        const auto z = arc_end_speed(I, PhaseKind::kCoast, v, len, line_->equilibrium_of(s));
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

  // ---- Speed limits in the final coast (docs/inner-solver.md "Graded track", "the final
  // coast into a limit") ----
  //
  // The final coast from x_c meets a cap W from below at p on a downhill steep at W (segment k,
  // from (x, v) with line lambda): the brake holds W from p (alpha = 0 at p, H continuous at the
  // entry inside a segment) to the end of the stretch steep at W, and from there the tail has no
  // free parameter: each piece begins where a constraint arc ends (a gradient change, where alpha
  // may jump up) and is a coast then a full brake whose switch (alpha = 0, v = mu / lambda) is
  // fixed by where it must end: at rest at x_n, or, where that would pass a lower cap ahead, at
  // that cap's speed exactly where it begins (the costate may jump there), followed by the braking
  // hold at it on a downhill steep at it. The run's residual is then alpha at p (scaled by 1 s to
  // the stop residual's metres: continuous and increasing in x_c, a coast begun too late has
  // alpha > 0 where it reaches W). NaN where the tail does not close.
  double final_coast_into_cap(int k, double x, double v, double lambda, double W) {
    const int n_seg = static_cast<int>(line_->segments.size());
    const Segment& s = line_->segments[k];
    const PhaseIntegrals& I = line_->of(s);
    const ArcIntegrals c = I.coast(v, W);
    const double p = x + c.distance_m;
    if (c.distance_m > 0.0) tail_.push_back({PhaseKind::kCoast, k, x, p, v, W, c.time_s, 0.0, lambda});
    const double alpha_p = (lambda * W - mu_) / I.train().resistance(W);
    double xx = p, vv = W;
    int kk = k;
    for (int piece = 0; piece < 8; ++piece) {
      // The braking hold at vv from xx to the end of the stretch steep at it (one cap).
      const double e = braking_hold_end(kk, xx, vv);
      if (!(e < line_->segments.back().x1_m)) return kNoValue;
      for (; kk < n_seg && line_->segments[kk].x0_m < e; ++kk) {
        const Segment& sj = line_->segments[kk];
        const double e_j = std::min(sj.x1_m, e);
        if (!(cap_on(std::max(xx, sj.x0_m), e_j) == vv) || !(line_->of(sj).train().resistance(vv) < 0.0) ||
            !(train_->brake_mps2 + line_->of(sj).train().resistance(vv) >= 0.0))
          return kNoValue;
        if (e_j > xx) tail_.push_back({PhaseKind::kHold, kk, xx, e_j, vv, vv, (e_j - xx) / vv, 0.0, mu_ / vv, false, kNoValue, true});
        xx = std::max(xx, e_j);
        if (sj.x1_m > e) break;
      }
      kk = segment_from(xx);
      // To rest at x_n, unless that passes a lower cap ahead.
      std::vector<Arc> arcs;
      if (!coast_brake_to(arcs, xx, vv, 0.0, line_->segments.back().x1_m)) return kNoValue;
      // (A cap beginning after xx: where it passes the one it starts in as well, the brake to the
      // next lower one's start is the remedy, checked below.)
      const CapStretch* passed = first_cap_passed(arcs, xx);
      if (passed == nullptr && first_cap_passed(arcs) == nullptr) {
        tail_.insert(tail_.end(), arcs.begin(), arcs.end());
        for (const Arc& a : arcs)
          if (a.kind == PhaseKind::kBrake) {
            brake_speed_ = a.v0_mps;
            break;
          }
        return alpha_p * 1.0;
      }
      // To the lower cap's speed where it begins, then its braking hold.
      if (passed == nullptr) return kNoValue;
      const double Wc = passed->limit_mps, xc = passed->x0_m;
      if (!(Wc < vv) || !(xc > xx)) return kNoValue;
      if (!coast_brake_to(arcs, xx, vv, Wc, xc)) return kNoValue;
      if (first_cap_passed(arcs) != nullptr) return kNoValue;
      tail_.insert(tail_.end(), arcs.begin(), arcs.end());
      xx = xc;
      vv = Wc;
      kk = segment_from(xc);
      if (!(line_->of(line_->segments[kk]).train().resistance(vv) < 0.0)) return kNoValue;
    }
    return kNoValue;
  }

  // A coast from (x0, v0) then a full brake to speed v_end exactly at x_target (v_end = 0: at rest
  // there), the switch x_u its root (the end moves forward with x_u); the lines from alpha = 0 at
  // the switch (lambda = mu / u), carried back over the coast and forward over the brake (alpha
  // continuous at every gradient change). false where no switch closes it (the brake from x0 ends
  // after x_target, or the coast alone ends before it).
  bool coast_brake_to(std::vector<Arc>& arcs, double x0, double v0, double v_end, double x_target) const {
    const int n_seg = static_cast<int>(line_->segments.size());
    const double Q = train_->brake_mps2;
    // Where the speed is v_end along the coast to x_u and the brake after it; nullopt where the
    // coast stops or passes x_n first.
    auto end_of = [&](double x_u, std::vector<Arc>* out) -> std::optional<double> {
      if (out) out->clear();
      double x = x0, v = v0;
      int k = segment_from(x0);
      for (; k < n_seg; ++k) {
        const Segment& s = line_->segments[k];
        const PhaseIntegrals& I = line_->of(s);
        const double e = std::min(s.x1_m, x_u);
        if (!(e > x)) {
          if (x_u <= s.x1_m) break;
          continue;
        }
        if (v_end > 0.0 && I.train().resistance(v) > 0.0 && v > v_end) {
          const ArcIntegrals cw = I.coast(v, v_end);
          if (x + cw.distance_m <= e) {
            if (out) out->push_back({PhaseKind::kCoast, k, x, x + cw.distance_m, v, v_end, cw.time_s, 0.0, 0.0});
            return x + cw.distance_m;
          }
        }
        double w = v;
        if (I.train().resistance(v) != 0.0) {
          const auto z = arc_end_speed(I, PhaseKind::kCoast, v, e - x, line_->equilibrium_of(s));
          if (!z) return std::nullopt;
          w = *z;
        }
        const ArcIntegrals a = I.coast(v, w);
        if (out) out->push_back({PhaseKind::kCoast, k, x, e, v, w, w != v ? a.time_s : (e - x) / v, 0.0, 0.0});
        x = e;
        v = w;
        if (x_u <= s.x1_m) break;
      }
      if (k >= n_seg) return std::nullopt;
      for (; k < n_seg; ++k) {
        const Segment& s = line_->segments[k];
        const PhaseIntegrals& I = line_->of(s);
        const double len = s.x1_m - x;
        if (!(len > 0.0) && k + 1 < n_seg) continue;
        const ArcIntegrals full = I.brake(v, v_end);
        if (full.distance_m <= len || k + 1 == n_seg) {
          if (out) out->push_back({PhaseKind::kBrake, k, x, std::min(x + full.distance_m, s.x1_m), v, v_end, full.time_s, 0.0, 0.0});
          return x + full.distance_m;
        }
        auto g = [&](double z) { return I.brake(v, z).distance_m - len; };
        const auto w = root(g, v_end, v, full.distance_m - len, -len);
        if (!w) return std::nullopt;
        const ArcIntegrals b = I.brake(v, *w);
        if (out) out->push_back({PhaseKind::kBrake, k, x, s.x1_m, v, *w, b.time_s, 0.0, 0.0});
        x = s.x1_m;
        v = *w;
      }
      return std::nullopt;
    };
    auto F = [&](double x_u) { return end_of(x_u, nullptr).value_or(kNoValue) - x_target; };
    const double f_lo = F(x0);
    if (!(f_lo <= 0.0)) return false;
    // The latest switch: x_target (the coast alone must end after it).
    const double f_hi = F(x_target);
    if (!(f_hi >= 0.0)) return false;
    const auto x_u = root(F, x0, x_target, f_lo, f_hi);
    if (!x_u) return false;
    const auto end = end_of(*x_u, &arcs);
    if (!end || !(std::abs(*end - x_target) <= 1e-9 * std::max(1.0, x_target))) return false;
    // The switch: the first brake arc's start.
    int i_b = 0;
    while (i_b < static_cast<int>(arcs.size()) && arcs[i_b].kind != PhaseKind::kBrake) ++i_b;
    if (i_b == static_cast<int>(arcs.size()) || !(arcs[i_b].v0_mps > 0.0)) return false;
    // Snap the end to the target (the root's rounding).
    arcs.back().x1_m = x_target;
    const double u = arcs[i_b].v0_mps;
    double lam = mu_ / u;
    arcs[i_b].lambda = lam;
    for (int i = i_b + 1; i < static_cast<int>(arcs.size()); ++i) {
      const Segment& sp = line_->segments[arcs[i - 1].segment];
      const Segment& sn = line_->segments[arcs[i].segment];
      const double w = arcs[i].v0_mps;
      const double al = (lam * w - mu_) / (Q + line_->of(sp).train().resistance(w));
      lam -= al / w * (sn.accel_mps2 - sp.accel_mps2);
      arcs[i].lambda = lam;
    }
    lam = mu_ / u;
    int k_next = arcs[i_b].segment;
    for (int i = i_b - 1; i >= 0; --i) {
      const Segment& si = line_->segments[arcs[i].segment];
      if (arcs[i].segment != k_next) {
        const Segment& sn = line_->segments[k_next];
        const double w = arcs[i].v1_mps;
        const double al = (lam * w - mu_) / line_->of(sn).train().resistance(w);
        lam += al / w * (sn.accel_mps2 - si.accel_mps2);
        k_next = arcs[i].segment;
      }
      arcs[i].lambda = lam;
    }
    return true;
  }

  // The first cap (beginning after x_after) the arcs exceed (each arc's speed is monotone: its
  // speed at the cap's edges inside it, or at its ends); nullptr where they keep every such cap.
  const CapStretch* first_cap_passed(const std::vector<Arc>& arcs, double x_after = -std::numeric_limits<double>::infinity()) const {
    for (const Arc& a : arcs) {
      for (const CapStretch& c : *caps_) {
        if (!(c.x1_m > a.x0_m) || !(c.x0_m < a.x1_m) || !(c.x0_m > x_after)) continue;
        double v_top = std::max(a.v0_mps, a.v1_mps);
        if (c.x0_m > a.x0_m || c.x1_m < a.x1_m) {
          const double x_top = a.v0_mps >= a.v1_mps ? a.x0_m : a.x1_m;
          if (!(x_top >= c.x0_m && x_top <= c.x1_m)) {
            const double x_edge = x_top < c.x0_m ? c.x0_m : c.x1_m;
            if (a.kind == PhaseKind::kCoast) {
              const Segment& s = line_->segments[a.segment];
              v_top = arc_end_speed(line_->of(s), a.kind, a.v0_mps, x_edge - a.x0_m, line_->equilibrium_of(s))
                          .value_or(v_top);
            } else {
              const Segment& s = line_->segments[a.segment];
              auto g = [&](double z) { return line_->of(s).brake(a.v0_mps, z).distance_m - (x_edge - a.x0_m); };
              v_top = root(g, a.v1_mps, a.v0_mps, g(a.v1_mps), g(a.v0_mps)).value_or(v_top);
            }
          }
        }
        if (v_top > c.limit_mps * (1.0 + 1e-12)) return &c;
      }
    }
    return nullptr;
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
  // Whether finish() met a cap in the final coast from below (final_coast_into_cap()), and the
  // run without that shape (run_at() falls back to it where the stop residual jumps).
  bool final_caps_met() const { return final_caps_ && final_caps_met_; }
  void stop_final_caps() { final_caps_ = false; }
  double lambda_coast_start() const { return lambda_coast_start_; }

 private:
  // The cap on [x0, x1) (the lower of the limit and the maximum speed; +inf without caps), NaN
  // where it changes inside.
  double cap_on(double x0, double x1) const {
    if (!caps_) return std::numeric_limits<double>::infinity();
    for (const CapStretch& c : *caps_)
      if (c.x0_m <= x0 && x0 < c.x1_m) return x1 <= c.x1_m ? c.limit_mps : kNoValue;
    return std::numeric_limits<double>::infinity();
  }

  // Where the cap W that holds at x rises to a higher one inside (x, x1): that point (the end of
  // a braking hold at W on a segment steep at W; the costate may jump there, a limit change); NaN
  // where the cap on [x, x1) is not W up to one rise.
  double cap_rise_inside(double x, double x1, double W) const {
    if (!caps_) return kNoValue;
    for (size_t i = 0; i < caps_->size(); ++i) {
      const CapStretch& c = (*caps_)[i];
      if (!(c.x0_m <= x && x < c.x1_m)) continue;
      if (!(c.limit_mps == W) || !(c.x1_m < x1) || i + 1 >= caps_->size()) return kNoValue;
      const CapStretch& n = (*caps_)[i + 1];
      if (!(n.limit_mps > W) || !(n.x1_m >= x1)) return kNoValue;
      return c.x1_m;
    }
    return kNoValue;
  }

  // Where the cap changes inside [x, x1) (one segment, I its forms): the cap of the piece in
  // which a coast from (x, v), speeding up, reaches it from below (W there, a braking hold's entry
  // as on a segment of one cap); NaN where it reaches none.
  double cap_met_inside(const PhaseIntegrals& I, double x, double x1, double v) const {
    if (!caps_) return kNoValue;
    for (const CapStretch& c : *caps_) {
      if (!(c.x1_m > x) || !(c.x0_m < x1)) continue;
      const double Wc = c.limit_mps;
      if (!(v < Wc) || !(I.train().resistance(Wc) < 0.0)) continue;
      const double p = x + I.coast(v, Wc).distance_m;
      if (p >= std::max(c.x0_m, x) && p < std::min(c.x1_m, x1)) return Wc;
    }
    return kNoValue;
  }

  // The end of the braking hold at W from p on segment k: the end of the stretch steep at W, or
  // where the cap W rises before it (cap_rise_inside), as finish_cap() holds it.
  double braking_hold_end(int k, double p, double W) const {
    const int n_seg = static_cast<int>(line_->segments.size());
    int e = k;
    while (e + 1 < n_seg && line_->of(line_->segments[e + 1]).train().resistance(W) < 0.0) ++e;
    double x = p;
    for (int j = k; j <= e; ++j) {
      const double r = cap_rise_inside(x, line_->segments[j].x1_m, W);
      if (!std::isnan(r)) return r;
      x = line_->segments[j].x1_m;
    }
    return line_->segments[e].x1_m;
  }

  // The segment that starts at or contains x.
  int segment_from(double x) const {
    int k = 0;
    const int n_seg = static_cast<int>(line_->segments.size());
    while (k + 1 < n_seg && line_->segments[k].x1_m <= x) ++k;
    return k;
  }

  // The lines of the power arcs, back from lambda_last on the last one (alpha continuous,
  // lambda jumps by (alpha / u) (a+ - a-) going back across a change at speed u).
  void set_power_lines(double lambda_last) {
    double lambda = lambda_last;
    for (int i = static_cast<int>(power_.size()) - 1; i >= 0; --i) {
      Arc& a = power_[i];
      a.lambda = lambda;
      if (i == 0) break;
      // The power after a cap the power from rest holds (power_capped_) begins where the cap
      // ends, a limit change: the costate may jump there, so its lines end at the hold at W
      // (whose own lines, and the power's before it, are the cap's).
      if (power_capped_ && power_[i - 1].kind != PhaseKind::kPower) break;
      const Train& sh = line_->of(line_->segments[a.segment]).train();
      const double u = a.v0_mps;
      const double alpha = u * (traction(u) - (lambda * u - mu_)) / (traction(u) - sh.phi(u));
      // A change from force to power traction inside a segment leaves lambda as it is.
      lambda += alpha / u * (line_->segments[a.segment].accel_mps2 -
                             line_->segments[power_[i - 1].segment].accel_mps2);
    }
  }

  // The speed of the power from rest at x (<= its end), and the index of its arc there.
  std::optional<double> power_speed_at(double x, int* arc_index = nullptr) const {
    for (int i = 0; i < static_cast<int>(power_.size()); ++i) {
      const Arc& a = power_[i];
      if (x > a.x1_m) continue;
      if (arc_index) *arc_index = i;
      if (x == a.x1_m) return a.v1_mps;
      auto g = [&](double z) { return power_arc(a, a.v0_mps, z).distance_m - (x - a.x0_m); };
      return root(g, a.v0_mps, a.v1_mps, -(x - a.x0_m), a.x1_m - x);
    }
    return std::nullopt;
  }

  // The integrals of a power arc (at the force limit or full power) between two speeds.
  ArcIntegrals power_arc(const Arc& a, double v0, double v1) const {
    const Segment& s = line_->segments[a.segment];
    return a.force ? line_->force_of(s)(train_->force_limit_mps2, v0, v1)
                   : line_->of(s).power(v0, v1);
  }

  // The power from rest ends at x_a < its end (where a coast begins): alpha = v there, so the
  // line cuts phi_a at v: lambda = (phi_a(v) + mu) / v.
  void cut_power(double x_a) {
    int i = 0;
    const double v_a = power_speed_at(x_a, &i).value_or(kNoValue);
    power_.resize(i + 1);
    Arc& a = power_.back();
    const PhaseIntegrals& I = line_->of(line_->segments[a.segment]);
    const ArcIntegrals c = power_arc(a, a.v0_mps, v_a);
    a.x1_m = x_a;
    a.v1_mps = v_a;
    a.time_s = c.time_s;
    a.energy = c.energy;
    x_power_end_ = x_a;
    power_end_segment_ = a.segment;
    set_power_lines((I.train().phi(v_a) + mu_) / v_a);
  }

  // Hold arcs on [x0, x1], cut at the segments.
  void hold(double x0, double x1) {
    for (int k = segment_from(x0); x0 < x1; ++k) {
      const Segment& s = line_->segments[k];
      const double e = std::min(s.x1_m, x1);
      if (e > x0) {
        const ArcIntegrals h = line_->of(s).hold(V_, e - x0);
        tail_.push_back({PhaseKind::kHold, k, x0, e, V_, V_, h.time_s, h.energy, hold_lambda(s)});
      }
      x0 = e;
    }
  }

  // The speed after a distance len of a power or coast arc from v on one segment; the arc tends
  // to its limit (the segment's top speed, or the coast's equilibrium speed or rest) and never
  // passes it. nullopt when a coast stops first.
  // Public: the junction of a pinned run (below) walks its arcs with it.
 public:
  // The coast's end speed z with g(z) = dist(v, z) - len = 0 between v (g = -len) and far
  // (g > 0, or the arc's limit: the distance grows without bound towards it), by Newton steps
  // kept inside the bracket (bisection where a step leaves it); nullopt where it does not settle
  // (the caller then brackets and solves by TOMS748).
  template <class G>
  static std::optional<double> coast_end_newton(const PhaseIntegrals& I, double v, double len,
                                                double far, const G& g) {
    double a = v, b = far;  // g(a) < 0; g(b) > 0 or b is the limit
    const double r_v = I.train().resistance(v);
    double z = v - len * r_v / v;  // Euler: dv/dx = -r / v
    if (!((z - a) * (b - z) > 0.0)) z = 0.5 * (a + b);
    for (int it = 0; it < 40; ++it) {
      const double gz = g(z);
      if (!std::isfinite(gz)) return std::nullopt;
      if (gz == 0.0) return z;
      (gz < 0.0 ? a : b) = z;
      const double r = I.train().resistance(z);
      double next = z - gz * (-r / z);  // g' = -z / r
      if (std::abs(next - z) <= 1e-13 * std::abs(z)) {
        // Converging quadratically: next is at the root to the rounding of g (it may round to z
        // itself, an end of the bracket). A tiny step also where r -> 0 (g' unbounded near the
        // equilibrium speed): only a small residual is a root.
        if (!(std::abs(gz) <= 1e-10 * len)) return std::nullopt;
        return next;
      }
      if (!((next - a) * (b - next) > 0.0) || !std::isfinite(next)) next = 0.5 * (a + b);
      z = next;
    }
    return std::nullopt;
  }

  // v_eq: the segment's coast equilibrium speed (Line::equilibrium_of).
  static std::optional<double> arc_end_speed(const PhaseIntegrals& I, PhaseKind kind, double v,
                                             double len, double v_eq) {
    auto dist = [&](double z) {
      return kind == PhaseKind::kPower ? I.power(v, z).distance_m : I.coast(v, z).distance_m;
    };
    const double limit = kind == PhaseKind::kPower ? I.top_speed_mps() : v_eq;
    if (v == limit) return v;
    auto g = [&](double z) { return dist(z) - len; };
    double far = limit, g_far = kNoValue;
    const bool to_rest = kind == PhaseKind::kCoast && limit == 0.0 && I.train().resistance(v) > 0.0;
    if (to_rest) g_far = g(0.0);
    if (kind == PhaseKind::kCoast && !(to_rest && !(g_far >= 0.0))) {
      // Newton on the distance, whose derivative is the coast's rate (-z / r(z)), safeguarded by
      // the bracket [v, far]: a few coast integrals instead of the bracket's doublings and
      // TOMS748's dozen (this inverse is most of a run's cost).
      if (const auto z = coast_end_newton(I, v, len, to_rest ? 0.0 : limit, g)) return z;
    }
    if (!to_rest) {
      for (int i = 1; i <= 60; ++i) {
        far = limit + (v - limit) * std::ldexp(1.0, -i);
        g_far = g(far);
        if (g_far > 0.0) break;
      }
    }
    return root(g, far, v, g_far, -len);
  }

 private:
  // alpha at speed w on an arc of `kind` with line lambda v - mu on a segment.
  double alpha_at(PhaseKind kind, const PhaseIntegrals& I, double lambda, double w) const {
    const double L = lambda * w - mu_;
    if (kind == PhaseKind::kCoast) return L / I.train().resistance(w);
    return w * (traction(w) - L) / (traction(w) - I.train().phi(w));
  }

  // The arc of in.kind from (x_a, V) until the speed is V again beyond the stretch; alpha there
  // minus V. A coast still above V at the next steep segment crosses it (and the stretches after
  // it) until the speed is V again on a segment that is not steep. nullopt where the speed does
  // not return to V (full power: before the next steep segment; a coast: before x_n, or it
  // reaches V on a steep segment).
  std::optional<double> interruption_residual(Interruption& in, double x_a) const {
    in.arcs.clear();
    in.crossed_last = in.stretch_last;
    in.capped = in.touch = in.brake_entry = false;
    in.cap_margin = kNoValue;
    const int n_seg = static_cast<int>(line_->segments.size());
    const double x_resume = line_->segments[in.stretch_last].x1_m;
    int k = segment_from(x_a);
    double x = x_a, v = V_, alpha = V_;
    double lambda = hold_lambda(line_->segments[k]);
    if (x_a < x_power_end_) {
      // From the power arc at speed v < V: alpha = v, the line through phi_a(v).
      const auto va = power_speed_at(x_a);
      if (!va || !(*va > 0.0)) return std::nullopt;
      v = alpha = *va;
      lambda = (line_->of(line_->segments[k]).train().phi(v) + mu_) / v;
    }
    for (; k < n_seg; ++k) {
      const Segment& s = line_->segments[k];
      const PhaseIntegrals& I = line_->of(s);
      const double len = s.x1_m - x;
      if (s.x0_m >= x_resume && steep(s)) {
        // A coast above V crosses a later steep stretch; one that would reach V on it (a steep
        // uphill) is not solved.
        if (in.kind != PhaseKind::kCoast || !(v > V_)) return std::nullopt;
        if (steep_up(s) && I.coast(v, V_).distance_m <= len) return std::nullopt;
        in.crossed_last = k;
      } else if (s.x0_m >= x_resume) {
        const bool back = in.kind == PhaseKind::kCoast ? v > V_ : v < V_;
        if (back) {
          const ArcIntegrals a = in.kind == PhaseKind::kCoast ? I.coast(v, V_) : I.power(v, V_);
          if (a.distance_m <= len) {
            in.arcs.push_back({in.kind, k, x, x + a.distance_m, v, V_, a.time_s, a.energy, lambda});
            in.x_b_m = x + a.distance_m;
            return alpha_at(in.kind, I, lambda, V_) - V_;
          }
        }
      }
      const auto w = arc_end_speed(I, in.kind, v, len, line_->equilibrium_of(s));
      if (!w) return std::nullopt;
      if (cap_coasts_ && in.kind == PhaseKind::kCoast) {
        double res = kNoValue;
        const int entered = brake_into_drop(in, k, x, v, *w, alpha, lambda, res);
        if (entered < 0) return std::nullopt;
        if (entered > 0) return res;
      }
      if (cap_coasts_ && in.kind == PhaseKind::kCoast && *w > v) {
        // The coast speeds up past the cap W on this segment (steep at W): it ends where the
        // speed is W, and the residual is alpha there (a braking hold at W begins inside the
        // segment, where H is continuous: alpha = 0). A cap that changes inside the segment, or
        // a coast already above it, is left to the certificate.
        double W = cap_on(x, s.x1_m);
        if (std::isnan(W)) W = cap_met_inside(I, x, s.x1_m, v);
        if (std::isfinite(W) && !(*w > W))
          in.cap_margin = std::isnan(in.cap_margin) ? *w - W : std::max(in.cap_margin, *w - W);
        if (*w > W && !(v > W)) {
          double alpha_in = alpha;
          double p = x;
          if (v < W) {
            const ArcIntegrals c = I.coast(v, W);
            p = std::min(x + c.distance_m, s.x1_m);
            in.arcs.push_back({PhaseKind::kCoast, k, x, p, v, W, c.time_s, 0.0, lambda});
            alpha_in = (lambda * W - mu_) / I.train().resistance(W);
          }
          in.capped = true;
          in.cap_entry_m = p;
          in.cap_mps = W;
          in.cap_alpha_in = alpha_in;
          in.cap_segment = k;
          in.cap_margin = braking_hold_end(k, p, W) - p;
          return alpha_in;
        }
      }
      // Full power below P / F would be at the force limit: not in an interruption yet.
      if (in.kind == PhaseKind::kPower && std::min(v, *w) < force_speed()) return std::nullopt;
      const ArcIntegrals a = in.kind == PhaseKind::kCoast ? I.coast(v, *w) : I.power(v, *w);
      in.arcs.push_back({in.kind, k, x, s.x1_m, v, *w, a.time_s, a.energy, lambda});
      if (*w != v) alpha = alpha_at(in.kind, I, lambda, *w);
      if (k + 1 < n_seg) lambda -= alpha / *w * (line_->segments[k + 1].accel_mps2 - s.accel_mps2);
      x = s.x1_m;
      v = *w;
    }
    return std::nullopt;
  }

  // x_a in [x_free, start of the stretch] where the hold resumes with alpha = V. With the
  // line's caps, a coast that would pass one ends at it (a braking hold at the cap, or a touch).
  // Where that shape does not close, the interruption is the one without it (as before: the
  // certificate then refuses a run that passes the cap).
  RunStatus interrupt(Interruption& in, double x_free) {
    if (caps_ != nullptr && in.kind == PhaseKind::kCoast) {
      cap_coasts_ = true;
      const Interruption given = in;
      const RunStatus st = interrupt_at(in, x_free);
      cap_coasts_ = false;
      if (st == RunStatus::kOk) return st;
      const bool blocked = blocked_by_previous_;
      const std::string capped_message = message_;
      in = given;
      const RunStatus st_free = interrupt_at(in, x_free);
      if (blocked && st_free == RunStatus::kOk && passes_a_cap(in.arcs)) {
        // The coast that keeps the caps would have to begin before the previous interruption
        // resumes (the one that passes a cap begins after it): the caller merges the two into one
        // coast, as for two steep downhills, instead of taking the run that passes the cap.
        in = given;
        blocked_by_previous_ = true;
        message_ = capped_message;
        return RunStatus::kUnsupported;
      }
      return st_free;
    }
    return interrupt_at(in, x_free);
  }

  // Whether a coast's arcs exceed a cap somewhere (a coast arc's speed is monotone on its
  // segment: the highest on each cap's part of it is at one of that part's ends).
  bool passes_a_cap(const std::vector<Arc>& arcs) const {
    if (!caps_) return false;
    for (const Arc& a : arcs) {
      if (a.kind != PhaseKind::kCoast || !(a.x1_m > a.x0_m)) continue;
      const Segment& s = line_->segments[a.segment];
      const PhaseIntegrals& I = line_->of(s);
      auto speed_at = [&](double xq) {
        if (xq <= a.x0_m) return a.v0_mps;
        if (xq >= a.x1_m) return a.v1_mps;
        if (a.v0_mps == a.v1_mps) return a.v0_mps;
        return arc_end_speed(I, PhaseKind::kCoast, a.v0_mps, xq - a.x0_m, line_->equilibrium_of(s)).value_or(a.v1_mps);
      };
      for (const CapStretch& c : *caps_) {
        if (!(c.x1_m > a.x0_m) || !(c.x0_m < a.x1_m)) continue;
        const double lo = std::max(c.x0_m, a.x0_m), hi = std::min(c.x1_m, a.x1_m);
        if (std::max(speed_at(lo), speed_at(hi)) > c.limit_mps) return true;
      }
    }
    return false;
  }
  RunStatus interrupt_at(Interruption& in, double x_free) {
    const double g_s = line_->segments[in.stretch_first].x0_m;
    const std::string where = std::string("the steep ") +
                              (in.kind == PhaseKind::kCoast ? "downhill" : "uphill") +
                              " from x = " + fmt(g_s) + " m";
    auto F = [&](double x_a) { return interruption_residual(in, x_a); };
    blocked_by_previous_ = false;
    // The first interruption may start on the power from rest (a power - coast switch).
    const bool first = interruptions_.empty() && in.kind == PhaseKind::kCoast;
    double x_start = first && g_s <= x_power_end_ ? x_power_end_ : g_s;
    // (After a cap the power from rest holds, on the power after it: power_after_cap_x0_.)
    if (first) x_free = power_capped_ ? power_after_cap_x0_ : line_->segments.front().x0_m;
    auto f0 = F(x_start);
    // On the power from rest (or after a cap it holds) the coast from its latest point may not
    // return to V where the hold can resume (it reaches V only on a steep uphill after the
    // stretch) while one begun earlier, slower, returns before it: the bracket then starts at
    // the latest point of the power, in steps that double back, where the residual is defined.
    for (double d = 1.0; !f0 && first && x_start - d > x_free; d *= 2.0) {
      f0 = F(x_start - d);
      if (f0) x_start -= d;
    }
    if (!f0) {
      message_ = where + ": the hold does not resume after it";
      return RunStatus::kUnsupported;
    }
    // Back from the stretch's start to a change of sign; where the hold no longer resumes,
    // towards the last point where it does.
    const BackBracket br = bracket_backwards(F, x_start, *f0, x_free, 60);
    if (!br.found() && cap_coasts_ && !std::isnan(br.x_undefined)) {
      // Capped where the coast begins late, undefined where it begins earlier (it no longer
      // reaches the cap, and does not return to the hold): at the boundary it touches the cap.
      double good = br.x_in, bad = br.x_undefined;
      for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (good + bad);
        if (mid == good || mid == bad) break;
        (F(mid) ? good : bad) = mid;
      }
      const auto f = F(good);
      if (f && in.capped && *f > 0.0) {
        in.touch = true;
        in.x_a_m = good;
        return finish_cap(in, where);
      }
    }
    if (cap_coasts_ && br.found()) {
      // A capped coast at one end of the bracket and one below the cap at the other: the residual
      // jumps where the coast first touches the cap. That point first (a root of the margin, which
      // is continuous there), then the residual on either side of it: a root on the capped side
      // (the braking hold), on the other (the coast below the cap), or neither, the touch.
      const auto f_in = F(br.x_in);
      const bool c_in = f_in && in.capped;
      const double m_in = in.cap_margin;
      const auto f_out = F(br.x_out);
      const bool c_out = f_out && in.capped;
      const double m_out = in.cap_margin;
      if (f_in && f_out && c_in != c_out && std::isfinite(m_in) && std::isfinite(m_out) &&
          (m_in < 0.0) != (m_out < 0.0)) {
        auto M = [&](double x) {
          const auto r = F(x);
          return r ? in.cap_margin : kNoValue;
        };
        std::uintmax_t max_iter = 200;
        std::pair<double, double> b{kNoValue, kNoValue};
        try {
          const double lo = std::min(br.x_in, br.x_out), hi = std::max(br.x_in, br.x_out);
          b = boost::math::tools::toms748_solve(
              M, lo, hi, lo == br.x_in ? m_in : m_out, hi == br.x_in ? m_in : m_out,
              boost::math::tools::eps_tolerance<double>(std::numeric_limits<double>::digits), max_iter);
        } catch (const std::exception&) {
        }
        if (std::isfinite(b.first) && std::isfinite(b.second)) {
          // The capped end and the other one (TOMS748 may end on a point where the margin is 0:
          // then its neighbours towards the other side, in steps that double).
          const double x_cap0 = c_in ? br.x_in : br.x_out;
          double x_c = x_cap0 > b.first ? b.second : b.first;
          double x_u = x_c == b.second ? b.first : b.second;
          auto capped_at = [&](double x) {
            const auto r = F(x);
            return r && in.capped;
          };
          if (capped_at(x_u)) {
            x_c = x_u;
            const double toward = c_in ? br.x_out : br.x_in;
            for (double step = std::abs(x_u) * std::numeric_limits<double>::epsilon(); step < 1.0; step *= 2.0) {
              x_u = x_c + (toward > x_c ? step : -step);
              if (!capped_at(x_u)) break;
              x_c = x_u;
            }
          } else if (!capped_at(x_c)) {
            x_u = x_c;
            for (double step = std::abs(x_c) * std::numeric_limits<double>::epsilon(); step < 1.0; step *= 2.0) {
              x_c = x_u + (x_cap0 > x_u ? step : -step);
              if (capped_at(x_c)) break;
              x_u = x_c;
            }
          }
          const auto r_u = F(x_u);
          const bool u_ok = r_u && !in.capped;
          const auto r_c = F(x_c);
          const bool c_ok = r_c && in.capped;
          if (u_ok && c_ok) {
            const double f_cap = c_in ? *f_in : *f_out, f_unc = c_in ? *f_out : *f_in;
            const double x_cap = c_in ? br.x_in : br.x_out, x_unc = c_in ? br.x_out : br.x_in;
            if ((*r_c < 0.0) != (f_cap < 0.0)) {
              BackBracket b2{x_cap, f_cap};
              b2.x_out = x_c;
              b2.f_out = *r_c;
              return resume_root(F, b2, in, where);
            }
            if ((*r_u < 0.0) != (f_unc < 0.0)) {
              BackBracket b2{x_u, *r_u};
              b2.x_out = x_unc;
              b2.f_out = f_unc;
              return resume_root(F, b2, in, where);
            }
            if (*r_c > 0.0 && *r_u < 0.0) {
              F(x_c);
              in.touch = true;
              in.x_a_m = x_c;
              return finish_cap(in, where);
            }
          }
        }
      }
    }
    blocked_by_previous_ = !br.found() && x_free > line_->segments.front().x0_m;
    if (!br.found()) {
      message_ = where + ": no coast or power point before it lets the hold resume" +
                 (x_free > line_->segments.front().x0_m ? " after the previous one" : "");
      return RunStatus::kUnsupported;
    }
    return resume_root(F, br, in, where);
  }

  // The interruption point x_a: the root of F (alpha - V where the hold resumes) inside the
  // bracket, checked at the root. The residual jumps where the point the hold resumes moves to
  // a later segment (the coast crosses one more stretch), and it is undefined where the coast
  // does not return to V: a sign change across either is no root.
  template <class F>
  RunStatus resume_root(const F& f, const BackBracket& br, Interruption& in, const std::string& where) {
    auto Fv = [&](double x_a) { return f(x_a).value_or(kNoValue); };
    const auto x_a = root(Fv, br.x_out, br.x_in, br.f_out, br.f_in);
    if (!x_a) return RunStatus::kFailed;
    const auto f_root = f(*x_a);
    if (cap_coasts_ && (!f_root || !(std::abs(*f_root) <= 1e-6 * V_))) {
      // A capped coast (alpha > 0 where it reaches the cap: begun too late) next to one that
      // stays below the cap and resumes with alpha < V (begun too early): the optimum is the
      // coast that just touches the cap, the first capped one.
      double lo = br.x_out, hi = br.x_in;
      if (lo > hi) std::swap(lo, hi);
      auto capped_at = [&](double x) {
        const auto r = f(x);
        return r && in.capped;
      };
      if (capped_at(hi) && !capped_at(lo)) {
        for (int i = 0; i < 200; ++i) {
          const double mid = 0.5 * (lo + hi);
          if (mid == lo || mid == hi) break;
          (capped_at(mid) ? hi : lo) = mid;
        }
        const auto f_lo = f(lo);
        const bool below_early = !f_lo || (!in.capped && *f_lo < 0.0);
        const auto f_hi = f(hi);
        if (below_early && f_hi && in.capped && *f_hi > 0.0) {
          in.touch = true;
          in.x_a_m = hi;
          return finish_cap(in, where);
        }
      }
    }
    if (!f_root || !(std::abs(*f_root) <= 1e-6 * V_)) {
      message_ = where + ": the point where the hold resumes jumps at x = " + fmt(*x_a) +
                 " m (no coast or power point lets it resume with alpha = V)";
      return RunStatus::kUnsupported;
    }
    in.x_a_m = *x_a;
    if (in.capped) return finish_cap(in, where);
    return RunStatus::kOk;
  }

  // The brake curves of the limit drops (BrakeCurve), once per run where a coast first needs them
  // (they depend on the line and the brake only).
  const std::vector<BrakeCurve>& brake_curves() const {
    if (curves_done_) return curves_;
    curves_done_ = true;
    if (!caps_) return curves_;
    const double Q = train_->brake_mps2;
    for (size_t i = 1; i < caps_->size(); ++i) {
      const CapStretch& c = (*caps_)[i];
      const CapStretch& before = (*caps_)[i - 1];
      // (A drop below V is a zone the run holds at W, add_caps(): not entered by this brake.)
      if (!(c.limit_mps < before.limit_mps) || before.x1_m != c.x0_m || !(c.x0_m > x_power_end_) ||
          !(c.limit_mps >= V_) || capped_)
        continue;
      BrakeCurve b;
      b.x1_m = c.x0_m;
      b.limit_mps = c.limit_mps;
      b.xs.push_back(c.x0_m);
      b.vs.push_back(c.limit_mps);
      int j = segment_from(c.x0_m);
      if (line_->segments[j].x0_m >= c.x0_m) --j;
      double e = c.x0_m, ve = c.limit_mps;
      for (; j >= 0; --j) {
        const Segment& s = line_->segments[j];
        const PhaseIntegrals& I = line_->of(s);
        // The highest cap on [s.x0, e): the curve ends where it passes it.
        double top = 0.0;
        for (const CapStretch& o : *caps_)
          if (o.x0_m < e && o.x1_m > s.x0_m) top = std::max(top, o.limit_mps);
        top = std::min(top, 3.0 * c.limit_mps);
        if (!(top > ve) || !(Q + I.train().resistance(ve) > 0.0) || !(Q + I.train().resistance(top) > 0.0)) break;
        const double len = e - s.x0_m;
        const ArcIntegrals at_top = I.brake(top, ve);
        if (at_top.distance_m < len) {
          b.xs.push_back(e - at_top.distance_m);
          b.vs.push_back(top);
          break;
        }
        auto g = [&](double u) { return I.brake(u, ve).distance_m - len; };
        const auto u = root(g, ve, top, -len, at_top.distance_m - len);
        if (!u) break;
        e = s.x0_m;
        ve = *u;
        b.xs.push_back(e);
        b.vs.push_back(ve);
      }
      curves_.push_back(std::move(b));
    }
    return curves_;
  }

  // A coast on segment k from (x, v) (alpha, lambda; w its speed at the segment's end) that meets
  // the brake curve of the next limit drop x1 (BrakeCurve) before x1: it coasts to the curve at
  // speed u and brakes along it to W exactly at x1 (the lower limit begins there). The switch
  // lies inside a segment, where H is continuous: alpha = 0 there (v = mu / lambda, the
  // coast-brake switch), so the residual is alpha at the crossing (as for the braking hold's
  // entry, a coast begun too late has alpha > 0 there). The brake carries lambda across the
  // gradient changes to x1 (alpha = L / (Q + r_a)); finish_cap() holds W from x1 on. Returns 1
  // with the residual in res (in.capped, in.brake_entry), 0 where the coast does not meet the
  // curve on this segment (it passes x1 below W: in.cap_margin gets its speed there minus W), -1
  // where an arc does not close.
  int brake_into_drop(Interruption& in, int k, double x, double v, double w, double alpha, double lambda,
                      double& res) const {
    const Segment& s = line_->segments[k];
    const PhaseIntegrals& I = line_->of(s);
    const BrakeCurve* d = nullptr;
    for (const BrakeCurve& c : brake_curves())
      if (c.x1_m > x) {
        d = &c;
        break;
      }
    if (!d || !(d->xs.back() < s.x1_m)) return 0;
    const double e = std::min(s.x1_m, d->x1_m), W = d->limit_mps;
    auto node = [&](double at) {
      const auto it = std::find(d->xs.begin(), d->xs.end(), at);
      return it == d->xs.end() ? kNoValue : d->vs[it - d->xs.begin()];
    };
    const double vb = e < d->x1_m ? node(e) : W;
    if (std::isnan(vb)) return 0;
    double we = w;
    if (e < s.x1_m) {
      const auto z = I.train().resistance(v) != 0.0 ? arc_end_speed(I, PhaseKind::kCoast, v, e - x, line_->equilibrium_of(s))
                                                     : std::optional<double>(v);
      if (!z) return -1;
      we = *z;
    }
    if (!(we >= vb)) {
      if (!(e == d->x1_m)) return 0;
      in.cap_margin = std::isnan(in.cap_margin) ? we - W : std::max(in.cap_margin, we - W);
      if (!(e < s.x1_m && w > W)) return 0;
      // Below W at x1, the coast reaches W from below on the rest of this segment (steep at W):
      // the braking hold's entry inside a segment, alpha = 0 there (finish_cap), as where the cap
      // does not change inside the segment (interruption_residual); continuous with the brake's
      // entry above where the coast reaches x1 at W.
      const ArcIntegrals c = I.coast(v, W);
      const double p = std::min(x + c.distance_m, s.x1_m);
      in.arcs.push_back({PhaseKind::kCoast, k, x, p, v, W, c.time_s, 0.0, lambda});
      in.capped = true;
      in.cap_entry_m = p;
      in.cap_mps = W;
      in.cap_alpha_in = (lambda * W - mu_) / I.train().resistance(W);
      in.cap_segment = k;
      int j = k;
      while (j + 1 < static_cast<int>(line_->segments.size()) &&
             line_->of(line_->segments[j + 1]).train().resistance(W) < 0.0)
        ++j;
      in.cap_margin = line_->segments[j].x1_m - p;
      res = in.cap_alpha_in;
      return 1;
    }
    // The crossing speed u: the coast's distance to u plus the brake's from u to vb is e - x.
    auto h = [&](double u) { return I.coast(v, u).distance_m + I.brake(u, vb).distance_m - (e - x); };
    const double lo = std::max(std::min(v, we), vb), hi = std::max(v, we);
    const double far = v < we ? lo : hi;  // the coast's entry end (h < 0 where it enters below the curve)
    const double near = v < we ? hi : lo;  // its speed at e (h = brake distance >= 0)
    const double h_far = h(far), h_near = h(near);
    double u = far;
    if (h_far < 0.0) {
      const auto z = root(h, far, near, h_far, h_near);
      if (!z) return -1;
      u = *z;
    } else if (!(far == v && v >= vb)) {
      return -1;  // entered above the curve (a cap the coast passes before it: the certificate's)
    }
    const double x_s = std::min(x + I.coast(v, u).distance_m, e);
    double a_s = alpha;
    if (x_s > x) {
      const ArcIntegrals c = I.coast(v, u);
      in.arcs.push_back({PhaseKind::kCoast, k, x, x_s, v, u, c.time_s, 0.0, lambda});
      if (u != v) a_s = (lambda * u - mu_) / I.train().resistance(u);
    }
    const double Q = train_->brake_mps2;
    double lam = lambda, bx = x_s, bv = u, be = e, bve = vb, alpha_b = kNoValue;
    for (int kk = k;;) {
      const Segment& sk = line_->segments[kk];
      const PhaseIntegrals& Ik = line_->of(sk);
      const ArcIntegrals b = Ik.brake(bv, bve);
      if (be > bx) in.arcs.push_back({PhaseKind::kBrake, kk, bx, be, bv, bve, b.time_s, 0.0, lam});
      alpha_b = (lam * bve - mu_) / (Q + Ik.train().resistance(bve));
      if (!(be < d->x1_m)) break;
      const Segment& sn = line_->segments[kk + 1];
      lam -= alpha_b / bve * (sn.accel_mps2 - sk.accel_mps2);
      ++kk;
      bx = be;
      bv = bve;
      be = std::min(sn.x1_m, d->x1_m);
      bve = be < d->x1_m ? node(be) : W;
      if (std::isnan(bve)) return -1;
    }
    in.capped = in.brake_entry = true;
    in.brake_alpha_m = alpha_b;
    in.cap_entry_m = d->x1_m;
    in.cap_mps = W;
    in.cap_alpha_in = a_s;
    in.cap_segment = segment_from(d->x1_m);
    in.cap_margin = d->x1_m - x_s;
    res = a_s;
    return 1;
  }

  // A coast that ended at a cap W (Interruption::capped, at x_a its root or the touch): the brake
  // holds W to the end of the stretch steep at W, then a coast returns to V (its lines carried
  // back from the tangent at V where the hold resumes; held at the line's highest cap, the hold
  // at W resumes at once). The costate: alpha = 0 on the braking hold (H continuous at its entry
  // inside a segment), and at its exit, a change of gradient, it may jump up (the multiplier of
  // the state constraint, >= 0): alpha after it >= 0, checked by the coast's certificate; at a
  // touch (a hold of zero length) alpha after it >= alpha before it, checked here.
  RunStatus finish_cap(Interruption& in, const std::string& where) {
    const int n_seg = static_cast<int>(line_->segments.size());
    auto seg = [&](int k) -> const Segment& { return line_->segments[k]; };
    const double W = in.cap_mps, Q = train_->brake_mps2;
    const std::string at = where + ": the coast before it reaches the speed cap of " + fmt(W) +
                           " m/s at x = " + fmt(in.cap_entry_m) + " m and ";
    const std::string tail = " (a braking hold at the limit, not yet solved here)";
    auto unsupported = [&](const std::string& why) {
      message_ = "track.speed_limit: " + at + why + tail;
      return RunStatus::kUnsupported;
    };
    int k = in.cap_segment;
    double x = in.cap_entry_m;
    bool at_cap_end = false;  // the braking hold ends where the cap rises, inside segment k
    for (; k < n_seg; ++k) {
      const Segment& s = seg(k);
      const Train& sh = line_->of(s).train();
      if (!(sh.resistance(W) < 0.0)) break;
      double e = s.x1_m;
      if (!(cap_on(x, s.x1_m) == W)) {
        e = cap_rise_inside(x, s.x1_m, W);
        if (std::isnan(e)) return unsupported("the cap changes on the braking hold at it");
        at_cap_end = true;
      }
      if (!(Q + sh.resistance(W) >= 0.0)) return unsupported("the brake cannot hold it");
      if (e > x)
        in.arcs.push_back({PhaseKind::kHold, k, x, e, W, W, (e - x) / W, 0.0, mu_ / W, false,
                           kNoValue, true});
      x = e;
      if (at_cap_end) break;
    }
    if (k >= n_seg) return unsupported("the braking hold at it reaches x_n");
    const double held_m = x - in.cap_entry_m;  // the braking hold's length
    in.crossed_last = std::max(in.crossed_last, k - 1);
    if (in.touch && !(x - in.cap_entry_m <= 1e-6)) return unsupported("touches it before the end of the stretch steep at it");
    double alpha_out = V_;
    std::vector<Arc> power_out;
    const auto x_b_power = at_cap_end && W < V_ && !capped_ ? power_out_of_zone(power_out, x, W) : std::nullopt;
    if (x_b_power) {
      // Left where a cap W < V rises (the zone's end): full power back to V. Where
      // none closes, the coast below (which the certificate checks: alpha <= v where it begins).
      for (const Arc& a : power_out)
        if (steep_down(seg(a.segment))) in.crossed_last = std::max(in.crossed_last, a.segment);
      in.x_b_m = *x_b_power;
      in.arcs.insert(in.arcs.end(), power_out.begin(), power_out.end());
    } else if (capped_) {
      // The hold at the line's highest cap resumes where the stretch steep at it ends.
      if (steep(seg(k))) return unsupported("the hold at it does not resume after the braking hold");
      in.x_b_m = x;
    } else {
      std::vector<Arc> out;
      double v = W;
      bool back = false;
      for (; k < n_seg && !back; ++k) {
        const Segment& s = seg(k);
        const PhaseIntegrals& I = line_->of(s);
        const double len = s.x1_m - x;
        if (!(len > 0.0)) continue;
        if (!steep(s) && v > V_) {
          const ArcIntegrals c = I.coast(v, V_);
          if (c.distance_m <= len) {
            out.push_back({PhaseKind::kCoast, k, x, x + c.distance_m, v, V_, c.time_s, 0.0, 0.0});
            in.x_b_m = x + c.distance_m;
            back = true;
            break;
          }
        }
        // Below V (a cap W < V, left where it rises) only a downhill steep at V brings it back.
        if (steep_up(s) || !(v > V_ || (at_cap_end && steep_down(s))))
          return unsupported("the coast after the braking hold does not return to the hold speed");
        if (steep_down(s)) in.crossed_last = k;
        const auto w = arc_end_speed(I, PhaseKind::kCoast, v, len, line_->equilibrium_of(s));
        if (!w) return unsupported("the coast after the braking hold does not return to the hold speed");
        const ArcIntegrals c = I.coast(v, *w);
        out.push_back({PhaseKind::kCoast, k, x, s.x1_m, v, *w, c.time_s, 0.0, 0.0});
        // (Where the cap changes on the segment, the speed on each cap's part of it.)
        if (*w > v && passes_a_cap({out.back()})) return unsupported("the coast after the braking hold passes a cap");
        x = s.x1_m;
        v = *w;
      }
      if (!back) return unsupported("the coast after the braking hold does not return to the hold speed");
      // The lines back from the tangent at V (alpha = V where the hold resumes), alpha continuous.
      double lam = hold_lambda(seg(out.back().segment));
      for (int i = static_cast<int>(out.size()) - 1;; --i) {
        out[i].lambda = lam;
        if (i == 0) break;
        const Segment& si = seg(out[i].segment);
        const double u = out[i].v0_mps;
        const double al = (lam * u - mu_) / line_->of(si).train().resistance(u);
        lam += al / u * (si.accel_mps2 - seg(out[i - 1].segment).accel_mps2);
      }
      alpha_out = (out.front().lambda * W - mu_) / line_->of(seg(out.front().segment)).train().resistance(W);
      in.arcs.insert(in.arcs.end(), out.begin(), out.end());
    }
    if (in.touch && !(alpha_out >= in.cap_alpha_in - 1e-9 * V_))
      return unsupported("touches it where alpha would jump down (" + fmt(in.cap_alpha_in) + " to " + fmt(alpha_out) + ")");
    if (in.brake_entry) {
      // Braked into the limit's start: alpha jumps there from the brake's (<= 0) to the braking
      // hold's 0 or, where none follows, to the coast's; the limit's atom is >= 0.
      const double after = held_m > 0.0 ? 0.0 : alpha_out;
      if (!(after >= in.brake_alpha_m - 1e-9 * V_))
        return unsupported("is braked into it where alpha would jump down (" + fmt(in.brake_alpha_m) + " to " + fmt(after) + ")");
    }
    return RunStatus::kOk;
  }

  // ---- Caps below the hold speed (docs/inner-solver.md "Graded track", "speed limits") ----
  //
  // On [x1, x2) the cap W < V binds: the run holds W there (the state constraint v <= W is
  // active; the costate may jump at its entry). Holding a constant speed v costs
  // (phi_a(v) + mu) / v per metre of J + mu T, whose derivative (psi(v) - mu) / v^2 is negative
  // below V on every gradient (psi_a = psi), so on the cap the highest speed W is best, and
  // leaving it later than x2 costs (phi_a(W) + mu) / W - lambda >= 0 per metre against the hold
  // at V: full power from x2 to V. Before x1 the run coasts from x_a on the hold at V (alpha = V,
  // lambda the tangent's) and brakes from where alpha reaches 0 (v = mu / lambda, the
  // stationarity of J + mu T in the coast-brake switch) until v = W exactly at x1, or coasts
  // all the way where W comes first; x_a is the root of "the speed is W at x1".

  // The coast (then brake) from (x_a, V) until the speed is W: its arcs and where they end minus
  // x1. nullopt where the train stops, passes x_n or the brake cannot slow it to W.
  std::optional<double> approach_residual(std::vector<Arc>& arcs, double x_a, double x1,
                                          double W) const {
    arcs.clear();
    const int n_seg = static_cast<int>(line_->segments.size());
    int k = segment_from(x_a);
    double x = x_a, v = V_, alpha = V_;
    double lambda = hold_lambda(line_->segments[k]);
    bool braking = false;
    while (k < n_seg) {
      const Segment& s = line_->segments[k];
      const PhaseIntegrals& I = line_->of(s);
      const double len = s.x1_m - x;
      if (!braking) {
        const double r_in = I.train().resistance(v);
        // The coast ends where alpha reaches 0 (then the brake) or where v = W, whichever the
        // coast meets first on this segment.
        std::optional<double> end_speed;
        if (!(alpha > 0.0)) {
          braking = true;
          continue;
        }
        if (r_in > 0.0) {
          const double u = lambda > 0.0 ? mu_ / lambda : -1.0;
          const double target = std::max(u, W);
          if (target <= v && target > line_->equilibrium_of(s) && I.coast(v, target).distance_m <= len)
            end_speed = target;
        } else if (lambda > 0.0 && r_in != 0.0) {
          const double u = mu_ / lambda;
          if (u >= v && u < line_->equilibrium_of(s) && I.coast(v, u).distance_m <= len) end_speed = u;
        }
        if (end_speed) {
          const ArcIntegrals c = I.coast(v, *end_speed);
          if (c.distance_m > 0.0)
            arcs.push_back({PhaseKind::kCoast, k, x, x + c.distance_m, v, *end_speed, c.time_s, 0.0, lambda});
          x += c.distance_m;
          v = *end_speed;
          if (v == W) return x - x1;
          braking = true;  // alpha = 0: the brake begins here, on this segment
          continue;
        }
        double w = v;
        if (r_in != 0.0) {
          const auto z = arc_end_speed(I, PhaseKind::kCoast, v, len, line_->equilibrium_of(s));
          if (!z) return std::nullopt;
          w = *z;
        }
        const ArcIntegrals c = I.coast(v, w);
        arcs.push_back({PhaseKind::kCoast, k, x, s.x1_m, v, w, r_in != 0.0 ? c.time_s : len / v, 0.0, lambda});
        if (w != v) alpha = (lambda * w - mu_) / I.train().resistance(w);
        x = s.x1_m;
        v = w;
        if (k + 1 >= n_seg) return std::nullopt;
        lambda -= alpha / w * (line_->segments[k + 1].accel_mps2 - s.accel_mps2);
        ++k;
        continue;
      }
      // Brake: alpha = L / (Q + r_a).
      const ArcIntegrals full = I.brake(v, W);
      if (full.distance_m <= len) {
        if (full.distance_m > 0.0)
          arcs.push_back({PhaseKind::kBrake, k, x, x + full.distance_m, v, W, full.time_s, 0.0, lambda});
        return x + full.distance_m - x1;
      }
      if (k + 1 >= n_seg) return std::nullopt;
      auto g = [&](double z) { return I.brake(v, z).distance_m - len; };
      const auto w = root(g, W, v, full.distance_m - len, -len);
      if (!w) return std::nullopt;
      const ArcIntegrals b = I.brake(v, *w);
      arcs.push_back({PhaseKind::kBrake, k, x, s.x1_m, v, *w, b.time_s, 0.0, lambda});
      const double alpha_b = (lambda * *w - mu_) / (train_->brake_mps2 + I.train().resistance(*w));
      lambda -= alpha_b / *w * (line_->segments[k + 1].accel_mps2 - s.accel_mps2);
      x = s.x1_m;
      v = *w;
      ++k;
    }
    return std::nullopt;
  }

  // Full power from (x2, W) until v = V, its lines carried back from the tangent at V where it
  // ends (alpha = V there: the hold resumes); nullopt where the speed does not reach V on a
  // segment the hold can resume on, before x_n, or where the force limit would bind.
  // With steep_down_end, V may be reached on a steep downhill (the power after the cap the power
  // from rest holds: the coast across that stretch then begins on it, prepare()).
  std::optional<double> leave_cap(std::vector<Arc>& arcs, double x2, double W,
                                  bool steep_down_end = false) const {
    const int n_seg = static_cast<int>(line_->segments.size());
    if (W < force_speed()) return std::nullopt;
    double x = x2, v = W;
    for (int k = segment_from(x2); k < n_seg; ++k) {
      const Segment& s = line_->segments[k];
      const PhaseIntegrals& I = line_->of(s);
      const double len = s.x1_m - x;
      if (!(len > 0.0)) continue;
      if (V_ < I.top_speed_mps() && v < V_) {
        const ArcIntegrals full = I.power(v, V_);
        if (full.distance_m <= len) {
          if (steep(s) && !(steep_down_end && steep_down(s))) return std::nullopt;
          arcs.push_back({PhaseKind::kPower, k, x, x + full.distance_m, v, V_, full.time_s, full.energy});
          // The lines backwards (as set_power_lines for the power from rest).
          double lam = hold_lambda(s);
          for (int i = static_cast<int>(arcs.size()) - 1;; --i) {
            Arc& a = arcs[i];
            a.lambda = lam;
            if (i == 0 || arcs[i - 1].kind != PhaseKind::kPower) break;
            const Train& sh = line_->of(line_->segments[a.segment]).train();
            const double u = a.v0_mps;
            const double al = u * (traction(u) - (lam * u - mu_)) / (traction(u) - sh.phi(u));
            lam += al / u * (line_->segments[a.segment].accel_mps2 -
                             line_->segments[arcs[i - 1].segment].accel_mps2);
          }
          return x + full.distance_m;
        }
      }
      const auto w = arc_end_speed(I, PhaseKind::kPower, v, len, line_->equilibrium_of(s));
      if (!w) return std::nullopt;
      const ArcIntegrals a = I.power(v, *w);
      arcs.push_back({PhaseKind::kPower, k, x, s.x1_m, v, *w, a.time_s, a.energy});
      x = s.x1_m;
      v = *w;
    }
    return std::nullopt;
  }

  // Hold arcs at W on [x0, x1], cut at the segments; false where the hold at W is steep.
  bool hold_at(std::vector<Arc>& arcs, double x0, double x1, double W) const {
    for (int k = segment_from(x0); x0 < x1; ++k) {
      const Segment& s = line_->segments[k];
      const double e = std::min(s.x1_m, x1);
      const Train& sh = line_->of(s).train();
      if (!(sh.resistance(W) >= 0.0 && sh.phi(W) <= traction(W))) return false;
      if (e > x0) {
        const ArcIntegrals h = line_->of(s).hold(W, e - x0);
        arcs.push_back({PhaseKind::kHold, k, x0, e, W, W, h.time_s, h.energy,
                        train_->phi_slope(W) - s.accel_mps2});
      }
      x0 = e;
    }
    return true;
  }

  // The power from rest that passes a cap W < V (below W where the cap begins, above it where it
  // ends or where the power reaches V) ends where the speed is W, on the line through phi_a(W)
  // (alpha = W: the hold at W begins inside a segment), holds W to the cap's end and powers to V
  // (leave_cap); the hold at V begins there. The first such cap only; another one the power
  // passes is left to the certificate.
  RunStatus cap_power_from_rest() {
    const double x_end = line_->segments.back().x1_m;
    for (const CapStretch& c : *caps_) {
      if (!(c.x0_m < x_power_end_)) break;
      if (!(c.limit_mps < V_)) continue;
      const double W = c.limit_mps;
      const auto v_in = c.x0_m <= power_.front().x0_m ? std::optional<double>(0.0) : power_speed_at(c.x0_m);
      const auto v_out = power_speed_at(std::min(c.x1_m, x_power_end_));
      if (!v_in || !v_out || !(*v_out > W)) continue;  // the power stays below this cap
      if (!(*v_in < W) || !(c.x1_m < x_end)) break;
      int i = 0;
      while (i < static_cast<int>(power_.size()) && !(power_[i].v1_mps >= W)) ++i;
      if (i == static_cast<int>(power_.size())) break;
      const Arc a = power_[i];
      const ArcIntegrals part = power_arc(a, a.v0_mps, W);
      const double x_w = a.x0_m + part.distance_m;
      if (!(x_w >= c.x0_m && x_w < c.x1_m)) break;
      // Where the power reaches W on a downhill steep at W, no hold at W with traction can
      // follow: the power is left as it is, for the power - coast switch of the steep downhill
      // (its interruption cuts the power before W); a run that still passes W is refused by the
      // certificate.
      if (power_reaches_cap_on_a_steep_downhill(a, W)) break;
      const std::string where = "track.speed_limit: the limit of " + fmt(W) + " m/s from x = " + fmt(c.x0_m) + " m";
      power_.resize(i + 1);
      power_.back().x1_m = x_w;
      power_.back().v1_mps = W;
      power_.back().time_s = part.time_s;
      power_.back().energy = part.energy;
      set_power_lines((line_->of(line_->segments[a.segment]).train().phi(W) + mu_) / W);
      std::vector<Arc> rest;
      if (!hold_at(rest, x_w, c.x1_m, W)) {
        message_ = where + ": the hold at the limit after the power from rest is on a segment steep at the limit" +
                   " (a hold at the limit, not yet solved here)";
        return RunStatus::kUnsupported;
      }
      const auto x_b = leave_cap(rest, c.x1_m, W, true);
      if (!x_b) {
        message_ = where + ": full power after it does not reach the hold speed " + fmt(V_) +
                   " m/s on a segment where the hold can resume (a hold at the limit, not yet solved here)";
        return RunStatus::kUnsupported;
      }
      power_.insert(power_.end(), rest.begin(), rest.end());
      x_power_end_ = *x_b;
      power_end_segment_ = power_.back().segment;
      power_capped_ = true;
      capped_power_w_ = W;
      capped_power_x0_ = c.x0_m;
      power_after_cap_x0_ = c.x1_m;
      break;
    }
    return RunStatus::kOk;
  }

  // The power from rest's arc `a` reaches the cap W on a segment steep at W (r_a(W) < 0), and a
  // steep downhill begins before the power's end at V (its interruption may cut the power into a
  // coast: the power - coast switch, which is then the run's shape instead of a hold at W).
  bool power_reaches_cap_on_a_steep_downhill(const Arc& a, double W) const {
    if (a.force || !(line_->of(line_->segments[a.segment]).train().resistance(W) < 0.0)) return false;
    for (int k = a.segment; k <= power_end_segment_; ++k)
      if (steep_down(line_->segments[k])) return true;
    return false;
  }

  // The cap below V that add_caps() holds on all of [x0, x1) (x0 after its start): a cap after
  // the power from rest, ending before x_n, with no adjacent cap below V; nullptr where none.
  const CapStretch* held_cap(double x0, double x1) const {
    if (!caps_) return nullptr;
    const double x_end = line_->segments.back().x1_m;
    for (size_t i = 0; i < caps_->size(); ++i) {
      const CapStretch& c = (*caps_)[i];
      if (!(c.limit_mps < V_) || c.x0_m < x_power_end_ || !(c.x1_m < x_end)) continue;
      if ((i > 0 && (*caps_)[i - 1].limit_mps < V_) ||
          (i + 1 < caps_->size() && (*caps_)[i + 1].limit_mps < V_))
        continue;
      if (c.x0_m < x0 && x1 <= c.x1_m) return &c;
    }
    return nullptr;
  }

  // The coast from the hold at W at x_a (alpha = W: the line through phi_a(W), slope
  // (phi_a(W) + mu) / W; the Hamiltonian is continuous where it leaves the hold inside a
  // segment), below W on the segments before the stretch steep at W from segment j0, until the
  // speed is W again on that stretch (before x_stretch_end): alpha there, which the braking hold
  // at W after it needs to be 0 (its entry inside a segment, as for the braking hold at a cap
  // >= V, finish_cap()). nullopt where the coast stops or does not return to W on the stretch.
  std::optional<double> dip_residual(std::vector<Arc>& arcs, double x_a, int j0, double x_stretch_end,
                                     double W, double& p) const {
    arcs.clear();
    const int n_seg = static_cast<int>(line_->segments.size());
    int k = segment_from(x_a);
    double x = x_a, v = W, alpha = W;
    double lambda = (line_->of(line_->segments[k]).train().phi(W) + mu_) / W;
    for (; k < n_seg && x < x_stretch_end; ++k) {
      const Segment& s = line_->segments[k];
      const PhaseIntegrals& I = line_->of(s);
      const double len = s.x1_m - x;
      if (k >= j0) {
        // On the stretch steep at W (v_eq > W): the coast speeds up towards v_eq through W.
        if (!(v < W)) {
          p = x;
          return alpha;
        }
        const ArcIntegrals c = I.coast(v, W);
        if (c.distance_m <= len) {
          arcs.push_back({PhaseKind::kCoast, k, x, x + c.distance_m, v, W, c.time_s, 0.0, lambda});
          p = x + c.distance_m;
          return (lambda * W - mu_) / I.train().resistance(W);
        }
      }
      if (!(len > 0.0)) continue;
      const double r_in = I.train().resistance(v);
      double w = v;
      if (r_in != 0.0) {
        const auto z = arc_end_speed(I, PhaseKind::kCoast, v, len, line_->equilibrium_of(s));
        if (!z) return std::nullopt;
        w = *z;
      }
      if (w > W) return std::nullopt;  // (not on a segment where W holds without the brake)
      const ArcIntegrals c = I.coast(v, w);
      arcs.push_back({PhaseKind::kCoast, k, x, s.x1_m, v, w, r_in != 0.0 ? c.time_s : len / v, 0.0, lambda});
      if (w != v) alpha = (lambda * w - mu_) / I.train().resistance(w);
      x = s.x1_m;
      v = w;
      if (k + 1 < n_seg) lambda -= alpha / w * (line_->segments[k + 1].accel_mps2 - s.accel_mps2);
    }
    return std::nullopt;
  }

  // The hold at a cap W < V on [x0, x1) (hold_at), where a stretch steep at W (a downhill where
  // r_a(W) < 0: the partial-power hold cannot keep W) is crossed as the hold at V crosses a steep
  // downhill, at hold speed W: a coast from x_a on the hold at W that dips below W and is back at
  // W on the stretch where alpha = 0 (dip_residual, one root in x_a), then the brake holds W
  // (q = a - r(W), no traction; the constraint's multiplier mu / W^2 > 0) to the end of the
  // stretch steep at W (or x1), and the hold at W resumes there (on the constraint the costate
  // may jump). false with why where this does not close: a steep uphill at W, a stretch steep at
  // W where the hold at W begins (entered on the brake), no root, or a brake too weak.
  bool hold_zone(std::vector<Arc>& arcs, double x0, double x1, double W, std::string& why) const {
    const int n_seg = static_cast<int>(line_->segments.size());
    auto seg = [&](int k) -> const Segment& { return line_->segments[k]; };
    auto steep_at_w = [&](int k) { return line_->of(seg(k)).train().resistance(W) < 0.0; };
    double x_hold = x0;  // the hold at W (re)starts here
    while (x_hold < x1) {
      // The next segment steep at W (downhill) inside [x_hold, x1).
      int j0 = segment_from(x_hold);
      while (j0 < n_seg && seg(j0).x0_m < x1 && !steep_at_w(j0)) ++j0;
      const double x_steep = j0 < n_seg && seg(j0).x0_m < x1 ? std::max(seg(j0).x0_m, x_hold) : x1;
      if (!hold_at(arcs, x_hold, x_steep, W)) {
        why = "the hold at the limit is on a segment steep (uphill) at the limit";
        return false;
      }
      if (!(x_steep < x1)) return true;
      const std::string at = "the hold at the limit meets the downhill steep at it from x = " + fmt(x_steep) + " m";
      if (!(x_steep > x_hold)) {
        why = at + " where the hold begins (a braking hold entered on the brake)";
        return false;
      }
      int j1 = j0;
      while (j1 + 1 < n_seg && seg(j1 + 1).x0_m < x1 && steep_at_w(j1 + 1)) ++j1;
      const double x_stretch_end = std::min(seg(j1).x1_m, x1);
      std::vector<Arc> dip;
      double p = kNoValue;
      auto F = [&](double x_a) { return dip_residual(dip, x_a, j0, x_stretch_end, W, p); };
      const auto f0 = F(x_steep);
      if (!f0 || !(*f0 > 0.0)) {
        why = at + ": no coast from the hold at the limit enters its braking hold";
        return false;
      }
      const BackBracket br = bracket_backwards(F, x_steep, *f0, x_hold, 60);
      auto Fv = [&](double x_a) { return F(x_a).value_or(kNoValue); };
      const auto x_a = br.found() ? root(Fv, br.x_out, br.x_in, br.f_out, br.f_in) : std::nullopt;
      const auto f_root = x_a ? F(*x_a) : std::nullopt;
      if (!f_root || !(std::abs(*f_root) <= 1e-6 * W) || dip.empty()) {
        why = at + ": no coast point on the hold at the limit before it reaches the limit again on it with "
                   "alpha = 0 (the braking hold's entry)";
        return false;
      }
      // The hold at W (hold_at above, to x_steep) ends at x_a instead.
      while (!arcs.empty() && arcs.back().kind == PhaseKind::kHold && !arcs.back().braking &&
             arcs.back().x0_m >= *x_a && arcs.back().x0_m >= x_hold)
        arcs.pop_back();
      if (!arcs.empty() && arcs.back().kind == PhaseKind::kHold && !arcs.back().braking && arcs.back().x1_m > *x_a) {
        Arc& h = arcs.back();
        const ArcIntegrals hi = line_->of(seg(h.segment)).hold(W, *x_a - h.x0_m);
        h.x1_m = *x_a;
        h.time_s = hi.time_s;
        h.energy = hi.energy;
      }
      arcs.insert(arcs.end(), dip.begin(), dip.end());
      // The braking hold from p to the end of the stretch.
      const double Q = train_->brake_mps2;
      double x = p;
      for (int k = segment_from(p); k <= j1 && x < x_stretch_end; ++k) {
        const double e = std::min(seg(k).x1_m, x_stretch_end);
        if (!(Q + line_->of(seg(k)).train().resistance(W) >= 0.0)) {
          why = at + ": the brake cannot hold the limit on it";
          return false;
        }
        if (e > x)
          arcs.push_back({PhaseKind::kHold, k, x, e, W, W, (e - x) / W, 0.0, mu_ / W, false, kNoValue, true});
        x = std::max(x, e);
      }
      x_hold = x_stretch_end;
    }
    return true;
  }

  // ---- A coast across steep downhills into a zone below V (docs/inner-solver.md "Graded
  // track", "a coast into a zone below the hold speed") ----
  //
  // Where an interruption of the hold at V (a coast across steep downhills, dipping below V on
  // the uphills between them) would pass the start of a zone W < V, the hold at W cannot begin
  // there (the train is not at V). The run then coasts from x_a on the hold at V (alpha = V, the
  // tangent line) into the zone below W, meets W at p on a downhill steep at W inside it, and the
  // brake holds W from p to the zone's end, where the cap rises (finish_cap(): alpha = 0 at p,
  // H continuous at the entry inside a segment; alpha may jump up where the limit changes); a coast
  // from there returns to V. x_a is the root of alpha(p).

  // The coast from (x_a, V) until it meets W inside the zone c on a segment steep at W: alpha
  // there (the braking hold needs 0). nullopt where x_a is not on a hold at V, the coast stops,
  // enters the zone at or above W, or leaves it without meeting W.
  std::optional<double> zone_entry_residual(Interruption& in, double x_a, const CapStretch& c) const {
    in.arcs.clear();
    in.capped = in.touch = false;
    const int n_seg = static_cast<int>(line_->segments.size());
    const double W = c.limit_mps;
    int k = segment_from(x_a);
    if (steep(line_->segments[k])) return std::nullopt;
    double x = x_a, v = V_, alpha = V_;
    double lambda = hold_lambda(line_->segments[k]);
    for (; k < n_seg; ++k) {
      const Segment& s = line_->segments[k];
      const PhaseIntegrals& I = line_->of(s);
      const double len = s.x1_m - x;
      if (!(len > 0.0)) continue;
      const double veq = line_->equilibrium_of(s);
      if (x < c.x0_m && c.x0_m < s.x1_m) {
        const auto z = arc_end_speed(I, PhaseKind::kCoast, v, c.x0_m - x, veq);
        if (!z || !(*z < W)) return std::nullopt;
      }
      if (s.x1_m > c.x0_m && I.train().resistance(W) < 0.0 && v < W) {
        const ArcIntegrals cw = I.coast(v, W);
        const double p = x + cw.distance_m;
        if (p >= c.x0_m && p <= std::min(s.x1_m, c.x1_m)) {
          in.arcs.push_back({PhaseKind::kCoast, k, x, p, v, W, cw.time_s, 0.0, lambda});
          in.capped = true;
          in.cap_entry_m = p;
          in.cap_mps = W;
          in.cap_segment = k;
          in.cap_alpha_in = (lambda * W - mu_) / I.train().resistance(W);
          in.crossed_last = k;
          return in.cap_alpha_in;
        }
      }
      double w = v;
      if (I.train().resistance(v) != 0.0) {
        const auto z = arc_end_speed(I, PhaseKind::kCoast, v, len, veq);
        if (!z) return std::nullopt;
        w = *z;
      }
      const ArcIntegrals a = I.coast(v, w);
      in.arcs.push_back({PhaseKind::kCoast, k, x, s.x1_m, v, w, w != v ? a.time_s : len / v, 0.0, lambda});
      if (w != v) alpha = (lambda * w - mu_) / I.train().resistance(w);
      x = s.x1_m;
      v = w;
      if (!(x < c.x1_m) || k + 1 >= n_seg) return std::nullopt;
      lambda -= alpha / w * (line_->segments[k + 1].accel_mps2 - s.accel_mps2);
    }
    return std::nullopt;
  }

  // Full power from (x2, W), W < V, where the brake held W to the zone's end x2 (the costate
  // may jump there, a limit change): to V on a segment the hold can resume on (leave_cap(), the
  // lines back from the tangent at V), or, where the power would reach V on a downhill steep at
  // V, to x_s and a coast from there (alpha = v at x_s: H continuous at the switch inside a
  // segment, the line through phi_a(v_s)) that passes V on the downhill and is back at V with
  // alpha = V (x_s its root, as the power - coast switch from rest). The arcs and x_b; nullopt
  // where neither closes.
  std::optional<double> power_out_of_zone(std::vector<Arc>& out, double x2, double W) const {
    out.clear();
    if (const auto x_b = leave_cap(out, x2, W)) return x_b;
    const int n_seg = static_cast<int>(line_->segments.size());
    if (W < force_speed()) return std::nullopt;
    // Full power from (x2, W) up to V: where it reaches V (on a steep downhill at V).
    double x = x2, v = W;
    int k_v = -1;
    double x_v = kNoValue;
    for (int k = segment_from(x2); k < n_seg && k_v < 0; ++k) {
      const Segment& s = line_->segments[k];
      const PhaseIntegrals& I = line_->of(s);
      const double len = s.x1_m - x;
      if (!(len > 0.0)) continue;
      if (!(V_ < I.top_speed_mps())) return std::nullopt;
      const ArcIntegrals full = I.power(v, V_);
      if (full.distance_m <= len) {
        if (!steep_down(s)) return std::nullopt;  // leave_cap's case (it failed otherwise)
        k_v = k;
        x_v = x + full.distance_m;
        break;
      }
      const auto w = arc_end_speed(I, PhaseKind::kPower, v, len, line_->equilibrium_of(s));
      if (!w) return std::nullopt;
      x = s.x1_m;
      v = *w;
    }
    if (k_v < 0) return std::nullopt;
    // The power to x_s, then the coast; alpha - V where the coast is back at V.
    std::vector<Arc> arcs;
    double x_b = kNoValue;
    auto F = [&](double x_s) -> std::optional<double> {
      arcs.clear();
      double xx = x2, vv = W;
      int k = segment_from(x2);
      for (; k < n_seg; ++k) {
        const Segment& s = line_->segments[k];
        const PhaseIntegrals& I = line_->of(s);
        const double e = std::min(s.x1_m, x_s);
        if (e > xx) {
          const auto w = arc_end_speed(I, PhaseKind::kPower, vv, e - xx, line_->equilibrium_of(s));
          if (!w) return std::nullopt;
          const ArcIntegrals a = I.power(vv, *w);
          arcs.push_back({PhaseKind::kPower, k, xx, e, vv, *w, a.time_s, a.energy});
          xx = e;
          vv = *w;
        }
        if (!(xx < x_s)) break;
      }
      if (k >= n_seg || !(vv > 0.0)) return std::nullopt;
      if (xx >= line_->segments[k].x1_m) ++k;
      const size_t n_power = arcs.size();
      double lambda = (line_->of(line_->segments[k]).train().phi(vv) + mu_) / vv, alpha = vv;
      const double lambda_s = lambda;
      const int k_s = k;
      for (; k < n_seg; ++k) {
        const Segment& s = line_->segments[k];
        const PhaseIntegrals& I = line_->of(s);
        const double len = s.x1_m - xx;
        if (!(len > 0.0)) continue;
        if (!steep(s) && vv > V_) {
          const ArcIntegrals c = I.coast(vv, V_);
          if (c.distance_m <= len) {
            arcs.push_back({PhaseKind::kCoast, k, xx, xx + c.distance_m, vv, V_, c.time_s, 0.0, lambda});
            x_b = xx + c.distance_m;
            // The power's lines back from the switch (alpha continuous across the changes).
            double lam = lambda_s;
            int k_prev = k_s;
            for (int i = static_cast<int>(n_power) - 1; i >= 0; --i) {
              Arc& a = arcs[i];
              const Segment& si = line_->segments[a.segment];
              if (a.segment != k_prev) {
                const double u = a.v1_mps;
                const Train& sh_next = line_->of(line_->segments[k_prev]).train();
                const double al = u * (traction(u) - (lam * u - mu_)) / (traction(u) - sh_next.phi(u));
                lam += al / u * (line_->segments[k_prev].accel_mps2 - si.accel_mps2);
                k_prev = a.segment;
              }
              a.lambda = lam;
            }
            return (lambda * V_ - mu_) / I.train().resistance(V_) - V_;
          }
        }
        if (steep_up(s) || (!steep(s) && !(vv > V_))) return std::nullopt;
        const auto w = arc_end_speed(I, PhaseKind::kCoast, vv, len, line_->equilibrium_of(s));
        if (!w) return std::nullopt;
        const ArcIntegrals c = I.coast(vv, *w);
        arcs.push_back({PhaseKind::kCoast, k, xx, s.x1_m, vv, *w, c.time_s, 0.0, lambda});
        if (*w != vv) alpha = (lambda * *w - mu_) / I.train().resistance(*w);
        xx = s.x1_m;
        vv = *w;
        if (k + 1 < n_seg) lambda -= alpha / *w * (line_->segments[k + 1].accel_mps2 - s.accel_mps2);
      }
      return std::nullopt;
    };
    const auto f0 = F(x_v);
    if (!f0) return std::nullopt;
    const BackBracket br = bracket_backwards(F, x_v, *f0, x2, 60);
    if (!br.found()) return std::nullopt;
    auto Fv = [&](double xs) { return F(xs).value_or(kNoValue); };
    const auto x_s = root(Fv, br.x_out, br.x_in, br.f_out, br.f_in);
    if (!x_s) return std::nullopt;
    const auto f_root = F(*x_s);
    if (!f_root || !(std::abs(*f_root) <= 1e-6 * V_)) return std::nullopt;
    out = arcs;
    return x_b;
  }

  // A coast arc of `arcs` above the cap c inside it (the speed at the cap's edges where an arc
  // crosses one: every arc's speed is monotone).
  bool coast_exceeds(const std::vector<Arc>& arcs, const CapStretch& c) const {
    for (const Arc& a : arcs) {
      if (a.kind != PhaseKind::kCoast || !(a.x1_m > c.x0_m) || !(a.x0_m < c.x1_m)) continue;
      const Segment& s = line_->segments[a.segment];
      auto at = [&](double x) {
        if (x <= a.x0_m) return a.v0_mps;
        if (x >= a.x1_m) return a.v1_mps;
        return arc_end_speed(line_->of(s), PhaseKind::kCoast, a.v0_mps, x - a.x0_m, line_->equilibrium_of(s))
            .value_or(std::max(a.v0_mps, a.v1_mps));
      };
      if (std::max(at(c.x0_m), at(c.x1_m)) > c.limit_mps) return true;
    }
    return false;
  }

  // Every zone W < V (after the power from rest, before x_n, no adjacent zone below V) with a
  // downhill steep at W whose start an interruption passes: where the coast into it closes (a
  // root of zone_entry_residual, the braking hold to the zone's end and the coast back to V), it
  // replaces the interruptions it overlaps. Where it does not, the run is left as it was (add_caps()
  // or the certificate refuses it by name, as before).
  void coast_into_zones() {
    const double x_end = line_->segments.back().x1_m;
    const int n_seg = static_cast<int>(line_->segments.size());
    for (size_t i = 0; i < caps_->size(); ++i) {
      const CapStretch& c = (*caps_)[i];
      const double W = c.limit_mps;
      if (!std::isfinite(W) || c.x0_m < x_power_end_ || !(c.x1_m < x_end)) continue;
      if ((i > 0 && (*caps_)[i - 1].limit_mps < V_) || (i + 1 < caps_->size() && (*caps_)[i + 1].limit_mps < V_))
        continue;
      // Below V: an interruption passes the zone's start (the hold at V does not reach it). At or
      // above V: an interruption's coast exceeds W inside the zone (the braking hold of
      // finish_cap() did not close on it).
      const bool passed = std::any_of(interruptions_.begin(), interruptions_.end(), [&](const Interruption& p) {
        if (p.at_cap || p.capped || !(p.x_a_m < c.x0_m)) return false;
        return W < V_ ? p.x_b_m > c.x0_m : coast_exceeds(p.arcs, c);
      });
      if (!passed) continue;
      // The coast begins after the power from rest (and after a first interruption that cuts it)
      // and after the last zone below V before this one (its hold at W and power back to V).
      double x_floor = x_power_end_;
      if (!uncut_power_.empty() && !interruptions_.empty()) x_floor = std::max(x_floor, interruptions_.front().x_b_m);
      for (size_t j = 0; j < i; ++j)
        if ((*caps_)[j].limit_mps < V_) x_floor = std::max(x_floor, (*caps_)[j].x1_m);
      if (!(x_floor < c.x0_m)) continue;
      Interruption in;
      in.kind = PhaseKind::kCoast;
      in.stretch_first = in.stretch_last = segment_from(c.x0_m);
      auto F = [&](double x_a) { return zone_entry_residual(in, x_a, c); };
      auto Fv = [&](double x_a) { return F(x_a).value_or(kNoValue); };
      // Back from the zone's start in steps of 50 m to the first sign change between two points
      // where the coast meets W in the zone (it is undefined nearer the zone, where the coast
      // enters it above W, and further back, where it no longer meets W).
      const double step = 50.0;
      std::optional<double> x_root;
      double x_prev = kNoValue, f_prev = kNoValue;
      for (double x_a = c.x0_m - step; x_a > x_floor - step && !x_root; x_a -= step) {
        x_a = std::max(x_a, x_floor);
        const auto f = F(x_a);
        if (f && !std::isnan(f_prev) && (*f < 0.0) != (f_prev < 0.0))
          x_root = root(Fv, x_a, x_prev, *f, f_prev);
        x_prev = f ? x_a : kNoValue;
        f_prev = f ? *f : kNoValue;
        if (x_a <= x_floor) break;
      }
      if (!x_root) continue;
      const auto f_root = F(*x_root);
      if (!f_root || !in.capped || !(std::abs(*f_root) <= 1e-6 * W)) continue;
      in.x_a_m = *x_root;
      in.x_free_m = x_floor;
      const std::string saved_message = message_;
      const std::string where = "the zone of " + fmt(W) + " m/s from x = " + fmt(c.x0_m) + " m";
      if (finish_cap(in, where) != RunStatus::kOk) {
        message_ = saved_message;
        continue;
      }
      // The interruptions it overlaps are replaced; the hold at V between it and the next one
      // must not be steep.
      std::vector<Interruption> kept;
      for (const Interruption& p : interruptions_)
        if (p.x_b_m <= in.x_a_m || p.x_a_m >= in.x_b_m) kept.push_back(p);
      double x_next = coast_limit_;
      for (const Interruption& p : kept)
        if (p.x_a_m >= in.x_b_m) x_next = std::min(x_next, p.x_a_m);
      bool steep_hold = !(in.x_b_m < x_next);
      for (int k = segment_from(in.x_b_m); k < n_seg && line_->segments[k].x0_m < x_next && !steep_hold; ++k)
        if (steep(line_->segments[k]) && held_cap(line_->segments[k].x0_m, line_->segments[k].x1_m) == nullptr)
          steep_hold = true;
      if (steep_hold) {
        message_ = saved_message;
        continue;
      }
      auto pos = std::find_if(kept.begin(), kept.end(), [&](const Interruption& p) { return p.x_a_m > in.x_a_m; });
      kept.insert(pos, std::move(in));
      interruptions_ = std::move(kept);
      x_free_ = std::max(x_power_end_, interruptions_.back().x_b_m);
    }
  }

  // Every cap stretch below V after the power from rest (and ending before x_n) as an
  // interruption of the hold; a cap the run does not reach at V (on the power from rest, in the
  // final coast or brake) is left to the certificate, which refuses the run where it exceeds it.
  RunStatus add_caps() {
    const double x_end = line_->segments.back().x1_m;
    bool added = false;
    const std::string tail = " (a hold at the limit, not yet solved here)";
    for (size_t i = 0; i < caps_->size(); ++i) {
      const CapStretch& c = (*caps_)[i];
      if (!(c.limit_mps < V_) || c.x0_m < x_power_end_ || !(c.x1_m < x_end)) continue;
      if ((i > 0 && (*caps_)[i - 1].limit_mps < V_) ||
          (i + 1 < caps_->size() && (*caps_)[i + 1].limit_mps < V_)) {
        // Adjacent caps both below V: not yet a solved shape (the certificate refuses it).
        continue;
      }
      // A coast across steep downhills that enters the cap below W and meets W inside it (a
      // braking hold at W to where the cap rises, finish_cap()) holds it already.
      if (std::any_of(interruptions_.begin(), interruptions_.end(), [&](const Interruption& p) {
            return p.capped && p.cap_mps == c.limit_mps && p.x_a_m < c.x0_m && p.cap_entry_m >= c.x0_m &&
                   p.cap_entry_m < c.x1_m;
          }))
        continue;
      const std::string where = "track.speed_limit: the limit of " + fmt(c.limit_mps) +
                                " m/s from x = " + fmt(c.x0_m) + " m";
      Interruption in;
      in.at_cap = true;
      in.kind = PhaseKind::kCoast;
      in.cap_x0_m = c.x0_m;
      in.cap_x1_m = c.x1_m;
      in.cap_mps = c.limit_mps;
      // The hold at V before it resumes after the previous interruption.
      double x_lo = x_power_end_;
      for (const Interruption& p : interruptions_)
        if (p.x_a_m < c.x0_m) x_lo = std::max(x_lo, p.x_b_m);
      if (!(x_lo < c.x0_m)) {
        message_ = where + ": the hold at " + fmt(V_) + " m/s does not resume before it" + tail;
        return RunStatus::kUnsupported;
      }
      std::vector<Arc> arcs;
      auto F = [&](double x_a) { return approach_residual(arcs, x_a, c.x0_m, c.limit_mps); };
      const auto f0 = F(c.x0_m);
      if (!f0 || !(*f0 > 0.0)) return RunStatus::kFailed;
      const BackBracket br = bracket_backwards(F, c.x0_m, *f0, x_lo, 60);
      if (!br.found()) {
        message_ = where + ": the coast from the hold at " + fmt(V_) +
                   " m/s cannot reach it at the limit after the previous piece" + tail;
        return RunStatus::kUnsupported;
      }
      auto Fv = [&](double x_a) { return F(x_a).value_or(kNoValue); };
      const auto x_a = root(Fv, br.x_out, br.x_in, br.f_out, br.f_in);
      if (!x_a) return RunStatus::kFailed;
      const auto f_root = F(*x_a);
      if (!f_root || !(std::abs(*f_root) <= 1e-6) || arcs.empty()) return RunStatus::kFailed;
      arcs.back().x1_m = c.x0_m;  // W exactly where the cap begins (the root's rounding)
      in.x_a_m = *x_a;
      in.arcs = arcs;
      std::string why;
      if (!hold_zone(in.arcs, c.x0_m, c.x1_m, c.limit_mps, why)) {
        message_ = where + ": " + why + tail;
        return RunStatus::kUnsupported;
      }
      const auto x_b = leave_cap(in.arcs, c.x1_m, c.limit_mps);
      if (!x_b || !(*x_b < coast_limit_)) {
        message_ = where + ": full power after it does not reach the hold speed " + fmt(V_) +
                   " m/s on a segment where the hold can resume" + tail;
        return RunStatus::kUnsupported;
      }
      in.x_b_m = *x_b;
      // No steep segment (at V) within the piece: its interruptions are not merged with it.
      for (const Segment& s : line_->segments) {
        // (Inside the cap the train holds W: a stretch there is hold_zone()'s.)
        const bool in_zone = s.x0_m >= c.x0_m && s.x1_m <= c.x1_m;
        if (s.x1_m > in.x_a_m && s.x0_m < in.x_b_m && steep(s) && !in_zone) {
          message_ = where + ": a segment steep at the hold speed " + fmt(V_) +
                     " m/s from x = " + fmt(s.x0_m) + " m lies between the coast before it and the power after it" +
                     tail;
          return RunStatus::kUnsupported;
        }
      }
      auto pos = std::find_if(interruptions_.begin(), interruptions_.end(),
                              [&](const Interruption& p) { return p.x_a_m > in.x_a_m; });
      if ((pos != interruptions_.end() && pos->x_a_m < in.x_b_m) ||
          (pos != interruptions_.begin() && std::prev(pos)->x_b_m > in.x_a_m)) {
        message_ = where + ": the piece at the limit overlaps the one before or after it" + tail;
        return RunStatus::kUnsupported;
      }
      interruptions_.insert(pos, std::move(in));
      added = true;
    }
    if (added) x_free_ = std::max(x_free_, interruptions_.back().x_b_m);
    return RunStatus::kOk;
  }

  // interrupt() for a pinned block's hold (interrupt_block): x_a in [x_free, start of the
  // stretch], never on a power from rest, and the hold resumes before x_stop (an interruption
  // that would resume after the pin is no root). Additive (pinsteep).
  RunStatus interrupt_before(Interruption& in, double x_free, double x_stop) {
    const double g_s = line_->segments[in.stretch_first].x0_m;
    const std::string where = std::string("the steep ") +
                              (in.kind == PhaseKind::kCoast ? "downhill" : "uphill") +
                              " from x = " + fmt(g_s) + " m in a pinned block (hold speed " + fmt(V_) + " m/s)";
    auto F = [&](double x_a) -> std::optional<double> {
      const auto r = interruption_residual(in, x_a);
      if (r && !(in.x_b_m < x_stop)) return std::nullopt;
      return r;
    };
    const auto f0 = F(g_s);
    if (!f0) {
      message_ = where + ": the hold does not resume after it before x = " + fmt(x_stop) + " m";
      return RunStatus::kUnsupported;
    }
    const BackBracket br = bracket_backwards(F, g_s, *f0, x_free, 60);
    if (!br.found()) {
      message_ = where + ": no coast or power point after x = " + fmt(x_free) + " m lets the hold resume";
      return RunStatus::kUnsupported;
    }
    return resume_root(F, br, in, where);
  }

  const Line* line_;
  const Train* train_;
  double V_, mu_;
  std::vector<Arc> power_, tail_;
  std::vector<Interruption> interruptions_;
  bool blocked_by_previous_ = false;  // the last interrupt() found no point after the previous one
  // interrupt() (the unpinned run with caps) ends a coast at a cap it would pass (Interruption::
  // capped); elsewhere interruption_residual() is unchanged.
  bool cap_coasts_ = false;
  double x_power_end_ = 0.0, x_free_ = 0.0, coast_limit_ = 0.0;
  std::vector<Arc> uncut_power_;                  // the power before a power - coast switch
  std::pair<double, double> uncut_power_end_{};  // its end and its segment
  int power_end_segment_ = 0;
  double brake_speed_ = kNoValue;
  double lambda_coast_start_ = kNoValue;
  std::string message_;
  bool final_caps_ = true, final_caps_met_ = false;  // final_coast_into_cap()
  const std::vector<CapStretch>* caps_ = nullptr;
  bool capped_ = false;  // V_ is the highest cap, below the speed whose psi is mu_
  bool power_capped_ = false;  // power_ holds a cap it passes and powers to V after it
  double capped_power_w_ = kNoValue, capped_power_x0_ = kNoValue;  // that cap
  double power_after_cap_x0_ = kNoValue;  // its end, where the power after it begins
  std::vector<CapStretch> block_caps_;  // interrupt_block_at_caps: the caps before its x_stop
  mutable std::vector<BrakeCurve> curves_;  // brake_curves(), once
  mutable bool curves_done_ = false;
};

struct RunResult {
  RunStatus status = RunStatus::kFailed;
  double x_coast_m = kNoValue;
  double time_s = kNoValue;
  std::string message;
};

// The run at V whose brake stops at x_n.
RunResult run_at(const Line& line, Run& run) {
  RunResult out;
  out.status = run.prepare();
  out.message = run.message();
  if (out.status != RunStatus::kOk) return out;
  out.status = RunStatus::kFailed;
  const double x_end = line.segments.back().x1_m;
  auto f = [&](double xc) { return run.finish(xc); };
  double f_lo = f(run.x_free_m());
  // Where the final coast must begin before an interruption, it replaces it.
  while (!(f_lo < 0.0) && run.interrupted()) {
    run.drop_last_interruption();
    f_lo = f(run.x_free_m());
  }
  if (!(f_lo < 0.0)) {
    if (!std::isnan(f_lo)) out.status = RunStatus::kNoHold;
    return out;
  }
  const double x_free = run.x_free_m(), x_hi = run.coast_limit_m();
  const double f_hi = x_hi < x_end ? f(x_hi) : f(x_end);
  if (!(f_hi >= 0.0)) {
    out.status = RunStatus::kUnsupported;
    out.message = "the final coast from the start of the steep section at x = " + fmt(x_hi) +
                  " m stops before x_n";
    return out;
  }
  const auto xc = root(f, x_free, x_hi, f_lo, f_hi);
  if (!xc) return out;
  const double miss = run.finish(*xc);
  if (!(std::abs(miss) <= 1e-9 * (x_end - line.segments.front().x0_m))) {
    // The stop residual jumps where the final coast begins to meet a cap (a tail that does not
    // close for the first coasts that reach it, or a touch): the run without the final coast's
    // braking holds, as before (the certificate refuses it where it passes the cap).
    if (run.final_caps_met()) {
      run.stop_final_caps();
      return run_at(line, run);
    }
    return out;
  }
  out.status = RunStatus::kOk;
  out.x_coast_m = *xc;
  out.time_s = run.time_s();
  return out;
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

// An active window: block i + 1 begins at this signal.
struct GradedPin {
  int signal = 0;
  BoundKind bound = BoundKind::kLatest;
};

// The arcs of a run of tangent blocks and what the certificate and the strategy need of them:
// per block its mu, hold speed and lambda (at its hold), the pins between them.
struct RunBlocks {
  std::vector<Arc> arcs;
  std::vector<double> mu, hold_speed, lambda;  // one per block
  std::vector<GradedPin> pins;                 // blocks - 1, by signal
  double brake_speed = kNoValue;
  bool pinned(int j) const {
    for (const GradedPin& p : pins)
      if (p.signal == j) return true;
    return false;
  }
};

// The first speed limit (or the maximum speed) that the arcs exceed, as the refusal; nullopt
// when they keep every limit. Every arc's speed is monotone (one segment, one control), so its
// highest speed is at an end.
std::optional<Strategy> binding_limit(const Train& train, const Track& track,
                                      const std::vector<Arc>& arcs, double V,
                                      const std::string& hold_label, const Line* line = nullptr) {
  for (const Arc& a : arcs) {
    const double v_top = std::max(a.v0_mps, a.v1_mps);
    const double x_top = a.v0_mps >= a.v1_mps ? a.x0_m : a.x1_m;
    // The highest speed on the part of the arc inside [x0, x1): at the arc's fastest end where
    // that end lies inside, else at the limit's edge nearest it. The speed at an edge inside
    // the arc is the end speed of the same arc cut there (power and coast, with the line's
    // closed forms); elsewhere (brake, force traction, no line) the arc's top speed, which may
    // refuse a run that keeps the limit but never accepts one that does not.
    auto top_inside = [&](double x0, double x1, double& at) {
      at = x_top;
      if (x_top >= x0 && x_top <= x1) return v_top;
      if (line == nullptr || a.force || a.v0_mps == a.v1_mps ||
          (a.kind != PhaseKind::kPower && a.kind != PhaseKind::kCoast))
        return v_top;
      const double x_edge = x_top < x0 ? x0 : x1;
      const Segment& s = line->segments[a.segment];
      const auto v_edge =
          Run::arc_end_speed(line->of(s), a.kind, a.v0_mps, x_edge - a.x0_m, line->equilibrium_of(s));
      if (!v_edge) return v_top;
      at = x_edge;
      return std::max(*v_edge, std::min(a.v0_mps, a.v1_mps));
    };
    // The limit exceeded by the largest factor (the maximum speed everywhere).
    double ratio = v_top / train.max_speed_mps, limit = train.max_speed_mps, v_seen = v_top;
    double limit_at = a.x0_m, seen_at = x_top;
    bool from_track = false;
    for (size_t i = 0; i < track.speed_limits.size(); ++i) {
      const double x0 = track.speed_limits[i].start_m;
      const double x1 = i + 1 < track.speed_limits.size() ? track.speed_limits[i + 1].start_m
                                                           : track.signals_m.back();
      const double w = track.speed_limits[i].limit_mps;
      if (x1 <= a.x0_m || x0 >= a.x1_m || !(v_top > w)) continue;
      double at = x_top;
      const double v_in = top_inside(std::max(x0, a.x0_m), std::min(x1, a.x1_m), at);
      if (v_in / w > ratio) {
        ratio = v_in / w;
        limit = w;
        limit_at = x0;
        v_seen = v_in;
        seen_at = at;
        from_track = true;
      }
    }
    if (ratio > 1.0 + 1e-12) {
      return failed(SolveStatus::kInvalidInput,
                    std::string(from_track ? "track.speed_limit: the limit of " : "train.max_speed: the maximum speed of ") +
                        fmt(limit) + " m/s" + (from_track ? " from x = " + fmt(limit_at) + " m" : std::string()) +
                        " binds (the run without it reaches " + fmt(v_seen) + " m/s at x = " +
                        fmt(seen_at) + " m on " +
                        (limit < V ? std::string("a hold speed above the limit, ") + hold_label + " m/s"
                                   : std::string("a ") + to_string(a.kind) + " arc above the " + hold_label + " m/s") +
                        "); binding speed limits are not yet solved exactly (`ttsep reference` "
                        "solves them)");
    }
  }
  return std::nullopt;
}

// Whether the arcs exceed a cap (at an arc's end inside it, a conservative test) whose stretch
// contains a downhill steep at it (r_a(W) < 0): a cap that a braking hold may keep.
bool exceeds_a_limit_over_a_steep_downhill(const Line& line, const std::vector<CapStretch>& caps,
                                           const std::vector<Arc>& arcs) {
  for (const CapStretch& c : caps) {
    if (!std::isfinite(c.limit_mps)) continue;
    bool exceeded = false;
    for (const Arc& a : arcs)
      if (a.x1_m > c.x0_m && a.x0_m < c.x1_m && std::max(a.v0_mps, a.v1_mps) > c.limit_mps) exceeded = true;
    if (!exceeded) continue;
    for (const Segment& s : line.segments)
      if (s.x1_m > c.x0_m && s.x0_m < c.x1_m && line.of(s).train().resistance(c.limit_mps) < 0.0) return true;
  }
  return false;
}

// Pontryagin's conditions on every arc, the limits kept, every window met (but a pinned one),
// then the strategy. A violated window is returned as kInvalidInput with its violation.
Strategy certify_and_build(const SingleTrainSolver::Options& options, const Train& train,
                           const Track& track, const TimeWindows& windows, const Line& line,
                           const RunBlocks& rb) {
  // Pontryagin's conditions on every arc (docs/theory.md §2.2 with phi_a, §6).
  const int n = track.n_sections();
  const double P = train.power_w_per_kg;
  const std::vector<Arc>& arcs = rb.arcs;
  const double V = rb.hold_speed.front();
  const bool pinned = !rb.pins.empty();
  std::string speeds;
  for (double h : rb.hold_speed) speeds += (speeds.empty() ? "" : ", ") + fmt(h);
  const std::string hold_label = (pinned ? "hold speeds " : "hold speed ") + speeds;
  const double tol = kSignMargin * P;
  auto broken = [&](const std::string& what, const Arc& a) {
    return failed(SolveStatus::kNotConverged,
                  "graded track: " + what + " on the " + to_string(a.kind) + " arc from x = " +
                      fmt(a.x0_m) + " m (" + hold_label + " m/s)");
  };
  // Power on its recorded lines (carried back from the tangent at V, or forward through an
  // interruption), and every hold non-steep.
  for (const Arc& a : arcs) {
    const Train& sh = line.of(line.segments[a.segment]).train();
    const double mu = std::isnan(a.mu) ? rb.mu.front() : a.mu;
    const double Vh = a.v0_mps;
    if (a.kind == PhaseKind::kHold && a.braking) {
      // A braking hold at the cap on a segment steep at it: the brake suffices, and the
      // constraint's multiplier mu / W^2 is positive (holding v by the brake costs mu / v per
      // metre of J + mu T, so the highest speed, the cap, is best).
      const double cap = std::min(track.speed_limit_mps_at(a.x0_m), train.max_speed_mps);
      if (!(Vh == cap && a.v1_mps == Vh && sh.resistance(Vh) < 0.0 &&
            train.brake_mps2 + sh.resistance(Vh) >= 0.0 && mu > 0.0 && a.energy == 0.0))
        return broken("a braking hold off the speed limit", a);
      continue;
    }
    if (a.kind == PhaseKind::kHold &&
        !(sh.resistance(Vh) >= 0.0 && sh.phi(Vh) <= std::min(P, train.force_limit_mps2 * Vh)))
      return broken("a hold where the hold speed is steep", a);
    // A hold at another speed than a block's is a hold at the cap (the limit binds there), below
    // the block's hold speed: psi(W) < mu, the constraint's multiplier positive.
    if (a.kind == PhaseKind::kHold &&
        std::find(rb.hold_speed.begin(), rb.hold_speed.end(), Vh) == rb.hold_speed.end()) {
      const double cap = std::min(track.speed_limit_mps_at(a.x0_m), train.max_speed_mps);
      if (!(Vh == cap && train.psi(Vh) < mu)) return broken("a hold below the hold speed off the speed limit", a);
    }
    if (a.kind == PhaseKind::kPower) {
      // eta = (phi_a - L) / (P - phi_a) >= 0; above a steep uphill's top speed P - phi_a < 0.
      const auto [gmin, gmax] = gap_range(sh, a.lambda, mu, a.v0_mps, a.v1_mps);
      const double mid = 0.5 * (a.v0_mps + a.v1_mps);
      const bool below_top = sh.phi(mid) < std::min(P, train.force_limit_mps2 * mid);
      if (below_top ? gmin < -tol : gmax > tol) return broken("eta < 0 on full power", a);
    }
  }
  // Coast and brake on the lines the run carried across the gradient changes.
  for (const Arc& a : arcs) {
    if (a.kind != PhaseKind::kCoast && a.kind != PhaseKind::kBrake) continue;
    const Train& sh = line.of(line.segments[a.segment]).train();
    const double lambda = a.lambda;
    const double mu = std::isnan(a.mu) ? rb.mu.front() : a.mu;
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

  // Speed limits and the maximum speed: the run is optimal for the limited problem where it
  // keeps them (the limits are then inactive); a binding limit is refused.
  if (auto bound = binding_limit(train, track, arcs, V, hold_label, &line)) return *bound;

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
        st.signal_speeds_mps[next] = a.kind == PhaseKind::kHold ? a.v0_mps : a.v1_mps;
      }
      ++next;
    }
  }
  st.phases.back().x_end_m = track.signals_m.back();
  st.signal_times_s[n] = windows.arrive_s;
  st.signal_speeds_mps[n] = 0.0;
  Strategy worst;  // the most violated window
  for (int j = 1; j < n; ++j) {
    if (std::isnan(st.signal_times_s[j]))
      return failed(SolveStatus::kNotConverged, "graded track: signal " + std::to_string(j) + " not passed");
    const double tj = st.signal_times_s[j];
    if (rb.pinned(j)) continue;  // met by construction (checked by the caller)
    const bool late = windows.has_latest(j) && tj > windows.latest_s[j] + options.window_tolerance_s;
    const bool early = windows.has_earliest(j) && tj < windows.earliest_s[j] - options.window_tolerance_s;
    if (late || early) {
      const double bound = late ? windows.latest_s[j] : windows.earliest_s[j];
      Strategy out = failed(
          SolveStatus::kInvalidInput,
          std::string("windows.") + (late ? "latest_s[" : "earliest_s[") + std::to_string(j) +
              "] = " + fmt(bound, 10) + ": binds on graded track (the train " +
              (pinned ? std::string("with ") + std::to_string(rb.pins.size()) + " pinned windows" : std::string("alone")) +
              " passes at " + fmt(tj, 10) + " s); " +
              (pinned ? "this combination of binding windows on graded track is"
                      : "this binding window on graded track is") +
              " not yet solved exactly (`ttsep reference` solves it)");
      out.violation = Violation{j, late ? BoundKind::kLatest : BoundKind::kEarliest, std::abs(tj - bound)};
      if (out.violation.seconds > worst.violation.seconds) worst = out;
    }
  }
  if (worst.violation.signal > 0) return worst;
  st.status = SolveStatus::kOptimal;
  st.energy = energy;
  st.hold_speeds_mps.assign(n, V);
  st.brake_speed_mps = rb.brake_speed;
  st.d_energy_d_earliest.assign(n + 1, 0.0);
  st.d_energy_d_latest.assign(n + 1, 0.0);
  st.d_energy_d_depart = rb.mu.front();
  st.d_energy_d_arrive = -rb.mu.back();
  Block b;
  b.first_section = 0;
  b.last_section = n - 1;
  b.lambda = rb.lambda.front();
  b.mu = rb.mu.front();
  b.has_hold = true;
  b.shape = "tangent";
  b.hold_speed_mps = V;
  b.hold_length_m = hold_length;
  if (!pinned) {
    st.blocks.push_back(b);
    st.message = "graded track: power, hold, coast, brake with one hold speed on " +
                 std::to_string(line.segments.size()) + " segments";
    int at_limit = 0;  // holds at a cap below V (each cut at the segments: count their starts)
    for (size_t i = 0; i < arcs.size(); ++i)
      if (arcs[i].kind == PhaseKind::kHold && arcs[i].v0_mps != V && (i == 0 || arcs[i - 1].kind != PhaseKind::kHold))
        ++at_limit;
    if (at_limit > 0) st.message += ", holding the speed limit where it is below it (" + std::to_string(at_limit) + " holds)";
    return st;
  }
  // Blocks split at the pins (docs/theory.md §3: dJ/d(bound) = mu+ - mu-).
  const int m = static_cast<int>(rb.pins.size());
  auto first_section = [&](int blk) { return blk == 0 ? 0 : rb.pins[blk - 1].signal; };
  auto end_section = [&](int blk) { return blk == m ? n : rb.pins[blk].signal; };
  for (int blk = 0; blk <= m; ++blk) {
    const double x0 = track.signals_m[first_section(blk)], x1 = track.signals_m[end_section(blk)];
    for (int j = first_section(blk); j < end_section(blk); ++j) st.hold_speeds_mps[j] = rb.hold_speed[blk];
    if (blk > 0) {
      const GradedPin& p = rb.pins[blk - 1];
      st.active.push_back(p.signal);
      st.active_bound.push_back(p.bound);
      (p.bound == BoundKind::kLatest ? st.d_energy_d_latest : st.d_energy_d_earliest)[p.signal] =
          rb.mu[blk] - rb.mu[blk - 1];
    }
    b.first_section = first_section(blk);
    b.last_section = end_section(blk) - 1;
    b.lambda = rb.lambda[blk];
    b.mu = rb.mu[blk];
    b.hold_speed_mps = rb.hold_speed[blk];
    b.hold_length_m = 0.0;
    for (const Arc& a : arcs)
      if (a.kind == PhaseKind::kHold && a.x0_m >= x0 && a.x1_m <= x1) b.hold_length_m += a.x1_m - a.x0_m;
    st.blocks.push_back(b);
  }
  std::string pins;
  for (const GradedPin& p : rb.pins)
    pins += (pins.empty() ? "" : ", ") + std::to_string(p.signal) + " (" + to_string(p.bound) + ")";
  st.message = "graded track: " + std::to_string(m + 1) + " blocks pinned at signals " + pins +
               ", hold speeds " + speeds + " m/s, on " + std::to_string(line.segments.size()) +
               " segments";
  return st;
}


// ---- One binding window (docs/inner-solver.md "Binding windows on graded track") ----

int segment_at(const Line& line, double x) {
  int k = 0;
  const int n_seg = static_cast<int>(line.segments.size());
  while (k + 1 < n_seg && line.segments[k].x1_m <= x) ++k;
  return k;
}

// The junction of two tangent blocks through an active signal at x_pin: from x_s on the hold
// at V1, a coast (an active latest time, V2 < V1) or full power (an active earliest time,
// V2 > V1) through the pin to V2, where the hold at V2 begins. alpha and lambda are carried
// across gradient changes; at the pin v and alpha are continuous, so on the same kind of arc
// L is too, and lambda jumps by (mu2 - mu1) / u (docs/theory.md §2.4). The residual is
// alpha - V2 where the speed reaches V2 (the hold at V2 needs alpha = V2); nullopt where the
// arc reaches V2 before the pin or not at all.
struct Junction {
  std::vector<Arc> arcs;
  double x_hold_m = kNoValue;
};

// W_start: where the block's hold before the pin is at a cap W < V1 (the limit binds there), the
// arc leaves the hold at W: alpha = W, the line through phi_a(W) with slope (phi_a(W) + mu1) / W
// (the Hamiltonian is continuous where the constraint ends inside a segment, as for the final
// coast from a hold at a cap).
std::optional<double> junction_residual(const Line& line, const Train& train, PhaseKind kind,
                                        double V1, double V2, double x_s, double x_pin,
                                        Junction& J, double x_limit = kNoValue,
                                        double W_start = kNoValue) {
  J.arcs.clear();
  const int n_seg = static_cast<int>(line.segments.size());
  const double mu1 = train.psi(V1), mu2 = train.psi(V2);
  const bool coast = kind == PhaseKind::kCoast;
  int k = segment_at(line, x_s);
  double x = x_s, v = V1, alpha = V1, mu = mu1;
  double lambda = train.phi_slope(V1) - line.segments[k].accel_mps2;
  if (!std::isnan(W_start)) {
    v = alpha = W_start;
    lambda = (line.of(line.segments[k]).train().phi(W_start) + mu1) / W_start;
  }
  if (x >= x_pin) {
    lambda += (mu2 - mu1) / v;
    mu = mu2;
  }
  auto traction = [&](double w) {
    return std::min(train.power_w_per_kg, train.force_limit_mps2 * w);
  };
  auto alpha_at = [&](const PhaseIntegrals& I, double w) {
    const double L = lambda * w - mu;
    if (coast) return L / I.train().resistance(w);
    return w * (traction(w) - L) / (traction(w) - I.train().phi(w));
  };
  for (; k < n_seg; ++k) {
    // The hold at V2 must begin before x_limit (the next pin): an arc that passes it is no
    // junction, and it is not followed further (on a long line that is most of its cost).
    if (x >= x_limit) return std::nullopt;
    const Segment& s = line.segments[k];
    const PhaseIntegrals& I = line.of(s);
    const double len = s.x1_m - x;
    // The hold at V2 can begin only where V2 is not steep (a coast then slows towards V2, full
    // power speeds up towards it); across a steep segment the arc goes on.
    const bool holdable = I.train().resistance(V2) > 0.0 && I.train().phi(V2) < traction(V2);
    if (x >= x_pin && holdable && (coast ? v > V2 : v < V2)) {
      const ArcIntegrals a = coast ? I.coast(v, V2) : I.power(v, V2);
      if (a.distance_m <= len) {
        J.arcs.push_back({kind, k, x, x + a.distance_m, v, V2, a.time_s, a.energy, lambda, false, mu});
        J.x_hold_m = x + a.distance_m;
        return alpha_at(I, V2) - V2;
      }
    }
    const auto w = Run::arc_end_speed(I, kind, v, len, line.equilibrium_of(s));
    if (!w) return std::nullopt;
    // Before the pin the arc stays on its side of V2, but where this or a later segment before the pin is
    // steep at V2 (a coast speeds up there, full power slows down) and can bring it back.
    if (x < x_pin && (coast ? *w <= V2 : *w >= V2)) {
      bool back = false;
      for (int k2 = k; k2 < n_seg && line.segments[k2].x0_m < x_pin && !back; ++k2) {
        const Train& sh = line.of(line.segments[k2]).train();
        back = coast ? !(sh.resistance(V2) > 0.0) : !(sh.phi(V2) < traction(V2));
      }
      if (!back) return std::nullopt;
    }
    const ArcIntegrals a = coast ? I.coast(v, *w) : I.power(v, *w);
    J.arcs.push_back({kind, k, x, s.x1_m, v, *w, a.time_s, a.energy, lambda, false, mu});
    if (*w != v) alpha = alpha_at(I, *w);
    x = s.x1_m;
    v = *w;
    if (k + 1 < n_seg) {
      lambda -= alpha / v * (line.segments[k + 1].accel_mps2 - s.accel_mps2);
      if (x == x_pin) {
        lambda += (mu2 - mu) / v;
        mu = mu2;
      }
    }
  }
  return std::nullopt;
}

// The final block without a hold: from x_s on the hold at V1 the last junction's arc runs on
// into the final coast and brake. Through an active latest time a coast that brakes where its
// line reaches zero (the level engine's "pure" final block); through an earliest one full power
// that switches to the coast after the pin where its line meets phi_a (alpha = v; "peak").
// mu2 = psi(V2) is the block's price of time (V2 its tangent point, never held); at the pin
// lambda jumps by (mu2 - mu1) / u, across gradient changes alpha is carried as in the
// junction. The stop position minus x_n; nullopt where the arc's line reaches its switch before
// the pin, or the coast stops first.
std::optional<double> run_to_stop(const Line& line, const Train& train, PhaseKind kind, double V1,
                                  double V2, double x_s, double x_pin, std::vector<Arc>& arcs,
                                  double& brake_speed) {
  arcs.clear();
  const int n_seg = static_cast<int>(line.segments.size());
  const double x_end = line.segments.back().x1_m;
  const double mu1 = train.psi(V1), mu2 = train.psi(V2);
  int k = segment_at(line, x_s);
  double x = x_s, v = V1, alpha = V1, mu = mu1;
  double lambda = train.phi_slope(V1) - line.segments[k].accel_mps2;
  if (x >= x_pin) {
    lambda += (mu2 - mu1) / v;
    mu = mu2;
  }
  auto traction = [&](double w) { return std::min(train.power_w_per_kg, train.force_limit_mps2 * w); };
  const double v_force = train.power_w_per_kg / train.force_limit_mps2;
  // At the end of segment k (speed v): lambda's jump at the gradient change, and at the pin.
  auto cross = [&]() {
    if (k + 1 < n_seg) lambda -= alpha / v * (line.segments[k + 1].accel_mps2 - line.segments[k].accel_mps2);
    if (x == x_pin) {
      lambda += (mu2 - mu) / v;
      mu = mu2;
    }
  };
  if (kind == PhaseKind::kPower) {
    bool switched = false;
    for (; k < n_seg && !switched; ++k) {
      const Segment& s = line.segments[k];
      const PhaseIntegrals& I = line.of(s);
      const double len = s.x1_m - x;
      auto gap = [&](double w) { return I.train().phi(w) - (lambda * w - mu); };  // >= 0 on power
      const auto w = Run::arc_end_speed(I, PhaseKind::kPower, v, len, line.equilibrium_of(s));
      if (!w || std::min(v, *w) < v_force) return std::nullopt;
      // The first zero of the gap on [v, w] (a convex cubic: its end, or its minimum, below 0).
      double w_end = *w;
      {
        const Train& sh = I.train();
        const double A = 3.0 * sh.r2_per_m, B = 2.0 * sh.r1_per_s, C = sh.r0_mps2 - lambda;
        const double disc = B * B - 4.0 * A * C;
        if (A > 0.0 && disc >= 0.0) {
          const double c = (-B + std::sqrt(disc)) / (2.0 * A);
          if (c > v && c < w_end && gap(c) < gap(w_end)) w_end = c;
        }
      }
      if (x >= x_pin && !(gap(w_end) > 0.0)) {
        double w_sw = v;
        if (gap(v) > 0.0) {
          const auto r = root(gap, v, w_end, gap(v), gap(w_end));
          if (!r) return std::nullopt;
          w_sw = *r;
        }
        const ArcIntegrals a = I.power(v, w_sw);
        if (a.distance_m > 0.0)
          arcs.push_back({PhaseKind::kPower, k, x, x + a.distance_m, v, w_sw, a.time_s, a.energy, lambda, false, mu});
        x += a.distance_m;
        v = alpha = w_sw;
        switched = true;
        break;
      }
      if (x < x_pin && gap(w_end) < 0.0) return std::nullopt;  // the switch would be before the pin
      const ArcIntegrals a = I.power(v, *w);
      arcs.push_back({PhaseKind::kPower, k, x, s.x1_m, v, *w, a.time_s, a.energy, lambda, false, mu});
      if (*w != v) alpha = *w * (traction(*w) - (lambda * *w - mu)) / (traction(*w) - I.train().phi(*w));
      x = s.x1_m;
      v = *w;
      cross();
    }
    if (!switched) return std::nullopt;
  }
  // The coast until its line reaches zero (after the pin), as Run::finish's final coast.
  for (;; ++k) {
    if (k >= n_seg) return x_end - line.segments.front().x0_m + 1.0;  // passed x_n
    const Segment& s = line.segments[k];
    const PhaseIntegrals& I = line.of(s);
    const double len = s.x1_m - x;
    const double r_in = I.train().resistance(v);
    std::optional<double> switch_speed;
    if (!(alpha > 0.0)) {
      switch_speed = v;
    } else if (lambda > 0.0 && r_in != 0.0) {
      const double u = mu / lambda;
      const double v_eq = line.equilibrium_of(s);
      const bool reachable = r_in > 0.0 ? (u <= v && u > v_eq) : (u >= v && u < v_eq);
      if (reachable && I.coast(v, u).distance_m <= len) switch_speed = u;
    }
    if (switch_speed) {
      if (x < x_pin) return std::nullopt;  // it would brake before the pin
      const ArcIntegrals c = I.coast(v, *switch_speed);
      if (c.distance_m > 0.0)
        arcs.push_back({PhaseKind::kCoast, k, x, x + c.distance_m, v, *switch_speed, c.time_s, 0.0, lambda, false, mu});
      x += c.distance_m;
      v = *switch_speed;
      break;
    }
    double w = v;
    if (r_in != 0.0) {
      const auto z = Run::arc_end_speed(I, PhaseKind::kCoast, v, len, line.equilibrium_of(s));
      if (!z) return std::nullopt;
      w = *z;
    }
    const ArcIntegrals c = I.coast(v, w);
    arcs.push_back({PhaseKind::kCoast, k, x, s.x1_m, v, w, r_in != 0.0 ? c.time_s : len / v, 0.0, lambda, false, mu});
    if (w != v) alpha = (lambda * w - mu) / I.train().resistance(w);
    x = s.x1_m;
    v = w;
    cross();
  }
  brake_speed = v;
  for (;; ++k) {
    const Segment& s = line.segments[k];
    const PhaseIntegrals& I = line.of(s);
    const double len = s.x1_m - x;
    const ArcIntegrals full = I.brake(v, 0.0);
    if (full.distance_m <= len || k + 1 == n_seg) {
      arcs.push_back({PhaseKind::kBrake, k, x, std::min(x + full.distance_m, s.x1_m), v, 0.0, full.time_s, 0.0,
                      lambda, false, mu});
      return x + full.distance_m - x_end;
    }
    auto g = [&](double z) { return I.brake(v, z).distance_m - len; };
    const auto w = root(g, 0.0, v, full.distance_m - len, -len);
    if (!w) return std::nullopt;
    const ArcIntegrals b = I.brake(v, *w);
    arcs.push_back({PhaseKind::kBrake, k, x, s.x1_m, v, *w, b.time_s, 0.0, lambda, false, mu});
    const double alpha_b = (lambda * *w - mu) / (train.brake_mps2 + I.train().resistance(*w));
    lambda -= alpha_b / *w * (line.segments[k + 1].accel_mps2 - s.accel_mps2);
    x = s.x1_m;
    v = *w;
  }
}

// The run of tangent blocks with hold speeds V[b] between the pins, for the residuals of the
// times: each pin's (t(x_pin) - bound) and the journey's. Shapes not solved yet (a steep
// segment, a block without a hold, the force limit in a power junction) are kUnsupported.
struct PinnedRun {
  RunStatus status = RunStatus::kFailed;
  const char* final_shape = nullptr;  // the final block's shape where it has no hold (else nullptr)
  double final_tangent_mps = kNoValue;  // and its line's tangent point after the pin
  std::vector<double> residual_s;  // pins, then the journey
  // The times at the pins (NaN where no arc ends at one) and at x_n: the run itself does not
  // depend on the pins' times, only its residuals do (set_residuals).
  std::vector<double> pass_s;
  RunBlocks rb;
  std::string message;
};

// The residuals of `run` for the pins' times `pin_times_s` and the journey time T, as pinned_run
// computes them.
void set_residuals(PinnedRun& run, const std::vector<double>& pin_times_s, double T) {
  const size_t m = pin_times_s.size();
  run.residual_s.assign(m + 1, 0.0);
  for (size_t i = 0; i < m; ++i)
    if (!std::isnan(run.pass_s[i])) run.residual_s[i] = run.pass_s[i] - pin_times_s[i];
  run.residual_s[m] = run.pass_s[m] - T;
}

}  // namespace

// What a graded solve leaves for the next solve of the same train on the same line (the
// warm start's graded part, strategy.hpp). Never changed once made: solves on several threads
// may start from one copy.
struct GradedAlone {
  Train train;
  Track track;
  double residual_tolerance = 0.0;  // the options' (the bisection's acceptance)
  Line line;
  FastestRun fastest;
  // The run alone at the journey time: the bisection's hold speed depends on the train, the
  // line and the journey time only, so a solve of another timetable with the same journey
  // time starts from its blocks (bit-identical to the bisection's run at that speed).
  double journey_s = kNoValue;
  double hold_speed_mps = kNoValue;
  RunBlocks rb;
};

// One round of solve_pinned_windows: its pins and their times, where Newton's method ended
// (the hold speeds, the last Jacobian of the times in them, 0 x 0 where it took no step) and
// the run there (a pinned run is a function of its hold speeds and times: a round with the
// same ones takes it instead of running it again).
struct PinnedRound {
  std::vector<GradedPin> pins;
  std::vector<double> pin_times_s;
  std::vector<double> hold_speeds_mps;
  Eigen::MatrixXd jacobian;
  PinnedRun run;
};

struct GradedStart {
  std::shared_ptr<const GradedAlone> alone;
  std::vector<PinnedRound> rounds;
};

namespace {

bool same_pins(const std::vector<GradedPin>& a, const std::vector<GradedPin>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i].signal != b[i].signal || a[i].bound != b[i].bound) return false;
  return true;
}

// The graded part of `start` where it was made for this train on this line with these
// options (else null).
const GradedStart* graded_start_for(const WarmStart& start, const SingleTrainSolver::Options& options,
                                    const Train& train, const Track& track) {
  const GradedStart* g = WarmStartAccess::graded(start).get();
  if (!g || !g->alone) return nullptr;
  const GradedAlone& a = *g->alone;
  const bool same = a.residual_tolerance == options.residual_tolerance && a.train == train &&
                    a.track.signals_m == track.signals_m && a.track.gradients == track.gradients &&
                    a.track.speed_limits == track.speed_limits;
  return same ? g : nullptr;
}

// The line up to x_pin (block 0's, for Run::prepare): a prefix of the segments, the same
// closed forms.
Line line_before(const Line& line, double x_pin) {
  Line head = line;
  size_t k_pin = 0;
  while (k_pin < line.segments.size() && line.segments[k_pin].x0_m < x_pin) ++k_pin;
  head.segments.resize(k_pin);
  return head;
}

// head_line: line_before(line, the first pin). caps: the line's (cap_stretches); each block's
// hold at V_b is held at every cap below V_b inside the block as the unpinned hold is.
PinnedRun pinned_run(const Line& line, const Line& head_line, const Train& train, const Track& track,
                     const std::vector<CapStretch>& caps, const std::vector<GradedPin>& pins,
                     const std::vector<double>& pin_times_s, const std::vector<double>& V, double T) {
  PinnedRun out;
  auto unsupported = [&](const std::string& m) {
    out.status = RunStatus::kUnsupported;
    out.message = m;
    return out;
  };
  const int m = static_cast<int>(pins.size());
  const double x_end = line.segments.back().x1_m;
  auto x_pin = [&](int i) { return i < m ? track.signals_m[pins[i].signal] : x_end; };
  for (int i = 0; i < m; ++i) {
    const bool latest = pins[i].bound == BoundKind::kLatest;
    if (!(V[i] > 0.0 && V[i + 1] > 0.0) || (latest ? !(V[i] > V[i + 1]) : !(V[i] < V[i + 1])))
      return out;
  }
  std::vector<Run> runs;
  for (double v : V) runs.emplace_back(line, train, v);
  // Block 0: the power from rest and the hold at V[0] with its interruptions, as the unpinned
  // run builds them, on the line up to the first pin (there the block ends: a steep stretch
  // that reaches it, or that no interruption resumes from before it, is crossed by the junction).
  Run first(head_line, train, V[0], &caps);
  const RunStatus s1 = first.prepare();
  if (s1 == RunStatus::kUnsupported) return unsupported(first.message() + " before the pin at signal " +
                                                        std::to_string(pins[0].signal));
  if (s1 != RunStatus::kOk) return unsupported("no hold before the first pin (power would meet the coast)");
  std::vector<Arc> head = first.power_arcs();
  for (Arc& a : head) a.mu = train.psi(V[0]);
  double x_lo = first.x_power_end_m();
  std::vector<double> lambda_at_hold = {train.phi_slope(V[0]) - line.segments[segment_at(line, x_lo)].accel_mps2};
  // The holds at V[i] from x_lo to x_to, with the block's interruptions on the way.
  auto append_block = [&](const Run& r, int i, double x_to) {
    const double mu = train.psi(V[i]);
    auto hold = [&](double a0_m, double a1_m) {
      for (int k = segment_at(line, a0_m); k < static_cast<int>(line.segments.size()) &&
                                           line.segments[k].x0_m < a1_m; ++k) {
        const Segment& s = line.segments[k];
        const double a0 = std::max(s.x0_m, a0_m), a1 = std::min(s.x1_m, a1_m);
        if (a1 > a0) {
          const ArcIntegrals h = line.of(s).hold(V[i], a1 - a0);
          head.push_back({PhaseKind::kHold, k, a0, a1, V[i], V[i], h.time_s, h.energy,
                          train.phi_slope(V[i]) - s.accel_mps2, false, mu});
        }
      }
    };
    double x = x_lo;
    for (const Interruption& in : r.interruptions()) {
      hold(x, in.x_a_m);
      for (Arc a : in.arcs) {
        a.mu = mu;
        head.push_back(a);
      }
      x = in.x_b_m;
    }
    hold(x, x_to);
  };
  Run* block = &first;
  // The last pin's block as the loop leaves it, for a final block without a hold (below).
  size_t head_mark = 0;
  double x_lo_mark = x_lo;
  Run* last_block = block;
  std::string final_refusal;  // why the final block has no hold
  for (int i = 0; i < m; ++i) {
    const double xp = x_pin(i);
    const std::string at_pin = "the pin at signal " + std::to_string(pins[i].signal);
    if (i > 0) {
      block = &runs[i];
      block->start_hold_at({}, x_lo);
      RunStatus st = block->interrupt_block(x_lo, xp);
      if (st == RunStatus::kOk) st = block->interrupt_block_at_caps(caps, xp);
      if (st == RunStatus::kUnsupported) return unsupported(block->message() + " before " + at_pin);
      if (st != RunStatus::kOk) return out;
    }
    if (i == m - 1) {
      head_mark = head.size();
      x_lo_mark = x_lo;
      last_block = block;
    }
    // The junction begins on the block's last hold: after its last interruption, before the pin
    // and before a steep stretch the hold does not resume after. Back from there by doubling
    // steps to a change of sign; where the junction no longer reaches V2 after the pin, bisect
    // towards the last point where it does. Its arc is a coast through an active latest time
    // and full power through an earliest one; where a steep stretch reaches the pin it may be
    // the stretch's interruption instead (a coast across a steep downhill, full power up a steep
    // uphill) that resumes at the other block's hold; and where none begins after the block's
    // last interruption, one may begin before it and cross that stretch too.
    Junction J;
    // A cap W < V[i] that begins on the block's hold and reaches the pin (or beyond): the hold at
    // V[i] ends there (a coast, then brake, to W at its start, Run::approach_cap), the block holds
    // W, and the junction leaves the hold at W (junction_residual's W_start). Where no switch
    // point on the hold at W leads to the hold after the pin, the junction must begin before the
    // cap (on the hold at V[i]; the certificate checks that its arc keeps the limit).
    const CapStretch* through = nullptr;
    for (const CapStretch& c : caps)
      if (c.limit_mps < V[i] && c.x0_m >= x_lo && c.x0_m < xp && c.x1_m >= xp) through = &c;
    double x_cap_top = xp;  // the junction begins on the hold at V[i] before it
    std::string cap_why;    // why the junction from the hold at the cap is not the block's end
    if (through) {
      const double W = through->limit_mps;
      const std::string where = "track.speed_limit: the limit of " + fmt(W) + " m/s from x = " +
                                fmt(through->x0_m) + " m through " + at_pin;
      Interruption approach;
      if (block->coast_limit_m() < xp) {
        cap_why = where + ": a segment steep at the hold speed " + fmt(V[i]) + " m/s from x = " +
                  fmt(block->coast_limit_m()) + " m lies before the pin (a hold at the limit, not yet solved here)";
      } else if (!block->approach_cap(through->x0_m, W, block->x_free_m(), approach)) {
        cap_why = block->message() + " before " + at_pin;
      } else {
        const PhaseKind kind = pins[i].bound == BoundKind::kLatest ? PhaseKind::kCoast : PhaseKind::kPower;
        auto F = [&](double x_s) {
          auto r = junction_residual(line, train, kind, V[i], V[i + 1], x_s, xp, J, x_pin(i + 1), W);
          if (r && !(J.x_hold_m < x_pin(i + 1))) return std::optional<double>();
          return r;
        };
        const auto f0 = F(xp);
        const BackBracket br = f0 ? bracket_backwards(F, xp, *f0, through->x0_m, 80) : BackBracket{xp, kNoValue};
        auto Fv = [&](double x_s) { return F(x_s).value_or(kNoValue); };
        const auto x_s = br.found() ? root(Fv, br.x_out, br.x_in, br.f_out, br.f_in) : std::nullopt;
        if (kind == PhaseKind::kPower && W < runs[0].force_speed()) {
          cap_why = where + ": the force limit in the power through the pin";
        } else if (!x_s || !F(*x_s)) {
          cap_why = where + ": no " + to_string(kind) + " from the hold at the limit leads to the hold at " +
                    fmt(V[i + 1]) + " m/s after the pin (a hold at the limit, not yet solved here)";
        } else {
          // The hold at W from the cap's start to x_s: on segments where W is not steep.
          std::vector<Arc> at_w;
          const double mu = train.psi(V[i]);
          for (int k = segment_at(line, through->x0_m); k < static_cast<int>(line.segments.size()) &&
                                                         line.segments[k].x0_m < *x_s && cap_why.empty(); ++k) {
            const Segment& s = line.segments[k];
            const Train& sh = line.of(s).train();
            const double a0 = std::max(s.x0_m, through->x0_m), a1 = std::min(s.x1_m, *x_s);
            if (!(sh.resistance(W) >= 0.0 && sh.phi(W) <= std::min(train.power_w_per_kg, train.force_limit_mps2 * W)))
              cap_why = where + ": the hold at the limit is on a segment steep at the limit from x = " + fmt(s.x0_m) +
                        " m (a hold at the limit, not yet solved here)";
            else if (a1 > a0)
              at_w.push_back({PhaseKind::kHold, k, a0, a1, W, W, line.of(s).hold(W, a1 - a0).time_s,
                              line.of(s).hold(W, a1 - a0).energy, (sh.phi(W) + mu) / W, false, mu});
          }
          if (cap_why.empty()) {
            F(*x_s);  // J holds the root's arcs
            append_block(*block, i, approach.x_a_m);
            for (Arc a : approach.arcs) {
              a.mu = mu;
              head.push_back(a);
            }
            head.insert(head.end(), at_w.begin(), at_w.end());
          }
        }
      }
      x_cap_top = through->x0_m;
    }
    auto try_junction = [&](PhaseKind kind) -> std::string {
      if (kind == PhaseKind::kPower && std::min(V[i], V[i + 1]) < runs[0].force_speed())
        return "the force limit in the power through a pin";
      auto F = [&](double x_s) {
        auto r = junction_residual(line, train, kind, V[i], V[i + 1], x_s, xp, J, x_pin(i + 1));
        if (r && !(J.x_hold_m < x_pin(i + 1))) return std::optional<double>();
        return r;
      };
      const double x_free = block->x_free_m(), x_top = std::min({xp, block->coast_limit_m(), x_cap_top});
      if (!(x_free < x_top)) return through ? cap_why : "no hold before " + at_pin;
      const auto f0 = F(x_top);
      if (!f0) return "no hold after " + at_pin;
      const BackBracket br = bracket_backwards(F, x_top, *f0, x_free, 80);
      if (!br.found()) return "no switch point before " + at_pin + " leads to the hold after it";
      auto Fv = [&](double x_s) { return F(x_s).value_or(kNoValue); };
      const auto x_s = root(Fv, br.x_out, br.x_in, br.f_out, br.f_in);
      if (!x_s || !F(*x_s)) return "the switch point before " + at_pin + " does not settle";
      append_block(*block, i, *x_s);
      return {};
    };
    const PhaseKind natural = pins[i].bound == BoundKind::kLatest ? PhaseKind::kCoast : PhaseKind::kPower;
    const PhaseKind other = natural == PhaseKind::kCoast ? PhaseKind::kPower : PhaseKind::kCoast;
    const bool from_cap = through && cap_why.empty();
    std::string why = from_cap ? std::string() : try_junction(natural);
    const std::string first_why = through && !why.empty() ? cap_why : why;
    while (!why.empty()) {
      if (block->coast_limit_m() < xp) why = try_junction(other);
      if (why.empty() || !block->interrupted()) break;
      block->drop_last_interruption();
      why = try_junction(natural);
    }
    if (!why.empty() && i == m - 1) {
      final_refusal = first_why;
      break;
    }
    if (!why.empty()) return unsupported(first_why);
    head.insert(head.end(), J.arcs.begin(), J.arcs.end());
    x_lo = J.x_hold_m;
    lambda_at_hold.push_back(train.phi_slope(V[i + 1]) - line.segments[segment_at(line, x_lo)].accel_mps2);
  }
  Run& last = runs[m];
  double brake_speed = kNoValue;
  if (final_refusal.empty()) {
    last.start_hold_at(head, x_lo);
    RunStatus st = last.interrupt_block(x_lo, x_end);
    if (st == RunStatus::kOk) st = last.interrupt_block_at_caps(caps, x_end);
    if (st == RunStatus::kUnsupported)
      return unsupported(last.message() + " after the pin at signal " + std::to_string(pins[m - 1].signal));
    if (st != RunStatus::kOk) return out;
  }
  auto g = [&](double xc) { return last.finish(xc); };
  double g_lo = final_refusal.empty() ? g(last.x_free_m()) : kNoValue;
  // Where the final coast must begin before an interruption, it replaces it (as in run_at).
  while (final_refusal.empty() && !(g_lo < 0.0) && last.interrupted()) {
    last.drop_last_interruption();
    g_lo = g(last.x_free_m());
  }
  if (final_refusal.empty() && !(g_lo < 0.0))
    final_refusal = "no hold after the pin at signal " + std::to_string(pins[m - 1].signal) +
                    " (a coast into the final brake)";
  if (final_refusal.empty()) {
    const double x_hi = last.coast_limit_m();
    const double g_hi = g(x_hi);
    if (!(g_hi >= 0.0)) {
      if (x_hi < x_end)
        return unsupported("the final coast from the start of the steep section at x = " + fmt(x_hi) +
                           " m stops before x_n");
      return out;
    }
    const auto xc = root(g, last.x_free_m(), x_hi, g_lo, g_hi);
    if (!xc) return out;
    if (!(std::abs(last.finish(*xc)) <= 1e-9 * (x_end - line.segments.front().x0_m))) return out;
    out.rb.arcs = last.arcs();
    brake_speed = last.brake_speed_mps();
  } else {
    // The final block without a hold (run_to_stop): the last junction's start x_s is the root
    // of the stop at x_n, on the last pin's block's hold. Its arc is the pin's (a coast through
    // a latest time, full power through an earliest one), or a coast through an earliest time
    // where even the coast from the pin itself stops beyond x_n (the level engine's "pure").
    const int i = m - 1;
    head.resize(head_mark);
    x_lo = x_lo_mark;
    std::vector<Arc> tail;
    PhaseKind kind = pins[i].bound == BoundKind::kLatest ? PhaseKind::kCoast : PhaseKind::kPower;
    std::optional<double> x_s;
    for (int attempt = 0; attempt < 2 && !x_s; ++attempt) {
      if (attempt == 1) {
        if (kind == PhaseKind::kCoast) break;
        kind = PhaseKind::kCoast;
      }
      if (kind == PhaseKind::kPower && std::min(V[i], V[m]) < runs[0].force_speed()) continue;
      auto F = [&](double x) { return run_to_stop(line, train, kind, V[i], V[m], x, x_pin(i), tail, brake_speed); };
      const double x_free = last_block->x_free_m(), x_top = std::min(x_pin(i), last_block->coast_limit_m());
      if (!(x_free < x_top)) continue;
      const auto f0 = F(x_top);
      if (!f0) continue;
      const BackBracket br = bracket_backwards(F, x_top, *f0, x_free, 80);
      if (!br.found()) continue;
      auto Fv = [&](double x) { return F(x).value_or(kNoValue); };
      const auto r = root(Fv, br.x_out, br.x_in, br.f_out, br.f_in);
      if (!r) return out;
      const auto miss = F(*r);
      if (!miss || !(std::abs(*miss) <= 1e-9 * (x_end - line.segments.front().x0_m))) return out;
      x_s = r;
    }
    if (!x_s) return unsupported(final_refusal);
    append_block(*last_block, i, *x_s);
    head.insert(head.end(), tail.begin(), tail.end());
    out.rb.arcs = head;
    out.final_shape = kind == PhaseKind::kCoast ? "pure" : "peak";
    lambda_at_hold.resize(m);
    // The block's line just after the pin, and its tangent point there (phi_a'(v) = lambda, as
    // the level engine reports a "pure" block).
    double lambda_after = kNoValue;
    for (const Arc& a : tail)
      if (a.x0_m >= x_pin(i)) {
        lambda_after = a.lambda;
        const Train& sh = line.of(line.segments[a.segment]).train();
        const double A = 3.0 * sh.r2_per_m, B = 2.0 * sh.r1_per_s, C = sh.r0_mps2 - lambda_after;
        out.final_tangent_mps = A > 0.0 ? (-B + std::sqrt(B * B - 4.0 * A * C)) / (2.0 * A) : -C / B;
        break;
      }
    // A "peak" block reports its peak instead (where full power switches to the coast), as the
    // level engine's.
    for (const Arc& a : tail)
      if (kind == PhaseKind::kPower && a.kind == PhaseKind::kPower) out.final_tangent_mps = a.v1_mps;
    lambda_at_hold.push_back(lambda_after);
  }
  out.pass_s.assign(m + 1, kNoValue);
  double t = 0.0;
  for (Arc& a : out.rb.arcs) {
    if (std::isnan(a.mu)) a.mu = train.psi(V[m]);  // the final block's hold, coast and brake
    t += a.time_s;
    for (int i = 0; i < m; ++i)
      if (a.x1_m == x_pin(i)) out.pass_s[i] = t;
  }
  out.pass_s[m] = t;
  set_residuals(out, pin_times_s, T);
  for (double v : V) out.rb.mu.push_back(train.psi(v));
  out.rb.hold_speed = V;
  out.rb.lambda = lambda_at_hold;
  out.rb.brake_speed = brake_speed;
  out.rb.pins = pins;
  out.status = RunStatus::kOk;
  return out;
}

// Binding windows by the usual active-set rule (docs/theory.md §2.6): pin the window the run
// violates most, release a pin whose multiplier mu+ - mu- has the wrong sign, until every
// window is met and every multiplier signed. For each active set, tangent blocks whose hold
// speeds solve the pins' and the journey's times by Newton's method with a finite-difference
// Jacobian (each evaluation a nest of bracketed 1-D roots). Refused by name where a block's
// shape is not one of these.
// warm: an earlier solve's rounds (may be null): a round that pins the same windows begins
// Newton's method at its hold speeds with its Jacobian (Broyden's updates while that
// converges, a fresh one where it stops helping). record: this solve's rounds are appended.
Strategy solve_pinned_windows(const SingleTrainSolver::Options& options, const Train& train,
                              const Track& track, const TimeWindows& windows, const Line& line,
                              double V_alone, const Strategy& refused, const GradedStart* warm,
                              GradedStart* record) {
  const double T = windows.arrive_s - windows.depart_s;
  const double X = track.length_m();
  std::vector<GradedPin> pins;
  Strategy last = refused;
  auto bound_of = [&](const GradedPin& p) {
    return (p.bound == BoundKind::kLatest ? windows.latest_s[p.signal] : windows.earliest_s[p.signal]) -
           windows.depart_s;
  };
  auto refuse = [&](const GradedPin& p, const std::string& why) {
    Strategy out = failed(SolveStatus::kInvalidInput,
                          std::string("windows.") + (p.bound == BoundKind::kLatest ? "latest_s[" : "earliest_s[") +
                              std::to_string(p.signal) + "] = " + fmt(bound_of(p) + windows.depart_s, 10) +
                              ": binds on graded track; " + why +
                              ": not yet solved exactly (`ttsep reference` solves it)");
    out.violation = refused.violation;
    return out;
  };
  const double tol = options.residual_tolerance * T + 1e-9;
  const std::vector<CapStretch> caps = cap_stretches(train, track);
  for (int round = 0; round < 4 * track.n_sections(); ++round) {
    const GradedPin added{last.violation.signal, last.violation.bound};
    pins.push_back(added);
    std::sort(pins.begin(), pins.end(), [](const GradedPin& a, const GradedPin& b) { return a.signal < b.signal; });
    const int m = static_cast<int>(pins.size());
    std::vector<double> times(m);
    for (int i = 0; i < m; ++i) times[i] = bound_of(pins[i]);
    // First guesses: V_alone stepped down 2 % across each latest time and up across each
    // earliest one (the signs of the multipliers); else each block's hold speed in proportion
    // to its mean speed, scaled so that the unpinned run's would be V_alone.
    const Line head_line = line_before(line, track.signals_m[pins.front().signal]);
    auto eval = [&](const std::vector<double>& v) {
      return pinned_run(line, head_line, train, track, caps, pins, times, v, T);
    };
    const PinnedRound* prior = nullptr;
    if (warm)
      for (const PinnedRound& r : warm->rounds)
        if (same_pins(r.pins, pins) && r.hold_speeds_mps.size() == static_cast<size_t>(m + 1)) prior = &r;
    std::vector<double> z;
    PinnedRun cur;
    // From the prior round's hold speeds, whose run is the prior round's own (a run does not
    // depend on the pins' times, only its residuals do): no run at all. Where the times are
    // the same too, that round's answer is this one's (its residual already at round-off).
    bool reused = prior && prior->pin_times_s == times;
    if (prior) {
      z = prior->hold_speeds_mps;
      cur = prior->run;
      set_residuals(cur, times, T);
      if (cur.status != RunStatus::kOk) {  // then the first guesses of a cold solve
        prior = nullptr;
        reused = false;
      }
    }
    if (!prior) {
      z.assign(m + 1, V_alone);
      for (int b = 1; b <= m; ++b) z[b] = z[b - 1] * (pins[b - 1].bound == BoundKind::kLatest ? 0.98 : 1.02);
      cur = eval(z);
      if (cur.status != RunStatus::kOk) {
        std::vector<double> y(m + 1);
        for (int b = 0; b <= m; ++b) {
          const double x0 = b == 0 ? 0.0 : track.signals_m[pins[b - 1].signal] - track.signals_m.front();
          const double x1 = b == m ? X : track.signals_m[pins[b].signal] - track.signals_m.front();
          const double t0 = b == 0 ? 0.0 : times[b - 1], t1 = b == m ? T : times[b];
          y[b] = V_alone * ((x1 - x0) / (t1 - t0)) / (X / T);
        }
        PinnedRun other = eval(y);
        if (other.status == RunStatus::kOk || cur.status != RunStatus::kUnsupported) {
          z = y;
          cur = std::move(other);
        }
      }
      // Steep stretches make a block's shape depend on its hold speed (an interruption that
      // resumes before the pin, a final coast that overshoots x_n): where neither guess has one,
      // smaller steps across the pins.
      for (double step : {0.995, 0.999}) {
        if (cur.status != RunStatus::kUnsupported) break;
        std::vector<double> y(m + 1, V_alone);
        for (int b = 1; b <= m; ++b) y[b] = y[b - 1] * (pins[b - 1].bound == BoundKind::kLatest ? step : 1.0 / step);
        PinnedRun other = eval(y);
        if (other.status == RunStatus::kOk) {
          z = y;
          cur = std::move(other);
        }
      }
      // A final block without a hold exists only for some prices of its time: the last hold
      // speed (its tangent point) stepped further across the last pin.
      for (double step : {0.99, 0.97, 0.95, 0.9, 0.85, 0.8}) {
        if (cur.status != RunStatus::kUnsupported) break;
        std::vector<double> y(m + 1, V_alone);
        for (int b = 1; b < m; ++b) y[b] = y[b - 1] * (pins[b - 1].bound == BoundKind::kLatest ? 0.98 : 1.02);
        y[m] = y[m - 1] * (pins[m - 1].bound == BoundKind::kLatest ? step : 1.0 / step);
        PinnedRun other = eval(y);
        if (other.status == RunStatus::kOk) {
          z = y;
          cur = std::move(other);
        }
      }
    }
    if (cur.status == RunStatus::kUnsupported) return refuse(added, cur.message);
    if (cur.status != RunStatus::kOk) return refuse(added, "the blocks' run does not close at the first guess");
    auto norm = [](const PinnedRun& r) {
      double e = 0.0;
      for (double x : r.residual_s) e = std::max(e, std::abs(x));
      return e;
    };
    int blocked = 0;
    // From an earlier solve's round: its Jacobian (the times move little between nearby
    // timetables), kept up by Broyden's updates while its steps lower the residual; where one
    // does not, a fresh forward-difference Jacobian as in a cold solve.
    Eigen::MatrixXd J;
    bool carried = prior && prior->jacobian.rows() == m + 1 && prior->jacobian.cols() == m + 1;
    if (carried) J = prior->jacobian;
    for (int it = 0; it < 60 && norm(cur) > tol; ++it) {
      Eigen::VectorXd r(m + 1);
      for (int i = 0; i <= m; ++i) r[i] = cur.residual_s[i];
      if (carried) {
        const Eigen::VectorXd step = J.fullPivLu().solve(-r);
        bool moved = false;
        for (double s = 1.0; s >= 0.25 && !moved && step.allFinite(); s *= 0.5) {
          std::vector<double> y = z;
          for (int c = 0; c <= m; ++c) y[c] += s * step[c];
          PinnedRun t = eval(y);
          if (t.status == RunStatus::kOk && norm(t) < norm(cur)) {
            Eigen::VectorXd dz(m + 1), dr(m + 1);
            for (int c = 0; c <= m; ++c) {
              dz[c] = y[c] - z[c];
              dr[c] = t.residual_s[c] - cur.residual_s[c];
            }
            J += (dr - J * dz) * dz.transpose() / dz.squaredNorm();
            z = y;
            cur = std::move(t);
            moved = true;
          }
        }
        if (!moved) carried = false;  // the next iteration from a fresh Jacobian
        continue;
      }
      J.resize(m + 1, m + 1);
      for (int c = 0; c <= m; ++c) {
        double h = 1e-7 * z[c];
        std::vector<double> zz = z;
        zz[c] += h;
        PinnedRun d = eval(zz);
        if (d.status != RunStatus::kOk) {
          zz[c] = z[c] - h;
          h = -h;
          d = eval(zz);
        }
        if (d.status != RunStatus::kOk) return refuse(added, "the run does not close near hold speeds " + fmt(z[0]) + ", ...");
        for (int i = 0; i <= m; ++i) J(i, c) = (d.residual_s[i] - cur.residual_s[i]) / h;
      }
      const Eigen::VectorXd step = J.fullPivLu().solve(-r);
      if (!step.allFinite()) return refuse(added, "a singular Jacobian of the times");
      bool moved = false;
      std::string blocked_by;  // the shape not yet solved that cut the step short
      double accepted = 0.0;
      for (double s = 1.0; s > 1e-6 && !moved; s *= 0.5) {
        std::vector<double> y = z;
        for (int c = 0; c <= m; ++c) y[c] += s * step[c];
        PinnedRun t = eval(y);
        if (t.status == RunStatus::kUnsupported && blocked_by.empty()) blocked_by = t.message;
        accepted = s;
        if (t.status == RunStatus::kOk && norm(t) < norm(cur)) {
          z = y;
          cur = std::move(t);
          moved = true;
        }
      }
      if (!moved) break;
      // Newton's steps cut to a sixteenth by a block shape not yet solved twice in a row: the
      // times are met (if at all) by hold speeds whose run has that shape. Given up at once,
      // with the shape's name, instead of after dozens of ever shorter steps; not_converged as
      // that end would be (an outer search moves on from such a timetable, as before).
      blocked = !blocked_by.empty() && accepted < 1.0 / 16.0 ? blocked + 1 : 0;
      if (blocked >= 2)
        return failed(SolveStatus::kNotConverged,
                      "graded track: the run with " + std::to_string(m) + " pinned windows misses its times by " +
                          fmt(norm(cur)) + " s; the hold speeds that meet them have a shape not yet solved (" +
                          blocked_by + ")");
    }
    if (!(norm(cur) <= tol))
      return failed(SolveStatus::kNotConverged,
                    "graded track: the run with " + std::to_string(m) + " pinned windows misses its times by " +
                        fmt(norm(cur)) + " s");
    // Newton's tolerance met: a few more steps with the last Jacobian (one run each) while each
    // halves the residual, down to the times' round-off. The energies and sensitivities then
    // depend on the timetable only, not on where Newton began: a warm start's answer is the
    // cold one's to round-off, and a derivative-free outer search, which compares energies
    // of nearby timetables, sees no jumps of the tolerance's size (mu times 1e-12 T) in J.
    for (int k = 0; k < 4 && !reused && J.rows() == m + 1 && norm(cur) > 1e-15 * T; ++k) {
      Eigen::VectorXd r(m + 1);
      for (int i = 0; i <= m; ++i) r[i] = cur.residual_s[i];
      const Eigen::VectorXd step = J.fullPivLu().solve(-r);
      if (!step.allFinite()) break;
      std::vector<double> y = z;
      for (int c = 0; c <= m; ++c) y[c] += step[c];
      PinnedRun t = eval(y);
      if (!(t.status == RunStatus::kOk && norm(t) <= 0.5 * norm(cur))) break;
      z = y;
      cur = std::move(t);
    }
    if (record) record->rounds.push_back({pins, times, z, J, cur});
    // A multiplier mu+ - mu- (= dJ/d(bound)) of the wrong sign: the pin is released (then the
    // run without it must meet the window: otherwise refused).
    for (int i = 0; i < m; ++i) {
      const double mult = cur.rb.mu[i + 1] - cur.rb.mu[i];
      const bool latest = pins[i].bound == BoundKind::kLatest;
      if (latest ? mult > 0.0 : mult < 0.0)
        return refuse(pins[i], "its multiplier has the wrong sign (releasing pins is not yet solved)");
    }
    last = certify_and_build(options, train, track, windows, line, cur.rb);
    if (last.status == SolveStatus::kOptimal && cur.final_shape) {
      // The final block without a hold: V_m is only its tangent point (mu = psi(V_m)).
      Block& b = last.blocks.back();
      b.has_hold = false;
      b.shape = cur.final_shape;
      b.hold_length_m = 0.0;
      b.hold_speed_mps = cur.final_tangent_mps;
      for (int j = b.first_section; j <= b.last_section; ++j) last.hold_speeds_mps[j] = b.hold_speed_mps;
      last.message += "; the final block without a hold (" + std::string(cur.final_shape) + ")";
    }
    if (last.status != SolveStatus::kInvalidInput || last.violation.signal <= 0) return last;
    for (const GradedPin& p : pins)
      if (p.signal == last.violation.signal) return last;  // the same signal's other bound
  }
  return last;
}

// Infeasible input is reported as such (from the fastest run, inner/fastest_run.hpp), before any
// shape is tried: a journey below the fastest run, a window no run can meet.
std::optional<Strategy> infeasible_windows(const SingleTrainSolver::Options& options, const Track& track,
                                           const TimeWindows& windows, const FastestRun& fr) {
  const int n = track.n_sections();
  const double T = windows.arrive_s - windows.depart_s;
  if (!fr.ok()) return failed(SolveStatus::kInfeasible, fr.message);
  Violation worst;
  auto consider = [&](int signal, BoundKind bound, double seconds) {
    if (seconds > worst.seconds) worst = Violation{signal, bound, seconds};
  };
  consider(n, BoundKind::kArrival, fr.journey_time_s() - T);
  for (int j = 1; j < n; ++j) {
    if (windows.has_latest(j))
      consider(j, BoundKind::kLatest, windows.depart_s + fr.signal_times_s[j] - windows.latest_s[j]);
    if (windows.has_earliest(j))
      consider(j, BoundKind::kEarliest,
               windows.earliest_s[j] - (windows.arrive_s - (fr.journey_time_s() - fr.signal_times_s[j])));
  }
  if (worst.seconds > options.window_tolerance_s) {
    Strategy out = failed(SolveStatus::kInfeasible,
                          worst.bound == BoundKind::kArrival
                              ? "journey time " + fmt(T, 10) + " s is not above the minimum " +
                                    fmt(fr.journey_time_s(), 10) + " s (short by " +
                                    fmt(worst.seconds, 10) + " s)"
                              : "signal " + std::to_string(worst.signal) + ": " +
                                    to_string(worst.bound) + " time cannot be met; missed by at least " +
                                    fmt(worst.seconds, 10) + " s");
    out.violation = worst;
    return out;
  }
  return std::nullopt;
}

// The run alone certified against the windows; where it misses one, the pinned rounds
// (from warm's where they pin the same windows). The result's warm start is this solve's.
Strategy solve_from_alone(const SingleTrainSolver::Options& options, const Train& train, const Track& track,
                          const TimeWindows& windows, std::shared_ptr<const GradedAlone> alone,
                          const GradedStart* warm) {
  auto record = std::make_shared<GradedStart>();
  record->alone = std::move(alone);
  const GradedAlone& a = *record->alone;
  Strategy st = certify_and_build(options, train, track, windows, a.line, a.rb);
  if (st.status == SolveStatus::kInvalidInput && st.violation.signal > 0)
    st = solve_pinned_windows(options, train, track, windows, a.line, a.hold_speed_mps, st, warm, record.get());
  WarmStartAccess::set_graded(st.warm_start, std::move(record));
  return st;
}

}  // namespace

std::shared_ptr<const GradedStart> cold_part(const std::shared_ptr<const GradedStart>& start) {
  if (!start || start->rounds.empty()) return start;
  auto out = std::make_shared<GradedStart>();
  out->alone = start->alone;
  return out;
}

Strategy solve_graded_journey(const SingleTrainSolver::Options& options, const Train& train,
                              const Track& track, const TimeWindows& windows) {
  return solve_graded_journey(options, train, track, windows, WarmStart{});
}

Strategy solve_graded_journey(const SingleTrainSolver::Options& options, const Train& train,
                              const Track& track, const TimeWindows& windows, const WarmStart& start) {
  const double T = windows.arrive_s - windows.depart_s;
  // The same train, line and journey time as the start's run alone: that run, certified.
  if (const GradedStart* warm = graded_start_for(start, options, train, track);
      warm && warm->alone->journey_s == T) {
    if (auto bad = infeasible_windows(options, track, windows, warm->alone->fastest)) return *bad;
    return solve_from_alone(options, train, track, windows, warm->alone, warm);
  }
  const Line line(train, track);
  const std::string refuse_tail = "; the exact solver does not yet solve it (`ttsep reference` does)";
  const FastestRun fr = fastest_run(PhaseIntegrals(train), track);
  if (auto bad = infeasible_windows(options, track, windows, fr)) return *bad;
  // The brake must stop the train on every downhill.
  for (const Segment& s : line.segments) {
    if (!(train.brake_mps2 + train.r0_mps2 - s.accel_mps2 > 0.0))
      return failed(SolveStatus::kInvalidInput,
                    "track.gradient: the downhill of " + fmt(s.permille) + " per mille from x = " +
                        fmt(s.x0_m) + " m is steeper than the brake can hold (train.brake = " +
                        fmt(train.brake_mps2) + " m/s^2)");
  }
  // T(V) decreases in V. Bracket from the mean speed (T(X/T) > T: the run also accelerates and
  // brakes) up by 5 % steps, so that every run tried has a hold speed near the answer; then a
  // bracketing root of T(V) - T (TOMS 748: superlinear where T(V) is smooth, bisection steps
  // where it is not) down to adjacent doubles. A hold speed whose run has a shape not yet solved
  // refuses the journey (never a wrong answer).
  double v_max = 0.0;
  for (const Segment& s : line.segments) v_max = std::max(v_max, line.of(s).top_speed_mps());
  Run run(line, train, 0.0);
  // The runs at the two ends of the bracket, kept: the answer is one of them.
  Run run_lo(line, train, 0.0), run_hi(line, train, 0.0);
  RunResult res_lo, res_hi;
  const std::vector<CapStretch> caps = cap_stretches(train, track);
  // Where the cap at x_0 is the highest on the line and below V, the run holds it (and every
  // lower cap) and never V: V is then only the speed whose psi is mu (docs/inner-solver.md).
  double top_cap = 0.0;
  for (const CapStretch& c : caps) top_cap = std::max(top_cap, c.limit_mps);
  const bool held_at_top_cap = std::isfinite(top_cap) && !caps.empty() && caps.front().limit_mps == top_cap;
  auto make_run = [&](double V) {
    return held_at_top_cap && top_cap < V ? Run(line, train, top_cap, train.psi(V), &caps)
                                          : Run(line, train, V, &caps);
  };
  auto refuse = [&](const RunResult& r, double V) {
    const bool at_cap = r.message.rfind("track.speed_limit", 0) == 0;
    return failed(SolveStatus::kInvalidInput,
                  (at_cap ? "" : "track.gradient: ") + r.message + " (hold speed " + fmt(V) +
                      " m/s): not yet solved exactly (`ttsep reference` solves it)");
  };
  auto not_closed = [&](double V) {
    return failed(SolveStatus::kNotConverged,
                  "graded track: the run at the hold speed " + fmt(V, 17) + " m/s did not close");
  };
  const std::string too_short =
      "windows.arrive_s: the journey time " + fmt(T) +
      " s is too short for a run with a hold on this line (power would meet coast)" + refuse_tail;
  // A run that is too slow (T(V) >= T, so the answer's hold speed is at least V) and already
  // exceeds a speed limit refuses the journey at once: the run's speeds rise with V (the power
  // arcs from rest and the brake into x_n do not depend on V; the holds, and the coasts that start
  // from them, are higher), so the answer's run exceeds the limit too, and the certificate would
  // refuse it after the whole search (on CH_StGallen_Wil that search is most of a second).
  auto binding_too_slow = [&](const Run& slow, double V) -> std::optional<Strategy> {
    // Not where a limit it exceeds has a downhill steep at it: a faster run may meet that limit
    // from below and hold it by the brake there (a braking hold), keeping it.
    if (exceeds_a_limit_over_a_steep_downhill(line, caps, slow.arcs())) return std::nullopt;
    auto bound = binding_limit(train, track, slow.arcs(), V, "hold speed " + fmt(V), &line);
    if (bound) bound->message += " (a run too slow for the journey; the answer's hold speed is higher)";
    return bound;
  };
  double lo = std::min(track.length_m() / T, 0.5 * v_max), hi = kNoValue;
  double t_lo = kNoValue;
  bool no_hold_hi = false;
  // A hold speed above the last too slow one whose run has a shape not yet solved (e.g. a
  // speed limit it would have to hold at): the answer may still lie below it (its run keeps
  // the limit), so it bounds the bisection as a too fast run does; the journey is refused with
  // its message only where no run between lo and it meets the time (CH_StGallen_Wil with its
  // gradients halved: the 5 % step passes 25 m/s, the answer's hold speed is below).
  std::optional<RunResult> unsupported_hi;
  {
    run = make_run(lo);
    const RunResult r = run_at(line, run);
    if (r.status == RunStatus::kUnsupported) return refuse(r, lo);
    if (r.status == RunStatus::kFailed) return not_closed(lo);
    if (r.status == RunStatus::kNoHold) return failed(SolveStatus::kInvalidInput, too_short);
    if (r.time_s < T) {
      // Only on a line where the mean speed is below half the top speed and the journey longer
      // than the run at that speed, or where long coasts above the hold speed (steep downhills)
      // make the run faster than its hold speed: search downwards, by 5 % steps as upwards (so
      // that every run tried has a hold speed near the answer).
      hi = lo;
      std::swap(run, run_hi);
      res_hi = r;
      for (int i = 0; i < 200 && r.time_s < T; ++i) {
        lo *= 0.95;
        run = make_run(lo);
        const RunResult q = run_at(line, run);
        if (q.status == RunStatus::kUnsupported) return refuse(q, lo);
        if (q.status != RunStatus::kOk) return not_closed(lo);
        if (q.time_s >= T) {
          if (auto bound = binding_too_slow(run, lo)) return *bound;
          t_lo = q.time_s;
          std::swap(run, run_lo);
          res_lo = q;
          break;
        }
        hi = lo;
        std::swap(run, run_hi);
        res_hi = q;
      }
      if (std::isnan(t_lo)) return failed(SolveStatus::kInvalidInput, too_short);
    } else {
      if (auto bound = binding_too_slow(run, lo)) return *bound;
      t_lo = r.time_s;
      std::swap(run, run_lo);
      res_lo = r;
      for (double V = lo * 1.05;; V *= 1.05) {
        if (!(V < v_max)) V = 0.5 * (lo + v_max);
        run = make_run(V);
        const RunResult q = run_at(line, run);
        if (q.status == RunStatus::kUnsupported) {
          hi = V;
          unsupported_hi = q;
          std::swap(run, run_hi);
          res_hi = q;
          break;
        }
        if (q.status == RunStatus::kFailed) return not_closed(V);
        if (q.status == RunStatus::kNoHold || q.time_s < T) {
          hi = V;
          no_hold_hi = q.status == RunStatus::kNoHold;
          std::swap(run, run_hi);
          res_hi = q;
          break;
        }
        if (auto bound = binding_too_slow(run, V)) return *bound;
        lo = V;
        t_lo = q.time_s;
        std::swap(run, run_lo);
        res_lo = q;
        if (v_max - lo < 1e-9 * v_max) return failed(SolveStatus::kInvalidInput, too_short);
      }
    }
  }
  // One run inside (lo, hi): it moves lo (too slow) or hi (too fast, no hold, or a shape not yet
  // solved above the last too slow run: the answer may lie below it), or ends the search with a
  // refusal (stop). Its value is T(V) - T; a run without a time (no hold, or a shape not yet
  // solved) has none: it ends TOMS 748 (timeless, 0) and the bisection is replayed in full.
  std::optional<Strategy> stop;
  bool timeless = false;
  auto try_speed = [&](double V) -> double {
    run = make_run(V);
    const RunResult r = run_at(line, run);
    // A shape not yet solved inside the bracket bounds it from above as one found while
    // bracketing does (the answer is refused with its message unless a run below it meets T).
    if (r.status == RunStatus::kUnsupported) {
      hi = V;
      unsupported_hi = r;
      std::swap(run, run_hi);
      res_hi = r;
      timeless = true;
      return 0.0;
    }
    if (r.status == RunStatus::kFailed) {
      stop = not_closed(V);
      return 0.0;
    }
    if (r.status == RunStatus::kNoHold || r.time_s < T) {
      timeless = r.status != RunStatus::kOk;
      const double f = timeless ? 0.0 : r.time_s - T;
      hi = V;
      no_hold_hi = r.status == RunStatus::kNoHold;
      unsupported_hi.reset();
      std::swap(run, run_hi);
      res_hi = r;
      return f;
    }
    if (auto bound = binding_too_slow(run, V)) {
      stop = *bound;
      return 0.0;
    }
    lo = V;
    t_lo = r.time_s;
    std::swap(run, run_lo);
    res_lo = r;
    return r.time_s - T;
  };
  auto adjacent = [&] {
    const double V = 0.5 * (lo + hi);
    return !(V > lo && V < hi);
  };
  // Two passes. TOMS 748 locates the sign change of T(V) - T to a few ulps [A, B]: its bracket
  // is (lo, hi) throughout (it keeps c as its lower end where T(c) - T > 0 and as its upper end
  // where it is < 0, as try_speed does; a 0 ends it: a run meeting T exactly, or a stop). Then
  // the bisection from the search's bracket down to adjacent doubles is replayed: its midpoints
  // more than kWindowUlps ulps from [A, B] take the side the first pass found (T(V) decreases),
  // the others are run. The rounding of a run's time makes T(V) - T change sign more than once
  // within a few ulps of the root; the replay ends on the pair of adjacent hold speeds the
  // bisection alone ends on (the same answer, bit for bit), at a dozen runs instead of ~50. A
  // run at the window's edge on the wrong side (sign changes farther out) replays it again,
  // running every midpoint: the bisection itself.
  constexpr double kWindowUlps = 32.0;
  const double lo0 = lo, hi0 = hi, t_lo0 = t_lo;
  const bool no_hold_hi0 = no_hold_hi;
  const std::optional<RunResult> unsupported_hi0 = unsupported_hi;
  const Run run_lo0 = run_lo, run_hi0 = run_hi;
  const RunResult res_lo0 = res_lo, res_hi0 = res_hi;
  auto ulp = [](double x) { return std::nextafter(x, std::numeric_limits<double>::infinity()) - x; };
  timeless = res_hi.status != RunStatus::kOk;
  if (t_lo > T && !adjacent() && !timeless) {
    // At most a dozen runs (T(V) smooth near the root takes 5 to 8): where it jumps (a shape
    // changes), TOMS 748 shrinks the bracket more slowly than the bisection, which the replay
    // then runs inside what it reached.
    const double a = lo, b = hi;
    std::uintmax_t max_iter = 12;
    try {
      boost::math::tools::toms748_solve(
          try_speed, a, b, t_lo - T, res_hi.time_s - T,
          [&](double, double) {
            return stop.has_value() || timeless || adjacent() || hi - lo <= kWindowUlps * ulp(hi);
          },
          max_iter);
    } catch (const std::exception&) {
      stop = not_closed(0.5 * (lo + hi));
    }
  }
  // A stop in the first pass (a refusal at a hold speed the bisection may not try) or a run
  // without a time is left to the replay of every midpoint, as is a window that does not hold.
  const bool located = !stop && !timeless;
  stop.reset();
  // The replay. false where a run outside the window contradicts the side given to it (the
  // sign changes farther from the root than the window): the replay is then done again running
  // every midpoint (the bisection itself).
  auto replay = [&](double A, double B) {
    lo = lo0;
    hi = hi0;
    t_lo = t_lo0;
    no_hold_hi = no_hold_hi0;
    unsupported_hi = unsupported_hi0;
    run_lo = run_lo0;
    run_hi = run_hi0;
    res_lo = res_lo0;
    res_hi = res_hi0;
    bool lo_run = true, hi_run = true;  // run_lo, run_hi are the runs at lo, hi
    for (int it = 0; it < 200; ++it) {
      const double V = 0.5 * (lo + hi);
      if (!(V > lo && V < hi)) break;
      if (V < A) {
        lo = V;
        lo_run = false;
      } else if (V > B) {
        hi = V;
        hi_run = false;
      } else {
        try_speed(V);
        if (stop) return true;
        (lo == V ? lo_run : hi_run) = true;
      }
    }
    // An end outside the window (the replay's last steps at its edge): its run, which must be on
    // the side given to it.
    if (!lo_run) {
      run = make_run(lo);
      const RunResult q = run_at(line, run);
      if (q.status != RunStatus::kOk || !(q.time_s >= T)) return false;
      if (auto bound = binding_too_slow(run, lo)) {
        stop = *bound;
        return true;
      }
      t_lo = q.time_s;
      std::swap(run, run_lo);
      res_lo = q;
    }
    if (!hi_run) {
      run = make_run(hi);
      const RunResult q = run_at(line, run);
      if (q.status == RunStatus::kFailed || q.status == RunStatus::kUnsupported ||
          (q.status == RunStatus::kOk && q.time_s >= T))
        return false;
      no_hold_hi = q.status == RunStatus::kNoHold;
      unsupported_hi.reset();
      std::swap(run, run_hi);
      res_hi = q;
    }
    return true;
  };
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // A run meeting T exactly ends TOMS 748 with hi where it was: the root is at lo.
  const double x_hi = t_lo == T ? lo : hi;
  if (!located || !replay(lo - kWindowUlps * ulp(lo), x_hi + kWindowUlps * ulp(x_hi))) {
    stop.reset();
    replay(-kInf, kInf);
  }
  if (stop) return *stop;
  if (unsupported_hi && !(std::abs(t_lo - T) <= options.residual_tolerance * T + 1e-9))
    return refuse(*unsupported_hi, hi);
  if (no_hold_hi && t_lo - T > options.residual_tolerance * T + 1e-9)
    return failed(SolveStatus::kInvalidInput, too_short);
  // Of the two adjacent hold speeds, the one whose time is nearer T (their runs are kept).
  const bool at_hi =
      res_hi.status == RunStatus::kOk && std::abs(res_hi.time_s - T) < std::abs(res_lo.time_s - T);
  const double V = at_hi ? hi : lo;
  const RunResult r = at_hi ? res_hi : res_lo;
  if (r.status != RunStatus::kOk || !(std::abs(r.time_s - T) <= options.residual_tolerance * T + 1e-9)) {
    // T(V) jumps where V passes a cap the run does not hold at (a shape not yet solved: from
    // there on the run exceeds it): the run just above the jump names that limit.
    if (res_hi.status == RunStatus::kOk)
      if (auto bound = binding_limit(train, track, run_hi.arcs(), hi, "hold speed " + fmt(hi), &line)) {
        bound->message += " (the journey time lies in the jump of the run's time where the hold speed passes it)";
        return *bound;
      }
  }
  if (r.status != RunStatus::kOk || !(std::abs(r.time_s - T) <= options.residual_tolerance * T + 1e-9))
    return failed(SolveStatus::kNotConverged,
                  "graded track: the hold speed's run misses the journey time by " +
                      fmt(r.time_s - T) + " s");
  std::swap(run, at_hi ? run_hi : run_lo);

  auto alone = std::make_shared<GradedAlone>(GradedAlone{train, track, options.residual_tolerance, line, fr, T, V, {}});
  RunBlocks& rb = alone->rb;
  rb.arcs = run.arcs();
  rb.mu = {train.psi(V)};
  rb.hold_speed = {V};
  rb.brake_speed = run.brake_speed_mps();
  rb.lambda = {run.lambda_coast_start()};
  return solve_from_alone(options, train, track, windows, std::move(alone), nullptr);
}

}  // namespace ttsep::detail
