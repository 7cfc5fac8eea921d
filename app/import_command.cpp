#include "app/import_command.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <charconv>
#include <fstream>
#include <sstream>

#include "app/commands.hpp"
#include "app/scenario.hpp"
#include "app/toml_input.hpp"
#include "inner/fastest_run.hpp"
#include "inner/phase_integrals.hpp"

namespace ttsep::app {

namespace {

using nlohmann::json;

// A TTOBench file: its JSON and its path for messages.
struct DataFile {
  std::string path;
  json doc;

  [[noreturn]] void fail(const std::string& what) const { throw ScenarioError(path + ": " + what); }

  const json& at(const json& parent, const std::string& key, const std::string& where) const {
    if (!parent.is_object() || !parent.contains(key)) fail("missing field '" + where + key + "'");
    return parent.at(key);
  }

  double number(const json& v, const std::string& field) const {
    if (!v.is_number()) fail(field + " = " + v.dump() + ": expected a number");
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(field + " = " + v.dump() + ": must be finite");
    return d;
  }

  std::string text(const json& v, const std::string& field) const {
    if (!v.is_string()) fail(field + " = " + v.dump() + ": expected a string");
    return v.get<std::string>();
  }
};

DataFile load(const std::string& path, const char* what) {
  DataFile f{path, {}};
  std::string text;
  try {
    text = read_input_file(path);
  } catch (const ScenarioError& e) {
    throw ScenarioError(std::string(what) + " file " + e.what());
  }
  try {
    f.doc = json::parse(text);
  } catch (const json::parse_error& e) {
    f.fail(std::string("not valid JSON: ") + e.what());
  }
  if (!f.doc.is_object()) f.fail("expected a JSON object (a TTOBench " + std::string(what) + ")");
  return f;
}

// The factor from `unit` to the unit wanted, from a table of {unit, factor}.
double unit_factor(const DataFile& f, const std::string& field, const std::string& unit,
                   std::initializer_list<std::pair<const char*, double>> known) {
  for (const auto& [name, factor] : known) {
    if (unit == name) return factor;
  }
  std::string list;
  for (const auto& k : known) list += (list.empty() ? "" : ", ") + std::string(k.first);
  f.fail(field + " unit = \"" + unit + "\": not a unit ttsep reads here (" + list + ")");
}

// {"unit": U, "value": x} in the wanted unit.
double quantity(const DataFile& f, const std::string& key, std::initializer_list<std::pair<const char*, double>> units) {
  const json& q = f.at(f.doc, key, "");
  const std::string unit = f.text(f.at(q, "unit", key + "."), "'" + key + "'.unit");
  return f.number(f.at(q, "value", key + "."), "'" + key + "'.value") * unit_factor(f, "'" + key + "'", unit, units);
}

std::optional<double> optional_quantity(const DataFile& f, const std::string& key,
                                        std::initializer_list<std::pair<const char*, double>> units) {
  if (!f.doc.contains(key)) return std::nullopt;
  return quantity(f, key, units);
}

// The metadata's id and library version.
std::pair<std::string, std::string> metadata(const DataFile& f) {
  const json& m = f.at(f.doc, "metadata", "");
  return {f.text(f.at(m, "id", "metadata."), "metadata.id"),
          m.contains("library version") ? f.text(m.at("library version"), "metadata.'library version'") : ""};
}

// Rows [position, value] of a profile, positions in m, values times value_factor; sorted, the
// first at 0 (the TTOBench rules).
std::vector<std::pair<double, double>> profile(const DataFile& f, const std::string& key, const char* value_unit_key,
                                               std::initializer_list<std::pair<const char*, double>> value_units) {
  const json& p = f.at(f.doc, key, "");
  const json& units = f.at(p, "units", key + ".");
  const double pos_factor =
      unit_factor(f, "'" + key + "'.units.position", f.text(f.at(units, "position", key + ".units."), key + ".units.position"),
                  {{"m", 1.0}, {"km", 1000.0}});
  const double value_factor = unit_factor(
      f, "'" + key + "'.units." + value_unit_key,
      f.text(f.at(units, value_unit_key, key + ".units."), key + ".units." + value_unit_key), value_units);
  const json& values = f.at(p, "values", key + ".");
  if (!values.is_array() || values.empty()) f.fail("'" + key + "'.values: expected a non-empty array of rows");
  std::vector<std::pair<double, double>> rows;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const std::string at = "'" + key + "'.values[" + std::to_string(i) + "]";
    const json& row = values[i];
    if (!row.is_array() || row.size() < 2) f.fail(at + " = " + row.dump() + ": expected [position, value]");
    const double x = f.number(row[0], at + " position") * pos_factor;
    const double v = f.number(row[1], at + " value") * value_factor;
    if (i == 0 && x != 0.0) f.fail(at + " position = " + format_number(x) + ": the first row must be at 0");
    if (i > 0 && !(x > rows.back().first)) {
      f.fail(at + " position = " + format_number(x) + " is not greater than the previous row's " +
             format_number(rows.back().first));
    }
    rows.emplace_back(x, v);
  }
  return rows;
}

// The Sauthoff formula as TTOBench's utils/rolling_resistance.py evaluates it (v in km/h, force
// in kN, mass m in kg, n coaches, g = 9.81):
//   R(v) = (1.9 + 0.0025 v) m g 1e-6 + 4.8 (n + 2.7) 0.0145e-3 (v + 15)^2,
// a quadratic in v. Its coefficients c0 + c1 v + c2 v^2.
std::array<double, 3> sauthoff_kn(double mass_kg, double coaches) {
  const double weight_kn = mass_kg * 9.81 * 1e-3;
  const double k = 4.8 * (coaches + 2.7) * 0.0145e-3;
  return {1.9 * weight_kn * 1e-3 + 225.0 * k, 0.0025 * weight_kn * 1e-3 + 30.0 * k, k};
}

bool close_rel(double a, double b, double rel) { return std::abs(a - b) <= rel * std::max(std::abs(a), std::abs(b)); }

std::string list_text(const std::vector<double>& v) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + format_number(v[i]);
  return out;
}

std::string rows_text(const std::vector<std::pair<double, double>>& rows) {
  std::string out = "[\n";
  for (const auto& [x, v] : rows) out += "  [" + format_number(x) + ", " + format_number(v) + "],\n";
  return out + "]";
}

// "x1,x2,..." of --signals.
std::vector<double> parse_signals(const std::string& text) {
  std::vector<double> out;
  std::size_t start = 0;
  for (int item = 1;; ++item) {
    const std::size_t comma = text.find(',', start);
    std::string v = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    v.erase(0, v.find_first_not_of(" \t"));
    v.erase(v.find_last_not_of(" \t") + 1);
    double d = 0.0;
    const auto r = std::from_chars(v.data(), v.data() + v.size(), d);
    if (v.empty() || r.ec != std::errc() || r.ptr != v.data() + v.size() || !std::isfinite(d)) {
      throw ScenarioError("--signals item " + std::to_string(item) + " '" + v + "' is not a finite number");
    }
    out.push_back(d);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

// Signals x_0 = 0 < ... < x_n = L from --signals (the inner ones) or --block-length.
std::vector<double> signals_of(const ImportArgs& a, double length_m) {
  if (a.signals.has_value() == a.block_length_m.has_value()) {
    throw ScenarioError(a.signals ? "--signals and --block-length both given: use one"
                                  : "give the signals: --signals X1,X2,... (m from the leg start) or --block-length M");
  }
  std::vector<double> x{0.0};
  if (a.signals) {
    for (double s : parse_signals(*a.signals)) {
      if (!(s > x.back()) || !(s < length_m)) {
        throw ScenarioError("--signals " + format_number(s) + ": the inner signals must increase strictly inside the leg (0, " +
                            format_number(length_m) + ") m");
      }
      x.push_back(s);
    }
  } else {
    const double m = *a.block_length_m;
    if (!(std::isfinite(m) && m > 0.0)) throw ScenarioError("--block-length = " + format_number(m) + ": must be finite and > 0");
    const auto n = static_cast<long>(std::ceil(length_m / m * (1.0 - 1e-12)));
    if (n > 100000) throw ScenarioError("--block-length = " + format_number(m) + ": gives " + std::to_string(n) + " sections");
    for (long j = 1; j < n; ++j) x.push_back(length_m * static_cast<double>(j) / static_cast<double>(n));
  }
  x.push_back(length_m);
  return x;
}

}  // namespace

const char* to_string(R2Rule rule) {
  switch (rule) {
    case R2Rule::kAuto: return "auto";
    case R2Rule::kAsGiven: return "as-given";
    case R2Rule::kHalve: return "halve";
  }
  return "?";
}

TtobenchTrack read_ttobench_track(const std::string& path) {
  const DataFile f = load(path, "track");
  TtobenchTrack t;
  std::tie(t.id, t.version) = metadata(f);
  const json& stops = f.at(f.doc, "stops", "");
  const double stop_factor =
      unit_factor(f, "'stops'", f.text(f.at(stops, "unit", "stops."), "stops.unit"), {{"m", 1.0}, {"km", 1000.0}});
  const json& values = f.at(stops, "values", "stops.");
  if (!values.is_array() || values.size() < 2) f.fail("'stops'.values: expected at least 2 positions (0 and the length)");
  for (std::size_t i = 0; i < values.size(); ++i) {
    const std::string at = "'stops'.values[" + std::to_string(i) + "]";
    const double x = f.number(values[i], at) * stop_factor;
    if (i == 0 && x != 0.0) f.fail(at + " = " + format_number(x) + ": the first stop must be at 0");
    if (i > 0 && !(x > t.stops_m.back())) f.fail(at + " = " + format_number(x) + ": stops must increase strictly");
    t.stops_m.push_back(x);
  }
  // Gradients may be left out (level track); TTOBench's speed limits are required, but a file
  // without them is read as unlimited.
  if (f.doc.contains("gradients")) {
    t.gradients_permille = profile(f, "gradients", "slope", {{"permil", 1.0}, {"per mille", 1.0}, {"%", 10.0}});
  }
  if (f.doc.contains("speed limits")) {
    t.speed_limits_kmh = profile(f, "speed limits", "velocity", {{"km/h", 1.0}, {"m/s", 3.6}});
    for (std::size_t i = 0; i < t.speed_limits_kmh.size(); ++i) {
      if (!(t.speed_limits_kmh[i].second > 0.0)) {
        f.fail("'speed limits'.values[" + std::to_string(i) + "] = " + format_number(t.speed_limits_kmh[i].second) +
               " km/h: must be > 0");
      }
    }
  }
  for (const auto* rows : {&t.gradients_permille, &t.speed_limits_kmh}) {
    if (!rows->empty() && !(rows->back().first < t.stops_m.back())) {
      f.fail("a profile row at " + format_number(rows->back().first) + " m is not inside the line [0, " +
             format_number(t.stops_m.back()) + ")");
    }
  }
  return t;
}

TtobenchTrain read_ttobench_train(const std::string& path, R2Rule rule) {
  const DataFile f = load(path, "train");
  TtobenchTrain t;
  std::tie(t.id, t.version) = metadata(f);
  TrainInput& in = t.input;
  const double mass = quantity(f, "mass", {{"kg", 1.0}, {"t", 1000.0}});
  in.mass_kg = mass;
  in.rho = optional_quantity(f, "rho", {{"%", 0.01}, {"-", 1.0}}).value_or(0.0);
  const auto force = std::initializer_list<std::pair<const char*, double>>{{"kN", 1000.0}, {"N", 1.0}};
  in.power_w = quantity(f, "max traction power", {{"kW", 1000.0}, {"W", 1.0}, {"MW", 1e6}});
  in.max_force_n = quantity(f, "max traction force", force);
  in.max_speed_kmh = quantity(f, "max speed", {{"km/h", 1.0}, {"m/s", 3.6}});
  // The brake: the regenerative and pneumatic forces together, unless the comfort limit on the
  // deceleration binds first (then that deceleration, per unit effective mass as `brake`).
  const double brake_n = quantity(f, "max reg braking force", force) + optional_quantity(f, "max pn braking force", force).value_or(0.0);
  const std::optional<double> decel = optional_quantity(f, "max deceleration", {{"m/s^2", 1.0}});
  const double effective_kg = mass * (1.0 + *in.rho);
  if (decel && *decel * effective_kg <= brake_n) {
    in.brake_mps2 = *decel;
  } else {
    in.brake_n = brake_n;
  }
  // Davis coefficients to N, N/(m/s), N/(m/s)^2.
  const double r0 = quantity(f, "rolling resistance r0", force);
  const double r1 = quantity(f, "rolling resistance r1", {{"kN/(km/h)", 3600.0}, {"N/(km/h)", 3.6}, {"N/(m/s)", 1.0}, {"kN/(m/s)", 1000.0}});
  const double r2_file = quantity(f, "rolling resistance r2",
                                  {{"kN/(km/h)^2", 12960.0}, {"N/(km/h)^2", 12.96}, {"N/(m/s)^2", 1.0}, {"kN/(m/s)^2", 1000.0}});
  // The r2 caveat (ORIGIN.md): TTOBench derives the coefficients from the Sauthoff formula as
  // its value and first and second derivatives at v = 0, so that r2 = R''(0) is twice the
  // quadratic coefficient. Where r0, r1 and r2 / 2 are that formula's coefficients (to 1e-4),
  // r2 is halved: the Davis polynomial is then the Sauthoff formula itself.
  double r2 = r2_file;
  std::string why;
  if (f.doc.contains("num coaches")) {
    const double coaches = quantity(f, "num coaches", {{"-", 1.0}});
    const std::array<double, 3> c = sauthoff_kn(mass, coaches);
    const bool sauthoff = close_rel(r0, c[0] * 1000.0, 1e-4) && close_rel(r1, c[1] * 3600.0, 1e-4) &&
                          close_rel(r2_file, 2.0 * c[2] * 12960.0, 1e-4);
    why = sauthoff ? "r0, r1 and r2/2 are the Sauthoff formula's coefficients for " + format_number(coaches) +
                         " coaches (r2 is its second derivative)"
                   : "r0, r1, r2 are not the Sauthoff formula's for " + format_number(coaches) + " coaches";
    t.r2_halved = sauthoff;
  } else {
    why = "no 'num coaches': not checked against the Sauthoff formula";
  }
  if (rule == R2Rule::kAsGiven) t.r2_halved = false;
  if (rule == R2Rule::kHalve) t.r2_halved = true;
  if (t.r2_halved) r2 = r2_file / 2.0;
  t.r2_note = std::string("r2 ") + (t.r2_halved ? "halved" : "as given") + " (--r2 " + to_string(rule) + "; " + why + ")";
  in.davis_n = std::array<double, 3>{r0, r1, r2};
  return t;
}

Leg leg_of(const TtobenchTrack& track, int from, int to) {
  const int last = static_cast<int>(track.stops_m.size()) - 1;
  if (from < 0 || from > last) {
    throw ScenarioError("--from-stop = " + std::to_string(from) + ": track " + track.id + " has stops 0.." + std::to_string(last));
  }
  if (to < 0 || to > last) {
    throw ScenarioError("--to-stop = " + std::to_string(to) + ": track " + track.id + " has stops 0.." + std::to_string(last));
  }
  if (!(to > from)) {
    throw ScenarioError("--to-stop = " + std::to_string(to) + ": must be after --from-stop = " + std::to_string(from) +
                        " (trains run towards increasing positions)");
  }
  const double a = track.stops_m[static_cast<std::size_t>(from)], b = track.stops_m[static_cast<std::size_t>(to)];
  Leg leg;
  leg.length_m = b - a;
  const auto clip = [&](const std::vector<std::pair<double, double>>& rows) {
    std::vector<std::pair<double, double>> out;
    for (const auto& [x, v] : rows) {
      if (x >= b) break;
      if (x <= a) {
        out.assign(1, {0.0, v});  // the row in force at the leg's start
      } else if (out.empty() || out.back().second != v) {
        out.emplace_back(x - a, v);
      }
    }
    return out;
  };
  leg.gradients_permille = clip(track.gradients_permille);
  leg.speed_limits_kmh = clip(track.speed_limits_kmh);
  return leg;
}

Track track_of(const Leg& leg, const std::vector<double>& signals_m) {
  Track t;
  t.signals_m = signals_m;
  for (const auto& [x, g] : leg.gradients_permille) t.gradients.push_back({x, g});
  // As the scenario reader converts a limit (app/scenario.cpp), so that the two agree exactly.
  for (const auto& [x, v] : leg.speed_limits_kmh) t.speed_limits.push_back({x, v / 3.6});
  return t;
}

double fastest_journey_s(const Train& train, const Track& track, const std::string& who) {
  const FastestRun run = fastest_run(PhaseIntegrals(train), track);
  if (!run.ok()) {
    throw ScenarioError("the " + who + " cannot run the leg (" + to_string(run.status) + "): " + run.message);
  }
  return run.journey_time_s();
}

std::string import_ttobench(const ImportArgs& a) {
  if (a.format != "ttobench") throw ScenarioError("import: unknown data set '" + a.format + "' (known: ttobench)");
  R2Rule rule = R2Rule::kAuto;
  if (a.r2 == "as-given") rule = R2Rule::kAsGiven;
  else if (a.r2 == "halve") rule = R2Rule::kHalve;
  else if (a.r2 != "auto") throw ScenarioError("--r2 = '" + a.r2 + "': must be auto, as-given or halve");
  if (a.journey_time_s.has_value() == a.journey_factor.has_value()) {
    throw ScenarioError(a.journey_time_s ? "--journey-time and --journey-factor both given: use one"
                                         : "give the leader's journey: --journey-time S or --journey-factor F");
  }
  const auto check_factor = [](const char* flag, double f) {
    if (!(std::isfinite(f) && f > 1.0)) {
      throw ScenarioError(std::string(flag) + " = " + format_number(f) +
                          ": must be > 1 (a multiple of the fastest run's time)");
    }
  };
  if (a.journey_factor) check_factor("--journey-factor", *a.journey_factor);
  if (a.journey_time_s && !(std::isfinite(*a.journey_time_s) && *a.journey_time_s > 0.0)) {
    throw ScenarioError("--journey-time = " + format_number(*a.journey_time_s) + ": must be finite and > 0 (s)");
  }
  if (a.follower_depart_s && !(std::isfinite(*a.follower_depart_s) && *a.follower_depart_s >= 0.0)) {
    throw ScenarioError("--follower-depart = " + format_number(*a.follower_depart_s) + ": must be finite and >= 0 (s)");
  }
  if (a.follower_journey_factor) check_factor("--follower-journey-factor", *a.follower_journey_factor);

  const TtobenchTrack data = read_ttobench_track(a.track_path);
  const int last = static_cast<int>(data.stops_m.size()) - 1;
  const Leg leg = leg_of(data, a.from_stop.value_or(0), a.to_stop.value_or(last));
  const Track track = track_of(leg, signals_of(a, leg.length_m));

  const TtobenchTrain lead = read_ttobench_train(a.train_path, rule);
  const TtobenchTrain follow = a.follower_train_path ? read_ttobench_train(*a.follower_train_path, rule) : lead;
  // The data as scenario keys, converted as the scenario reader will: a value outside ttsep's
  // supported ranges is named by its key and its file.
  const auto model_of = [](const TtobenchTrain& t, const std::string& path, const char* role) {
    try {
      return to_model_train(t.input, role);
    } catch (const ScenarioError& e) {
      throw ScenarioError(path + " (" + t.id + " as the " + role + "'s scenario keys): " + e.what());
    }
  };
  const Train lead_model = model_of(lead, a.train_path, "leader");
  const Train follow_model = model_of(follow, a.follower_train_path.value_or(a.train_path), "follower");

  const double lead_fastest_s = fastest_journey_s(lead_model, track, "leader (" + lead.id + ")");
  const double follow_fastest_s = fastest_journey_s(follow_model, track, "follower (" + follow.id + ")");
  const double lead_journey_s = a.journey_time_s ? *a.journey_time_s : *a.journey_factor * lead_fastest_s;
  double follow_journey_s = lead_journey_s;
  if (a.follower_journey_factor) {
    follow_journey_s = *a.follower_journey_factor * follow_fastest_s;
  } else if (a.journey_factor) {
    follow_journey_s = *a.journey_factor * follow_fastest_s;
  }
  // Below a fastest run the train could not keep its journey time: refused here, where the flag
  // that caused it is known.
  if (a.journey_time_s && lead_journey_s < lead_fastest_s) {
    throw ScenarioError("--journey-time = " + format_number(lead_journey_s) + ": below the leader's fastest run on the leg (" +
                        format_number(lead_fastest_s) + " s)");
  }
  if (!a.journey_factor && !a.follower_journey_factor && follow_journey_s < follow_fastest_s) {
    throw ScenarioError("--journey-time = " + format_number(follow_journey_s) + " (also the follower's): below the follower's fastest run on the leg (" +
                        format_number(follow_fastest_s) + " s); give --follower-journey-factor");
  }
  // Without --follower-depart: long enough for the leader, at its average speed, to cross the
  // longest section twice (capped at its journey): a start, not an optimum.
  double longest_m = 0.0;
  for (std::size_t j = 1; j < track.signals_m.size(); ++j) longest_m = std::max(longest_m, track.signals_m[j] - track.signals_m[j - 1]);
  const double depart_s = a.follower_depart_s ? *a.follower_depart_s
                                              : std::min(lead_journey_s, std::ceil(2.0 * lead_journey_s * longest_m / leg.length_m));

  const int from = a.from_stop.value_or(0), to = a.to_stop.value_or(last);
  std::ostringstream o;
  const auto one_line = [](std::string s) {
    std::replace(s.begin(), s.end(), '\n', ' ');
    return s;
  };
  o << "# Imported by `ttsep import ttobench` (docs/real-lines.md) from TTOBench (BSD 2-Clause; data/ttobench/LICENSE)\n"
    << "#   " << one_line(a.command_line) << "\n"
    << "# track " << data.id << " (" << data.version << "): stop " << from << " at " << format_number(data.stops_m[from])
    << " m to stop " << to << " at " << format_number(data.stops_m[to]) << " m"
    << (to - from > 1 ? " (passing " + std::to_string(to - from - 1) + " stops without stopping)" : "")
    << "; positions from the leg's start\n"
    << "# leader " << lead.id << " (" << lead.version << "): " << lead.r2_note << "\n"
    << "# follower " << follow.id << " (" << follow.version << "): " << follow.r2_note << "\n"
    << "# fastest runs (inner/fastest_run.hpp): leader " << format_number(lead_fastest_s) << " s, follower "
    << format_number(follow_fastest_s) << " s\n";
  o << "name = \"" << data.id << (from != 0 || to != last ? "-" + std::to_string(from) + "-" + std::to_string(to) : "")
    << "-" << lead.id << (follow.id != lead.id ? "-" + follow.id : "") << "\"\n\n";
  o << "[track]\nsignals = [" << list_text(track.signals_m) << "]\n";
  if (!leg.gradients_permille.empty()) o << "gradient = " << rows_text(leg.gradients_permille) << "   # [x m, per mille]\n";
  if (!leg.speed_limits_kmh.empty()) o << "speed_limit = " << rows_text(leg.speed_limits_kmh) << "   # [x m, km/h]\n";
  o << "\n[leader]\n" << to_toml(lead.input) << "journey_time = " << format_number(lead_journey_s);
  if (a.journey_factor) o << "   # " << format_number(*a.journey_factor) << " x the fastest run";
  o << "\n\n[follower]\n" << to_toml(follow.input) << "depart = " << format_number(depart_s) << "\n"
    << "journey_time = " << format_number(follow_journey_s) << "\n";
  const std::string text = o.str();
  try {
    (void)parse_scenario(text, a.out_path);
  } catch (const ScenarioError& e) {
    throw ScenarioError(std::string("the imported scenario is not valid: ") + e.what());
  }
  return text;
}

int run_import(const ImportArgs& args, std::ostream& out, std::ostream& err) {
  return run_guarded(
      [&] {
        const std::string text = import_ttobench(args);
        std::ofstream f(args.out_path, std::ios::binary | std::ios::trunc);
        f << text;
        f.close();
        if (!f) throw ScenarioError("--out = '" + args.out_path + "': cannot be written");
        const Scenario sc = parse_scenario(text, args.out_path);
        out << "wrote " << args.out_path << ": '" << sc.name << "', " << format_number(sc.track.length_m()) << " m, "
            << sc.n_sections() << " sections, " << sc.track.gradients.size() << " gradient rows, "
            << sc.track.speed_limits.size() << " speed-limit rows; leader journey " << format_number(sc.leader_journey_s)
            << " s, follower departs " << format_number(sc.follower_depart_s) << " s, journey "
            << format_number(sc.follower_journey_s) << " s\n";
        return kExitOk;
      },
      err);
}

}  // namespace ttsep::app
