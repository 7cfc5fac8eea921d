#pragma once
#include <cstdint>
// Internal to the inner solver: one solve's chain of blocks under a set of pins (time
// constraints imposed as equalities), and what the engine's parts share about it: the
// Newton solve of its unknowns, its evaluation (signal times and speeds) and the check of
// Pontryagin's conditions block by block.

#include <atomic>
#include <boost/math/tools/roots.hpp>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "inner/block_model.hpp"
#include "inner/newton.hpp"
#include "inner/single_train_solver.hpp"

namespace ttsep::detail {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A root of f in [lo, hi]; NaN (never an exception) when they do not bracket one, so that a
// degenerate trial point fails like any other instead of escaping the solver. (A template:
// Boost copies the function at every step, a std::function would allocate each time.)
template <class F>
double toms748(const F& f, double lo, double hi) {
  std::uintmax_t iters = 200;
  boost::math::tools::eps_tolerance<double> tol(52);
  try {
    auto r = boost::math::tools::toms748_solve([&f](double x) { return f(x); }, lo, hi, tol, iters);
    return 0.5 * (r.first + r.second);
  } catch (const std::exception&) {
    return kNaN;
  }
}

// A constraint imposed as an equality: signal j passed at exactly `time_s`.
struct Pin {
  int signal;
  BoundKind bound;
  double time_s;
};
void sort_by_signal(std::vector<Pin>& pins);

// An iterate of the active-set loop: the pins (sorted by signal), and the Newton unknowns
// and shapes of their blocks (one more block than pins).
struct PinnedChain {
  std::vector<Pin> pins;
  Unknowns z;
  std::vector<BlockShape> shapes;
  int n_blocks() const { return static_cast<int>(shapes.size()); }
};

// Signal times and speeds of the trajectory of a converged chain.
struct Evaluated {
  std::vector<BlockTrajectory> blocks;
  std::vector<double> t, v;     // at each signal
  std::vector<double> log_gap;  // ln of the true gap to the top speed at each, where known
  std::vector<Phase> phases;
  // ln of the true gaps to the top speed at each phase's ends where known (power arcs
  // of speeds that are unknowns): locate() needs them within e^-37 of the top speed.
  std::vector<std::pair<double, double>> log_gaps;
  double energy = 0.0;
};

// The chain of the last Newton solve that converged, with its blocks' trajectories:
// evaluate() and valid() right after it reuse them (within one solve a trajectory is a
// function of the pins, unknowns and shapes alone) instead of drawing every block again.
struct ConvergedChain {
  std::vector<Pin> pins;
  Unknowns z;
  std::vector<BlockShape> shapes;
  std::vector<BlockTrajectory> trajectories;
  bool set = false;
};

// Storage that outlives one solve: its warm start carries it to the next solve from it, so
// that a chain of warm solves (an outer search) allocates only while its chains grow. Its
// contents never outlive their solve (SolveLease clears what a solve could read before
// writing it); one solve at a time uses it.
struct SolveWorkspace {
  NewtonWorkspace newton;
  ConvergedChain converged;
  // The active-set loop's evaluation, its candidates per block and the specs of its final
  // chain (each written before it is read by every solve).
  Evaluated evaluated;
  std::vector<Pin> per_block;
  std::vector<double> block_worst;
  std::vector<BlockSpec> specs;
  std::atomic<bool> in_use{false};
};

// A solve's hold on a workspace: the given one where no other solve holds it (a solve from
// a copy of the same warm start on another thread gets its own), otherwise a new one.
class SolveLease {
 public:
  explicit SolveLease(std::shared_ptr<SolveWorkspace> shared);
  ~SolveLease() { ws_->in_use.store(false, std::memory_order_release); }
  SolveLease(const SolveLease&) = delete;
  SolveLease& operator=(const SolveLease&) = delete;
  SolveWorkspace& get() const { return *ws_; }
  const std::shared_ptr<SolveWorkspace>& shared() const { return ws_; }

 private:
  std::shared_ptr<SolveWorkspace> ws_;
};

// Result of the Pontryagin check of a chain.
struct Check {
  enum Kind { kValid, kWrongShape, kBroken } kind;  // broken: no shape change can mend it
  int block = -1;                                   // for kWrongShape
};

// What the parts of one solve share: the problem, the tolerances and the work done so far.
class ChainContext {
 public:
  ChainContext(const SingleTrainSolver::Options& options, const SolverTolerances& tol,
               const Train& train, const Track& track, const TimeWindows& windows,
               bool brake_exits, std::shared_ptr<const PhaseIntegrals> integrals,
               std::shared_ptr<SolveWorkspace> workspace = nullptr);

  const SingleTrainSolver::Options& options;
  const SolverTolerances& tol;
  const Train& train;
  const Track& track;
  const TimeWindows& windows;
  const std::shared_ptr<const PhaseIntegrals> integrals_ptr;  // the train's, never null
  const PhaseIntegrals& integrals;
  const bool brake_exits;
  const double v_top;
  const LineScale scale;

  // The fastest run's signal times from the departure (empty: not known to this solve).
  std::vector<double> fastest_times_s;
  // A latest time at the fastest run's time at its signal (within the window tolerance):
  // only full power from rest meets it, and the block before it is the fastest arcs.
  bool on_fastest_bound(const Pin& pin) const;
  // An earliest time at the latest run's time at its signal (a wait at x_0, then the fastest
  // run), within the window tolerance: only the fastest run's rest reaches x_n in time.
  bool on_latest_run_bound(const Pin& pin) const;

  // Work done, and allowed (a warm start has the smaller budget).
  int newton_iterations = 0;
  // Newton runs that failed, by their start: the active-set loop's fallbacks (rebuilds,
  // settles, continuations, exchanges) restart Newton from the very same state again and
  // again on a failing solve (half its runs on the reproducers of issue 13), and a run is a
  // pure function of its start. A repeat is answered from here: its end state, and its
  // iterations counted again, so that the budget and every later step are unchanged.
  struct FailedRun {
    std::uint64_t hash;
    std::vector<Pin> pins;
    std::vector<double> z_in, z_out;
    std::vector<BlockShape> shapes_in, shapes_out;
    int max_iterations;
    int iterations;
  };
  std::vector<FailedRun> failed_runs;
  size_t failed_runs_doubles = 0;  // the memory they hold, capped by tol.failed_runs_max_doubles
  int budget_per_section;
  // Set for a warm start: a pin that neither the direct split nor a short continuation
  // imposes sends the solve to the cold path instead of the long fallbacks.
  bool quick_adds = false;
  // The storage this solve works in: its warm start's where that is free (SolveLease).
  SolveLease lease;
  NewtonWorkspace& newton_workspace;
  ConvergedChain& converged;

  double speed(double xi) const { return speed_of(xi, v_top); }
  double coord(double v) const { return coord_of(v, v_top); }
  double journey_time_s() const { return windows.arrive_s - windows.depart_s; }
  std::vector<BlockSpec> specs_for(const std::vector<Pin>& pins) const;
  // The same into `specs` (its storage reused).
  void specs_for(const std::vector<Pin>& pins, std::vector<BlockSpec>& specs) const;
  BlockModel model_for(const std::vector<Pin>& pins) const {
    return BlockModel(integrals, tol, specs_for(pins), brake_exits);
  }

  // Newton on the chain's unknowns (max_iterations > 0: a tighter budget than the options').
  // budgeted = false: run even where the work budget is spent (one run from an exact guess
  // that a pass tries at most once; PinOperations::wait_late_at_end).
  bool newton(PinnedChain& st, int max_iterations = 0, bool budgeted = true);
  // The trajectory; locating the inactive signals (a root solve each) is skipped when only
  // the blocks are needed.
  Evaluated evaluate(const PinnedChain& st, bool locate_signals = true) const;
  // The same into `ev` (every field written, its vectors' storage reused).
  void evaluate(const PinnedChain& st, bool locate_signals, Evaluated& ev) const;
  // Time and speed where the trajectory passes signal j.
  void locate(Evaluated& ev, int j) const;
  Check check(const PinnedChain& st, const Evaluated& ev) const;
  bool valid(const PinnedChain& st) const { return check(st, evaluate(st, false)).kind == Check::kValid; }
  // Multiplier of pin i: the drop (latest) or rise (earliest) of the price of time across it.
  static double multiplier(const Evaluated& ev, size_t i, BoundKind bound) {
    const double drop = ev.blocks[i].mu.value() - ev.blocks[i + 1].mu.value();
    return bound == BoundKind::kLatest ? drop : -drop;
  }

  // Where phi' equals lambda: the speed at which phi minus the line is least.
  double tangent_point(double lambda) const;
  // The same within the range initial guesses use.
  double clamped_tangent_point(double lambda) const;
  // The pure-shape unknowns of the line lambda v - mu.
  Guess pure_params(double lambda, double mu) const {
    return {lambda / scale.lambda_ref, mu / scale.mu_ref};
  }
  // A tangent block's sigma set to the hold its distance leaves (0 if none), for the given
  // blocks; then the shapes updated.
  void reset_holds(PinnedChain& st, std::initializer_list<int> blocks) const;
  // What a shape's guess for block k of `st` (trajectory bt) may draw on.
  GuessInput guess_input(const PinnedChain& st, const BlockTrajectory& bt, int k) const;
  // Block k of `st` put into `shape` from the catalogue's guess (restart or switch).
  void apply_guess(PinnedChain& st, int k, BlockShape shape, bool restart,
                   const GuessInput& in) const;
};

}  // namespace ttsep::detail
