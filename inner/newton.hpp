#pragma once
// Internal to the inner solver: damped Newton on the block model's equations for a fixed
// active set.

#include <vector>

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
};

// Solves model(z) = 0 from z; the shapes evolve with the iterate (BlockModel::update_shapes).
NewtonSummary solve_newton(const BlockModel& model, const NewtonOptions& options, Unknowns& z,
                           std::vector<BlockShape>& shapes);

}  // namespace ttsep::detail
