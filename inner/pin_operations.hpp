#pragma once
// Internal to the inner solver: the operations that change a chain's pins and keep it
// solved: a pin added (split of a block, with continuation in its time and changes of
// shape where it stalls), several pins added at once, a pin removed (blocks merged), a
// chain rebuilt from the single journey, and a chain settled (shapes changed until
// Pontryagin's conditions hold). Each leaves the chain unchanged when it fails.

#include <initializer_list>
#include <string>
#include <vector>

#include "inner/pinned_chain.hpp"

namespace ttsep::detail {

// How far the adds of one pin got before they gave up: the state the continuations in its
// time reached furthest (a failure's mechanism, named in the solve's message; no answer
// depends on it).
struct AddStall {
  int signal = -1;      // the pin being added (-1: none recorded)
  BoundKind bound = BoundKind::kLatest;
  double theta = -1.0;  // furthest fraction of the move from the natural time (-1: none)
  int pos = 0;          // the block before the pin in `shapes`
  std::vector<Pin> pins;  // the chain's pins there, the new one included
  std::vector<BlockShape> shapes;
  double sigma_after = 0.0;  // sigma of the block after the pin there
  // "pin 3E, furthest 0.9993 of the move: tangent 2E tangent 3E* peak, sigma after -523"
  std::string describe() const;
};

class PinOperations {
 public:
  explicit PinOperations(ChainContext& ctx) : ctx_(ctx) {}

  // The adds of `pin` from here on record how far they got (stall()).
  void watch(const Pin& pin) {
    stall_ = AddStall{};
    stall_.signal = pin.signal;
    stall_.bound = pin.bound;
  }
  const AddStall& stall() const { return stall_; }

  // Splits the block holding signal `pin.signal`, moving its time from the current
  // trajectory's to the pinned one by continuation when one step is too far.
  // pair_starts: where all else fails, also try every pair of shapes at fractions of the
  // move as the continuation's start (the active-set loop's last resort, after a rebuild:
  // tried earlier, the chain it reaches can lead the loop into a state it cannot leave), and
  // last the continuation from split_on_final_brake.
  bool add_pin(PinnedChain& st, const Pin& pin, bool pair_starts = false);
  // Pins in different blocks split from the evaluated trajectory `ev` of st and solved in
  // one Newton solve, as add_pin's first guess does for one.
  bool add_pins_at_once(PinnedChain& st, const Evaluated& ev, std::vector<Pin> pins);
  // Where `pin` cannot be added to st's pins, another pin may have to go first: with the new
  // pin the old one's equality problem can be infeasible although the windows are not (an
  // earliest time at x_i held exactly, where the train must pass x_i later to meet the new
  // pin and the arrival). Tries releasing each pin, the nearest first, then adding `pin`; the
  // loop re-adds a released window that is violated.
  bool exchange_pin(PinnedChain& st, const Pin& pin);
  // Merges the blocks on both sides of pin i; rebuilds from the single journey if that
  // does not converge and allow_rebuild.
  bool remove_pin(PinnedChain& st, int i, bool allow_rebuild = true);
  // Rebuilds a chain with the given pins from the single journey, one pin at a time.
  bool build(PinnedChain& st, const std::vector<Pin>& pins);
  // Newton, then Pontryagin checks; a block whose shape is wrong restarts in another shape.
  // ev receives the evaluation of the settled chain.
  bool settle(PinnedChain& st, Evaluated& ev);
  // The final zero-price block of st as the run that passes its signals earliest (coast,
  // brake to rest at x_n, wait).
  bool wait_late_at_end(PinnedChain& st);

 private:
  // The chain with `pin` inserted into block pos, its time moved to `target_s` (see .cpp).
  PinnedChain split_guess(const PinnedChain& st, int pos, const Pin& pin, double t_nat,
                          double v_nat, double xi_nat, double target_s,
                          BlockShape force0 = BlockShape::kTangent,
                          BlockShape force1 = BlockShape::kTangent, bool force = false) const;
  // Whether the block after a new `pin` in block pos of st has at least the time of the
  // quickest run without traction from speed v_mps at the pin's signal (a predictor: where
  // that block is final or followed by a zero-price one, it is usually at zero price).
  bool tail_without_traction(const PinnedChain& st, int pos, const Pin& pin, double v_mps) const;
  // The split at the natural time of a final block whose final brake holds the pin's signal
  // (into `good`): the first half brakes into the signal, the second brakes on to rest
  // (kWaitEnd below zero, no wait). Brake exits only; false where it does not converge.
  bool split_on_final_brake(const PinnedChain& st, int pos, const Pin& pin, double t_nat,
                            double v_nat, double xi_nat, PinnedChain& good);
  // Where a continuation stalls: one of the given blocks changed to another shape,
  // continuously from `good`.
  bool switch_shape(PinnedChain& trial, const PinnedChain& good, std::initializer_list<int> blocks);

  ChainContext& ctx_;
  AddStall stall_;
};

}  // namespace ttsep::detail
