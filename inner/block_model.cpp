#include "inner/block_model.hpp"

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <algorithm>
#include <cmath>

namespace ttsep::detail {

namespace {

PhaseKind direction(double from_mps, double to_mps) {
  return to_mps >= from_mps ? PhaseKind::kPower : PhaseKind::kCoast;
}

double max_abs(const std::vector<double>& f) {
  double m = 0.0;
  for (double v : f) m = std::max(m, std::abs(v));
  return m;
}

}  // namespace

const char* to_string(SecantShape shape) {
  switch (shape) {
    case SecantShape::kNone: return "tangent";
    case SecantShape::kPeak: return "peak";
    case SecantShape::kValley: return "valley";
    case SecantShape::kPure: return "pure";
    case SecantShape::kIdle: return "zero_price";
    case SecantShape::kIdleLate: return "zero_price_late";
    case SecantShape::kWaitEndLate: return "wait_end_late";
    case SecantShape::kWaitStart: return "wait_start";
    case SecantShape::kWaitEnd: return "wait_end";
  }
  return "?";
}

BlockModel::BlockModel(const PhaseIntegrals& integrals, std::vector<BlockSpec> blocks,
                       bool brake_exits)
    : integrals_(integrals), specs_(std::move(blocks)), brake_exits_(brake_exits),
      v_top_(integrals.top_speed_mps()),
      scale_(integrals.train(), v_top_) {}

double BlockModel::alpha(PhaseKind arc, double lambda, double mu, double v,
                         double log_gap) const {
  const Train& tr = integrals_.train();
  const double line = lambda * v - mu;
  if (arc == PhaseKind::kPower) {
    const double p = tr.power_w_per_kg;
    const double margin =
        std::isfinite(log_gap) ? integrals_.power_margin_log_gap(v, log_gap) : p - tr.phi(v);
    return v * (p - line) / margin;
  }
  if (arc == PhaseKind::kBrake) return line / (tr.brake_mps2 + tr.resistance(v));
  return line / tr.resistance(v);
}

std::vector<SecantShape> BlockModel::update_shapes(std::vector<double>& z,
                                                   const std::vector<SecantShape>& previous) const {
  std::vector<SecantShape> shapes(previous);
  for (int b = 0; b < n_blocks(); ++b) {
    const double w = this->w(z, b);
    const double sigma = z[3 * b + 1];
    if (previous[b] == SecantShape::kPure || zero_price(previous[b]) ||
        previous[b] == SecantShape::kWaitEndLate ||
        previous[b] == SecantShape::kWaitStart || previous[b] == SecantShape::kWaitEnd)
      continue;
    if (sigma >= 0.0) {
      shapes[b] = SecantShape::kNone;
      continue;
    }
    if (previous[b] == SecantShape::kPeak || previous[b] == SecantShape::kValley) continue;
    const PhaseKind entry = direction(u_in(z, b), w);
    const PhaseKind exit = specs_[b].final ? PhaseKind::kCoast : direction(w, u_out(z, b));
    if (entry == exit) {
      shapes[b] = SecantShape::kPure;
      const Train& tr = integrals_.train();
      z[3 * b] = tr.phi_slope(w) / scale_.lambda_ref;
      z[3 * b + 1] = tr.psi(w) * (1.0 - sigma) / scale_.mu_ref;
    } else {
      shapes[b] = entry == PhaseKind::kPower ? SecantShape::kPeak : SecantShape::kValley;
    }
  }
  return shapes;
}

BlockTrajectory BlockModel::trajectory(int b, const std::vector<double>& z,
                                       SecantShape shape) const {
  const Train& tr = integrals_.train();
  const BlockSpec& spec = specs_[b];
  const double v_top = integrals_.top_speed_mps();
  const bool w_speed = w_is_speed(shape);
  const double w = w_speed ? this->w(z, b) : 0.5 * v_top;
  const double sigma = z[3 * b + 1];
  const double u_in = this->u_in(z, b);
  const double u_out = spec.final ? 0.0 : this->u_out(z, b);

  BlockTrajectory t;
  t.shape = shape;
  auto in_range = [&](double v) { return std::isfinite(v) && v > 0.0 && v < v_top; };
  // A speed that is an unknown is in (0, v_top) when its xi is positive, even where it rounds
  // to v_top (xi > 37): its arcs use the exact log of its gap, ln v_top - xi.
  auto xi_in_range = [&](int idx) { return std::isfinite(z[idx]) && z[idx] > 0.0; };
  if (!(w_speed ? xi_in_range(3 * b) : in_range(w)) || !std::isfinite(sigma) ||
      (b > 0 && !xi_in_range(3 * (b - 1) + 2)) || (!spec.final && !xi_in_range(3 * b + 2))) {
    t.finite = false;
    return t;
  }

  auto add = [&](PhaseKind kind, double v0, double v1, ArcIntegrals a) {
    t.pieces[t.n_pieces++] = Piece{kind, v0, v1, a};
    t.distance_m += a.distance_m;
    t.time_s += a.time_s;
    t.energy += a.energy;
  };
  // Exact gaps to the top speed of the speeds that are unknowns (the true gap is
  // v_top e^-xi), as logarithms, where they matter: in the upper range v_top - v computed
  // from v loses digits, and a long tight block powers to within e^-100 of the top speed.
  auto gap_of = [&](int idx, double v) { return log_gap_of(z[idx], v); };
  const double w_gap = w_speed ? gap_of(3 * b, w) : kUnknownGap;
  const double in_gap = b == 0 ? kUnknownGap : gap_of(3 * (b - 1) + 2, u_in);
  const double out_gap = spec.final ? kUnknownGap : gap_of(3 * b + 2, u_out);
  auto add_arc = [&](PhaseKind kind, double v0, double v1, double gap0 = kUnknownGap,
                     double gap1 = kUnknownGap) {
    if (kind != PhaseKind::kPower) {
      add(kind, v0, v1, integrals_.coast(v0, v1));
      return;
    }
    add(kind, v0, v1, integrals_.power_log_gap(v0, v1, gap0, gap1));
    t.pieces[t.n_pieces - 1].log_gap0 = gap0;
    t.pieces[t.n_pieces - 1].log_gap1 = gap1;
  };
  // The final block coasts to where the line crosses zero, then brakes to rest.
  auto add_coast_brake = [&](double from) {
    const double u_brake = t.lambda > 0.0 ? t.mu / t.lambda : -1.0;
    if (!(u_brake > 0.0) || !std::isfinite(u_brake) || u_brake >= v_top) {
      t.finite = false;
      return;
    }
    t.brake_speed_mps = u_brake;
    add_arc(PhaseKind::kCoast, from, u_brake);
    add(PhaseKind::kBrake, u_brake, 0.0, integrals_.brake(u_brake, 0.0));
  };

  // The exit arc of a block that is not final. A coast that would fall below the speed where
  // the line crosses zero (mu / lambda) brakes from there into the end signal instead: a
  // latest time so early that the train must brake before it.
  auto add_exit = [&](PhaseKind kind, double from, double gap_from) {
    t.exit = kind;
    // (Within the tolerance of the Pontryagin check a coast may end a hair below the zero:
    // a zero-price block after it needs the line to cross zero right at u_out.)
    const double u_zero = t.lambda > 0.0 ? t.mu / t.lambda : -1.0;
    const bool below = t.lambda * u_out - t.mu < -1e-9 * std::max(1.0, t.mu);
    if (brake_exits_ && kind == PhaseKind::kCoast && below && u_zero > u_out && u_zero < from) {
      add_arc(PhaseKind::kCoast, from, u_zero);
      add(PhaseKind::kBrake, u_zero, u_out, integrals_.brake(u_zero, u_out));
      t.exit = PhaseKind::kBrake;
      return;
    }
    add_arc(kind, from, u_out, gap_from, out_gap);
  };

  switch (shape) {
    case SecantShape::kNone: {
      t.lambda = tr.phi_slope(w);
      t.mu = tr.psi(w);
      t.entry = direction(u_in, w);
      add_arc(t.entry, u_in, w, in_gap, w_gap);
      t.hold_length_m = sigma * spec.length_m;
      add(PhaseKind::kHold, w, w, integrals_.hold(w, t.hold_length_m));
      t.pieces[t.n_pieces - 1].log_gap0 = t.pieces[t.n_pieces - 1].log_gap1 = w_gap;
      if (spec.final) {
        t.exit = PhaseKind::kCoast;
        add_coast_brake(w);
      } else {
        add_exit(direction(w, u_out), w, w_gap);
      }
      break;
    }
    case SecantShape::kPeak:
    case SecantShape::kValley: {
      const bool peak = shape == SecantShape::kPeak;
      const double kappa = -sigma * tr.phi_slope(w);
      t.lambda = tr.phi_slope(w) + (peak ? kappa : -kappa);
      t.mu = t.lambda * w - tr.phi(w);
      t.entry = peak ? PhaseKind::kPower : PhaseKind::kCoast;
      add_arc(t.entry, u_in, w, in_gap, w_gap);
      if (spec.final) {
        t.exit = PhaseKind::kCoast;
        add_coast_brake(w);
      } else {
        add_exit(peak ? PhaseKind::kCoast : PhaseKind::kPower, w, w_gap);
      }
      break;
    }
    case SecantShape::kPure: {
      t.lambda = z[3 * b] * scale_.lambda_ref;
      t.mu = sigma * scale_.mu_ref;
      if (spec.final) {
        t.entry = t.exit = PhaseKind::kCoast;
        add_coast_brake(u_in);
      } else {
        t.entry = direction(u_in, u_out);
        add_exit(t.entry, u_in, in_gap);
      }
      break;
    }
    case SecantShape::kIdle:
    case SecantShape::kIdleLate: {
      if (!spec.final) {
        // Inside a zero-price tail, with sigma unused (see residual()): kIdle brakes to
        // z_w u_in and coasts into the end signal (of the runs without traction that take
        // the block's time, the one leaving the most speed for the pins after it);
        // kIdleLate coasts to z_w u_in and brakes into it (the one arriving slowest).
        const double v1 = z[3 * b] * u_in;
        if (b == 0 || !(v1 > 0.0) || v1 >= v_top) {
          t.finite = false;
          return t;
        }
        const bool brake_first = shape == SecantShape::kIdle;
        t.lambda = t.mu = 0.0;
        t.entry = brake_first ? PhaseKind::kBrake : PhaseKind::kCoast;
        t.exit = brake_first ? PhaseKind::kCoast : PhaseKind::kBrake;
        if (brake_first) {
          add(PhaseKind::kBrake, u_in, v1, integrals_.brake(u_in, v1));
          add_arc(PhaseKind::kCoast, v1, u_out);
        } else {
          add_arc(PhaseKind::kCoast, u_in, v1);
          add(PhaseKind::kBrake, v1, u_out, integrals_.brake(v1, u_out));
        }
        break;
      }
      if (shape == SecantShape::kIdleLate) {  // never final
        t.finite = false;
        return t;
      }
      const double v1 = z[3 * b] * u_in, u_brake = z[3 * b + 1] * v1;
      if (!(v1 > 0.0) || !(u_brake > 0.0) || v1 >= v_top) {
        t.finite = false;
        return t;
      }
      t.lambda = t.mu = 0.0;
      t.entry = t.exit = PhaseKind::kBrake;
      t.brake_speed_mps = u_brake;
      add(PhaseKind::kBrake, u_in, v1, integrals_.brake(u_in, v1));
      add_arc(PhaseKind::kCoast, v1, u_brake);
      add(PhaseKind::kBrake, u_brake, 0.0, integrals_.brake(u_brake, 0.0));
      break;
    }
    case SecantShape::kWaitEndLate: {
      const double u_b = z[3 * b] * u_in;
      if (b == 0 || !spec.final || !(u_b > 0.0) || !(u_b <= u_in)) {
        t.finite = false;
        return t;
      }
      t.lambda = t.mu = 0.0;
      t.entry = PhaseKind::kCoast;
      t.exit = PhaseKind::kBrake;
      t.brake_speed_mps = u_b;
      add_arc(PhaseKind::kCoast, u_in, u_b);
      add(PhaseKind::kBrake, u_b, 0.0, integrals_.brake(u_b, 0.0));
      add(PhaseKind::kWait, 0.0, 0.0, ArcIntegrals{0.0, sigma * spec.time_s, 0.0});
      break;
    }
    case SecantShape::kWaitStart: {
      if (b != 0 || spec.final) {
        t.finite = false;
        return t;
      }
      t.lambda = z[3 * b] * scale_.lambda_ref;
      t.mu = 0.0;
      t.entry = t.exit = PhaseKind::kPower;
      add(PhaseKind::kWait, 0.0, 0.0, ArcIntegrals{0.0, sigma * spec.time_s, 0.0});
      add_arc(PhaseKind::kPower, 0.0, u_out, kUnknownGap, out_gap);
      break;
    }
    case SecantShape::kWaitEnd: {
      const double a = z[3 * b];
      if (b == 0 || !spec.final || !std::isfinite(a)) {
        t.finite = false;
        return t;
      }
      t.mu = 0.0;
      t.entry = t.exit = PhaseKind::kCoast;
      double v1 = u_in;
      if (a <= 0.0) {
        // Even braking all the way only just stops at x_n: the line is below zero, a r0 v.
        t.lambda = a * tr.r0_mps2;
        t.entry = t.exit = PhaseKind::kBrake;
        add(PhaseKind::kBrake, u_in, 0.0, integrals_.brake(u_in, 0.0));
        add(PhaseKind::kWait, 0.0, 0.0, ArcIntegrals{0.0, sigma * spec.time_s, 0.0});
        break;
      }
      if (a <= 1.0) {
        t.lambda = 0.0;
        t.entry = PhaseKind::kBrake;
        v1 = a * u_in;
        add(PhaseKind::kBrake, u_in, v1, integrals_.brake(u_in, v1));
      } else {
        t.lambda = (a - 1.0) * tr.r0_mps2;
      }
      add_arc(PhaseKind::kCoast, v1, 0.0);
      add(PhaseKind::kWait, 0.0, 0.0, ArcIntegrals{0.0, sigma * spec.time_s, 0.0});
      break;
    }
  }
  if (!std::isfinite(t.distance_m) || !std::isfinite(t.time_s) || !std::isfinite(t.energy)) {
    t.finite = false;
  }
  return t;
}

double BlockModel::continuity_row(int b, const BlockTrajectory& cur, const BlockTrajectory& next,
                                  const std::vector<double>& z, SecantShape shape) const {
  // After a zero-price block the line is zero on both sides (residual() rejects anything
  // else) and continuity holds whatever the speed: the row fixes the unused sigma instead
  // (the speed there follows from the block's distance and time).
  if (zero_price(shape)) return z[3 * b + 1] - 1.0;
  const double u = u_out(z, b);
  // Near the top speed P - phi(u) must come from the exact gap (as in trajectory()): from
  // the rounded u it loses digits as the gap shrinks (most of them at 1e-8 v_top), and a
  // power arc's costate ~ 1 / (P - phi) with it, so the continuity residual stalled
  // above the tolerance.
  const double gap = log_gap_of(z[3 * b + 2], u);
  const double a_minus = alpha(cur.exit, cur.lambda, cur.mu, u, gap);
  const double a_plus = alpha(next.entry, next.lambda, next.mu, u, gap);
  // A power arc's costate u (P - L) / (P - phi(u)) carries the rounding error of its line
  // L (eps P) amplified by P / (P - phi), up to 1e16 u at the top speed: where that
  // factor exceeds 500 the residual is measured against it, which still asks the lines
  // to agree to 2e-15 P (a tolerance of 1e-12 stays ~20 times above eps P's rounding).
  double scale = u;
  if (cur.exit == PhaseKind::kPower || next.entry == PhaseKind::kPower) {
    const Train& tr = integrals_.train();
    const double margin = std::isfinite(gap) ? integrals_.power_margin_log_gap(u, gap)
                                             : tr.power_w_per_kg - tr.phi(u);
    if (margin > 0.0) scale = u * std::max(1.0, 2e-3 * tr.power_w_per_kg / margin);
  }
  return (a_minus - a_plus) / scale;
}

bool BlockModel::residual(const std::vector<double>& z, const std::vector<SecantShape>& shapes,
                          std::vector<double>& f,
                          std::vector<BlockTrajectory>* trajectories) const {
  const int nb = n_blocks();
  f.assign(n_unknowns(), 0.0);
  if (trajectories) trajectories->resize(nb);
  BlockTrajectory next = trajectory(0, z, shapes[0]);
  for (int b = 0; b < nb; ++b) {
    const BlockTrajectory cur = next;
    if (!cur.finite) return false;
    if (trajectories) (*trajectories)[b] = cur;
    f[3 * b] = distance_row(b, cur);
    f[3 * b + 1] = time_row(b, cur);
    if (!specs_[b].final) {
      next = trajectory(b + 1, z, shapes[b + 1]);
      if (!next.finite) return false;
      f[3 * b + 2] = continuity_row(b, cur, next, z, shapes[b]);
      // A zero-price block is only followed by another, or by a wait at x_n on the zero line
      // (a priced block after it would need an earliest time's rise of the price, which the
      // tail's shape cannot meet); continuity_row() relies on that.
      if (zero_price(shapes[b]) && (next.lambda != 0.0 || next.mu != 0.0)) return false;
    }
  }
  return std::all_of(f.begin(), f.end(), [](double v) { return std::isfinite(v); });
}

NewtonResult solve_newton(const BlockModel& model, std::vector<double>& z,
                          std::vector<SecantShape>& shapes, double tolerance, int max_iterations) {
  NewtonResult result;
  const int n = model.n_unknowns();
  const int nb = model.n_blocks();
  std::vector<double> f, z_pert, z_try, f_try;
  shapes = model.update_shapes(z, shapes);
  // Every block's trajectory at z, kept with f for the Jacobian's unperturbed rows.
  std::vector<BlockTrajectory> base, base_try;
  if (!model.residual(z, shapes, f, &base)) return result;
  double norm = max_abs(f);

  const bool dense = n <= 48;
  Eigen::MatrixXd jd;
  Eigen::SparseMatrix<double> js;
  Eigen::FullPivLU<Eigen::MatrixXd> dense_lu;
  // The Jacobian is banded (a block's rows reach one unknown back and five ahead): in the
  // natural order LU with partial pivoting fills only the band, so no reordering is needed,
  // and the pattern, fixed for a given chain of blocks, is analysed once.
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::NaturalOrdering<int>> sparse_lu;
  bool pattern_analysed = false;
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::VectorXd rhs(n), dz(n);

  // Finite-difference Jacobian at z, factorised. Block b's unknowns w_b and sigma_b enter
  // only its own trajectory, u_b also the next one's; only those are recomputed, and only
  // the rows they enter (so a column costs one or two trajectories, whatever the length).
  std::vector<SecantShape> shapes_of_jacobian;
  BlockTrajectory pert[2];
  auto factorise = [&]() -> bool {
    if (dense) jd.setZero(n, n);
    triplets.clear();
    z_pert = z;
    for (int idx = 0; idx < n; ++idx) {
      const int b = idx / 3, k = idx % 3;
      const int b_hi = k == 2 ? b + 1 : b;
      // Speeds near zero (a crawl as its hold speed vanishes) have xi ~ v / v_top: the
      // step shrinks with them so that it stays a small fraction of the speed.
      const double scale = k == 1 ? 1e-3 : std::clamp(1e3 * std::abs(z[idx]), 1e-12, 1.0);
      const double h = 1e-7 * std::max(std::abs(z[idx]), scale);
      auto traj = [&](int c) -> const BlockTrajectory& {
        return c >= b && c <= b_hi ? pert[c - b] : base[c];
      };
      int rows[7], n_rows = 0;
      double values[7];
      double step = 0.0;
      for (double sign : {1.0, -1.0}) {
        step = sign * h;
        z_pert[idx] = z[idx] + step;
        bool ok = true;
        for (int c = b; c <= b_hi && ok; ++c) {
          pert[c - b] = model.trajectory(c, z_pert, shapes[c]);
          ok = pert[c - b].finite;
        }
        n_rows = 0;
        for (int c = b; c <= b_hi && ok; ++c) {
          rows[n_rows] = 3 * c;
          values[n_rows++] = model.distance_row(c, traj(c));
          rows[n_rows] = 3 * c + 1;
          values[n_rows++] = model.time_row(c, traj(c));
        }
        for (int c = std::max(0, b - 1); c <= b_hi && ok; ++c) {
          if (c + 1 >= nb) continue;
          rows[n_rows] = 3 * c + 2;
          values[n_rows++] =
              model.continuity_row(c, traj(c), traj(c + 1), z_pert, shapes[c]);
        }
        for (int r = 0; r < n_rows && ok; ++r) ok = std::isfinite(values[r]);
        if (ok) break;
        n_rows = -1;
      }
      z_pert[idx] = z[idx];
      if (n_rows < 0) return false;
      for (int r = 0; r < n_rows; ++r) {
        const double d = (values[r] - f[rows[r]]) / step;
        if (dense) {
          jd(rows[r], idx) = d;
        } else {
          triplets.emplace_back(rows[r], idx, d);  // zeros too: the pattern stays fixed
        }
      }
    }
    shapes_of_jacobian = shapes;
    if (dense) {
      dense_lu.compute(jd);
      return dense_lu.isInvertible();
    }
    js.resize(n, n);
    js.setFromTriplets(triplets.begin(), triplets.end());
    if (!pattern_analysed) {
      sparse_lu.analyzePattern(js);
      pattern_analysed = true;
    }
    sparse_lu.factorize(js);
    return sparse_lu.info() == Eigen::Success;
  };

  // The Jacobian is kept while its steps contract the residual fast (chord steps); a slow
  // or failed step, or a change of block shape, refreshes it.
  bool have_jacobian = false;
  double last_ratio = 1.0;
  for (int it = 0; it < max_iterations; ++it) {
    result.iterations = it;
    result.residual_norm = norm;
    if (norm <= tolerance) {
      result.converged = true;
      return result;
    }
    bool fresh = false;
    if (!have_jacobian || last_ratio > 0.1 || shapes != shapes_of_jacobian) {
      if (!factorise()) return result;
      have_jacobian = fresh = true;
    }
    bool accepted = false;
    while (!accepted) {
      for (int i = 0; i < n; ++i) rhs[i] = -f[i];
      if (dense) {
        dz = dense_lu.solve(rhs);
      } else {
        dz = sparse_lu.solve(rhs);
        if (sparse_lu.info() != Eigen::Success) return result;
      }
      if (!dz.allFinite()) return result;
      // Backtracking on the max-norm of the scaled residual.
      double step = 1.0;
      for (int ls = 0; ls < 40 && !accepted; ++ls) {
        z_try = z;
        for (int i = 0; i < n; ++i) z_try[i] += step * dz[i];
        auto shapes_try = model.update_shapes(z_try, shapes);
        if (model.residual(z_try, shapes_try, f_try, &base_try)) {
          const double norm_try = max_abs(f_try);
          if (norm_try < (1.0 - 1e-4 * step) * norm || norm_try <= tolerance) {
            last_ratio = norm_try / norm;
            z = z_try;
            shapes = shapes_try;
            f.swap(f_try);
            base.swap(base_try);
            norm = norm_try;
            accepted = true;
          }
        }
        step *= 0.5;
      }
      if (accepted) break;
      if (fresh) {
        result.residual_norm = norm;
        return result;
      }
      // A stale Jacobian gave no descent: refresh it and try this iteration again.
      if (!factorise()) return result;
      fresh = true;
    }
  }
  result.iterations = max_iterations;
  result.residual_norm = norm;
  result.converged = norm <= tolerance;
  return result;
}

}  // namespace ttsep::detail
