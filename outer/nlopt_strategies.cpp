// The NLopt adapter: the registry's NLopt strategies (algorithm_registry.cpp), the objective and
// constraint callbacks, and the bookkeeping NLopt leaves to its caller (best feasible point,
// exceptions, stop codes).
//
// NLopt facts this file relies on (2.7.1): an exception thrown inside a callback comes back as a
// bare runtime_error, so callbacks catch everything, keep a std::exception_ptr and force_stop;
// COBYLA returns its last point, not its best, so the best feasible point is kept here; NaN or
// HUGE_VAL objectives make COBYLA report success at a useless point, so only finite values are
// returned; roundoff_limited is thrown even when the point is usable.
//
// The guided strategies (AlgorithmInfo::guided: cobyla, sbplx) stay derivative-free in their
// steps, but the sensitivities stop and steer them (docs/theory.md §5):
// - they search only the free times J depends on at the start (a gradient component or an
//   active window), the others held fixed; where the sensitivities at the best point show a
//   component above the stopping tolerance outside that subset, or a certificate probe lowers J
//   there, the run restarts from the best point on the enlarged subset;
// - each time the best point improves, its KKT residual is checked (no evaluation); when every
//   component is small (no kink allowance), the full certificate (probes) runs, at most once per as many search evaluations as
//   the last one cost, and a passing certificate stops the search (stop code "certified").
// - Subplex restarted on a new set of times gets its variables ordered by the last run's
//   progress (subplex_variable_order), as its own cycles order them.

#include <nlopt.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <exception>
#include <limits>
#include <stdexcept>

#include "outer/certificate.hpp"
#include "outer/local_search.hpp"
#include "outer/algorithm_registry.hpp"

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

// The free times one NLopt run moves, x[index[k]], the others held at base. With every index
// it is the whole problem (bounds from FreeBounds, ordering between all neighbours).
struct Subspace {
  const SeparationProblem* problem = nullptr;  // a fleet's coupling between pairs
  std::vector<double> base;   // all free times; entries outside index stay fixed
  std::vector<int> index;     // increasing
  std::vector<double> lo, hi; // bounds of each moved time: its box, and fixed neighbours +- gap
  std::vector<char> chained;  // chained[k]: index[k] - 1 == index[k - 1] (ordered by a constraint)
};

Subspace make_subspace(const SeparationProblem& problem, std::vector<double> base,
                       std::vector<int> index, double gap) {
  const FreeBounds& b = problem.bounds();
  Subspace sp;
  sp.problem = &problem;
  const std::size_t m = b.lower_s.size(), k_n = index.size();
  std::vector<char> fixed(m, 1);
  for (int i : index) fixed[static_cast<std::size_t>(i)] = 0;
  for (std::size_t k = 0; k < k_n; ++k) {
    const int i = index[k];
    double lo = b.lower_s[i], hi = b.upper_s[i];
    // Ordered neighbours are the previous and next time of the same pair.
    const bool after = problem.ordered_after_previous(i);
    const bool before = static_cast<std::size_t>(i) + 1 < m && problem.ordered_after_previous(i + 1);
    const bool chained = after && k > 0 && index[k - 1] == i - 1;
    const bool next_moves = before && k + 1 < k_n && index[k + 1] == i + 1;
    // A fixed neighbour is a bound; never one that excludes the base point itself.
    if (after && !chained) lo = std::max(lo, std::min(base[i - 1] + gap, base[i]));
    if (before && !next_moves) hi = std::min(hi, std::max(base[i + 1] - gap, base[i]));
    if (problem.coupled()) {  // so are the fixed times of the adjacent pairs
      const FreeRange r = problem.coupling_range(i, base, fixed);
      lo = std::max(lo, std::min(r.lower_s, base[i]));
      hi = std::min(hi, std::max(r.upper_s, base[i]));
    }
    sp.lo.push_back(lo);
    sp.hi.push_back(hi);
    sp.chained.push_back(chained ? 1 : 0);
  }
  sp.base = std::move(base);
  sp.index = std::move(index);
  return sp;
}

Subspace whole_problem(const SeparationProblem& problem, double gap) {
  std::vector<int> all(static_cast<std::size_t>(problem.n_free()));
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  return make_subspace(problem, std::vector<double>(all.size(), 0.0), all, gap);
}

// The unit box u in [0, 1]^K onto the ordered moved times: s = a + u (b - a), a = max(lo,
// previous moved time + gap) where the previous one is chained, b = hi; for a fleet a and b
// are narrowed further by the coupling with the moved times before (FreeRange: exact, so every
// u maps to a feasible point).
struct UnitStep {
  double a = 0.0, b = 0.0;
  int a_from = -1, b_from = -1;  // the moved time a (b) follows, if any
  double a_slope = 1.0, b_slope = 1.0;  // da/dx[a_from], db/dx[b_from] (FreeRange)
};

std::vector<double> subspace_unit_to_times(const Subspace& sp, const std::vector<double>& u, double gap,
                                           std::vector<UnitStep>* steps = nullptr) {
  std::vector<double> x = sp.base;
  const bool coupled = sp.problem && sp.problem->coupled();
  std::vector<char> assigned(coupled ? x.size() : 0, 0);
  if (steps) steps->assign(sp.index.size(), UnitStep{});
  for (std::size_t k = 0; k < sp.index.size(); ++k) {
    double a = sp.lo[k], b = sp.hi[k];
    int a_from = -1, b_from = -1;
    double a_slope = 1.0, b_slope = 1.0;
    if (sp.chained[k]) {
      const double prev = x[sp.index[k - 1]] + gap;
      if (prev > a) {
        a = prev;
        a_from = sp.index[k - 1];
      }
    }
    if (coupled) {
      const FreeRange r = sp.problem->coupling_range(sp.index[k], x, assigned);
      if (r.lower_s > a) {
        a = r.lower_s;
        a_from = r.lower_from;
        a_slope = r.lower_slope;
      }
      if (r.upper_s < b) {
        b = r.upper_s;
        b_from = r.upper_from;
        b_slope = r.upper_slope;
      }
      assigned[static_cast<std::size_t>(sp.index[k])] = 1;
    }
    if (!(a < b)) {  // pinned at b
      a = b;
      a_from = b_from;
      a_slope = b_slope;
    }
    x[sp.index[k]] = a + std::clamp(u[k], 0.0, 1.0) * (b - a);
    if (steps) (*steps)[k] = {a, b, a_from, b_from, a_slope, b_slope};
  }
  return x;
}

std::vector<double> subspace_times_to_unit(const Subspace& sp, const std::vector<double>& x, double gap) {
  std::vector<double> u(sp.index.size());
  const bool coupled = sp.problem && sp.problem->coupled();
  std::vector<char> assigned(coupled ? x.size() : 0, 0);
  for (std::size_t k = 0; k < sp.index.size(); ++k) {
    double a = sp.lo[k], b = sp.hi[k];
    if (sp.chained[k]) a = std::max(a, x[sp.index[k - 1]] + gap);
    if (coupled) {
      const FreeRange r = sp.problem->coupling_range(sp.index[k], x, assigned);
      a = std::max(a, r.lower_s);
      b = std::min(b, r.upper_s);
      assigned[static_cast<std::size_t>(sp.index[k])] = 1;
    }
    a = std::min(a, b);
    const double width = b - a;
    u[k] = width > 0.0 ? std::clamp((x[sp.index[k]] - a) / width, 0.0, 1.0) : 0.5;
  }
  return u;
}

std::vector<double> subspace_unit_gradient(const Subspace& sp, const std::vector<double>& u,
                                           const std::vector<double>& grad_x, double gap) {
  // s_k = (1 - u_k) a_k + u_k b_k: ds_k/du_k = b_k - a_k, ds_k/d(what a_k follows) = 1 - u_k,
  // ds_k/d(what b_k follows) = u_k; accumulated backwards through the map's order.
  const std::size_t n = u.size();
  std::vector<UnitStep> steps;
  subspace_unit_to_times(sp, u, gap, &steps);
  std::vector<double> w = grad_x;  // dJ/ds_i including everything downstream
  std::vector<double> g(n);
  for (std::size_t k = n; k-- > 0;) {
    const double wk = w[static_cast<std::size_t>(sp.index[k])];
    const double uk = std::clamp(u[k], 0.0, 1.0);
    g[k] = (steps[k].b - steps[k].a) * wk;
    if (steps[k].a_from >= 0) w[static_cast<std::size_t>(steps[k].a_from)] += (1.0 - uk) * steps[k].a_slope * wk;
    if (steps[k].b_from >= 0) w[static_cast<std::size_t>(steps[k].b_from)] += uk * steps[k].b_slope * wk;
  }
  return g;
}

// Why a guided run stopped NLopt from the callback.
enum class GuideStop { kNone, kCertified, kEnlarge };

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
  // The last feasible evaluation: every inner solve restarts from it, and a train whose
  // windows a trial leaves unchanged is copied from it instead of solved again (a step of
  // the subplex or a unit-box coordinate of COBYLA's first simplex moves a few free times,
  // each in two trains).
  SeparationEvaluation warm;
  bool has_warm = false;
  const Subspace* sub = nullptr;   // what the current NLopt run moves
  std::vector<int> ordered_pairs;  // k with chained[k]: v[k-1] + gap <= v[k] is a constraint
  // Fleets: couplings between moved times, v[later] - v[earlier] >= gap (positions in v); the
  // consecutive ones only (span <= 1): the others the inner-feasibility constraint covers.
  struct MovedCoupling {
    unsigned earlier = 0, later = 0;
    double gap_s = 0.0;
  };
  std::vector<MovedCoupling> couplings;
  bool in_optimize = false;        // opt->force_stop only while NLopt runs
  std::vector<int> nlopt_order;    // NLopt's variable q is the subspace's position nlopt_order[q]
  std::vector<double> to_subspace(const double* w, unsigned n) const {
    std::vector<double> v(w, w + n);
    for (unsigned q = 0; q < nlopt_order.size() && q < n; ++q) v[static_cast<std::size_t>(nlopt_order[q])] = w[q];
    return v;
  }

  // The guide (guided strategies only; see the file comment).
  bool guided = false, subset = false;
  double stop_kkt_rel = 0.0;  // 0: no certified stop
  const CertificateOptions* certificate_options = nullptr;
  std::vector<char> moved;       // per free time: in the subset
  bool best_changed = false, check_pending = false;
  int next_full_check = 0;       // search evaluations before the next certificate may run
  GuideStop guide_stop = GuideStop::kNone;
  std::vector<int> enlarge;      // free times to add (indices into x)
  Certificate stop_certificate;  // the one that stopped the search
  Certificate last_certificate;  // the last full check's (at certified_energy)
  // A focus round (see run_nlopt_search): NLopt moves only the free times the last failing
  // certificate named; the others' sensitivities neither enlarge the set nor block a check.
  bool focus_round = false;
  std::vector<char> focus;  // per free time: moved in the focus round
  int focus_rounds = 0, restarts = 0;  // StartResult's
  double certified_energy = NAN; // the best energy a certificate was last run at
  int check_evaluations = 0;
  double evaluation_s = 0.0, unconverged_s = 0.0;  // StartResult's diagnosis
  int unconverged = 0;
  std::string first_unconverged;  // the first such evaluation's message, for a failed search

  std::vector<double> times_of(const std::vector<double>& v) const {
    if (formulation == Formulation::kUnitBox) return subspace_unit_to_times(*sub, v, min_gap_s);
    std::vector<double> x = sub->base;
    for (std::size_t k = 0; k < sub->index.size(); ++k) x[sub->index[k]] = v[k];
    return x;
  }

  void request_stop(GuideStop why) {
    guide_stop = why;
    if (in_optimize && opt) opt->force_stop();
  }

  // Runs the full certificate at the best point; stops when it certifies (if may_stop), asks
  // for an enlargement when a probe lowers J at a fixed free time.
  void full_check(bool may_stop = true) {
    check_pending = false;
    certified_energy = best_energy;
    Certificate c = certify(*problem, best_evaluation, *certificate_options);
    check_evaluations += c.evaluations;
    next_full_check = evaluations + std::max(c.evaluations, 16);
    if (may_stop && c.probe_ok && c.kkt_residual_rel <= stop_kkt_rel) {
      stop_certificate = std::move(c);
      request_stop(GuideStop::kCertified);
      return;
    }
    last_certificate = c;
    if (!subset || focus_round) return;
    for (int j : c.probe_lower) {
      if (!moved[static_cast<std::size_t>(j - 2)]) enlarge.push_back(j - 2);
    }
    if (!enlarge.empty()) request_stop(GuideStop::kEnlarge);
  }

  // After an evaluation that improved the best point (or while a check waits for its turn).
  void guide_check(bool may_stop = true) {
    best_changed = false;
    const KktResidual k = kkt_residual(*problem, best_evaluation, *certificate_options);
    const double tol = stop_kkt_rel * k.scale;
    std::vector<int> outside;
    bool small = true;
    for (std::size_t i = 0; i < k.components.size(); ++i) {
      if (!(k.components[i] > tol)) continue;
      if (focus_round && !focus[i]) continue;  // held on purpose (kinks, the last check's)
      if (subset && !moved[i]) {
        outside.push_back(static_cast<int>(i));
      } else {
        small = false;
      }
    }
    if (!outside.empty()) {
      enlarge = std::move(outside);
      request_stop(GuideStop::kEnlarge);
      return;
    }
    // Only where the sensitivities themselves vanish: the certificate also accepts a point
    // within its 1 ms kink step of a kink, which may still be above the optimum by that step
    // times the slope; there the search goes on to its own tolerance.
    if (stop_kkt_rel <= 0.0 || !small) {
      check_pending = false;
      return;
    }
    if (evaluations < next_full_check) {
      check_pending = true;
      return;
    }
    full_check(may_stop);
  }

  const SeparationEvaluation& evaluate(const std::vector<double>& v) {
    if (has_last && v == last_v) return last;
    const std::vector<double> x = times_of(v);
    const auto started = std::chrono::steady_clock::now();
    last = has_warm ? problem->evaluate_near(x, warm) : problem->evaluate(x);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    evaluation_s += seconds;
    if (!last.feasible && !last.violation_measured) {
      ++unconverged;
      unconverged_s += seconds;
      if (first_unconverged.empty()) first_unconverged = last.message;
    }
    last_v = v;
    has_last = true;
    ++evaluations;
    // Some algorithms (COBYLA, CRS2) run past their own maxeval; the limit is ours.
    if (max_evals > 0 && evaluations >= max_evals) {
      hit_limit = true;
      if (in_optimize && opt) opt->force_stop();  // outside a run, opt may be a past round's
    }
    if (!last.unsupported.empty() && !error) {
      // Refused, not infeasible: stop here (run_outer_search reports it as invalid input).
      error = std::make_exception_ptr(std::runtime_error("the inner solver refuses " + last.unsupported));
      if (in_optimize && opt) opt->force_stop();
    }
    if (last.feasible) {
      // The next trial point is usually close: restart every inner solve from this one.
      warm = last;
      has_warm = true;
      worst_feasible = has_feasible ? std::max(worst_feasible, last.total_energy) : last.total_energy;
      has_feasible = true;
      // The reported point must be inside the bounds and strictly ordered.
      bool ordered = problem->bound_violation_s(x) <= 0.0;
      for (std::size_t i = 0; i + 1 < x.size(); ++i) {
        ordered = ordered && (!problem->ordered_after_previous(static_cast<int>(i) + 1) || x[i] < x[i + 1]);
      }
      if (ordered && (!has_best || last.total_energy < best_energy)) {
        best_energy = last.total_energy;
        best_x = x;
        best_evaluation = last;
        has_best = true;
        best_changed = true;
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
    if (guided && has_best && guide_stop == GuideStop::kNone && (best_changed || check_pending)) {
      guide_check();
    }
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
    const std::vector<double> vv = c->to_subspace(v, n);
    const SeparationEvaluation& e = c->evaluate(vv);
    if (!e.feasible) {
      if (grad) std::fill(grad, grad + n, 0.0);
      return c->fallback(e.violation_s);
    }
    if (grad) {
      std::vector<double> g(n);
      if (c->formulation == Formulation::kUnitBox) {
        g = subspace_unit_gradient(*c->sub, vv, e.gradient, c->min_gap_s);
      } else {
        for (unsigned k = 0; k < n; ++k) g[k] = e.gradient[c->sub->index[k]];
      }
      for (unsigned q = 0; q < n; ++q) grad[q] = g[c->nlopt_order.empty() ? q : static_cast<unsigned>(c->nlopt_order[q])];
    }
    return e.total_energy;
  } catch (...) {
    c->error = std::current_exception();
    c->opt->force_stop();
    if (grad) std::fill(grad, grad + n, 0.0);
    return c->fallback(1.0);
  }
}

// Ordering: v_{k-1} - v_k + gap <= 0 for each chained k (vector constraint, exact gradient).
void ordering_constraints(unsigned m, double* result, unsigned n, const double* x, double* grad,
                          void* data) {
  auto* c = static_cast<Context*>(data);
  if (grad) std::fill(grad, grad + static_cast<std::size_t>(m) * n, 0.0);
  for (unsigned i = 0; i < m; ++i) {
    const unsigned k = static_cast<unsigned>(c->ordered_pairs[i]);
    result[i] = x[k - 1] - x[k] + c->min_gap_s;
    if (grad) {
      grad[i * n + k - 1] = 1.0;
      grad[i * n + k] = -1.0;
    }
  }
}

// A fleet's coupling: v_earlier - v_later + gap <= 0 (vector constraint, exact gradient).
void coupling_constraints(unsigned m, double* result, unsigned n, const double* x, double* grad,
                          void* data) {
  auto* c = static_cast<Context*>(data);
  if (grad) std::fill(grad, grad + static_cast<std::size_t>(m) * n, 0.0);
  for (unsigned i = 0; i < m; ++i) {
    const Context::MovedCoupling& mc = c->couplings[i];
    result[i] = x[mc.earlier] - x[mc.later] + mc.gap_s;
    if (grad) {
      grad[i * n + mc.earlier] = 1.0;
      grad[i * n + mc.later] = -1.0;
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

// Free times j in the same pair as i (consecutive entries of x, ordered within the pair).
bool in_same_pair(const SeparationProblem& problem, int i, int j) {
  if (j < 0 || j >= problem.n_free()) return false;
  for (int k = std::min(i, j) + 1; k <= std::max(i, j); ++k) {
    if (!problem.ordered_after_previous(k)) return false;
  }
  return true;
}

constexpr int kEnlargeReach = 2;

// The free times a failing certificate names: a KKT component above the stopping tolerance
// (kinks left out), a probe that lowered J, and the free times tied to either by an active
// coupling (a probe of a group names its first member only).
std::vector<int> focus_set(const SeparationProblem& problem, const std::vector<double>& x,
                           const Certificate& cert, double stop_kkt_rel, double bound_tolerance_s) {
  const std::size_t m = x.size();
  if (!cert.computed || cert.kkt_components.size() != m) return {};
  std::vector<char> in(m, 0);
  const double scale = cert.kkt_residual_rel > 0.0 ? cert.kkt_residual / cert.kkt_residual_rel : 0.0;
  for (std::size_t i = 0; i < m; ++i) {
    if (scale > 0.0 && cert.kkt_components[i] > stop_kkt_rel * scale) in[i] = 1;
  }
  for (int j : cert.probe_lower) in[static_cast<std::size_t>(j - 2)] = 1;
  for (const std::vector<int>& group : coupled_groups(problem, x, bound_tolerance_s)) {
    bool any = false;
    for (int i : group) any = any || in[static_cast<std::size_t>(i)];
    if (any) {
      for (int i : group) in[static_cast<std::size_t>(i)] = 1;
    }
  }
  std::vector<int> out;
  for (std::size_t i = 0; i < m; ++i) {
    if (in[i]) out.push_back(static_cast<int>(i));
  }
  return out;
}

}  // namespace

std::vector<int> subplex_variable_order(const std::vector<int>& index, const std::vector<double>& progress_s) {
  std::vector<int> order(index.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
  auto progress = [&](int k) {
    const std::size_t i = static_cast<std::size_t>(index[static_cast<std::size_t>(k)]);
    return i < progress_s.size() ? std::abs(progress_s[i]) : 0.0;
  };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return progress(a) > progress(b); });
  return order;
}

std::vector<double> unit_box_to_times(const SeparationProblem& problem, const std::vector<double>& u,
                                      double min_gap_s) {
  return subspace_unit_to_times(whole_problem(problem, min_gap_s), u, min_gap_s);
}

std::vector<double> times_to_unit_box(const SeparationProblem& problem, const std::vector<double>& x,
                                      double min_gap_s) {
  return subspace_times_to_unit(whole_problem(problem, min_gap_s), x, min_gap_s);
}

std::vector<double> unit_box_gradient(const SeparationProblem& problem, const std::vector<double>& u,
                                      const std::vector<double>& grad_x, double min_gap_s) {
  return subspace_unit_gradient(whole_problem(problem, min_gap_s), u, grad_x, min_gap_s);
}

LocalSearchOutput run_nlopt_search(const LocalSearchInput& input) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  const SeparationProblem& problem = *input.problem;
  const AlgorithmInfo& strategy = *input.strategy;
  const OuterSearchOptions& options = *input.options;
  const unsigned m = static_cast<unsigned>(problem.n_free());

  LocalSearchOutput out;
  out.result.x0 = input.x0;

  Context c;
  c.problem = &problem;
  // A fleet's derivative-free constrained strategies (cobyla) search on the unit box: the
  // exact map onto the coupled set keeps every trial feasible, where linear models of the
  // many nearly active couplings stall them in a corner (docs/fleet.md §3).
  c.formulation = problem.coupled() && !strategy.uses_gradient ? Formulation::kUnitBox : strategy.formulation;
  c.min_gap_s = options.min_gap_s;
  c.callback = &input.on_evaluation;
  c.guided = strategy.guided && (options.certified_stop_kkt_rel > 0.0 || options.active_subset);
  c.subset = c.guided && input.active_subset;
  c.stop_kkt_rel = strategy.guided ? options.certified_stop_kkt_rel : 0.0;
  c.certificate_options = &options.certificate;
  c.moved.assign(m, c.subset ? 0 : 1);

  auto finish = [&](LocalStop stop, std::string code, std::string message) {
    out.stop = stop;
    out.result.nlopt_result = std::move(code);
    out.result.message = std::move(message);
    out.result.evaluations = c.evaluations;
    out.result.infeasible_evaluations = c.infeasible;
    out.result.check_evaluations = c.check_evaluations;
    out.result.evaluation_s = c.evaluation_s;
    out.result.unconverged_evaluations = c.unconverged;
    out.result.unconverged_s = c.unconverged_s;
    out.result.moved_free_times = static_cast<int>(std::count(c.moved.begin(), c.moved.end(), 1));
    if (out.result.nlopt_result == "certified" && c.has_best && c.certified_energy == c.best_energy) {
      out.result.certificate = c.stop_certificate;
    }
    out.result.focus_rounds = c.focus_rounds;
    out.result.restarts = c.restarts;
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
    // Where inner solves did not converge, those points may be feasible: say so, with the first
    // one's reason, rather than suggest the timetable has no feasible point.
    if (!c.has_best && c.unconverged > 0)
      out.result.message += " (" + std::to_string(c.unconverged) + " of " +
                            std::to_string(c.evaluations) +
                            " evaluations: an inner solve did not converge; the first: " +
                            c.first_unconverged + ")";
    out.result.wall_s = std::chrono::duration<double>(clock::now() - t0).count();
    return out;
  };
  auto subset_text = [&]() {
    const auto moved = std::count(c.moved.begin(), c.moved.end(), 1);
    std::string text;
    if (c.subset && moved != static_cast<std::ptrdiff_t>(m)) {
      text = "; moved " + std::to_string(moved) + " of " + std::to_string(m) + " free times";
    }
    if (c.focus_rounds > 0) {
      text += "; " + std::to_string(c.focus_rounds) + " focus rounds and " + std::to_string(c.restarts) +
              " restarts after NLopt's own stop at a point the certificate rejected";
    }
    return text;
  };
  auto certified_message = [&]() {
    char line[200];
    std::snprintf(line, sizeof line,
                  "stopped by the certificate: KKT residual %.3g relative (<= %.3g), probe passed "
                  "(%d evaluations for checks)",
                  c.stop_certificate.kkt_residual_rel, c.stop_kkt_rel, c.check_evaluations);
    return std::string(line) + subset_text();
  };

  const Subspace whole = whole_problem(problem, options.min_gap_s);
  if (m == 0) {  // nothing to choose: evaluate the one timetable
    c.sub = &whole;
    c.guided = false;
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
    c.max_evals = options.max_evals;
    std::vector<double> x = input.x0;
    if (c.subset) {
      // The free times J depends on at the start: a sensitivity, or an active window of
      // either train it enters (two trains: the leader's at x_j, the follower's at x_{j-1}).
      const Subspace fixed = make_subspace(problem, x, {}, options.min_gap_s);
      c.sub = &fixed;
      c.guided = false;  // this evaluation only chooses the subset
      const SeparationEvaluation e = c.evaluate({});
      c.guided = true;
      c.has_last = false;
      auto has = [](const std::vector<int>& v, int j) { return std::find(v.begin(), v.end(), j) != v.end(); };
      for (unsigned i = 0; i < m; ++i) {
        bool active = false;
        for (const WindowEntry& w : problem.timetable().entries(static_cast<int>(i))) {
          if (static_cast<std::size_t>(w.train) < e.trains.size()) {
            active = active || has(e.trains[static_cast<std::size_t>(w.train)].active, w.signal);
          }
        }
        if (!e.feasible || e.gradient[i] != 0.0 || active) c.moved[i] = 1;
      }
      // A subset pays where few times matter (a start near the optimum, most windows
      // inactive). Where many do (a start far off), the restarts and the fixed neighbours,
      // which become bounds a trial may press against, cost more than the dimension saves.
      if (4 * std::count(c.moved.begin(), c.moved.end(), 1) > static_cast<std::ptrdiff_t>(m)) {
        std::fill(c.moved.begin(), c.moved.end(), 1);
      }
    }
    std::vector<double> round_start_x = x;  // where the last NLopt run began (Subplex's order)
    double focus_start_energy = 0.0;
    bool restarted_from_stop = false;
    double general_start_energy = std::numeric_limits<double>::infinity();
    for (int round = 0;; ++round) {
      if (std::count(c.moved.begin(), c.moved.end(), 1) == 0) {
        // Nothing to move: J depends on no free time here. One evaluation for the record and
        // the certificate; a failing probe enlarges the subset, otherwise everything moves.
        const Subspace fixed = make_subspace(problem, x, {}, options.min_gap_s);
        c.sub = &fixed;
        c.best_changed = true;  // check this point even when it is not a new best
        c.evaluate({});
        c.has_last = false;
        if (c.guide_stop == GuideStop::kCertified) {
          return finish(LocalStop::kConverged, "certified", certified_message());
        }
        for (int i : c.enlarge) c.moved[static_cast<std::size_t>(i)] = 1;
        if (c.enlarge.empty()) std::fill(c.moved.begin(), c.moved.end(), 1);
        c.enlarge.clear();
        c.guide_stop = GuideStop::kNone;
        c.has_last = false;
        continue;
      }
      std::vector<int> index;
      for (unsigned i = 0; i < m; ++i) {
        if (c.focus_round ? c.focus[i] : c.moved[i]) index.push_back(static_cast<int>(i));
      }
      if (c.hit_limit) return finish(LocalStop::kLimit, "maxeval_reached", "stopped at max_evals" + subset_text());
      const Subspace sp = make_subspace(problem, x, index, options.min_gap_s);
      c.sub = &sp;
      c.has_last = false;  // the cache is in the previous subspace's coordinates
      c.ordered_pairs.clear();
      for (std::size_t k = 1; k < index.size(); ++k) {
        if (sp.chained[k]) c.ordered_pairs.push_back(static_cast<int>(k));
      }
      c.couplings.clear();
      if (problem.coupled()) {
        std::vector<int> position(m, -1);
        for (std::size_t k = 0; k < index.size(); ++k) position[static_cast<std::size_t>(index[k])] = static_cast<int>(k);
        for (const Coupling& cp : problem.couplings()) {
          const int a = position[static_cast<std::size_t>(cp.earlier)], b = position[static_cast<std::size_t>(cp.later)];
          if (cp.span <= 1 && a >= 0 && b >= 0) {
            c.couplings.push_back({static_cast<unsigned>(a), static_cast<unsigned>(b), cp.gap_s});
          }
        }
      }
      const unsigned n = static_cast<unsigned>(index.size());
      nlopt::opt opt(algorithm_of(strategy.name), n);
      c.opt = &opt;
      std::vector<double> v0(n), step(n);
      // After NLopt's own stop the point is close: a restart steps from it at a smaller scale.
      const double step_rel = restarted_from_stop ? std::min(options.initial_step_rel, options.restart_step_rel) : options.initial_step_rel;
      if (c.formulation == Formulation::kUnitBox) {
        opt.set_lower_bounds(std::vector<double>(n, 0.0));
        opt.set_upper_bounds(std::vector<double>(n, 1.0));
        v0 = subspace_times_to_unit(sp, x, options.min_gap_s);
        for (unsigned k = 0; k < n; ++k) step[k] = step_rel;
      } else {
        opt.set_lower_bounds(sp.lo);
        opt.set_upper_bounds(sp.hi);
        for (unsigned k = 0; k < n; ++k) {
          v0[k] = std::clamp(x[index[k]], sp.lo[k], sp.hi[k]);
          // Each time's own feasible width (its box, narrowed by fixed neighbours).
          step[k] = std::max(step_rel * (sp.hi[k] - sp.lo[k]), 1e-6);
        }
      }
      opt.set_min_objective(objective, &c);
      if (c.formulation == Formulation::kConstrained) {
        if (!c.ordered_pairs.empty()) {
          opt.add_inequality_mconstraint(ordering_constraints, &c,
                                         std::vector<double>(c.ordered_pairs.size(), 1e-9));
        }
        if (!c.couplings.empty()) {
          opt.add_inequality_mconstraint(coupling_constraints, &c,
                                         std::vector<double>(c.couplings.size(), 1e-9));
        }
        if (!strategy.uses_gradient) {
          opt.add_inequality_constraint(inner_feasibility_constraint, &c, 0.0);
        }
      }
      // Subplex runs Nelder-Mead on subspaces of its variables taken in order of their progress
      // in its last cycle (ties, as in its first cycle, in their order), ~7 evaluations per
      // variable a cycle. A restart (an enlargement, a focus round) forgets that progress: on
      // fleet-k8-n64 the times that had lowered J most then waited at the end of each new
      // first cycle while the others were polished. So NLopt's variables are relabelled, the
      // moved times by how far the run before moved them first: every step is still
      // Subplex's. (COBYLA's first simplex steps each variable once: it keeps the order.)
      c.nlopt_order.clear();
      if (strategy.name == "sbplx" && c.formulation == Formulation::kUnitBox) {
        std::vector<double> progress_s(m, 0.0);
        for (unsigned i = 0; i < m; ++i) progress_s[i] = x[i] - round_start_x[i];
        c.nlopt_order = subplex_variable_order(index, progress_s);
      }
      round_start_x = x;
      std::vector<double> w0 = v0, step_w = step;  // unit box: the bounds are the same for all
      if (!c.nlopt_order.empty()) {
        for (unsigned q = 0; q < n; ++q) {
          w0[q] = v0[static_cast<std::size_t>(c.nlopt_order[q])];
          step_w[q] = step[static_cast<std::size_t>(c.nlopt_order[q])];
        }
      }
      if (!strategy.global) opt.set_initial_step(step_w);
      const double elapsed = std::chrono::duration<double>(clock::now() - t0).count();
      if (c.evaluations >= options.max_evals) return finish(LocalStop::kLimit, "maxeval_reached", "stopped at max_evals");
      if (elapsed >= options.max_time_s) return finish(LocalStop::kLimit, "maxtime_reached", "stopped at max_time_s");
      opt.set_maxeval(options.max_evals - c.evaluations);
      opt.set_maxtime(options.max_time_s - elapsed);
      opt.set_xtol_rel(options.xtol_rel);
      if (options.ftol_rel > 0.0) opt.set_ftol_rel(options.ftol_rel);
      if (strategy.name == "lbfgs" || strategy.name == "mma" || strategy.name == "slsqp") {
        opt.set_xtol_abs(std::vector<double>(n, 0.0));
      }
      // MMA's inner (dual) iteration has no limit of its own and can spin for seconds near
      // the optimum, where the model's conservative terms stop changing.
      if (strategy.name == "mma") opt.set_param("inner_maxeval", 50);

      // The start is evaluated here first: some algorithms (BOBYQA) move the initial point
      // away from the bounds before their first evaluation, and the result must never be
      // worse than the start.
      c.evaluate(v0);
      double f = 0.0;
      nlopt::result r = nlopt::FAILURE;
      std::string code;
      if (c.guide_stop == GuideStop::kNone && !c.hit_limit && !c.error) {
        c.in_optimize = true;
        try {
          r = opt.optimize(w0, f);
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
        c.in_optimize = false;
      } else {
        r = c.hit_limit ? nlopt::MAXEVAL_REACHED : nlopt::FORCED_STOP;
        code = result_name(r);
      }
      if (c.error) std::rethrow_exception(c.error);
      if (c.guide_stop == GuideStop::kCertified) {
        return finish(LocalStop::kConverged, "certified", certified_message());
      }
      if (r == nlopt::FORCED_STOP && c.hit_limit) {
        r = nlopt::MAXEVAL_REACHED;
        code = result_name(r);
      }
      const bool own_stop = r == nlopt::SUCCESS || r == nlopt::STOPVAL_REACHED ||
                            r == nlopt::FTOL_REACHED || r == nlopt::XTOL_REACHED ||
                            r == nlopt::ROUNDOFF_LIMITED;
      if (c.subset && c.has_best && (c.guide_stop == GuideStop::kEnlarge || own_stop)) {
        // Stopped on the subset by NLopt's own test: probe the best point over all free
        // times (when not done at it already), and enlarge where that says J depends on a
        // fixed time; a passing check leaves NLopt's stop code.
        if (c.guide_stop == GuideStop::kNone) {
          c.next_full_check = 0;  // the search is over: no evaluations left to spare
          c.guide_check(false);
          if (c.guide_stop == GuideStop::kNone && c.certified_energy != c.best_energy) {
            c.full_check(false);
          }
        }
        if (c.guide_stop == GuideStop::kCertified) {
          return finish(LocalStop::kConverged, "certified", certified_message());
        }
        if (c.guide_stop == GuideStop::kEnlarge) {
          bool grew = false;
          for (int i : c.enlarge) {
            grew = grew || !c.moved[static_cast<std::size_t>(i)];
            // With it its neighbours in the same pair, kEnlargeReach on each side: a train
            // pushed against one window is pushed against the next ones soon (on fleet-k8-n64
            // the windows become active one signal group after another), and each
            // enlargement costs a restart.
            for (int d = -kEnlargeReach; d <= kEnlargeReach; ++d) {
              if (in_same_pair(problem, i, i + d)) c.moved[static_cast<std::size_t>(i + d)] = 1;
            }
          }
          c.enlarge.clear();
          c.guide_stop = GuideStop::kNone;
          x = c.best_x;
          if (grew) continue;
        }
      }
      if (c.guided && c.stop_kkt_rel > 0.0 && options.refocus && own_stop && c.has_best) {
        // NLopt stopped by its own test. Where the certificate at its best point fails (a kink
        // of J that its models cannot cross, or a direction the unit-box map does not take
        // alone), restart it from there on only the free times that certificate names
        // (focus round), the others held; repeated while it lowers J.
        if (c.certified_energy != c.best_energy) {
          c.full_check(true);
          if (c.guide_stop == GuideStop::kCertified) {
            return finish(LocalStop::kConverged, "certified", certified_message());
          }
          c.guide_stop = GuideStop::kNone;
          c.enlarge.clear();
        }
      }
      // The check above is at the best point: where it nearly holds, NLopt's stop stands.
      const bool nearly_certified = c.certified_energy == c.best_energy && c.last_certificate.probe_ok &&
                                    c.last_certificate.kkt_residual_rel <= options.refocus_kkt_rel;
      if (c.guided && c.stop_kkt_rel > 0.0 && options.refocus && own_stop && c.has_best &&
          !nearly_certified) {
        const double tiny = 1e-12 * std::abs(c.best_energy);  // below this, not worth a round
        restarted_from_stop = true;
        const bool improved = !c.focus_round || c.best_energy < focus_start_energy - tiny;
        std::vector<int> named = focus_set(problem, c.best_x, c.last_certificate, c.stop_kkt_rel,
                                           options.certificate.bound_tolerance_s);
        if (improved && !named.empty()) {
          c.focus_round = true;
          c.focus.assign(m, 0);
          for (int i : named) c.focus[static_cast<std::size_t>(i)] = 1;
          focus_start_energy = c.best_energy;
          ++c.focus_rounds;
          x = c.best_x;
          continue;
        }
        if (c.focus_round && c.best_energy < general_start_energy - tiny) {
          // The focus rounds moved the point: the whole subset again from there.
          c.focus_round = false;
          general_start_energy = c.best_energy;
          ++c.restarts;
          x = c.best_x;
          continue;
        }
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
          return finish(LocalStop::kConverged, code, subset_text().empty() ? "" : subset_text().substr(2));
        case nlopt::ROUNDOFF_LIMITED:
          return finish(LocalStop::kConverged, code, "round-off limited (the best point is usable)" + subset_text());
        case nlopt::MAXEVAL_REACHED:
          return finish(LocalStop::kLimit, code, "stopped at max_evals" + subset_text());
        case nlopt::MAXTIME_REACHED:
          return finish(LocalStop::kLimit, code, "stopped at max_time_s" + subset_text());
        default:
          return finish(LocalStop::kFailed, code, "NLopt stopped with " + code);
      }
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
