#include "inner/active_set.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "inner/fastest_run.hpp"
#include "inner/forced_run.hpp"
#include "inner/graded_journey.hpp"
#include "inner/pin_operations.hpp"
#include "inner/single_journey.hpp"
#include "inner/two_sided_windows.hpp"

namespace ttsep::detail {

WarmStart WarmStartAccess::make(const PinnedChain& st, const std::vector<double>& fastest_times_s,
                                bool brake_exits, std::shared_ptr<const PhaseIntegrals> integrals,
                                const Track& track, std::vector<BlockTrajectory>&& trajectories,
                                std::shared_ptr<SolveWorkspace> workspace,
                                std::shared_ptr<const CarriedJacobian> jacobian) {
  WarmStart w;
  make_into(w, st, fastest_times_s, brake_exits, std::move(integrals), track,
            std::move(trajectories), std::move(workspace), std::move(jacobian));
  return w;
}

void WarmStartAccess::make_into(WarmStart& w, const PinnedChain& st,
                                const std::vector<double>& fastest_times_s, bool brake_exits,
                                std::shared_ptr<const PhaseIntegrals> integrals, const Track& track,
                                std::vector<BlockTrajectory>&& trajectories,
                                std::shared_ptr<SolveWorkspace> workspace,
                                std::shared_ptr<const CarriedJacobian> jacobian) {
  w.workspace_ = std::move(workspace);
  w.jacobian_ = std::move(jacobian);
  if (trajectories.size() == st.shapes.size()) {
    w.trajectories_ = std::make_shared<const std::vector<BlockTrajectory>>(std::move(trajectories));
    w.track_ = track;
  } else {
    w.trajectories_.reset();  // (track_ is read only with them)
  }
  w.signals_.clear();
  w.bounds_.clear();
  w.signals_.reserve(st.pins.size());
  w.bounds_.reserve(st.pins.size());
  for (const Pin& p : st.pins) {
    w.signals_.push_back(p.signal);
    w.bounds_.push_back(p.bound);
  }
  w.unknowns_ = st.z.values();
  w.shapes_ = st.shapes;
  w.fastest_times_s_ = fastest_times_s;
  w.brake_exits_ = brake_exits;
  w.integrals_ = std::move(integrals);
}

std::shared_ptr<const PhaseIntegrals> WarmStartAccess::integrals(const WarmStart& start,
                                                                 const Train& train) {
  if (of_train(start, train)) return start.integrals_;
  return std::make_shared<const PhaseIntegrals>(train);
}

WarmStart WarmStartAccess::fastest_only(const WarmStart& start) {
  WarmStart w;
  w.fastest_times_s_ = start.fastest_times_s_;
  w.integrals_ = start.integrals_;
  w.workspace_ = start.workspace_;
  return w;
}

}  // namespace ttsep::detail

namespace ttsep {

WarmStart WarmStart::cold() const {
  // Level track: nothing (its warm parts steer the active-set iteration); graded track: all
  // but the pinned rounds.
  WarmStart w;
  w.graded_ = detail::cold_part(graded_);
  return w;
}

}  // namespace ttsep

namespace ttsep::detail {

bool WarmStartAccess::chain(const WarmStart& start, const TimeWindows& windows, int n,
                            PinnedChain& st) {
  const size_t n_pins = start.signals_.size();
  if (start.empty() || start.bounds_.size() != n_pins ||
      start.unknowns_.size() != static_cast<size_t>(Unknowns::size_for(static_cast<int>(n_pins) + 1)) ||
      start.shapes_.size() != n_pins + 1)
    return false;
  st.pins.clear();
  st.pins.reserve(n_pins);
  for (size_t i = 0; i < n_pins; ++i) {
    const int j = start.signals_[i];
    const bool latest = start.bounds_[i] == BoundKind::kLatest;
    if (!(j > 0 && j < n && (latest ? windows.has_latest(j) : windows.has_earliest(j)) &&
          (i == 0 || start.signals_[i - 1] < j)))
      return false;
    st.pins.push_back(Pin{j, start.bounds_[i], latest ? windows.latest_s[j] : windows.earliest_s[j]});
  }
  st.z = Unknowns(start.unknowns_);
  st.shapes = start.shapes_;
  return true;
}

void WarmStartAccess::prime_newton(const WarmStart& start, ChainContext& ctx,
                                   const PinnedChain& st) {
  // The trajectories are those of this train's closed forms, brake exits and line only (a
  // warm start of another train or line restarts from its unknowns alone).
  // The factorised Jacobian serves wherever its chain fits (CarriedJacobian::fits).
  ctx.newton_workspace.carried_in = start.jacobian_;
  const Track& line = start.track_;
  if (!start.trajectories_ || start.trajectories_->size() != st.shapes.size() ||
      start.brake_exits_ != ctx.brake_exits || !of_train(start, ctx.train) ||
      line.signals_m != ctx.track.signals_m || line.gradients != ctx.track.gradients ||
      line.speed_limits != ctx.track.speed_limits)
    return;
  ctx.newton_workspace.traj = *start.trajectories_;
  ctx.newton_workspace.trajectories_at_start = true;
}

namespace {

std::string fmt(double v) {
  std::ostringstream o;
  o.precision(10);
  o << v;
  return o.str();
}

// A latest time at i followed by an earliest time at j: to arrive at x_n in time after
// passing x_j no earlier than its earliest time, the train must pass x_j at least at the speed
// v_j whose quickest run to rest takes the time left; and to have v_j at x_j it must run at
// least on the full-power curve that ends there (nothing accelerates faster), which takes the
// stretch from x_i in a bounded time when that curve does not start from rest inside it.
// The fastest run's checks do not see this: each window alone is met. (Level track; the
// arcs are shared with the outer ranges, inner/two_sided_windows.hpp.)
//
// v_j (0: none, the train may pass x_j at rest and still arrive in time; also 0 where not
// even the fastest speed there would do, which the fastest run's checks refuse).
double least_speed_after_earliest_mps(const PhaseIntegrals& pi, const Track& track,
                                      const TimeWindows& w, int j) {
  const int n = track.n_sections();
  return least_speed_to_rest_mps(pi, track.signals_m[n] - track.signals_m[j],
                                 w.arrive_s - w.earliest_s[j]);
}

// How much later than its latest time x_i would have to be passed to pass x_j at v_j_mps no
// earlier than x_j's earliest time (<= 0 or -infinity: no conflict).
double latest_then_earliest_violation_s(const PhaseIntegrals& pi, const Track& track,
                                        const TimeWindows& w, int i, int j, double v_j_mps) {
  const double longest_s =
      longest_run_into_speed_s(pi, track.signals_m[j] - track.signals_m[i], v_j_mps);
  return w.earliest_s[j] - longest_s - w.latest_s[i];
}

// The infeasible answer for the worst violation found.
Strategy infeasible(const FastestRun& fr, const TimeWindows& w, const Violation& worst);

// Necessary conditions from the fastest run; each is also sufficient for one-sided windows
// (two-sided ones, a middle train of a fleet, add check_latest_then_earliest).
bool check_feasible(const FastestRun& fr, const Track& track,
                    const TimeWindows& w, double tolerance_s, const SolverTolerances& tol,
                    Strategy& out) {
  const int n = track.n_sections();
  const double slack = w.arrive_s - w.depart_s - fr.journey_time_s();
  Violation worst;
  worst.seconds = 0.0;
  auto consider = [&](int signal, BoundKind bound, double seconds) {
    if (seconds > worst.seconds) worst = Violation{signal, bound, seconds};
  };
  consider(n, BoundKind::kArrival, -slack + tol.journey_slack_rel * std::max(1.0, fr.journey_time_s()));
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
  out = infeasible(fr, w, worst);
  return false;
}

// The conditions of latest_then_earliest_violation_s, only where an earliest time follows a
// latest one (never for one-sided windows: each such pair costs a few root solves). After
// the fastest run's checks and the forced runs, which give the exact violation where they
// apply (this one is a lower bound).
bool check_latest_then_earliest(const FastestRun& fr, const PhaseIntegrals& pi,
                                const Track& track, const TimeWindows& w, double tolerance_s,
                                Strategy& out) {
  Violation worst;
  worst.seconds = 0.0;
  int first_latest = -1;
  for (int j = 1; j < track.n_sections(); ++j) {
    if (first_latest < 0 && w.has_latest(j)) first_latest = j;
    if (first_latest < 0 || first_latest >= j || !w.has_earliest(j)) continue;
    // From rest at x_j the rest of the line takes less than the whole fastest run (a shorter
    // line): where that much time is left no speed is forced, without a root solve (most
    // signals of a long line).
    if (w.arrive_s - w.earliest_s[j] >= fr.journey_time_s()) continue;
    const double v_j = least_speed_after_earliest_mps(pi, track, w, j);
    if (!(v_j > 0.0)) continue;
    for (int i = first_latest; i < j; ++i) {
      if (!w.has_latest(i)) continue;
      const double seconds = latest_then_earliest_violation_s(pi, track, w, i, j, v_j);
      if (seconds > worst.seconds) worst = Violation{i, BoundKind::kLatest, seconds};
    }
  }
  if (worst.seconds <= tolerance_s) return true;
  out = infeasible(fr, w, worst);
  return false;
}

Strategy infeasible(const FastestRun& fr, const TimeWindows& w, const Violation& worst) {
  Strategy out = failed(SolveStatus::kInfeasible, "");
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
  return out;
}

// ev: the evaluation of st (with the signals located) that the last check was made on; its
// times, speeds and phases are swapped into the result (its blocks stay). storage: a strategy
// whose storage the result takes over (null: none).
Strategy finish(const ChainContext& ctx, const PinnedChain& st, Evaluated& ev, Strategy* storage) {
  const Track& track = ctx.track;
  for (size_t j = 0; j < ev.t.size(); ++j) {
    // Every number below is printed: none may be NaN, and time must run forward.
    if (!std::isfinite(ev.t[j]) || !std::isfinite(ev.v[j]) || (j > 0 && !(ev.t[j] > ev.t[j - 1])))
      return failed(SolveStatus::kNotConverged, "the strategy could not be located at signal " +
                                                  std::to_string(j));
  }
  Strategy s = storage ? cleared_keeping_storage(std::move(*storage)) : Strategy{};
  const int n = track.n_sections();
  s.status = SolveStatus::kOptimal;
  s.message = "optimal";
  s.energy = ev.energy;
  // Swapped: the evaluation's vectors keep the old result's storage for the next solve.
  s.signal_times_s.swap(ev.t);
  s.signal_speeds_mps.swap(ev.v);
  s.phases.swap(ev.phases);
  s.blocks.reserve(ev.blocks.size());
  s.active.reserve(st.pins.size());
  s.active_bound.reserve(st.pins.size());
  s.d_energy_d_earliest.assign(n + 1, 0.0);
  s.d_energy_d_latest.assign(n + 1, 0.0);
  s.hold_speeds_mps.assign(n, kNaN);
  int first_section = 0;
  for (size_t b = 0; b < ev.blocks.size(); ++b) {
    const auto& bt = ev.blocks[b];
    Block& blk = s.blocks.emplace_back();  // in place, as the phases (ChainContext::evaluate)
    blk.first_section = first_section;
    blk.last_section = b < st.pins.size() ? st.pins[b].signal - 1 : n - 1;
    blk.lambda = bt.lambda.value();
    blk.mu = bt.mu.value();
    blk.has_hold = shape_row(st.shapes[b]).has_hold;
    blk.shape = to_string(st.shapes[b]);
    blk.hold_speed_mps = st.shapes[b] == BlockShape::kPure ? ctx.tangent_point(blk.lambda)
                         : w_is_speed(st.shapes[b])       ? ctx.speed(st.z.w(static_cast<int>(b)))
                                                          : kNaN;
    blk.hold_length_m = blk.has_hold ? std::max(0.0, bt.hold_length_m) : 0.0;
    if (blk.has_hold) {
      for (int k = blk.first_section; k <= blk.last_section; ++k) s.hold_speeds_mps[k] = blk.hold_speed_mps;
    }
    if (bt.brake_speed_mps > 0.0) s.brake_speed_mps = bt.brake_speed_mps;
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

Strategy failed(SolveStatus status, std::string message) {
  Strategy s;
  s.status = status;
  s.message = std::move(message);
  return s;
}

Strategy solve_active_set(const SingleTrainSolver::Options& options, const Train& train,
                          const Track& track, const TimeWindows& windows, const WarmStart& start,
                          bool brake_exits, Strategy* storage, WarmStart* recycle) {
  const SolverTolerances tol;
  ChainContext ctx(options, tol, train, track, windows, brake_exits,
                   WarmStartAccess::integrals(start, train), WarmStartAccess::workspace(start));
  if (!start.empty()) {
    ctx.budget_per_section = tol.newton_budget_per_section_warm;
    ctx.quick_adds = true;
  }
  PinOperations ops(ctx);
  Strategy out;
  // The fastest run depends on the train and track only: a warm start of this train carries
  // it (another train's would misjudge feasibility).
  const int n = track.n_sections();
  FastestRun fr;
  if (WarmStartAccess::of_train(start, train) &&
      WarmStartAccess::fastest_times_s(start).size() == static_cast<size_t>(n + 1)) {
    fr.signal_times_s = WarmStartAccess::fastest_times_s(start);
  } else {
    fr = fastest_run(ctx.integrals, track);
  }
  if (!check_feasible(fr, track, windows, options.window_tolerance_s, tol, out)) return out;
  ctx.fastest_times_s = fr.signal_times_s;
  if (forced_run(ctx.integrals, track, windows, fr, options.window_tolerance_s, tol.wait_time_rel,
                 out))
    return out;
  if (!check_latest_then_earliest(fr, ctx.integrals, track, windows, options.window_tolerance_s,
                                  out))
    return out;

  const int max_iter = options.max_active_set_iterations > 0 ? options.max_active_set_iterations
                                                             : 4 * n + 8;
  PinnedChain st;
  bool warm = WarmStartAccess::chain(start, windows, n, st);
  if (warm) WarmStartAccess::prime_newton(start, ctx, st);
  warm = warm && ctx.newton(st);
  // A warm start whose Newton solve fails is far off: solve() takes the cold path, with its
  // full budget and its own passes (this context has the warm budget and the warm start's
  // brake exits, and would spend both on a cold solve it is not set up for).
  if (!start.empty() && !warm) return failed(SolveStatus::kNotConverged, "warm start too far off");
  if (!warm && !solve_single_journey(ctx, st))
    return failed(SolveStatus::kNotConverged, "single journey did not converge");
  // In the workspace: its vectors' storage serves the next solve from this one's warm start.
  Evaluated& ev = ctx.lease.get().evaluated;
  bool batching = true;
  bool late_final_left = true;
  // Every (active set, window added to it) the loop has tried. Where a new pin's own multiplier
  // comes out wrongly signed, its release restores the set it was added to, and the same window
  // is the most violated again: the loop would repeat the pair until its limit (a middle
  // train of an 8-train fleet: {10E, 11E} + 13E, 13E released, 68 times; tests/random_windows/
  // active-set-cycle-fleet-middle.toml). The second time a pair comes up the window goes in
  // against an old pin instead (the exchange releases the nearest one first).
  std::vector<std::vector<Pin>> tried_adds;
  int repeated_exchanges = 0;  // adds of a window tried before, made by exchange
  const auto same_pins = [](const std::vector<Pin>& a, const std::vector<Pin>& b) {
    return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const Pin& p, const Pin& q) {
      return p.signal == q.signal && p.bound == q.bound;
    });
  };
  for (int iter = 0; iter < max_iter; ++iter) {
    if (!ops.settle(st, ev))
      return failed(SolveStatus::kNotConverged, "no valid strategy for the active set");
    // Drop the pin with the most wrongly signed multiplier first.
    int worst_pin = -1;
    double worst_mult = -options.multiplier_tolerance;
    for (size_t i = 0; i < st.pins.size(); ++i) {
      const double m = ChainContext::multiplier(ev, i, st.pins[i].bound);
      const double scale = std::max(ev.blocks[i].mu.value(), ev.blocks[i + 1].mu.value());
      if (m < worst_mult * std::max(1.0, scale)) {
        worst_mult = m / std::max(1.0, scale);
        worst_pin = static_cast<int>(i);
      }
    }
    if (worst_pin >= 0) {
      // From a warm start a release that needs a rebuild means the old active set was far
      // off: the cold path (one pin at a time from the single journey) is cheaper, and
      // solve() takes it when this one does not converge.
      if (!ops.remove_pin(st, worst_pin, !warm)) {
        if (warm) return failed(SolveStatus::kNotConverged, "warm start too far off");
        return failed(SolveStatus::kNotConverged, "could not release a window");
      }
      continue;
    }
    // Otherwise pin the most violated window. The most violated one of every block is a
    // candidate too: on a long line pinning them together in one Newton solve keeps the
    // work linear in the line's length instead of one full solve per window.
    // (In the workspace: no allocation per iteration.)
    std::vector<Pin>& per_block = ctx.lease.get().per_block;
    std::vector<double>& block_worst = ctx.lease.get().block_worst;
    per_block.assign(st.pins.size() + 1, Pin{-1, BoundKind::kLatest, 0.0});
    block_worst.assign(st.pins.size() + 1, options.window_tolerance_s);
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
        per_block.back().bound == BoundKind::kLatest && st.shapes.back() == BlockShape::kIdle) {
      late_final_left = false;
      if (ops.wait_late_at_end(st)) continue;
    }
    std::vector<Pin> batch;
    for (const Pin& p : per_block) {
      if (p.signal >= 0) batch.push_back(p);
    }
    // After a failed batch the windows go in one at a time: the failing one would stay in
    // every later batch.
    if (batching && batch.size() >= 2) {
      if (ops.add_pins_at_once(st, ev, batch)) continue;
      batching = false;
    }
    if (add.signal < 0) {
      Strategy s = finish(ctx, st, ev, storage);
      std::vector<BlockSpec>& specs = ctx.lease.get().specs;
      ctx.specs_for(st.pins, specs);
      auto jacobian = carry_jacobian(ctx.newton_workspace, specs);
      if (recycle && s.ok()) {
        // (start, which recycle may be, is not read from here on: solve() reads it again
        // only after a result that is not optimal.)
        WarmStartAccess::make_into(*recycle, st, fr.signal_times_s, brake_exits, ctx.integrals_ptr,
                                   track, std::move(ev.blocks), ctx.lease.shared(),
                                   std::move(jacobian));
        s.warm_start = std::move(*recycle);
      } else {
        s.warm_start = WarmStartAccess::make(st, fr.signal_times_s, brake_exits, ctx.integrals_ptr,
                                             track, std::move(ev.blocks), ctx.lease.shared(),
                                             std::move(jacobian));
      }
      s.active_set_iterations = iter + 1;
      s.newton_iterations = ctx.newton_iterations;
      return s;
    }
    std::vector<Pin> attempt = st.pins;
    attempt.push_back(add);
    const bool repeated = std::any_of(tried_adds.begin(), tried_adds.end(),
                                      [&](const std::vector<Pin>& t) { return same_pins(t, attempt); });
    if (repeated) {
      ++repeated_exchanges;
      if (!ops.exchange_pin(st, add))
        return failed(SolveStatus::kNotConverged,
                      "the window at signal " + std::to_string(add.signal) +
                          " is released each time it is imposed, and no exchange imposes it");
      continue;
    }
    tried_adds.push_back(std::move(attempt));
    ops.watch(add);
    if (!ops.add_pin(st, add)) {
      // As for a release: from a warm start a rebuild is the cold path's job (solve()).
      if (warm) return failed(SolveStatus::kNotConverged, "warm start too far off");
      // Where the fallbacks fail too, the message names how far this first add got.
      const AddStall first_add = ops.stall();
      std::vector<Pin> pins = st.pins;
      pins.push_back(add);
      sort_by_signal(pins);
      if (!ops.build(st, pins) && !ops.add_pin(st, add, true) && !ops.exchange_pin(st, add))
        return failed(SolveStatus::kNotConverged, "could not impose the window at signal " +
                                                    std::to_string(add.signal) + " (" + first_add.describe() +
                                                    (first_add.theta < 0.0 && ops.stall().theta >= 0.0
                                                         ? "; later adds: " + ops.stall().describe()
                                                         : std::string()) +
                                                    ")");
    }
  }
  // Named where the loop went round in exchanges: each window it adds cannot be held with
  // the pins there, and the exchange swaps one for the other (a cycle of active sets).
  std::ostringstream why;
  why << "active-set iteration limit reached";
  if (repeated_exchanges > 0) {
    why << " (" << repeated_exchanges
        << " adds of a window tried before went in by exchange; the last active set:";
    for (const Pin& p : st.pins) why << " " << p.signal << (p.bound == BoundKind::kLatest ? "L" : "E");
    why << ")";
  }
  return failed(SolveStatus::kNotConverged, why.str());
}

Strategy solve_pinned(const SingleTrainSolver::Options& options, const Train& train,
                      const Track& track, const TimeWindows& windows, const std::vector<Pin>& pins) {
  const SolverTolerances tol;
  ChainContext ctx(options, tol, train, track, windows, false,
                   std::make_shared<const PhaseIntegrals>(train));
  PinOperations ops(ctx);
  Strategy out;
  {
    // Only the end-to-end time needs to be possible; the pins are checked by the solve itself.
    TimeWindows ends = TimeWindows::unconstrained(track.n_sections(), windows.depart_s, windows.arrive_s);
    if (!check_feasible(fastest_run(ctx.integrals, track), track, ends, options.window_tolerance_s,
                        tol, out))
      return out;
  }
  PinnedChain st;
  if (!ops.build(st, pins)) return failed(SolveStatus::kNotConverged, "equality problem did not converge");
  Evaluated ev;
  if (!ops.settle(st, ev)) return failed(SolveStatus::kNotConverged, "no valid strategy for the pins");
  Strategy s = finish(ctx, st, ev, nullptr);
  s.newton_iterations = ctx.newton_iterations;
  return s;
}

}  // namespace ttsep::detail
