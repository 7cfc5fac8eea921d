// The single-train acceptance cases of issue 14 on real lines: for each scenario file (written
// by `ttsep import ttobench`), the leader alone from rest to rest in its journey time, solved
// by the exact solver (inner/, timed over repeated solves) and by the reference transcription
// (reference/, one train, no separation) at two mesh densities K1 < K2. The difference of the
// two reference energies bounds the reference's mesh error at K2 (the transcription converges
// from above at second order, results/bench/reference-convergence.md: with K2 = 2 K1 the error
// left at K2 is about a third of it). Prints one JSON object per scenario, one a line:
//   build/bench/bench_real_lines [--k1 K] [--k2 K] [--min-time S] [--no-reference-if-refused]
//                                SCENARIO.toml...
// Used by scripts/bench-real-lines.sh (results/bench/real-lines.md).

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/reference_command.hpp"
#include "app/scenario.hpp"
#include "inner/fastest_run.hpp"
#include "inner/phase_integrals.hpp"
#include "inner/single_train_solver.hpp"
#include "reference/reference_problem.hpp"

namespace {

using namespace ttsep;
using Clock = std::chrono::steady_clock;

nlohmann::json number_or_null(bool have, double value) {
  return have ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json reference_json(const reference::ReferenceProblem& problem, double points_per_km) {
  reference::ReferenceOptions o;
  o.points_per_km = points_per_km;
  const reference::ReferenceSummary r = reference::solve_reference(problem, o);
  nlohmann::json j;
  j["points_per_km"] = points_per_km;
  j["status"] = reference::to_string(r.status);
  j["message"] = r.message;
  j["energy"] = number_or_null(r.ok(), r.ok() ? r.total_energy : 0.0);
  j["wall_s"] = r.wall_s;
  j["iterations"] = r.iterations;
  j["n_intervals"] = r.n_intervals;
  return j;
}

}  // namespace

int main(int argc, char** argv) {
  double k1 = 5.0, k2 = 10.0, min_time_s = 0.05;
  bool reference_if_refused = true, reference = true;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--k1" || a == "--k2" || a == "--min-time") && i + 1 < argc) {
      const double v = std::atof(argv[++i]);
      (a == "--k1" ? k1 : a == "--k2" ? k2 : min_time_s) = v;
    } else if (a == "--no-reference-if-refused") {
      reference_if_refused = false;
    } else if (a == "--no-reference") {  // the exact solver only (quick checks of coverage)
      reference = false;
    } else if (!a.empty() && a[0] == '-') {
      std::cerr << "usage: bench_real_lines [--k1 K] [--k2 K] [--min-time S] [--no-reference-if-refused] [--no-reference] "
                   "SCENARIO.toml...\n";
      return 2;
    } else {
      files.push_back(a);
    }
  }
  if (!(k1 > 0.0 && k2 > k1 && min_time_s >= 0.0) || files.empty()) {
    std::cerr << "bench_real_lines: need 0 < --k1 < --k2, --min-time >= 0 and at least one scenario\n";
    return 2;
  }
  int status = 0;
  for (const std::string& path : files) {
    nlohmann::json j;
    j["file"] = path;
    try {
      const app::Scenario sc = app::load_scenario(path);
      const app::ScenarioTrain& lead = sc.trains.front();
      const Track& track = sc.track;
      const TimeWindows windows = TimeWindows::unconstrained(track.n_sections(), 0.0, lead.journey_s);
      j["scenario"] = sc.name;
      j["length_m"] = track.signals_m.back();
      j["sections"] = track.n_sections();
      j["gradient_rows"] = track.gradients.size();
      j["speed_limit_rows"] = track.speed_limits.size();
      j["journey_s"] = lead.journey_s;
      const FastestRun fast = fastest_run(PhaseIntegrals(lead.train), track);
      j["fastest_s"] = number_or_null(fast.ok(), fast.ok() ? fast.journey_time_s() : 0.0);

      // The exact solver, repeated until min_time_s has passed: the fastest of the repeats.
      const SingleTrainSolver solver;
      Strategy st = solver.solve(lead.train, track, windows);
      double best_s = 1e300;
      int repeats = 0;
      const auto t_all = Clock::now();
      do {
        const auto t0 = Clock::now();
        st = solver.solve(lead.train, track, windows);
        best_s = std::min(best_s, std::chrono::duration<double>(Clock::now() - t0).count());
        ++repeats;
      } while (std::chrono::duration<double>(Clock::now() - t_all).count() < min_time_s && repeats < 10000);
      nlohmann::json e;
      e["status"] = to_string(st.status);
      e["message"] = st.message;
      e["energy"] = number_or_null(st.ok(), st.energy);
      e["energy_kwh"] = number_or_null(st.ok() && lead.train.mass_kg > 0.0, lead.train.energy_kwh(st.energy));
      e["solve_s"] = best_s;
      e["repeats"] = repeats;
      j["exact"] = e;

      if (reference && (st.ok() || reference_if_refused)) {
        reference::ReferenceProblem one = app::reference_problem_of(sc);
        one.trains.resize(1);
        one.separation.clear();
        j["reference"] = {reference_json(one, k1), reference_json(one, k2)};
      }
    } catch (const std::exception& ex) {
      j["error"] = ex.what();
      status = 1;
    }
    std::cout << j.dump() << std::endl;
  }
  return status;
}
