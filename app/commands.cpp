#include "app/commands.hpp"

#include <functional>

#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <sstream>

#include "app/output.hpp"
#include "app/scenario.hpp"
#include "inner/single_train_solver.hpp"
#include "inner/time_windows.hpp"
#include "outer/timetable.hpp"

namespace ttsep::app {

namespace {

std::string list_text(const std::vector<double>& values, double scale = 1.0) {
  std::string text;
  for (std::size_t i = 0; i < values.size(); ++i) {
    text += (i ? ", " : "") + format_number(values[i] * scale);
  }
  return text;
}

// Per unit effective mass; the real-train data only where given (the seed's line is unchanged).
std::string train_text(const Train& t) {
  std::string text = "P = " + format_number(t.power_w_per_kg) + " W/kg, Q = " + format_number(t.brake_mps2) +
                     " m/s^2, r(v) = " + format_number(t.r0_mps2) + " + " + format_number(t.r1_per_s) +
                     " v + " + format_number(t.r2_per_m) + " v^2";
  if (std::isfinite(t.force_limit_mps2)) text += ", F = " + format_number(t.force_limit_mps2) + " m/s^2";
  if (std::isfinite(t.max_speed_mps)) text += ", v_max = " + format_number(t.max_speed_mps * 3.6) + " km/h";
  if (t.mass_kg > 0.0) text += ", m = " + format_number(t.mass_kg) + " kg";
  if (t.rotating_mass_factor != 0.0) text += ", rho = " + format_number(t.rotating_mass_factor);
  return text;
}

// " (G gradient rows, L speed-limit rows)" where the track has them.
std::string profile_text(const Track& t) {
  if (t.gradients.empty() && t.speed_limits.empty()) return {};
  return " (" + std::to_string(t.gradients.size()) + " gradient rows, " + std::to_string(t.speed_limits.size()) +
         " speed-limit rows)";
}

void report_unsolved(std::ostream& err, const char* name, const Strategy& s) {
  if (s.ok()) return;
  err << "ttsep: " << name << " not solved (" << to_string(s.status) << ")";
  if (!s.message.empty()) err << ": " << s.message;
  err << "\n";
}

// A fleet (not two trains from 0): each train with its windows from [times] pairs (or alone).
int solve_fleet(const Scenario& sc, const SolveArgs& args, std::ostream& out, std::ostream& err) {
  if (args.times) throw ScenarioError("--times is the two-train form; give a fleet's times as [times] pairs in the scenario");
  if (args.profile_csv) throw ScenarioError("--profile-csv is for two trains; use `ttsep optimize --plots` for a fleet");
  const int n = sc.n_sections(), k = sc.n_trains();
  std::vector<double> depart, arrive;
  for (const ScenarioTrain& t : sc.trains) {
    depart.push_back(t.depart_s);
    arrive.push_back(t.arrive_s());
  }
  const outer::Timetable tt(n, depart, arrive);
  const std::vector<double> all = sc.pair_times ? tt.join_pairs(*sc.pair_times) : std::vector<double>{};
  const SingleTrainSolver solver;
  std::vector<TimeWindows> windows;
  std::vector<Strategy> strategies;
  bool all_ok = true;
  double total = 0.0;
  for (int i = 0; i < k; ++i) {
    const ScenarioTrain& t = sc.trains[static_cast<std::size_t>(i)];
    windows.push_back(sc.pair_times ? tt.windows(i, all) : TimeWindows::unconstrained(n, t.depart_s, t.arrive_s()));
    strategies.push_back(solver.solve(t.train, sc.track, windows.back()));
    report_unsolved(err, t.name.c_str(), strategies.back());
    all_ok = all_ok && strategies.back().ok();
    total += strategies.back().energy;
  }
  std::vector<const Train*> fleet_trains;
  std::vector<const Strategy*> fleet_strategies;
  for (int i = 0; i < k; ++i) {
    fleet_trains.push_back(&sc.trains[static_cast<std::size_t>(i)].train);
    fleet_strategies.push_back(&strategies[static_cast<std::size_t>(i)]);
  }
  std::vector<SeparationReport> separation;
  for (int p = 0; p + 1 < k; ++p) {
    separation.push_back(check_separation(sc.track, strategies[static_cast<std::size_t>(p)],
                                          strategies[static_cast<std::size_t>(p) + 1]));
  }
  const std::string mode = sc.pair_times ? "timetable" : "unconstrained";
  if (args.json) {
    nlohmann::json j;
    j["scenario"] = sc.name;
    j["times"] = sc.pair_times ? nlohmann::json(*sc.pair_times) : nlohmann::json(nullptr);
    nlohmann::json trains = nlohmann::json::array();
    for (int i = 0; i < k; ++i) {
      nlohmann::json t = {{"name", sc.trains[static_cast<std::size_t>(i)].name},
                          {"strategy", strategy_to_json(strategies[static_cast<std::size_t>(i)])}};
      add_energy_kwh(t, sc.trains[static_cast<std::size_t>(i)].train, strategies[static_cast<std::size_t>(i)]);
      trains.push_back(std::move(t));
    }
    j["trains"] = trains;
    nlohmann::json pairs = nlohmann::json::array();
    for (int p = 0; p + 1 < k; ++p) {
      pairs.push_back({{"leading", sc.trains[static_cast<std::size_t>(p)].name},
                       {"following", sc.trains[static_cast<std::size_t>(p) + 1].name},
                       {"separation", separation_to_json(separation[static_cast<std::size_t>(p)], mode)}});
    }
    j["pairs"] = pairs;
    j["total_energy"] = all_ok ? json_number(total) : nlohmann::json(nullptr);
    add_total_energy_kwh(j, fleet_trains, fleet_strategies);
    out << j.dump(2) << "\n";
  } else {
    out << "ttsep solve: scenario '" << sc.name << "', a fleet of " << k << " trains\n";
    out << "track: " << n << " sections, signals at " << list_text(sc.track.signals_m, 1e-3) << " km"
        << profile_text(sc.track) << "\n";
    for (const ScenarioTrain& t : sc.trains) {
      out << t.name << ": " << train_text(t.train) << "; departs " << format_number(t.depart_s) << " s, journey "
          << format_number(t.journey_s) << " s\n";
    }
    out << (sc.pair_times ? "appointed times: [times] pairs\n" : "appointed times: none; each train is solved alone (unconstrained)\n")
        << "\n";
    for (int i = 0; i < k; ++i) {
      print_strategy_table(out, sc.trains[static_cast<std::size_t>(i)].name, sc.track, windows[static_cast<std::size_t>(i)],
                           strategies[static_cast<std::size_t>(i)], &sc.trains[static_cast<std::size_t>(i)].train);
      out << "\n";
    }
    for (int p = 0; p + 1 < k; ++p) {
      const SeparationReport& rep = separation[static_cast<std::size_t>(p)];
      out << "separation '" << sc.trains[static_cast<std::size_t>(p)].name << "' / '"
          << sc.trains[static_cast<std::size_t>(p) + 1].name << "' (" << mode << " runs): "
          << (!rep.checked ? "not checked (a train is not solved)" : rep.ok ? "kept at every signal"
                                                                            : "VIOLATED at " + std::to_string(rep.violations.size()) + " signal(s)")
          << "\n";
    }
    if (all_ok) {
      char line[120];
      std::snprintf(line, sizeof line, "total energy: %.6f J/kg (m^2/s^2)", total);
      out << line << kwh_text(fleet_trains, fleet_strategies) << "\n";
    } else {
      out << "total energy: n/a (a train is not solved)\n";
    }
  }
  return all_ok ? kExitOk : kExitNotSolved;
}

int solve(const SolveArgs& args, std::ostream& out, std::ostream& err) {
  const Scenario sc = args.scenario_path ? load_scenario(*args.scenario_path) : default_scenario();
  if (!sc.two_train()) return solve_fleet(sc, args, out, err);

  std::optional<std::vector<double>> times = sc.times;
  std::string times_source = "scenario [times]";
  if (args.times) {
    std::vector<double> s = parse_times_list(*args.times);
    validate_times(sc, s, "--times");
    times = std::move(s);
    times_source = "--times";
  }

  std::ofstream csv;
  if (args.profile_csv) {
    csv.open(*args.profile_csv);
    if (!csv) throw ScenarioError("cannot write --profile-csv file '" + *args.profile_csv + "'");
  }

  const TimeWindows w1 = leader_windows(sc, times);
  const TimeWindows w2 = follower_windows(sc, times);
  const SingleTrainSolver solver;
  const Strategy leader = solver.solve(sc.leader, sc.track, w1);
  const Strategy follower = solver.solve(sc.follower, sc.track, w2);
  const bool both_ok = leader.ok() && follower.ok();
  const SeparationReport separation = check_separation(sc.track, leader, follower);
  const std::string mode = times ? "timetable" : "unconstrained";

  report_unsolved(err, "leader", leader);
  report_unsolved(err, "follower", follower);

  if (args.json) {
    nlohmann::json j;
    j["scenario"] = sc.name;
    j["times"] = times ? nlohmann::json(*times) : nlohmann::json(nullptr);
    j["leader"] = strategy_to_json(leader);
    add_energy_kwh(j["leader"], sc.leader, leader);
    j["follower"] = strategy_to_json(follower);
    add_energy_kwh(j["follower"], sc.follower, follower);
    j["total_energy"] = both_ok ? json_number(leader.energy + follower.energy)
                                : nlohmann::json(nullptr);
    add_total_energy_kwh(j, {&sc.leader, &sc.follower}, {&leader, &follower});
    j["separation"] = separation_to_json(separation, mode);
    out << j.dump(2) << "\n";
  } else {
    out << "ttsep solve: scenario '" << sc.name << "'\n";
    out << "track: " << sc.n_sections() << " sections, signals at "
        << list_text(sc.track.signals_m, 1e-3) << " km" << profile_text(sc.track) << "\n";
    out << "leader:   " << train_text(sc.leader) << "; departs 0 s, journey "
        << format_number(sc.leader_journey_s) << " s\n";
    out << "follower: " << train_text(sc.follower) << "; departs "
        << format_number(sc.follower_depart_s) << " s, journey "
        << format_number(sc.follower_journey_s) << " s\n";
    if (times) {
      out << "appointed times s_0..s_{n+1} (" << times_source << "): " << list_text(*times)
          << " s\n";
    } else {
      out << "appointed times: none; each train is solved alone (unconstrained)\n";
    }
    out << "\n";
    print_strategy_table(out, "leader", sc.track, w1, leader, &sc.leader);
    out << "\n";
    print_strategy_table(out, "follower", sc.track, w2, follower, &sc.follower);
    out << "\n";

    out << "separation (" << mode << " runs): ";
    if (!separation.checked) {
      out << "not checked (a train is not solved)\n";
    } else if (separation.ok) {
      out << "kept at every signal (t1(x_j) <= t2(x_{j-1}), j = 1.." << sc.n_sections() << ")\n";
    } else {
      out << "VIOLATED at " << separation.violations.size() << " signal(s)\n";
      for (const SeparationViolation& v : separation.violations) {
        char line[200];
        std::snprintf(line, sizeof line,
                      "  x_%d: leader passes at %.2f s, follower passes x_%d at %.2f s: "
                      "%.2f s too late\n",
                      v.signal, v.leader_s, v.signal - 1, v.follower_s, v.seconds);
        out << line;
      }
    }
    if (both_ok) {
      char line[120];
      std::snprintf(line, sizeof line, "total energy: %.6f J/kg (m^2/s^2)",
                    leader.energy + follower.energy);
      out << line << kwh_text({&sc.leader, &sc.follower}, {&leader, &follower}) << "\n";
    } else {
      out << "total energy: n/a (a train is not solved)\n";
    }
  }

  if (args.profile_csv) {
    write_profile_csv_header(csv);
    write_profile_csv_rows(csv, "leader", sc.leader, leader);
    write_profile_csv_rows(csv, "follower", sc.follower, follower);
    csv.close();
    if (!csv) throw ScenarioError("cannot write --profile-csv file '" + *args.profile_csv + "'");
  }

  return both_ok ? kExitOk : kExitNotSolved;
}

}  // namespace

SeparationReport check_separation(const Track& track, const Strategy& leader,
                                  const Strategy& follower, double tolerance_s) {
  SeparationReport report;
  const int n = track.n_sections();
  const auto size = static_cast<std::size_t>(n) + 1;
  if (!leader.ok() || !follower.ok() || leader.signal_times_s.size() != size ||
      follower.signal_times_s.size() != size) {
    return report;
  }
  report.checked = true;
  for (int j = 1; j <= n; ++j) {
    const double t1 = leader.signal_times_s[j];
    const double t2 = follower.signal_times_s[j - 1];
    if (!(t1 <= t2 + tolerance_s)) {
      report.violations.push_back({j, t1, t2, t1 - t2});
    }
  }
  report.ok = report.violations.empty();
  return report;
}

nlohmann::json separation_to_json(const SeparationReport& report, const std::string& mode) {
  nlohmann::json j;
  j["mode"] = mode;
  j["checked"] = report.checked;
  j["ok"] = report.checked ? nlohmann::json(report.ok) : nlohmann::json(nullptr);
  nlohmann::json violations = nlohmann::json::array();
  for (const SeparationViolation& v : report.violations) {
    violations.push_back({{"signal", v.signal},
                          {"leader_time", json_number(v.leader_s)},
                          {"follower_time", json_number(v.follower_s)},
                          {"seconds", json_number(v.seconds)}});
  }
  j["violations"] = violations;
  return j;
}

const char* to_string(ExitCode code) {
  switch (code) {
    case kExitOk: return "ok";
    case kExitNotSolved: return "not_solved";
    case kExitBadInput: return "bad_input";
    case kExitInternal: return "internal_error";
  }
  return "?";
}

int run_solve(const SolveArgs& args, std::ostream& out, std::ostream& err) {
  return run_guarded([&] { return solve(args, out, err); }, err);
}

std::string with_flag_name(const std::string& message,
                           const std::vector<std::pair<std::string, std::string>>& flags) {
  const std::string field = message.substr(0, message.find(' '));
  for (const auto& [name, flag] : flags) {
    if (name == field) return flag + message.substr(field.size());
  }
  return message;
}

int run_guarded(const std::function<int()>& command, std::ostream& err) {
  try {
    return command();
  } catch (const ScenarioError& e) {
    err << "ttsep: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    err << "ttsep: internal error: " << e.what() << "\n";
    return kExitInternal;
  } catch (...) {
    err << "ttsep: internal error: unknown exception\n";
    return kExitInternal;
  }
}

}  // namespace ttsep::app
