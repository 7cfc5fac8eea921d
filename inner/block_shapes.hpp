#pragma once
// Internal to the inner solver: the catalogue of block shapes. A block (a stretch between
// consecutive active time constraints, docs/theory.md §2) runs on one costate line
// L(v) = lambda v - mu; its shape says which arcs it is made of and what its two unknowns
// w and sigma mean. Each shape is one row of the table in block_shapes.cpp: its name, where
// in the chain it may stand, its trajectory (with the derivatives of distance, time and line
// by the unknowns, from which the Newton Jacobian is assembled) and its initial guesses.
// Adding a shape is adding a row there (and its enumerator here).

#include <utility>

#include "inner/block_trajectory.hpp"
#include "inner/unknowns.hpp"

namespace ttsep::detail {

// The order here is the order in which the engine tries shapes when one must change.
enum class BlockShape : int {
  kTangent,  // entry arc to w, hold at w (sigma = hold length / block length >= 0), exit arc
  kPure,     // one arc of one type through the whole block; line free: lambda = z_w lambda_ref,
             // mu = z_sigma mu_ref (any line, also slopes steeper than phi' at top speed)
  kPeak,     // power to w (sigma < 0: the lower cut of the line through phi(w)), then coast
  kValley,   // coast to w (the upper cut), then power
  kIdle,     // zero price (L = 0). Final: brakes to z_w u_in, coasts to z_sigma of that, brakes
             // to rest: the timetable gives this stretch more time than any run using traction
             // could want, and any run without traction is then optimal. Inside a zero-price
             // tail (not final): brakes to z_w u_in and coasts into its end signal, z_sigma
             // unused (held at 1), the run leaving the most speed for the pins after it.
  // Timetables that give a train more time than any run without a stop can use (a follower
  // held back hard early on, a leader pushed ahead of time near the end). No extremal without
  // a stop exists there; the infimum over running strategies is a wait at a terminal, which
  // running strategies approach by crawling at a vanishing speed (the tangent family's limit
  // as its hold speed goes to 0, hold time fixed). Only the terminals: waiting anywhere else
  // would first cost the kinetic energy thrown away by stopping.
  kWaitStart,  // first block (not final): waits z_sigma * time at x_0, then one power arc on
               // the line lambda v (mu = 0: time is worth nothing here), lambda = z_w lambda_ref
               // <= r0 so the line stays below phi.
  kWaitEnd,    // final block (not first): mu = 0 and the train comes to rest exactly at x_n,
               // then waits z_sigma * time. z_w > 1: no brake, coast on the line
               // (z_w - 1) r0 v; 0 < z_w <= 1: L = 0, brake to z_w u_in then coast;
               // z_w <= 0: L = z_w r0 v < 0, brake all the way.
  kIdleLate,   // a zero-price block of a tail, not final, that coasts to z_w u_in and then
               // brakes into its end signal: of the runs without traction taking its time
               // the one that arrives slowest (the next blocks may need a low speed, to stop
               // in time at x_n). z_sigma unused, as for kIdle.
  kWaitEndLate,  // final zero-price block (not first) that coasts to z_w u_in, brakes to rest
                 // exactly at x_n and waits z_sigma * time: of the runs without traction the
                 // one that passes every signal of the block earliest (kIdle brakes first).
  kFastest,  // first block (not final) whose latest time at its end signal is the fastest
             // run's: full power from rest (after a wait of z_sigma * time, within the window
             // tolerance of zero), the only run that meets it. Its price of time is unbounded
             // (mu = +inf), so no costate continuity holds at its end: that row fixes the
             // unused z_w instead.
  kFastestTail,  // final block (not first) after an earliest time at the latest run's time at
                 // its signal, past the fastest run's switch to its brake: the fastest run's
                 // brake to rest (then a wait of z_sigma * time, within the window tolerance
                 // of zero), the only run that reaches x_n in time. Unbounded price of time, as
                 // kFastest: the continuity row before it fixes its unused z_w.
  // kPeak with its line fixed by the line's value at the exit instead of the cut depth:
  // L(u_out) = z_sigma mu_ref, lambda = (phi(w) - L(u_out)) / (w - u_out) (not final). Near a
  // latest time just above the fastest run's time at its signal the coast shrinks to nothing
  // and the price of time grows as 1 / its length: kPeak's sigma runs off with it, and the
  // product of sigma and the coast in the continuity row bends Newton's steps to nothing
  // (the fold, docs/inner-solver.md "Robustness"), whereas the exit's line stays of order one
  // and enters that row linearly. Only entered continuously from a kPeak (switch_only).
  kPeakExitLine,
  kCount
};
constexpr int kShapeCount = static_cast<int>(BlockShape::kCount);
const char* to_string(BlockShape shape);

// Where in a chain of blocks a shape may stand.
struct Placement {
  bool first;   // block 0 of several (starts from rest)
  bool middle;  // neither first nor final
  bool final;   // the final block of several (ends at rest at x_n)
  bool alone;   // the only block (rest to rest)
  // Not final, it must be followed by a block on the zero line (may_follow_zero_price).
  bool zero_line_after;
};

// What an initial guess for a block may draw on: the converged state it leaves.
struct GuessInput {
  BlockShape from;                 // the block's current shape
  const BlockTrajectory& traj;     // its trajectory
  double z_w, z_sigma;             // its current unknowns
  double u_in_mps, u_out_mps;      // speeds at its ends (0 at a terminal)
  double w_mps;  // its hold or switch speed, or its line's tangent point (within the guess range)
  double block_time_s;
  bool final;
  const Train& train;
  double v_top_mps;
  const LineScale& scale;
  const SolverTolerances& tol;
};
using Guess = std::pair<double, double>;  // (z_w, z_sigma)

struct ShapeRow {
  BlockShape shape;
  const char* name;  // as the output names it (Block::shape)
  Placement placement;
  bool w_is_speed;             // z_w is a speed (as xi); otherwise a line or a ratio
  bool zero_price;             // lambda = mu = 0 and a continuity row that fixes sigma
  bool may_follow_zero_price;  // may come after a zero-price block (on the zero line)
  bool evolves;                // update_shapes may move it within tangent/peak/valley
  bool has_hold;
  bool unbounded_price;        // mu = +inf (the fastest arcs): its continuity row fixes z_w
  // Entered only by a continuous switch where a continuation stalls, after every other
  // shape's switch failed: never restarted into, nor tried in the pairs of a split.
  bool switch_only;
  enum class Wait { kNone, kFirstPiece, kLastPiece } wait;  // its terminal wait, if any
  // The block's trajectory from the builder's inputs (speeds and unknowns, with derivatives).
  void (*trajectory)(TrajectoryBuilder& tb);
  // Unknowns when the engine restarts a block in this shape after a broken condition, and
  // when it switches a block continuously into it where a continuation stalls. sigma of a
  // tangent guess is replaced by the hold its distance leaves.
  Guess (*restart_guess)(const GuessInput& in);
  Guess (*switch_guess)(const GuessInput& in);
};

const ShapeRow& shape_row(BlockShape shape);
// All rows, in the order of BlockShape.
const ShapeRow* shape_rows_begin();
const ShapeRow* shape_rows_end();

inline bool zero_price(BlockShape s) { return shape_row(s).zero_price; }
inline bool w_is_speed(BlockShape s) { return shape_row(s).w_is_speed; }
inline bool unbounded_price(BlockShape s) { return shape_row(s).unbounded_price; }

// Whether block k of n may take `shape` when the block after it has shape `next` (ignored
// for the final block).
bool shape_fits(BlockShape shape, int k, int n, BlockShape next);

}  // namespace ttsep::detail
