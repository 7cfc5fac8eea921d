#pragma once
// The reference solver's problem: the whole k-train problem (k trains in running order on
// one line) as one nonlinear program (direct transcription in distance, solved by IPOPT),
// independent of inner/ and outer/. Its input is its own plain struct, so nothing of ttsep's
// exact solver can leak into the answer it checks. The two-train problem is the case k = 2.
//
// Continuous model (docs/theory.md §1, docs/real-lines.md), per unit effective mass m (1 + rho):
// dE/dx = f - q - r(v) + a(x) with E = v^2/2, traction force 0 <= f <= F with f v <= P, brake
// 0 <= q <= Q, dt/dx = 1/v, v <= min(V(x), v_max), energy J = int f dx. The gradient gamma(x) (per
// mille, uphill positive) gives a(x) = -g gamma / (1000 (1 + rho)); the gradient and the speed
// limit are piecewise constant, as rows [start, value].
// Train i departs x_0 at rest at depart_s and arrives at x_n at rest at arrive_s exactly; for
// every consecutive pair of trains (i, i + 1) the separation t_i(x_a) <= t_{i+1}(x_b) holds for
// every signal pair (a, b) (normally b = a - 1, a = 1..n). There are no appointed times: the
// program chooses every train's clearance times itself.

#include <limits>
#include <string>
#include <vector>

namespace ttsep::reference {

struct ReferenceTrain {
  double power_w_per_kg = 3.0;  // P, m^2/s^3
  double brake_mps2 = 0.3;      // Q, m/s^2
  double r0_mps2 = 6.75e-3;     // r(v) = r0 + r1 v + r2 v^2, m/s^2
  double r1_per_s = 0.0;
  double r2_per_m = 5e-5;
  double depart_s = 0.0;
  double arrive_s = 7200.0;
  // Optional time windows at the signals (empty, or n + 1 entries; -inf / +inf for none): fix a
  // timetable to compare one train with ttsep's inner solver at given appointed times.
  std::vector<double> earliest_s, latest_s;
  std::string name;  // in messages; empty: "trains[i]"
  // Real-train data (docs/real-lines.md); the defaults are the seed's model. Last, so that
  // positional initialisers of the fields above keep their meaning.
  double force_limit_mps2 = std::numeric_limits<double>::infinity();  // F, per unit effective mass
  double max_speed_mps = std::numeric_limits<double>::infinity();
  double rotating_mass_factor = 0.0;  // rho

  double resistance(double v_mps) const { return r0_mps2 + v_mps * (r1_per_s + r2_per_m * v_mps); }
  // a = -g gamma / (1000 (1 + rho)), g = 9.81 m/s^2.
  double gradient_accel_mps2(double permille) const {
    return -9.81 * permille / (1000.0 * (1.0 + rotating_mass_factor));
  }
};

// A row of a piecewise-constant profile: `value` holds from start_m to the next row's start (or
// the end of the line).
struct ProfileRow {
  double start_m = 0.0;
  double value = 0.0;
};

// Within a consecutive pair of trains (i, i + 1): t_i(x_leader_signal) <= t_{i+1}(x_follower_signal).
struct SeparationPair {
  int leader_signal = 0;
  int follower_signal = 0;
};

// The pairs of docs/theory.md §4.1: t_1(x_j) <= t_2(x_{j-1}) for j = 1..n.
std::vector<SeparationPair> standard_separation(int n_sections);

struct ReferenceProblem {
  std::vector<double> signals_m;  // x_0 = 0 < x_1 < ... < x_n
  // Empty: level. Otherwise the first row at x_0 = 0, starts strictly increasing inside [0, x_n).
  std::vector<ProfileRow> gradient_permille;
  // Empty: no limit. The same rules; values > 0 (m/s, +inf: none).
  std::vector<ProfileRow> speed_limit_mps;
  std::vector<ReferenceTrain> trains;      // k >= 1, in running order (none overtakes another)
  std::vector<SeparationPair> separation;  // for every consecutive pair of trains

  int n_sections() const { return static_cast<int>(signals_m.size()) - 1; }
  int n_trains() const { return static_cast<int>(trains.size()); }
  // The gradient (per mille) and the limit (m/s, +inf where none) in force just after x_m.
  double permille_at(double x_m) const;
  double speed_limit_at(double x_m) const;
  // trains[i].name, or "trains[i]" when it has none.
  std::string train_name(int i) const;
  // Empty when valid, otherwise a message naming the field and the value.
  std::string validate() const;
};

enum class HessianMode { kExact, kLimitedMemory };
const char* to_string(HessianMode mode);

struct ReferenceOptions {
  double points_per_km = 10.0;      // K: each section gets max(ceil(K len_km), min_intervals) intervals
  int min_intervals_per_section = 4;
  // The first and last metres are graded (x ~ k^3 from the end): under full power from rest
  // v ~ x^(1/3), and on a uniform mesh the time of the first interval is off by O(h^(2/3)); the
  // final brake must fill whole intervals. Off only to show that in the convergence study.
  bool graded_ends = true;
  double tolerance = 1e-10;         // IPOPT tol (scaled NLP error)
  double constraint_tolerance = 1e-9;  // IPOPT constr_viol_tol (constraints are scaled to O(1))
  int max_iterations = 3000;
  // Solve on the mesh 4x coarser first (recursively down to 2 per km) and start from it: the fine
  // solve then needs a fraction of the iterations.
  bool mesh_sequencing = true;
  double max_wall_s = 600.0;        // IPOPT max_cpu_time
  HessianMode hessian = HessianMode::kExact;
  int print_level = 0;              // IPOPT print_level (0: silent)
  bool derivative_test = false;     // run IPOPT's second-order derivative checker first (debugging)
  // Empty when valid, otherwise a message naming the option and the value.
  std::string validate() const;
};

enum class ReferenceStatus {
  kOptimal,          // IPOPT: Solve_Succeeded
  kAcceptable,       // IPOPT stopped at its acceptable level (not used as a solution)
  kInfeasible,       // IPOPT: locally infeasible (the timetable cannot be driven)
  kLimitReached,     // iteration or time limit
  kInvalidInput,     // the problem or the options failed validate()
  kFailed,           // any other IPOPT return
};
const char* to_string(ReferenceStatus status);

// One train's solution on the mesh.
struct ReferenceTrainResult {
  double energy = 0.0;                  // J/kg: sum of f_k dx_k
  std::vector<double> clearance_s;      // t_i(x_j), j = 0..n
  std::vector<double> signal_speed_mps; // v_i(x_j), j = 0..n
  std::vector<double> x_m, v_mps, t_s;  // every mesh node
  std::vector<double> traction_mps2, brake_mps2;  // per interval
};

struct ReferenceSummary {
  ReferenceStatus status = ReferenceStatus::kFailed;
  std::string message;
  std::vector<ReferenceTrainResult> trains;  // running order; empty unless ok()
  double total_energy = 0.0;  // J/kg: sum over the trains
  int iterations = 0;
  double wall_s = 0.0;        // IPOPT solve, mesh and starting point included
  int n_variables = 0;
  int n_constraints = 0;
  int n_intervals = 0;        // per train
  double points_per_km = 0.0;

  bool ok() const { return status == ReferenceStatus::kOptimal; }
  std::string short_report() const;
};

// Solves the transcription. Never throws for valid input; bad input is kInvalidInput.
ReferenceSummary solve_reference(const ReferenceProblem& problem, const ReferenceOptions& options);

}  // namespace ttsep::reference
