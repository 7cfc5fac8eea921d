#include "inner/block_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ttsep::detail {

BlockModel::BlockModel(const PhaseIntegrals& integrals, const SolverTolerances& tol,
                       std::vector<BlockSpec> blocks, bool brake_exits)
    : integrals_(integrals), tol_(tol), specs_(std::move(blocks)), brake_exits_(brake_exits),
      v_top_(integrals.top_speed_mps()), scale_(integrals.train(), v_top_) {}

Jet BlockModel::alpha(PhaseKind arc, const Jet& lambda, const Jet& mu, const Jet& v,
                      double log_gap) const {
  const Train& tr = integrals_.train();
  const Jet line = lambda * v - mu;
  const double vv = v.value();
  if (arc == PhaseKind::kPower) {
    const double p = tr.power_w_per_kg;
    const double margin =
        std::isfinite(log_gap) ? integrals_.power_margin_log_gap(vv, log_gap) : p - tr.phi(vv);
    return Jet(v * (p - line)) / Jet(margin, -tr.phi_slope(vv) * v.derivatives());
  }
  const double r_slope = tr.resistance_slope(vv);
  if (arc == PhaseKind::kBrake)
    return line / Jet(tr.brake_mps2 + tr.resistance(vv), r_slope * v.derivatives());
  return line / Jet(tr.resistance(vv), r_slope * v.derivatives());
}

void BlockModel::update_shapes(Unknowns& z, std::vector<BlockShape>& shapes) const {
  // Each block's new shape depends on its own previous one only: updated in place.
  for (int b = 0; b < n_blocks(); ++b) {
    if (!shape_row(shapes[b]).evolves) continue;
    const double sigma = z.sigma(b);
    if (sigma >= 0.0) {
      shapes[b] = BlockShape::kTangent;
      continue;
    }
    if (shapes[b] != BlockShape::kTangent) continue;
    const double w = this->w(z, b);  // (an expm1: only where the shape may change)
    const PhaseKind entry = direction(u_in(z, b), w);
    const PhaseKind exit = specs_[b].final ? PhaseKind::kCoast : direction(w, u_out(z, b));
    if (entry == exit) {
      shapes[b] = BlockShape::kPure;
      const Train& tr = integrals_.train();
      z.w(b) = tr.phi_slope(w) / scale_.lambda_ref;
      z.sigma(b) = tr.psi(w) * (1.0 - sigma) / scale_.mu_ref;
    } else {
      shapes[b] = entry == PhaseKind::kPower ? BlockShape::kPeak : BlockShape::kValley;
    }
  }
}

void BlockModel::draw(int b, const Unknowns& z, BlockShape shape, const SpeedOfUnknown* u_in,
                      const SpeedOfUnknown* u_out, BlockTrajectory& out) const {
  const BlockSpec& spec = specs_[b];
  TrajectoryBuilder tb(integrals_, spec, scale_, tol_, brake_exits_, out);
  // A speed that is an unknown is in (0, v_top) when its xi is positive, even where it rounds
  // to v_top (xi > 37): its arcs use the exact log of its gap, ln v_top - xi.
  auto xi_in_range = [](double xi) { return std::isfinite(xi) && xi > 0.0; };
  const bool w_speed = w_is_speed(shape);
  tb.z_w = z.w(b);
  tb.z_sigma = z.sigma(b);
  if ((w_speed && !xi_in_range(tb.z_w)) || !std::isfinite(tb.z_sigma) ||
      (b > 0 && !xi_in_range(z.u(b - 1))) || (!spec.final && !xi_in_range(z.u(b)))) {
    tb.fail();
    return;
  }
  // A speed from its coordinate, with dv/dxi = v_top e^-xi; and the exact gap to the top
  // speed (v_top e^-xi) as a logarithm where it matters: in the upper range v_top - v
  // computed from v loses digits, and a long tight block powers to within e^-100 of it.
  auto speed = [&](const SpeedOfUnknown& s, JetSlot slot, double& gap) {
    gap = s.log_gap;
    return variable(s.v_mps, slot, s.dv_dxi);
  };
  if (w_speed) {
    tb.w = speed(speed_of_unknown(tb.z_w), kJetW, tb.w_gap);
  } else {
    tb.w = variable(tb.z_w, kJetW, 1.0);
  }
  tb.sigma = variable(tb.z_sigma, kJetSigma, 1.0);
  tb.has_prev = b > 0;
  if (b > 0) tb.u_in = speed(u_in ? *u_in : speed_of_unknown(z.u(b - 1)), kJetUIn, tb.in_gap);
  if (!spec.final) tb.u_out = speed(u_out ? *u_out : speed_of_unknown(z.u(b)), kJetUOut, tb.out_gap);
  shape_row(shape).trajectory(tb);
  const BlockTrajectory& t = out;
  if (!std::isfinite(t.distance_m.value()) || !std::isfinite(t.time_s.value()) ||
      !std::isfinite(t.energy)) {
    out.finite = false;
  }
}

double BlockModel::continuity_row(int b, const BlockTrajectory& cur, const BlockTrajectory& next,
                                  const Unknowns& z, BlockShape shape, Jet::DerType* d_cur,
                                  Jet::DerType* d_next, const SpeedOfUnknown* u_b) const {
  // After a zero-price block the line is zero on both sides (residual() rejects anything
  // else) and continuity holds whatever the speed: the row fixes the unused sigma instead
  // (the speed there follows from the block's distance and time).
  if (zero_price(shape)) {
    if (d_cur) {
      d_cur->setZero();
      (*d_cur)[kJetSigma] = 1.0;
      d_next->setZero();
    }
    return z.sigma(b) - 1.0;
  }
  // Next to the fastest arcs (an unbounded price of time) no continuity holds: the row fixes
  // their unused w.
  if (unbounded_price(shape)) {
    if (d_cur) {
      d_cur->setZero();
      (*d_cur)[kJetW] = 1.0;
      d_next->setZero();
    }
    return z.w(b);
  }
  if (next.mu.value() == std::numeric_limits<double>::infinity()) {
    if (d_cur) {
      d_cur->setZero();
      d_next->setZero();
      (*d_next)[kJetW] = 1.0;
    }
    return z.w(b + 1);
  }
  // Near the top speed P - phi(u) must come from the exact gap (as in trajectory()): from
  // the rounded u it loses digits as the gap shrinks (most of them at 1e-8 v_top), and a
  // power arc's costate ~ 1 / (P - phi) with it, so the continuity residual stalled
  // above the tolerance.
  const SpeedOfUnknown s = u_b ? *u_b : speed_of_unknown(z.u(b));
  const double u = s.v_mps, du = s.dv_dxi, gap = s.log_gap;
  const Jet a_minus = alpha(cur.exit, cur.lambda, cur.mu, variable(u, kJetUOut, du), gap);
  const Jet a_plus = alpha(next.entry, next.lambda, next.mu, variable(u, kJetUIn, du), gap);
  // A power arc's costate u (P - L) / (P - phi(u)) carries the rounding error of its line
  // L (eps P) amplified by P / (P - phi), up to 1e16 u at the top speed: where that
  // factor exceeds 500 the residual is measured against it, which still asks the lines
  // to agree to 2e-15 P (a tolerance of 1e-12 stays ~20 times above eps P's rounding).
  double scale = u, d_scale = 1.0;  // d_scale: d(scale)/du
  if (cur.exit == PhaseKind::kPower || next.entry == PhaseKind::kPower) {
    const Train& tr = integrals_.train();
    const double margin = std::isfinite(gap) ? integrals_.power_margin_log_gap(u, gap)
                                             : tr.power_w_per_kg - tr.phi(u);
    if (margin > 0.0) {
      const double amplification = tol_.continuity_amplification_cap * tr.power_w_per_kg / margin;
      scale = u * std::max(1.0, amplification);
      if (amplification > 1.0) d_scale = amplification * (1.0 + u * tr.phi_slope(u) / margin);
    }
  }
  const double r = (a_minus.value() - a_plus.value()) / scale;
  if (d_cur) {
    *d_cur = a_minus.derivatives() / scale;
    (*d_cur)[kJetUOut] -= r / scale * d_scale * du;
    *d_next = -a_plus.derivatives() / scale;
  }
  return r;
}

namespace {

// Columns of block b's local unknowns (-1 where the slot is not an unknown).
void local_columns(int b, bool final, int cols[kJetSlots]) {
  cols[kJetW] = Unknowns::index(b, Unknowns::kW);
  cols[kJetSigma] = Unknowns::index(b, Unknowns::kSigma);
  cols[kJetUIn] = b > 0 ? Unknowns::index(b - 1, Unknowns::kU) : -1;
  cols[kJetUOut] = final ? -1 : Unknowns::index(b, Unknowns::kU);
}

void scatter(BandMatrix& jac, int row, const int cols[kJetSlots], const Jet::DerType& d) {
  for (int s = 0; s < kJetSlots; ++s) {
    if (cols[s] >= 0) jac.add(row, cols[s], d[s]);
  }
}

}  // namespace

bool BlockModel::residual(const Unknowns& z, const std::vector<BlockShape>& shapes,
                          std::vector<double>& f, std::vector<BlockTrajectory>& tr,
                          BandMatrix* jacobian, bool known) const {
  const int nb = n_blocks();
  f.assign(n_unknowns(), 0.0);
  tr.resize(nb);
  if (jacobian) jacobian->reset(n_unknowns());
  int cols[kJetSlots] = {-1, -1, -1, -1}, next_cols[kJetSlots] = {-1, -1, -1, -1};
  // u_{b-1} and u_b while block b's rows are made (u_b is converted before block b is drawn).
  SpeedOfUnknown u_before, u_after;
  // Of the shapes only the waits draw with the block's time (z_sigma is a fraction of it).
  auto draw_block = [&](int b) {
    if (!specs_[b].final) u_after = speed_of_unknown(z.u(b));
    if (!known || shape_row(shapes[b]).wait != ShapeRow::Wait::kNone)
      draw(b, z, shapes[b], &u_before, &u_after, tr[b]);
  };
  draw_block(0);
  for (int b = 0; b < nb; ++b) {
    const BlockTrajectory& cur = tr[b];
    if (!cur.finite) return false;
    const Jet dist = distance_row(b, cur), time = time_row(b, cur);
    f[Unknowns::index(b, Unknowns::kW)] = dist.value();
    f[Unknowns::index(b, Unknowns::kSigma)] = time.value();
    if (jacobian) {
      local_columns(b, specs_[b].final, cols);
      scatter(*jacobian, Unknowns::index(b, Unknowns::kW), cols, dist.derivatives());
      scatter(*jacobian, Unknowns::index(b, Unknowns::kSigma), cols, time.derivatives());
    }
    if (!specs_[b].final) {
      const SpeedOfUnknown u_b = u_after;
      u_before = u_b;
      draw_block(b + 1);
      const BlockTrajectory& next = tr[b + 1];
      if (!next.finite) return false;
      Jet::DerType d_cur, d_next;
      const int row = Unknowns::index(b, Unknowns::kU);
      f[row] = continuity_row(b, cur, next, z, shapes[b], jacobian ? &d_cur : nullptr,
                              jacobian ? &d_next : nullptr, &u_b);
      if (jacobian) {
        local_columns(b + 1, specs_[b + 1].final, next_cols);
        scatter(*jacobian, row, cols, d_cur);
        scatter(*jacobian, row, next_cols, d_next);
      }
      // A zero-price block is only followed by another, or by a wait at x_n on the zero line
      // (a priced block after it would need an earliest time's rise of the price, which the
      // tail's shape cannot meet); continuity_row() relies on that.
      if (zero_price(shapes[b]) && (next.lambda.value() != 0.0 || next.mu.value() != 0.0))
        return false;
    }
  }
  return std::all_of(f.begin(), f.end(), [](double v) { return std::isfinite(v); });
}

bool BlockModel::residual(const Unknowns& z, const std::vector<BlockShape>& shapes,
                          std::vector<double>& f, std::vector<BlockTrajectory>& trajectories,
                          JacobianEntries* jacobian) const {
  BandMatrix band;
  const bool ok = residual(z, shapes, f, trajectories, jacobian ? &band : nullptr);
  if (jacobian) {
    jacobian->clear();
    band.for_each([&](int r, int c, double v) { jacobian->emplace_back(r, c, v); });
  }
  return ok;
}

}  // namespace ttsep::detail
