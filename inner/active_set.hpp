#pragma once
// Internal to the inner solver: the active-set iteration. From the single journey (or a warm
// start) it releases the pin with the most wrongly signed multiplier, or else pins the most
// violated windows, until every window is met and every multiplier has its sign; the result
// is the strategy of the final chain.

#include <memory>
#include <string>
#include <vector>

#include "inner/pinned_chain.hpp"

namespace ttsep::detail {

// Reads and writes the private state of a WarmStart (strategy.hpp).
struct WarmStartAccess {
  // trajectories: those of st's blocks (moved from).
  static WarmStart make(const PinnedChain& st, const std::vector<double>& fastest_times_s,
                        bool brake_exits, std::shared_ptr<const PhaseIntegrals> integrals,
                        const Track& track, std::vector<BlockTrajectory>&& trajectories,
                        std::shared_ptr<SolveWorkspace> workspace,
                        std::shared_ptr<const CarriedJacobian> jacobian);
  // The same, written into `w` (its vectors' storage reused).
  static void make_into(WarmStart& w, const PinnedChain& st, const std::vector<double>& fastest_times_s,
                        bool brake_exits, std::shared_ptr<const PhaseIntegrals> integrals,
                        const Track& track, std::vector<BlockTrajectory>&& trajectories,
                        std::shared_ptr<SolveWorkspace> workspace,
                        std::shared_ptr<const CarriedJacobian> jacobian);
  // The storage of the solve that made it (null for an empty warm start).
  static std::shared_ptr<SolveWorkspace> workspace(const WarmStart& start) { return start.workspace_; }
  // Whether the warm start was made for this train (its closed forms and fastest run are
  // this train's).
  static bool of_train(const WarmStart& start, const Train& train) {
    return start.integrals_ && start.integrals_->train() == train;
  }
  // The closed forms of `train`: the warm start's where they are this train's.
  static std::shared_ptr<const PhaseIntegrals> integrals(const WarmStart& start, const Train& train);
  // Only the fastest run (train and track) and the storage, for a cold solve of the same train.
  static WarmStart fastest_only(const WarmStart& start);
  static bool brake_exits(const WarmStart& start) { return start.brake_exits_; }
  static const std::vector<double>& fastest_times_s(const WarmStart& start) {
    return start.fastest_times_s_;
  }
  // The chain of the warm start with the pins' times of `windows`; false when its active
  // set does not fit them.
  static bool chain(const WarmStart& start, const TimeWindows& windows, int n_sections,
                    PinnedChain& st);
  // The warm start's trajectories handed to ctx's next Newton solve, the one of the chain
  // that chain() made, where they were drawn for this train and line.
  static void prime_newton(const WarmStart& start, ChainContext& ctx, const PinnedChain& st);
  // Graded track's part (inner/graded_journey.cpp; null: none).
  static const std::shared_ptr<const GradedStart>& graded(const WarmStart& start) { return start.graded_; }
  static void set_graded(WarmStart& start, std::shared_ptr<const GradedStart> graded) {
    start.graded_ = std::move(graded);
  }
};

Strategy failed(SolveStatus status, std::string message);

// One pass of the active-set iteration, blocks braking into a signal or not (brake_exits),
// from `start` (an empty one: from the single journey). Its input is valid. An optimal
// result takes over the storage of *storage where given, and its warm start is written
// into *recycle where given (which may be `start`: it is not read after that).
Strategy solve_active_set(const SingleTrainSolver::Options& options, const Train& train,
                          const Track& track, const TimeWindows& windows, const WarmStart& start,
                          bool brake_exits, Strategy* storage = nullptr,
                          WarmStart* recycle = nullptr);

// The equality problem: the pins imposed, all other windows ignored. Its input is valid.
Strategy solve_pinned(const SingleTrainSolver::Options& options, const Train& train,
                      const Track& track, const TimeWindows& windows, const std::vector<Pin>& pins);

}  // namespace ttsep::detail
