#include "app/campaign_spec.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>

#include "app/toml_input.hpp"

#include "outer/algorithm_registry.hpp"

namespace ttsep::app {

namespace {

[[noreturn]] void fail(const std::string& source, const std::string& what) {
  throw CampaignSpecError(source + ": " + what);
}

std::string describe(const toml::node& node) {
  if (const auto* s = node.as_string()) return "\"" + s->get() + "\"";
  std::ostringstream os;
  node.visit([&os](const auto& n) { os << n; });
  std::string text = os.str();
  std::replace(text.begin(), text.end(), '\n', ' ');
  return text;
}

std::optional<double> number_of(const toml::node& node) {
  if (const auto* i = node.as_integer()) return static_cast<double>(i->get());
  if (const auto* f = node.as_floating_point()) return f->get();
  return std::nullopt;
}

double require_number(const std::string& source, const toml::node& node, const std::string& field) {
  const auto v = number_of(node);
  if (!v) fail(source, field + " = " + describe(node) + ": expected a number");
  if (!std::isfinite(*v)) fail(source, field + " = " + format_number(*v) + ": must be finite");
  return *v;
}

void check_keys(const std::string& source, const toml::table& table, const std::string& prefix,
                const std::vector<std::string>& allowed) {
  for (const auto& [key, node] : table) {
    const std::string k(key.str());
    if (std::find(allowed.begin(), allowed.end(), k) == allowed.end()) {
      std::string list;
      for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail(source, "unknown key '" + prefix + k + "' (allowed: " + list + ")");
    }
  }
}

// A sweep's values: a list of numbers or {from, to, step} (to included when it is on the grid,
// to 1e-9 of a step).
std::vector<double> sweep_values(const std::string& source, const toml::node& node,
                                 const std::string& field) {
  std::vector<double> values;
  if (const auto* arr = node.as_array()) {
    if (arr->empty()) fail(source, field + " = []: needs at least one value");
    for (std::size_t i = 0; i < arr->size(); ++i) {
      values.push_back(require_number(source, *arr->get(i), field + "[" + std::to_string(i) + "]"));
    }
    return values;
  }
  const auto* t = node.as_table();
  if (!t) fail(source, field + " = " + describe(node) + ": expected a list of numbers or {from, to, step}");
  check_keys(source, *t, field + ".", {"from", "to", "step"});
  for (const char* k : {"from", "to", "step"}) {
    if (!t->get(k)) fail(source, field + ": missing key '" + field + "." + k + "'");
  }
  const double from = require_number(source, *t->get("from"), field + ".from");
  const double to = require_number(source, *t->get("to"), field + ".to");
  const double step = require_number(source, *t->get("step"), field + ".step");
  if (!(step > 0.0)) fail(source, field + ".step = " + format_number(step) + ": must be > 0");
  if (to < from) {
    fail(source, field + ".to = " + format_number(to) + ": must be >= " + field +
                     ".from = " + format_number(from));
  }
  const double count = std::floor((to - from) / step + 1e-9) + 1.0;
  if (count > 100000.0) {
    fail(source, field + ": " + format_number(count) + " values, at most 100000");
  }
  // from + i step, not accumulated, so the values do not drift.
  for (int i = 0; i < static_cast<int>(count); ++i) values.push_back(from + i * step);
  return values;
}

// Sets a sweep parameter in a scenario table; returns an error text when the table has no
// place for it (the job then fails with that message).
// A fleet's train by name, else by position (0-based, as train[i] in scenario messages).
toml::table* fleet_train(toml::table& scenario, const std::string& id) {
  toml::array* trains = scenario["train"].as_array();
  if (!trains) return nullptr;
  for (toml::node& n : *trains) {
    toml::table* t = n.as_table();
    if (t && t->contains("name") && (*t)["name"].value<std::string>() == id) return t;
  }
  if (!id.empty() && id.find_first_not_of("0123456789") == std::string::npos && id.size() < 6) {
    const std::size_t i = std::stoul(id);
    if (i < trains->size()) return (*trains)[i].as_table();
  }
  return nullptr;
}

std::string apply_parameter(toml::table& scenario, const std::string& name, double value) {
  if (name == "fleet.headway") {  // train i departs i * headway after the first
    toml::array* trains = scenario["train"].as_array();
    if (!trains) return "scenario has no [[train]] fleet for " + name;
    const toml::table* head = trains->empty() ? nullptr : (*trains)[0].as_table();
    const double first = head ? (*head)["depart"].value<double>().value_or(0.0) : 0.0;
    for (std::size_t i = 1; i < trains->size(); ++i) {
      if (toml::table* t = (*trains)[i].as_table()) t->insert_or_assign("depart", first + static_cast<double>(i) * value);
    }
    return {};
  }
  std::string train, key;
  toml::table* t = nullptr;
  if (name.rfind("train.", 0) == 0) {  // train.<name or position>.<key>
    const auto last = name.rfind('.');
    train = name.substr(0, last);
    key = name.substr(last + 1);
    const std::string id = name.substr(6, last - 6);
    t = fleet_train(scenario, id);
    if (!t) return "scenario has no train named or numbered '" + id + "' in its [[train]] fleet for " + name;
  } else {
    const auto dot = name.find('.');
    train = name.substr(0, dot);
    key = name.substr(dot + 1);
    t = scenario[train].as_table();
    if (!t) return "scenario has no [" + train + "] table for " + name;
  }
  if (key == "r0" || key == "r1" || key == "r2") {
    toml::array* res = (*t)["resistance"].as_array();
    if (!res && t->contains("davis_n")) {
      return train + " gives its resistance in N (davis_n); " + name +
             " sweeps the per-unit resistance: give " + train + ".resistance instead";
    }
    if (!res || res->size() != 3) return train + ".resistance is not a list of 3 numbers (needed for " + name + ")";
    const std::size_t i = static_cast<std::size_t>(key[1] - '0');
    res->replace(res->begin() + static_cast<std::ptrdiff_t>(i), value);
    return {};
  }
  t->insert_or_assign(key, value);
  return {};
}

std::string canonical_toml(const toml::table& table) {
  std::ostringstream os;
  os << table;  // toml++ writes keys in sorted order: the text depends on the content only
  return os.str();
}

std::string sanitize(const std::string& text, std::size_t max_len) {
  std::string out;
  for (char c : text) {
    if (out.size() >= max_len) break;
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '-' || c == '_';
    out += ok ? c : '_';
  }
  return out.empty() ? "scenario" : out;
}

struct BaseScenario {
  std::string label;  // where it came from, for messages
  toml::table table;
  std::string field;  // the spec entry that names it, e.g. scenarios[1] = "line.toml"
};

toml::table parse_toml(const std::string& text, const std::string& source) {
  try {
    return parse_toml_document(text, source);
  } catch (const CampaignSpecError&) {
    throw;
  } catch (const ScenarioError& e) {
    throw CampaignSpecError(e.what());
  }
}

std::string read_file(const std::string& path, const std::string& source, const std::string& field) {
  try {
    return read_input_file(path);
  } catch (const ScenarioError& e) {
    fail(source, field + " = \"" + path + "\": cannot read the scenario: " + e.what());
  }
}

std::string stem_of(std::string path) {
  if (auto slash = path.find_last_of('/'); slash != std::string::npos) path.erase(0, slash + 1);
  if (auto dot = path.rfind('.'); dot != std::string::npos && dot > 0) path.erase(dot);
  return path;
}

// A base scenario must be valid before any sweep is applied: a broken file is a spec error.
BaseScenario base_scenario(toml::table table, const std::string& label, const std::string& default_name) {
  if (!table.contains("name")) table.insert("name", default_name);
  table.erase("times");  // the campaign optimises; fixed [times] would not survive a sweep
  parse_scenario(canonical_toml(table), label);
  return {label, std::move(table), {}};
}

}  // namespace

const std::vector<std::string>& fleet_train_keys() {
  static const std::vector<std::string> keys{"depart", "journey_time", "power", "brake", "r0", "r1", "r2"};
  return keys;
}

const std::vector<std::string>& sweepable_parameters() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v{"follower.depart"};
    for (const char* train : {"leader", "follower"}) {
      for (const char* key : {"journey_time", "power", "brake", "r0", "r1", "r2"}) {
        v.push_back(std::string(train) + "." + key);
      }
    }
    return v;
  }();
  return names;
}

std::string sweep_unit(const std::string& name) {
  const auto& known = sweepable_parameters();
  std::string key;
  if (name == "fleet.headway") {
    key = "depart";
  } else if (name.rfind("train.", 0) == 0 && name.rfind('.') > 6) {  // train.<id>.<key>
    key = name.substr(name.rfind('.') + 1);
    const auto& fk = fleet_train_keys();
    if (std::find(fk.begin(), fk.end(), key) == fk.end()) return "";
  } else {
    if (std::find(known.begin(), known.end(), name) == known.end()) return "";
    key = name.substr(name.find('.') + 1);
  }
  // The scenario file's units (README, "Units"): resistance r0 + r1 v + r2 v² per unit mass.
  if (key == "depart" || key == "journey_time") return "s";
  if (key == "power") return "W/kg";
  if (key == "brake" || key == "r0") return "m/s²";
  if (key == "r1") return "1/s";
  if (key == "r2") return "1/m";
  return "";
}

std::string sweep_label(const std::string& name) {
  const std::string unit = sweep_unit(name);
  return unit.empty() ? name : name + " [" + unit + "]";
}

std::string stable_hash_hex(std::string_view text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

ShardSpec parse_shard(const std::string& text) {
  const auto bad = [&](const std::string& why) -> ShardSpec {
    throw CampaignSpecError("--shard = '" + text + "': " + why);
  };
  const auto slash = text.find('/');
  if (slash == std::string::npos) return bad("expected I/N, e.g. 3/8");
  const auto to_int = [&](const std::string& part, const char* what) {
    if (part.empty() || part.size() > 9 ||
        !std::all_of(part.begin(), part.end(), [](char c) { return c >= '0' && c <= '9'; })) {
      bad(std::string(what) + " '" + part + "' is not a positive integer");
    }
    return std::stoi(part);
  };
  ShardSpec s;
  s.index = to_int(text.substr(0, slash), "I");
  s.count = to_int(text.substr(slash + 1), "N");
  if (s.count < 1) bad("N must be >= 1");
  if (s.index < 1 || s.index > s.count) bad("I must be in 1..N = 1.." + std::to_string(s.count));
  return s;
}

ShardSpec shard_from_slurm(const EnvLookup& env) {
  const auto bad = [](const std::string& why) -> long long {
    throw CampaignSpecError("--shard slurm: " + why);
  };
  // An optional variable yields fallback when unset; a required one must be set.
  const auto integer = [&](const std::string& name, std::optional<long long> fallback) -> long long {
    const std::optional<std::string> value = env(name);
    if (!value) {
      if (fallback) return *fallback;
      return bad(name + " is not set: run inside a Slurm array job (sbatch --array=...)");
    }
    const std::string& v = *value;
    if (v.empty() || v.size() > 9 || !std::all_of(v.begin(), v.end(), [](char c) { return c >= '0' && c <= '9'; })) {
      return bad(name + " = '" + v + "': not a non-negative integer");
    }
    return std::stoll(v);
  };
  const long long id = integer("SLURM_ARRAY_TASK_ID", std::nullopt);
  const long long count = integer("SLURM_ARRAY_TASK_COUNT", std::nullopt);
  const long long min = integer("SLURM_ARRAY_TASK_MIN", std::nullopt);
  const long long step = integer("SLURM_ARRAY_TASK_STEP", 1);
  const long long max = integer("SLURM_ARRAY_TASK_MAX", min + (count - 1) * step);
  const std::string where = "SLURM_ARRAY_TASK_ID = " + std::to_string(id) + ", SLURM_ARRAY_TASK_MIN = " +
                            std::to_string(min) + ", SLURM_ARRAY_TASK_STEP = " + std::to_string(step) +
                            ", SLURM_ARRAY_TASK_MAX = " + std::to_string(max) +
                            ", SLURM_ARRAY_TASK_COUNT = " + std::to_string(count);
  if (count < 1) bad("SLURM_ARRAY_TASK_COUNT = " + std::to_string(count) + ": must be >= 1");
  if (step < 1) bad("SLURM_ARRAY_TASK_STEP = " + std::to_string(step) + ": must be >= 1");
  if (max != min + (count - 1) * step) {
    bad(where + ": the array is not an evenly spaced range (use --array=MIN-MAX[:STEP])");
  }
  if (id < min || id > max || (id - min) % step != 0) bad(where + ": the task is not in the array");
  ShardSpec s;
  s.index = static_cast<int>((id - min) / step + 1);
  s.count = static_cast<int>(count);
  return s;
}

ShardSpec parse_shard_option(const std::string& text, const EnvLookup& env) {
  return text == "slurm" ? shard_from_slurm(env) : parse_shard(text);
}

CampaignSpec parse_campaign_spec(std::string_view toml_text, const std::string& source,
                                 const std::string& base_dir) {
  const toml::table root = parse_toml(std::string(toml_text), source);
  check_keys(source, root, "", {"name", "scenarios", "scenario", "strategies", "starts", "limits", "sweep"});

  CampaignSpec spec;
  spec.source = source;
  spec.name = stem_of(source);
  if (const toml::node* n = root.get("name")) {
    if (!n->is_string() || n->as_string()->get().empty()) {
      fail(source, "name = " + describe(*n) + ": expected a non-empty string");
    }
    spec.name = n->as_string()->get();
  }
  if (spec.name.find('/') != std::string::npos || spec.name == "." || spec.name == "..") {
    fail(source, "name = \"" + spec.name + "\": must not contain '/' (it names the output folder)");
  }

  // --- scenarios: files (or "default") and inline [[scenario]] tables ---
  std::vector<BaseScenario> bases;
  if (const toml::node* n = root.get("scenarios")) {
    const auto* arr = n->as_array();
    if (!arr) fail(source, "scenarios = " + describe(*n) + ": expected a list of file names");
    for (std::size_t i = 0; i < arr->size(); ++i) {
      const std::string field = "scenarios[" + std::to_string(i) + "]";
      const auto* s = arr->get(i)->as_string();
      if (!s) fail(source, field + " = " + describe(*arr->get(i)) + ": expected a file name or \"default\"");
      const std::string name = s->get();
      try {
        if (name == "default") {
          bases.push_back(base_scenario(parse_toml(std::string(default_scenario_toml()), "<default scenario>"),
                                        "<default scenario>", "seed-example"));
        } else {
          const std::string path = (!name.empty() && name[0] == '/') || base_dir.empty() ? name : base_dir + "/" + name;
          bases.push_back(base_scenario(parse_toml(read_file(path, source, field), path), path, stem_of(path)));
        }
        bases.back().field = field + " = \"" + name + "\"";
      } catch (const CampaignSpecError&) {
        throw;
      } catch (const ScenarioError& e) {
        fail(source, field + ": " + e.what());
      }
    }
  }
  if (const toml::node* n = root.get("scenario")) {
    const auto* arr = n->as_array();
    if (!arr || !arr->is_array_of_tables()) fail(source, "scenario: expected [[scenario]] tables");
    for (std::size_t i = 0; i < arr->size(); ++i) {
      const std::string field = "scenario[" + std::to_string(i) + "]";
      try {
        bases.push_back(base_scenario(*arr->get(i)->as_table(), source + ": " + field,
                                      spec.name + "-" + std::to_string(i)));
        bases.back().field = field;
      } catch (const ScenarioError& e) {
        throw CampaignSpecError(e.what());
      }
    }
  }
  if (bases.empty()) {
    bases.push_back(base_scenario(parse_toml(std::string(default_scenario_toml()), "<default scenario>"),
                                  "<default scenario>", "seed-example"));
  }
  // The name labels a scenario's rows, ids and plots: two scenarios of one name could not be
  // told apart in the results (and, with the same content, would be the same jobs).
  for (std::size_t i = 0; i < bases.size(); ++i) {
    for (std::size_t k = 0; k < i; ++k) {
      const std::string name = bases[i].table["name"].value_or(std::string());
      if (name == bases[k].table["name"].value_or(std::string())) {
        fail(source, bases[i].field + ": scenario name '" + name + "' is already used by " + bases[k].field +
                         " (give each scenario its own `name`)");
      }
    }
  }

  // --- strategies and starts ---
  if (const toml::node* n = root.get("strategies")) {
    const auto* arr = n->as_array();
    if (!arr || arr->empty()) fail(source, "strategies = " + describe(*n) + ": expected a non-empty list of names");
    for (std::size_t i = 0; i < arr->size(); ++i) {
      const std::string field = "strategies[" + std::to_string(i) + "]";
      const auto* s = arr->get(i)->as_string();
      if (!s) fail(source, field + " = " + describe(*arr->get(i)) + ": expected a strategy name");
      if (!outer::find_algorithm(s->get())) {
        fail(source, field + " = \"" + s->get() + "\": unknown strategy (known: " + outer::algorithm_names() + ")");
      }
      if (std::find(spec.strategies.begin(), spec.strategies.end(), s->get()) != spec.strategies.end()) {
        fail(source, field + " = \"" + s->get() + "\": listed twice");
      }
      spec.strategies.push_back(s->get());
    }
  } else {
    spec.strategies = {"cobyla"};
  }
  const auto starts_value = [&](const toml::node& node, const std::string& field) {
    const auto* i = node.as_integer();
    if (!i || i->get() < 1 || i->get() > 10000) {
      fail(source, field + " = " + describe(node) + ": expected an integer in 1..10000");
    }
    return static_cast<int>(i->get());
  };
  if (const toml::node* n = root.get("starts")) {
    if (const auto* arr = n->as_array()) {
      if (arr->empty()) fail(source, "starts = []: needs at least one value");
      for (std::size_t i = 0; i < arr->size(); ++i) {
        spec.starts.push_back(starts_value(*arr->get(i), "starts[" + std::to_string(i) + "]"));
      }
    } else {
      spec.starts.push_back(starts_value(*n, "starts"));
    }
  } else {
    spec.starts = {1};
  }

  // --- limits ---
  if (const toml::node* n = root.get("limits")) {
    const auto* t = n->as_table();
    if (!t) fail(source, "limits = " + describe(*n) + ": expected a table");
    check_keys(source, *t, "limits.", {"max_evals", "max_time", "xtol_rel"});
    if (const toml::node* v = t->get("max_evals")) {
      const auto* i = v->as_integer();
      if (!i || i->get() < 1 || i->get() > 100000000) {
        fail(source, "limits.max_evals = " + describe(*v) + ": expected an integer >= 1");
      }
      spec.limits.max_evals = static_cast<int>(i->get());
    }
    if (const toml::node* v = t->get("max_time")) {
      spec.limits.max_time_s = require_number(source, *v, "limits.max_time");
      if (!(spec.limits.max_time_s > 0.0)) {
        fail(source, "limits.max_time = " + format_number(spec.limits.max_time_s) + ": must be > 0");
      }
    }
    if (const toml::node* v = t->get("xtol_rel")) {
      spec.limits.xtol_rel = require_number(source, *v, "limits.xtol_rel");
      // A campaign has no other convergence test: 0 would leave every search to run to max_evals.
      if (!(spec.limits.xtol_rel > 0.0 && spec.limits.xtol_rel < 1.0)) {
        fail(source, "limits.xtol_rel = " + format_number(spec.limits.xtol_rel) + ": must be > 0 and < 1");
      }
    }
  }

  // --- sweeps, in the fixed order of sweepable_parameters() ---
  if (const toml::node* n = root.get("sweep")) {
    const auto* t = n->as_table();
    if (!t) fail(source, "sweep = " + describe(*n) + ": expected a table ([sweep.follower] ...)");
    check_keys(source, *t, "sweep.", {"leader", "follower", "train", "fleet"});
    for (const auto& [train_key, train_node] : *t) {
      const std::string train(train_key.str());
      if (train == "train" || train == "fleet") continue;  // below
      const auto* tt = train_node.as_table();
      if (!tt) fail(source, "sweep." + train + " = " + describe(train_node) + ": expected a table");
      std::vector<std::string> allowed;
      for (const std::string& p : sweepable_parameters()) {
        if (p.rfind(train + ".", 0) == 0) allowed.push_back(p.substr(train.size() + 1));
      }
      check_keys(source, *tt, "sweep." + train + ".", allowed);
    }
    for (const std::string& p : sweepable_parameters()) {
      const auto dot = p.find('.');
      const toml::node* v = (*t)[p.substr(0, dot)][p.substr(dot + 1)].node();
      if (!v) continue;
      spec.sweeps.push_back({p, sweep_values(source, *v, "sweep." + p)});
    }
    // A fleet: [sweep.train.<name or position>] and [sweep.fleet] headway, after the above in
    // the order of their keys.
    if (const toml::node* fn = t->get("train")) {
      const auto* ft = fn->as_table();
      if (!ft) fail(source, "sweep.train = " + describe(*fn) + ": expected a table ([sweep.train.<name>] ...)");
      for (const auto& [id_key, id_node] : *ft) {
        const std::string id(id_key.str());
        const auto* it = id_node.as_table();
        const std::string field = "sweep.train." + id;
        if (!it) fail(source, field + " = " + describe(id_node) + ": expected a table");
        check_keys(source, *it, field + ".", fleet_train_keys());
        for (const std::string& k : fleet_train_keys()) {
          if (const toml::node* v = it->get(k)) spec.sweeps.push_back({"train." + id + "." + k, sweep_values(source, *v, field + "." + k)});
        }
      }
    }
    if (const toml::node* fn = t->get("fleet")) {
      const auto* ft = fn->as_table();
      if (!ft) fail(source, "sweep.fleet = " + describe(*fn) + ": expected a table");
      check_keys(source, *ft, "sweep.fleet.", {"headway"});
      if (const toml::node* v = ft->get("headway")) spec.sweeps.push_back({"fleet.headway", sweep_values(source, *v, "sweep.fleet.headway")});
    }
  }

  // --- the cross product: scenario, sweep axes (first slowest), starts, strategy ---
  std::size_t points = 1;
  for (const SweepAxis& a : spec.sweeps) points *= a.values.size();
  if (points * bases.size() * spec.starts.size() * spec.strategies.size() > 1000000) {
    fail(source, "more than 1000000 jobs");
  }
  std::set<std::string> seen;
  std::string all_ids;
  int index = 0;
  for (const BaseScenario& base : bases) {
    for (std::size_t p = 0; p < points; ++p) {
      toml::table table = base.table;
      std::vector<JobParameter> params;
      std::string apply_error;
      std::size_t rest = p;
      std::vector<std::size_t> pick(spec.sweeps.size());
      for (std::size_t a = spec.sweeps.size(); a-- > 0;) {
        pick[a] = rest % spec.sweeps[a].values.size();
        rest /= spec.sweeps[a].values.size();
      }
      for (std::size_t a = 0; a < spec.sweeps.size(); ++a) {
        const double value = spec.sweeps[a].values[pick[a]];
        params.push_back({spec.sweeps[a].name, value});
        if (std::string e = apply_parameter(table, spec.sweeps[a].name, value); !e.empty() && apply_error.empty()) {
          apply_error = e;
        }
      }
      const std::string scenario_text = canonical_toml(table);
      std::string scenario_name = table["name"].value_or(std::string("scenario"));
      std::string param_text;
      for (const JobParameter& jp : params) param_text += jp.name + "=" + format_number(jp.value) + "\n";
      std::string error = apply_error;
      if (error.empty()) {
        try {
          parse_scenario(scenario_text, base.label);
        } catch (const ScenarioError& e) {
          error = e.what();
        }
      }
      for (int starts : spec.starts) {
        // What determines the result, and nothing else (max_time is a guard only).
        const std::string point = "scenario:\n" + scenario_text + "\nparameters:\n" + param_text +
                                  "starts=" + std::to_string(starts) +
                                  "\nmax_evals=" + std::to_string(spec.limits.max_evals) +
                                  "\nxtol_rel=" + format_number(spec.limits.xtol_rel) + "\n";
        for (const std::string& strategy : spec.strategies) {
          CampaignJob job;
          job.index = index++;
          job.point_key = point;
          job.scenario_name = scenario_name;
          job.strategy = strategy;
          job.starts = starts;
          job.parameters = params;
          job.scenario_toml = scenario_text;
          job.error = error;
          job.id = sanitize(scenario_name, 24) + "-" + strategy + "-" +
                   stable_hash_hex(point + "strategy=" + strategy + "\n");
          if (!seen.insert(job.id).second) {
            std::string where;
            for (const JobParameter& jp : params) where += ", " + jp.name + " = " + format_number(jp.value);
            fail(source, "two jobs are identical (scenario '" + scenario_name + "', strategy " + strategy +
                             ", starts " + std::to_string(starts) + where + "): a sweep value or start count is listed twice");
          }
          all_ids += job.id + "\n";
          spec.jobs.push_back(std::move(job));
        }
      }
    }
  }
  spec.spec_hash = stable_hash_hex(all_ids + "max_time=" + format_number(spec.limits.max_time_s));
  return spec;
}

CampaignSpec load_campaign_spec(const std::string& path) {
  std::string text;
  try {
    text = read_input_file(path);
  } catch (const ScenarioError& e) {
    throw CampaignSpecError(path + ": cannot read the campaign spec: " + e.what());
  }
  std::string dir;
  if (auto slash = path.find_last_of('/'); slash != std::string::npos) dir = path.substr(0, slash);
  return parse_campaign_spec(text, path, dir.empty() ? "." : dir);
}

}  // namespace ttsep::app
