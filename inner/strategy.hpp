#pragma once
// The result of the inner solver: one train's energy-optimal driving strategy.

#include <memory>
#include <string>
#include <vector>

#include "inner/time_windows.hpp"
#include "inner/track.hpp"

namespace ttsep {

// kWait: standing still at a terminal (x_start = x_end, v = 0): see BlockShape::kWaitStart.
enum class PhaseKind { kPower, kHold, kCoast, kBrake, kWait };
const char* to_string(PhaseKind kind);

// One control phase; speeds and times at both ends, so the whole v(x) and t(x) can be drawn
// by integrating the phase's control from its start.
struct Phase {
  PhaseKind kind = PhaseKind::kPower;
  double x_start_m = 0.0, x_end_m = 0.0;
  double v_start_mps = 0.0, v_end_mps = 0.0;
  double t_start_s = 0.0, t_end_s = 0.0;
  double energy = 0.0;  // J/kg spent in this phase
};

enum class SolveStatus {
  kOptimal,         // all optimality conditions verified
  kInfeasible,      // no run meets the windows; see violation
  kInvalidInput,    // bad train, track or windows; see message
  kNotConverged,    // the Newton/active-set iteration failed; no energy is reported
};
const char* to_string(SolveStatus status);

// Why a timetable cannot be met: the signal, which bound, and by how many seconds at best.
struct Violation {
  int signal = -1;
  BoundKind bound = BoundKind::kLatest;
  double seconds = 0.0;  // > 0: the smallest amount by which the bound is missed
};

// One block: a stretch between two consecutive active time constraints (docs/theory.md §2).
struct Block {
  int first_section = 0;  // sections [first_section, last_section], 0-based
  int last_section = 0;
  double lambda = 0.0;    // costate line L(v) = lambda v - mu
  double mu = 0.0;        // price of time: dJ/d(time allowed) = -mu
  bool has_hold = false;  // tangent line with a hold phase
  const char* shape = "tangent";  // tangent, peak, valley, pure, zero_price, zero_price_late,
                                  // wait_start, wait_end or wait_end_late
  double hold_speed_mps = 0.0;  // tangent point (the hold speed when has_hold)
  double hold_length_m = 0.0;
};

class PhaseIntegrals;  // inner/phase_integrals.hpp

namespace detail {
enum class BlockShape : int;  // inner/block_shapes.hpp
struct BlockTrajectory;       // inner/block_trajectory.hpp
struct WarmStartAccess;       // inner/active_set.hpp
struct SolveWorkspace;        // inner/pinned_chain.hpp
struct CarriedJacobian;       // inner/newton.hpp
struct GradedStart;           // inner/graded_journey.cpp
}  // namespace detail

// What the solver needs to restart from a strategy when the windows move a little (as in
// an outer search): its active set, its block shapes and Newton unknowns, and the train's
// fastest run. Opaque: only the solver reads or writes it.
class WarmStart {
 public:
  bool empty() const { return unknowns_.empty(); }
  // The part of it whose use never changes a result, only the work (the train's fastest run
  // and closed forms; on graded track the line's segments and the run alone at its journey
  // time): a solve from it is bit-identical to a cold one.
  WarmStart cold() const;

 private:
  friend struct detail::WarmStartAccess;
  std::vector<int> signals_;
  std::vector<BoundKind> bounds_;
  std::vector<double> unknowns_;
  std::vector<detail::BlockShape> shapes_;
  std::vector<double> fastest_times_s_;  // the train's fastest run at each signal
  // The train's closed forms, built once per train rather than once per solve (shared:
  // copying a strategy copies no tables).
  std::shared_ptr<const PhaseIntegrals> integrals_;
  bool brake_exits_ = false;             // solved with blocks that may brake into a signal
  // The blocks' trajectories at the unknowns and the line they were drawn on: a warm solve's
  // first Newton residual on that line redraws only the blocks whose trajectory depends on
  // the windows (shared, as the closed forms).
  std::shared_ptr<const std::vector<detail::BlockTrajectory>> trajectories_;
  Track track_;
  // The storage of the solve that made it, for the next solve from it (no allocation per
  // warm solve; a solve from a copy in use by another solve gets its own).
  std::shared_ptr<detail::SolveWorkspace> workspace_;
  // The factorised Jacobian its last Newton solve converged with, for the next solve's first
  // steps (null where there is none to carry).
  std::shared_ptr<const detail::CarriedJacobian> jacobian_;
  // Graded track (inner/graded_journey.cpp): the line's segments, the train's fastest run, the
  // run alone at the journey time and each pinned round's hold speeds and Jacobian, for the
  // next solve of the same train on the same line (shared and never changed, as the closed
  // forms: solves on several threads may start from one copy).
  std::shared_ptr<const detail::GradedStart> graded_;
};

struct Strategy {
  SolveStatus status = SolveStatus::kNotConverged;
  std::string message;

  double energy = 0.0;                     // J/kg (m^2/s^2)
  std::vector<double> hold_speeds_mps;     // per section; NaN where the block has no hold
  std::vector<double> signal_speeds_mps;   // x_0 .. x_n
  std::vector<double> signal_times_s;      // x_0 .. x_n, absolute
  double brake_speed_mps = 0.0;            // speed where the final brake begins
  std::vector<int> active;                 // signals whose window bound is active
  std::vector<BoundKind> active_bound;     // which bound, parallel to `active`
  // dJ/d(bound) per signal (0 where inactive), and dJ/d(depart), dJ/d(arrive).
  std::vector<double> d_energy_d_earliest;  // size n+1
  std::vector<double> d_energy_d_latest;    // size n+1
  double d_energy_d_depart = 0.0;
  double d_energy_d_arrive = 0.0;
  std::vector<Block> blocks;
  std::vector<Phase> phases;
  Violation violation;  // meaningful when status == kInfeasible

  int newton_iterations = 0;
  int active_set_iterations = 0;
  WarmStart warm_start;

  bool ok() const { return status == SolveStatus::kOptimal; }
  // Blocks with no hold phase (power-coast, coast-power or a single arc).
  int blocks_without_hold() const;
  std::string short_report() const;
};

namespace detail {
// `old` emptied for a new result: every field its default, the vectors cleared but their
// storage kept (SingleTrainSolver::resolve writes the new strategy into the old one's).
// Its warm start is left to the caller (the solve reads it).
Strategy cleared_keeping_storage(Strategy&& old);
}  // namespace detail

}  // namespace ttsep
