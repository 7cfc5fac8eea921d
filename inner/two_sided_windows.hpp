#pragma once
// Two-sided windows (a middle train of a fleet, docs/fleet.md §3): a latest time at x_i
// followed by an earliest time at x_j > x_i on the way to an arrival at x_n. An earliest time
// close to the arrival forces a least speed at x_j, and the full-power curve into that speed
// bounds the running time from x_i (docs/inner-solver.md). Level track only (the power and
// brake arcs of PhaseIntegrals); used by the inner solver's check (inner/active_set.cpp) and
// by the outer ranges (outer/separation_problem.cpp).

#include "inner/phase_integrals.hpp"
#include "inner/track.hpp"

namespace ttsep {

// The least time from speed v_mps to rest over length_m: full power, then full brake (or a
// brake at once where even that only just stops in time). Infinity where the train cannot stop.
double quickest_to_rest_s(const PhaseIntegrals& pi, double v_mps, double length_m);

// The least speed at a point rest_m before the end that still reaches it at rest within
// left_s (0: none, the train may pass at rest and still arrive in time; also 0 where not even
// the fastest speed there would do, which the fastest run's checks refuse).
double least_speed_to_rest_mps(const PhaseIntegrals& pi, double rest_m, double left_s);

// The longest time over stretch_m that still ends at speed v_mps: the full-power curve into
// v_mps. Infinity where that curve starts from rest inside the stretch (the train may stop
// and wait there).
double longest_run_into_speed_s(const PhaseIntegrals& pi, double stretch_m, double v_mps);

// A train arriving at x_n at arrive_s that passes x_j no earlier than earliest_s: the least
// time at which it may pass x_i (i < j): earliest_s minus the longest run into the forced
// speed; -infinity where no bound. Increasing in earliest_s where finite.
double least_latest_after_earliest_s(const PhaseIntegrals& pi, const Track& track, double arrive_s,
                                     int i, int j, double earliest_s);

// Its inverse: the greatest earliest time at x_j that a latest time latest_s at x_i allows
// (least_latest_after_earliest_s(..., result) <= latest_s up to root precision); +infinity
// where every earliest time the fastest run allows does. A bracketed root (TOMS 748) in the
// forced speed.
double greatest_earliest_before_latest_s(const PhaseIntegrals& pi, const Track& track,
                                         double arrive_s, int i, int j, double latest_s);

}  // namespace ttsep
