#pragma once
// `ttsep optimize`: the outer search over the free appointed times s_2..s_{n-1} (outer/), with
// the optimal times, both trains' tables and the energy saved, or one JSON object.

#include <optional>
#include <ostream>
#include <string>

#include "app/scenario.hpp"
#include "outer/separation_problem.hpp"

namespace ttsep::app {

// The outer problem's line (track, both trains, fixed times) of a scenario.
outer::TwoTrainLine line_of(const Scenario& sc);
// Every scenario as a fleet (two trains: named "leader" and "follower", docs/fleet.md).
outer::FleetLine fleet_of(const Scenario& sc);

struct OptimizeArgs {
  std::optional<std::string> scenario_path;  // none: default_scenario()
  std::string strategy = "cobyla";
  int starts = 1;
  int threads = 0;       // 0: all cores (never more than starts)
  int max_evals = 2000;  // per start
  double max_time_s = 60.0;
  double xtol_rel = 1e-9;
  bool json = false;
  std::optional<std::string> lcm_url;  // none: LCM's own default
  bool no_lcm = false;                 // do not broadcast at all
  int lcm_every = 0;                   // 0: rate-limited; N: every N-th evaluation
  bool quiet = false;                  // no progress line on `err`
  double progress_after_s = 1.0;       // progress shows once the run takes longer than this
  std::optional<bool> tty;             // progress as a live line; none: isatty(stderr)
};

// Returns an ExitCode (commands.hpp): 0 with a usable optimum, 1 when the scenario is
// infeasible or the search failed, 2 for bad input (scenario file, options), 3 on a bug.
int run_optimize(const OptimizeArgs& args, std::ostream& out, std::ostream& err);

}  // namespace ttsep::app
