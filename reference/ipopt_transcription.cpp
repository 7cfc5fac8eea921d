#include "reference/ipopt_transcription.hpp"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <exception>

namespace ttsep::reference {

namespace {

using Ipopt::Index;
using Ipopt::Number;

class TranscriptionNlp : public Ipopt::TNLP {
 public:
  TranscriptionNlp(const Transcription& t, const WarmStart* start) : t_(t), start_(start) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = t_.n_variables();
    m = t_.n_constraints();
    nnz_jac_g = t_.jacobian_nonzeros();
    nnz_h_lag = t_.hessian_nonzeros();
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index, Number* x_l, Number* x_u, Index, Number* g_l, Number* g_u) override {
    t_.bounds(x_l, x_u, g_l, g_u);
    return true;
  }
  bool get_starting_point(Index, bool init_x, Number* x, bool init_z, Number* z_l, Number* z_u,
                          Index, bool init_lambda, Number* lambda) override {
    if (start_ == nullptr) {
      if (init_z || init_lambda) return false;  // a cold start has no multipliers
      if (init_x) t_.starting_point(x);
      return true;
    }
    if (init_x) std::copy(start_->x.begin(), start_->x.end(), x);
    if (init_z) {
      std::copy(start_->multipliers.z_lower.begin(), start_->multipliers.z_lower.end(), z_l);
      std::copy(start_->multipliers.z_upper.begin(), start_->multipliers.z_upper.end(), z_u);
    }
    if (init_lambda)
      std::copy(start_->multipliers.lambda.begin(), start_->multipliers.lambda.end(), lambda);
    return true;
  }
  bool eval_f(Index, const Number* x, bool, Number& obj) override {
    obj = t_.objective(x);
    return true;
  }
  bool eval_grad_f(Index, const Number* x, bool, Number* grad) override {
    t_.objective_gradient(x, grad);
    return true;
  }
  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    t_.constraints(x, g);
    return true;
  }
  bool eval_jac_g(Index, const Number* x, bool, Index, Index, Index* rows, Index* cols,
                  Number* values) override {
    if (values == nullptr) {
      std::copy(t_.jacobian_rows().begin(), t_.jacobian_rows().end(), rows);
      std::copy(t_.jacobian_cols().begin(), t_.jacobian_cols().end(), cols);
    } else {
      t_.jacobian_values(x, values);
    }
    return true;
  }
  bool eval_h(Index, const Number* x, bool, Number obj_factor, Index, const Number* lambda, bool,
              Index, Index* rows, Index* cols, Number* values) override {
    if (values == nullptr) {
      std::copy(t_.hessian_rows().begin(), t_.hessian_rows().end(), rows);
      std::copy(t_.hessian_cols().begin(), t_.hessian_cols().end(), cols);
    } else {
      t_.hessian_values(x, obj_factor, lambda, values);
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number* z_l,
                         const Number* z_u, Index m, const Number*, const Number* lambda, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    final_x.assign(x, x + n);
    final_multipliers.z_lower.assign(z_l, z_l + n);
    final_multipliers.z_upper.assign(z_u, z_u + n);
    final_multipliers.lambda.assign(lambda, lambda + m);
  }

  std::vector<double> final_x;
  Multipliers final_multipliers;

 private:
  const Transcription& t_;
  const WarmStart* start_;
};

// Warm start from a coarser mesh's solution: barrier parameter and bound pushes. Measured on the
// seed at 40 per km (mesh-sequenced 2.5 -> 10 -> 40): mu_init 1e-4, 1e-6, 1e-8 took 109, 114, 119
// iterations in all; the default push (1e-2) moves the point far from the solution it came from.
constexpr double kWarmMuInit = 1e-4, kWarmBoundPush = 1e-9;

const char* name_of(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception: return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown: return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory: return "Insufficient_Memory";
    case Ipopt::Internal_Error: return "Internal_Error";
  }
  return "unknown IPOPT status";
}

ReferenceStatus status_of(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return ReferenceStatus::kOptimal;
    case Ipopt::Solved_To_Acceptable_Level: return ReferenceStatus::kAcceptable;
    case Ipopt::Infeasible_Problem_Detected: return ReferenceStatus::kInfeasible;
    case Ipopt::Maximum_Iterations_Exceeded:
    case Ipopt::Maximum_CpuTime_Exceeded: return ReferenceStatus::kLimitReached;
    default: return ReferenceStatus::kFailed;
  }
}

}  // namespace

IpoptOutcome solve_with_ipopt(const Transcription& transcription, const ReferenceOptions& options,
                              const WarmStart* start) {
  IpoptOutcome out;
  try {
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
    Ipopt::SmartPtr<Ipopt::OptionsList> o = app->Options();
    o->SetStringValue("sb", "yes");  // no banner
    o->SetIntegerValue("print_level", options.print_level);
    // MUMPS is the only linear solver of Debian's build (ma97 and friends end the process).
    o->SetStringValue("linear_solver", "mumps");
    o->SetStringValue("hessian_approximation",
                      options.hessian == HessianMode::kExact ? "exact" : "limited-memory");
    o->SetNumericValue("tol", options.tolerance);
    o->SetNumericValue("constr_viol_tol", options.constraint_tolerance);
    o->SetIntegerValue("max_iter", options.max_iterations);
    o->SetNumericValue("max_cpu_time", options.max_wall_s);
    o->SetStringValue("mu_strategy", "adaptive");
    // IPOPT relaxes every bound by 1e-8 by default. Then f_k >= -1e-8 on every coasting interval,
    // and sum f_k dx "regenerates" ~1.4e-3 J/kg per train on the seed's 144 km, enough to put the
    // reference below ttsep on fine meshes; and the final projection onto the original bounds
    // moves a windowed node time by ~1e-6 s, breaking its time rows. Unrelaxed bounds avoid both.
    o->SetNumericValue("bound_relax_factor", 0.0);
    if (start != nullptr) {
      // A start from a solved coarser mesh is close to the fine optimum: begin near the end of the
      // central path instead of pushing the point far inside the bounds.
      o->SetStringValue("mu_strategy", "monotone");
      o->SetNumericValue("mu_init", kWarmMuInit);
      if (!start->multipliers.lambda.empty()) o->SetStringValue("warm_start_init_point", "yes");
      for (const char* name : {"warm_start_bound_push", "warm_start_bound_frac",
                               "warm_start_slack_bound_push", "warm_start_slack_bound_frac",
                               "warm_start_mult_bound_push", "bound_push", "bound_frac"})
        o->SetNumericValue(name, kWarmBoundPush);
    }
    if (options.derivative_test) {
      o->SetStringValue("derivative_test", "second-order");
      o->SetNumericValue("derivative_test_perturbation", 1e-7);
      o->SetNumericValue("point_perturbation_radius", 0.0);
    }
    // "" reads no options file, so a stray ipopt.opt in the working directory changes nothing.
    Ipopt::ApplicationReturnStatus st = app->Initialize("");
    if (st != Ipopt::Solve_Succeeded) {
      out.ipopt_status = name_of(st);
      return out;
    }
    Ipopt::SmartPtr<TranscriptionNlp> nlp = new TranscriptionNlp(transcription, start);
    st = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(Ipopt::GetRawPtr(nlp)));
    out.ipopt_status = name_of(st);
    out.status = status_of(st);
    out.x = nlp->final_x;
    out.multipliers = nlp->final_multipliers;
    if (Ipopt::IsValid(app->Statistics())) out.iterations = app->Statistics()->IterationCount();
    if (out.x.size() != static_cast<std::size_t>(transcription.n_variables()) &&
        out.status == ReferenceStatus::kOptimal) {
      out.status = ReferenceStatus::kFailed;
      out.ipopt_status += " (no final iterate)";
    }
  } catch (const std::exception& e) {
    out.status = ReferenceStatus::kFailed;
    out.ipopt_status = std::string("exception: ") + e.what();
  } catch (...) {
    out.status = ReferenceStatus::kFailed;
    out.ipopt_status = "unknown exception";
  }
  return out;
}

}  // namespace ttsep::reference
