#include "app/optimize_command.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>

#include "app/commands.hpp"
#include "app/output.hpp"
#include "app/scenario.hpp"
#include "outer/outer_search.hpp"
#include "outer/progress_sink.hpp"
#include "outer/strategy_registry.hpp"
#include "outer/terminal_progress_sink.hpp"
#ifdef TTSEP_HAVE_LCM
#include "outer/lcm_progress_sink.hpp"
#endif

namespace ttsep::app {

namespace {

std::string fmt(const char* format, double value) {
  char buffer[128];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}


nlohmann::json certificate_json(const outer::Certificate& c) {
  if (!c.computed) return nullptr;
  return {{"kkt_residual", json_number(c.kkt_residual)},
          {"kkt_residual_rel", json_number(c.kkt_residual_rel)},
          {"kkt_components", c.kkt_components},
          {"probes", c.probes},
          {"probes_skipped", c.probes_skipped},
          {"probe_worst_change", json_number(c.probe_worst_change)},
          {"kinks", c.kinks},
          {"at_floor", c.at_floor},
          {"probe_ok", c.probe_ok}};
}

// Which start won, and how each start ended (multi-start runs).
void print_starts(std::ostream& out, const outer::SearchSummary& r) {
  out << "best start: " << r.best_start << " of " << r.starts.size() << " (starts 0.."
      << r.starts.size() - 1 << ")";
  if (r.message.find("polished by") != std::string::npos) out << ", then polished";
  out << "\n  start  feasible   J [J/kg]            evaluations  result\n";
  for (const outer::StartResult& s : r.starts) {
    char line[160];
    std::snprintf(line, sizeof line, "  %5d  %-8s  %-18s  %11d  %s%s\n", s.start_index,
                  s.feasible ? "yes" : "no", s.feasible ? fmt("%.9f", s.total_energy).c_str() : "-",
                  s.evaluations, s.nlopt_result.c_str(), s.start_index == r.best_start ? "  <- best" : "");
    out << line;
  }
}

int optimize(const OptimizeArgs& args, std::ostream& out, std::ostream& err) {
  const Scenario sc = args.scenario_path ? load_scenario(*args.scenario_path) : default_scenario();

  outer::OuterSearchOptions options;
  options.strategy = args.strategy;
  options.starts = args.starts;
  options.threads = args.threads;
  options.max_evals = args.max_evals;
  options.max_time_s = args.max_time_s;
  options.xtol_rel = args.xtol_rel;
  if (std::string e = options.validate(); !e.empty()) {
    throw ScenarioError(with_flag_name(e, {{"strategy", "--strategy"},
                                           {"starts", "--starts"},
                                           {"threads", "--threads"},
                                           {"max_evals", "--max-evals"},
                                           {"max_time_s", "--max-time"},
                                           {"xtol_rel", "--xtol-rel"}}));
  }
  if (args.lcm_every < 0) {
    throw ScenarioError("--lcm-every = " + std::to_string(args.lcm_every) + ": must be >= 0");
  }

  const outer::SeparationProblem problem(line_of(sc), options.inner, options.bound_margin_s);
  // Comparisons: the scenario's timetable and each train alone (the lower bound of J).
  const bool alone_ok = problem.leader_alone().ok() && problem.follower_alone().ok();
  const double alone = alone_ok ? problem.leader_alone().energy + problem.follower_alone().energy : 0.0;

  outer::TerminalProgressOptions to;
  to.after_s = args.progress_after_s;
  to.tty = args.tty.value_or(::isatty(STDERR_FILENO) == 1);
  to.has_bound = alone_ok;
  to.bound_total_energy = alone;
  if (std::string e = to.validate(); !e.empty()) {
    throw ScenarioError(with_flag_name(e, {{"after_s", "--progress-after"}}));
  }
  std::optional<outer::TerminalProgressSink> terminal;
  if (!args.quiet) terminal.emplace(to, err);

  std::unique_ptr<outer::ProgressSink> sink;
#ifdef TTSEP_HAVE_LCM
  outer::LcmProgressSink* lcm_sink = nullptr;
  if (!args.no_lcm) {
    outer::LcmProgressOptions lo;
    lo.url = args.lcm_url.value_or("");
    lo.every_n = args.lcm_every;
    lo.scenario = sc.name;
    // LCM's default URL failing is the machine's business (a warning); a URL the user gave
    // that cannot be opened is a bad option.
    auto s = std::make_unique<outer::LcmProgressSink>(lo, args.lcm_url ? nullptr : &err);
    if (args.lcm_url && !s->good()) {
      throw ScenarioError("--lcm-url = '" + *args.lcm_url + "': LCM cannot open it");
    }
    lcm_sink = s.get();
    sink = std::move(s);
  }
#else
  if (!args.no_lcm) err << "ttsep: not broadcasting progress: built without LCM\n";
#endif

  outer::FanOutProgressSink sinks;
  sinks.add(sink.get());
  if (terminal) sinks.add(&*terminal);
  const outer::SearchSummary r = outer::run_outer_search(problem, options, sinks.empty() ? nullptr : &sinks);
  const bool ok = outer::usable(r.status);

  std::optional<outer::SeparationEvaluation> reference;
  if (sc.times) reference = problem.evaluate_full(*sc.times);

  double publish_s = 0.0;
  long long published = 0;
  bool broadcasting = false;
#ifdef TTSEP_HAVE_LCM
  if (lcm_sink) {
    const outer::LcmPublishStats st = lcm_sink->stats();
    publish_s = st.publish_s;
    published = st.progress_published + st.results_published;
    broadcasting = lcm_sink->good();
  }
#endif

  if (!ok) err << "ttsep: optimize: " << outer::to_string(r.status) << ": " << r.message << "\n";

  if (args.json) {
    nlohmann::json j;
    j["scenario"] = sc.name;
    j["strategy"] = r.strategy;
    j["status"] = outer::to_string(r.status);
    j["message"] = r.message;
    j["run_id"] = r.run_id;
    j["s"] = ok ? nlohmann::json(r.s) : nlohmann::json(nullptr);
    j["total_energy"] = ok ? json_number(r.best.total_energy) : nlohmann::json(nullptr);
    j["leader"] = ok ? strategy_to_json(r.best.leader) : nlohmann::json(nullptr);
    j["follower"] = ok ? strategy_to_json(r.best.follower) : nlohmann::json(nullptr);
    j["evaluations"] = r.evaluations;
    j["wall_seconds"] = json_number(r.wall_s);
    j["kkt_residual"] = ok && r.certificate.computed ? json_number(r.certificate.kkt_residual)
                                                      : nlohmann::json(nullptr);
    j["certificate"] = certificate_json(r.certificate);
    j["gradient"] = ok ? nlohmann::json(r.best.gradient) : nlohmann::json(nullptr);
    j["unconstrained_energy"] = alone_ok ? json_number(alone) : nlohmann::json(nullptr);
    if (reference) {
      j["reference"] = {{"times", *sc.times},
                        {"feasible", reference->feasible},
                        {"total_energy", reference->feasible ? json_number(reference->total_energy)
                                                             : nlohmann::json(nullptr)}};
    } else {
      j["reference"] = nullptr;
    }
    nlohmann::json starts = nlohmann::json::array();
    for (const outer::StartResult& s : r.starts) {
      starts.push_back({{"start", s.start_index},
                        {"feasible", s.feasible},
                        {"total_energy", s.feasible ? json_number(s.total_energy) : nlohmann::json(nullptr)},
                        {"evaluations", s.evaluations},
                        {"nlopt_result", s.nlopt_result},
                        {"wall_seconds", json_number(s.wall_s)}});
    }
    j["starts"] = starts;
    j["best_start"] = r.best_start;
    j["threads"] = r.threads_used;
    j["lcm"] = {{"broadcasting", broadcasting},
                {"messages", published},
                {"publish_seconds", json_number(publish_s)}};
    out << j.dump(2) << "\n";
    return ok ? kExitOk : kExitNotSolved;
  }

  out << "ttsep optimize: scenario '" << sc.name << "', strategy " << r.strategy << " ("
      << r.starts.size() << " start" << (r.starts.size() == 1 ? "" : "s") << ", " << r.threads_used
      << " thread" << (r.threads_used == 1 ? "" : "s") << ")\n";
  out << "status: " << outer::to_string(r.status);
  if (!r.message.empty()) out << " (" << r.message << ")";
  out << fmt(", %.0f evaluations", static_cast<double>(r.evaluations))
      << fmt(" in %.4f s\n", r.wall_s);
  if (!ok) return kExitNotSolved;
  if (r.starts.size() > 1) print_starts(out, r);

  out << "\noptimal appointed times (s_0, s_1, s_n, s_{n+1} fixed by the scenario):\n";
  const int n = sc.n_sections();
  for (int j = 0; j <= n + 1; ++j) {
    std::string role = j == 0 ? "leader departs" : j == 1 ? "follower departs (fixed)"
                     : j == n ? "leader arrives (fixed)" : j == n + 1 ? "follower arrives (fixed)"
                              : "leader passes x_" + std::to_string(j) + " by / follower passes x_" +
                                    std::to_string(j - 1) + " from";
    std::string grad;
    if (j >= 2 && j <= n - 1) grad = fmt("   dJ/ds = %+.3g", r.best.gradient[static_cast<std::size_t>(j - 2)]);
    char head[64];
    std::snprintf(head, sizeof head, "  s_%-2d = %12.4f s  ", j, r.s[static_cast<std::size_t>(j)]);
    out << head << role << grad << "\n";
  }
  out << "\n";
  print_strategy_table(out, "leader", sc.track, TimeWindows::leader(std::vector<double>(r.s.begin(), r.s.end() - 1)),
                       r.best.leader);
  out << "\n";
  print_strategy_table(out, "follower", sc.track, TimeWindows::follower(r.s), r.best.follower);
  out << "\n";
  out << fmt("total energy: %.9f J/kg", r.best.total_energy)
      << fmt(" (leader %.6f", r.best.leader_energy) << fmt(", follower %.6f)\n", r.best.follower_energy);
  if (reference) {
    if (reference->feasible) {
      const double saved = reference->total_energy - r.best.total_energy;
      out << fmt("  vs the scenario's [times]: %.6f J/kg", reference->total_energy)
          << fmt(", saved %.6f J/kg", saved)
          << fmt(" (%.3f %%)\n", 100.0 * saved / reference->total_energy);
    } else {
      out << "  vs the scenario's [times]: that timetable is infeasible (" << reference->message << ")\n";
    }
  }
  if (alone_ok) {
    out << fmt("  vs each train alone (lower bound): %.6f J/kg", alone)
        << fmt(", the separation costs %.6f J/kg", r.best.total_energy - alone)
        << fmt(" (%.3f %%)\n", 100.0 * (r.best.total_energy - alone) / alone);
  }
  out << r.certificate.short_report() << "\n";
  if (broadcasting) {
    out << "LCM: " << published << " messages"
        << fmt(", %.3g s publishing", publish_s)
        << fmt(" (%.2f %% of the run)\n", r.wall_s > 0.0 ? 100.0 * publish_s / r.wall_s : 0.0);
  }
  return kExitOk;
}

}  // namespace

outer::TwoTrainLine line_of(const Scenario& sc) {
  outer::TwoTrainLine line;
  line.track = sc.track;
  line.leader = sc.leader;
  line.follower = sc.follower;
  line.leader_journey_s = sc.leader_journey_s;
  line.follower_depart_s = sc.follower_depart_s;
  line.follower_journey_s = sc.follower_journey_s;
  line.reference_times_s = sc.times;
  return line;
}

int run_optimize(const OptimizeArgs& args, std::ostream& out, std::ostream& err) {
  return run_guarded([&] { return optimize(args, out, err); }, err);
}

}  // namespace ttsep::app
