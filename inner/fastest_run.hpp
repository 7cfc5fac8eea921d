#pragma once
// The fastest run of a train from rest at x_0 to rest at x_n: the most traction the train has
// (p = min(P, F v)) wherever it may go faster, a hold at the speed cap min(V(x), v_max) where it
// reaches one, and full brake into every drop of the cap and into x_n. Its time at x is the
// earliest any run that stops at x_n and keeps under the cap can pass x (docs/theory.md §4.3).
//
// On level track with no limits (and no force limit or binding maximum speed) it is the seed's
// full power then full brake, computed by the closed forms as always. On graded or limited lines
// every constant-gradient piece is autonomous, and the arcs are integrated in the speed with the
// pole at the piece's equilibrium speed taken out in closed form (fastest_run.cpp).

#include <string>
#include <vector>

#include "inner/phase_integrals.hpp"
#include "inner/track.hpp"

namespace ttsep {

enum class FastestArcKind {
  kTraction,  // p = min(P, F v): speeds up towards the piece's equilibrium (or slows to it uphill)
  kHold,      // at the speed cap (traction or brake as the gradient needs)
  kBrake,     // full brake Q
};
const char* to_string(FastestArcKind kind);

// One arc of the run, on one piece of constant gradient and constant cap.
struct FastestArc {
  FastestArcKind kind = FastestArcKind::kTraction;
  double x_start_m = 0.0, x_end_m = 0.0;
  double v_start_mps = 0.0, v_end_mps = 0.0;
  double t_start_s = 0.0, t_end_s = 0.0;  // after departure
  double gradient_accel_mps2 = 0.0;       // a = -g gamma / (1000 (1 + rho)) on this arc
  double speed_cap_mps = 0.0;             // min(V(x), v_max) on this arc (+inf: none)
};

enum class FastestRunStatus {
  kOk,
  kInvalidInput,  // the track or train fails validate()
  kInfeasible,    // the train cannot drive the line: it stalls uphill, cannot start, or cannot
                  // keep to a cap (or stop) downhill with its brake
};
const char* to_string(FastestRunStatus status);

struct FastestRun {
  FastestRunStatus status = FastestRunStatus::kOk;
  std::string message;             // why, unless kOk
  double switch_position_m = 0.0;  // where the final brake into x_n begins
  double switch_speed_mps = 0.0;
  std::vector<double> signal_times_s;   // time after departure at each signal x_0..x_n
  std::vector<double> signal_speeds_mps;
  // The whole run, x_0 to x_n, in order. Unless kOk: NaN times and speeds, no arcs.
  std::vector<FastestArc> arcs;

  bool ok() const { return status == FastestRunStatus::kOk; }
  double journey_time_s() const { return signal_times_s.back(); }
};

FastestRun fastest_run(const PhaseIntegrals& integrals, const Track& track);

// True when fastest_run takes the seed's path (level, no limits, no force limit, no maximum
// speed below the top speed): its numbers are then exactly those of before issue 14.
bool fastest_run_is_seed_case(const Train& train, const Track& track);

}  // namespace ttsep
