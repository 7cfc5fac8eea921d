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
#include "outer/algorithm_registry.hpp"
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

// Per train: name, departure, journey, energy and (a fleet) strategy; two trains keep theirs
// under "leader" and "follower" only (the JSON of long lines stays one copy of each).
nlohmann::json trains_json(const outer::SeparationProblem& problem, const outer::SearchSummary& r, bool ok) {
  nlohmann::json trains = nlohmann::json::array();
  for (int i = 0; i < problem.n_trains(); ++i) {
    const outer::FleetTrain& t = problem.fleet().trains[static_cast<std::size_t>(i)];
    const bool have = ok && static_cast<std::size_t>(i) < r.best.trains.size();
    nlohmann::json j = {{"name", t.name},
                        {"depart", json_number(t.depart_s)},
                        {"journey_time", json_number(t.journey_s)},
                        {"energy", have ? json_number(r.best.trains[static_cast<std::size_t>(i)].energy) : nlohmann::json(nullptr)},
                        {"alone_energy", problem.alone(i).ok() ? json_number(problem.alone(i).energy) : nlohmann::json(nullptr)}};
    if (t.train.mass_kg > 0.0) {  // the whole train's energy (docs/real-lines.md)
      j["energy_kwh"] = have && r.best.trains[static_cast<std::size_t>(i)].ok()
                            ? json_number(t.train.energy_kwh(r.best.trains[static_cast<std::size_t>(i)].energy))
                            : nlohmann::json(nullptr);
    }
    if (problem.n_trains() != 2) {
      j["strategy"] = have ? strategy_to_json(r.best.trains[static_cast<std::size_t>(i)]) : nlohmann::json(nullptr);
    }
    trains.push_back(std::move(j));
  }
  return trains;
}

// Per pair: its two trains, appointed times s_0..s_{n+1} and dJ/ds_j of each free time j.
nlohmann::json pairs_json(const outer::SeparationProblem& problem, const outer::SearchSummary& r, bool ok) {
  nlohmann::json pairs = nlohmann::json::array();
  const outer::Timetable& tt = problem.timetable();
  const std::vector<std::vector<double>> s = tt.split_pairs(r.s);
  for (int p = 0; p < tt.n_pairs(); ++p) {
    nlohmann::json gradient = nlohmann::json::array();
    nlohmann::json free = nlohmann::json::array();
    if (ok) {
      for (int j = 2; j <= tt.n_sections() - 1; ++j) {
        const std::size_t i = static_cast<std::size_t>(tt.free_index(p, j));
        gradient.push_back(json_number(r.best.gradient[i]));
        free.push_back(j);
      }
    }
    pairs.push_back({{"leading", problem.fleet().trains[static_cast<std::size_t>(p)].name},
                     {"following", problem.fleet().trains[static_cast<std::size_t>(p) + 1].name},
                     {"s", ok ? nlohmann::json(s[static_cast<std::size_t>(p)]) : nlohmann::json(nullptr)},
                     {"free_signals", ok ? free : nlohmann::json(nullptr)},
                     {"gradient", ok ? gradient : nlohmann::json(nullptr)}});
  }
  return pairs;
}

// A fleet's appointed times per pair and a strategy table per train.
void print_fleet(std::ostream& out, const outer::SeparationProblem& problem, const outer::SearchSummary& r) {
  const outer::Timetable& tt = problem.timetable();
  const int n = tt.n_sections();
  const std::vector<std::vector<double>> s = tt.split_pairs(r.s);
  const auto& trains = problem.fleet().trains;
  out << "\noptimal appointed times per pair (s_0, s_1, s_n, s_{n+1} fixed by the scenario):\n";
  for (int p = 0; p < tt.n_pairs(); ++p) {
    const std::string& a = trains[static_cast<std::size_t>(p)].name;
    const std::string& b = trains[static_cast<std::size_t>(p) + 1].name;
    out << "pair " << p << ": '" << a << "' ahead of '" << b << "'\n";
    for (int j = 0; j <= n + 1; ++j) {
      std::string role = j == 0 ? a + " departs" : j == 1 ? b + " departs (fixed)"
                       : j == n ? a + " arrives (fixed)" : j == n + 1 ? b + " arrives (fixed)"
                                : a + " passes x_" + std::to_string(j) + " by / " + b + " passes x_" +
                                      std::to_string(j - 1) + " from";
      std::string grad;
      if (j >= 2 && j <= n - 1) {
        grad = fmt("   dJ/ds = %+.3g", r.best.gradient[static_cast<std::size_t>(tt.free_index(p, j))]);
      }
      char head[64];
      std::snprintf(head, sizeof head, "  s_%-2d = %12.4f s  ", j, s[static_cast<std::size_t>(p)][static_cast<std::size_t>(j)]);
      out << head << role << grad << "\n";
    }
  }
  out << "\n";
  for (int i = 0; i < problem.n_trains(); ++i) {
    print_strategy_table(out, trains[static_cast<std::size_t>(i)].name, problem.fleet().track, tt.windows(i, r.s),
                         r.best.trains[static_cast<std::size_t>(i)], &trains[static_cast<std::size_t>(i)].train);
    out << "\n";
  }
  out << fmt("total energy: %.9f J/kg (", r.best.total_energy);
  std::vector<const Train*> models;
  std::vector<const Strategy*> strategies;
  for (int i = 0; i < problem.n_trains(); ++i) {
    out << (i ? ", " : "") << trains[static_cast<std::size_t>(i)].name
        << fmt(" %.6f", r.best.trains[static_cast<std::size_t>(i)].energy);
    models.push_back(&trains[static_cast<std::size_t>(i)].train);
    strategies.push_back(&r.best.trains[static_cast<std::size_t>(i)]);
  }
  out << ")" << kwh_text(models, strategies) << "\n";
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

  options.scenario = sc.name;
  // --threads bounds the evaluation's pool too (it solves the trains of one timetable at once):
  // `--threads 1` runs on one thread.
  const outer::SeparationProblem problem(fleet_of(sc), options.inner, options.bound_margin_s, args.threads);
  const bool two = sc.n_trains() == 2;
  // Comparisons: the scenario's timetable and each train alone (the lower bound of J).
  const bool alone_ok = problem.alone_ok();
  const double alone = alone_ok ? problem.alone_energy() : 0.0;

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
  // The whole trains' energies in kWh where every train has a mass (docs/real-lines.md).
  std::vector<const Train*> fleet_trains;
  std::vector<const Strategy*> best_strategies;
  bool all_have_mass = true;
  for (std::size_t i = 0; i < sc.trains.size(); ++i) {
    fleet_trains.push_back(&sc.trains[i].train);
    all_have_mass = all_have_mass && sc.trains[i].train.mass_kg > 0.0;
    if (ok && i < r.best.trains.size()) best_strategies.push_back(&r.best.trains[i]);
  }

  std::optional<outer::SeparationEvaluation> reference;
  if (sc.pair_times) reference = problem.evaluate_full(problem.timetable().join_pairs(*sc.pair_times));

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
    // Two trains: s, leader, follower as always; every run: trains and pairs.
    j["s"] = ok && two ? nlohmann::json(r.s) : nlohmann::json(nullptr);
    j["total_energy"] = ok ? json_number(r.best.total_energy) : nlohmann::json(nullptr);
    j["leader"] = ok && two ? strategy_to_json(r.best.leader) : nlohmann::json(nullptr);
    j["follower"] = ok && two ? strategy_to_json(r.best.follower) : nlohmann::json(nullptr);
    if (ok && two) {
      add_energy_kwh(j["leader"], sc.leader, r.best.leader);
      add_energy_kwh(j["follower"], sc.follower, r.best.follower);
    }
    if (ok) {
      add_total_energy_kwh(j, fleet_trains, best_strategies);
    } else if (all_have_mass) {
      j["total_energy_kwh"] = nullptr;
    }
    j["trains"] = trains_json(problem, r, ok);
    j["pairs"] = pairs_json(problem, r, ok);
    j["evaluations"] = r.evaluations;
    j["wall_seconds"] = json_number(r.wall_s);
    j["kkt_residual"] = ok && r.certificate.computed ? json_number(r.certificate.kkt_residual)
                                                      : nlohmann::json(nullptr);
    j["certificate"] = certificate_json(r.certificate);
    j["gradient"] = ok ? nlohmann::json(r.best.gradient) : nlohmann::json(nullptr);
    j["unconstrained_energy"] = alone_ok ? json_number(alone) : nlohmann::json(nullptr);
    if (reference) {
      j["reference"] = {{"times", two ? nlohmann::json(*sc.times) : nlohmann::json(*sc.pair_times)},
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

  if (two) {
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
    print_strategy_table(out, "leader", sc.track, problem.timetable().windows(0, r.s), r.best.leader, &sc.leader);
    out << "\n";
    print_strategy_table(out, "follower", sc.track, problem.timetable().windows(1, r.s), r.best.follower,
                         &sc.follower);
    out << "\n";
    out << fmt("total energy: %.9f J/kg", r.best.total_energy)
        << fmt(" (leader %.6f", r.best.leader_energy) << fmt(", follower %.6f)", r.best.follower_energy)
        << kwh_text(fleet_trains, best_strategies) << "\n";
  } else {
    print_fleet(out, problem, r);
  }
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

outer::FleetLine fleet_of(const Scenario& sc) {
  outer::FleetLine fleet;
  fleet.track = sc.track;
  fleet.trains = sc.trains;
  fleet.reference_pair_times_s = sc.pair_times;
  return fleet;
}

int run_optimize(const OptimizeArgs& args, std::ostream& out, std::ostream& err) {
  return run_guarded([&] { return optimize(args, out, err); }, err);
}

}  // namespace ttsep::app
