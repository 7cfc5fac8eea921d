#include "inner/newton.hpp"

#include "inner/banded_lu.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <utility>

namespace ttsep::detail {

namespace {

double max_abs(const std::vector<double>& f) {
  double m = 0.0;
  for (double v : f) m = std::max(m, std::abs(v));
  return m;
}

// The Jacobian by one-sided differences, column by column: block b's unknowns w_b and
// sigma_b enter only its own trajectory, u_b also the next one's; only those are recomputed,
// and only the rows they enter (a column costs one or two trajectories). Used where the
// exact Jacobian is singular: a block whose line only its continuity row sees (a cut before
// a pure final block) until a brake into its end signal appears, a branch whose difference
// quotient the step reaches and whose exact one-sided derivative is not this side's.
bool difference_jacobian(const BlockModel& model, const Unknowns& z,
                         const std::vector<BlockShape>& shapes, const std::vector<double>& f,
                         BandMatrix& entries) {
  const int n = model.n_unknowns(), nb = model.n_blocks();
  std::vector<BlockTrajectory> base;
  std::vector<double> f_base;
  if (!model.residual(z, shapes, f_base, base)) return false;
  entries.reset(n);
  Unknowns z_pert = z;
  BlockTrajectory pert[2];
  for (int idx = 0; idx < n; ++idx) {
    const int b = Unknowns::block_of(idx);
    const Unknowns::Slot k = Unknowns::slot_of(idx);
    const int b_hi = k == Unknowns::kU ? b + 1 : b;
    // Speeds near zero (a crawl as its hold speed vanishes) have xi ~ v / v_top: the step
    // shrinks with them so that it stays a small fraction of the speed.
    const SolverTolerances& tol = model.tolerances();
    const double scale = k == Unknowns::kSigma ? tol.difference_sigma_floor
                                               : std::clamp(1e3 * std::abs(z[idx]), 1e-12, 1.0);
    const double h = tol.difference_step_rel * std::max(std::abs(z[idx]), scale);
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
        rows[n_rows] = Unknowns::index(c, Unknowns::kW);
        values[n_rows++] = model.distance_row(c, traj(c)).value();
        rows[n_rows] = Unknowns::index(c, Unknowns::kSigma);
        values[n_rows++] = model.time_row(c, traj(c)).value();
      }
      for (int c = std::max(0, b - 1); c <= b_hi && ok; ++c) {
        if (c + 1 >= nb) continue;
        rows[n_rows] = Unknowns::index(c, Unknowns::kU);
        values[n_rows++] =
            model.continuity_row(c, traj(c), traj(c + 1), z_pert, shapes[c], nullptr, nullptr);
      }
      for (int r = 0; r < n_rows && ok; ++r) ok = std::isfinite(values[r]);
      if (ok) break;
      n_rows = -1;
    }
    z_pert[idx] = z[idx];
    if (n_rows < 0) return false;
    for (int r = 0; r < n_rows; ++r) entries.add(rows[r], idx, (values[r] - f[rows[r]]) / step);
  }
  return true;
}

}  // namespace

bool CarriedJacobian::fits(const BlockModel& model, const std::vector<BlockShape>& now) const {
  if (&model.integrals() != integrals || model.brake_exits() != brake_exits || now != shapes ||
      static_cast<int>(specs.size()) != model.n_blocks())
    return false;
  for (int b = 0; b < model.n_blocks(); ++b) {
    const BlockSpec& s = model.spec(b);
    if (s.length_m != specs[b].length_m || s.first != specs[b].first || s.final != specs[b].final ||
        shape_row(shapes[b]).wait != ShapeRow::Wait::kNone)
      return false;
  }
  return true;
}

void NewtonWorkspace::reserve(int max_blocks) {
  const auto n = static_cast<size_t>(Unknowns::size_for(max_blocks));
  f.reserve(n);
  f_try.reserve(n);
  for (BandMatrix* e : {&entries, &entries_try, &differences}) e->reserve(static_cast<int>(n));
  traj.reserve(max_blocks);
  traj_try.reserve(max_blocks);
  shapes_try.reserve(max_blocks);
  shapes_of_jacobian.reserve(max_blocks);
}

NewtonSummary solve_newton(const BlockModel& model, const NewtonOptions& options, Unknowns& z,
                           std::vector<BlockShape>& shapes, NewtonWorkspace& ws) {
  const SolverTolerances& tol = model.tolerances();
  NewtonSummary result;
  const int n = model.n_unknowns();
  ws.converged_with_dense = false;
  ws.carried_out.reset();
  std::vector<double>& f = ws.f;
  std::vector<double>& f_try = ws.f_try;
  // Trajectories known at the start serve where the shapes stay as they are.
  bool known = std::exchange(ws.trajectories_at_start, false) &&
               ws.traj.size() == static_cast<size_t>(model.n_blocks());
  if (known) ws.shapes_try = shapes;
  model.update_shapes(z, shapes);
  known = known && shapes == ws.shapes_try;
  BandMatrix& entries = ws.entries;
  BandMatrix& entries_try = ws.entries_try;
  const bool exact_wanted = options.jacobian == NewtonOptions::Jacobian::kExact;
  if (!model.residual(z, shapes, f, ws.traj, exact_wanted ? &entries : nullptr, known)) {
    result.same_with_differences = true;
    return result;
  }
  double norm = max_abs(f);

  const bool dense = n <= tol.dense_lu_max_unknowns;
  DenseLU& dense_lu = ws.dense_lu;
  // The Jacobian is banded (a block's rows reach one unknown back and five ahead): banded LU
  // with partial pivoting fills only the band.
  BandedLU& banded_lu = ws.banded_lu;
  Eigen::VectorXd& rhs = ws.rhs;
  Eigen::VectorXd& dz = ws.dz;
  rhs.resize(n);

  // The Jacobian at z (assembled with the residual), factorised; where it is singular, the
  // difference quotient's.
  std::vector<BlockShape>& shapes_of_jacobian = ws.shapes_of_jacobian;
  BandMatrix& differences = ws.differences;
  auto factorise_entries = [&](const BandMatrix& jac) -> bool {
    // (Both refuse a matrix with an entry that is not finite themselves.)
    return dense ? dense_lu.factorize(jac) : banded_lu.factorize(jac);
  };
  // The warm start's factorisation, with the time rows rescaled to this chain's times.
  std::shared_ptr<const CarriedJacobian> carried = std::exchange(ws.carried_in, nullptr);
  bool use_carried = dense && exact_wanted && carried && carried->lu.size() == n &&
                     carried->fits(model, shapes);
  if (!use_carried) carried.reset();
  bool exact = true;  // the factorised Jacobian is the exact one
  auto factorise_differences = [&]() -> bool {
    use_carried = false;
    exact = false;
    return difference_jacobian(model, z, shapes, f, differences) && factorise_entries(differences);
  };
  // The exact entries are assembled by the trials of full steps (the ones a converging
  // iteration accepts); a shorter accepted step leaves them to the next refresh.
  bool entries_current = exact_wanted;
  auto factorise = [&]() -> bool {
    use_carried = false;
    shapes_of_jacobian = shapes;
    exact = true;
    if (exact_wanted) {
      if (!entries_current && !model.residual(z, shapes, f, ws.traj, &entries)) return false;
      entries_current = true;
      if (factorise_entries(entries)) return true;
    }
    return factorise_differences();
  };

  // The Jacobian is kept while its steps contract the residual fast (chord steps); a slow
  // or failed step, or a change of block shape, refreshes it. So does a full step that
  // assembled the exact Jacobian at its iterate where the next chord step, contracting as
  // the last one did, would not reach the tolerance: Newton's quadratic steps take a warm
  // start's residual of ~1e-3 below it in two or three trials where chord steps need four
  // or five, and a factorisation costs less than one trial's trajectories.
  bool have_jacobian = use_carried;
  double last_ratio = use_carried ? 0.0 : 1.0;
  if (use_carried) {
    shapes_of_jacobian = shapes;
    ws.row_scale.assign(n, 1.0);
    for (int b = 0; b < model.n_blocks(); ++b)
      ws.row_scale[Unknowns::index(b, Unknowns::kSigma)] = model.spec(b).time_s / carried->specs[b].time_s;
  }
  // A failure in the first iteration with the difference quotient is what a run with it
  // from the same start gives: its caller need not make that run.
  auto failed_at = [&](int it) {
    result.same_with_differences = it == 0 && !exact;
    return result;
  };
  int stalled_in_a_row = 0;
  Unknowns& z_try = ws.z_try;
  std::vector<BlockShape>& shapes_try = ws.shapes_try;
  for (int it = 0; it < options.max_iterations; ++it) {
    result.iterations = it;
    result.residual_norm = norm;
    if (norm <= options.tolerance) {
      result.converged = true;
      if (dense && exact && have_jacobian) {
        ws.converged_with_dense = true;
        if (use_carried) ws.carried_out = carried;
        ws.converged_shapes = shapes_of_jacobian;
        ws.converged_specs.assign(model.n_blocks(), BlockSpec{});
        for (int b = 0; b < model.n_blocks(); ++b) ws.converged_specs[b] = model.spec(b);
        ws.converged_integrals = &model.integrals();
        ws.converged_brake_exits = model.brake_exits();
      }
      return result;
    }
    bool fresh = false;
    if (!have_jacobian || last_ratio > tol.chord_max_ratio || shapes != shapes_of_jacobian ||
        (exact && entries_current && last_ratio * norm > options.tolerance)) {
      if (!factorise()) return failed_at(it);
      have_jacobian = fresh = true;
    }
    bool accepted = false;
    while (!accepted) {
      for (int i = 0; i < n; ++i) rhs[i] = -f[i];
      dz = rhs;
      if (use_carried) {
        for (int i = 0; i < n; ++i) dz[i] *= ws.row_scale[i];
        carried->lu.solve(dz);
      } else if (dense) {
        dense_lu.solve(dz);
      } else {
        banded_lu.solve(dz);
      }
      if (!dz.allFinite()) return failed_at(it);
      // Backtracking on the max-norm of the scaled residual.
      double step = 1.0;
      for (int ls = 0; ls < tol.max_backtracks && !accepted; ++ls) {
        z_try = z;
        for (int i = 0; i < n; ++i) z_try[i] += step * dz[i];
        shapes_try = shapes;
        model.update_shapes(z_try, shapes_try);
        const bool with_jacobian = exact_wanted && ls == 0;
        if (model.residual(z_try, shapes_try, f_try, ws.traj_try,
                           with_jacobian ? &entries_try : nullptr)) {
          const double norm_try = max_abs(f_try);
          if (norm_try < (1.0 - tol.sufficient_decrease * step) * norm ||
              norm_try <= options.tolerance) {
            last_ratio = norm_try / norm;
            stalled_in_a_row = last_ratio > 1.0 - tol.stall_decrease ? stalled_in_a_row + 1 : 0;
            z = z_try;
            shapes = shapes_try;
            f.swap(f_try);
            ws.traj.swap(ws.traj_try);
            if (with_jacobian) entries.swap(entries_try);
            entries_current = with_jacobian;
            norm = norm_try;
            accepted = true;
          }
        }
        step *= 0.5;
      }
      if (accepted) break;
      // A fresh exact Jacobian without descent: z sits at a kink of the trajectory (a brake
      // into the end signal appearing or vanishing), whose one-sided derivative points
      // across it; the difference quotient's step reaches the other branch.
      if (fresh && exact && options.jacobian == NewtonOptions::Jacobian::kExact) {
        if (!factorise_differences()) return failed_at(it);
        continue;
      }
      if (fresh) {
        result.residual_norm = norm;
        return failed_at(it);
      }
      // A stale Jacobian gave no descent: refresh it and try this iteration again.
      if (!factorise()) return failed_at(it);
      fresh = true;
    }
    if (stalled_in_a_row >= tol.max_stalled_iterations && norm > options.tolerance) {
      result.iterations = it + 1;
      result.residual_norm = norm;
      result.stalled = true;
      return result;
    }
  }
  result.iterations = options.max_iterations;
  result.residual_norm = norm;
  result.converged = norm <= options.tolerance;
  return result;
}

}  // namespace ttsep::detail

namespace ttsep::detail {

std::shared_ptr<const CarriedJacobian> carry_jacobian(NewtonWorkspace& ws,
                                                      const std::vector<BlockSpec>& specs) {
  if (!ws.converged_with_dense || ws.converged_specs.size() != specs.size()) return nullptr;
  for (size_t b = 0; b < specs.size(); ++b) {
    const BlockSpec& a = specs[b];
    const BlockSpec& c = ws.converged_specs[b];
    if (a.length_m != c.length_m || a.time_s != c.time_s || a.first != c.first || a.final != c.final)
      return nullptr;
  }
  if (ws.carried_out) return ws.carried_out;
  // Storage that only the workspace holds (no warm start refers to it: nobody else can
  // read it, and no solve but this one holds the workspace) is refilled. The acquire fence
  // orders the refill after the last reads of whoever released it (their release of the
  // count pairs with it).
  std::shared_ptr<CarriedJacobian> j;
#if !defined(__SANITIZE_THREAD__)
  for (auto& slot : ws.carried_storage) {
    if (slot && slot.use_count() == 1) {
      std::atomic_thread_fence(std::memory_order_acquire);
      j = slot;
      break;
    }
  }
#else
  // ThreadSanitizer does not model fences (GCC refuses them under -fsanitize=thread), so under it
  // the storage is never refilled: a new one each time, the same answers (only the allocation
  // differs; tests/test_newton.cpp checks refilled and new storage give the same answers).
#endif
  if (!j) {
    // Both held by warm starts (or not made yet): the older one is left to its holders.
    j = std::make_shared<CarriedJacobian>();
    ws.carried_storage[0] = std::move(ws.carried_storage[1]);
    ws.carried_storage[1] = j;
  }
  j->lu = ws.dense_lu;
  j->integrals = ws.converged_integrals;
  j->brake_exits = ws.converged_brake_exits;
  j->shapes = ws.converged_shapes;
  j->specs = ws.converged_specs;
  return j;
}

}  // namespace ttsep::detail
