#include "inner/single_train_solver.hpp"

#include <algorithm>
#include <boost/math/tools/roots.hpp>
#include <cmath>
#include <functional>
#include <sstream>

#include "inner/block_model.hpp"
#include "inner/fastest_run.hpp"

namespace ttsep {

using detail::BlockModel;
using detail::BlockSpec;
using detail::BlockTrajectory;
using detail::SecantShape;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A constraint imposed as an equality: signal j passed at exactly `time_s`.
struct Pin {
  int signal;
  BoundKind bound;
  double time_s;
};

// An iterate of the active-set loop: the pins, and the Newton unknowns for their blocks.
struct State {
  std::vector<Pin> pins;  // sorted by signal
  std::vector<double> z;
  std::vector<SecantShape> shapes;
};

// Shapes a zero-price block may be followed by: the tail goes on, or ends in a wait at x_n.
bool zero_price_tail(SecantShape next) {
  return detail::zero_price(next) || next == SecantShape::kWaitEnd ||
         next == SecantShape::kWaitEndLate;
}

// Whether block k of n may take `shape` when the block after it has shape `next` (ignored
// for the final block): the waits stand at their terminal, zero-price blocks only in a
// tail (kIdleLate never last), and the first block starts from rest under traction.
bool shape_fits(SecantShape shape, size_t k, size_t n, SecantShape next) {
  const bool final_block = k + 1 == n;
  switch (shape) {
    case SecantShape::kWaitStart: return k == 0 && !final_block;
    case SecantShape::kWaitEnd:
    case SecantShape::kWaitEndLate: return k > 0 && final_block;
    case SecantShape::kIdle: return k > 0 && (final_block || zero_price_tail(next));
    case SecantShape::kIdleLate: return k > 0 && !final_block && zero_price_tail(next);
    default: return true;
  }
}

// A root of f in [lo, hi]; NaN (never an exception) when they do not bracket one, so that a
// degenerate trial point fails like any other instead of escaping the solver.
double toms748(const std::function<double(double)>& f, double lo, double hi) {
  std::uintmax_t iters = 200;
  boost::math::tools::eps_tolerance<double> tol(52);
  try {
    auto r = boost::math::tools::toms748_solve(f, lo, hi, tol, iters);
    return 0.5 * (r.first + r.second);
  } catch (const std::exception&) {
    return kNaN;
  }
}

class Engine {
 public:
  Engine(const SingleTrainSolver::Options& options, const Train& train, const Track& track,
         const TimeWindows& windows, bool brake_exits = false)
      : options_(options), train_(train), track_(track), windows_(windows), integrals_(train),
        brake_exits_(brake_exits) {}

  const PhaseIntegrals& integrals() const { return integrals_; }
  double speed(double xi) const { return detail::speed_of(xi, integrals_.top_speed_mps()); }
  double coord(double v) const { return detail::coord_of(v, integrals_.top_speed_mps()); }

  std::vector<BlockSpec> specs_for(const std::vector<Pin>& pins) const {
    std::vector<BlockSpec> specs;
    int k_prev = 0;
    double t_prev = windows_.depart_s;
    const int n = track_.n_sections();
    for (size_t i = 0; i <= pins.size(); ++i) {
      const int k = i < pins.size() ? pins[i].signal : n;
      const double t = i < pins.size() ? pins[i].time_s : windows_.arrive_s;
      BlockSpec s;
      s.length_m = track_.signals_m[k] - track_.signals_m[k_prev];
      s.time_s = t - t_prev;
      s.first = i == 0;
      s.final = i == pins.size();
      specs.push_back(s);
      k_prev = k;
      t_prev = t;
    }
    return specs;
  }

  bool newton(State& st, int max_iterations = 0) {
    // A work budget: solved instances use at most ~60 Newton iterations per section, and a
    // failing one must not cost a search seconds (a failure is reported as not converged).
    if (newton_iterations_ > budget_per_section_ * (track_.n_sections() + 40)) return false;
    auto specs = specs_for(st.pins);
    for (const auto& s : specs) {
      if (!(s.time_s > 0.0)) return false;
    }
    BlockModel model(integrals_, std::move(specs), brake_exits_);
    auto res = detail::solve_newton(
        model, st.z, st.shapes, options_.residual_tolerance,
        max_iterations > 0 ? std::min(max_iterations, options_.max_newton_iterations)
                           : options_.max_newton_iterations);
    newton_iterations_ += res.iterations;
    return res.converged;
  }

  // One block from rest to rest: the classical single journey. The tangent family is a
  // monotone one-dimensional search; tighter journeys start Newton at the edge of it.
  bool solve_single(State& st) {
    st.pins.clear();
    const double d = track_.length_m();
    const double tau = windows_.arrive_s - windows_.depart_s;
    const Train& tr = train_;
    const double v_top = integrals_.top_speed_mps();
    // The searches run in xi (v = v_top (1 - e^-xi)) with the gap to the top speed passed on
    // exactly, as the block model does: on a long line the tight runs power to within 1e-10
    // of the top speed, where a speed rounded to a double has lost the gap and with it the
    // power arc's length.
    auto power_to = [&](double xi) {
      const double v = speed(xi), log_gap = detail::BlockModel::log_gap_of(integrals_, xi, v);
      return std::isfinite(log_gap)
                 ? integrals_.power_log_gap(0.0, v, detail::kUnknownGap, log_gap)
                 : integrals_.power(0.0, v, -1.0, v_top * std::exp(-xi));
    };
    auto hold_of = [&](double xi) {
      const double w = speed(xi);
      const double u = tr.psi(w) / tr.phi_slope(w);
      return d - power_to(xi).distance_m - integrals_.coast(w, u).distance_m -
             integrals_.brake(u, 0.0).distance_m;
    };
    auto time_of = [&](double xi) {
      const double w = speed(xi);
      const double u = tr.psi(w) / tr.phi_slope(w);
      return power_to(xi).time_s + integrals_.coast(w, u).time_s +
             integrals_.brake(u, 0.0).time_s + hold_of(xi) / w;
    };
    // xi = 34 leaves the speed 15 ulps below the top speed: the block model's limit.
    const double xi_hi = 34.0;
    double xi_lo = coord(std::min(1e-3, 1e-6 * v_top));
    if (hold_of(xi_lo) <= 0.0) return false;
    const double xi_crit = hold_of(xi_hi) >= 0.0 ? xi_hi : toms748(hold_of, xi_lo, xi_hi);
    if (time_of(xi_crit) <= tau) {
      while (time_of(xi_lo) < tau) xi_lo *= 0.5;
      const double xi = toms748([&](double x) { return time_of(x) - tau; }, xi_lo, xi_crit);
      st.z = {xi, std::max(0.0, hold_of(xi) / d)};
      st.shapes = {SecantShape::kNone};
      return true;
    }
    // Power-coast-brake: for a peak speed a the coast ends where the distance is used up,
    // and the time falls monotonically from the tangent's at xi_crit to the fastest run's.
    auto brake_start = [&](double xi_a) {
      const double a = speed(xi_a);
      const double x_power = power_to(xi_a).distance_m;
      auto rest = [&](double u) {
        return x_power + integrals_.coast(a, u).distance_m + integrals_.brake(u, 0.0).distance_m - d;
      };
      if (rest(a) >= 0.0) return a;
      double u_lo = 1e-6 * a;
      while (rest(u_lo) < 0.0 && u_lo > 1e-300) u_lo *= 1e-3;
      return toms748(rest, u_lo, a);
    };
    auto pcb_time = [&](double xi_a) {
      const double a = speed(xi_a);
      const double u = brake_start(xi_a);
      return power_to(xi_a).time_s + integrals_.coast(a, u).time_s + integrals_.brake(u, 0.0).time_s;
    };
    auto power_brake = [&](double xi_a) {
      return power_to(xi_a).distance_m + integrals_.brake(speed(xi_a), 0.0).distance_m - d;
    };
    // On a line too long for the peak to fall short of 15 ulps below the top speed the
    // tightest run this family can give is the one at xi_hi.
    const double xi_max = power_brake(xi_hi) >= 0.0 ? toms748(power_brake, xi_crit, xi_hi) : xi_hi;
    if (!(pcb_time(xi_max) < tau)) return false;
    const double xi_a = toms748([&](double x) { return pcb_time(x) - tau; }, xi_crit, xi_max);
    const double a = speed(xi_a);
    const double u = brake_start(xi_a);
    if (!(u < a)) return false;
    // Line through (a, phi(a)) crossing zero at u: lambda (a - u) = phi(a).
    const double lambda = tr.phi(a) / (a - u);
    st.z = {xi_a, -(lambda - tr.phi_slope(a)) / tr.phi_slope(a)};
    st.shapes = {SecantShape::kPeak};
    return newton(st);
  }

  // Signal times and speeds of the trajectory of a converged state.
  struct Evaluated {
    std::vector<BlockTrajectory> blocks;
    std::vector<double> t, v;  // at each signal
    std::vector<double> log_gap;  // ln of the true gap to the top speed at each, where known
    std::vector<Phase> phases;
    // ln of the true gaps to the top speed at each phase's ends where known (power arcs
    // of speeds that are unknowns): locate() needs them within e^-37 of the top speed.
    std::vector<std::pair<double, double>> log_gaps;
    double energy = 0.0;
  };

  // Trajectory of a state; locating the inactive signals (a root solve each) is skipped
  // when only the blocks are needed.
  Evaluated evaluate(const State& st, bool locate_signals = true) const {
    auto specs = specs_for(st.pins);
    BlockModel model(integrals_, specs, brake_exits_);
    Evaluated ev;
    const int n = track_.n_sections();
    ev.t.assign(n + 1, kNaN);
    ev.log_gap.assign(n + 1, detail::kUnknownGap);
    ev.v.assign(n + 1, kNaN);
    double x = track_.signals_m[0], t = windows_.depart_s;
    for (int b = 0; b < model.n_blocks(); ++b) {
      ev.blocks.push_back(model.trajectory(b, st.z, st.shapes[b]));
      const auto& bt = ev.blocks.back();
      ev.energy += bt.energy;
      for (int p = 0; p < bt.n_pieces; ++p) {
        const auto& pc = bt.pieces[p];
        // A wait of no length (at the switch from a crawl or a coast to rest) is no phase.
        if (pc.kind == PhaseKind::kWait &&
            pc.integrals.time_s <= 1e-9 * std::max(1.0, windows_.arrive_s - windows_.depart_s))
          continue;
        Phase ph;
        ph.kind = pc.kind;
        ph.x_start_m = x;
        ph.t_start_s = t;
        ph.v_start_mps = pc.v0_mps;
        ph.v_end_mps = pc.v1_mps;
        x += pc.integrals.distance_m;
        t += pc.integrals.time_s;
        ph.x_end_m = x;
        ph.t_end_s = t;
        ph.energy = pc.integrals.energy;
        ev.phases.push_back(ph);
        ev.log_gaps.emplace_back(pc.log_gap0, pc.log_gap1);
      }
      // Each block ends exactly at its signal and pinned time: Newton leaves a residual
      // below its tolerance there, which must not show as 143999.99999997 m in the output.
      const bool last_block = b + 1 == model.n_blocks();
      x = track_.signals_m[last_block ? n : st.pins[b].signal];
      t = last_block ? windows_.arrive_s : st.pins[b].time_s;
      if (bt.n_pieces > 0) {
        ev.phases.back().x_end_m = x;
        ev.phases.back().t_end_s = t;
        // A wait at the end stands exactly at x_n, after the motion that ends there.
        if (ev.phases.back().kind == PhaseKind::kWait && ev.phases.size() >= 2) {
          ev.phases.back().x_start_m = x;
          ev.phases[ev.phases.size() - 2].x_end_m = x;
        }
      }
    }
    // Snap the pinned ends to their exact values: the residual is below tolerance.
    ev.t[0] = windows_.depart_s;
    ev.v[0] = 0.0;
    ev.t[n] = windows_.arrive_s;
    ev.v[n] = 0.0;
    if (locate_signals) {
      for (int j = 1; j < n; ++j) locate(ev, j);
    }
    for (size_t i = 0; i < st.pins.size(); ++i) {
      ev.v[st.pins[i].signal] = speed(st.z[3 * i + 2]);
    }
    return ev;
  }

  // Time and speed where the trajectory passes signal j.
  void locate(Evaluated& ev, int j) const {
    const double xj = track_.signals_m[j];
    for (size_t k = 0; k < ev.phases.size(); ++k) {
      const auto& ph = ev.phases[k];
      if (ph.x_end_m - ph.x_start_m <= 0.0) continue;
      if (xj < ph.x_start_m || xj > ph.x_end_m) continue;
      const double dx = xj - ph.x_start_m;
      if (ph.kind == PhaseKind::kHold) {
        ev.v[j] = ph.v_start_mps;
        ev.t[j] = ph.t_start_s + dx / ph.v_start_mps;
        ev.log_gap[j] = ev.log_gaps[k].first;
        return;
      }
      auto arc = [&](double v) {
        switch (ph.kind) {
          case PhaseKind::kPower: return integrals_.power(ph.v_start_mps, v);
          case PhaseKind::kCoast: return integrals_.coast(ph.v_start_mps, v);
          default: return integrals_.brake(ph.v_start_mps, v);
        }
      };
      const double full = ph.x_end_m - ph.x_start_m;
      const double v_top = integrals_.top_speed_mps();
      const auto [lg0, lg1] = ev.log_gaps[k];
      if (ph.kind == PhaseKind::kPower && dx > 0.0 && dx < full && std::isfinite(lg1)) {
        // The arc's end is known by the log of its gap: search in that, as the block did.
        const double lg_start =
            std::isfinite(lg0) ? lg0
                               : std::log((v_top - ph.v_start_mps) + integrals_.top_speed_low_mps());
        auto at = [&](double lg) {
          return integrals_.power_log_gap(ph.v_start_mps, v_top - std::exp(lg), lg0, lg);
        };
        auto f = [&](double lg) { return at(lg).distance_m - dx; };
        if (f(lg1) >= 0.0 && f(lg_start) <= 0.0) {
          const double s_star = toms748(f, lg1, lg_start);
          ev.v[j] = v_top - std::exp(s_star);
          ev.t[j] = ph.t_start_s + at(s_star).time_s;
          ev.log_gap[j] = s_star;
          return;
        }
      }
      if (ph.kind == PhaseKind::kPower && dx > 0.0 && dx < full) {
        // Near the top speed the distance is -A log(v_top - v): flat in v, so the signal is
        // found in log(v_top - v) instead, with the gap passed on exactly.
        auto at_gap = [&](double log_gap) {
          const double g = std::exp(log_gap);
          return integrals_.power(ph.v_start_mps, v_top - g, -1.0, g);
        };
        const double lo = std::log(std::max(v_top - ph.v_end_mps, 1e-300 * v_top));
        const double hi = std::log(v_top - ph.v_start_mps);
        auto f = [&](double s) { return at_gap(s).distance_m - dx; };
        if (f(lo) >= 0.0 && f(hi) <= 0.0) {
          const double s_star = toms748(f, lo, hi);
          ev.v[j] = v_top - std::exp(s_star);
          ev.t[j] = ph.t_start_s + at_gap(s_star).time_s;
          return;
        }
      }
      double v;
      if (dx <= 0.0) {
        v = ph.v_start_mps;
      } else if (dx >= full) {
        v = ph.v_end_mps;
      } else {
        const double lo = std::min(ph.v_start_mps, ph.v_end_mps);
        const double hi = std::max(ph.v_start_mps, ph.v_end_mps);
        v = toms748([&](double v_) { return arc(v_).distance_m - dx; }, lo, hi);
      }
      ev.v[j] = v;
      ev.t[j] = ph.t_start_s + arc(v).time_s;
      return;
    }
  }

  // Checks Pontryagin's conditions block by block; returns the index of a block whose shape
  // must change, -1 if all hold, or -2 for a failure no shape change can mend.
  int invalid_block(const State& st, const Evaluated& ev) const {
    const double tol_m = 1e-6;
    for (int b = 0; b < static_cast<int>(ev.blocks.size()); ++b) {
      const auto& bt = ev.blocks[b];
      for (int p = 0; p < bt.n_pieces; ++p) {
        if (bt.pieces[p].integrals.distance_m < -tol_m) return b;
      }
      // Where the line lies above phi a power or coast arc would have the wrong sign of the
      // switching function; only a tangent or a cut may touch phi.
      if (st.shapes[b] == SecantShape::kPure && bt.n_pieces > 0) {
        const double v0 = bt.pieces[0].v0_mps;
        const double v1 = bt.pieces[0].v1_mps;
        const double w = tangent_point(bt.lambda);
        const double lo = std::min(v0, v1), hi = std::max(v0, v1);
        const double v_min = std::clamp(w, lo, hi);
        const double g = train_.phi(v_min) - (bt.lambda * v_min - bt.mu);
        if (g < -1e-12 * std::max(1.0, train_.phi(v_min))) return b;
      }
      // A wait lasts a non-negative time, and its block's line stays below phi (lambda <= r0:
      // phi(v) - lambda v = v (r(v) - lambda)); past these limits the crawl of the tangent
      // family is the optimum again. Where the two families meet the crawl's hold speed falls
      // below what Newton resolves (1e-7 m/s and less), so a line up to 1e-9 r0 above r0 is
      // taken as the wait's: it lies above phi only below r(v) = lambda, a few mm/s at most,
      // and the energy is continuous across the switch (checked in the tests).
      const bool wait_at_end =
          st.shapes[b] == SecantShape::kWaitEnd || st.shapes[b] == SecantShape::kWaitEndLate;
      if (st.shapes[b] == SecantShape::kWaitStart || wait_at_end) {
        const auto& wait = bt.pieces[bt.n_pieces - (wait_at_end ? 1 : bt.n_pieces)];
        if (wait.integrals.time_s < -1e-9 * std::max(1.0, windows_.arrive_s - windows_.depart_s))
          return b;
        if (bt.lambda > train_.r0_mps2 * (1.0 + 1e-9)) return b;
      }
      // Coasting below the line's zero would call for braking mid-journey.
      for (int p = 0; p < bt.n_pieces; ++p) {
        const auto& pc = bt.pieces[p];
        if (pc.kind != PhaseKind::kCoast) continue;
        const double v_low = std::min(pc.v0_mps, pc.v1_mps);
        if (bt.lambda * v_low - bt.mu < -1e-9 * std::max(1.0, bt.mu)) return -2;
      }
    }
    return -1;
  }

  // Multiplier of pin i: the drop (latest) or rise (earliest) of the price of time across it.
  double multiplier(const Evaluated& ev, size_t i, BoundKind bound) const {
    const double drop = ev.blocks[i].mu - ev.blocks[i + 1].mu;
    return bound == BoundKind::kLatest ? drop : -drop;
  }

  bool valid(const State& st) const { return invalid_block(st, evaluate(st, false)) == -1; }

  // The state with `pin` inserted, its time moved to `target_s`: the split block's two
  // halves start from its line with their speeds scaled by how much their time changes,
  // which puts the guess on the side of the hold-through kink that the pin calls for.
  // xi_nat: the coordinate of v_nat where known beyond what v_nat resolves (NaN otherwise).
  State split_guess(const State& st, size_t pos, const Pin& pin, double t_nat, double v_nat,
                    double xi_nat,
                    double target_s, SecantShape force0 = SecantShape::kNone,
                    SecantShape force1 = SecantShape::kNone, bool force = false) const {
    const size_t b = pos;
    const double t_start = b == 0 ? windows_.depart_s : st.pins[b - 1].time_s;
    const double t_end = b < st.pins.size() ? st.pins[b].time_s : windows_.arrive_s;
    const double tau0 = t_nat - t_start, tau1 = t_end - t_nat;
    const double tau0_new = target_s - t_start, tau1_new = t_end - target_s;
    const double w = speed(st.z[3 * b]);
    const double sigma = st.z[3 * b + 1];
    const double v_cap = 0.999 * integrals_.top_speed_mps();
    // Which part of the old block the signal falls in decides the halves' shapes: the half
    // that holds only one arc of it is a pure arc on the old line.
    const BlockTrajectory bt = BlockModel(integrals_, specs_for(st.pins), brake_exits_).trajectory(
        static_cast<int>(b), st.z, st.shapes[b]);
    const int k_start = b == 0 ? 0 : st.pins[b - 1].signal;
    const double offset = track_.signals_m[pin.signal] - track_.signals_m[k_start];
    const double entry_end = bt.pieces[0].integrals.distance_m;
    const double hold_end =
        entry_end + (st.shapes[b] == SecantShape::kNone ? bt.pieces[1].integrals.distance_m : 0.0);
    SecantShape s0 = st.shapes[b], s1 = st.shapes[b];
    if (st.shapes[b] != SecantShape::kPure) {
      if (offset < entry_end) s0 = SecantShape::kPure;
      if (offset > hold_end) s1 = SecantShape::kPure;
    }
    // A first block that is one power arc from rest has its time fixed by its length, so it
    // cannot meet a pin: it becomes a tangent block holding (for zero length) at v_nat.
    const bool first_from_rest = b == 0 && s0 == SecantShape::kPure;
    if (first_from_rest) s0 = SecantShape::kNone;
    // A wait stays in the half at its terminal and absorbs the change of that half's time;
    // the other half runs on the old line.
    const bool wait_start = st.shapes[b] == SecantShape::kWaitStart;
    const bool wait_end = st.shapes[b] == SecantShape::kWaitEnd;
    if (wait_start) {
      s0 = SecantShape::kWaitStart;
      s1 = SecantShape::kPure;
    }
    if (wait_end) {
      s0 = SecantShape::kPure;
      s1 = SecantShape::kWaitEnd;
    }
    const double wait_s = (wait_start || wait_end)
                              ? bt.pieces[wait_start ? 0 : bt.n_pieces - 1].integrals.time_s
                              : 0.0;
    // A zero-price final block splits into two: the train is anywhere on its run without
    // traction, and the halves keep its speeds (their unknowns are set below).
    // So does a wait at x_n on the zero line (a zero price too): the first half is the run
    // without traction, the second keeps the wait.
    const bool zero_wait = wait_end && bt.lambda == 0.0 && bt.mu == 0.0;
    const bool idle = st.shapes[b] == SecantShape::kIdle || zero_wait;
    if (idle) s0 = SecantShape::kIdle;
    if (idle && !zero_wait) s1 = SecantShape::kIdle;
    // The earliest-passing wait at x_n splits into a coast into the signal and the same run
    // after it.
    const bool late_wait = st.shapes[b] == SecantShape::kWaitEndLate;
    if (late_wait) {
      s0 = SecantShape::kIdleLate;
      s1 = SecantShape::kWaitEndLate;
    }
    if (force) {
      s0 = force0;
      s1 = force1;
    }
    const auto [xi_line, sigma_line] = pure_params(bt.lambda, bt.mu);
    auto params = [&](SecantShape shape, double scale) -> std::pair<double, double> {
      if (shape == SecantShape::kIdle) return {0.8, 0.6};
      if (shape == SecantShape::kIdleLate) return {late_wait ? 1.0 - 1e-9 : 0.9, 1.0};
      if (shape == SecantShape::kWaitEndLate) {
        // Same brake speed (relative to the new entry speed v_nat), the wait as before.
        const double wait = late_wait ? bt.pieces[bt.n_pieces - 1].integrals.time_s : 0.0;
        const double u_b = late_wait ? bt.brake_speed_mps : 0.5 * v_nat;
        return {std::min(1.0, u_b / std::max(v_nat, 1e-300)),
                std::max(0.0, wait + tau1_new - tau1) / tau1_new};
      }
      if (shape == SecantShape::kWaitStart && wait_start) {
        return {st.z[3 * b], std::max(0.0, wait_s + tau0_new - tau0) / tau0_new};
      }
      if (shape == SecantShape::kWaitEnd && wait_end) {
        return {std::max(1.0, st.z[3 * b]), std::max(0.0, wait_s + tau1_new - tau1) / tau1_new};
      }
      // A new wait takes the time this half gains, on the old line (as far as it may).
      const double r0 = train_.r0_mps2;
      if (shape == SecantShape::kWaitStart) {
        const double lambda_ref = detail::LineScale(train_, integrals_.top_speed_mps()).lambda_ref;
        return {std::min(bt.lambda, r0) / lambda_ref, std::max(0.0, tau0_new - tau0) / tau0_new};
      }
      if (shape == SecantShape::kWaitEnd) {
        // After a zero-price block the wait stays on the zero line (brake, coast to rest).
        const double a = s0 == SecantShape::kIdle ? 1.0 - 1e-3
                         : r0 > 0.0                 ? 1.0 + std::clamp(bt.lambda / r0, 0.0, 1.0)
                                                    : 1.0;
        return {a, std::max(0.0, tau1_new - tau1) / tau1_new};
      }
      if (force && shape != SecantShape::kNone && shape != SecantShape::kPure) {
        return {coord(std::min(v_cap, w * scale)), -1e-3};
      }
      if (shape == SecantShape::kPure) {
        return st.shapes[b] == SecantShape::kPure ? std::make_pair(st.z[3 * b], sigma)
                                                  : std::make_pair(xi_line, sigma_line);
      }
      return {coord(std::min(v_cap, w * scale)), sigma};
    };
    auto [xi0, sg0] = params(s0, tau0 / tau0_new);
    if (first_from_rest && s0 == SecantShape::kNone) {
      // The hold appears inside the power arc at the speed whose tangent crosses the old
      // line at v_nat (costate continuity there), however small the time it must absorb.
      auto gap = [&](double v) {
        return train_.phi_slope(v) * v_nat - train_.psi(v) - (bt.lambda * v_nat - bt.mu);
      };
      double v0 = 0.5 * v_nat;
      const double v_lo = 1e-6 * v_nat, v_hi = v_nat * (1.0 - 1e-12);
      if (gap(v_lo) < 0.0 && gap(v_hi) > 0.0) v0 = toms748(gap, v_lo, v_hi);
      xi0 = coord(v0);
      sg0 = 0.0;
    }
    auto [xi1, sg1] = params(s1, tau1 / tau1_new);
    if (idle && s0 == SecantShape::kIdle && bt.n_pieces == 3) {
      // Pieces brake u_in -> v1, coast v1 -> u_b (0 for the wait), then brake to rest or
      // wait; the first half ends where the signal falls, the second starts from there.
      const double u_in = bt.pieces[0].v0_mps, v1 = bt.pieces[0].v1_mps, u_b = bt.pieces[1].v1_mps;
      const bool in_brake = offset <= entry_end;
      xi0 = (in_brake ? v_nat : v1) / u_in;
      sg0 = 1.0;
      if (s1 == SecantShape::kIdle) {
        xi1 = in_brake ? v1 / v_nat : 1.0;
        sg1 = in_brake ? u_b / v1 : std::min(1.0, u_b / v_nat);
      } else if (s1 == SecantShape::kWaitEnd) {
        xi1 = in_brake ? v1 / v_nat : 1.0;  // on the zero line: brake to v1, coast to rest
      }
    }
    double u = v_nat;
    const double w0 = speed(xi0), w1 = speed(xi1);
    if (s0 == SecantShape::kNone && s1 == SecantShape::kNone && std::abs(v_nat - w) <= 1e-9 * w &&
        std::abs(w0 - w1) > 1e-12 * w) {
      u = (train_.psi(w0) - train_.psi(w1)) / (train_.phi_slope(w0) - train_.phi_slope(w1));
    }
    State g = st;
    g.pins.insert(g.pins.begin() + pos, Pin{pin.signal, pin.bound, target_s});
    std::vector<double> head = {xi0, sg0, u == v_nat && std::isfinite(xi_nat) ? xi_nat : coord(u)};
    g.z.insert(g.z.begin() + 3 * b, head.begin(), head.end());
    g.z[3 * (b + 1)] = xi1;
    g.z[3 * (b + 1) + 1] = sg1;
    g.shapes.insert(g.shapes.begin() + b, s0);
    g.shapes[b + 1] = s1;
    reset_holds(g, {b, b + 1});
    return g;
  }

  // The pure-shape unknowns of the line lambda v - mu.
  std::pair<double, double> pure_params(double lambda, double mu) const {
    const detail::LineScale sc(train_, integrals_.top_speed_mps());
    return {lambda / sc.lambda_ref, mu / sc.mu_ref};
  }

  // Where phi' equals lambda: the speed at which phi minus the line is least.
  double tangent_point(double lambda) const {
    const Train& t = train_;
    if (t.r2_per_m > 0.0) {
      const double disc = 4.0 * t.r1_per_s * t.r1_per_s - 12.0 * t.r2_per_m * (t.r0_mps2 - lambda);
      return (-2.0 * t.r1_per_s + std::sqrt(std::max(0.0, disc))) / (6.0 * t.r2_per_m);
    }
    return (lambda - t.r0_mps2) / (2.0 * t.r1_per_s);
  }

  // Splits the block holding signal `pin.signal`, moving its time from the current
  // trajectory's to the pinned one by continuation when one step is too far.
  bool add_pin(State& st, const Pin& pin) {
    Evaluated ev = evaluate(st, false);
    locate(ev, pin.signal);
    const double t_nat = ev.t[pin.signal];
    const double v_nat = ev.v[pin.signal];
    size_t pos = 0;
    while (pos < st.pins.size() && st.pins[pos].signal < pin.signal) ++pos;
    // Within e^-37 of the top speed v_nat has lost its gap; the arc it lies on has not.
    const double xi_nat = integrals_.log_top_speed() - ev.log_gap[pin.signal];
    State direct = split_guess(st, pos, pin, t_nat, v_nat, xi_nat, pin.time_s);
    if (newton(direct) && valid(direct)) {
      st = direct;
      return true;
    }
    // Continuation in the pinned time, each step from the last converged one (the split at
    // the natural time is exact). Where a pin changes both halves' shapes at once a pair of
    // shapes tried directly (below) is often far cheaper, and elsewhere the continuation
    // is: it gets a short budget first, the pairs come next, then it resumes.
    State good = split_guess(st, pos, pin, t_nat, v_nat, xi_nat, t_nat);
    double theta_ok = 0.0, step = 0.5;
    int attempt = 0;
    auto continuation = [&](int budget) {
      const int stop_at = newton_iterations_ + budget;
      for (; attempt < 200 && theta_ok < 1.0 && step > 1e-7 && newton_iterations_ < stop_at;
           ++attempt) {
        const double theta = std::min(1.0, theta_ok + step);
        State trial = good;
        trial.pins[pos].time_s = t_nat + theta * (pin.time_s - t_nat);
        const bool conv = newton(trial);
        Evaluated ev_trial;
        bool ok = conv && (valid(trial) || settle(trial, ev_trial));
        if (!ok && step < 1e-2) ok = switch_shape(trial, good, {pos, pos + 1});
        if (ok) {
          good = trial;
          theta_ok = theta;
          step *= 2.0;
        } else {
          step *= 0.5;
        }
      }
      return theta_ok == 1.0;
    };
    const bool from_natural = newton(good) && valid(good);
    if (!from_natural) good.shapes.clear();
    if (from_natural && continuation(quick_adds_ ? 20 : 60)) {
      st = good;
      return true;
    }
    // From a warm start the cold path (solve()) is usually cheaper than the long fallbacks.
    if (quick_adds_) return false;
    // A pin can change both halves' shapes at once (a hold appearing on one side as it
    // vanishes on the other), which Newton does not find by itself: try each pair.
    constexpr SecantShape kShapes[] = {SecantShape::kNone,      SecantShape::kPure,
                                       SecantShape::kPeak,      SecantShape::kValley,
                                       SecantShape::kIdle,      SecantShape::kWaitStart,
                                       SecantShape::kWaitEnd,   SecantShape::kIdleLate};
    // After the split: block pos, then pos + 1, then the old block pos + 1 (if any).
    const size_t n_after = st.shapes.size() + 1;
    const SecantShape after = pos + 1 < st.shapes.size() ? st.shapes[pos + 1] : SecantShape::kNone;
    for (SecantShape s0 : kShapes) {
      for (SecantShape s1 : kShapes) {
        if (!shape_fits(s0, pos, n_after, s1) || !shape_fits(s1, pos + 1, n_after, after))
          continue;
        State trial = split_guess(st, pos, pin, t_nat, v_nat, xi_nat, pin.time_s, s0, s1, true);
        if (newton(trial) && valid(trial)) {
          st = trial;
          return true;
        }
      }
    }
    if (from_natural && continuation(std::numeric_limits<int>::max() / 2)) {
      st = good;
      return true;
    }
    return false;
  }

  // The final zero-price block of st as the run that passes its signals earliest (coast,
  // brake to rest at x_n, wait); false, st unchanged, when that run cannot take its time.
  bool wait_late_at_end(State& st) {
    State trial = st;
    const size_t k = trial.shapes.size() - 1;
    trial.shapes[k] = SecantShape::kWaitEndLate;
    // Coast to where a full brake stops at x_n: a 1-D root in the brake speed.
    auto specs = specs_for(st.pins);
    const double u_in = k == 0 ? 0.0 : speed(st.z[3 * (k - 1) + 2]);
    auto rest = [&](double u_b) {
      return integrals_.coast(u_in, u_b).distance_m + integrals_.brake(u_b, 0.0).distance_m -
             specs[k].length_m;
    };
    // Coasting further (a lower brake speed) covers more distance.
    if (!(u_in > 0.0) || !(rest(1e-9 * u_in) > 0.0) || !(rest(u_in) < 0.0)) return false;
    const double u_b = toms748(rest, 1e-9 * u_in, u_in);
    const double motion_s = integrals_.coast(u_in, u_b).time_s + integrals_.brake(u_b, 0.0).time_s;
    if (!(motion_s < specs[k].time_s)) return false;
    trial.z[3 * k] = u_b / u_in;
    trial.z[3 * k + 1] = (specs[k].time_s - motion_s) / specs[k].time_s;
    if (!newton(trial) || !valid(trial)) return false;
    st = trial;
    return true;
  }

  // Pins in different blocks split from the evaluated trajectory `ev` of st and solved in
  // one Newton solve, as add_pin's first guess does for one. Splitting from the last block
  // back leaves each split's block as ev has it. On failure st is unchanged.
  bool add_pins_at_once(State& st, const Evaluated& ev, std::vector<Pin> pins) {
    std::sort(pins.begin(), pins.end(), [](const Pin& a, const Pin& b) { return a.signal > b.signal; });
    State g = st;
    for (const Pin& p : pins) {
      size_t pos = 0;
      while (pos < g.pins.size() && g.pins[pos].signal < p.signal) ++pos;
      const double xi_nat = integrals_.log_top_speed() - ev.log_gap[p.signal];
      g = split_guess(g, pos, p, ev.t[p.signal], ev.v[p.signal], xi_nat, p.time_s);
    }
    // A batch that converges does so in about ten iterations (each split is exact at its
    // natural time); one that does not is cut short, the single add is the fallback.
    if (!newton(g, 20) || !valid(g)) return false;
    st = g;
    return true;
  }

  // Unknowns that put block k of `st` (trajectory bt) into a wait shape continuously: the
  // crawl of a tangent block at a hold speed near 0 becomes the wait, with its hold time.
  std::pair<double, double> wait_params(const State& st, const BlockTrajectory& bt, size_t k,
                                        SecantShape shape) const {
    const double block_time = specs_for(st.pins)[k].time_s;
    double hold_time = 0.0;
    for (int p = 0; p < bt.n_pieces; ++p) {
      if (bt.pieces[p].kind == PhaseKind::kHold || bt.pieces[p].kind == PhaseKind::kWait)
        hold_time += bt.pieces[p].integrals.time_s;
    }
    const double r0 = train_.r0_mps2;
    const double lambda = std::min(bt.lambda, r0);
    const double lambda_ref = detail::LineScale(train_, integrals_.top_speed_mps()).lambda_ref;
    if (shape == SecantShape::kWaitStart) return {lambda / lambda_ref, hold_time / block_time};
    if (st.shapes[k] == SecantShape::kIdle) return {st.z[3 * k], 1e-9};
    return {r0 > 0.0 ? 1.0 + std::max(0.0, lambda) / r0 : 1.0, hold_time / block_time};
  }

  // At a point where continuation stalls one of the given blocks usually has to change
  // shape (a hold appearing or vanishing, a line falling to zero): try each change,
  // starting from `good`'s trajectory so the switch is continuous.
  bool switch_shape(State& trial, const State& good, std::initializer_list<size_t> blocks) {
    const Evaluated ev = evaluate(good, false);
    const double v_top = integrals_.top_speed_mps();
    for (size_t k : blocks) {
      if (k >= good.shapes.size()) continue;
      const bool final_block = k + 1 == good.shapes.size();
      const auto& bt = ev.blocks[k];
      const double u_in = k == 0 ? 0.0 : speed(good.z[3 * (k - 1) + 2]);
      const double w_here = !detail::w_is_speed(good.shapes[k])
                                ? std::clamp(tangent_point(bt.lambda), 1e-3 * v_top, 0.999 * v_top)
                                : speed(good.z[3 * k]);
      for (SecantShape shape : {SecantShape::kIdle, SecantShape::kNone, SecantShape::kPure,
                                SecantShape::kPeak, SecantShape::kValley, SecantShape::kWaitStart,
                                SecantShape::kWaitEnd, SecantShape::kIdleLate}) {
        if (shape == good.shapes[k]) continue;
        const SecantShape next = final_block ? SecantShape::kNone : good.shapes[k + 1];
        if (!shape_fits(shape, k, good.shapes.size(), next)) continue;
        State cand = trial;
        cand.z = good.z;
        cand.shapes[k] = shape;
        switch (shape) {
          case SecantShape::kIdle:
            cand.z[3 * k] = 1.0 - 1e-9;
            cand.z[3 * k + 1] = std::min(1.0, bt.brake_speed_mps / u_in);
            break;
          case SecantShape::kIdleLate:
            // Both zero-price variants are a pure coast at z_w = 1: the switch is there.
            cand.z[3 * k] = 1.0 - 1e-9;
            cand.z[3 * k + 1] = 1.0;
            break;
          case SecantShape::kPure: {
            const auto [a, c] = pure_params(bt.lambda, bt.mu);
            cand.z[3 * k] = a;
            cand.z[3 * k + 1] = c;
            break;
          }
          case SecantShape::kNone:
            cand.z[3 * k] = coord(w_here);
            cand.z[3 * k + 1] = 0.0;
            break;
          case SecantShape::kWaitStart:
          case SecantShape::kWaitEnd: {
            const auto [a, c] = wait_params(good, bt, k, shape);
            cand.z[3 * k] = a;
            cand.z[3 * k + 1] = c;
            break;
          }
          default: {
            cand.z[3 * k] = coord(w_here);
            cand.z[3 * k + 1] = -1e-6;
            // From one arc to two: the new arc appears at one end of the block, so the cut
            // starts at that end's speed, on the slope of the pure line.
            if (good.shapes[k] == SecantShape::kPure && bt.n_pieces > 0) {
              const bool coasting = bt.entry == PhaseKind::kCoast;
              const bool at_entry = (shape == SecantShape::kPeak) == coasting;
              const double u_out = final_block ? 0.0 : speed(good.z[3 * k + 2]);
              const double a = at_entry ? u_in : u_out;
              if (a > 0.0 && a < v_top) {
                cand.z[3 * k] = coord(a);
                cand.z[3 * k + 1] =
                    -std::max(1e-6, std::abs(bt.lambda / train_.phi_slope(a) - 1.0));
              }
            }
            break;
          }
        }
        if (newton(cand) && valid(cand)) {
          trial = cand;
          return true;
        }
      }
    }
    return false;
  }

  void reset_holds(State& st, std::initializer_list<size_t> blocks) const {
    auto specs = specs_for(st.pins);
    for (size_t b : blocks) {
      if (b >= specs.size() || st.shapes[b] != SecantShape::kNone) continue;
      BlockModel model(integrals_, specs, brake_exits_);
      std::vector<double> z = st.z;
      z[3 * b + 1] = 0.0;
      const auto bt = model.trajectory(static_cast<int>(b), z, SecantShape::kNone);
      if (!bt.finite) continue;
      const double h = specs[b].length_m - bt.distance_m;
      st.z[3 * b + 1] = h / specs[b].length_m;
      if (h < 0.0) st.z[3 * b + 1] = 0.0;
    }
    st.shapes = BlockModel(integrals_, specs, brake_exits_).update_shapes(st.z, st.shapes);
  }

  // Rebuilds a state with the given pins from the single journey, one pin at a time.
  bool build(State& st, const std::vector<Pin>& pins) {
    // Two orders: the largest move first (as the active-set loop adds them), then the
    // smallest first; they reach different shapes on the way.
    for (int order = 0; order < 2; ++order) {
      State s;
      if (!solve_single(s)) return false;
      std::vector<Pin> left = pins;
      bool ok = true;
      while (ok && !left.empty()) {
        const Evaluated ev = evaluate(s);
        size_t pick = 0;
        for (size_t i = 1; i < left.size(); ++i) {
          const double di = std::abs(ev.t[left[i].signal] - left[i].time_s);
          const double dp = std::abs(ev.t[left[pick].signal] - left[pick].time_s);
          if (order == 0 ? di > dp : di < dp) pick = i;
        }
        ok = add_pin(s, left[pick]);
        left.erase(left.begin() + pick);
      }
      if (ok) {
        st = s;
        return true;
      }
    }
    return false;
  }

  bool remove_pin(State& st, size_t i, bool allow_rebuild = true) {
    State merged = st;
    merged.pins.erase(merged.pins.begin() + i);
    // The merged block keeps the line of the longer half.
    auto specs = specs_for(st.pins);
    const size_t keep = specs[i].length_m >= specs[i + 1].length_m ? i : i + 1;
    std::vector<double> z;
    for (size_t b = 0; b < specs.size(); ++b) {
      if (b == i) {
        z.push_back(st.z[3 * keep]);
        z.push_back(st.z[3 * keep + 1]);
        if (i + 1 < specs.size() - 1) z.push_back(st.z[3 * (i + 1) + 2]);
        ++b;
        continue;
      }
      for (int k = 0; k < 3 && 3 * b + k < st.z.size(); ++k) z.push_back(st.z[3 * b + k]);
    }
    merged.z = z;
    merged.shapes = st.shapes;
    merged.shapes.erase(merged.shapes.begin() + i + 1);
    merged.shapes[i] = st.shapes[keep];
    reset_holds(merged, {i});
    if (newton(merged)) {
      st = merged;
      return true;
    }
    return allow_rebuild && build(st, merged.pins);
  }

  // Newton, then Pontryagin checks; a block whose shape is wrong restarts from the tangent.
  bool settle(State& st, Evaluated& ev) {
    // A shape that solved the equations but broke a condition is swapped for another; each
    // (block, shape) pair is tried once, so this ends.
    std::vector<std::pair<int, SecantShape>> tried;
    for (int attempt = 0; attempt < 12; ++attempt) {
      ev = evaluate(st);
      const int bad = invalid_block(st, ev);
      if (bad == -1) return true;
      if (bad == -2) return false;
      tried.emplace_back(bad, st.shapes[bad]);
      bool moved = false;
      const bool final_block = bad + 1 == static_cast<int>(st.shapes.size());
      for (SecantShape shape : {SecantShape::kNone, SecantShape::kPure, SecantShape::kPeak,
                                SecantShape::kValley, SecantShape::kIdle, SecantShape::kWaitStart,
                                SecantShape::kWaitEnd, SecantShape::kIdleLate}) {
        const SecantShape next = final_block ? SecantShape::kNone : st.shapes[bad + 1];
        if (!shape_fits(shape, bad, st.shapes.size(), next)) continue;
        if (std::find(tried.begin(), tried.end(), std::make_pair(bad, shape)) != tried.end())
          continue;
        tried.emplace_back(bad, shape);
        State trial = st;
        trial.shapes[bad] = shape;
        trial.z[3 * bad + 1] = shape == SecantShape::kNone ? 0.0 : -1e-3;
        if (st.shapes[bad] == SecantShape::kPure) {
          // Leaving the pure shape: restart from the tangent point of its line.
          trial.z[3 * bad] = coord(std::clamp(tangent_point(ev.blocks[bad].lambda),
                                              1e-3 * integrals_.top_speed_mps(),
                                              0.999 * integrals_.top_speed_mps()));
        }
        if (shape == SecantShape::kIdle) {
          trial.z[3 * bad] = 0.8;
          trial.z[3 * bad + 1] = 0.6;
        }
        if (shape == SecantShape::kIdleLate) {
          trial.z[3 * bad] = 0.9;
          trial.z[3 * bad + 1] = 1.0;
        }
        if (shape == SecantShape::kPure) {
          const auto [a, c] = pure_params(ev.blocks[bad].lambda, ev.blocks[bad].mu);
          trial.z[3 * bad] = a;
          trial.z[3 * bad + 1] = c;
        }
        if (shape == SecantShape::kWaitStart || shape == SecantShape::kWaitEnd) {
          const auto [a, c] = wait_params(st, ev.blocks[bad], bad, shape);
          trial.z[3 * bad] = a;
          trial.z[3 * bad + 1] = c;
        }
        if (shape == SecantShape::kNone) reset_holds(trial, {static_cast<size_t>(bad)});
        if (newton(trial)) {
          st = trial;
          moved = true;
          break;
        }
      }
      if (!moved) return false;
    }
    return false;
  }

  int newton_iterations_ = 0;
  // Set for a warm start: a pin that neither the direct split nor a short continuation
  // imposes sends the solve to the cold path instead of the long fallbacks.
  bool quick_adds_ = false;
  const SingleTrainSolver::Options& options_;
  const Train& train_;
  const Track& track_;
  const TimeWindows& windows_;
  PhaseIntegrals integrals_;
  bool brake_exits_;
  // Newton iterations allowed per section (plus four). A warm start that needs more than a
  // typical cold solve (~50) has gone astray: the cold path is cheaper then.
  int budget_per_section_ = 400;
};

Strategy fail(SolveStatus status, std::string message) {
  Strategy s;
  s.status = status;
  s.message = std::move(message);
  return s;
}

std::string fmt(double v) {
  std::ostringstream o;
  o.precision(10);
  o << v;
  return o.str();
}

// Necessary conditions from the fastest run; each is also sufficient for one-sided windows.
bool check_feasible(const FastestRun& fr, const Track& track, const TimeWindows& w,
                    double tolerance_s, Strategy& out) {
  const int n = track.n_sections();
  const double slack = w.arrive_s - w.depart_s - fr.journey_time_s();
  Violation worst;
  worst.seconds = 0.0;
  auto consider = [&](int signal, BoundKind bound, double seconds) {
    if (seconds > worst.seconds) worst = Violation{signal, bound, seconds};
  };
  consider(n, BoundKind::kArrival, -slack + 1e-9 * std::max(1.0, fr.journey_time_s()));
  for (int j = 1; j < n; ++j) {
    const double earliest_possible = w.depart_s + fr.signal_times_s[j];
    const double latest_possible = w.arrive_s - (fr.journey_time_s() - fr.signal_times_s[j]);
    if (w.has_latest(j)) consider(j, BoundKind::kLatest, earliest_possible - w.latest_s[j]);
    if (w.has_earliest(j)) consider(j, BoundKind::kEarliest, w.earliest_s[j] - latest_possible);
    for (int i = 1; i < j; ++i) {
      if (w.has_earliest(i) && w.has_latest(j)) {
        const double need = fr.signal_times_s[j] - fr.signal_times_s[i];
        consider(j, BoundKind::kLatest, w.earliest_s[i] + need - w.latest_s[j]);
      }
    }
  }
  // A window met by the fastest run to within rounding is met.
  if (worst.seconds <= tolerance_s) return true;
  out = fail(SolveStatus::kInfeasible, "");
  out.violation = worst;
  std::ostringstream msg;
  if (worst.bound == BoundKind::kArrival) {
    msg << "journey time " << fmt(w.arrive_s - w.depart_s) << " s is not above the minimum "
        << fmt(fr.journey_time_s()) << " s (short by " << fmt(worst.seconds) << " s)";
  } else {
    msg << "signal " << worst.signal << ": " << to_string(worst.bound) << " time "
        << fmt(worst.bound == BoundKind::kLatest ? w.latest_s[worst.signal]
                                                 : w.earliest_s[worst.signal])
        << " s cannot be met; missed by at least " << fmt(worst.seconds) << " s";
  }
  out.message = msg.str();
  return false;
}

// A window on the bound of what the train can do (to within `tolerance_s`) leaves one run:
// a latest time at the fastest run's own time at a signal it passes braking forces the whole
// fastest run (then a wait at x_n), and an earliest time at the latest possible time at a
// signal passed under full power forces the latest run (a wait at x_0, then the fastest run).
// Returns false when no window forces the whole run; otherwise `out` is that run (optimal)
// or, when it misses another window, infeasible. The blocks are not solved by Newton here:
// at the bound the block from rest is the fastest arc, its price of time is unbounded
// (J grows like the square root of the time taken away), and the equations are singular.
bool forced_run(const PhaseIntegrals& integrals, const Track& track, const TimeWindows& w,
                const FastestRun& fast_times, double tolerance_s, Strategy& out) {
  const int n = track.n_sections();
  const auto& tau = fast_times.signal_times_s;
  const double slack = w.arrive_s - w.depart_s - tau[n];
  int last_latest = -1, first_earliest = -1;
  for (int j = 1; j < n; ++j) {
    if (w.has_latest(j) && w.latest_s[j] - (w.depart_s + tau[j]) <= tolerance_s) last_latest = j;
    if (first_earliest < 0 && w.has_earliest(j) &&
        (w.arrive_s - tau[n] + tau[j]) - w.earliest_s[j] <= tolerance_s)
      first_earliest = j;
  }
  if (last_latest < 0 && first_earliest < 0) return false;
  // Only here is the switch needed: a warm start carries the signal times alone.
  const FastestRun fr = fastest_run(integrals, track);
  const bool leader_type = last_latest >= 0 && track.signals_m[last_latest] >= fr.switch_position_m;
  const bool follower_type =
      !leader_type && first_earliest >= 0 && track.signals_m[first_earliest] <= fr.switch_position_m;
  if (!leader_type && !follower_type) return false;
  const int forcing = leader_type ? last_latest : first_earliest;
  const double wait_s = std::max(0.0, slack);
  const double start_s = w.depart_s + (leader_type ? 0.0 : wait_s);
  const double inf = std::numeric_limits<double>::infinity();

  Strategy s;
  s.signal_times_s.resize(n + 1);
  s.signal_speeds_mps = fr.signal_speeds_mps;
  for (int j = 0; j <= n; ++j) s.signal_times_s[j] = start_s + fr.signal_times_s[j];
  s.signal_times_s[0] = w.depart_s;
  s.signal_times_s[n] = w.arrive_s;
  // Every other window must hold on the one run there is.
  Violation worst;
  for (int j = 1; j < n; ++j) {
    const double t = start_s + fr.signal_times_s[j];
    if (w.has_latest(j) && t - w.latest_s[j] > worst.seconds)
      worst = Violation{j, BoundKind::kLatest, t - w.latest_s[j]};
    if (w.has_earliest(j) && w.earliest_s[j] - t > worst.seconds)
      worst = Violation{j, BoundKind::kEarliest, w.earliest_s[j] - t};
  }
  if (worst.seconds > tolerance_s) {
    out = fail(SolveStatus::kInfeasible,
               "signal " + std::to_string(forcing) + " leaves only the " +
                   (leader_type ? "fastest" : "latest") + " run, which misses the " +
                   to_string(worst.bound) + " time at signal " + std::to_string(worst.signal) +
                   " by " + fmt(worst.seconds) + " s");
    out.violation = worst;
    return true;
  }
  const double x0 = track.signals_m[0], xn = track.signals_m[n];
  const double u = fr.switch_speed_mps;
  const double brake_s = integrals.brake(u, 0.0).time_s;
  const double t_switch = start_s + fr.signal_times_s[n] - brake_s;
  // Full power throughout the first arc: its energy is P times its time.
  const double energy = integrals.train().power_w_per_kg * (t_switch - start_s);
  const double wait_floor_s = 1e-9 * std::max(1.0, w.arrive_s - w.depart_s);
  const bool has_wait = wait_s > wait_floor_s;
  auto wait_phase = [&](double x, double t0) {
    return Phase{PhaseKind::kWait, x, x, 0.0, 0.0, t0, t0 + wait_s, 0.0};
  };
  if (has_wait && follower_type) s.phases.push_back(wait_phase(x0, w.depart_s));
  s.phases.push_back(Phase{PhaseKind::kPower, x0, fr.switch_position_m, 0.0, u, start_s, t_switch, energy});
  s.phases.push_back(Phase{PhaseKind::kBrake, fr.switch_position_m, xn, u, 0.0, t_switch,
                           has_wait && leader_type ? w.arrive_s - wait_s : w.arrive_s, 0.0});
  if (has_wait && leader_type) s.phases.push_back(wait_phase(xn, w.arrive_s - wait_s));

  // Two blocks split at the forcing window: the fastest arcs, whose price of time is
  // unbounded, and the wait, where time is worth nothing (or the fastest arcs again).
  const double kNaNv = std::numeric_limits<double>::quiet_NaN();
  auto block = [&](int first, int last, bool wait) {
    Block b;
    b.first_section = first;
    b.last_section = last;
    b.lambda = wait ? 0.0 : kNaNv;
    b.mu = wait ? 0.0 : inf;
    b.shape = wait ? (leader_type ? "wait_end" : "wait_start") : "fastest";
    b.hold_speed_mps = kNaNv;
    return b;
  };
  s.blocks.push_back(block(0, forcing - 1, has_wait && follower_type));
  s.blocks.push_back(block(forcing, n - 1, has_wait && leader_type));
  s.status = SolveStatus::kOptimal;
  s.message = "optimal";
  s.energy = energy;
  s.hold_speeds_mps.assign(n, kNaNv);
  s.brake_speed_mps = u;
  s.active = {forcing};
  s.active_bound = {leader_type ? BoundKind::kLatest : BoundKind::kEarliest};
  s.signal_times_s[forcing] = leader_type ? w.latest_s[forcing] : w.earliest_s[forcing];
  s.d_energy_d_earliest.assign(n + 1, 0.0);
  s.d_energy_d_latest.assign(n + 1, 0.0);
  // One-sided: any time given back to the forcing window lowers J with unbounded slope.
  (leader_type ? s.d_energy_d_latest : s.d_energy_d_earliest)[forcing] = leader_type ? -inf : inf;
  s.d_energy_d_depart = s.blocks.front().mu;
  s.d_energy_d_arrive = -s.blocks.back().mu;
  out = s;
  return true;
}

// ev: the evaluation of st (with the signals located) that the last check was made on.
Strategy finish(const Engine& eng, const State& st, const Engine::Evaluated& ev,
                const Track& track) {
  Strategy s;
  for (size_t j = 0; j < ev.t.size(); ++j) {
    // Every number below is printed: none may be NaN, and time must run forward.
    if (!std::isfinite(ev.t[j]) || !std::isfinite(ev.v[j]) || (j > 0 && !(ev.t[j] > ev.t[j - 1])))
      return fail(SolveStatus::kNotConverged, "the strategy could not be located at signal " +
                                                  std::to_string(j));
  }
  const int n = track.n_sections();
  s.status = SolveStatus::kOptimal;
  s.message = "optimal";
  s.energy = ev.energy;
  s.signal_times_s = ev.t;
  s.signal_speeds_mps = ev.v;
  s.phases = ev.phases;
  s.d_energy_d_earliest.assign(n + 1, 0.0);
  s.d_energy_d_latest.assign(n + 1, 0.0);
  s.hold_speeds_mps.assign(n, kNaN);
  int first_section = 0;
  for (size_t b = 0; b < ev.blocks.size(); ++b) {
    const auto& bt = ev.blocks[b];
    Block blk;
    blk.first_section = first_section;
    blk.last_section = b < st.pins.size() ? st.pins[b].signal - 1 : n - 1;
    blk.lambda = bt.lambda;
    blk.mu = bt.mu;
    blk.has_hold = st.shapes[b] == SecantShape::kNone;
    blk.shape = to_string(st.shapes[b]);
    blk.hold_speed_mps = st.shapes[b] == SecantShape::kPure  ? eng.tangent_point(bt.lambda)
                         : detail::w_is_speed(st.shapes[b]) ? eng.speed(st.z[3 * b])
                                                            : kNaN;
    blk.hold_length_m = blk.has_hold ? std::max(0.0, bt.hold_length_m) : 0.0;
    if (blk.has_hold) {
      for (int k = blk.first_section; k <= blk.last_section; ++k) s.hold_speeds_mps[k] = blk.hold_speed_mps;
    }
    if (bt.brake_speed_mps > 0.0) s.brake_speed_mps = bt.brake_speed_mps;
    s.blocks.push_back(blk);
    first_section = blk.last_section + 1;
  }
  for (size_t i = 0; i < st.pins.size(); ++i) {
    const int j = st.pins[i].signal;
    const double dj = s.blocks[i + 1].mu - s.blocks[i].mu;
    s.active.push_back(j);
    s.active_bound.push_back(st.pins[i].bound);
    if (st.pins[i].bound == BoundKind::kLatest) {
      s.d_energy_d_latest[j] = dj;
    } else {
      s.d_energy_d_earliest[j] = dj;
    }
    s.signal_times_s[j] = st.pins[i].time_s;
  }
  s.d_energy_d_depart = s.blocks.front().mu;
  s.d_energy_d_arrive = -s.blocks.back().mu;
  return s;
}

}  // namespace

std::string SingleTrainSolver::Options::validate() const {
  // Checked on every solve: the stream is built only for a message.
  auto message = [](const char* name, auto value, const char* rule) {
    std::ostringstream o;
    o << name << " = " << value << ": " << rule;
    return o.str();
  };
  if (!(residual_tolerance > 0.0 && residual_tolerance < 1e-3))
    return message("residual_tolerance", residual_tolerance, "must be in (0, 1e-3)");
  if (max_newton_iterations < 1)
    return message("max_newton_iterations", max_newton_iterations, "must be >= 1");
  if (max_active_set_iterations < 0)
    return message("max_active_set_iterations", max_active_set_iterations, "must be >= 0");
  if (!(window_tolerance_s >= 0.0))
    return message("window_tolerance_s", window_tolerance_s, "must be >= 0");
  if (!(multiplier_tolerance >= 0.0))
    return message("multiplier_tolerance", multiplier_tolerance, "must be >= 0");
  return {};
}

namespace {

std::string validate_all(const SingleTrainSolver::Options& options, const Train& train,
                         const Track& track, const TimeWindows& windows) {
  std::string e = options.validate();
  if (e.empty()) e = train.validate();
  if (e.empty()) e = track.validate();
  if (e.empty()) e = windows.validate(track.n_sections());
  return e;
}

}  // namespace

Strategy SingleTrainSolver::solve(const Train& train, const Track& track,
                                  const TimeWindows& windows) const {
  return solve(train, track, windows, WarmStart{});
}

Strategy SingleTrainSolver::solve(const Train& train, const Track& track,
                                  const TimeWindows& windows, const WarmStart& start) const {
  auto unsolved = [](const Strategy& x) { return x.status == SolveStatus::kNotConverged; };
  Strategy s = solve_once(train, track, windows, start, start.brake_exits);
  WarmStart cold;
  cold.fastest_times_s = start.fastest_times_s;
  // A warm start can lead Newton into the basin of a state the active-set loop cannot leave;
  // the answer must not depend on the start, so the cold path has the last word.
  if (!start.unknowns.empty() && unsolved(s)) s = solve_once(train, track, windows, cold, false);
  // A latest time so early that the train must brake into its signal needs blocks that may
  // end in a brake. They are a second pass: the first one's path is the one tested most.
  if (!unsolved(s)) return s;
  bool any_latest = false;
  for (int j = 1; j < track.n_sections(); ++j) any_latest = any_latest || windows.has_latest(j);
  if (any_latest) {
    Strategy b = solve_once(train, track, windows, cold, true);
    if (b.ok()) return b;
  }
  return s;
}

Strategy SingleTrainSolver::solve_once(const Train& train, const Track& track,
                                       const TimeWindows& windows, const WarmStart& start,
                                       bool brake_exits) const {
  if (auto e = validate_all(options_, train, track, windows); !e.empty())
    return fail(SolveStatus::kInvalidInput, e);
  Engine eng(options_, train, track, windows, brake_exits);
  if (!start.unknowns.empty()) {
    eng.budget_per_section_ = 10;
    eng.quick_adds_ = true;
  }
  Strategy out;
  // The fastest run depends on the train and track only: a warm start carries it.
  const int n = track.n_sections();
  FastestRun fr;
  if (start.fastest_times_s.size() == static_cast<size_t>(n + 1)) {
    fr.signal_times_s = start.fastest_times_s;
  } else {
    fr = fastest_run(eng.integrals(), track);
  }
  if (!check_feasible(fr, track, windows, options_.window_tolerance_s, out)) return out;
  if (forced_run(eng.integrals(), track, windows, fr, options_.window_tolerance_s, out)) return out;

  const int max_iter = options_.max_active_set_iterations > 0 ? options_.max_active_set_iterations
                                                              : 4 * n + 8;
  State st;
  bool warm = false;
  if (!start.empty() && start.unknowns.size() == 3 * start.signals.size() + 2 &&
      start.shapes.size() == start.signals.size() + 1) {
    warm = true;
    for (size_t i = 0; i < start.signals.size() && warm; ++i) {
      const int j = start.signals[i];
      const bool latest = start.bounds[i] == BoundKind::kLatest;
      warm = j > 0 && j < n && (latest ? windows.has_latest(j) : windows.has_earliest(j)) &&
             (i == 0 || start.signals[i - 1] < j);
      if (warm) st.pins.push_back(Pin{j, start.bounds[i], latest ? windows.latest_s[j] : windows.earliest_s[j]});
    }
    if (warm) {
      st.z = start.unknowns;
      for (int sh : start.shapes) st.shapes.push_back(static_cast<SecantShape>(sh));
      warm = eng.newton(st);
    }
  }
  // A warm start whose Newton solve fails is far off: solve() takes the cold path, with its
  // full budget and its own passes (this engine has the warm budget and the warm start's
  // brake exits, and would spend both on a cold solve it is not set up for).
  if (!start.unknowns.empty() && !warm)
    return fail(SolveStatus::kNotConverged, "warm start too far off");
  if (!warm && !eng.solve_single(st))
    return fail(SolveStatus::kNotConverged, "single journey did not converge");
  Engine::Evaluated ev;
  bool batching = true;
  bool late_final_left = true;
  for (int iter = 0; iter < max_iter; ++iter) {
    if (!eng.settle(st, ev))
      return fail(SolveStatus::kNotConverged, "no valid strategy for the active set");
    // Drop the pin with the most wrongly signed multiplier first.
    int worst_pin = -1;
    double worst_mult = -options_.multiplier_tolerance;
    for (size_t i = 0; i < st.pins.size(); ++i) {
      const double m = eng.multiplier(ev, i, st.pins[i].bound);
      const double scale = std::max(ev.blocks[i].mu, ev.blocks[i + 1].mu);
      if (m < worst_mult * std::max(1.0, scale)) {
        worst_mult = m / std::max(1.0, scale);
        worst_pin = static_cast<int>(i);
      }
    }
    if (worst_pin >= 0) {
      // From a warm start a release that needs a rebuild means the old active set was far
      // off: the cold path (one pin at a time from the single journey) is cheaper, and
      // solve() takes it when this one does not converge.
      if (!eng.remove_pin(st, worst_pin, !warm)) {
        if (warm) return fail(SolveStatus::kNotConverged, "warm start too far off");
        return fail(SolveStatus::kNotConverged, "could not release a window");
      }
      continue;
    }
    // Otherwise pin the most violated window. The most violated one of every block is a
    // candidate too: on a long line pinning them together in one Newton solve keeps the
    // work linear in the line's length instead of one full solve per window.
    std::vector<Pin> per_block(st.pins.size() + 1, Pin{-1, BoundKind::kLatest, 0.0});
    std::vector<double> block_worst(st.pins.size() + 1, options_.window_tolerance_s);
    size_t block = 0;
    for (int j = 1; j < n; ++j) {
      if (block < st.pins.size() && st.pins[block].signal == j) {
        ++block;
        continue;
      }
      auto consider = [&](BoundKind bound, double violation, double time_s) {
        if (violation > block_worst[block]) {
          block_worst[block] = violation;
          per_block[block] = Pin{j, bound, time_s};
        }
      };
      if (windows.has_latest(j))
        consider(BoundKind::kLatest, ev.t[j] - windows.latest_s[j], windows.latest_s[j]);
      if (windows.has_earliest(j))
        consider(BoundKind::kEarliest, windows.earliest_s[j] - ev.t[j], windows.earliest_s[j]);
    }
    // The most violated window of all (the first on a tie, as the loop meets them).
    const size_t worst_block =
        std::max_element(block_worst.begin(), block_worst.end()) - block_worst.begin();
    const Pin add = per_block[worst_block];
    // A zero-price final block may pass its signals late only because of the run drawn
    // (it brakes first): the run that passes them earliest coasts, brakes to rest at x_n
    // and waits, at the same (zero) cost. Tried once, before pinning its windows.
    if (late_final_left && per_block.back().signal >= 0 &&
        per_block.back().bound == BoundKind::kLatest && st.shapes.back() == SecantShape::kIdle) {
      late_final_left = false;
      if (eng.wait_late_at_end(st)) continue;
    }
    std::vector<Pin> batch;
    for (const Pin& p : per_block) {
      if (p.signal >= 0) batch.push_back(p);
    }
    // After a failed batch the windows go in one at a time: the failing one would stay in
    // every later batch.
    if (batching && batch.size() >= 2) {
      if (eng.add_pins_at_once(st, ev, batch)) continue;
      batching = false;
    }
    if (add.signal < 0) {
      Strategy s = finish(eng, st, ev, track);
      for (const Pin& p : st.pins) {
        s.warm_start.signals.push_back(p.signal);
        s.warm_start.bounds.push_back(p.bound);
      }
      s.warm_start.unknowns = st.z;
      s.warm_start.fastest_times_s = fr.signal_times_s;
      s.warm_start.brake_exits = brake_exits;
      for (SecantShape sh : st.shapes) s.warm_start.shapes.push_back(static_cast<int>(sh));
      s.active_set_iterations = iter + 1;
      s.newton_iterations = eng.newton_iterations_;
      return s;
    }
    if (!eng.add_pin(st, add)) {
      // As for a release: from a warm start a rebuild is the cold path's job (solve()).
      if (warm) return fail(SolveStatus::kNotConverged, "warm start too far off");
      std::vector<Pin> pins = st.pins;
      pins.push_back(add);
      std::sort(pins.begin(), pins.end(), [](const Pin& a, const Pin& b) { return a.signal < b.signal; });
      if (!eng.build(st, pins))
        return fail(SolveStatus::kNotConverged, "could not impose the window at signal " +
                                                    std::to_string(add.signal));
    }
  }
  return fail(SolveStatus::kNotConverged, "active-set iteration limit reached");
}

Strategy SingleTrainSolver::solve_equality(const Train& train, const Track& track,
                                           const TimeWindows& windows,
                                           const std::vector<int>& signals,
                                           const std::vector<BoundKind>& bound_kind) const {
  if (auto e = validate_all(options_, train, track, windows); !e.empty())
    return fail(SolveStatus::kInvalidInput, e);
  if (signals.size() != bound_kind.size())
    return fail(SolveStatus::kInvalidInput, "signals and bound_kind differ in size");
  std::vector<Pin> pins;
  for (size_t i = 0; i < signals.size(); ++i) {
    const int j = signals[i];
    if (j <= 0 || j >= track.n_sections())
      return fail(SolveStatus::kInvalidInput, "signal " + std::to_string(j) + " is not intermediate");
    const double t = bound_kind[i] == BoundKind::kLatest ? windows.latest_s[j] : windows.earliest_s[j];
    if (!std::isfinite(t))
      return fail(SolveStatus::kInvalidInput, "signal " + std::to_string(j) + " has no such bound");
    pins.push_back(Pin{j, bound_kind[i], t});
  }
  std::sort(pins.begin(), pins.end(), [](const Pin& a, const Pin& b) { return a.signal < b.signal; });
  Engine eng(options_, train, track, windows);
  Strategy out;
  {
    // Only the end-to-end time needs to be possible; the pins are checked by the solve itself.
    TimeWindows ends = TimeWindows::unconstrained(track.n_sections(), windows.depart_s, windows.arrive_s);
    if (!check_feasible(fastest_run(eng.integrals(), track), track, ends,
                        options_.window_tolerance_s, out))
      return out;
  }
  State st;
  if (!eng.build(st, pins)) return fail(SolveStatus::kNotConverged, "equality problem did not converge");
  Engine::Evaluated ev;
  if (!eng.settle(st, ev)) return fail(SolveStatus::kNotConverged, "no valid strategy for the pins");
  Strategy s = finish(eng, st, ev, track);
  s.newton_iterations = eng.newton_iterations_;
  return s;
}

}  // namespace ttsep
