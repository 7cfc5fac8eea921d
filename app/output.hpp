#pragma once
// Output formats of a solved (or unsolved) train: JSON, a human-readable table and a sampled
// speed/time profile as CSV.

#include <nlohmann/json.hpp>

#include <ostream>
#include <string>
#include <vector>

#include "inner/strategy.hpp"
#include "inner/time_windows.hpp"
#include "inner/track.hpp"
#include "inner/train.hpp"

namespace ttsep::app {

// A number, or null when it is not finite (JSON has no NaN/inf).
nlohmann::json json_number(double value);

// The JSON object of one train's strategy:
//   feasible (status == kOptimal), status, message,
//   energy (null unless feasible), hold_speeds (per section, null where there is no hold),
//   signal_speeds (x_1..x_{n-1}), brake_speed (null unless feasible), times (x_0..x_n, absolute),
//   active (signal indices), active_bounds (to_string(BoundKind)),
//   sensitivities {earliest[n+1], latest[n+1], depart, arrive} (null unless feasible),
//   phases [{kind, x_start, x_end, v_start, v_end, t_start, t_end, energy}],
//   blocks [{first_section, last_section, lambda, mu, has_hold, hold_speed, hold_length}],
//   newton_iterations, active_set_iterations,
//   and, only when status == kInfeasible, violation {signal, bound, seconds}.
nlohmann::json strategy_to_json(const Strategy& strategy);

// Whole-train energies (docs/real-lines.md): where a train's mass is given, its strategy object
// gets "energy_kwh" (Train::energy_kwh of its J per kg of effective mass; null unless feasible).
// Without a mass nothing is added, so a per-unit-mass scenario's output is unchanged.
void add_energy_kwh(nlohmann::json& object, const Train& train, const Strategy& strategy);
// "total_energy_kwh", the sum over `trains`, when every one has a mass (null unless all are
// solved); otherwise nothing.
void add_total_energy_kwh(nlohmann::json& object, const std::vector<const Train*>& trains,
                          const std::vector<const Strategy*>& strategies);
// " = 123.456 kWh" for tables when every train has a mass and is solved, "" otherwise.
std::string kwh_text(const std::vector<const Train*>& trains, const std::vector<const Strategy*>& strategies);

// A fixed-width table, one row per signal j = 0..n:
//   j, x [km], window, t [s], v [m/s], hold speed of section j (x_{j-1}, x_j), active marker, dJ/ds.
// Preceded by a status line (with the message and violation when the train is not solved).
// With `train` given and a mass in it, the status line gives the whole train's energy in kWh too.
void print_strategy_table(std::ostream& out, const std::string& title, const Track& track,
                          const TimeWindows& windows, const Strategy& strategy,
                          const Train* train = nullptr);

// Profile CSV: header "train,phase,kind,x_m,v_mps,t_s", then `samples` points per phase.
// Power, coast and brake phases are sampled evenly in speed between v_start and v_end, with x and
// t from PhaseIntegrals (e.g. power(v_start, v)); hold phases evenly in x.
void write_profile_csv_header(std::ostream& out);
void write_profile_csv_rows(std::ostream& out, const std::string& train_name, const Train& train,
                            const Strategy& strategy, int samples = 20);

}  // namespace ttsep::app
