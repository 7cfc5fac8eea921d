#include "app/output.hpp"

#include "inner/speed_profile.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <iomanip>
#include <ios>
#include <iterator>
#include <sstream>

#include "inner/phase_integrals.hpp"

namespace ttsep::app {

namespace {

using nlohmann::json;

std::string printf_string(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string printf_string(const char* format, ...) {
  char buf[256];
  va_list args;
  va_start(args, format);
  const int len = std::vsnprintf(buf, sizeof buf, format, args);
  va_end(args);
  if (len < 0) return {};
  return std::string(buf, std::min<std::size_t>(static_cast<std::size_t>(len), sizeof buf - 1));
}

json number_array(const std::vector<double>& values) {
  json a = json::array();
  for (double v : values) a.push_back(json_number(v));
  return a;
}

// Short text of a time for the window column: up to 8 significant digits.
std::string time_text(double t) {
  std::ostringstream os;
  os << std::setprecision(8) << t;
  return os.str();
}

std::string window_text(const TimeWindows& w, int j, int n) {
  // Built with append: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string&&.
  std::string text;
  if (j == 0) return text.append("dep ").append(time_text(w.depart_s));
  if (j == n) return text.append("arr ").append(time_text(w.arrive_s));
  if (j >= static_cast<int>(w.earliest_s.size()) || j >= static_cast<int>(w.latest_s.size())) {
    return "?";
  }
  const bool lo = w.has_earliest(j), hi = w.has_latest(j);
  if (lo && hi) {
    return text.append("[")
        .append(time_text(w.earliest_s[j]))
        .append(", ")
        .append(time_text(w.latest_s[j]))
        .append("]");
  }
  if (lo) return text.append(">= ").append(time_text(w.earliest_s[j]));
  if (hi) return text.append("<= ").append(time_text(w.latest_s[j]));
  return "-";
}

std::string fixed_or_dash(const std::vector<double>& values, int i, const char* format) {
  if (i < 0 || i >= static_cast<int>(values.size()) || !std::isfinite(values[i])) return "-";
  return printf_string(format, values[i]);
}

}  // namespace

nlohmann::json json_number(double value) {
  if (!std::isfinite(value)) return nullptr;
  return value;
}

nlohmann::json strategy_to_json(const Strategy& s) {
  const bool feasible = s.status == SolveStatus::kOptimal;
  json j;
  j["feasible"] = feasible;
  j["status"] = to_string(s.status);
  j["message"] = s.message;
  j["energy"] = feasible ? json_number(s.energy) : json(nullptr);
  j["hold_speeds"] = number_array(s.hold_speeds_mps);
  {
    std::vector<double> inner;
    if (s.signal_speeds_mps.size() > 2) {
      inner.assign(s.signal_speeds_mps.begin() + 1, s.signal_speeds_mps.end() - 1);
    }
    j["signal_speeds"] = number_array(inner);
  }
  j["brake_speed"] = feasible ? json_number(s.brake_speed_mps) : json(nullptr);
  j["times"] = number_array(s.signal_times_s);
  j["active"] = s.active;
  json bounds = json::array();
  for (BoundKind b : s.active_bound) bounds.push_back(to_string(b));
  j["active_bounds"] = bounds;
  if (feasible) {
    j["sensitivities"] = {{"earliest", number_array(s.d_energy_d_earliest)},
                          {"latest", number_array(s.d_energy_d_latest)},
                          {"depart", json_number(s.d_energy_d_depart)},
                          {"arrive", json_number(s.d_energy_d_arrive)}};
  } else {
    j["sensitivities"] = nullptr;
  }
  json phases = json::array();
  for (const Phase& p : s.phases) {
    phases.push_back({{"kind", to_string(p.kind)},
                      {"x_start", json_number(p.x_start_m)},
                      {"x_end", json_number(p.x_end_m)},
                      {"v_start", json_number(p.v_start_mps)},
                      {"v_end", json_number(p.v_end_mps)},
                      {"t_start", json_number(p.t_start_s)},
                      {"t_end", json_number(p.t_end_s)},
                      {"energy", json_number(p.energy)}});
  }
  j["phases"] = phases;
  json blocks = json::array();
  for (const Block& b : s.blocks) {
    blocks.push_back({{"first_section", b.first_section},
                      {"last_section", b.last_section},
                      {"lambda", json_number(b.lambda)},
                      {"mu", json_number(b.mu)},
                      {"has_hold", b.has_hold},
                      {"shape", b.shape},
                      {"hold_speed", json_number(b.hold_speed_mps)},
                      {"hold_length", json_number(b.hold_length_m)}});
  }
  j["blocks"] = blocks;
  j["newton_iterations"] = s.newton_iterations;
  j["active_set_iterations"] = s.active_set_iterations;
  if (s.status == SolveStatus::kInfeasible) {
    j["violation"] = {{"signal", s.violation.signal},
                      {"bound", to_string(s.violation.bound)},
                      {"seconds", json_number(s.violation.seconds)}};
  }
  return j;
}

void add_energy_kwh(nlohmann::json& object, const Train& train, const Strategy& s) {
  if (!(train.mass_kg > 0.0)) return;
  object["energy_kwh"] = s.status == SolveStatus::kOptimal ? json_number(train.energy_kwh(s.energy)) : json(nullptr);
}

namespace {
// The trains' kWh total, NaN unless every one has a mass and is solved; `all_mass` says whether
// every one has a mass.
double total_kwh(const std::vector<const Train*>& trains, const std::vector<const Strategy*>& strategies,
                 bool& all_mass) {
  all_mass = !trains.empty();
  double total = 0.0;
  for (std::size_t i = 0; i < trains.size(); ++i) {
    if (!(trains[i]->mass_kg > 0.0)) all_mass = false;
    const bool solved = i < strategies.size() && strategies[i]->status == SolveStatus::kOptimal;
    total += solved ? trains[i]->energy_kwh(strategies[i]->energy) : std::nan("");
  }
  return all_mass ? total : std::nan("");
}
}  // namespace

void add_total_energy_kwh(nlohmann::json& object, const std::vector<const Train*>& trains,
                          const std::vector<const Strategy*>& strategies) {
  bool all_mass = false;
  const double total = total_kwh(trains, strategies, all_mass);
  if (all_mass) object["total_energy_kwh"] = json_number(total);
}

std::string kwh_text(const std::vector<const Train*>& trains, const std::vector<const Strategy*>& strategies) {
  bool all_mass = false;
  const double total = total_kwh(trains, strategies, all_mass);
  return all_mass && std::isfinite(total) ? printf_string(" = %.3f kWh", total) : std::string();
}

namespace {
// A run that ends by waiting at x_n reports no brake speed (its final block's shape has none)
// even when it brakes into x_n before the wait: the phases say how it comes to rest.
std::string final_brake_text(const Strategy& s) {
  if (s.brake_speed_mps > 0.0) return printf_string("final brake from %.4f m/s\n", s.brake_speed_mps);
  auto last = s.phases.rbegin();
  while (last != s.phases.rend() && last->kind == PhaseKind::kWait) ++last;
  if (last == s.phases.rend() || last->kind != PhaseKind::kBrake)
    return "no final brake (coasts to rest)\n";
  auto first = last;  // the final brake may be split at signals into several phases
  while (std::next(first) != s.phases.rend() && std::next(first)->kind == PhaseKind::kBrake) ++first;
  return printf_string("final brake from %.4f m/s\n", first->v_start_mps);
}
}  // namespace

void print_strategy_table(std::ostream& out, const std::string& title, const Track& track,
                          const TimeWindows& windows, const Strategy& s, const Train* train) {
  const int n = track.n_sections();
  const bool feasible = s.status == SolveStatus::kOptimal;
  if (feasible) {
    out << title << ": " << to_string(s.status)
        << printf_string(", energy %.6f J/kg (m^2/s^2)", s.energy)
        << (train ? kwh_text({train}, {&s}) : std::string()) << ", "
        << final_brake_text(s);
    // A terminal wait is the limit of runs crawling at a vanishing speed (README, "Waiting
    // at a terminal"): the planner must see it, the table of signal times alone hides it.
    for (const Phase& ph : s.phases) {
      if (ph.kind != PhaseKind::kWait) continue;
      const double wait_s = ph.t_end_s - ph.t_start_s;
      if (ph.x_start_m <= track.signals_m.front()) {
        out << printf_string("  waits %.2f s at x_0 before moving off at %.2f s (the timetable "
                             "gives more time than running can use)\n",
                             wait_s, ph.t_end_s);
      } else {
        out << printf_string("  comes to rest at x_%d at %.2f s and waits %.2f s (the timetable "
                             "gives more time than running can use)\n",
                             n, ph.t_start_s, wait_s);
      }
    }
  } else {
    out << title << ": NOT SOLVED (" << to_string(s.status) << ")";
    if (!s.message.empty()) out << ": " << s.message;
    out << "\n";
    if (s.status == SolveStatus::kInfeasible) {
      out << printf_string("  violation: signal %d, %s bound, missed by %.6g s\n",
                           s.violation.signal, to_string(s.violation.bound), s.violation.seconds);
    }
  }

  out << printf_string("  %3s %10s %-22s %11s %9s %10s %4s %12s\n", "j", "x [km]", "window",
                       "t [s]", "v [m/s]", "hold[m/s]", "act", "dJ/ds");
  const bool sens_ok = feasible && static_cast<int>(s.d_energy_d_earliest.size()) == n + 1 &&
                       static_cast<int>(s.d_energy_d_latest.size()) == n + 1;
  for (int j = 0; j <= n; ++j) {
    const double x_km = track.signals_m[j] / 1000.0;
    const std::string t = fixed_or_dash(s.signal_times_s, j, "%.2f");
    const std::string v = fixed_or_dash(s.signal_speeds_mps, j, "%.4f");
    const std::string hold = j == 0 ? "" : fixed_or_dash(s.hold_speeds_mps, j - 1, "%.4f");
    std::string act;
    for (std::size_t k = 0; k < s.active.size(); ++k) {
      if (s.active[k] != j) continue;
      const BoundKind b = k < s.active_bound.size() ? s.active_bound[k] : BoundKind::kLatest;
      act += b == BoundKind::kEarliest ? "*E" : b == BoundKind::kLatest ? "*L" : "*A";
    }
    std::string sens = "-";
    if (feasible) {
      if (j == 0) {
        sens = printf_string("%.6g", s.d_energy_d_depart);
      } else if (j == n) {
        sens = printf_string("%.6g", s.d_energy_d_arrive);
      } else if (sens_ok) {
        sens = printf_string("%.6g", s.d_energy_d_earliest[j] + s.d_energy_d_latest[j]);
      }
    }
    out << printf_string("  %3d %10.3f %-22s %11s %9s %10s %4s %12s\n", j, x_km,
                         window_text(windows, j, n).c_str(), t.c_str(), v.c_str(), hold.c_str(),
                         act.c_str(), sens.c_str());
  }
  out << "  (hold: hold speed of section (x_{j-1}, x_j), '-' where none; act: *L latest / "
         "*E earliest bound active; dJ/ds: J/kg per s)\n";
}

void write_profile_csv_header(std::ostream& out) { out << "train,phase,kind,x_m,v_mps,t_s\n"; }

void write_profile_csv_rows(std::ostream& out, const std::string& train_name, const Train& train,
                            const Strategy& strategy, int samples) {
  const SpeedProfile p = sample_speed_profile(train, strategy, samples);
  const auto old_flags = out.flags();
  const auto old_precision = out.precision();
  out << std::setprecision(12);
  for (std::size_t i = 0; i < p.x_m.size(); ++i) {
    const int k = p.phase[i];
    out << train_name << ',' << k << ',' << to_string(strategy.phases[k].kind) << ',' << p.x_m[i]
        << ',' << p.v_mps[i] << ',' << p.t_s[i] << '\n';
  }
  out.flags(old_flags);
  out.precision(old_precision);
}

}  // namespace ttsep::app
