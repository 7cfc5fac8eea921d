#pragma once
// The IPOPT adapter of the reference solver (the only file that includes IPOPT): an Ipopt::TNLP
// over a Transcription, MUMPS, exact or limited-memory Hessian, no options file.

#include <vector>

#include "reference/reference_problem.hpp"
#include "reference/transcription.hpp"

namespace ttsep::reference {

struct IpoptOutcome {
  ReferenceStatus status = ReferenceStatus::kFailed;
  std::string ipopt_status;  // IPOPT's ApplicationReturnStatus, spelled as IPOPT does
  std::vector<double> x;     // the final iterate (meaningful only when status is kOptimal)
  Multipliers multipliers;   // ... and its multipliers
  int iterations = 0;
};

// Runs IPOPT from `start` (a primal point and multipliers, e.g. Transcription::interpolate_from on
// a solved coarser mesh: IPOPT's warm start with a small barrier parameter) or, when null, from
// transcription.starting_point(); options must be valid.
IpoptOutcome solve_with_ipopt(const Transcription& transcription, const ReferenceOptions& options,
                              const WarmStart* start = nullptr);

}  // namespace ttsep::reference
