#include "app/reference_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <optional>
#include <utility>

#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "app/output.hpp"

namespace ttsep::app {

#ifdef TTSEP_HAVE_IPOPT

namespace {

reference::ReferenceTrain train_of(const Train& t, double depart_s, double arrive_s,
                                   std::string name) {
  reference::ReferenceTrain r;
  r.name = std::move(name);
  r.power_w_per_kg = t.power_w_per_kg;
  r.brake_mps2 = t.brake_mps2;
  r.r0_mps2 = t.r0_mps2;
  r.r1_per_s = t.r1_per_s;
  r.r2_per_m = t.r2_per_m;
  r.force_limit_mps2 = t.force_limit_mps2;
  r.max_speed_mps = t.max_speed_mps;
  r.rotating_mass_factor = t.rotating_mass_factor;
  r.depart_s = depart_s;
  r.arrive_s = arrive_s;
  return r;
}

std::string fmt(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

reference::ReferenceOptions options_of(const ReferenceArgs& args) {
  reference::ReferenceOptions o;
  o.points_per_km = args.points_per_km;
  o.max_iterations = args.max_iterations;
  o.tolerance = args.tolerance;
  o.print_level = args.print_level;
  o.graded_ends = !args.uniform_mesh;
  o.mesh_sequencing = !args.no_mesh_sequencing;
  if (args.hessian == "exact") {
    o.hessian = reference::HessianMode::kExact;
  } else if (args.hessian == "limited-memory") {
    o.hessian = reference::HessianMode::kLimitedMemory;
  } else {
    throw ScenarioError("--hessian = '" + args.hessian + "': must be exact or limited-memory");
  }
  // Name the command-line option, not the struct field.
  if (const std::string e = o.validate(); !e.empty()) {
    throw ScenarioError(with_flag_name(e, {{"points_per_km", "--points-per-km"},
                                           {"tolerance", "--tolerance"},
                                           {"max_iterations", "--max-iterations"},
                                           {"print_level", "--print-level"}}));
  }
  return o;
}

nlohmann::json times_json(const std::vector<double>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (double x : v) a.push_back(json_number(x));
  return a;
}

// The smallest separation margin t_{i+1}(x_{j-1}) - t_i(x_j) of pair i over j = 1..n, and its j.
std::pair<double, int> smallest_margin(const reference::ReferenceSummary& r, int i) {
  const std::vector<double>& lead = r.trains[static_cast<std::size_t>(i)].clearance_s;
  const std::vector<double>& follow = r.trains[static_cast<std::size_t>(i) + 1].clearance_s;
  std::pair<double, int> best{std::numeric_limits<double>::infinity(), 0};
  for (std::size_t j = 1; j < lead.size(); ++j)
    best = std::min(best, {follow[j - 1] - lead[j], static_cast<int>(j)});
  return best;
}

// Per train: name, departure, journey time, energy, t_i(x_j) and v_i(x_j) (null unless solved).
nlohmann::json trains_json(const Scenario& sc, const reference::ReferenceSummary& r) {
  nlohmann::json trains = nlohmann::json::array();
  for (std::size_t i = 0; i < sc.trains.size(); ++i) {
    const ScenarioTrain& t = sc.trains[i];
    const nlohmann::json none(nullptr);
    const bool have = r.ok();
    trains.push_back({{"name", t.name},
                      {"depart", json_number(t.depart_s)},
                      {"journey_time", json_number(t.journey_s)},
                      {"energy", have ? json_number(r.trains[i].energy) : none},
                      {"clearance_times_s", have ? times_json(r.trains[i].clearance_s) : none},
                      {"signal_speeds_mps",
                       have ? times_json(r.trains[i].signal_speed_mps) : none}});
    // The whole train's energy where its mass is given (docs/real-lines.md); absent otherwise,
    // so a per-unit-mass scenario's output is unchanged.
    if (t.train.mass_kg > 0.0)
      trains.back()["energy_kwh"] = have ? json_number(t.train.energy_kwh(r.trains[i].energy)) : none;
  }
  return trains;
}

// The trains' kWh total when every train has a mass (NaN unless solved), else nullopt.
std::optional<double> total_kwh(const Scenario& sc, const reference::ReferenceSummary& r) {
  double total = 0.0;
  for (std::size_t i = 0; i < sc.trains.size(); ++i) {
    const Train& t = sc.trains[i].train;
    if (!(t.mass_kg > 0.0)) return std::nullopt;
    total += r.ok() ? t.energy_kwh(r.trains[i].energy) : std::nan("");
  }
  return sc.trains.empty() ? std::nullopt : std::optional<double>(total);
}

// Per consecutive pair: its trains and the separation margins t_{i+1}(x_{j-1}) - t_i(x_j),
// j = 1..n, with the smallest (0 where the separation binds).
nlohmann::json pairs_json(const Scenario& sc, const reference::ReferenceSummary& r) {
  nlohmann::json pairs = nlohmann::json::array();
  for (int i = 0; i + 1 < sc.n_trains(); ++i) {
    nlohmann::json p = {{"leading", sc.trains[static_cast<std::size_t>(i)].name},
                        {"following", sc.trains[static_cast<std::size_t>(i) + 1].name}};
    if (r.ok()) {
      const std::vector<double>& lead = r.trains[static_cast<std::size_t>(i)].clearance_s;
      const std::vector<double>& follow = r.trains[static_cast<std::size_t>(i) + 1].clearance_s;
      std::vector<double> margins;
      for (std::size_t j = 1; j < lead.size(); ++j) margins.push_back(follow[j - 1] - lead[j]);
      const auto [margin, at] = smallest_margin(r, i);
      p["margins_s"] = times_json(margins);
      p["smallest_margin_s"] = json_number(margin);
      p["smallest_margin_signal"] = at;
    } else {
      p["margins_s"] = p["smallest_margin_s"] = p["smallest_margin_signal"] = nullptr;
    }
    pairs.push_back(std::move(p));
  }
  return pairs;
}

// A fleet's tables: every train's clearance times, each pair's smallest margin, the energies.
void print_fleet(const Scenario& sc, const reference::ReferenceSummary& r, std::ostream& out) {
  std::size_t width = 12;
  for (const ScenarioTrain& t : sc.trains) width = std::max(width, t.name.size() + 2);
  auto column = [&](const std::string& text) {
    return std::string(width > text.size() ? width - text.size() : 1, ' ') + text;
  };
  out << "\nclearance times t_i(x_j) [s]:\n   j     x [km]";
  for (const ScenarioTrain& t : sc.trains) out << column(t.name);
  out << "\n";
  for (int j = 0; j <= sc.n_sections(); ++j) {
    out << fmt("%4.0f", j)
        << fmt("%11.3f", sc.track.signals_m[static_cast<std::size_t>(j)] / 1000.0);
    for (const reference::ReferenceTrainResult& t : r.trains)
      out << column(fmt("%.3f", t.clearance_s[static_cast<std::size_t>(j)]));
    out << "\n";
  }
  out << "\nseparation t_{i+1}(x_{j-1}) - t_i(x_j), the smallest per pair:\n";
  for (int i = 0; i + 1 < sc.n_trains(); ++i) {
    const auto [margin, at] = smallest_margin(r, i);
    out << "  " << sc.trains[static_cast<std::size_t>(i)].name << " -> "
        << sc.trains[static_cast<std::size_t>(i) + 1].name << ": " << fmt("%.3f", margin)
        << " s at x_" << at << "\n";
  }
  auto row = [&](const std::string& name, double energy) {
    out << "  " << name << std::string(width - std::min(width, name.size()), ' ')
        << fmt("%14.6f", energy);
  };
  out << "\nenergy [J/kg]:\n";
  for (std::size_t i = 0; i < r.trains.size(); ++i) {
    row(sc.trains[i].name, r.trains[i].energy);
    out << "\n";
  }
  row("total", r.total_energy);
  if (const auto kwh = total_kwh(sc, r)) out << fmt(" = %.3f kWh", *kwh);
  out << " (discretised: compare meshes, README 'Reference solver')\n";
}

int reference(const Scenario& sc, const ReferenceArgs& args, std::ostream& out, std::ostream& err) {
  const reference::ReferenceOptions options = options_of(args);
  std::optional<std::vector<double>> times;
  if (args.times) {
    if (!sc.two_train()) {
      throw ScenarioError("--times: the appointed times s_0,...,s_{n+1} of a two-train "
                          "scenario; '" + sc.name + "' is a fleet of " +
                          std::to_string(sc.n_trains()) +
                          " trains (the reference solves a fleet without appointed times)");
    }
    times = parse_times_list(*args.times);
    validate_times(sc, *times, "--times");
  }
  const reference::ReferenceProblem problem =
      times ? reference_problem_of(sc, *times) : reference_problem_of(sc);
  const reference::ReferenceSummary r = reference::solve_reference(problem, options);
  if (r.status == reference::ReferenceStatus::kInvalidInput) throw ScenarioError(r.message);

  if (args.profile_csv) {
    std::ofstream f(*args.profile_csv);
    if (!f) throw ScenarioError("--profile-csv '" + *args.profile_csv + "': cannot be written");
    f << "train,x_m,v_mps,t_s,traction_mps2,brake_mps2\n";
    f.precision(17);
    if (r.ok()) {
      for (int i = 0; i < problem.n_trains(); ++i) {
        const reference::ReferenceTrainResult& tr = r.trains[static_cast<std::size_t>(i)];
        for (std::size_t k = 0; k < tr.x_m.size(); ++k) {
          // Controls belong to the interval after the node; the last node has none.
          const bool has = k < tr.traction_mps2.size();
          f << problem.train_name(i) << ',' << tr.x_m[k] << ',' << tr.v_mps[k] << ','
            << tr.t_s[k] << ',';
          if (has) f << tr.traction_mps2[k] << ',' << tr.brake_mps2[k];
          else f << ',';
          f << '\n';
        }
      }
    }
    if (!f) throw ScenarioError("--profile-csv '" + *args.profile_csv + "': write failed");
  }

  if (args.json) {
    nlohmann::json j;
    j["scenario"] = sc.name;
    j["times"] = times ? times_json(*times) : nlohmann::json(nullptr);
    j["status"] = reference::to_string(r.status);
    j["message"] = r.message;
    const bool two = problem.n_trains() == 2;
    if (two) {
      j["leader_energy"] = r.ok() ? json_number(r.trains[0].energy) : nlohmann::json(nullptr);
      j["follower_energy"] = r.ok() ? json_number(r.trains[1].energy) : nlohmann::json(nullptr);
    }
    j["total_energy"] = r.ok() ? json_number(r.total_energy) : nlohmann::json(nullptr);
    if (const auto kwh = total_kwh(sc, r))
      j["total_energy_kwh"] = r.ok() ? json_number(*kwh) : nlohmann::json(nullptr);
    j["wall_s"] = r.wall_s;
    j["points_per_km"] = r.points_per_km;
    j["hessian"] = reference::to_string(options.hessian);
    j["graded_ends"] = options.graded_ends;
    j["mesh_sequencing"] = options.mesh_sequencing;
    j["n_intervals"] = r.n_intervals;
    j["n_variables"] = r.n_variables;
    j["n_constraints"] = r.n_constraints;
    j["iterations"] = r.iterations;
    if (two && r.ok()) {
      j["clearance_times_s"] = {{"leader", times_json(r.trains[0].clearance_s)},
                                {"follower", times_json(r.trains[1].clearance_s)}};
      j["signal_speeds_mps"] = {{"leader", times_json(r.trains[0].signal_speed_mps)},
                                {"follower", times_json(r.trains[1].signal_speed_mps)}};
    } else if (two) {
      j["clearance_times_s"] = nullptr;
      j["signal_speeds_mps"] = nullptr;
    }
    j["trains"] = trains_json(sc, r);
    j["pairs"] = pairs_json(sc, r);
    out << j.dump(2) << "\n";
  } else {
    out << "Reference solver (IPOPT, direct transcription) on '" << sc.name << "': "
        << (sc.two_train() ? "" : std::to_string(sc.n_trains()) + " trains, ") << r.n_intervals
        << " intervals per train (" << r.points_per_km << " per km), "
        << r.n_variables << " variables, " << r.n_constraints << " constraints, hessian "
        << reference::to_string(options.hessian)
        << (times ? ", at the appointed times of --times" : "") << "\n";
    if (!sc.track.gradients.empty() || sc.track.has_speed_limits())
      out << "line: " << sc.track.gradients.size() << " gradient rows, "
          << sc.track.speed_limits.size() << " speed-limit rows (nodes at every change)\n";
    out << "status: " << reference::to_string(r.status) << " (" << r.message << "), "
        << r.iterations << " iterations, " << fmt("%.3f", r.wall_s) << " s\n";
    if (r.ok() && !sc.two_train()) {
      print_fleet(sc, r, out);
    } else if (r.ok()) {
      out << "\n   j     x [km]     t1(x_j) [s]     t2(x_j) [s]  v1 [m/s]  v2 [m/s]  "
             "t2(x_{j-1}) - t1(x_j) [s]\n";
      const int n = sc.n_sections();
      const reference::ReferenceTrainResult &lead = r.trains[0], &follow = r.trains[1];
      for (int j = 0; j <= n; ++j) {
        out << fmt("%4.0f", j) << fmt("%11.3f", sc.track.signals_m[j] / 1000.0)
            << fmt("%16.3f", lead.clearance_s[j]) << fmt("%16.3f", follow.clearance_s[j])
            << fmt("%10.4f", lead.signal_speed_mps[j]) << fmt("%10.4f", follow.signal_speed_mps[j]);
        if (j >= 1) out << fmt("%27.3f", follow.clearance_s[j - 1] - lead.clearance_s[j]);
        out << "\n";
      }
      out << "\nleader energy   " << fmt("%.6f", lead.energy) << " J/kg\n"
          << "follower energy " << fmt("%.6f", follow.energy) << " J/kg\n"
          << "total energy    " << fmt("%.6f", r.total_energy) << " J/kg"
          << (total_kwh(sc, r) ? fmt(" = %.3f kWh", *total_kwh(sc, r)) : std::string())
          << " (discretised: compare meshes, README 'Reference solver')\n";
    }
  }
  if (!r.ok()) {
    err << "ttsep: reference not solved: " << reference::to_string(r.status) << " (" << r.message
        << ")\n";
    return kExitNotSolved;
  }
  return kExitOk;
}

}  // namespace

reference::ReferenceProblem reference_problem_of(const Scenario& sc) {
  reference::ReferenceProblem p;
  p.signals_m = sc.track.signals_m;
  for (const GradientChange& g : sc.track.gradients) p.gradient_permille.push_back({g.start_m, g.permille});
  for (const SpeedLimitChange& l : sc.track.speed_limits)
    p.speed_limit_mps.push_back({l.start_m, l.limit_mps});
  for (const ScenarioTrain& t : sc.trains)
    p.trains.push_back(train_of(t.train, t.depart_s, t.arrive_s(), t.name));
  p.separation = reference::standard_separation(sc.n_sections());
  return p;
}

reference::ReferenceProblem reference_problem_of(const Scenario& sc, const std::vector<double>& s) {
  reference::ReferenceProblem p = reference_problem_of(sc);
  const int n = sc.n_sections();
  const double inf = std::numeric_limits<double>::infinity();
  for (reference::ReferenceTrain& t : p.trains) {
    t.earliest_s.assign(n + 1, -inf);
    t.latest_s.assign(n + 1, inf);
  }
  for (int j = 1; j <= n - 1; ++j) p.trains[0].latest_s[j] = s[j];
  for (int j = 2; j <= n; ++j) p.trains[1].earliest_s[j - 1] = s[j];
  return p;
}

int run_reference(const ReferenceArgs& args, std::ostream& out, std::ostream& err) {
  return run_guarded(
      [&] {
        const Scenario sc =
            args.scenario_path ? load_scenario(*args.scenario_path) : default_scenario();
        return reference(sc, args, out, err);
      },
      err);
}

int run_reference(const Scenario& scenario, const ReferenceArgs& args, std::ostream& out,
                  std::ostream& err) {
  return run_guarded([&] { return reference(scenario, args, out, err); }, err);
}

#else

int run_reference(const ReferenceArgs&, std::ostream&, std::ostream& err) {
  err << "ttsep: error: ttsep was built without IPOPT (TTSEP_WITH_IPOPT=OFF, or pkg-config found "
         "no ipopt): no reference solver; install coinor-libipopt-dev and reconfigure\n";
  return kExitBadInput;
}

int run_reference(const Scenario&, const ReferenceArgs& args, std::ostream& out, std::ostream& err) {
  return run_reference(args, out, err);
}

#endif

}  // namespace ttsep::app
