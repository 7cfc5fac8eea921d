#include "reference/reference_problem.hpp"

#include <charconv>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "reference/ipopt_transcription.hpp"
#include "reference/transcription.hpp"

namespace ttsep::reference {

namespace {

std::string num(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string validate_train(const ReferenceTrain& t, const std::string& name) {
  auto bad = [&](const char* field, double v, const char* rule) {
    return name + "." + field + " = " + num(v) + ": " + rule;
  };
  if (!(std::isfinite(t.power_w_per_kg) && t.power_w_per_kg > 0))
    return bad("power", t.power_w_per_kg, "must be finite and > 0");
  if (!(std::isfinite(t.brake_mps2) && t.brake_mps2 > 0))
    return bad("brake", t.brake_mps2, "must be finite and > 0");
  if (!(std::isfinite(t.r0_mps2) && t.r0_mps2 >= 0)) return bad("r0", t.r0_mps2, "must be finite and >= 0");
  if (!(std::isfinite(t.r1_per_s) && t.r1_per_s >= 0)) return bad("r1", t.r1_per_s, "must be finite and >= 0");
  if (!(std::isfinite(t.r2_per_m) && t.r2_per_m >= 0)) return bad("r2", t.r2_per_m, "must be finite and >= 0");
  if (!(t.r1_per_s + t.r2_per_m > 0)) return bad("r1 + r2", t.r1_per_s + t.r2_per_m, "must be > 0");
  if (!(t.force_limit_mps2 > 0)) return bad("force_limit", t.force_limit_mps2, "must be > 0 (+inf: none)");
  if (!(t.max_speed_mps > 0)) return bad("max_speed", t.max_speed_mps, "must be > 0 (+inf: none)");
  if (!(std::isfinite(t.rotating_mass_factor) && t.rotating_mass_factor >= 0))
    return bad("rho", t.rotating_mass_factor, "must be finite and >= 0");
  if (!std::isfinite(t.depart_s)) return bad("depart_s", t.depart_s, "must be finite");
  if (!(std::isfinite(t.arrive_s) && t.arrive_s > t.depart_s))
    return bad("arrive_s", t.arrive_s, ("must be finite and > depart_s = " + num(t.depart_s)).c_str());
  for (std::size_t j = 0; j < t.earliest_s.size() && j < t.latest_s.size(); ++j)
    if (std::isnan(t.earliest_s[j]) || std::isnan(t.latest_s[j]) || t.earliest_s[j] > t.latest_s[j])
      return name + ".earliest_s[" + std::to_string(j) + "] = " + num(t.earliest_s[j]) +
             ": must be <= latest_s = " + num(t.latest_s[j]);
  return "";
}

constexpr double kCoarsestPointsPerKm = 2.0;

struct CoarseSolve {
  bool ok = false;
  WarmStart solution;
  int iterations = 0;
};

CoarseSolve solve_sequenced(const Transcription& t, const ReferenceOptions& options) {
  CoarseSolve out;
  IpoptOutcome o;
  if (options.points_per_km / 4.0 >= kCoarsestPointsPerKm) {
    ReferenceOptions coarse_options = options;
    coarse_options.points_per_km = options.points_per_km / 4.0;
    const Transcription coarse(t.problem(), coarse_options);
    const CoarseSolve c = solve_sequenced(coarse, coarse_options);
    out.iterations += c.iterations;
    if (c.ok) {
      const WarmStart w = t.interpolate_from(coarse, c.solution);
      o = solve_with_ipopt(t, options, &w);
    }
  }
  if (o.status != ReferenceStatus::kOptimal) {
    out.iterations += o.iterations;
    o = solve_with_ipopt(t, options);
  }
  out.iterations += o.iterations;
  out.ok = o.status == ReferenceStatus::kOptimal;
  out.solution.x = std::move(o.x);
  out.solution.multipliers = std::move(o.multipliers);
  return out;
}

}  // namespace

std::vector<SeparationPair> standard_separation(int n_sections) {
  std::vector<SeparationPair> pairs;
  for (int j = 1; j <= n_sections; ++j) pairs.push_back({j, j - 1});
  return pairs;
}

namespace {

// The row in force just after x: the last one starting at or before it.
const ProfileRow* row_at(const std::vector<ProfileRow>& rows, double x) {
  const ProfileRow* found = nullptr;
  for (const ProfileRow& r : rows) {
    if (r.start_m > x) break;
    found = &r;
  }
  return found;
}

}  // namespace

double ReferenceProblem::permille_at(double x_m) const {
  const ProfileRow* r = row_at(gradient_permille, x_m);
  return r ? r->value : 0.0;
}

double ReferenceProblem::speed_limit_at(double x_m) const {
  const ProfileRow* r = row_at(speed_limit_mps, x_m);
  return r ? r->value : std::numeric_limits<double>::infinity();
}

std::string ReferenceProblem::train_name(int i) const {
  const std::string& n = trains[static_cast<std::size_t>(i)].name;
  return n.empty() ? "trains[" + std::to_string(i) + "]" : n;
}

std::string ReferenceProblem::validate() const {
  if (signals_m.size() < 2)
    return "signals_m has " + std::to_string(signals_m.size()) + " entries: need at least 2";
  for (std::size_t j = 0; j < signals_m.size(); ++j) {
    if (!std::isfinite(signals_m[j]))
      return "signals_m[" + std::to_string(j) + "] = " + num(signals_m[j]) + ": must be finite";
    if (j == 0 && signals_m[0] != 0.0) return "signals_m[0] = " + num(signals_m[0]) + ": must be 0";
    if (j > 0 && !(signals_m[j] > signals_m[j - 1]))
      return "signals_m[" + std::to_string(j) + "] = " + num(signals_m[j]) +
             ": must be > signals_m[" + std::to_string(j - 1) + "] = " + num(signals_m[j - 1]);
  }
  const double end = signals_m.back();
  for (const auto& [rows, field] : {std::pair{&gradient_permille, "gradient_permille"},
                                    std::pair{&speed_limit_mps, "speed_limit_mps"}}) {
    for (std::size_t i = 0; i < rows->size(); ++i) {
      const ProfileRow& r = (*rows)[i];
      const std::string at = std::string(field) + "[" + std::to_string(i) + "]";
      if (!std::isfinite(r.start_m)) return at + ".start_m = " + num(r.start_m) + ": must be finite";
      if (i == 0 && r.start_m != 0.0) return at + ".start_m = " + num(r.start_m) + ": the first row must be at 0";
      if (r.start_m < 0.0 || r.start_m >= end)
        return at + ".start_m = " + num(r.start_m) + ": outside the line [0, " + num(end) + ")";
      if (i > 0 && !(r.start_m > (*rows)[i - 1].start_m))
        return at + ".start_m = " + num(r.start_m) + ": must be > the previous row's " +
               num((*rows)[i - 1].start_m);
    }
  }
  for (std::size_t i = 0; i < gradient_permille.size(); ++i)
    if (!(std::isfinite(gradient_permille[i].value) && std::abs(gradient_permille[i].value) <= 1000.0))
      return "gradient_permille[" + std::to_string(i) + "].value = " + num(gradient_permille[i].value) +
             ": must be finite and within [-1000, 1000]";
  for (std::size_t i = 0; i < speed_limit_mps.size(); ++i)
    if (!(speed_limit_mps[i].value > 0.0))
      return "speed_limit_mps[" + std::to_string(i) + "].value = " + num(speed_limit_mps[i].value) +
             ": must be > 0 (+inf: none)";
  if (trains.empty()) return "trains is empty: need at least 1 train";
  for (int i = 0; i < n_trains(); ++i) {
    const ReferenceTrain& tr = trains[static_cast<std::size_t>(i)];
    const std::string name = train_name(i);
    if (std::string e = validate_train(tr, name); !e.empty()) return e;
    for (const auto& [w, field] : {std::pair{&tr.earliest_s, "earliest_s"}, std::pair{&tr.latest_s, "latest_s"}})
      if (!w->empty() && w->size() != signals_m.size())
        return name + "." + field + " has " + std::to_string(w->size()) + " entries: need 0 or " +
               std::to_string(signals_m.size());
  }
  const int n = n_sections();
  for (std::size_t p = 0; p < separation.size(); ++p) {
    const SeparationPair& s = separation[p];
    if (s.leader_signal < 0 || s.leader_signal > n)
      return "separation[" + std::to_string(p) + "].leader_signal = " + std::to_string(s.leader_signal) +
             ": must be in 0.." + std::to_string(n);
    if (s.follower_signal < 0 || s.follower_signal > n)
      return "separation[" + std::to_string(p) + "].follower_signal = " +
             std::to_string(s.follower_signal) + ": must be in 0.." + std::to_string(n);
  }
  return "";
}

const char* to_string(HessianMode mode) {
  switch (mode) {
    case HessianMode::kExact: return "exact";
    case HessianMode::kLimitedMemory: return "limited-memory";
  }
  return "unknown";
}

std::string ReferenceOptions::validate() const {
  // An upper bound keeps a typo from allocating a mesh the machine cannot hold.
  if (!(std::isfinite(points_per_km) && points_per_km > 0 && points_per_km <= 1e4))
    return "points_per_km = " + num(points_per_km) + ": must be finite, > 0 and <= 10000";
  if (min_intervals_per_section < 1 || min_intervals_per_section > 100000)
    return "min_intervals_per_section = " + std::to_string(min_intervals_per_section) +
           ": must be in 1..100000";
  if (!(std::isfinite(tolerance) && tolerance > 0))
    return "tolerance = " + num(tolerance) + ": must be finite and > 0";
  if (!(std::isfinite(constraint_tolerance) && constraint_tolerance > 0))
    return "constraint_tolerance = " + num(constraint_tolerance) + ": must be finite and > 0";
  if (max_iterations < 0) return "max_iterations = " + std::to_string(max_iterations) + ": must be >= 0";
  if (!(std::isfinite(max_wall_s) && max_wall_s > 0))
    return "max_wall_s = " + num(max_wall_s) + ": must be finite and > 0";
  if (print_level < 0 || print_level > 12)
    return "print_level = " + std::to_string(print_level) + ": must be in 0..12";
  return "";
}

const char* to_string(ReferenceStatus status) {
  switch (status) {
    case ReferenceStatus::kOptimal: return "optimal";
    case ReferenceStatus::kAcceptable: return "acceptable";
    case ReferenceStatus::kInfeasible: return "infeasible";
    case ReferenceStatus::kLimitReached: return "limit_reached";
    case ReferenceStatus::kInvalidInput: return "invalid_input";
    case ReferenceStatus::kFailed: return "failed";
  }
  return "unknown";
}

std::string ReferenceSummary::short_report() const {
  std::ostringstream os;
  os.precision(10);
  os << "reference " << to_string(status) << ": ";
  if (ok()) {
    for (std::size_t i = 0; i < trains.size(); ++i) os << (i ? " + J" : "J") << i + 1;
    for (std::size_t i = 0; i < trains.size(); ++i) os << (i ? " + " : " = ") << trains[i].energy;
    os << " = " << total_energy << " J/kg, ";
  }
  os << n_intervals << " intervals per train (" << points_per_km << " per km), " << n_variables
     << " variables, " << n_constraints << " constraints, " << iterations << " iterations, "
     << wall_s << " s";
  if (!message.empty()) os << "; " << message;
  return os.str();
}

ReferenceSummary solve_reference(const ReferenceProblem& problem, const ReferenceOptions& options) {
  ReferenceSummary s;
  s.points_per_km = options.points_per_km;
  if (std::string e = problem.validate(); !e.empty()) {
    s.status = ReferenceStatus::kInvalidInput;
    s.message = e;
    return s;
  }
  if (std::string e = options.validate(); !e.empty()) {
    s.status = ReferenceStatus::kInvalidInput;
    s.message = e;
    return s;
  }
  const auto start = std::chrono::steady_clock::now();
  const Transcription t(problem, options);
  s.n_intervals = t.n_intervals();
  s.n_variables = t.n_variables();
  s.n_constraints = t.n_constraints();
  IpoptOutcome o;
  bool solved = false;
  if (options.mesh_sequencing && options.points_per_km / 4.0 >= kCoarsestPointsPerKm) {
    // Mesh sequencing: solve on the mesh 4x coarser (itself sequenced) and start from it.
    ReferenceOptions coarse_options = options;
    coarse_options.points_per_km = options.points_per_km / 4.0;
    const Transcription coarse(problem, coarse_options);
    const CoarseSolve c = solve_sequenced(coarse, coarse_options);
    s.iterations += c.iterations;
    if (c.ok) {
      const WarmStart w = t.interpolate_from(coarse, c.solution);
      o = solve_with_ipopt(t, options, &w);
      solved = o.status == ReferenceStatus::kOptimal;
      s.message = "mesh-sequenced from " + num(coarse_options.points_per_km) + " per km; ";
    }
  }
  if (!solved) {
    s.iterations += o.iterations;
    o = solve_with_ipopt(t, options);
    s.message = "";
  }
  s.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  s.status = o.status;
  s.iterations += o.iterations;
  s.message += "IPOPT: " + o.ipopt_status;
  if (s.ok()) {
    for (int i = 0; i < problem.n_trains(); ++i) {
      s.trains.push_back(t.train_result(i, o.x.data()));
      s.total_energy += s.trains.back().energy;
    }
  }
  return s;
}

}  // namespace ttsep::reference
