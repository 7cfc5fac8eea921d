#pragma once
// Internal to the inner solver: damped Newton on the block model's equations for a fixed
// active set.

#include <Eigen/Dense>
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
  std::vector<BlockShape> shapes_try, shapes_of_jacobian;
  DenseLU dense_lu;
  BandedLU banded_lu;
  Eigen::VectorXd rhs, dz;
  // Room for chains of up to max_blocks blocks, so that a solve allocates only here.
  void reserve(int max_blocks);
};

// Solves model(z) = 0 from z; the shapes evolve with the iterate (BlockModel::update_shapes).
NewtonSummary solve_newton(const BlockModel& model, const NewtonOptions& options, Unknowns& z,
                           std::vector<BlockShape>& shapes, NewtonWorkspace& ws);

}  // namespace ttsep::detail
