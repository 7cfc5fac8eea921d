#include "inner/forced_run.hpp"

#include <algorithm>
#include <limits>
#include <sstream>

#include "inner/active_set.hpp"

namespace ttsep::detail {

bool forced_run(const PhaseIntegrals& integrals, const Track& track, const TimeWindows& w,
                const FastestRun& fast_times, double tolerance_s, double wait_time_rel,
                Strategy& out) {
  const int n = track.n_sections();
  const auto& tau = fast_times.signal_times_s;
  const double slack = w.arrive_s - w.depart_s - tau[n];
  int last_latest = -1, first_earliest = -1;
  for (int j = 1; j < n; ++j) {
    if (w.has_latest(j) && w.latest_s[j] - (w.depart_s + tau[j]) <= tolerance_s) last_latest = j;
    if (first_earliest < 0 && w.has_earliest(j) &&
        (w.arrive_s - tau[n] + tau[j]) - w.earliest_s[j] <= tolerance_s)
      first_earliest = j;
  }
  if (last_latest < 0 && first_earliest < 0) return false;
  // A latest time met by the fastest run only to within rounding is common (a long journey
  // powers through its first signals as the fastest run does), and the switch below costs a
  // root solve per signal. On level track the fastest run brakes from below the top speed,
  // so it switches no earlier than the brake distance from the top speed before x_n: a
  // forcing latest time before that (and no earliest one) forces nothing, switch or not.
  if (first_earliest < 0 && track.is_level()) {
    const double xn = track.signals_m[n];
    const double brake_max_m = integrals.brake(integrals.top_speed_mps(), 0.0).distance_m;
    // (A metre's margin: the switch is a root, the bound a closed form.)
    if (std::isfinite(brake_max_m) && track.signals_m[last_latest] < xn - brake_max_m - 1.0)
      return false;
  }
  // Only here is the switch needed: a warm start carries the signal times alone.
  const FastestRun fr = fastest_run(integrals, track);
  const bool leader_type = last_latest >= 0 && track.signals_m[last_latest] >= fr.switch_position_m;
  const bool follower_type =
      !leader_type && first_earliest >= 0 && track.signals_m[first_earliest] <= fr.switch_position_m;
  if (!leader_type && !follower_type) return false;
  const int forcing = leader_type ? last_latest : first_earliest;
  const double wait_s = std::max(0.0, slack);
  const double start_s = w.depart_s + (leader_type ? 0.0 : wait_s);
  const double inf = std::numeric_limits<double>::infinity();

  Strategy s;
  s.signal_times_s.resize(n + 1);
  s.signal_speeds_mps = fr.signal_speeds_mps;
  for (int j = 0; j <= n; ++j) s.signal_times_s[j] = start_s + fr.signal_times_s[j];
  s.signal_times_s[0] = w.depart_s;
  s.signal_times_s[n] = w.arrive_s;
  // Every other window must hold on the one run there is.
  Violation worst;
  for (int j = 1; j < n; ++j) {
    const double t = start_s + fr.signal_times_s[j];
    if (w.has_latest(j) && t - w.latest_s[j] > worst.seconds)
      worst = Violation{j, BoundKind::kLatest, t - w.latest_s[j]};
    if (w.has_earliest(j) && w.earliest_s[j] - t > worst.seconds)
      worst = Violation{j, BoundKind::kEarliest, w.earliest_s[j] - t};
  }
  if (worst.seconds > tolerance_s) {
    std::ostringstream msg;
    msg.precision(10);
    msg << "signal " << forcing << " leaves only the " << (leader_type ? "fastest" : "latest")
        << " run, which misses the " << to_string(worst.bound) << " time at signal "
        << worst.signal << " by " << worst.seconds << " s";
    out = failed(SolveStatus::kInfeasible, msg.str());
    out.violation = worst;
    return true;
  }
  const double x0 = track.signals_m[0], xn = track.signals_m[n];
  const double u = fr.switch_speed_mps;
  const double brake_s = integrals.brake(u, 0.0).time_s;
  const double t_switch = start_s + fr.signal_times_s[n] - brake_s;
  // Full power throughout the first arc: its energy is P times its time.
  const double energy = integrals.train().power_w_per_kg * (t_switch - start_s);
  const double wait_floor_s = wait_time_rel * std::max(1.0, w.arrive_s - w.depart_s);
  const bool has_wait = wait_s > wait_floor_s;
  auto wait_phase = [&](double x, double t0) {
    return Phase{PhaseKind::kWait, x, x, 0.0, 0.0, t0, t0 + wait_s, 0.0};
  };
  if (has_wait && follower_type) s.phases.push_back(wait_phase(x0, w.depart_s));
  s.phases.push_back(Phase{PhaseKind::kPower, x0, fr.switch_position_m, 0.0, u, start_s, t_switch, energy});
  s.phases.push_back(Phase{PhaseKind::kBrake, fr.switch_position_m, xn, u, 0.0, t_switch,
                           has_wait && leader_type ? w.arrive_s - wait_s : w.arrive_s, 0.0});
  if (has_wait && leader_type) s.phases.push_back(wait_phase(xn, w.arrive_s - wait_s));

  // Two blocks split at the forcing window: the fastest arcs, whose price of time is
  // unbounded, and the wait, where time is worth nothing (or the fastest arcs again).
  const double kNaNv = std::numeric_limits<double>::quiet_NaN();
  auto block = [&](int first, int last, bool wait) {
    Block b;
    b.first_section = first;
    b.last_section = last;
    b.lambda = wait ? 0.0 : kNaNv;
    b.mu = wait ? 0.0 : inf;
    b.shape = wait ? (leader_type ? "wait_end" : "wait_start") : "fastest";
    b.hold_speed_mps = kNaNv;
    return b;
  };
  s.blocks.push_back(block(0, forcing - 1, has_wait && follower_type));
  s.blocks.push_back(block(forcing, n - 1, has_wait && leader_type));
  s.status = SolveStatus::kOptimal;
  s.message = "optimal";
  s.energy = energy;
  s.hold_speeds_mps.assign(n, kNaNv);
  s.brake_speed_mps = u;
  s.active = {forcing};
  s.active_bound = {leader_type ? BoundKind::kLatest : BoundKind::kEarliest};
  s.signal_times_s[forcing] = leader_type ? w.latest_s[forcing] : w.earliest_s[forcing];
  s.d_energy_d_earliest.assign(n + 1, 0.0);
  s.d_energy_d_latest.assign(n + 1, 0.0);
  // One-sided: any time given back to the forcing window lowers J with unbounded slope.
  (leader_type ? s.d_energy_d_latest : s.d_energy_d_earliest)[forcing] = leader_type ? -inf : inf;
  s.d_energy_d_depart = s.blocks.front().mu;
  s.d_energy_d_arrive = 0.0 - s.blocks.back().mu;  // +0, not -0, where the wait absorbs it
  out = s;
  return true;
}


}  // namespace ttsep::detail
