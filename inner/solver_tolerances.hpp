#pragma once
// Internal to the inner solver: every threshold of the engine, named, with its meaning and
// unit. (The user-facing ones, such as the Newton residual tolerance, are in
// SingleTrainSolver::Options.) "Relative" means relative to max(1, the quantity named), so
// that each stays meaningful for quantities of either order.

namespace ttsep::detail {

struct SolverTolerances {
  // --- the block model (block_model.cpp, block_shapes.cpp) ---
  // A coast ends below its costate line's zero (calls for a brake) when lambda v - mu is
  // below -this * max(1, mu) [W/kg, relative]: rounding of a line that crosses zero exactly
  // at the end signal (a zero-price block after it) must not count.
  double line_below_zero_rel = 1e-9;
  // Above this fraction of the top speed the gap v_top - v of a speed that is an unknown is
  // taken from its coordinate xi (ln gap = ln v_top - xi), not from the rounded v [-].
  double exact_gap_above_top_fraction = 0.75;
  // A power arc's costate carries its line's rounding amplified by P / (P - phi(u)); where
  // that factor exceeds 1 / this, continuity is measured against it [-].
  double continuity_amplification_cap = 2e-3;

  // --- the Newton iteration (newton.cpp) ---
  // Systems up to this many unknowns are factorised dense (full pivoting), larger ones by
  // banded sparse LU [unknowns].
  int dense_lu_max_unknowns = 48;
  int max_backtracks = 40;              // step halvings of one line search
  double sufficient_decrease = 1e-4;    // Armijo constant on the max-norm of the residual [-]
  double chord_max_ratio = 0.1;         // keep the Jacobian while steps contract this much [-]
  // An iteration stalls when it takes the residual down by less than this fraction; this
  // many stalled iterations in a row end the run as failed (otherwise it would spend up to
  // max_backtracks trajectories per iteration to its budget without moving) [-, iterations].
  double stall_decrease = 1e-6;
  int max_stalled_iterations = 10;
  // The difference quotient (where the exact Jacobian cannot serve): step = this times
  // max(|z|, a floor); the floor is difference_sigma_floor for a sigma and, for a speed's
  // xi, 1e3 |xi| within [1e-12, 1] (a crawl's xi ~ v / v_top: the step shrinks with it) [-].
  double difference_step_rel = 1e-7;
  double difference_sigma_floor = 1e-3;

  // --- work budgets (pinned_chain.cpp) ---
  // Newton iterations allowed per section (plus kBudgetSections): solved instances use at
  // most ~60 per section; a failing one must not cost a search seconds.
  int newton_budget_per_section_cold = 400;
  // A warm start that needs more than a typical cold solve (~50) has gone astray: the cold
  // path is cheaper then.
  int newton_budget_per_section_warm = 10;
  int newton_budget_extra_sections = 40;
  int batch_newton_iterations = 20;      // a batch of pins converges in ~10 or not at all
  int warm_continuation_iterations = 20;  // continuation budget of a pin from a warm start
  int cold_continuation_iterations = 60;  // ... and from a cold one, before the shape pairs
  int max_continuation_steps = 200;
  double min_continuation_step = 1e-7;    // fraction of the pin's move [-]
  double shape_switch_below_step = 1e-2;  // steps this small try a change of shape [-]
  int max_settle_attempts = 12;
  // The failed Newton runs a solve remembers, to answer a repeat without running it
  // (ChainContext::failed_runs): at most this many doubles of starts and ends (8 MB), enough
  // for thousands of runs at 256 sections [doubles].
  long failed_runs_max_doubles = 1L << 20;
  // Where a pin's continuation has no converged start, pairs of shapes are tried at these
  // fractions of the pin's move, and the continuation resumes from the first that holds [-].
  double pair_start_fractions[4] = {1e-3, 0.03, 0.2, 0.6};

  // --- the single journey (single_journey.cpp) ---
  // xi = 34 leaves the speed 15 ulps below the top speed: the block model's limit [-].
  double xi_max = 34.0;
  double crawl_speed_mps = 1e-3;         // the slowest hold speed searched [m/s] ...
  double crawl_speed_top_fraction = 1e-6;  // ... or this fraction of the top speed if less

  // --- Pontryagin checks (pinned_chain.cpp) ---
  double negative_piece_m = 1e-6;        // a piece shorter than -this is a wrong shape [m]
  // A pure block's line may lie above phi by this, relative to max(1, phi) [W/kg].
  double line_above_phi_rel = 1e-12;
  // A wait may last down to -this * max(1, journey time) [s, relative]; a wait shorter than
  // +this is no phase of the output.
  double wait_time_rel = 1e-9;
  // Where the wait and the crawl families meet the crawl's hold speed falls below what
  // Newton resolves: a wait's line up to this above r0 is taken as the wait's [-, of r0].
  double wait_line_above_r0_rel = 1e-9;

  // --- initial guesses (pin_operations.cpp, block_shapes.cpp) ---
  double max_guess_top_fraction = 0.999;   // guessed speeds stay below this * v_top [-]
  double min_guess_top_fraction = 1e-3;    // ... and above this * v_top [-]
  // A zero-price block entered continuously starts a hair inside its family (z_w = 1 - this):
  // at z_w = 1 it is a pure coast, where the zero-price variants meet [-].
  double zero_price_entry_offset = 1e-9;
  // The slowest brake speed a zero-price final block's late run is searched down to, as a
  // fraction of its entry speed [-].
  double min_brake_speed_fraction = 1e-9;
  double secant_start_sigma = 1e-3;        // how far a restarted cut starts from tangent [-]
  double secant_switch_sigma = 1e-6;       // ... and one entered continuously [-]
  // Two hold speeds are one when they differ by less than this, relative [-].
  double same_speed_rel = 1e-9;
  double distinct_speed_rel = 1e-12;

  // --- feasibility (active_set.cpp) ---
  // The journey time may fall short of the fastest run's by this * max(1, fastest time)
  // (rounding of the fastest run) [s, relative].
  double journey_slack_rel = 1e-9;
};

}  // namespace ttsep::detail
