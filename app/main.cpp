// ttsep: energy-optimal timetable of two trains sharing a track. Command-line front end only;
// the commands live in app/commands.cpp.

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "app/campaign_command.hpp"
#include "app/commands.hpp"
#include "app/import_command.hpp"
#include "app/optimize_command.hpp"
#include "app/reference_command.hpp"

namespace {

const CLI::App* find_command(const CLI::App& app, const std::string& name) {
  for (const CLI::App* sub : app.get_subcommands({})) {
    if (sub->get_name() == name) return sub;
  }
  return nullptr;
}

// After a usage error: where the usage of the command the user ran is described.
std::string usage_hint(const CLI::App& app) {
  for (const CLI::App* sub : app.get_subcommands({})) {
    if (sub->parsed() && sub->get_name() != "help") {
      return "Run 'ttsep " + sub->get_name() + " --help' for its usage.";
    }
  }
  return "Run 'ttsep --help' for usage, or 'ttsep help COMMAND' for a command's.";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ttsep::app;
  try {
    CLI::App app{"ttsep: energy-optimal driving of two trains separated by signals on a level track",
                 "ttsep"};
    app.require_subcommand(1);
    // The version is CMake's project(VERSION), passed as a compile definition (app/CMakeLists.txt).
    app.set_version_flag("--version", std::string("ttsep ") + TTSEP_VERSION);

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

    OptimizeArgs opt_args;
    std::string opt_scenario, lcm_url;
    CLI::App* optimize = app.add_subcommand(
        "optimize", "Find the energy-optimal appointed times s_2..s_{n-1} (default: the seed example)");
    optimize->add_option("scenario", opt_scenario, "Scenario TOML file (omit for the embedded default)");
    optimize->add_option("--strategy", opt_args.strategy,
                         "Search strategy: cobyla, sbplx, bobyqa, neldermead, praxis, direct-l, crs2, "
                         "slsqp, mma, lbfgs, coordinate (compass search without NLopt: the baseline)")
        ->capture_default_str();
    optimize->add_option("--starts", opt_args.starts, "Number of starts (multi-start)")->capture_default_str();
    optimize->add_option("--threads", opt_args.threads, "Worker threads (0: all cores)")->capture_default_str();
    optimize->add_option("--max-evals", opt_args.max_evals, "Evaluations per start")->capture_default_str();
    optimize->add_option("--max-time", opt_args.max_time_s, "Seconds per start")->capture_default_str();
    optimize->add_option("--xtol-rel", opt_args.xtol_rel, "Relative tolerance on the times")
        ->capture_default_str();
    optimize->add_flag("--json", opt_args.json, "Print one JSON object instead of tables");
    optimize->add_option("--lcm-url", lcm_url, "LCM URL for progress messages (default: LCM's default)");
    optimize->add_option("--lcm-every", opt_args.lcm_every,
                         "Publish every N-th evaluation (0: rate-limited + every new best)")
        ->capture_default_str();
    optimize->add_flag("--no-lcm", opt_args.no_lcm, "Do not broadcast progress over LCM");
    optimize->add_flag("--quiet", opt_args.quiet, "No progress line on stderr");
    optimize->add_option("--progress-after", opt_args.progress_after_s,
                         "Show progress on stderr once the run takes longer than S seconds")
        ->capture_default_str();

    ReferenceArgs ref_args;
    std::string ref_scenario;
    CLI::App* reference = app.add_subcommand(
        "reference", "Solve the whole two-train problem by direct transcription with IPOPT "
                     "(an independent check of optimize)");
    reference->add_option("scenario", ref_scenario, "Scenario TOML file (omit for the embedded default)");
    reference->add_option("--points-per-km", ref_args.points_per_km, "Mesh intervals per km")
        ->capture_default_str();
    reference->add_option("--hessian", ref_args.hessian, "exact or limited-memory")->capture_default_str();
    reference->add_option("--max-iterations", ref_args.max_iterations, "IPOPT iteration limit")
        ->capture_default_str();
    reference->add_option("--tolerance", ref_args.tolerance, "IPOPT tol")->capture_default_str();
    reference->add_option("--print-level", ref_args.print_level, "IPOPT print_level (0: silent)")
        ->capture_default_str();
    reference->add_flag("--json", ref_args.json, "Print one JSON object instead of tables");
    reference->add_flag("--uniform-mesh", ref_args.uniform_mesh,
                        "Do not grade the mesh at both ends (to show what grading buys)");
    reference->add_flag("--no-mesh-sequencing", ref_args.no_mesh_sequencing,
                        "Solve on the requested mesh only, from the built-in starting point");
    std::string ref_times;
    reference->add_option("--times", ref_times,
                          "Appointed times s_0,...,s_{n+1}: solve each train at them (as solve)");
    std::string ref_profile_csv;
    reference->add_option("--profile-csv", ref_profile_csv,
                          "Write both trains' mesh nodes (x, v, t, traction, brake) to this CSV file");
    CampaignArgs camp_args;
    std::string camp_out, camp_shard, camp_lcm_url;
    CLI::App* campaign = app.add_subcommand(
        "campaign", "Run a campaign: the jobs of a spec (scenarios x sweeps x strategies x starts)");
    campaign->add_option("spec", camp_args.spec_path, "Campaign spec TOML file")->required();
    campaign->add_option("--threads", camp_args.threads, "Worker threads (0: all cores)")->capture_default_str();
    campaign->add_option("--out", camp_out, "Output folder (default: results/<spec name>)");
    campaign->add_option("--shard", camp_shard,
                         "Run only the I-th of N slices (1-based I/N), or 'slurm': the slice of this Slurm "
                         "array task (SLURM_ARRAY_TASK_ID of SLURM_ARRAY_TASK_COUNT)");
    campaign->add_flag("--resume", camp_args.resume, "Keep the finished jobs in the output folder, run the rest");
    campaign->add_option("--lcm-url", camp_lcm_url, "LCM URL for campaign status (default: LCM's default)");
    campaign->add_flag("--no-lcm", camp_args.no_lcm, "Do not broadcast campaign status over LCM");
    campaign->add_flag("--no-plots", camp_args.no_plots,
                       "Write no plots/ (for shards: merge draws them from all the jobs)");

    std::string merge_out;
    std::vector<std::string> merge_dirs;
    CLI::App* merge = app.add_subcommand(
        "merge", "Join the output folders of a campaign's shards into OUT (as one machine would write it): "
                 "ttsep merge --out OUT DIR... (or ttsep merge OUT DIR...)");
    merge->add_option("--out", merge_out, "Output folder (without --out: the first folder given)");
    merge->add_option("dirs", merge_dirs, "[OUT] DIR...: the shard output folders")->required();

    ImportArgs imp_args;
    std::string imp_follower_train, imp_signals;
    double imp_block = 0.0, imp_journey = 0.0, imp_factor = 0.0, imp_depart = 0.0, imp_follower_factor = 0.0;
    int imp_from = 0, imp_to = 0;
    CLI::App* import = app.add_subcommand(
        "import", "Write a scenario from a data set's track and train(s): ttsep import ttobench --track T.json "
                  "--train R.json (--signals X1,... | --block-length M) (--journey-time S | --journey-factor F) --out S.toml");
    import->add_option("format", imp_args.format, "The data set: ttobench (TTOBench JSON, data/ttobench/)")->required();
    import->add_option("--track", imp_args.track_path, "TTOBench track JSON file")->required();
    import->add_option("--train", imp_args.train_path, "TTOBench train JSON file (the leader; the follower too unless --follower-train)")
        ->required();
    import->add_option("--follower-train", imp_follower_train, "TTOBench train JSON file of the follower");
    import->add_option("--signals", imp_signals, "Inner signals x_1,...,x_{n-1} in m from the leg's start");
    import->add_option("--block-length", imp_block, "Or: ceil(L / M) equal sections of at most M metres");
    import->add_option("--from-stop", imp_from, "The leg's first stop (index into the track's stops; default 0)");
    import->add_option("--to-stop", imp_to, "The leg's last stop (default: the last)");
    import->add_option("--journey-time", imp_journey, "The leader's journey time, s");
    import->add_option("--journey-factor", imp_factor, "Or: that multiple (> 1) of the leader's fastest run");
    import->add_option("--follower-depart", imp_depart,
                       "The follower's departure s_1, s (default: twice the leader's time for the longest section at "
                       "its average speed, rounded up to a second)");
    import->add_option("--follower-journey-factor", imp_follower_factor,
                       "The follower's journey as a multiple of its fastest run (default: --journey-factor, or the "
                       "leader's journey time)");
    import->add_option("--r2", imp_args.r2, "The Davis r2 of the data: auto (halved where it is the Sauthoff "
                                            "formula's second derivative), as-given or halve")
        ->capture_default_str();
    import->add_option("--out", imp_args.out_path, "The scenario TOML file to write")->required();

    std::string help_topic;
    CLI::App* help = app.add_subcommand("help", "Show the usage of ttsep or of one COMMAND");
    help->add_option("command", help_topic, "The command to describe (omit for the overview)");

    try {
      app.parse(argc, argv);
    } catch (const CLI::CallForVersion& e) {
      std::cout << e.what() << "\n";  // CLI11 2.1 prints it without the newline
      return kExitOk;
    } catch (const CLI::ParseError& e) {
      if (e.get_exit_code() == 0) return app.exit(e);  // --help
      std::cerr << "ttsep: error: " << e.what() << "\n" << usage_hint(app) << "\n";
      return kExitBadInput;
    }

    if (help->parsed()) {
      if (help_topic.empty()) {
        // app.help() would describe the selected subcommand, `help` itself.
        std::cout << app.get_formatter()->make_help(&app, app.get_name(), CLI::AppFormatMode::Normal);
        return kExitOk;
      }
      const CLI::App* topic = find_command(app, help_topic);
      if (!topic) {
        std::cerr << "ttsep: error: help: unknown command '" << help_topic << "'\n"
                  << usage_hint(app) << "\n";
        return kExitBadInput;
      }
      std::cout << topic->help(app.get_name());
      return kExitOk;
    }

    if (solve->parsed()) {
      if (solve->count("scenario")) solve_args.scenario_path = scenario;
      if (solve->count("--times")) solve_args.times = times;
      if (solve->count("--profile-csv")) solve_args.profile_csv = profile_csv;
      return run_solve(solve_args, std::cout, std::cerr);
    }
    if (optimize->parsed()) {
      if (optimize->count("scenario")) opt_args.scenario_path = opt_scenario;
      if (optimize->count("--lcm-url")) opt_args.lcm_url = lcm_url;
      return run_optimize(opt_args, std::cout, std::cerr);
    }
    if (reference->parsed()) {
      if (reference->count("scenario")) ref_args.scenario_path = ref_scenario;
      if (reference->count("--profile-csv")) ref_args.profile_csv = ref_profile_csv;
      if (reference->count("--times")) ref_args.times = ref_times;
      return run_reference(ref_args, std::cout, std::cerr);
    }
    if (import->parsed()) {
      if (import->count("--follower-train")) imp_args.follower_train_path = imp_follower_train;
      if (import->count("--signals")) imp_args.signals = imp_signals;
      if (import->count("--block-length")) imp_args.block_length_m = imp_block;
      if (import->count("--from-stop")) imp_args.from_stop = imp_from;
      if (import->count("--to-stop")) imp_args.to_stop = imp_to;
      if (import->count("--journey-time")) imp_args.journey_time_s = imp_journey;
      if (import->count("--journey-factor")) imp_args.journey_factor = imp_factor;
      if (import->count("--follower-depart")) imp_args.follower_depart_s = imp_depart;
      if (import->count("--follower-journey-factor")) imp_args.follower_journey_factor = imp_follower_factor;
      imp_args.command_line = "ttsep";
      for (int i = 1; i < argc; ++i) imp_args.command_line += std::string(" ") + argv[i];
      return run_import(imp_args, std::cout, std::cerr);
    }
    if (campaign->parsed()) {
      if (campaign->count("--out")) camp_args.out_dir = camp_out;
      if (campaign->count("--shard")) camp_args.shard = camp_shard;
      if (campaign->count("--lcm-url")) camp_args.lcm_url = camp_lcm_url;
      return run_campaign_command(camp_args, std::cout, std::cerr);
    }
    if (merge->parsed()) {
      if (!merge->count("--out")) {  // the positional form: merge OUT DIR...
        merge_out = merge_dirs.front();
        merge_dirs.erase(merge_dirs.begin());
      }
      return run_merge_command(merge_out, merge_dirs, std::cout, std::cerr);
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
