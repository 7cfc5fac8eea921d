#pragma once
// `ttsep reference`: the IPOPT reference solver (reference/) on a scenario of k trains: every
// train's energy and clearance times t_i(x_j), as tables or one JSON object. Built without IPOPT,
// the command only says so (exit 2).

#include <optional>
#include <ostream>
#include <string>

#include "app/scenario.hpp"
#ifdef TTSEP_HAVE_IPOPT
#include "reference/reference_problem.hpp"
#endif

namespace ttsep::app {

struct ReferenceArgs {
  std::optional<std::string> scenario_path;  // none: default_scenario()
  double points_per_km = 10.0;
  std::string hessian = "exact";  // or "limited-memory"
  int max_iterations = 3000;
  double tolerance = 1e-10;
  int print_level = 0;  // IPOPT's own log on stdout (0: none)
  bool uniform_mesh = false;         // no graded ends (for the convergence study)
  bool no_mesh_sequencing = false;   // cold start on the requested mesh only
  bool json = false;
  std::optional<std::string> profile_csv;  // write every mesh node of every train here
  // Raw "--times s_0,...,s_{n+1}": solve each train at these appointed times (the leader's latest
  // and the follower's earliest times, as `ttsep solve`), to compare with the inner solver.
  std::optional<std::string> times;
};

#ifdef TTSEP_HAVE_IPOPT
// The scenario as the reference solver's own plain problem: every train in running order (two:
// "leader" and "follower"), with the separation t_i(x_j) <= t_{i+1}(x_{j-1}), j = 1..n, for every
// consecutive pair (the scenario's [times] play no part).
reference::ReferenceProblem reference_problem_of(const Scenario& sc);
// ... of a two-train scenario (sc.two_train()), with appointed times s_0..s_{n+1} (validated):
// t_1(x_j) <= s_j for j = 1..n-1 and t_2(x_{j-1}) >= s_j for j = 2..n as time windows.
reference::ReferenceProblem reference_problem_of(const Scenario& sc, const std::vector<double>& s);
#endif

// Returns an ExitCode (commands.hpp): 0 when IPOPT solved it, 1 when it did not (the message
// gives IPOPT's status), 2 for bad input or a build without IPOPT, 3 on a bug.
int run_reference(const ReferenceArgs& args, std::ostream& out, std::ostream& err);
// The same on a scenario in memory (args.scenario_path is not read).
int run_reference(const Scenario& scenario, const ReferenceArgs& args, std::ostream& out,
                  std::ostream& err);

}  // namespace ttsep::app
