#include "outer/outer_search.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <random>

#include "outer/local_search.hpp"
#include "inner/speed_profile.hpp"
#include "outer/algorithm_registry.hpp"
#include "outer/thread_pool.hpp"

namespace ttsep::outer {

namespace {

std::string number(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

std::int64_t now_us() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// splitmix64: a well-mixed seed per start from the run's seed and the start index.
std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t index) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (index + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Start k: k = 0 is the scenario's default start; k >= 1 a point drawn uniformly in the unit
// box (interior 5..95 %) mapped onto the ordered feasible set. For k = 0, `evaluated` (if
// given) receives the evaluation at the returned point when placing it made one.
std::vector<double> start_point(const SeparationProblem& problem, const OuterSearchOptions& o,
                                int k, SeparationEvaluation* evaluated = nullptr) {
  if (k == 0) {
    // The default start is clamped onto the bounds where the trains alone would conflict,
    // and a bound is where an inner problem is degenerate (a train on its fastest run to
    // within the margin). Where that point cannot be solved, move it towards the middle of
    // the box (ordered, like the start, so every blend is ordered and inside the bounds).
    std::vector<double> x = problem.default_start(o.min_gap_s);
    if (x.empty()) return x;
    // Keep off the bounds by up to 1 s (1 % of a narrow box) before evaluating at all: there
    // a train runs its fastest to within the margin, which the inner solver may not resolve,
    // and a failing inner solve is the most expensive evaluation there is.
    const FreeBounds& b = problem.bounds();
    std::vector<char> assigned(x.size(), 0);
    for (std::size_t j = 0; j < x.size(); ++j) {
      double lo = b.lower_s[j], hi = b.upper_s[j];
      if (problem.coupled()) {  // a fleet: the coupling with the pairs assigned so far
        const FreeRange c = problem.coupling_range(static_cast<int>(j), x, assigned);
        lo = std::max(lo, c.lower_s);
        hi = std::min(hi, c.upper_s);
      }
      const double g = std::min(1.0, 0.01 * (hi - lo));
      x[j] = std::clamp(x[j], lo + g, hi - g);
      if (problem.ordered_after_previous(static_cast<int>(j))) x[j] = std::min(std::max(x[j], x[j - 1] + o.min_gap_s), hi);
      assigned[j] = 1;
    }
    auto keep = [&](SeparationEvaluation e) {
      const bool ok = e.feasible;
      if (ok && evaluated) *evaluated = std::move(e);
      return ok;
    };
    if (keep(problem.evaluate(x))) return x;
    // Two trains: the middle of each box; a fleet: a middle point of the coupled set (its
    // boxes' middles need not be feasible together).
    std::vector<double> mid(x.size());
    for (std::size_t j = 0; j < mid.size(); ++j) mid[j] = 0.5 * (b.lower_s[j] + b.upper_s[j]);
    if (problem.coupled()) mid = problem.middle(o.min_gap_s);
    for (double t : {1.0 / 256, 1.0 / 64, 1.0 / 16, 1.0 / 4, 1.0 / 2}) {
      std::vector<double> y = x;
      for (std::size_t j = 0; j < y.size(); ++j) {
        y[j] += t * (mid[j] - y[j]);
      }
      if (keep(problem.evaluate(y))) return y;
    }
    return x;
  }
  std::mt19937_64 rng(mix_seed(o.seed, static_cast<std::uint64_t>(k)));
  std::vector<double> u(static_cast<std::size_t>(problem.n_free()));
  for (double& ui : u) {
    const double r = static_cast<double>(rng() >> 11) * 0x1.0p-53;  // [0, 1), platform-exact
    ui = 0.05 + 0.9 * r;
  }
  std::vector<double> x = detail::unit_box_to_times(problem, u, o.min_gap_s);
  // A start must be feasible: where the inner solver cannot solve the drawn point, move it
  // halfway towards the default start (convex combinations of ordered points stay ordered
  // and inside the bounds), at most 12 times.
  const std::vector<double> home = problem.default_start(o.min_gap_s);
  for (int i = 0; i < 12 && !problem.evaluate(x).feasible; ++i) {
    for (std::size_t j = 0; j < x.size(); ++j) x[j] = 0.5 * (x[j] + home[j]);
  }
  return x;
}

}  // namespace

namespace detail {

LocalSearchOutput run_local_search(const LocalSearchInput& input) {
  switch (input.strategy->backend) {
    case Backend::kNlopt: return run_nlopt_search(input);
    case Backend::kCoordinate: return run_coordinate_search(input);
  }
  LocalSearchOutput out;
  out.result.x0 = input.x0;
  out.result.message = "strategy '" + input.strategy->name + "' has no backend";
  return out;
}

}  // namespace detail

std::string OuterSearchOptions::validate() const {
  if (!find_algorithm(strategy)) {
    return "strategy '" + strategy + "' is unknown (known: " + algorithm_names() + ")";
  }
  if (starts < 1) return "starts = " + std::to_string(starts) + ": must be >= 1";
  if (threads < 0) return "threads = " + std::to_string(threads) + ": must be >= 0 (0: all cores)";
  if (max_evals < 1) return "max_evals = " + std::to_string(max_evals) + ": must be >= 1";
  if (!(max_time_s > 0.0) || !std::isfinite(max_time_s)) {
    return "max_time_s = " + number(max_time_s) + ": must be finite and > 0";
  }
  if (!(xtol_rel >= 0.0) || !std::isfinite(xtol_rel)) {
    return "xtol_rel = " + number(xtol_rel) + ": must be finite and >= 0";
  }
  if (!(ftol_rel >= 0.0) || !std::isfinite(ftol_rel)) {
    return "ftol_rel = " + number(ftol_rel) + ": must be finite and >= 0";
  }
  if (xtol_rel == 0.0 && ftol_rel == 0.0) {
    return "xtol_rel and ftol_rel are both 0: the search would only stop at max_evals";
  }
  if (!(min_gap_s >= 0.0) || !std::isfinite(min_gap_s)) {
    return "min_gap_s = " + number(min_gap_s) + ": must be finite and >= 0";
  }
  if (!(bound_margin_s >= 0.0) || !std::isfinite(bound_margin_s)) {
    return "bound_margin_s = " + number(bound_margin_s) + ": must be finite and >= 0";
  }
  if (!(initial_step_rel > 0.0 && initial_step_rel <= 0.5)) {
    return "initial_step_rel = " + number(initial_step_rel) + ": must be in (0, 0.5]";
  }
  if (!(restart_step_rel > 0.0 && restart_step_rel <= 0.5)) {
    return "restart_step_rel = " + number(restart_step_rel) + ": must be in (0, 0.5]";
  }
  if (!(refocus_kkt_rel >= 0.0) || !std::isfinite(refocus_kkt_rel)) {
    return "refocus_kkt_rel = " + number(refocus_kkt_rel) + ": must be finite and >= 0";
  }
  if (!(certified_stop_kkt_rel >= 0.0) || !std::isfinite(certified_stop_kkt_rel)) {
    return "certified_stop_kkt_rel = " + number(certified_stop_kkt_rel) + ": must be finite and >= 0 (0: off)";
  }
  if (std::string e = certificate.validate(); !e.empty()) return e;
  if (std::string e = inner.validate(); !e.empty()) return "inner: " + e;
  return {};
}

const char* to_string(SearchStatus status) {
  switch (status) {
    case SearchStatus::kConverged: return "converged";
    case SearchStatus::kLimitReached: return "limit_reached";
    case SearchStatus::kInfeasible: return "infeasible";
    case SearchStatus::kInvalidInput: return "invalid_input";
    case SearchStatus::kFailed: return "failed";
  }
  return "unknown";
}

bool usable(SearchStatus status) {
  return status == SearchStatus::kConverged || status == SearchStatus::kLimitReached;
}

std::string SearchSummary::short_report() const {
  std::string text = "outer search (" + strategy + "): " + to_string(status);
  if (!message.empty()) text += ": " + message;
  if (usable(status)) {
    char line[200];
    std::snprintf(line, sizeof line, "; J = %.9f J/kg after %lld evaluations in %.3f s", best.total_energy,
                  static_cast<long long>(evaluations), wall_s);
    text += line;
    text += "; " + certificate.short_report();
  }
  return text;
}

SearchSummary run_outer_search(const SeparationProblem& problem, const OuterSearchOptions& options,
                               ProgressSink* sink) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  SearchSummary summary;
  summary.strategy = options.strategy;
  summary.run_id = options.run_id.empty()
                       ? options.strategy + "-" + std::to_string(now_us())
                       : options.run_id;

  std::vector<std::string> train_names;
  for (const FleetTrain& t : problem.fleet().trains) train_names.push_back(t.name);

  auto publish_result = [&]() {
    summary.wall_s = std::chrono::duration<double>(clock::now() - t0).count();
    if (!sink) return;
    ResultEvent r;
    r.run_id = summary.run_id;
    r.strategy = summary.strategy;
    r.status = to_string(summary.status);
    r.message = summary.message;
    r.scenario = options.scenario;
    r.s = summary.s;
    r.train_names = train_names;
    r.pair_s = problem.timetable().split_pairs(summary.s);
    r.feasible = usable(summary.status) && summary.best.feasible;
    if (r.feasible) {
      r.leader_energy = summary.best.leader_energy;
      r.follower_energy = summary.best.follower_energy;
      r.total_energy = summary.best.total_energy;
      r.train_energy = summary.best.train_energy;
    }
    r.evaluations = summary.evaluations;
    r.wall_s = summary.wall_s;
    r.kkt_residual = summary.certificate.kkt_residual;
    r.kkt_residual_rel = summary.certificate.kkt_residual_rel;
    r.probe_ok = summary.certificate.probe_ok;
    r.probe_worst_change = summary.certificate.probe_worst_change;
    for (std::size_t i = 0; i < summary.best.trains.size(); ++i) {
      r.train_profiles.push_back(
          sample_speed_profile(problem.fleet().trains[i].train, summary.best.trains[i]));
    }
    if (problem.n_trains() == 2 && r.train_profiles.size() == 2) {
      r.leader_profile = r.train_profiles[0];
      r.follower_profile = r.train_profiles[1];
    }
    r.timestamp_us = now_us();
    sink->on_result(r);
  };

  if (std::string e = options.validate(); !e.empty()) {
    summary.status = SearchStatus::kInvalidInput;
    summary.message = e;
    publish_result();
    return summary;
  }
  if (!problem.feasibility().ok) {
    summary.status = SearchStatus::kInfeasible;
    summary.message = problem.feasibility().message;
    publish_result();
    return summary;
  }
  const AlgorithmInfo* strategy = find_algorithm(options.strategy);

  // Shared progress state (only for the messages; results never depend on it).
  std::mutex progress_mutex;
  std::int64_t evaluation_counter = 0;
  double best_so_far = 0.0;
  bool has_best = false;

  std::vector<detail::LocalSearchOutput> outputs(static_cast<std::size_t>(options.starts));
  // Progress of start k (k == options.starts: the polish stage below), counted per start.
  auto progress_for = [&](int k, std::int64_t& start_evaluations) {
    return [&, k](const SeparationEvaluation& e) {
      ++start_evaluations;
      if (!sink) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        ++evaluation_counter;
        return;
      }
      ProgressEvent p;
      {
        std::lock_guard<std::mutex> lock(progress_mutex);
        p.evaluation = ++evaluation_counter;
        if (e.feasible && (!has_best || e.total_energy < best_so_far)) {
          best_so_far = e.total_energy;
          has_best = true;
          p.new_best = true;
        }
        p.best_total_energy = has_best ? best_so_far : 0.0;
        p.has_best = has_best;
      }
      p.run_id = summary.run_id;
      p.strategy = options.strategy;
      p.start_index = k;
      p.start_evaluation = start_evaluations;
      p.scenario = options.scenario;
      p.s = e.s;
      p.train_names = train_names;
      p.pair_s = problem.timetable().split_pairs(e.s);
      p.feasible = e.feasible;
      if (e.feasible) {
        p.leader_energy = e.leader_energy;
        p.follower_energy = e.follower_energy;
        p.total_energy = e.total_energy;
        p.train_energy = e.train_energy;
      }
      p.violation_s = e.violation_s;
      p.elapsed_s = std::chrono::duration<double>(clock::now() - t0).count();
      p.timestamp_us = now_us();
      sink->on_progress(p);
    };
  };
  // Start 0 is needed by the floor check below and by its search: placed once (placing it
  // may take evaluations of its own).
  // An inner problem the exact solver refuses (kInvalidInput: e.g. a window that binds on graded
  // track) is not an infeasible point: the search stops and says so, instead of spending its
  // evaluations around it. A train refused alone is refused on the whole line.
  auto refuse = [&](const std::string& why) {
    summary.status = SearchStatus::kInvalidInput;
    summary.message = "the inner solver refuses " + why;
    publish_result();
    return summary;
  };
  for (int i = 0; i < problem.n_trains(); ++i) {
    if (problem.alone(i).status == SolveStatus::kInvalidInput) {
      return refuse(problem.fleet().trains[static_cast<std::size_t>(i)].name + " alone: " + problem.alone(i).message);
    }
  }
  SeparationEvaluation start0_evaluation;
  const std::vector<double> start0 = start_point(problem, options, 0, &start0_evaluation);
  if (!start0_evaluation.feasible && !start0.empty()) {
    start0_evaluation = problem.evaluate(start0);
    if (!start0_evaluation.unsupported.empty()) return refuse("the start: " + start0_evaluation.unsupported);
  }
  // Per start: the first refused evaluation (NLopt strategies stop there, local_search.hpp).
  std::vector<std::string> refused(static_cast<std::size_t>(options.starts));
  auto run_start = [&](int k) {
    detail::LocalSearchInput in;
    in.problem = &problem;
    in.strategy = strategy;
    in.options = &options;
    in.x0 = k == 0 ? start0 : start_point(problem, options, k);
    in.seed = mix_seed(options.seed ^ 0x5EEDull, static_cast<std::uint64_t>(k));
    in.active_subset = options.active_subset && k == 0;
    std::int64_t start_evaluations = 0;
    in.on_evaluation = [&, k, progress = progress_for(k, start_evaluations)](const SeparationEvaluation& e) {
      if (!e.unsupported.empty() && refused[static_cast<std::size_t>(k)].empty()) {
        refused[static_cast<std::size_t>(k)] = e.unsupported;
      }
      progress(e);
    };
    outputs[static_cast<std::size_t>(k)] = detail::run_local_search(in);
    outputs[static_cast<std::size_t>(k)].result.start_index = k;
  };
  // J_1 + J_2 is never below the two trains alone. Where the default start already reaches
  // that floor the separation costs nothing and the start is the global optimum; a
  // derivative-free search would otherwise wander the flat region until its limits.
  if (problem.alone_ok()) {
    const double floor = problem.alone_energy();
    const std::vector<double>& x0 = start0;
    const SeparationEvaluation e =
        start0_evaluation.feasible ? start0_evaluation : problem.evaluate(x0);
    if (e.feasible && e.total_energy <= floor + 1e-12 * std::abs(floor)) {
      std::int64_t start_evaluations = 0;
      progress_for(0, start_evaluations)(e);
      StartResult r;
      r.x0 = r.x = x0;
      r.feasible = true;
      r.total_energy = e.total_energy;
      r.evaluations = 1;
      r.nlopt_result = "not run";
      r.wall_s = std::chrono::duration<double>(clock::now() - t0).count();
      r.message = "the trains' unconstrained runs keep the separation: J = J_1 alone + J_2 alone, "
                  "the lower bound";
      r.best = e;
      summary.starts.push_back(r);
      summary.best_start = 0;
      summary.evaluations = 1;
      summary.best = e;
      summary.s = e.s;
      summary.status = SearchStatus::kConverged;
      summary.message = r.message;
      summary.threads_used = 1;
      summary.certificate = certify(problem, summary.best, options.certificate);
      publish_result();
      return summary;
    }
  }

  summary.threads_used = parallel_for(options.starts, options.threads, run_start);
  for (int k = 0; k < options.starts; ++k) {
    const std::string& why = refused[static_cast<std::size_t>(k)];
    if (why.empty()) continue;
    for (int q = 0; q < options.starts; ++q) {
      summary.starts.push_back(outputs[static_cast<std::size_t>(q)].result);
      summary.evaluations += outputs[static_cast<std::size_t>(q)].result.evaluations;
    }
    return refuse("a timetable of start " + std::to_string(k) + ": " + why);
  }

  // The best start by energy, ties to the lowest index: independent of the thread count.
  bool any_limit = false;
  bool best_converged = false;
  for (int k = 0; k < options.starts; ++k) {
    const detail::LocalSearchOutput& o = outputs[static_cast<std::size_t>(k)];
    summary.starts.push_back(o.result);
    summary.evaluations += o.result.evaluations;
    if (!o.result.feasible) continue;
    if (summary.best_start < 0 ||
        o.result.total_energy < summary.starts[static_cast<std::size_t>(summary.best_start)].total_energy) {
      summary.best_start = k;
      best_converged = o.stop == detail::LocalStop::kConverged;
      any_limit = o.stop == detail::LocalStop::kLimit;
    }
  }
  if (summary.best_start < 0) {
    summary.status = SearchStatus::kFailed;
    summary.message = outputs.empty() ? "no start" : outputs.front().result.message;
    if (summary.message.empty()) summary.message = "no start found a feasible point";
    publish_result();
    return summary;
  }
  const StartResult& best = summary.starts[static_cast<std::size_t>(summary.best_start)];
  summary.best = best.best.feasible ? best.best : problem.evaluate(best.x);
  if (!summary.best.feasible) {  // cannot happen for a deterministic inner solver
    summary.status = SearchStatus::kFailed;
    summary.message = "the best point is not feasible on re-evaluation: " + summary.best.message;
    publish_result();
    return summary;
  }
  summary.s = summary.best.s;
  summary.status = best_converged ? SearchStatus::kConverged
                                  : (any_limit ? SearchStatus::kLimitReached : SearchStatus::kFailed);
  summary.message = best.message;
  // The certificate that stopped a guided search at this very evaluation is the one certify()
  // would compute again (deterministic, same options): reused.
  summary.certificate = best.certificate.computed && best.best.feasible
                            ? best.certificate
                            : certify(problem, summary.best, options.certificate);

  // J is only piecewise smooth: where an inner strategy changes family the multipliers jump
  // and J has a kink (see Certificate::kinks). A gradient method that lands next to one
  // stops without being stationary; a derivative-free polish from its point finishes the
  // job. It runs only when the certificate fails, so a certified result is never touched.
  // cobyla first; a compass search (which walks along a kink by its coordinate steps) if
  // cobyla's linear models across the kink stop it short as well.
  auto certified = [&]() {
    const Certificate& cert = summary.certificate;
    return !cert.computed || (cert.probe_ok && cert.kkt_residual_rel <= 1e-6);
  };
  for (const char* polisher : {"cobyla", "coordinate"}) {
    if (!strategy->uses_gradient || certified() || problem.n_free() == 0) break;
    OuterSearchOptions polish_options = options;
    polish_options.strategy = polisher;
    polish_options.initial_step_rel = std::min(options.initial_step_rel, 0.01);
    detail::LocalSearchInput in;
    in.problem = &problem;
    in.strategy = find_algorithm(polisher);
    in.options = &polish_options;
    in.x0 = problem.free_times(summary.s);
    in.seed = mix_seed(options.seed ^ 0x9011ull, 0);
    in.active_subset = options.active_subset;
    std::int64_t polish_evaluations = 0;
    in.on_evaluation = progress_for(options.starts, polish_evaluations);
    const detail::LocalSearchOutput polished = detail::run_local_search(in);
    summary.evaluations += polished.result.evaluations;
    if (polished.result.feasible && polished.result.total_energy < summary.best.total_energy) {
      summary.best = polished.result.best.feasible ? polished.result.best
                                                   : problem.evaluate(polished.result.x);
      summary.s = summary.best.s;
      summary.certificate = certify(problem, summary.best, options.certificate);
      summary.message += std::string("; polished by ") + polisher + " (" +
                         std::to_string(polished.result.evaluations) +
                         " evaluations): J is not smooth at the gradient method's point";
      if (polished.stop == detail::LocalStop::kConverged) summary.status = SearchStatus::kConverged;
    }
  }
  publish_result();
  return summary;
}

}  // namespace ttsep::outer
