#pragma once
// A scenario: the track, two trains ([leader]/[follower]) or a fleet ([[train]], docs/fleet.md),
// their journey times and (optionally) the appointed times s_0..s_{n+1} of docs/theory.md §4.1
// (a fleet: of every pair). Read from TOML; see README.md for the
// format. Every error is a ScenarioError whose message names the source, the field and the value.

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "inner/time_windows.hpp"
#include "inner/track.hpp"
#include "inner/train.hpp"
#include "outer/fleet.hpp"

namespace ttsep::app {

class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One train of a fleet ([[train]], or the [leader]/[follower] shorthand named so): the search's
// own FleetTrain, so that a scenario's trains become the fleet without a field-by-field copy.
using ScenarioTrain = outer::FleetTrain;

struct Scenario {
  std::string name;
  Track track;
  // Every train in running order (always filled; [leader]/[follower] gives two).
  std::vector<ScenarioTrain> trains;
  bool fleet_syntax = false;  // written as [[train]]
  // A fleet's appointed times ([times] pairs): pair p's s^p_0 .. s^p_{n+1} (docs/fleet.md §1).
  // For two trains pair_times = {times}.
  std::optional<std::vector<std::vector<double>>> pair_times;
  // Two trains (the first departing at 0): the same as trains[0], trains[1] and pair 0.
  Train leader, follower;
  double leader_journey_s = 0.0;    // T_1: the leader departs at t = 0 and arrives at s_n = T_1
  double follower_depart_s = 0.0;   // s_1
  double follower_journey_s = 0.0;  // T_2: the follower arrives at s_{n+1} = s_1 + T_2
  std::optional<std::vector<double>> times;  // s_0 .. s_{n+1} (size n+2)

  int n_sections() const { return track.n_sections(); }
  int n_trains() const { return static_cast<int>(trains.size()); }
  // The two-train fields above describe the scenario (two trains, the first departing at 0).
  bool two_train() const { return n_trains() == 2 && trains[0].depart_s == 0.0; }
  double follower_arrive_s() const { return follower_depart_s + follower_journey_s; }
};

// The seed scenario (docs/theory.md §7) as TOML text; default_scenario() parses it.
std::string_view default_scenario_toml();
Scenario default_scenario();

// Parses a scenario from TOML text. `source` names the text in error messages (a file path).
Scenario parse_scenario(std::string_view toml_text, const std::string& source = "<scenario>");
// Reads and parses a scenario file; a missing or unreadable file is a ScenarioError too.
Scenario load_scenario(const std::string& path);

// Checks appointed times s against the scenario: n+2 finite entries, strictly increasing,
// s_0 = 0, s_1 = follower depart, s_n = leader journey time, s_{n+1} = follower arrival
// (to 1e-9 s). `field` names s in messages ("times.s" or "--times").
void validate_times(const Scenario& scenario, const std::vector<double>& s,
                    const std::string& field = "times.s");

// The same for a fleet's pair p (s^p_0 = depart of train p, s^p_1 = depart of train p + 1, s^p_n
// and s^p_{n+1} their arrivals). `field` names the pair's array ("times.pairs[1]").
void validate_pair_times(const Scenario& scenario, int pair, const std::vector<double>& s,
                         const std::string& field);

// Parses "a,b,c" (the --times option) into numbers; throws ScenarioError naming the bad item.
std::vector<double> parse_times_list(const std::string& text);

// The trains' time windows. With appointed times: the two-train timetable's (outer/timetable.hpp;
// the leader's latest times s_j, the follower's earliest s_{j+1}). Without (times == nullopt):
// each train alone,
// TimeWindows::unconstrained(n, 0, T_1) and (n, s_1, s_1 + T_2).
TimeWindows leader_windows(const Scenario& scenario, const std::optional<std::vector<double>>& times);
TimeWindows follower_windows(const Scenario& scenario,
                             const std::optional<std::vector<double>>& times);

// Shortest round-trip text of a number ("-3", "84000", "0.00675", "nan"), for messages.
std::string format_number(double value);

}  // namespace ttsep::app
