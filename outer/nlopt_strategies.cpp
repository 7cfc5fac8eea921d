// The NLopt adapter: the registry's NLopt strategies (strategy_registry.cpp), the objective and
// constraint callbacks, and the bookkeeping NLopt leaves to its caller (best feasible point,
// exceptions, stop codes).
//
// NLopt facts this file relies on (2.7.1): an exception thrown inside a callback comes back as a
// bare runtime_error, so callbacks catch everything, keep a std::exception_ptr and force_stop;
// COBYLA returns its last point, not its best, so the best feasible point is kept here; NaN or
// HUGE_VAL objectives make COBYLA report success at a useless point, so only finite values are
// returned; roundoff_limited is thrown even when the point is usable.

#include <nlopt.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <stdexcept>

#include "outer/local_search.hpp"
#include "outer/strategy_registry.hpp"

namespace ttsep::outer::detail {

namespace {

nlopt::algorithm algorithm_of(const std::string& name) {
  if (name == "cobyla") return nlopt::LN_COBYLA;
  if (name == "sbplx") return nlopt::LN_SBPLX;
  if (name == "bobyqa") return nlopt::LN_BOBYQA;
  if (name == "neldermead") return nlopt::LN_NELDERMEAD;
  if (name == "praxis") return nlopt::LN_PRAXIS;
  if (name == "direct-l") return nlopt::GN_DIRECT_L;
  if (name == "crs2") return nlopt::GN_CRS2_LM;
  if (name == "slsqp") return nlopt::LD_SLSQP;
  if (name == "mma") return nlopt::LD_MMA;
  if (name == "lbfgs") return nlopt::LD_LBFGS;
  throw std::invalid_argument("no NLopt algorithm for strategy '" + name + "'");
}

const char* result_name(nlopt::result r) {
  switch (r) {
    case nlopt::FAILURE: return "failure";
    case nlopt::INVALID_ARGS: return "invalid_args";
    case nlopt::OUT_OF_MEMORY: return "out_of_memory";
    case nlopt::ROUNDOFF_LIMITED: return "roundoff_limited";
    case nlopt::FORCED_STOP: return "forced_stop";
    case nlopt::SUCCESS: return "success";
    case nlopt::STOPVAL_REACHED: return "stopval_reached";
    case nlopt::FTOL_REACHED: return "ftol_reached";
    case nlopt::XTOL_REACHED: return "xtol_reached";
    case nlopt::MAXEVAL_REACHED: return "maxeval_reached";
    case nlopt::MAXTIME_REACHED: return "maxtime_reached";
    default: return "unknown";
  }
}

// State shared by the callbacks of one run.
struct Context {
  const SeparationProblem* problem = nullptr;
  Formulation formulation = Formulation::kConstrained;
  double min_gap_s = 0.0;
  const EvaluationCallback* callback = nullptr;
  nlopt::opt* opt = nullptr;

  // The last evaluation (COBYLA asks for the objective and then each constraint at one x).
  std::vector<double> last_v;
  SeparationEvaluation last;
  bool has_last = false;

  std::vector<double> best_x;
  double best_energy = 0.0;
  SeparationEvaluation best_evaluation;
  bool has_best = false;
  double worst_feasible = 0.0;  // largest feasible J seen: the base of the fallback value
  bool has_feasible = false;
  int evaluations = 0;
  int max_evals = 0;       // > 0: stop NLopt once this many evaluations are done
  bool hit_limit = false;  // force_stop came from max_evals, not from an error
  int infeasible = 0;
  std::exception_ptr error;
  SeparationProblem::WarmStarts warm;
  bool has_warm = false;

  std::vector<double> times_of(const std::vector<double>& v) const {
    if (formulation == Formulation::kUnitBox) return unit_box_to_times(*problem, v, min_gap_s);
    return v;
  }

  const SeparationEvaluation& evaluate(const std::vector<double>& v) {
    if (has_last && v == last_v) return last;
    const std::vector<double> x = times_of(v);
    last = problem->evaluate(x, has_warm ? &warm : nullptr);
    last_v = v;
    has_last = true;
    ++evaluations;
    // Some algorithms (COBYLA, CRS2) run past their own maxeval; the limit is ours.
    if (max_evals > 0 && evaluations >= max_evals && opt) {
      hit_limit = true;
      opt->force_stop();
    }
    if (last.feasible) {
      // The next trial point is usually close: restart both inner solves from this one.
      warm.leader = last.leader.warm_start;
      warm.follower = last.follower.warm_start;
      has_warm = true;
      worst_feasible = has_feasible ? std::max(worst_feasible, last.total_energy) : last.total_energy;
      has_feasible = true;
      // The reported point must be inside the bounds and strictly ordered.
      bool ordered = problem->bound_violation_s(x) <= 0.0;
      for (std::size_t i = 0; i + 1 < x.size(); ++i) ordered = ordered && x[i] < x[i + 1];
      if (ordered && (!has_best || last.total_energy < best_energy)) {
        best_energy = last.total_energy;
        best_x = x;
        best_evaluation = last;
        has_best = true;
      }
    } else {
      ++infeasible;
      // An inner solve that did not converge gives no violation measure: use the distance
      // (seconds, max norm) to the best feasible point, so that COBYLA is led back there.
      if (!last.violation_measured && has_best) {
        double d = 0.0;
        for (std::size_t i = 0; i < x.size(); ++i) d = std::max(d, std::abs(x[i] - best_x[i]));
        last.violation_s = std::max(last.violation_s, d);
      }
    }
    if (*callback) (*callback)(last);
    return last;
  }

  // A finite value above every feasible one seen, growing with the violation: never an energy
  // that could be mistaken for the optimum, never NaN or HUGE_VAL.
  double fallback(double violation_s) const {
    const double base = has_feasible ? worst_feasible : 0.0;
    return base + (std::abs(base) + 1.0) * (1.0 + std::min(violation_s, 1e6));
  }
};

double objective(unsigned n, const double* v, double* grad, void* data) {
  auto* c = static_cast<Context*>(data);
  try {
    const std::vector<double> vv(v, v + n);
    const SeparationEvaluation& e = c->evaluate(vv);
    if (!e.feasible) {
      if (grad) std::fill(grad, grad + n, 0.0);
      return c->fallback(e.violation_s);
    }
    if (grad) {
      std::vector<double> g = e.gradient;
      if (c->formulation == Formulation::kUnitBox) {
        g = unit_box_gradient(*c->problem, vv, e.gradient, c->min_gap_s);
      }
      std::copy(g.begin(), g.end(), grad);
    }
    return e.total_energy;
  } catch (...) {
    c->error = std::current_exception();
    c->opt->force_stop();
    if (grad) std::fill(grad, grad + n, 0.0);
    return c->fallback(1.0);
  }
}

// Ordering: x_i - x_{i+1} + gap <= 0 for i = 0..m-2 (vector constraint, exact gradient).
void ordering_constraints(unsigned m, double* result, unsigned n, const double* x, double* grad,
                          void* data) {
  auto* c = static_cast<Context*>(data);
  if (grad) std::fill(grad, grad + static_cast<std::size_t>(m) * n, 0.0);
  for (unsigned i = 0; i < m; ++i) {
    result[i] = x[i] - x[i + 1] + c->min_gap_s;
    if (grad) {
      grad[i * n + i] = 1.0;
      grad[i * n + i + 1] = -1.0;
    }
  }
}

// The inner solvers' violation: -1 s when both trains are solved, the violation in seconds
// otherwise (COBYLA only; it needs no gradient).
double inner_feasibility_constraint(unsigned n, const double* x, double* grad, void* data) {
  auto* c = static_cast<Context*>(data);
  if (grad) std::fill(grad, grad + n, 0.0);
  try {
    const SeparationEvaluation& e = c->evaluate(std::vector<double>(x, x + n));
    return e.feasible ? -1.0 : std::min(std::max(e.violation_s, 1e-9), 1e6);
  } catch (...) {
    c->error = std::current_exception();
    c->opt->force_stop();
    return 1.0;
  }
}

}  // namespace

std::vector<double> unit_box_to_times(const SeparationProblem& problem, const std::vector<double>& u,
                                      double min_gap_s) {
  const FreeBounds& b = problem.bounds();
  std::vector<double> x(u.size());
  for (std::size_t j = 0; j < u.size(); ++j) {
    const double uj = std::clamp(u[j], 0.0, 1.0);
    double a = b.lower_s[j];
    if (j > 0) a = std::max(a, x[j - 1] + min_gap_s);
    a = std::min(a, b.upper_s[j]);
    x[j] = a + uj * (b.upper_s[j] - a);
  }
  return x;
}

std::vector<double> times_to_unit_box(const SeparationProblem& problem, const std::vector<double>& x,
                                      double min_gap_s) {
  const FreeBounds& b = problem.bounds();
  std::vector<double> u(x.size());
  for (std::size_t j = 0; j < x.size(); ++j) {
    double a = b.lower_s[j];
    if (j > 0) a = std::max(a, x[j - 1] + min_gap_s);
    a = std::min(a, b.upper_s[j]);
    const double width = b.upper_s[j] - a;
    u[j] = width > 0.0 ? std::clamp((x[j] - a) / width, 0.0, 1.0) : 0.5;
  }
  return u;
}

std::vector<double> unit_box_gradient(const SeparationProblem& problem, const std::vector<double>& u,
                                      const std::vector<double>& grad_x, double min_gap_s) {
  // s_j = (1 - u_j) a_j + u_j hi_j with a_j = s_{j-1} + gap where that exceeds lo_j:
  // ds_j/du_j = hi_j - a_j, ds_j/ds_{j-1} = (1 - u_j) [a_j follows s_{j-1}].
  const FreeBounds& b = problem.bounds();
  const std::size_t m = u.size();
  const std::vector<double> x = unit_box_to_times(problem, u, min_gap_s);
  std::vector<double> a(m), follows(m, 0.0);
  for (std::size_t j = 0; j < m; ++j) {
    a[j] = b.lower_s[j];
    if (j > 0 && x[j - 1] + min_gap_s > a[j] && x[j - 1] + min_gap_s < b.upper_s[j]) {
      a[j] = x[j - 1] + min_gap_s;
      follows[j] = 1.0 - std::clamp(u[j], 0.0, 1.0);
    }
    a[j] = std::min(a[j], b.upper_s[j]);
  }
  std::vector<double> g(m);
  double w = 0.0;  // dJ/ds_j including everything downstream
  for (std::size_t k = m; k-- > 0;) {
    w = grad_x[k] + (k + 1 < m ? follows[k + 1] * w : 0.0);
    g[k] = (b.upper_s[k] - a[k]) * w;
  }
  return g;
}

LocalSearchOutput run_nlopt_search(const LocalSearchInput& input) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  const SeparationProblem& problem = *input.problem;
  const StrategyInfo& strategy = *input.strategy;
  const OuterSearchOptions& options = *input.options;
  const unsigned m = static_cast<unsigned>(problem.n_free());

  LocalSearchOutput out;
  out.result.x0 = input.x0;

  Context c;
  c.problem = &problem;
  c.formulation = strategy.formulation;
  c.min_gap_s = options.min_gap_s;
  c.callback = &input.on_evaluation;

  auto finish = [&](LocalStop stop, std::string code, std::string message) {
    out.stop = stop;
    out.result.nlopt_result = std::move(code);
    out.result.message = std::move(message);
    out.result.evaluations = c.evaluations;
    out.result.infeasible_evaluations = c.infeasible;
    out.result.feasible = c.has_best;
    if (c.has_best) {
      out.result.x = c.best_x;
      out.result.total_energy = c.best_energy;
      out.result.best = c.best_evaluation;
    }
    if (!c.has_best && out.stop != LocalStop::kFailed) {
      out.stop = LocalStop::kFailed;
      if (out.result.message.empty()) out.result.message = "no feasible point was evaluated";
    }
    out.result.wall_s = std::chrono::duration<double>(clock::now() - t0).count();
    return out;
  };

  if (m == 0) {  // nothing to choose: evaluate the one timetable
    c.evaluate({});
    if (!c.last.feasible) return finish(LocalStop::kFailed, "none", c.last.message);
    c.best_x = {};
    c.best_energy = c.last.total_energy;
    c.best_evaluation = c.last;
    c.has_best = true;
    return finish(LocalStop::kConverged, "none", "no free appointed times");
  }

  try {
    nlopt::srand(input.seed);
    nlopt::opt opt(algorithm_of(strategy.name), m);
    c.opt = &opt;
    const FreeBounds& b = problem.bounds();
    std::vector<double> v0, step(m);
    if (strategy.formulation == Formulation::kUnitBox) {
      opt.set_lower_bounds(std::vector<double>(m, 0.0));
      opt.set_upper_bounds(std::vector<double>(m, 1.0));
      v0 = times_to_unit_box(problem, input.x0, options.min_gap_s);
      for (unsigned i = 0; i < m; ++i) step[i] = options.initial_step_rel;
    } else {
      opt.set_lower_bounds(b.lower_s);
      opt.set_upper_bounds(b.upper_s);
      v0 = input.x0;
      for (unsigned i = 0; i < m; ++i) {
        step[i] = std::max(options.initial_step_rel * (b.upper_s[i] - b.lower_s[i]), 1e-6);
      }
    }
    opt.set_min_objective(objective, &c);
    if (strategy.formulation == Formulation::kConstrained) {
      if (m >= 2) {
        opt.add_inequality_mconstraint(ordering_constraints, &c,
                                       std::vector<double>(m - 1, 1e-9));
      }
      if (!strategy.uses_gradient) {
        opt.add_inequality_constraint(inner_feasibility_constraint, &c, 0.0);
      }
    }
    if (!strategy.global) opt.set_initial_step(step);
    opt.set_maxeval(options.max_evals);
    opt.set_maxtime(options.max_time_s);
    opt.set_xtol_rel(options.xtol_rel);
    if (options.ftol_rel > 0.0) opt.set_ftol_rel(options.ftol_rel);
    if (strategy.name == "lbfgs" || strategy.name == "mma" || strategy.name == "slsqp") {
      opt.set_xtol_abs(std::vector<double>(m, 0.0));
    }
    // MMA's inner (dual) iteration has no limit of its own and can spin for seconds near
    // the optimum, where the model's conservative terms stop changing.
    if (strategy.name == "mma") opt.set_param("inner_maxeval", 50);

    // The start is evaluated here first: some algorithms (BOBYQA) move the initial point
    // away from the bounds before their first evaluation, and the result must never be
    // worse than the start.
    c.max_evals = options.max_evals;
    c.evaluate(v0);
    double f = 0.0;
    nlopt::result r = nlopt::FAILURE;
    std::string code;
    try {
      r = opt.optimize(v0, f);
      code = result_name(r);
    } catch (const nlopt::roundoff_limited&) {
      r = nlopt::ROUNDOFF_LIMITED;
      code = "roundoff_limited";
    } catch (const nlopt::forced_stop&) {
      r = nlopt::FORCED_STOP;
      code = "forced_stop";
    } catch (const std::runtime_error&) {
      // NLOPT_FAILURE, thrown as a bare runtime_error: for the gradient methods this is
      // their line search stalling at round-off near the optimum.
      r = nlopt::FAILURE;
      code = "failure";
    }
    if (c.error) std::rethrow_exception(c.error);
    if (r == nlopt::FORCED_STOP && c.hit_limit) {
      r = nlopt::MAXEVAL_REACHED;
      code = result_name(r);
    }
    if (r == nlopt::FAILURE && c.has_best) {
      return finish(LocalStop::kConverged, code,
                    "NLopt's generic failure after progress (its line search at round-off); the "
                    "best point is kept and certified");
    }
    switch (r) {
      case nlopt::SUCCESS:
      case nlopt::STOPVAL_REACHED:
      case nlopt::FTOL_REACHED:
      case nlopt::XTOL_REACHED:
        return finish(LocalStop::kConverged, code, "");
      case nlopt::ROUNDOFF_LIMITED:
        return finish(LocalStop::kConverged, code, "round-off limited (the best point is usable)");
      case nlopt::MAXEVAL_REACHED:
        return finish(LocalStop::kLimit, code, "stopped at max_evals");
      case nlopt::MAXTIME_REACHED:
        return finish(LocalStop::kLimit, code, "stopped at max_time_s");
      default:
        return finish(LocalStop::kFailed, code, "NLopt stopped with " + code);
    }
  } catch (const std::invalid_argument& e) {
    return finish(LocalStop::kFailed, "invalid_args",
                  std::string("NLopt rejected the problem for '") + strategy.name + "': " + e.what());
  } catch (const std::exception& e) {
    return finish(LocalStop::kFailed, "exception", std::string("exception: ") + e.what());
  } catch (...) {
    return finish(LocalStop::kFailed, "exception", "unknown exception");
  }
}

}  // namespace ttsep::outer::detail
