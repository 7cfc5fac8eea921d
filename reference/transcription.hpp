#pragma once
// The nonlinear program behind the reference solver, with exact first and second derivatives,
// free of any solver type (ipopt_transcription.cpp hands it to IPOPT; the tests check the
// derivatives against finite differences).
//
// Mesh: nodes x_0 < ... < x_N shared by all k trains, with every signal a node. Per train,
// variables at node k: speed v_k >= 0 and time t_k; per interval k (x_k, x_{k+1}), dx_k:
// traction force f_k in [0, F] and brake b_k in [0, Q] (per unit effective mass, m/s^2). Every
// gradient and speed-limit change is a node too, so each interval has one gradient acceleration
// a_k; each interior node's speed is bounded by v_max and by the lower of the limits of its two
// intervals (where two limits meet, the lower applies). Each interval has
//   motion   (v_{k+1}^2 - v_k^2) / (2 dx_k) - f_k + b_k          dE/dx = f - b - r + a, E = v^2/2,
//              + (r(v_k) + r(v_{k+1})) / 2 - a_k = 0              r by the trapezoid rule (r at the
//                                                                 mean speed would leave an odd-even
//                                                                 mode v_k = V +- e free in a hold)
//   time     t_{k+1} - t_k - 2 dx_k / (v_k + v_{k+1}) = 0         exact for a constant acceleration
//   power    f_k dx_k / P - (t_{k+1} - t_k) <= 0                  work <= P time: f v <= P on average
// v_0 = v_N = 0, t_0 = depart, t_N = arrive (fixed by bounds), and for every consecutive pair of
// trains (i, i + 1) the separation rows t_i(node a) - t_{i+1}(node b) <= 0 (seconds). Objective:
// sum_i J_i = sum f_k dx_k over all trains. Variables and rows are laid out train by train
// (then the separation rows pair by pair), so for k = 2 the program is the two-train one.
// Why this form: with the time row explicit in the speeds (convex in them, and the multiplier has
// the sign that makes its curvature help) and the power row linear, the only nonconvexity left is
// the motion row's v^2; the bilinear forms (t_{k+1} - t_k)(v_k + v_{k+1}) = 2 dx and f m <= P gave
// saddles that cost IPOPT large inertia corrections and hundreds of iterations. The speed is the
// variable, not E, so no square root of a vanishing E is ever taken; v_k + v_{k+1} > 0 holds in
// every interior-point iterate because v_1 and v_{N-1} stay strictly inside their bounds.

#include <vector>

#include "reference/reference_problem.hpp"

namespace ttsep::reference {

// Multipliers of an NLP point: bounds (z_lower, z_upper, per variable) and rows (lambda).
struct Multipliers {
  std::vector<double> z_lower, z_upper, lambda;
};

struct WarmStart {
  std::vector<double> x;
  Multipliers multipliers;
};

class Transcription {
 public:
  // The problem and options must be valid (validate() empty).
  Transcription(const ReferenceProblem& problem, const ReferenceOptions& options);

  const ReferenceProblem& problem() const { return problem_; }
  int n_intervals() const { return n_; }  // N, per train
  int n_trains() const { return k_; }
  int n_variables() const { return k_ * per_train_; }
  int n_constraints() const { return 3 * k_ * n_ + (k_ - 1) * n_separation(); }
  const std::vector<double>& nodes_m() const { return x_; }
  const std::vector<int>& signal_nodes() const { return signal_node_; }

  // Variable indices of train i (running order, 0 first).
  int v_index(int train, int k) const { return train * per_train_ + 4 * k; }
  int t_index(int train, int k) const { return train * per_train_ + 4 * k + 1; }
  int f_index(int train, int k) const { return train * per_train_ + 4 * k + 2; }
  int b_index(int train, int k) const { return train * per_train_ + 4 * k + 3; }

  void bounds(double* x_lo, double* x_hi, double* g_lo, double* g_hi) const;
  // Each train at a cruising speed under what 70 % of its power and 50 % of its brake can drive,
  // the sections re-timed where consecutive runs break the separation; times from the time rows
  // (spread so that the fixed times and the separation hold), forces from the motion rows.
  void starting_point(double* x) const;

  // A starting point from a solution of `coarse` (same problem, coarser mesh): v^2 interpolated
  // linearly in x, times from the time rows spread onto the coarse clearance times,
  // forces from the motion rows; multipliers from the coarse interval holding each fine interval,
  // those proportional to the interval length (motion rows, force bounds) scaled by dx / dx_coarse.
  WarmStart interpolate_from(const Transcription& coarse, const WarmStart& solution) const;

  double objective(const double* x) const;
  void objective_gradient(const double* x, double* grad) const;
  void constraints(const double* x, double* g) const;

  int jacobian_nonzeros() const { return static_cast<int>(jac_row_.size()); }
  const std::vector<int>& jacobian_rows() const { return jac_row_; }
  const std::vector<int>& jacobian_cols() const { return jac_col_; }
  void jacobian_values(const double* x, double* values) const;

  // Lower triangle (row >= col), no duplicate positions.
  int hessian_nonzeros() const { return static_cast<int>(hess_row_.size()); }
  const std::vector<int>& hessian_rows() const { return hess_row_; }
  const std::vector<int>& hessian_cols() const { return hess_col_; }
  // Hessian of obj_factor * objective + sum lambda_i g_i.
  void hessian_values(const double* x, double obj_factor, const double* lambda, double* values) const;

  ReferenceTrainResult train_result(int train, const double* x) const;

 private:
  const ReferenceTrain& train(int i) const { return problem_.trains[static_cast<std::size_t>(i)]; }
  int n_separation() const { return static_cast<int>(problem_.separation.size()); }
  // Constraint rows of train i, interval k.
  int motion_row(int i, int k) const { return i * 3 * n_ + k; }
  int time_row(int i, int k) const { return i * 3 * n_ + n_ + k; }
  int power_row(int i, int k) const { return i * 3 * n_ + 2 * n_ + k; }
  // Separation row of signal pair p between trains i and i + 1.
  int separation_row(int i, int p) const { return 3 * k_ * n_ + i * n_separation() + p; }

  void build_mesh(const ReferenceOptions& options);
  // Appends the nodes of (a, b] in m intervals (graded towards the ends asked for).
  void mesh_piece(double a, double b, int m, bool graded_start, bool graded_end);
  // Upper bound of train i's speed at node k (+inf: none).
  double speed_cap(int i, int k) const;
  // Starting point helpers: a speed profile of train i under per-node caps, and its node times.
  std::vector<double> drivable_profile(int i, const std::vector<double>& cap) const;
  std::vector<double> node_times(const std::vector<double>& v) const;  // from 0
  double run_time(const std::vector<double>& v) const;
  // Writes train i's speeds, its times spread onto the clearance times `target` (one per signal)
  // and the forces of the motion rows into x.
  void set_train(int i, const std::vector<double>& speed, const std::vector<double>& target,
                 double* x) const;
  void build_structure();

  ReferenceProblem problem_;
  std::vector<double> x_, dx_;     // nodes and interval lengths, m
  std::vector<int> signal_node_;   // node of signal j
  std::vector<double> node_limit_; // lower of the speed limits of the intervals at node k, m/s
  std::vector<std::vector<double>> accel_;  // per train, per interval: a_k, m/s^2
  int n_ = 0;                      // intervals per train
  int k_ = 0;                      // trains
  int per_train_ = 0;              // 4 N + 2 variables per train
  std::vector<int> jac_row_, jac_col_;
  std::vector<int> hess_row_, hess_col_;
};

}  // namespace ttsep::reference
