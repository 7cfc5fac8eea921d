#pragma once
// Internal to the inner solver: damped Newton on the block model's equations for a fixed
// active set.

#include <Eigen/Dense>
#include <memory>
#include <vector>

#include "inner/banded_lu.hpp"
#include "inner/dense_lu.hpp"
#include "inner/block_model.hpp"

namespace ttsep::detail {

struct NewtonOptions {
  double tolerance = 1e-12;  // max-norm of the scaled residual
  int max_iterations = 60;
  // kExact: assembled from the trajectories' derivatives (difference quotients only where
  // it is singular or gives no descent); kDifferences: one-sided difference quotients.
  enum class Jacobian { kExact, kDifferences } jacobian = Jacobian::kDifferences;
};

struct NewtonSummary {
  bool converged = false;
  int iterations = 0;
  double residual_norm = 0.0;
  // Failed where a run with the difference quotient from the same start fails too (in its
  // first iteration, with that Jacobian).
  bool same_with_differences = false;
  // Failed because the residual stopped falling: max_stalled_iterations iterations in a row
  // each took it down by less than stall_decrease (steps cut to a few ulps at a point the
  // system cannot leave; the run alternates the exact Jacobian with the difference quotient
  // there already), so no second run with the difference quotient is made.
  bool stalled = false;
};

// A factorised exact Jacobian that a warm start carries to the next solve from it
// (immutable, shared by the copies of the warm start). Where the chain is the same (its
// blocks' lengths and shapes, none with a wait) only the blocks' times move: the time rows
// (T_b(z) - tau_b) / tau_b are the only ones that depend on them, and their derivatives
// scale by tau_old / tau_new. The first Newton steps of the next solve take it with that
// row scaling instead of factorising the Jacobian at its start.
struct CarriedJacobian {
  DenseLU lu;
  const PhaseIntegrals* integrals = nullptr;  // drawn with these closed forms (the warm start's)
  bool brake_exits = false;
  std::vector<BlockShape> shapes;
  std::vector<BlockSpec> specs;  // its time rows are divided by these times
  // Whether a solve of `model` at `shapes` may take it.
  bool fits(const BlockModel& model, const std::vector<BlockShape>& shapes) const;
};

// Storage that one solve's Newton calls share, so that they allocate only while it grows.
struct NewtonWorkspace {
  std::vector<double> f, f_try;
  BandMatrix entries, entries_try, differences;
  // traj: every block's trajectory at the iterate (at the solution, once converged).
  std::vector<BlockTrajectory> traj, traj_try;
  // Set by the caller: traj holds the trajectories at the next solve's start, for its blocks'
  // lengths (a warm start); the first residual redraws only the blocks whose trajectory
  // depends on their time. Cleared by the solve.
  bool trajectories_at_start = false;
  Unknowns z_try;
  // The start of ChainContext::newton's first run, for its second.
  Unknowns z_start;
  std::vector<BlockShape> shapes_start;
  std::vector<BlockShape> shapes_try, shapes_of_jacobian;
  DenseLU dense_lu;
  BandedLU banded_lu;
  Eigen::VectorXd rhs, dz;
  // Set by the caller: the warm start's factorised Jacobian, for the next solve's first
  // steps where it fits (CarriedJacobian::fits). Cleared by the solve.
  std::shared_ptr<const CarriedJacobian> carried_in;
  // The factorisation in use when the last solve converged, where it was an exact dense
  // one: dense_lu's (carried_out null) or a carried one's (carried_out), with the shapes
  // and specs it was made for.
  bool converged_with_dense = false;
  std::shared_ptr<const CarriedJacobian> carried_out;
  std::vector<BlockShape> converged_shapes;
  std::vector<BlockSpec> converged_specs;
  const PhaseIntegrals* converged_integrals = nullptr;
  bool converged_brake_exits = false;
  std::vector<double> row_scale;
  // Storage of the factorisations handed to warm starts (carry_jacobian): one that no warm
  // start holds any more is refilled instead of allocated again. Two, for the one the
  // solve's own warm start still holds and the one it hands on.
  std::shared_ptr<CarriedJacobian> carried_storage[2];
  // Room for chains of up to max_blocks blocks, so that a solve allocates only here.
  void reserve(int max_blocks);
};

// The factorisation the last solve in ws converged with, for a warm start of the chain with
// these specs (null where it was not an exact dense one, or of another chain).
std::shared_ptr<const CarriedJacobian> carry_jacobian(NewtonWorkspace& ws,
                                                      const std::vector<BlockSpec>& specs);

// Solves model(z) = 0 from z; the shapes evolve with the iterate (BlockModel::update_shapes).
NewtonSummary solve_newton(const BlockModel& model, const NewtonOptions& options, Unknowns& z,
                           std::vector<BlockShape>& shapes, NewtonWorkspace& ws);

}  // namespace ttsep::detail
