#pragma once
// `ttsep import ttobench`: a scenario file from a TTOBench track and train (or two trains)
// (docs/real-lines.md, "Importing TTOBench"). The data's units become the scenario's keys
// (app/train_input.hpp); the scenario reader then makes them per unit effective mass, as for any
// other file, and the written file is read back before it is written, so an import never leaves
// a file that `ttsep solve` refuses.

#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "app/train_input.hpp"
#include "inner/track.hpp"
#include "inner/train.hpp"

namespace ttsep::app {

// How the quadratic Davis coefficient of a TTOBench train is read (docs/real-lines.md).
enum class R2Rule {
  kAuto,     // halved when r0, r1 and 2 r2 are the Sauthoff formula's Taylor coefficients
  kAsGiven,  // as the file gives it
  kHalve,    // always halved
};
const char* to_string(R2Rule rule);

struct ImportArgs {
  std::string format = "ttobench";
  std::string track_path, train_path;
  std::optional<std::string> follower_train_path;  // none: the leader's train
  std::optional<std::string> signals;              // "x1,x2,...": inner signals, m from the leg start
  std::optional<double> block_length_m;            // or: ceil(L / M) equal sections
  std::optional<int> from_stop, to_stop;           // the leg (indices into the track's stops)
  std::optional<double> journey_time_s;            // the leader's journey time, or
  std::optional<double> journey_factor;            // a multiple of its fastest run's time
  std::optional<double> follower_depart_s;
  std::optional<double> follower_journey_factor;   // none: the leader's factor, or its journey time
  std::string r2 = "auto";                         // auto, as-given or halve
  std::string out_path;
  std::string command_line;                        // recorded in the file's header
};

// A TTOBench track as its file gives it (positions m, limits km/h, gradients per mille).
struct TtobenchTrack {
  std::string id, version;
  std::vector<double> stops_m;                                // 0 = first < ... < last = length
  std::vector<std::pair<double, double>> gradients_permille;  // [position m, per mille]
  std::vector<std::pair<double, double>> speed_limits_kmh;    // [position m, km/h]
};

// A TTOBench train as scenario keys in absolute units: mass, rho, power_w, max_force_n,
// brake or brake_n, davis_n, max_speed.
struct TtobenchTrain {
  std::string id, version;
  TrainInput input;
  bool r2_halved = false;
  std::string r2_note;  // why r2 was (not) halved, for the file's header
};

// Both throw ScenarioError naming the file, the field and the value (or unit) for data they
// cannot read.
TtobenchTrack read_ttobench_track(const std::string& path);
TtobenchTrain read_ttobench_train(const std::string& path, R2Rule rule);

// The leg from stop `from` to stop `to`, positions re-based to 0 at its start: the profiles' rows
// inside it, the row in force at the start moved to 0; speed limits in km/h.
struct Leg {
  double length_m = 0.0;
  std::vector<std::pair<double, double>> gradients_permille, speed_limits_kmh;
};
Leg leg_of(const TtobenchTrack& track, int from, int to);

// The Track of a leg with signals x_0 = 0 < x_1 < ... < x_n = length (the model's units).
Track track_of(const Leg& leg, const std::vector<double>& signals_m);

// The fastest run's time of `train` on `track` (gradients, limits, force limit and maximum speed
// included), the bound that --journey-factor multiplies: the one place where the import calls
// inner/fastest_run.hpp. A train that cannot run the leg (it stalls uphill, cannot start or
// cannot hold a limit downhill) is a ScenarioError naming `who` and why.
double fastest_journey_s(const Train& train, const Track& track, const std::string& who = "train");

// The scenario's TOML text (validated by parse_scenario). Throws ScenarioError for bad input.
std::string import_ttobench(const ImportArgs& args);

// Writes args.out_path and a summary on `out`; returns an ExitCode (commands.hpp).
int run_import(const ImportArgs& args, std::ostream& out, std::ostream& err);

}  // namespace ttsep::app
