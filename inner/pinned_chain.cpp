#include "inner/pinned_chain.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>

namespace ttsep::detail {


std::vector<BlockSpec> ChainContext::specs_for(const std::vector<Pin>& pins) const {
  std::vector<BlockSpec> specs;
  specs_for(pins, specs);
  return specs;
}

void ChainContext::specs_for(const std::vector<Pin>& pins, std::vector<BlockSpec>& specs) const {
    specs.clear();
    specs.reserve(pins.size() + 1);
    int k_prev = 0;
    double t_prev = windows.depart_s;
    const int n = track.n_sections();
    for (size_t i = 0; i <= pins.size(); ++i) {
      const int k = i < pins.size() ? pins[i].signal : n;
      const double t = i < pins.size() ? pins[i].time_s : windows.arrive_s;
      BlockSpec s;
      s.length_m = track.signals_m[k] - track.signals_m[k_prev];
      s.time_s = t - t_prev;
      s.first = i == 0;
      s.final = i == pins.size();
      specs.push_back(s);
      k_prev = k;
      t_prev = t;
    }
  }

namespace {

// Bitwise: a run is a function of the bits of its start.
std::uint64_t fnv(std::uint64_t h, const void* data, size_t bytes) {
  const unsigned char* c = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < bytes; ++i) h = (h ^ c[i]) * 1099511628211ULL;
  return h;
}

std::uint64_t start_hash(const Unknowns& z_start, const std::vector<BlockShape>& shapes,
                         const std::vector<Pin>& pins, int max_iterations) {
  std::uint64_t h = 1469598103934665603ULL;
  const std::vector<double>& z = z_start.values();
  h = fnv(h, z.data(), z.size() * sizeof(double));
  for (const BlockShape s : shapes) h = fnv(h, &s, sizeof s);
  for (const Pin& p : pins) {
    h = fnv(h, &p.signal, sizeof p.signal);
    h = fnv(h, &p.bound, sizeof p.bound);
    h = fnv(h, &p.time_s, sizeof p.time_s);
  }
  return fnv(h, &max_iterations, sizeof max_iterations);
}

bool same_start(const ChainContext::FailedRun& f, const PinnedChain& st) {
  const std::vector<double>& z = st.z.values();
  if (f.z_in.size() != z.size() || f.shapes_in != st.shapes || f.pins.size() != st.pins.size())
    return false;
  if (std::memcmp(f.z_in.data(), z.data(), z.size() * sizeof(double)) != 0) return false;
  for (size_t i = 0; i < st.pins.size(); ++i) {
    const Pin& a = f.pins[i];
    const Pin& b = st.pins[i];
    if (a.signal != b.signal || a.bound != b.bound ||
        std::memcmp(&a.time_s, &b.time_s, sizeof a.time_s) != 0)
      return false;
  }
  return true;
}

}  // namespace

bool ChainContext::newton(PinnedChain& st, int max_iterations, bool budgeted) {
  // A work budget: a failing solve must not cost a search seconds (a failure is reported as
  // not converged).
  if (budgeted && newton_iterations >
      budget_per_section * (track.n_sections() + tol.newton_budget_extra_sections))
    return false;
  auto specs = specs_for(st.pins);
  for (const auto& s : specs) {
    if (!(s.time_s > 0.0)) return false;
  }
  if (!st.z.fits(static_cast<int>(specs.size())) || st.shapes.size() != specs.size()) return false;
  // A repeat of a failed run (never the first run of a warm start, whose workspace carries
  // trajectories and a Jacobian into it): the same end, the same count, the workspace as a
  // failed run leaves it.
  // (The start is hashed only where a failed run is on record: a solve that converges at
  // once, the common case, never pays for it.)
  const bool memo = !newton_workspace.trajectories_at_start && !newton_workspace.carried_in;
  if (memo && !failed_runs.empty()) {
    const std::uint64_t key = start_hash(st.z, st.shapes, st.pins, max_iterations);
    for (const FailedRun& f : failed_runs) {
      if (f.hash == key && f.max_iterations == max_iterations && same_start(f, st)) {
        st.z = Unknowns(f.z_out);
        st.shapes = f.shapes_out;
        newton_iterations += f.iterations;
        newton_workspace.converged_with_dense = false;
        newton_workspace.carried_out.reset();
        return false;
      }
    }
  }
  const int iterations_before = newton_iterations;
  const BlockModel model(integrals, tol, std::move(specs), brake_exits);
  NewtonOptions o;
  o.tolerance = options.residual_tolerance;
  o.max_iterations = max_iterations > 0 ? std::min(max_iterations, options.max_newton_iterations)
                                        : options.max_newton_iterations;
  // The exact Jacobian first; where Newton with it does not converge the system sits at a
  // kink of its trajectories (a brake into a signal appearing, a line only one row sees), and
  // the difference quotient, whose step bridges the branches, gets the same start.
  o.jacobian = NewtonOptions::Jacobian::kExact;
  // The start, for the second run (in the workspace: no allocation per solve).
  newton_workspace.z_start = st.z;
  newton_workspace.shapes_start = st.shapes;
  NewtonSummary res = solve_newton(model, o, st.z, st.shapes, newton_workspace);
  newton_iterations += res.iterations;
  // (One that ran out of iterations was making progress, only slowly: no kink stopped it.)
  if (!(res.converged || res.iterations >= o.max_iterations || res.same_with_differences ||
        res.stalled)) {
    st.z = newton_workspace.z_start;
    st.shapes = newton_workspace.shapes_start;
    o.jacobian = NewtonOptions::Jacobian::kDifferences;
    res = solve_newton(model, o, st.z, st.shapes, newton_workspace);
    newton_iterations += res.iterations;
  }
  if (!res.converged && memo) {
    const size_t doubles = newton_workspace.z_start.values().size() + st.z.values().size();
    if (failed_runs_doubles + doubles <= static_cast<size_t>(tol.failed_runs_max_doubles)) {
      failed_runs_doubles += doubles;
      const std::uint64_t key = start_hash(newton_workspace.z_start, newton_workspace.shapes_start,
                                           st.pins, max_iterations);
      failed_runs.push_back(FailedRun{key, st.pins, newton_workspace.z_start.values(),
                                      st.z.values(), newton_workspace.shapes_start, st.shapes,
                                      max_iterations, newton_iterations - iterations_before});
    }
  }
  if (res.converged) {
    converged.pins = st.pins;
    converged.z = st.z;
    converged.shapes = st.shapes;
    converged.trajectories.swap(newton_workspace.traj);
    converged.set = true;
  }
  return res.converged;
}

namespace {

bool same_pins(const std::vector<Pin>& a, const std::vector<Pin>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (a[i].signal != b[i].signal || a[i].bound != b[i].bound || a[i].time_s != b[i].time_s)
      return false;
  }
  return true;
}

}  // namespace

Evaluated ChainContext::evaluate(const PinnedChain& st, bool locate_signals) const {
  Evaluated ev;
  evaluate(st, locate_signals, ev);
  return ev;
}

void ChainContext::evaluate(const PinnedChain& st, bool locate_signals, Evaluated& ev) const {
    // The model only where a block is drawn: right after the Newton solve of this chain (the
    // common case) its trajectories are known, and the model's specs would be built for nothing.
    const int n_blocks = static_cast<int>(st.pins.size()) + 1;
    std::optional<BlockModel> model;
    const int n = track.n_sections();
    ev.t.assign(n + 1, kNaN);
    ev.log_gap.assign(n + 1, kUnknownGap);
    ev.v.assign(n + 1, kNaN);
    ev.blocks.clear();
    ev.phases.clear();
    ev.log_gaps.clear();
    ev.energy = 0.0;
    double x = track.signals_m[0], t = windows.depart_s;
    const bool solved = converged.set && converged.z == st.z && converged.shapes == st.shapes &&
                        same_pins(converged.pins, st.pins) &&
                        converged.trajectories.size() == static_cast<size_t>(n_blocks);
    if (!solved) model.emplace(model_for(st.pins));
    ev.blocks.reserve(n_blocks);
    // A block has at most four pieces.
    ev.phases.reserve(4 * static_cast<size_t>(n_blocks));
    ev.log_gaps.reserve(4 * static_cast<size_t>(n_blocks));
    for (int b = 0; b < n_blocks; ++b) {
      ev.blocks.push_back(solved ? converged.trajectories[b] : model->trajectory(b, st.z, st.shapes[b]));
      const auto& bt = ev.blocks.back();
      ev.energy += bt.energy;
      for (int p = 0; p < bt.n_pieces; ++p) {
        const auto& pc = bt.pieces[p];
        // A wait of no length (at the switch from a crawl or a coast to rest) is no phase.
        if (pc.kind == PhaseKind::kWait &&
            pc.integrals.time_s <= tol.wait_time_rel * std::max(1.0, journey_time_s()))
          continue;
        // Built in place: a copy of a phase put together on the stack stalls on its
        // store-to-load forwarding (its scalar stores read back as vectors).
        Phase& ph = ev.phases.emplace_back();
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
        ev.log_gaps.emplace_back(pc.log_gap0, pc.log_gap1);
      }
      // Each block ends exactly at its signal and pinned time: Newton leaves a residual
      // below its tolerance there, which must not show as 143999.99999997 m in the output.
      const bool last_block = b + 1 == n_blocks;
      x = track.signals_m[last_block ? n : st.pins[b].signal];
      t = last_block ? windows.arrive_s : st.pins[b].time_s;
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
    ev.t[0] = windows.depart_s;
    ev.v[0] = 0.0;
    ev.t[n] = windows.arrive_s;
    ev.v[n] = 0.0;
    if (locate_signals) {
      for (int j = 1; j < n; ++j) locate(ev, j);
    }
    for (size_t i = 0; i < st.pins.size(); ++i) {
      ev.v[st.pins[i].signal] = speed(st.z.u(static_cast<int>(i)));
    }
  }

void ChainContext::locate(Evaluated& ev, int j) const {
    const double xj = track.signals_m[j];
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
          case PhaseKind::kPower: return integrals.power(ph.v_start_mps, v);
          case PhaseKind::kCoast: return integrals.coast(ph.v_start_mps, v);
          default: return integrals.brake(ph.v_start_mps, v);
        }
      };
      const double full = ph.x_end_m - ph.x_start_m;
      const double v_top = integrals.top_speed_mps();
      const auto [lg0, lg1] = ev.log_gaps[k];
      if (ph.kind == PhaseKind::kPower && dx > 0.0 && dx < full && std::isfinite(lg1)) {
        // The arc's end is known by the log of its gap: search in that, as the block did.
        const double lg_start =
            std::isfinite(lg0) ? lg0
                               : std::log((v_top - ph.v_start_mps) + integrals.top_speed_low_mps());
        auto at = [&](double lg) {
          return integrals.power_log_gap(ph.v_start_mps, v_top - std::exp(lg), lg0, lg);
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
          return integrals.power(ph.v_start_mps, v_top - g, -1.0, g);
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
      // At a phase's end its time is known (a pin's, or the sum of the arcs'): from the end
      // speed it is not where that speed rounds to the top speed (a power arc's time diverges).
      if (dx <= 0.0 || dx >= full) {
        const bool at_end = dx >= full;
        ev.v[j] = at_end ? ph.v_end_mps : ph.v_start_mps;
        ev.t[j] = at_end ? ph.t_end_s : ph.t_start_s;
        ev.log_gap[j] = at_end ? lg1 : lg0;
        return;
      }
      double v;
      {
        const double lo = std::min(ph.v_start_mps, ph.v_end_mps);
        const double hi = std::max(ph.v_start_mps, ph.v_end_mps);
        v = toms748([&](double v_) { return arc(v_).distance_m - dx; }, lo, hi);
      }
      ev.v[j] = v;
      ev.t[j] = ph.t_start_s + arc(v).time_s;
      return;
    }
  }

bool ChainContext::on_fastest_bound(const Pin& pin) const {
  return pin.bound == BoundKind::kLatest &&
         static_cast<size_t>(pin.signal) < fastest_times_s.size() &&
         pin.time_s - (windows.depart_s + fastest_times_s[pin.signal]) <= options.window_tolerance_s;
}

bool ChainContext::on_latest_run_bound(const Pin& pin) const {
  const int n = track.n_sections();
  return pin.bound == BoundKind::kEarliest && fastest_times_s.size() == static_cast<size_t>(n + 1) &&
         pin.signal < n &&
         (windows.arrive_s - (fastest_times_s[n] - fastest_times_s[pin.signal])) - pin.time_s <=
             options.window_tolerance_s;
}

Check ChainContext::check(const PinnedChain& st, const Evaluated& ev) const {
    for (int b = 0; b < static_cast<int>(ev.blocks.size()); ++b) {
      const auto& bt = ev.blocks[b];
      // The fastest arcs end at a latest time that only they meet: the time they leave
      // (their wait) is within the window tolerance of zero.
      if (unbounded_price(st.shapes[b])) {
        const bool first = st.shapes[b] == BlockShape::kFastest;
        const int pin = first ? 0 : b - 1;
        const BoundKind bound = first ? BoundKind::kLatest : BoundKind::kEarliest;
        if (st.pins.empty() || b != (first ? 0 : st.n_blocks() - 1) || st.pins[pin].bound != bound ||
            bt.n_pieces < 2 ||
            std::abs(bt.pieces[first ? 0 : bt.n_pieces - 1].integrals.time_s) > options.window_tolerance_s)
          return {Check::kWrongShape, b};
        continue;
      }
      for (int p = 0; p < bt.n_pieces; ++p) {
        if (bt.pieces[p].integrals.distance_m < -tol.negative_piece_m) return {Check::kWrongShape, b};
      }
      // Where the line lies above phi a power or coast arc would have the wrong sign of the
      // switching function; only a tangent or a cut may touch phi.
      if (st.shapes[b] == BlockShape::kPure && bt.n_pieces > 0) {
        const double v0 = bt.pieces[0].v0_mps;
        const double v1 = bt.pieces[0].v1_mps;
        const double w = tangent_point(bt.lambda.value());
        const double lo = std::min(v0, v1), hi = std::max(v0, v1);
        const double v_min = std::clamp(w, lo, hi);
        const double g = train.phi(v_min) - (bt.lambda.value() * v_min - bt.mu.value());
        if (g < -tol.line_above_phi_rel * std::max(1.0, train.phi(v_min))) return {Check::kWrongShape, b};
      }
      // A wait lasts a non-negative time, and its block's line stays below phi (lambda <= r0:
      // phi(v) - lambda v = v (r(v) - lambda)); past these limits the crawl of the tangent
      // family is the optimum again. Where the two families meet the crawl's hold speed falls
      // below what Newton resolves (1e-7 m/s and less), so a line up to 1e-9 r0 above r0 is
      // taken as the wait's: it lies above phi only below r(v) = lambda, a few mm/s at most,
      // and the energy is continuous across the switch (checked in the tests).
      const ShapeRow::Wait wait_kind = shape_row(st.shapes[b]).wait;
      if (wait_kind != ShapeRow::Wait::kNone && bt.n_pieces > 0) {
        const auto& wait =
            bt.pieces[wait_kind == ShapeRow::Wait::kFirstPiece ? 0 : bt.n_pieces - 1];
        if (wait.integrals.time_s < -tol.wait_time_rel * std::max(1.0, journey_time_s()))
          return {Check::kWrongShape, b};
        if (bt.lambda.value() > train.r0_mps2 * (1.0 + tol.wait_line_above_r0_rel))
          return {Check::kWrongShape, b};
      }
      // The peak parametrised by its exit line is a peak while its line is steeper than phi
      // at w (the cut depth below zero); otherwise a hold belongs there.
      if (st.shapes[b] == BlockShape::kPeakExitLine &&
          !(bt.lambda.value() > train.phi_slope(speed(st.z.w(b)))))
        return {Check::kWrongShape, b};
      // Coasting below the line's zero would call for braking mid-journey.
      for (int p = 0; p < bt.n_pieces; ++p) {
        const auto& pc = bt.pieces[p];
        if (pc.kind != PhaseKind::kCoast) continue;
        const double v_low = std::min(pc.v0_mps, pc.v1_mps);
        const double lambda = bt.lambda.value(), mu = bt.mu.value();
        if (lambda * v_low - mu < -tol.line_below_zero_rel * std::max(1.0, mu))
          return {Check::kBroken, b};
      }
    }
    return {Check::kValid, -1};
}

double ChainContext::tangent_point(double lambda) const {
  const Train& t = train;
  if (t.r2_per_m > 0.0) {
    const double disc = 4.0 * t.r1_per_s * t.r1_per_s - 12.0 * t.r2_per_m * (t.r0_mps2 - lambda);
    return (-2.0 * t.r1_per_s + std::sqrt(std::max(0.0, disc))) / (6.0 * t.r2_per_m);
  }
  return (lambda - t.r0_mps2) / (2.0 * t.r1_per_s);
}

double ChainContext::clamped_tangent_point(double lambda) const {
  return std::clamp(tangent_point(lambda), tol.min_guess_top_fraction * v_top,
                    tol.max_guess_top_fraction * v_top);
}

void ChainContext::reset_holds(PinnedChain& st, std::initializer_list<int> blocks) const {
  const BlockModel model = model_for(st.pins);
  for (int b : blocks) {
    if (b >= model.n_blocks() || st.shapes[b] != BlockShape::kTangent) continue;
    Unknowns z = st.z;
    z.sigma(b) = 0.0;
    const auto bt = model.trajectory(b, z, BlockShape::kTangent);
    if (!bt.finite) continue;
    const double h = model.spec(b).length_m - bt.distance_m.value();
    st.z.sigma(b) = h < 0.0 ? 0.0 : h / model.spec(b).length_m;
  }
  model.update_shapes(st.z, st.shapes);
}

GuessInput ChainContext::guess_input(const PinnedChain& st, const BlockTrajectory& bt, int k) const {
  const bool final_block = k + 1 == st.n_blocks();
  const double w_mps = w_is_speed(st.shapes[k]) ? speed(st.z.w(k))
                                                : clamped_tangent_point(bt.lambda.value());
  return GuessInput{st.shapes[k],
                    bt,
                    st.z.w(k),
                    st.z.sigma(k),
                    k == 0 ? 0.0 : speed(st.z.u(k - 1)),
                    final_block ? 0.0 : speed(st.z.u(k)),
                    w_mps,
                    specs_for(st.pins)[k].time_s,
                    final_block,
                    train,
                    v_top,
                    scale,
                    tol};
}

void ChainContext::apply_guess(PinnedChain& st, int k, BlockShape shape, bool restart,
                               const GuessInput& in) const {
  const ShapeRow& row = shape_row(shape);
  const Guess g = restart ? row.restart_guess(in) : row.switch_guess(in);
  st.shapes[k] = shape;
  st.z.w(k) = g.first;
  st.z.sigma(k) = g.second;
}

void sort_by_signal(std::vector<Pin>& pins) {
  std::sort(pins.begin(), pins.end(), [](const Pin& a, const Pin& b) { return a.signal < b.signal; });
}

ChainContext::ChainContext(const SingleTrainSolver::Options& options, const SolverTolerances& tol,
                           const Train& train, const Track& track, const TimeWindows& windows,
                           bool brake_exits, std::shared_ptr<const PhaseIntegrals> integrals,
                           std::shared_ptr<SolveWorkspace> workspace)
    : options(options), tol(tol), train(train), track(track), windows(windows),
      integrals_ptr(std::move(integrals)), integrals(*integrals_ptr), brake_exits(brake_exits),
      v_top(this->integrals.top_speed_mps()), scale(train, v_top),
      budget_per_section(tol.newton_budget_per_section_cold), lease(std::move(workspace)),
      newton_workspace(lease.get().newton), converged(lease.get().converged) {
  newton_workspace.reserve(track.n_sections());
}

SolveLease::SolveLease(std::shared_ptr<SolveWorkspace> shared) {
  if (shared && !shared->in_use.exchange(true, std::memory_order_acquire)) {
    ws_ = std::move(shared);
  } else {
    ws_ = std::make_shared<SolveWorkspace>();
    ws_->in_use.store(true, std::memory_order_relaxed);
  }
  // What an earlier solve left that this one could read before writing it: the chain it
  // converged last (for other windows) and trajectories handed to a first Newton residual.
  ws_->converged.set = false;
  ws_->newton.trajectories_at_start = false;
  ws_->newton.carried_in.reset();
}

}  // namespace ttsep::detail
