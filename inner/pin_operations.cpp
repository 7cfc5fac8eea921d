#include "inner/pin_operations.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "inner/single_journey.hpp"

namespace ttsep::detail {

namespace {

// Position of a new pin at `signal` among the chain's pins.
int position_of(const std::vector<Pin>& pins, int signal) {
  int pos = 0;
  while (pos < static_cast<int>(pins.size()) && pins[pos].signal < signal) ++pos;
  return pos;
}

}  // namespace

std::string AddStall::describe() const {
  std::ostringstream o;
  auto letter = [](BoundKind b) { return b == BoundKind::kLatest ? 'L' : 'E'; };
  if (theta < 0.0) {
    o << "pin " << signal << letter(bound) << ": no continuation converged";
    return o.str();
  }
  o.precision(6);
  o << "pin " << signal << letter(bound) << ", furthest " << theta << " of the move:";
  for (size_t b = 0; b < shapes.size(); ++b) {
    if (b > 0 && b - 1 < pins.size())
      o << " " << pins[b - 1].signal << letter(pins[b - 1].bound)
        << (static_cast<int>(b) == pos + 1 ? "*" : "");
    o << " " << to_string(shapes[b]);
  }
  o << ", sigma after " << sigma_after;
  return o.str();
}

// The split block's two halves start from its line with their speeds scaled by how much
// their time changes, which puts the guess on the side of the hold-through kink that the
// pin calls for. xi_nat: the coordinate of v_nat where known beyond what v_nat resolves
// (NaN otherwise). These rules say how each shape splits (a wait stays at its terminal, a
// zero-price run splits into two); a shape without a rule here splits as its line.
PinnedChain PinOperations::split_guess(const PinnedChain& st, int pos, const Pin& pin,
                                     double t_nat, double v_nat, double xi_nat, double target_s,
                                     BlockShape force0, BlockShape force1, bool force) const {
  const SolverTolerances& tol = ctx_.tol;
  const int b = pos;
  const int n_pins = static_cast<int>(st.pins.size());
  const double t_start = b == 0 ? ctx_.windows.depart_s : st.pins[b - 1].time_s;
  const double t_end = b < n_pins ? st.pins[b].time_s : ctx_.windows.arrive_s;
  const double tau0 = t_nat - t_start, tau1 = t_end - t_nat;
  const double tau0_new = target_s - t_start, tau1_new = t_end - target_s;
  const double w = ctx_.speed(st.z.w(b));
  const double sigma = st.z.sigma(b);
  const double v_cap = tol.max_guess_top_fraction * ctx_.v_top;
  // Which part of the old block the signal falls in decides the halves' shapes: the half
  // that holds only one arc of it is a pure arc on the old line.
  const BlockTrajectory bt = ctx_.model_for(st.pins).trajectory(b, st.z, st.shapes[b]);
  const int k_start = b == 0 ? 0 : st.pins[b - 1].signal;
  const double offset = ctx_.track.signals_m[pin.signal] - ctx_.track.signals_m[k_start];
  const double entry_end = bt.pieces[0].integrals.distance_m;
  const double hold_end =
      entry_end + (shape_row(st.shapes[b]).has_hold ? bt.pieces[1].integrals.distance_m : 0.0);
  BlockShape s0 = st.shapes[b], s1 = st.shapes[b];
  if (st.shapes[b] != BlockShape::kPure) {
    if (offset < entry_end) s0 = BlockShape::kPure;
    if (offset > hold_end) s1 = BlockShape::kPure;
  }
  // A first block that is one power arc from rest has its time fixed by its length, so it
  // cannot meet a pin: it becomes a tangent block holding (for zero length) at v_nat.
  const bool first_from_rest = b == 0 && s0 == BlockShape::kPure;
  if (first_from_rest) s0 = BlockShape::kTangent;
  // A wait stays in the half at its terminal and absorbs the change of that half's time;
  // the other half runs on the old line.
  const bool wait_start = st.shapes[b] == BlockShape::kWaitStart;
  const bool wait_end = st.shapes[b] == BlockShape::kWaitEnd;
  if (wait_start) {
    s0 = BlockShape::kWaitStart;
    s1 = BlockShape::kPure;
  }
  if (wait_end) {
    s0 = BlockShape::kPure;
    s1 = BlockShape::kWaitEnd;
  }
  const double wait_s = (wait_start || wait_end)
                            ? bt.pieces[wait_start ? 0 : bt.n_pieces - 1].integrals.time_s
                            : 0.0;
  // A zero-price final block splits into two: the train is anywhere on its run without
  // traction, and the halves keep its speeds (their unknowns are set below).
  // So does a wait at x_n on the zero line (a zero price too): the first half is the run
  // without traction, the second keeps the wait.
  const bool zero_wait = wait_end && bt.lambda.value() == 0.0 && bt.mu.value() == 0.0;
  const bool idle = st.shapes[b] == BlockShape::kIdle || zero_wait;
  if (idle) s0 = BlockShape::kIdle;
  if (idle && !zero_wait) s1 = BlockShape::kIdle;
  // The earliest-passing wait at x_n splits into a coast into the signal and the same run
  // after it.
  const bool late_wait = st.shapes[b] == BlockShape::kWaitEndLate;
  if (late_wait) {
    s0 = BlockShape::kIdleLate;
    s1 = BlockShape::kWaitEndLate;
  }
  // A latest time on the fastest run's leaves only full power from rest before it.
  const bool fastest = b == 0 && ctx_.on_fastest_bound(pin);
  if (fastest) s0 = BlockShape::kFastest;
  // An earliest time on the latest run's leaves only the fastest run's rest after it.
  if (b == n_pins && ctx_.on_latest_run_bound(pin)) s1 = BlockShape::kFastestTail;
  if (force) {
    s0 = force0;
    s1 = force1;
  }
  const auto [xi_line, sigma_line] = ctx_.pure_params(bt.lambda.value(), bt.mu.value());
  auto params = [&](BlockShape shape, double scale) -> std::pair<double, double> {
    if (shape == BlockShape::kIdle) return {0.8, 0.6};
    if (shape == BlockShape::kFastest || shape == BlockShape::kFastestTail) return {0.0, 0.0};
    if (shape == BlockShape::kIdleLate) return {late_wait ? 1.0 - tol.zero_price_entry_offset : 0.9, 1.0};
    if (shape == BlockShape::kWaitEndLate) {
      // Same brake speed (relative to the new entry speed v_nat), the wait as before.
      const double wait = late_wait ? bt.pieces[bt.n_pieces - 1].integrals.time_s : 0.0;
      const double u_b = late_wait ? bt.brake_speed_mps : 0.5 * v_nat;
      return {std::min(1.0, u_b / std::max(v_nat, 1e-300)),
              std::max(0.0, wait + tau1_new - tau1) / tau1_new};
    }
    if (shape == BlockShape::kWaitStart && wait_start) {
      return {st.z.w(b), std::max(0.0, wait_s + tau0_new - tau0) / tau0_new};
    }
    if (shape == BlockShape::kWaitEnd && wait_end) {
      return {std::max(1.0, st.z.w(b)), std::max(0.0, wait_s + tau1_new - tau1) / tau1_new};
    }
    // A new wait takes the time this half gains, on the old line (as far as it may).
    const double r0 = ctx_.train.r0_mps2;
    if (shape == BlockShape::kWaitStart) {
      const double lambda_ref = ctx_.scale.lambda_ref;
      return {std::min(bt.lambda.value(), r0) / lambda_ref, std::max(0.0, tau0_new - tau0) / tau0_new};
    }
    if (shape == BlockShape::kWaitEnd) {
      // After a zero-price block the wait stays on the zero line (brake, coast to rest).
      const double a = s0 == BlockShape::kIdle ? 1.0 - 1e-3
                       : r0 > 0.0                 ? 1.0 + std::clamp(bt.lambda.value() / r0, 0.0, 1.0)
                                                  : 1.0;
      return {a, std::max(0.0, tau1_new - tau1) / tau1_new};
    }
    if (force && shape != BlockShape::kTangent && shape != BlockShape::kPure) {
      return {ctx_.coord(std::min(v_cap, w * scale)), -tol.secant_start_sigma};
    }
    if (shape == BlockShape::kPure) {
      return st.shapes[b] == BlockShape::kPure ? std::make_pair(st.z.w(b), sigma)
                                                : std::make_pair(xi_line, sigma_line);
    }
    return {ctx_.coord(std::min(v_cap, w * scale)), sigma};
  };
  auto [xi0, sg0] = params(s0, tau0 / tau0_new);
  if (first_from_rest && s0 == BlockShape::kTangent) {
    // The hold appears inside the power arc at the speed whose tangent crosses the old
    // line at v_nat (costate continuity there), however small the time it must absorb.
    auto gap = [&](double v) {
      return ctx_.train.phi_slope(v) * v_nat - ctx_.train.psi(v) - (bt.lambda.value() * v_nat - bt.mu.value());
    };
    double v0 = 0.5 * v_nat;
    const double v_lo = 1e-6 * v_nat, v_hi = v_nat * (1.0 - 1e-12);
    if (gap(v_lo) < 0.0 && gap(v_hi) > 0.0) v0 = toms748(gap, v_lo, v_hi);
    xi0 = ctx_.coord(v0);
    sg0 = 0.0;
  }
  auto [xi1, sg1] = params(s1, tau1 / tau1_new);
  if (idle && s0 == BlockShape::kIdle && bt.n_pieces == 3) {
    // Pieces brake u_in -> v1, coast v1 -> u_b (0 for the wait), then brake to rest or
    // wait; the first half ends where the signal falls, the second starts from there.
    const double u_in = bt.pieces[0].v0_mps, v1 = bt.pieces[0].v1_mps, u_b = bt.pieces[1].v1_mps;
    const bool in_brake = offset <= entry_end;
    xi0 = (in_brake ? v_nat : v1) / u_in;
    sg0 = 1.0;
    if (s1 == BlockShape::kIdle) {
      xi1 = in_brake ? v1 / v_nat : 1.0;
      sg1 = in_brake ? u_b / v1 : std::min(1.0, u_b / v_nat);
    } else if (s1 == BlockShape::kWaitEnd) {
      xi1 = in_brake ? v1 / v_nat : 1.0;  // on the zero line: brake to v1, coast to rest
    }
  }
  double u = v_nat;
  const double w0 = ctx_.speed(xi0), w1 = ctx_.speed(xi1);
  if (s0 == BlockShape::kTangent && s1 == BlockShape::kTangent && std::abs(v_nat - w) <= tol.same_speed_rel * w &&
      std::abs(w0 - w1) > tol.distinct_speed_rel * w) {
    u = (ctx_.train.psi(w0) - ctx_.train.psi(w1)) / (ctx_.train.phi_slope(w0) - ctx_.train.phi_slope(w1));
  }
  PinnedChain g = st;
  g.pins.insert(g.pins.begin() + pos, Pin{pin.signal, pin.bound, target_s});
  g.z.insert_block(b, xi0, sg0, u == v_nat && std::isfinite(xi_nat) ? xi_nat : ctx_.coord(u));
  g.z.w(b + 1) = xi1;
  g.z.sigma(b + 1) = sg1;
  g.shapes.insert(g.shapes.begin() + b, s0);
  g.shapes[b + 1] = s1;
  ctx_.reset_holds(g, {b, b + 1});
  return g;
}


bool PinOperations::tail_without_traction(const PinnedChain& st, int pos, const Pin& pin,
                                          double v_mps) const {
  // The new block after the pin ends at the next pin, or at rest at x_n.
  const bool final_block = pos == static_cast<int>(st.pins.size());
  const int end_signal = final_block ? ctx_.track.n_sections() : st.pins[pos].signal;
  const double end_s = final_block ? ctx_.windows.arrive_s : st.pins[pos].time_s;
  const double length_m = ctx_.track.signals_m[end_signal] - ctx_.track.signals_m[pin.signal];
  const double time_s = end_s - pin.time_s;
  if (!(v_mps > 0.0) || !(length_m > 0.0)) return false;
  if (!final_block) {
    // Inside a zero-price tail the quickest such run coasts into its end signal.
    const double u_lo = ctx_.tol.min_brake_speed_fraction * v_mps;
    auto short_of = [&](double u) { return ctx_.integrals.coast(v_mps, u).distance_m - length_m; };
    if (!(short_of(u_lo) > 0.0)) return false;
    const double u_end = toms748(short_of, u_lo, v_mps);
    return ctx_.integrals.coast(v_mps, u_end).time_s <= time_s;
  }
  // At the end of the line it coasts to where a full brake stops at x_n (as
  // wait_late_at_end draws it): a 1-D root in the brake speed.
  auto rest = [&](double u_b) {
    return ctx_.integrals.coast(v_mps, u_b).distance_m + ctx_.integrals.brake(u_b, 0.0).distance_m -
           length_m;
  };
  const double u_lo = ctx_.tol.min_brake_speed_fraction * v_mps;
  if (!(rest(u_lo) > 0.0) || !(rest(v_mps) < 0.0)) return false;
  const double u_b = toms748(rest, u_lo, v_mps);
  const double motion_s = ctx_.integrals.coast(v_mps, u_b).time_s + ctx_.integrals.brake(u_b, 0.0).time_s;
  return motion_s <= time_s;
}

bool PinOperations::add_pin(PinnedChain& st, const Pin& pin, bool pair_starts) {
  const SolverTolerances& tol = ctx_.tol;
  // The fastest arcs before this pin meet every window before it (the input is feasible):
  // the pins there go, and the chain is rebuilt with this one first.
  if (ctx_.on_fastest_bound(pin) && !st.pins.empty() && st.pins[0].signal < pin.signal) {
    std::vector<Pin> pins{pin};
    for (const Pin& p : st.pins) {
      if (p.signal > pin.signal) pins.push_back(p);
    }
    return build(st, pins);
  }
  // Likewise the fastest run's rest after an earliest time on the latest run's.
  if (ctx_.on_latest_run_bound(pin) && !st.pins.empty() && st.pins.back().signal > pin.signal) {
    std::vector<Pin> pins;
    for (const Pin& p : st.pins) {
      if (p.signal < pin.signal) pins.push_back(p);
    }
    pins.push_back(pin);
    return build(st, pins);
  }
  Evaluated ev = ctx_.evaluate(st, false);
  ctx_.locate(ev, pin.signal);
  const double t_nat = ev.t[pin.signal];
  const double v_nat = ev.v[pin.signal];
  const int pos = position_of(st.pins, pin.signal);
  // Within e^-37 of the top speed v_nat has lost its gap; the arc it lies on has not.
  const double xi_nat = ctx_.integrals.log_top_speed() - ev.log_gap[pin.signal];
  // A pin that leaves the block after it at least the time of the quickest run without
  // traction from the signal's speed, where that block is final or followed by a zero-price
  // one, turns it to zero price, which neither the direct split nor the continuation
  // reaches (their Newton runs stall, at up to 40 trajectories an iteration): the pairs
  // with a zero-price block after the pin go first there.
  const bool final_after = pos == static_cast<int>(st.pins.size());
  if (!ctx_.quick_adds && (final_after || zero_price(st.shapes[pos + 1])) &&
      tail_without_traction(st, pos, pin, v_nat)) {
    const int n_after = st.n_blocks() + 1;
    const BlockShape after = final_after ? BlockShape::kTangent : st.shapes[pos + 1];
    for (const ShapeRow* r0 = shape_rows_begin(); r0 != shape_rows_end(); ++r0) {
      if (r0->switch_only || !shape_fits(r0->shape, pos, n_after, BlockShape::kIdle) ||
          !shape_fits(BlockShape::kIdle, pos + 1, n_after, after))
        continue;
      PinnedChain trial =
          split_guess(st, pos, pin, t_nat, v_nat, xi_nat, pin.time_s, r0->shape, BlockShape::kIdle, true);
      if (ctx_.newton(trial) && ctx_.valid(trial)) {
        st = trial;
        return true;
      }
    }
  }
  PinnedChain direct = split_guess(st, pos, pin, t_nat, v_nat, xi_nat, pin.time_s);
  if (ctx_.newton(direct) && ctx_.valid(direct)) {
    st = direct;
    return true;
  }
  // Continuation in the pinned time, each step from the last converged one (the split at
  // the natural time is exact). Where a pin changes both halves' shapes at once a pair of
  // shapes tried directly (below) is often far cheaper, and elsewhere the continuation
  // is: it gets a short budget first, the pairs come next, then it resumes.
  PinnedChain good = split_guess(st, pos, pin, t_nat, v_nat, xi_nat, t_nat);
  double theta_ok = 0.0, step = 0.5;
  PinnedChain prev;  // the state before `good` on the path (at theta_prev; < 0: none)
  double theta_prev = -1.0;
  int attempt = 0;
  auto continuation = [&](int budget) {
    const int stop_at = ctx_.newton_iterations + budget;
    for (; attempt < tol.max_continuation_steps && theta_ok < 1.0 &&
           step > tol.min_continuation_step && ctx_.newton_iterations < stop_at;
         ++attempt) {
      const double theta = std::min(1.0, theta_ok + step);
      PinnedChain trial = good;
      trial.pins[pos].time_s = t_nat + theta * (pin.time_s - t_nat);
      // The secant through the last two states (same shapes) predicts the next: where the
      // unknowns run away (a line steepening without bound as a window nears the fastest
      // run's time) steps from the last state alone stay too short to get there.
      bool conv = false;
      if (theta_prev >= 0.0 && theta_prev < theta_ok && prev.shapes == good.shapes) {
        PinnedChain predicted = trial;
        std::vector<double> z = good.z.values();
        const std::vector<double>& z_prev = prev.z.values();
        const double r = (theta - theta_ok) / (theta_ok - theta_prev);
        for (size_t i = 0; i < z.size(); ++i) z[i] += r * (z[i] - z_prev[i]);
        predicted.z = Unknowns(z);
        if (ctx_.newton(predicted)) {
          trial = predicted;
          conv = true;
        }
      }
      if (!conv) conv = ctx_.newton(trial);
      Evaluated ev_trial;
      bool ok = conv && (ctx_.valid(trial) || settle(trial, ev_trial));
      if (!ok && step < tol.shape_switch_below_step) ok = switch_shape(trial, good, {pos, pos + 1});
      if (ok) {
        prev = good;
        theta_prev = theta_ok;
        good = trial;
        theta_ok = theta;
        step *= 2.0;
        if (pin.signal == stall_.signal && pin.bound == stall_.bound && theta > stall_.theta) {
          stall_.theta = theta;
          stall_.pos = pos;
          stall_.pins = good.pins;
          stall_.shapes = good.shapes;
          stall_.sigma_after = good.z.sigma(pos + 1);
        }
      } else {
        step *= 0.5;
      }
    }
    return theta_ok == 1.0;
  };
  const bool from_natural = ctx_.newton(good) && ctx_.valid(good);
  if (!from_natural) good.shapes.clear();
  if (from_natural && continuation(ctx_.quick_adds ? tol.warm_continuation_iterations
                                                   : tol.cold_continuation_iterations)) {
    st = good;
    return true;
  }
  // From a warm start the cold path (solve()) is usually cheaper than the long fallbacks.
  if (ctx_.quick_adds) return false;
  // A pin can change both halves' shapes at once (a hold appearing on one side as it
  // vanishes on the other), which Newton does not find by itself: try each pair.
  // After the split: block pos, then pos + 1, then the old block pos + 1 (if any).
  const int n_after = st.n_blocks() + 1;
  const BlockShape after = pos + 1 < st.n_blocks() ? st.shapes[pos + 1] : BlockShape::kTangent;
  for (const ShapeRow* r0 = shape_rows_begin(); r0 != shape_rows_end(); ++r0) {
    for (const ShapeRow* r1 = shape_rows_begin(); r1 != shape_rows_end(); ++r1) {
      const BlockShape s0 = r0->shape, s1 = r1->shape;
      if (r0->switch_only || r1->switch_only || !shape_fits(s0, pos, n_after, s1) ||
          !shape_fits(s1, pos + 1, n_after, after))
        continue;
      PinnedChain trial = split_guess(st, pos, pin, t_nat, v_nat, xi_nat, pin.time_s, s0, s1, true);
      if (ctx_.newton(trial) && ctx_.valid(trial)) {
        st = trial;
        return true;
      }
    }
  }
  if (from_natural && continuation(std::numeric_limits<int>::max() / 2)) {
    st = good;
    return true;
  }
  // Where neither the split at the natural time (the signal at a kink of the old block, such
  // as the start of its final brake) nor any pair at the pinned time converges, a pair of
  // shapes may still hold part of the way: each pair is tried at fractions of the move, and
  // the continuation resumes from the first that converges.
  if (!pair_starts) return false;
  for (const double theta0 : tol.pair_start_fractions) {
    for (const ShapeRow* r0 = shape_rows_begin(); r0 != shape_rows_end(); ++r0) {
      for (const ShapeRow* r1 = shape_rows_begin(); r1 != shape_rows_end(); ++r1) {
        const BlockShape s0 = r0->shape, s1 = r1->shape;
        if (r0->switch_only || r1->switch_only || !shape_fits(s0, pos, n_after, s1) ||
            !shape_fits(s1, pos + 1, n_after, after))
          continue;
        const double t0 = t_nat + theta0 * (pin.time_s - t_nat);
        PinnedChain trial = split_guess(st, pos, pin, t_nat, v_nat, xi_nat, t0, s0, s1, true);
        if (!ctx_.newton(trial) || !ctx_.valid(trial)) continue;
        good = trial;
        good.pins[pos].time_s = t0;
        // The continuation measures theta from t_nat: the pair's state is theta0's.
        theta_ok = theta0;
        theta_prev = -1.0;
        step = std::min(0.5, theta0);
        attempt = 0;
        if (continuation(std::numeric_limits<int>::max() / 2)) {
          st = good;
          return true;
        }
      }
    }
  }
  // A signal on the final brake of the final block has no split at the natural time with
  // the usual halves (the second would coast before braking on); with brake exits the first
  // half brakes into the signal and the second brakes on to rest, and the continuation
  // starts from there (after the pairs started part of the way, which it would
  // otherwise pre-empt on the sets they solve).
  if (!from_natural && ctx_.brake_exits &&
      split_on_final_brake(st, pos, pin, t_nat, v_nat, xi_nat, good)) {
    theta_ok = 0.0;
    theta_prev = -1.0;
    step = 0.5;
    attempt = 0;
    if (continuation(std::numeric_limits<int>::max() / 2)) {
      st = good;
      return true;
    }
  }
  return false;
}

bool PinOperations::split_on_final_brake(const PinnedChain& st, int pos, const Pin& pin,
                                         double t_nat, double v_nat, double xi_nat,
                                         PinnedChain& good) {
  // Only a signal on the final brake of the final block: the first half then brakes into the
  // signal (a brake exit) and the second half brakes on to rest, at the natural time without
  // a wait: kWaitEnd on a line below zero, the line's value at the signal matched to the
  // first half's (continuity of the costate through a brake).
  if (pos != static_cast<int>(st.pins.size()) || !(ctx_.train.r0_mps2 > 0.0) || !(v_nat > 0.0))
    return false;
  const BlockTrajectory bt = ctx_.model_for(st.pins).trajectory(pos, st.z, st.shapes[pos]);
  if (!bt.finite || bt.n_pieces < 2) return false;
  const Piece& last = bt.pieces[bt.n_pieces - 1];
  const int k_start = pos == 0 ? 0 : st.pins[pos - 1].signal;
  const double offset = ctx_.track.signals_m[pin.signal] - ctx_.track.signals_m[k_start];
  if (last.kind != PhaseKind::kBrake || last.v1_mps != 0.0 ||
      !(offset > bt.distance_m.value() - last.integrals.distance_m))
    return false;
  const double line = bt.lambda.value() * v_nat - bt.mu.value();
  if (!(line < 0.0)) return false;
  PinnedChain g = split_guess(st, pos, pin, t_nat, v_nat, xi_nat, t_nat, st.shapes[pos],
                              BlockShape::kWaitEnd, true);
  // The first half keeps the old line (a forced split starts cuts off their depth); a
  // tangent's hold is the part of the old one before the signal, as split_guess set it.
  g.z.w(pos) = st.z.w(pos);
  if (st.shapes[pos] != BlockShape::kTangent) g.z.sigma(pos) = st.z.sigma(pos);
  g.z.w(pos + 1) = line / (ctx_.train.r0_mps2 * v_nat);
  g.z.sigma(pos + 1) = 0.0;
  if (!ctx_.newton(g) || !ctx_.valid(g)) return false;
  good = g;
  return true;
}

bool PinOperations::wait_late_at_end(PinnedChain& st) {
  PinnedChain trial = st;
  const int k = trial.n_blocks() - 1;
  trial.shapes[k] = BlockShape::kWaitEndLate;
  // Coast to where a full brake stops at x_n: a 1-D root in the brake speed.
  const BlockSpec spec = ctx_.specs_for(st.pins)[k];
  const double u_in = k == 0 ? 0.0 : ctx_.speed(st.z.u(k - 1));
  auto rest = [&](double u_b) {
    return ctx_.integrals.coast(u_in, u_b).distance_m + ctx_.integrals.brake(u_b, 0.0).distance_m -
           spec.length_m;
  };
  // Coasting further (a lower brake speed) covers more distance.
  const double u_lo = ctx_.tol.min_brake_speed_fraction * u_in;
  if (!(u_in > 0.0) || !(rest(u_lo) > 0.0) || !(rest(u_in) < 0.0)) return false;
  const double u_b = toms748(rest, u_lo, u_in);
  const double motion_s =
      ctx_.integrals.coast(u_in, u_b).time_s + ctx_.integrals.brake(u_b, 0.0).time_s;
  if (!(motion_s < spec.time_s)) return false;
  trial.z.w(k) = u_b / u_in;
  trial.z.sigma(k) = (spec.time_s - motion_s) / spec.time_s;
  // Not refused by the work budget: the loop tries this once, from a guess that is exact but
  // for the line of the block before, and it is often reached only by an exchange after the
  // failed adds of a window that this run meets (a leader's latest time after an earlier
  // latest pin, passed in time by the coast: seed 11, scenario 211 of
  // results/bench/random-windows.md), whose fallbacks spent the budget.
  // Only in the cold pass with brake exits, the solve's last: where an earlier pass spent its
  // budget the later ones answer as before, bit for bit.
  const bool budgeted = !ctx_.brake_exits || ctx_.quick_adds;
  if (!ctx_.newton(trial, 0, budgeted) || !ctx_.valid(trial)) return false;
  st = trial;
  return true;
}

bool PinOperations::add_pins_at_once(PinnedChain& st, const Evaluated& ev, std::vector<Pin> pins) {
  // Splitting from the last block back leaves each split's block as ev has it.
  std::sort(pins.begin(), pins.end(), [](const Pin& a, const Pin& b) { return a.signal > b.signal; });
  PinnedChain g = st;
  for (const Pin& p : pins) {
    const int pos = position_of(g.pins, p.signal);
    const double xi_nat = ctx_.integrals.log_top_speed() - ev.log_gap[p.signal];
    g = split_guess(g, pos, p, ev.t[p.signal], ev.v[p.signal], xi_nat, p.time_s);
  }
  // A batch that converges does so in about ten iterations (each split is exact at its
  // natural time); one that does not is cut short, the single add is the fallback.
  if (!ctx_.newton(g, ctx_.tol.batch_newton_iterations) || !ctx_.valid(g)) return false;
  st = g;
  return true;
}

bool PinOperations::switch_shape(PinnedChain& trial, const PinnedChain& good,
                                 std::initializer_list<int> blocks) {
  // One of the blocks usually has to change shape (a hold appearing or vanishing, a line
  // falling to zero): try each change, from `good`'s trajectory so the switch is continuous.
  // The switch-only shapes (another parametrisation of a shape) come after every other
  // change of every block.
  const Evaluated ev = ctx_.evaluate(good, false);
  for (const bool switch_only : {false, true}) {
    for (int k : blocks) {
      if (k >= good.n_blocks()) continue;
      const bool final_block = k + 1 == good.n_blocks();
      const GuessInput in = ctx_.guess_input(good, ev.blocks[k], k);
      for (const ShapeRow* row = shape_rows_begin(); row != shape_rows_end(); ++row) {
        if (row->shape == good.shapes[k] || row->switch_only != switch_only) continue;
        const BlockShape next = final_block ? BlockShape::kTangent : good.shapes[k + 1];
        if (!shape_fits(row->shape, k, good.n_blocks(), next)) continue;
        PinnedChain cand = trial;
        cand.z = good.z;
        ctx_.apply_guess(cand, k, row->shape, false, in);
        if (ctx_.newton(cand) && ctx_.valid(cand)) {
          trial = cand;
          return true;
        }
      }
    }
  }
  return false;
}

bool PinOperations::build(PinnedChain& st, const std::vector<Pin>& pins) {
  // Two orders: the largest move first (as the active-set loop adds them), then the
  // smallest first; they reach different shapes on the way.
  for (int order = 0; order < 2; ++order) {
    PinnedChain s;
    if (!solve_single_journey(ctx_, s)) return false;
    std::vector<Pin> left = pins;
    bool ok = true;
    while (ok && !left.empty()) {
      const Evaluated ev = ctx_.evaluate(s);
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

bool PinOperations::exchange_pin(PinnedChain& st, const Pin& pin) {
  std::vector<int> order(st.pins.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return std::abs(st.pins[a].signal - pin.signal) < std::abs(st.pins[b].signal - pin.signal);
  });
  // The last resort after the rebuilds, which have usually spent the work budget on the pin
  // set that cannot hold: the exchanges get a budget of their own (the count stays the total).
  const int spent = ctx_.newton_iterations;
  ctx_.newton_iterations = 0;
  bool done = false;
  for (size_t k = 0; k < order.size() && !done; ++k) {
    PinnedChain trial = st;
    if (remove_pin(trial, order[k]) && add_pin(trial, pin)) {
      st = trial;
      done = true;
    }
  }
  ctx_.newton_iterations += spent;
  return done;
}

bool PinOperations::remove_pin(PinnedChain& st, int i, bool allow_rebuild) {
  PinnedChain merged = st;
  merged.pins.erase(merged.pins.begin() + i);
  // The merged block keeps the line of the longer half.
  const auto specs = ctx_.specs_for(st.pins);
  const int keep = specs[i].length_m >= specs[i + 1].length_m ? i : i + 1;
  merged.z.merge_blocks(i, st.z.w(keep), st.z.sigma(keep));
  merged.shapes.erase(merged.shapes.begin() + i + 1);
  merged.shapes[i] = st.shapes[keep];
  ctx_.reset_holds(merged, {i});
  if (ctx_.newton(merged)) {
    st = merged;
    return true;
  }
  return allow_rebuild && build(st, merged.pins);
}

bool PinOperations::settle(PinnedChain& st, Evaluated& ev) {
  // A shape that solved the equations but broke a condition is swapped for another; each
  // (block, shape) pair is tried once, so this ends.
  std::vector<std::pair<int, BlockShape>> tried;
  for (int attempt = 0; attempt < ctx_.tol.max_settle_attempts; ++attempt) {
    ctx_.evaluate(st, true, ev);
    const Check c = ctx_.check(st, ev);
    if (c.kind == Check::kValid) return true;
    if (c.kind == Check::kBroken) return false;
    const int bad = c.block;
    tried.emplace_back(bad, st.shapes[bad]);
    bool moved = false;
    const bool final_block = bad + 1 == st.n_blocks();
    const GuessInput in = ctx_.guess_input(st, ev.blocks[bad], bad);
    for (const ShapeRow* row = shape_rows_begin(); row != shape_rows_end() && !moved; ++row) {
      const BlockShape shape = row->shape;
      const BlockShape next = final_block ? BlockShape::kTangent : st.shapes[bad + 1];
      if (row->switch_only || !shape_fits(shape, bad, st.n_blocks(), next)) continue;
      if (std::find(tried.begin(), tried.end(), std::make_pair(bad, shape)) != tried.end())
        continue;
      tried.emplace_back(bad, shape);
      PinnedChain trial = st;
      ctx_.apply_guess(trial, bad, shape, true, in);
      if (shape == BlockShape::kTangent) ctx_.reset_holds(trial, {bad});
      if (ctx_.newton(trial)) {
        st = trial;
        moved = true;
      }
    }
    if (!moved) return false;
  }
  return false;
}

}  // namespace ttsep::detail
