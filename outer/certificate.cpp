#include "outer/certificate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ttsep::outer {

std::string CertificateOptions::validate() const {
  if (!(bound_tolerance_s >= 0.0) || !std::isfinite(bound_tolerance_s)) {
    return "certificate.bound_tolerance_s must be finite and >= 0";
  }
  if (!(probe_step_s > 0.0) || !std::isfinite(probe_step_s)) {
    return "certificate.probe_step_s must be finite and > 0";
  }
  if (!(probe_tolerance_rel >= 0.0) || !std::isfinite(probe_tolerance_rel)) {
    return "certificate.probe_tolerance_rel must be finite and >= 0";
  }
  return {};
}

std::string Certificate::short_report() const {
  if (!computed) return "certificate: not computed (no feasible point)";
  char line[256];
  std::snprintf(line, sizeof line,
                "KKT residual %.3g J/kg/s (%.3g relative); probe %s: %d probes, worst change %+.3g J/kg",
                kkt_residual, kkt_residual_rel, probe_ok ? "passed" : "FAILED", probes,
                probe_worst_change);
  std::string out = line;
  if (at_floor) {
    std::snprintf(line, sizeof line,
                  "KKT residual %.3g J/kg/s (%.3g relative); at the floor (every train alone): "
                  "a global optimum, not probed",
                  kkt_residual, kkt_residual_rel);
    out = line;
  }
  if (!kinks.empty()) {
    out += "; kink (one-sided slopes bracket 0) at s_";
    for (std::size_t k = 0; k < kinks.size(); ++k) out += (k ? ", s_" : "") + std::to_string(kinks[k]);
  }
  return out;
}

KktResidual kkt_residual(const SeparationProblem& problem, const SeparationEvaluation& at,
                         const CertificateOptions& options) {
  KktResidual k;
  if (!at.feasible) return k;
  const std::vector<double> x = problem.free_times(at.s);
  const FreeBounds& b = problem.bounds();
  const std::vector<char> all(x.size(), 1);
  double scale = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double g = at.gradient[i];
    double lower = b.lower_s[i], upper = b.upper_s[i];
    if (problem.coupled()) {  // a fleet's free time is also bounded by its neighbours' coupling
      const FreeRange c = problem.coupling_range(static_cast<int>(i), x, all);
      lower = std::max(lower, c.lower_s);
      upper = std::min(upper, c.upper_s);
    }
    double r = std::abs(g);
    const bool at_lower = x[i] <= lower + options.bound_tolerance_s;
    const bool at_upper = x[i] >= upper - options.bound_tolerance_s;
    if (at_lower) r = std::max(0.0, -g);
    if (at_upper) r = at_lower ? 0.0 : std::max(0.0, g);  // pinned from both sides: no move alone
    k.components.push_back(r);
    k.residual = std::max(k.residual, r);
    // The trains' prices at this free time (for two trains: the leader's latest at x_j and
    // the follower's earliest at x_{j-1}).
    for (const WindowEntry& w : problem.timetable().entries(static_cast<int>(i))) {
      if (static_cast<std::size_t>(w.train) >= at.trains.size()) continue;
      scale = std::max(scale, std::abs(Timetable::sensitivity(at.trains[static_cast<std::size_t>(w.train)], w)));
    }
  }
  k.scale = scale > 0.0 ? scale : 1.0;
  // A fleet: free times tied by an active coupling move together along it, so the group's
  // summed slope must vanish too (each member's one-sided check above is its multiplier's
  // sign), or have the right sign where a member's exact range stops the group on one side.
  for (const std::vector<int>& group : coupled_groups(problem, x, options.bound_tolerance_s)) {
    double sum = 0.0;
    bool up = true, down = true;
    for (int i : group) {
      const std::size_t u = static_cast<std::size_t>(i);
      sum += at.gradient[u];
      up = up && x[u] < b.upper_s[u] - options.bound_tolerance_s;
      down = down && x[u] > b.lower_s[u] + options.bound_tolerance_s;
    }
    const double r_group = up && down ? std::abs(sum) : up ? std::max(0.0, -sum) : down ? std::max(0.0, sum) : 0.0;
    for (int i : group) {
      double& r = k.components[static_cast<std::size_t>(i)];
      r = std::max(r, r_group);
      k.residual = std::max(k.residual, r);
    }
  }
  return k;
}

std::vector<std::vector<int>> coupled_groups(const SeparationProblem& problem, const std::vector<double>& x,
                                             double tolerance_s) {
  std::vector<std::vector<int>> groups;
  if (!problem.coupled() || x.size() != static_cast<std::size_t>(problem.n_free())) return groups;
  std::vector<int> parent(x.size());
  for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = static_cast<int>(i);
  auto find = [&](int i) {
    while (parent[static_cast<std::size_t>(i)] != i) i = parent[static_cast<std::size_t>(i)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
    return i;
  };
  for (const Coupling& c : problem.couplings()) {
    const double slack = x[static_cast<std::size_t>(c.later)] - x[static_cast<std::size_t>(c.earlier)] - c.gap_s;
    if (slack <= tolerance_s) parent[static_cast<std::size_t>(find(c.later))] = find(c.earlier);
  }
  std::vector<std::vector<int>> by_root(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) by_root[static_cast<std::size_t>(find(static_cast<int>(i)))].push_back(static_cast<int>(i));
  for (std::vector<int>& g : by_root) {
    if (g.size() > 1) groups.push_back(std::move(g));
  }
  return groups;
}

Certificate certify(const SeparationProblem& problem, const SeparationEvaluation& at,
                    const CertificateOptions& options) {
  Certificate c;
  if (!at.feasible) return c;
  c.computed = true;
  const std::vector<double> x = problem.free_times(at.s);
  const FreeBounds& b = problem.bounds();
  const KktResidual k = kkt_residual(problem, at, options);
  c.kkt_components = k.components;
  const double rel_scale = k.scale;
  const double tolerance = options.probe_tolerance_rel * std::max(std::abs(at.total_energy), 1.0);
  // Probes are small moves from `at`: its strategies are the natural warm start, and a move
  // of one free time re-solves only the two trains it touches (evaluate_near).
  // J is C^1 where the inner active sets are fixed; where one changes it may have a kink.
  // There the sensitivity is one one-sided slope: check both sides by steps before
  // calling the point non-stationary.
  c.kkt_residual = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (c.kkt_components[i] > options.kink_test_rel * rel_scale) {
      // Slopes on both sides; a kink that makes the point stationary has them bracket 0
      // with a jump that accounts for the reported slope (a smooth function's one-sided
      // slopes differ only by curvature times the step).
      double slope[2] = {0.0, 0.0};
      bool seen[2] = {false, false};
      for (int side = 0; side < 2; ++side) {
        std::vector<double> y = x;
        const double h = (side == 0 ? -1.0 : 1.0) * options.kink_step_s;
        y[i] += h;
        const SeparationEvaluation e = problem.evaluate_near(y, at);
        ++c.evaluations;
        if (!e.feasible) continue;  // a bound of the stop-free region: only the other side
        slope[side] = (e.total_energy - at.total_energy) / h;
        seen[side] = true;
      }
      const double eps = 2.0 * tolerance / options.kink_step_s;
      const bool left_ok = !seen[0] || slope[0] <= eps;
      const bool right_ok = !seen[1] || slope[1] >= -eps;
      const bool jump = !(seen[0] && seen[1]) || slope[1] - slope[0] >= 0.5 * c.kkt_components[i];
      if (left_ok && right_ok && jump) {
        c.kinks.push_back(static_cast<int>(i) + 2);
        c.kkt_components[i] = 0.0;
      }
    }
    c.kkt_residual = std::max(c.kkt_residual, c.kkt_components[i]);
  }
  c.kkt_residual_rel = c.kkt_residual / rel_scale;

  c.probe_worst_change = 0.0;
  // No timetable is cheaper than both trains alone: at that floor the point is a global
  // optimum and probing it proves nothing more.
  if (problem.alone_ok() && at.total_energy <= problem.alone_energy() + tolerance) {
    c.at_floor = true;
    c.probe_ok = true;
    return c;
  }
  // The probes are independent: evaluated in parallel, then taken in order (the result does
  // not depend on the threads).
  struct Probe {
    std::size_t i = 0;
    bool inside = false;
    bool feasible = false;
    double change = 0.0;
  };
  std::vector<Probe> probes;
  std::vector<char> all(x.size(), 1);
  for (std::size_t i = 0; i < x.size(); ++i) {
    for (double sign : {-1.0, 1.0}) {
      std::vector<double> y = x;
      y[i] += sign * options.probe_step_s;
      Probe pr;
      pr.i = i;
      pr.inside = y[i] >= b.lower_s[i] && y[i] <= b.upper_s[i];
      if (i > 0 && problem.ordered_after_previous(static_cast<int>(i))) pr.inside = pr.inside && y[i] > y[i - 1];
      if (i + 1 < y.size() && problem.ordered_after_previous(static_cast<int>(i) + 1)) {
        pr.inside = pr.inside && y[i] < y[i + 1];
      }
      if (pr.inside && problem.coupled()) {
        const FreeRange r = problem.coupling_range(static_cast<int>(i), y, all);
        pr.inside = y[i] >= r.lower_s && y[i] <= r.upper_s;
      }
      probes.push_back(pr);
    }
  }
  // A fleet: each group tied by active couplings is probed as a whole too (its members moved
  // together), the direction along the constraints that single-time probes cannot take.
  const std::vector<std::vector<int>> groups = coupled_groups(problem, x, options.bound_tolerance_s);
  const std::size_t singles = probes.size();
  auto probe_point = [&](std::size_t q) {
    std::vector<double> y = x;
    const double step = (q % 2 == 0 ? -1.0 : 1.0) * options.probe_step_s;
    if (q < singles) {
      y[probes[q].i] += step;
    } else {
      for (int i : groups[(q - singles) / 2]) y[static_cast<std::size_t>(i)] += step;
    }
    return y;
  };
  for (std::size_t g = 0; g < groups.size(); ++g) {
    for (int side = 0; side < 2; ++side) {
      Probe pr;
      pr.i = static_cast<std::size_t>(groups[g].front());
      probes.push_back(pr);
      probes.back().inside = problem.bound_violation_s(probe_point(probes.size() - 1)) <= 0.0;
    }
  }
  problem.run_parallel(static_cast<int>(probes.size()), [&](int q) {
    Probe& pr = probes[static_cast<std::size_t>(q)];
    if (!pr.inside) return;
    const std::vector<double> y = probe_point(static_cast<std::size_t>(q));
    const SeparationEvaluation e = problem.evaluate_near(y, at);
    pr.feasible = e.feasible;
    if (e.feasible) pr.change = e.total_energy - at.total_energy;
  });
  bool first = true;
  for (const Probe& pr : probes) {
    if (!pr.inside) {
      ++c.probes_skipped;
      continue;
    }
    ++c.evaluations;
    if (!pr.feasible) {
      ++c.probes_skipped;
      continue;
    }
    ++c.probes;
    if (first || pr.change < c.probe_worst_change) c.probe_worst_change = pr.change;
    first = false;
    if (pr.change < -tolerance &&
        (c.probe_lower.empty() || c.probe_lower.back() != static_cast<int>(pr.i) + 2)) {
      c.probe_lower.push_back(static_cast<int>(pr.i) + 2);
    }
  }
  c.probe_ok = c.probe_worst_change >= -tolerance;
  return c;
}

}  // namespace ttsep::outer
