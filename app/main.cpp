// ttsep: energy-optimal timetable of two trains sharing a track. Command-line front end only;
// the commands live in app/commands.cpp.

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <string>

#include "app/commands.hpp"

int main(int argc, char** argv) {
  using namespace ttsep::app;
  try {
    CLI::App app{"ttsep: energy-optimal driving of two trains separated by signals on a level track",
                 "ttsep"};
    app.require_subcommand(1);

    SolveArgs solve_args;
    std::string scenario, times, profile_csv;
    CLI::App* solve = app.add_subcommand(
        "solve", "Solve both trains of a scenario (default: the embedded seed example)");
    solve->add_option("scenario", scenario, "Scenario TOML file (omit for the embedded default)");
    solve->add_option("--times", times,
                      "Appointed times s_0,...,s_{n+1} in seconds; overrides the scenario's [times]");
    solve->add_flag("--json", solve_args.json, "Print one JSON object instead of tables");
    solve->add_option("--profile-csv", profile_csv,
                      "Write the sampled speed/time profile of both trains to this CSV file");

    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      if (e.get_exit_code() == 0) return app.exit(e);  // --help
      std::cerr << "ttsep: error: " << e.what() << "\n"
                << "Run 'ttsep --help' or 'ttsep solve --help' for usage.\n";
      return kExitBadInput;
    }

    if (solve->parsed()) {
      if (solve->count("scenario")) solve_args.scenario_path = scenario;
      if (solve->count("--times")) solve_args.times = times;
      if (solve->count("--profile-csv")) solve_args.profile_csv = profile_csv;
      return run_solve(solve_args, std::cout, std::cerr);
    }
    std::cerr << "ttsep: error: no command given\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "ttsep: internal error: " << e.what() << "\n";
    return kExitInternal;
  } catch (...) {
    std::cerr << "ttsep: internal error: unknown exception\n";
    return kExitInternal;
  }
}
