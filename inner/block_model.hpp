#pragma once
// Internal to the inner solver: the trajectory of one train as a chain of blocks (stretches
// between consecutive active time constraints, docs/theory.md §2) and the square system of
// equations a Newton iteration solves for a fixed active set.
//
// Unknowns (unknowns.hpp): per block w_b, sigma_b and, unless b is the final block, u_b (the
// speed at its end signal); what w and sigma mean is the block's shape (block_shapes.hpp).
// Equations: the block's distance, its time, and the continuity of the speed costate at its
// end signal. Block b's rows depend on u_{b-1}, w_b, sigma_b, u_b and (continuity) w_{b+1},
// sigma_{b+1}, u_{b+1}: the Jacobian is banded, assembled from the trajectories' Jets.

#include <Eigen/SparseCore>
#include <vector>

#include "inner/band_matrix.hpp"
#include "inner/block_shapes.hpp"
#include "inner/unknowns.hpp"

namespace ttsep::detail {

// Nonzeros of the Jacobian as triplets, every entry of the fixed pattern (zeros too).
using JacobianEntries = std::vector<Eigen::Triplet<double>>;

class BlockModel {
 public:
  // brake_exits: a coast that would fall below its line's zero brakes into the end signal
  // instead (TrajectoryBuilder::add_exit); off, such a state is left to the Pontryagin check.
  BlockModel(const PhaseIntegrals& integrals, const SolverTolerances& tol,
             std::vector<BlockSpec> blocks, bool brake_exits = false);

  int n_blocks() const { return static_cast<int>(specs_.size()); }
  int n_unknowns() const { return Unknowns::size_for(n_blocks()); }
  const BlockSpec& spec(int b) const { return specs_[b]; }
  const SolverTolerances& tolerances() const { return tol_; }
  const PhaseIntegrals& integrals() const { return integrals_; }
  bool brake_exits() const { return brake_exits_; }

  // Shapes evolve with the iterate: a tangent block whose sigma turns negative takes the
  // shape its arc directions imply; a peak or valley whose sigma turns positive is tangent
  // again; other shapes stay (a pure block's line may cut phi outside the speeds it uses).
  // Entering the pure shape rewrites the block's unknowns to its (unchanged) line.
  void update_shapes(Unknowns& z, std::vector<BlockShape>& shapes) const;

  // A speed unknown from its coordinate xi: the speed, dv/dxi = v_top e^-xi, and ln of its
  // true gap to the top speed where it matters (log_gap_of). u_b enters the trajectories of
  // blocks b and b + 1 and the continuity row between them: residual() converts it once for
  // all three (the same functions of the same xi, so the same bits as three conversions).
  struct SpeedOfUnknown {
    double v_mps = 0.0, dv_dxi = 0.0, log_gap = kUnknownGap;
  };
  SpeedOfUnknown speed_of_unknown(double xi) const {
    const double v = speed_of(xi, v_top_);
    return {v, v_top_ * std::exp(-xi), log_gap_of(xi, v)};
  }

  BlockTrajectory trajectory(int b, const Unknowns& z, BlockShape shape) const {
    return trajectory(b, z, shape, nullptr, nullptr);
  }
  // The same with u_{b-1} and u_b converted by the caller (null: converted here); they must be
  // speed_of_unknown(z.u(b - 1)) and speed_of_unknown(z.u(b)).
  BlockTrajectory trajectory(int b, const Unknowns& z, BlockShape shape,
                             const SpeedOfUnknown* u_in, const SpeedOfUnknown* u_out) const {
    BlockTrajectory t;
    draw(b, z, shape, u_in, u_out, t);
    return t;
  }
  // The same into `out` (what it held is overwritten).
  void draw(int b, const Unknowns& z, BlockShape shape, const SpeedOfUnknown* u_in,
            const SpeedOfUnknown* u_out, BlockTrajectory& out) const;
  double w(const Unknowns& z, int b) const { return speed_of(z.w(b), v_top_); }
  // Speed at the start of block b (0 for the first block).
  double u_in(const Unknowns& z, int b) const { return b == 0 ? 0.0 : speed_of(z.u(b - 1), v_top_); }
  double u_out(const Unknowns& z, int b) const { return speed_of(z.u(b), v_top_); }

  // Scaled residuals; false when some trajectory is not finite. `trajectories` receives
  // every block's trajectory at z; `jacobian`, when given, the Jacobian.
  // known: `trajectories` holds them at z already, for these blocks' lengths (their times
  // may differ): only the blocks whose trajectory depends on the block's time (a wait) are
  // drawn again.
  bool residual(const Unknowns& z, const std::vector<BlockShape>& shapes, std::vector<double>& f,
                std::vector<BlockTrajectory>& trajectories, BandMatrix* jacobian = nullptr,
                bool known = false) const;
  // The same with the Jacobian as triplets (every entry of the band).
  bool residual(const Unknowns& z, const std::vector<BlockShape>& shapes, std::vector<double>& f,
                std::vector<BlockTrajectory>& trajectories, JacobianEntries* jacobian) const;
  bool residual(const Unknowns& z, const std::vector<BlockShape>& shapes,
                std::vector<double>& f) const {
    std::vector<BlockTrajectory> trajectories;
    return residual(z, shapes, f, trajectories);
  }

  // ln of the true gap to the top speed of the speed v with coordinate xi, where it matters.
  static double log_gap_of(const PhaseIntegrals& integrals, const SolverTolerances& tol,
                           double xi, double v) {
    return v > tol.exact_gap_above_top_fraction * integrals.top_speed_mps()
               ? integrals.log_top_speed() - xi
               : kUnknownGap;
  }
  double log_gap_of(double xi, double v) const { return log_gap_of(integrals_, tol_, xi, v); }

  // The rows one block enters, with their derivatives: its distance and time, and the
  // costate continuity at its end signal (with the next block's trajectory).
  Jet distance_row(int b, const BlockTrajectory& t) const {
    return (t.distance_m - specs_[b].length_m) / specs_[b].length_m;
  }
  Jet time_row(int b, const BlockTrajectory& t) const {
    return (t.time_s - specs_[b].time_s) / specs_[b].time_s;
  }
  // Value, and derivatives by the unknowns of block b (slots of cur) and b + 1 (of next).
  // u_b: speed_of_unknown(z.u(b)) where the caller has it (null: converted here).
  double continuity_row(int b, const BlockTrajectory& cur, const BlockTrajectory& next,
                        const Unknowns& z, BlockShape shape, Jet::DerType* d_cur,
                        Jet::DerType* d_next, const SpeedOfUnknown* u_b = nullptr) const;

 private:
  // The speed costate of an arc on the line lambda v - mu at v; log_gap: ln(exact top speed
  // - v) where known (NaN: unknown).
  Jet alpha(PhaseKind arc, const Jet& lambda, const Jet& mu, const Jet& v, double log_gap) const;

  const PhaseIntegrals& integrals_;
  const SolverTolerances& tol_;
  std::vector<BlockSpec> specs_;
  bool brake_exits_;
  double v_top_;
  LineScale scale_;
};

}  // namespace ttsep::detail
