#include "app/scenario.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <sstream>

#include "app/toml_input.hpp"
#include "app/train_input.hpp"
#include "inner/fastest_run.hpp"
#include "inner/phase_integrals.hpp"
#include "inner/single_train_solver.hpp"
#include "outer/timetable.hpp"

namespace ttsep::app {

namespace {

constexpr std::string_view kDefaultScenarioToml = R"toml(# The seed paper's example (docs/theory.md §7).
name = "seed-example"

[track]
signals = [0.0, 20000.0, 84000.0, 132000.0, 144000.0]   # metres, x_0..x_n

[leader]
power = 3.0                        # P, W/kg
brake = 0.3                        # Q, m/s^2
resistance = [6.75e-3, 0.0, 5e-5]  # r0, r1, r2
journey_time = 7200.0              # s, departs at t = 0

[follower]
power = 3.0
brake = 0.3
resistance = [6.75e-3, 0.0, 5e-5]
depart = 1200.0                    # s; this is s_1
journey_time = 7200.0

[times]                            # optional: s_0 .. s_{n+1}
s = [0.0, 1200.0, 3600.0, 6000.0, 7200.0, 8400.0]
)toml";

// Builds error messages that start with the source name.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw ScenarioError(source_ + ": " + what);
  }

  static std::string describe(const toml::node& node) {
    if (const auto* s = node.as_string()) return "\"" + s->get() + "\"";
    if (const auto* i = node.as_integer()) return std::to_string(i->get());
    if (const auto* f = node.as_floating_point()) return format_number(f->get());
    if (const auto* b = node.as_boolean()) return b->get() ? "true" : "false";
    if (node.is_table()) return "a table";
    std::ostringstream os;
    node.visit([&os](const auto& n) { os << n; });
    std::string text = os.str();
    std::replace(text.begin(), text.end(), '\n', ' ');
    return text;
  }

  static std::string type_name(const toml::node& node) {
    switch (node.type()) {
      case toml::node_type::table: return "table";
      case toml::node_type::array: return "array";
      case toml::node_type::string: return "string";
      case toml::node_type::integer: return "integer";
      case toml::node_type::floating_point: return "float";
      case toml::node_type::boolean: return "boolean";
      case toml::node_type::date: return "date";
      case toml::node_type::time: return "time";
      case toml::node_type::date_time: return "date-time";
      default: return "unknown";
    }
  }

  // Every key of `table` must be in `allowed`.
  void check_keys(const toml::table& table, const std::string& prefix,
                  std::initializer_list<std::string_view> allowed) const {
    check_keys(table, prefix, std::vector<std::string_view>(allowed));
  }
  void check_keys(const toml::table& table, const std::string& prefix,
                  const std::vector<std::string_view>& allowed) const {
    for (const auto& [key, node] : table) {
      if (std::find(allowed.begin(), allowed.end(), key.str()) == allowed.end()) {
        std::string known;
        for (auto a : allowed) known += (known.empty() ? "" : ", ") + std::string(a);
        fail("unknown key '" + join(prefix, std::string(key.str())) + "' (allowed: " + known +
             ")");
      }
    }
  }

  const toml::table& table(const toml::table& parent, const std::string& prefix,
                           std::string_view key) const {
    const toml::node* node = parent.get(key);
    const std::string field = join(prefix, std::string(key));
    if (!node) fail("missing required table [" + field + "]");
    if (!node->is_table()) {
      fail(field + " = " + describe(*node) + ": expected a table, got " + type_name(*node));
    }
    return *node->as_table();
  }

  const toml::node* optional(const toml::table& parent, std::string_view key) const {
    return parent.get(key);
  }

  const toml::node& required(const toml::table& parent, const std::string& prefix,
                             std::string_view key) const {
    const toml::node* node = parent.get(key);
    if (!node) fail("missing required key '" + join(prefix, std::string(key)) + "'");
    return *node;
  }

  // A float or an integer (converted).
  double number(const toml::node& node, const std::string& field) const {
    if (const auto* f = node.as_floating_point()) return f->get();
    if (const auto* i = node.as_integer()) return static_cast<double>(i->get());
    fail(field + " = " + describe(node) + ": expected a number, got " + type_name(node));
  }

  double number(const toml::table& parent, const std::string& prefix, std::string_view key) const {
    return number(required(parent, prefix, key), join(prefix, std::string(key)));
  }

  std::vector<double> numbers(const toml::table& parent, const std::string& prefix,
                              std::string_view key) const {
    const std::string field = join(prefix, std::string(key));
    const toml::node& node = required(parent, prefix, key);
    const auto* array = node.as_array();
    if (!array) {
      fail(field + " = " + describe(node) + ": expected an array of numbers, got " +
           type_name(node));
    }
    std::vector<double> out;
    out.reserve(array->size());
    for (std::size_t i = 0; i < array->size(); ++i) {
      out.push_back(number((*array)[i], field + "[" + std::to_string(i) + "]"));
    }
    return out;
  }

  std::string string(const toml::node& node, const std::string& field) const {
    if (const auto* s = node.as_string()) return s->get();
    fail(field + " = " + describe(node) + ": expected a string, got " + type_name(node));
  }

  static std::string join(const std::string& prefix, const std::string& key) {
    return prefix.empty() ? key : prefix + "." + key;
  }

  const std::string& source() const { return source_; }

 private:
  std::string source_;
};

void require_positive(const Reader& r, const std::string& field, double value) {
  if (!(std::isfinite(value) && value > 0.0)) {
    r.fail(field + " = " + format_number(value) + ": must be finite and > 0");
  }
}

void require_non_negative(const Reader& r, const std::string& field, double value) {
  if (!(std::isfinite(value) && value >= 0.0)) {
    r.fail(field + " = " + format_number(value) + ": must be finite and >= 0");
  }
}

// The ranges ttsep supports (README, "Supported ranges"; a train's are in app/train_input.cpp):
// outside them the times lose their digits (depart 1e308).
struct Range {
  double lo, hi;
  const char* unit;
};
constexpr Range kSectionRange{10.0, 1e5, "m"};
constexpr Range kTimeRange{0.0, 1e6, "s"};
// A journey time must exceed the train's fastest run by this fraction: closer to it the
// single journey's hold speed nears the top speed and its Newton iteration stops converging.
constexpr double kJourneyMargin = 0.01;

void require_in(const Reader& r, const std::string& field, double value, const Range& range,
                bool zero_allowed = false) {
  if (zero_allowed && value == 0.0) return;
  if (!(value >= range.lo && value <= range.hi)) {
    r.fail(field + " = " + format_number(value) + ": outside the supported range [" +
           format_number(range.lo) + ", " + format_number(range.hi) + "] " + range.unit +
           (zero_allowed ? " (or 0)" : ""));
  }
}

// Below the fastest run a train is infeasible (the solver says so, exit 1). Just above it
// ttsep does not promise a result: such a journey time is accepted only when the train alone
// is solved (a cheap single solve; bench/scenarios/reference-line16.toml is 0.64 % above), and
// refused up front otherwise, so that a valid-looking file never ends in a bare not_converged.
void require_journey_margin(const Reader& r, const std::string& field, double journey_s,
                            const Train& train, const Track& track) {
  const FastestRun fastest = fastest_run(PhaseIntegrals(train), track);
  // A train that cannot drive the line (it stalls, cannot start or cannot brake) has no fastest
  // time to be close to: its solve is `infeasible` with the reason and optimize names the train
  // (docs/real-lines.md), so there is no margin to check here, rather than comparisons with NaN.
  if (!fastest.ok()) return;
  const double fastest_s = fastest.journey_time_s();
  const double need_s = fastest_s * (1.0 + kJourneyMargin);
  if (journey_s >= fastest_s && journey_s < need_s &&
      !SingleTrainSolver().solve(train, track, TimeWindows::unconstrained(track.n_sections(), 0.0, journey_s))
           .ok()) {
    r.fail(field + " = " + format_number(journey_s) + ": too close to the train's fastest run (" +
           format_number(fastest_s) + " s); ttsep supports journey times >= " +
           format_number(need_s) + " s (1 % above it); this one is not solved");
  }
}

// The keys of a train table ([leader], [follower], [[train]]) besides `extra` (its timing).
std::vector<std::string_view> train_keys(std::initializer_list<std::string_view> extra) {
  std::vector<std::string_view> keys = {"power", "power_w", "brake", "brake_n", "resistance", "davis_n",
                                        "max_force", "max_force_n", "max_speed", "mass", "rho"};
  keys.insert(keys.end(), extra.begin(), extra.end());
  return keys;
}

// [leader], [follower] or one [[train]]: the keys read into a TrainInput, then converted by
// to_model_train (app/train_input.hpp), the one place that knows the units.
Train read_train(const Reader& r, const toml::table& t, const std::string& prefix) {
  TrainInput in;
  const auto scalar = [&](std::string_view key, std::optional<double>& to) {
    if (const toml::node* node = t.get(key)) to = r.number(*node, prefix + "." + std::string(key));
  };
  const auto triple = [&](std::string_view key, std::optional<std::array<double, 3>>& to, const char* names) {
    if (!t.get(key)) return;
    const std::vector<double> v = r.numbers(t, prefix, key);
    if (v.size() != 3) {
      r.fail(prefix + "." + std::string(key) + " has " + std::to_string(v.size()) + " entries, expected 3 (" + names +
             ")");
    }
    to = std::array<double, 3>{v[0], v[1], v[2]};
  };
  scalar("mass", in.mass_kg);
  scalar("rho", in.rho);
  scalar("power", in.power_w_per_kg);
  scalar("power_w", in.power_w);
  scalar("brake", in.brake_mps2);
  scalar("brake_n", in.brake_n);
  triple("resistance", in.resistance, "r0, r1, r2");
  triple("davis_n", in.davis_n, "A N, B N/(m/s), C N/(m/s)^2");
  scalar("max_force", in.max_force_mps2);
  scalar("max_force_n", in.max_force_n);
  scalar("max_speed", in.max_speed_kmh);
  try {
    return to_model_train(in, prefix);
  } catch (const ScenarioError& e) {
    r.fail(e.what());
  }
}

// [track] gradient = [[x_m, per mille], ...] or speed_limit = [[x_m, km/h], ...]: the rows as
// (position, value) pairs; the values are checked here (finite; a limit > 0), the positions by
// Track::validate (sorted, first at 0, inside the line).
std::vector<std::pair<double, double>> read_profile(const Reader& r, const toml::table& track, std::string_view key,
                                                    const char* value_name) {
  std::vector<std::pair<double, double>> rows;
  const toml::node* node = track.get(key);
  if (!node) return rows;
  const std::string field = "track." + std::string(key);
  const toml::array* a = node->as_array();
  const std::string shape = std::string("[[position m, ") + value_name + "], ...]";
  if (!a) r.fail(field + " = " + Reader::describe(*node) + ": expected an array of rows " + shape);
  if (a->empty()) r.fail(field + " = []: give at least one row " + shape + " or leave the key out");
  for (std::size_t i = 0; i < a->size(); ++i) {
    const std::string at = field + "[" + std::to_string(i) + "]";
    const toml::array* row = (*a)[i].as_array();
    if (!row || row->size() != 2) {
      r.fail(at + " = " + Reader::describe((*a)[i]) + ": expected a row [position m, " + value_name + "]");
    }
    const double x = r.number((*row)[0], at + " position");
    const double v = r.number((*row)[1], at + " " + value_name);
    if (!std::isfinite(x)) r.fail(at + " position = " + format_number(x) + ": must be finite");
    if (!std::isfinite(v)) r.fail(at + " " + value_name + " = " + format_number(v) + ": must be finite");
    rows.emplace_back(x, v);
  }
  return rows;
}

// Appointed times must match the journey times to 1e-9 s.
bool same_time(double a, double b) { return std::abs(a - b) <= 1e-9; }

// [[train]]: the fleet in running order (docs/fleet.md). Names address trains in messages and
// campaign sweeps (train.<name>.power), so they are unique and made of [A-Za-z0-9_-].
void read_fleet(const Reader& r, const toml::table& root, Scenario& sc) {
  const toml::node& node = *root.get("train");
  const toml::array* a = node.as_array();
  if (!a || !a->is_array_of_tables()) {
    r.fail("train = " + Reader::describe(node) + ": expected an array of tables ([[train]] ...)");
  }
  if (a->size() < 2) {
    r.fail("[[train]] has " + std::to_string(a->size()) + " entr" + (a->size() == 1 ? "y" : "ies") +
           ", a fleet needs at least 2 trains");
  }
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::table& t = *(*a)[i].as_table();
    const std::string prefix = "train[" + std::to_string(i) + "]";
    r.check_keys(t, prefix, train_keys({"name", "depart", "journey_time"}));
    ScenarioTrain st;
    st.name = "train" + std::to_string(i + 1);
    if (const toml::node* name = r.optional(t, "name")) st.name = r.string(*name, prefix + ".name");
    if (st.name.empty() || st.name.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_-") !=
                               std::string::npos) {
      r.fail(prefix + ".name = \"" + st.name + "\": must be non-empty letters, digits, '_' or '-'");
    }
    for (const ScenarioTrain& other : sc.trains) {
      if (other.name == st.name) r.fail(prefix + ".name = \"" + st.name + "\": the name is used by an earlier train");
    }
    st.train = read_train(r, t, prefix);
    if (const toml::node* d = r.optional(t, "depart")) {
      st.depart_s = r.number(*d, prefix + ".depart");
    } else if (i > 0) {
      r.fail("missing required key '" + prefix + ".depart' (only the first train departs at 0 by default)");
    }
    require_non_negative(r, prefix + ".depart", st.depart_s);
    require_in(r, prefix + ".depart", st.depart_s, kTimeRange);
    if (i > 0 && !(st.depart_s > sc.trains.back().depart_s)) {
      r.fail(prefix + ".depart = " + format_number(st.depart_s) + ": must be after train[" + std::to_string(i - 1) +
             "].depart = " + format_number(sc.trains.back().depart_s) + " (running order)");
    }
    st.journey_s = r.number(t, prefix, "journey_time");
    require_positive(r, prefix + ".journey_time", st.journey_s);
    require_in(r, prefix + ".journey_time", st.journey_s, kTimeRange);
    require_journey_margin(r, prefix + ".journey_time", st.journey_s, st.train, sc.track);
    sc.trains.push_back(std::move(st));
  }
  sc.fleet_syntax = true;
  if (sc.n_trains() == 2) {
    sc.leader = sc.trains[0].train;
    sc.follower = sc.trains[1].train;
    sc.leader_journey_s = sc.trains[0].journey_s;
    sc.follower_depart_s = sc.trains[1].depart_s;
    sc.follower_journey_s = sc.trains[1].journey_s;
  }
}

}  // namespace

std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buf[64];
  const auto result = std::to_chars(buf, buf + sizeof buf, value);
  return std::string(buf, result.ptr);
}

std::string_view default_scenario_toml() { return kDefaultScenarioToml; }

Scenario default_scenario() { return parse_scenario(kDefaultScenarioToml, "<default scenario>"); }

Scenario parse_scenario(std::string_view toml_text, const std::string& source) {
  const Reader r(source);
  const toml::table root = parse_toml_document(toml_text, source);

  r.check_keys(root, "", {"name", "track", "leader", "follower", "train", "times"});

  Scenario sc;
  if (const toml::node* name = r.optional(root, "name")) {
    sc.name = r.string(*name, "name");
  } else {
    // Without a name: the file's stem.
    std::string stem = source;
    if (auto slash = stem.find_last_of('/'); slash != std::string::npos) stem.erase(0, slash + 1);
    if (auto dot = stem.rfind('.'); dot != std::string::npos && dot > 0) stem.erase(dot);
    sc.name = stem;
  }

  // [track]
  const toml::table& track = r.table(root, "", "track");
  r.check_keys(track, "track", {"signals", "gradient", "speed_limit"});
  sc.track.signals_m = r.numbers(track, "track", "signals");
  {
    const auto& x = sc.track.signals_m;
    if (x.size() < 2) {
      r.fail("track.signals has " + std::to_string(x.size()) +
             " entries, expected at least 2 (x_0 = 0 < ... < x_n)");
    }
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (!std::isfinite(x[i])) {
        r.fail("track.signals[" + std::to_string(i) + "] = " + format_number(x[i]) +
               ": must be finite");
      }
    }
    if (x[0] != 0.0) r.fail("track.signals[0] = " + format_number(x[0]) + ": must be 0");
    for (std::size_t i = 1; i < x.size(); ++i) {
      if (!(x[i] > x[i - 1])) {
        r.fail("track.signals[" + std::to_string(i) + "] = " + format_number(x[i]) +
               ": must be > track.signals[" + std::to_string(i - 1) +
               "] = " + format_number(x[i - 1]) + " (strictly increasing)");
      }
    }
    for (const auto& [x_m, permille] : read_profile(r, track, "gradient", "per mille"))
      sc.track.gradients.push_back({x_m, permille});
    const auto limits = read_profile(r, track, "speed_limit", "km/h");
    for (std::size_t i = 0; i < limits.size(); ++i) {
      if (!(limits[i].second > 0.0)) {
        r.fail("track.speed_limit[" + std::to_string(i) + "] km/h = " + format_number(limits[i].second) +
               ": must be > 0");
      }
      sc.track.speed_limits.push_back({limits[i].first, limits[i].second / 3.6});
    }
    if (const std::string msg = sc.track.validate("track.signals"); !msg.empty()) r.fail(msg);
    for (std::size_t i = 1; i < x.size(); ++i) {
      const double length = x[i] - x[i - 1];
      if (!(length >= kSectionRange.lo && length <= kSectionRange.hi)) {
        r.fail("track.signals[" + std::to_string(i) + "] = " + format_number(x[i]) + ": section " +
               std::to_string(i) + " is " + format_number(length) + " m long, outside the supported range [" +
               format_number(kSectionRange.lo) + ", " + format_number(kSectionRange.hi) + "] m");
      }
    }
  }

  if (root.get("train")) {
    if (root.get("leader") || root.get("follower")) {
      r.fail("[[train]] and [leader]/[follower] both given: use one (the fleet, or its two-train shorthand)");
    }
    read_fleet(r, root, sc);
  } else {
    // [leader]
    const toml::table& leader = r.table(root, "", "leader");
    r.check_keys(leader, "leader", train_keys({"journey_time"}));
    sc.leader = read_train(r, leader, "leader");
    sc.leader_journey_s = r.number(leader, "leader", "journey_time");
    require_positive(r, "leader.journey_time", sc.leader_journey_s);
    require_in(r, "leader.journey_time", sc.leader_journey_s, kTimeRange);
    require_journey_margin(r, "leader.journey_time", sc.leader_journey_s, sc.leader, sc.track);

    // [follower]
    const toml::table& follower = r.table(root, "", "follower");
    r.check_keys(follower, "follower", train_keys({"depart", "journey_time"}));
    sc.follower = read_train(r, follower, "follower");
    sc.follower_depart_s = r.number(follower, "follower", "depart");
    require_non_negative(r, "follower.depart", sc.follower_depart_s);
    require_in(r, "follower.depart", sc.follower_depart_s, kTimeRange);
    sc.follower_journey_s = r.number(follower, "follower", "journey_time");
    require_positive(r, "follower.journey_time", sc.follower_journey_s);
    require_in(r, "follower.journey_time", sc.follower_journey_s, kTimeRange);
    require_journey_margin(r, "follower.journey_time", sc.follower_journey_s, sc.follower, sc.track);
    sc.trains = {ScenarioTrain{"leader", sc.leader, 0.0, sc.leader_journey_s},
                 ScenarioTrain{"follower", sc.follower, sc.follower_depart_s, sc.follower_journey_s}};
  }

  // [times] (optional): s for two trains, pairs for a fleet (either for a fleet of two).
  if (root.get("times")) {
    const toml::table& times = r.table(root, "", "times");
    r.check_keys(times, "times", {"s", "pairs"});
    if (times.get("s") && times.get("pairs")) r.fail("times.s and times.pairs both given: use one");
    std::vector<std::vector<double>> pairs;
    if (times.get("s") || (!times.get("pairs") && sc.n_trains() == 2)) {
      if (sc.n_trains() != 2) {
        r.fail("times.s is the two-train form; this fleet has " + std::to_string(sc.n_trains()) +
               " trains: give times.pairs = [[...], ...] (one array per consecutive pair)");
      }
      pairs.push_back(r.numbers(times, "times", "s"));
    } else {
      const toml::node& node = r.required(times, "times", "pairs");
      const toml::array* a = node.as_array();
      if (!a) r.fail("times.pairs = " + Reader::describe(node) + ": expected an array of arrays of numbers");
      if (a->size() != static_cast<std::size_t>(sc.n_trains() - 1)) {
        r.fail("times.pairs has " + std::to_string(a->size()) + " entries, expected " +
               std::to_string(sc.n_trains() - 1) + " (one per consecutive pair of the " +
               std::to_string(sc.n_trains()) + " trains)");
      }
      for (std::size_t p = 0; p < a->size(); ++p) {
        const std::string field = "times.pairs[" + std::to_string(p) + "]";
        const toml::array* row = (*a)[p].as_array();
        if (!row) r.fail(field + " = " + Reader::describe((*a)[p]) + ": expected an array of numbers");
        std::vector<double> v;
        for (std::size_t i = 0; i < row->size(); ++i) {
          v.push_back(r.number((*row)[i], field + "[" + std::to_string(i) + "]"));
        }
        pairs.push_back(std::move(v));
      }
    }
    for (std::size_t p = 0; p < pairs.size(); ++p) {
      const std::string field = times.get("s") ? std::string("times.s") : "times.pairs[" + std::to_string(p) + "]";
      try {
        validate_pair_times(sc, static_cast<int>(p), pairs[p], field);
      } catch (const ScenarioError& e) {
        r.fail(e.what());
      }
    }
    if (sc.n_trains() == 2) sc.times = pairs.front();
    sc.pair_times = std::move(pairs);
  }
  return sc;
}

Scenario load_scenario(const std::string& path) {
  std::string text;
  try {
    text = read_input_file(path);
  } catch (const ScenarioError& e) {
    throw ScenarioError(std::string("scenario file ") + e.what());
  }
  return parse_scenario(text, path);
}

namespace {
// Appointed times, two-train or a fleet's pair: every entry finite, strictly increasing.
void check_finite_increasing(const std::vector<double>& s, const std::string& field) {
  auto at = [&](std::size_t i) { return field + "[" + std::to_string(i) + "]"; };
  auto value = [&](std::size_t i) { return at(i) + " = " + format_number(s[i]); };
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!std::isfinite(s[i])) throw ScenarioError(value(i) + ": must be finite");
  }
  for (std::size_t i = 1; i < s.size(); ++i) {
    if (!(s[i] > s[i - 1])) {
      throw ScenarioError(value(i) + ": must be > " + at(i - 1) + " = " + format_number(s[i - 1]) +
                          " (strictly increasing)");
    }
  }
}
}  // namespace

void validate_times(const Scenario& sc, const std::vector<double>& s, const std::string& field) {
  const int n = sc.n_sections();
  const std::size_t expected = static_cast<std::size_t>(n) + 2;
  auto at = [&](std::size_t i) { return field + "[" + std::to_string(i) + "]"; };
  auto value = [&](std::size_t i) { return at(i) + " = " + format_number(s[i]); };

  if (s.size() != expected) {
    throw ScenarioError(field + " has " + std::to_string(s.size()) + " entries, expected " +
                        std::to_string(expected) + " (s_0..s_{n+1})");
  }
  check_finite_increasing(s, field);
  if (!same_time(s[0], 0.0)) throw ScenarioError(value(0) + ": must be 0 (the leader departs)");
  if (!same_time(s[1], sc.follower_depart_s)) {
    throw ScenarioError(value(1) + ": must equal follower.depart = " +
                        format_number(sc.follower_depart_s));
  }
  const auto un = static_cast<std::size_t>(n);
  if (!same_time(s[un], sc.leader_journey_s)) {
    throw ScenarioError(value(un) + ": must equal leader.journey_time = " +
                        format_number(sc.leader_journey_s) + " (s_n is the leader's arrival)");
  }
  if (!same_time(s[un + 1], sc.follower_arrive_s())) {
    throw ScenarioError(value(un + 1) + ": must equal follower.depart + follower.journey_time = " +
                        format_number(sc.follower_arrive_s()) +
                        " (s_{n+1} is the follower's arrival)");
  }
}

void validate_pair_times(const Scenario& sc, int pair, const std::vector<double>& s,
                         const std::string& field) {
  const int n = sc.n_sections();
  const std::size_t expected = static_cast<std::size_t>(n) + 2;
  auto at = [&](std::size_t i) { return field + "[" + std::to_string(i) + "]"; };
  auto value = [&](std::size_t i) { return at(i) + " = " + format_number(s[i]); };
  if (sc.two_train() && !sc.fleet_syntax) {
    validate_times(sc, s, field);
    return;
  }
  const ScenarioTrain& a = sc.trains[static_cast<std::size_t>(pair)];
  const ScenarioTrain& b = sc.trains[static_cast<std::size_t>(pair) + 1];
  const std::string ta = "train[" + std::to_string(pair) + "]", tb = "train[" + std::to_string(pair + 1) + "]";
  if (s.size() != expected) {
    throw ScenarioError(field + " has " + std::to_string(s.size()) + " entries, expected " +
                        std::to_string(expected) + " (s_0..s_{n+1} of trains '" + a.name + "' and '" +
                        b.name + "')");
  }
  check_finite_increasing(s, field);
  const auto un = static_cast<std::size_t>(n);
  const struct {
    std::size_t i;
    double want;
    std::string what;
  } fixed[] = {{0, a.depart_s, ta + ".depart"},
               {1, b.depart_s, tb + ".depart"},
               {un, a.arrive_s(), ta + ".depart + " + ta + ".journey_time"},
               {un + 1, b.arrive_s(), tb + ".depart + " + tb + ".journey_time"}};
  for (const auto& f : fixed) {
    if (!same_time(s[f.i], f.want)) {
      throw ScenarioError(value(f.i) + ": must equal " + f.what + " = " + format_number(f.want));
    }
  }
}

std::vector<double> parse_times_list(const std::string& text) {
  std::vector<double> out;
  auto trim = [](std::string_view v) {
    const auto* ws = " \t\r\n";
    const auto b = v.find_first_not_of(ws);
    if (b == std::string_view::npos) return std::string_view{};
    return v.substr(b, v.find_last_not_of(ws) - b + 1);
  };
  if (trim(text).empty()) throw ScenarioError("--times is empty: expected a,b,c (s_0..s_{n+1})");

  std::size_t start = 0;
  for (int item = 1;; ++item) {
    const std::size_t comma = text.find(',', start);
    const std::string_view raw =
        std::string_view(text).substr(start, comma == std::string::npos ? std::string::npos
                                                                        : comma - start);
    std::string_view v = trim(raw);
    const std::string shown = "--times item " + std::to_string(item) + " '" + std::string(v) + "'";
    if (v.empty()) throw ScenarioError(shown + " is empty: expected a number");
    std::string_view digits = v;
    if (digits.front() == '+') digits.remove_prefix(1);
    double d = 0.0;
    const auto result = std::from_chars(digits.data(), digits.data() + digits.size(), d);
    if (digits.empty() || result.ec != std::errc() ||
        result.ptr != digits.data() + digits.size()) {
      throw ScenarioError(shown + " is not a number");
    }
    if (!std::isfinite(d)) throw ScenarioError(shown + " is not a finite number");
    out.push_back(d);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

// The two trains' windows come from the timetable seam (outer/timetable.hpp), as in a search.
namespace {
outer::Timetable two_train_timetable(const Scenario& sc) {
  return outer::Timetable(sc.n_sections(), {0.0, sc.follower_depart_s}, {sc.leader_journey_s, sc.follower_arrive_s()});
}
}  // namespace

TimeWindows leader_windows(const Scenario& sc, const std::optional<std::vector<double>>& times) {
  if (!times) return TimeWindows::unconstrained(sc.n_sections(), 0.0, sc.leader_journey_s);
  return two_train_timetable(sc).windows(0, *times);
}

TimeWindows follower_windows(const Scenario& sc, const std::optional<std::vector<double>>& times) {
  if (!times) {
    return TimeWindows::unconstrained(sc.n_sections(), sc.follower_depart_s,
                                      sc.follower_arrive_s());
  }
  return two_train_timetable(sc).windows(1, *times);
}

}  // namespace ttsep::app
