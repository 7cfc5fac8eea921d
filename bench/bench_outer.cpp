// The outer benchmark: every strategy of the registry x every scenario x several starts, one
// thread per run (clean timings), through ttsep_outer directly. Writes into OUT_DIR:
//   outer-runs.json        raw results (one record per run and start) and per-scenario bests
//   outer-strategies.md    the tables a user reads to choose a strategy
//   outer-trace-*.dat, outer-time.dat, outer-plots.gp   data and script for gnuplot
// Run it through scripts/bench-outer.sh (the one command), which also times the reference
// solver and runs gnuplot.
//   bench_outer --out results/bench [--reference ref.json] [--starts 3] SCENARIO.toml...

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "app/optimize_command.hpp"
#include "app/scenario.hpp"
#include "outer/certificate.hpp"
#include "outer/outer_search.hpp"
#include "outer/progress_sink.hpp"
#include "outer/algorithm_registry.hpp"

namespace {

using namespace ttsep;
using nlohmann::json;

// A run reaches the optimum when J - best <= kSolvedRel |best|.
constexpr double kSolvedRel = 1e-6;
// The derivative-free goal: at the optimum to this (relative), by the strategy's own stop,
// within kTimeRatio times lbfgs's time (search + certificate) on the same scenario.
constexpr double kGoalRel = 1e-9;
constexpr double kTimeRatio = 10.0;

// Keeps the best energy after each evaluation of each start (for the gap-vs-evaluations plot).
class TraceSink final : public outer::ProgressSink {
 public:
  void on_progress(const outer::ProgressEvent& e) override {
    std::lock_guard<std::mutex> lock(mutex_);
    auto& t = traces_[e.start_index];
    if (e.feasible && (t.empty() || e.total_energy < t.back().second)) {
      t.emplace_back(e.start_evaluation, e.total_energy);
    }
  }
  void on_result(const outer::ResultEvent&) override {}
  // (evaluation, best energy so far) at each improvement of start k.
  std::vector<std::pair<std::int64_t, double>> trace(int k) const {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = traces_.find(k);
    return it == traces_.end() ? std::vector<std::pair<std::int64_t, double>>{} : it->second;
  }

 private:
  mutable std::mutex mutex_;
  std::map<int, std::vector<std::pair<std::int64_t, double>>> traces_;
};

struct Run {
  std::string scenario, strategy;
  int n_sections = 0, start = 0;
  std::string status;  // converged, limit_reached, failed (per start)
  std::string stop;    // the engine's stop code
  std::string message;
  bool feasible = false;
  double energy = 0.0;
  int evaluations = 0, infeasible_evaluations = 0;
  int check_evaluations = 0;  // certificate checks during the search (guided strategies)
  int moved = 0, n_free = 0;  // free times the search moved, of n_free
  double evaluation_s = 0.0;   // inside evaluations of J (StartResult::evaluation_s)
  int unconverged = 0;         // evaluations whose inner solve did not converge
  double unconverged_s = 0.0;
  double search_s = 0.0, certificate_s = 0.0;
  outer::Certificate certificate;
  std::vector<std::pair<std::int64_t, double>> trace;
  double total_s() const { return search_s + certificate_s; }
};

struct Limits {
  int max_evals = 2000;
  double max_time_s = 10.0;
  int starts = 3;
};

// Budget: default limits, except that the lines (>= 14 free times) get 1 s per start
// (derivative-free methods would otherwise run for minutes on 254 free times) and the global
// methods one start (DIRECT ignores the start, CRS2 draws its own population) of at most 1000
// evaluations.
Limits limits_for(const outer::AlgorithmInfo& s, int n_free, int starts) {
  Limits l;
  l.starts = s.global ? 1 : starts;
  if (s.global) l.max_evals = 1000;
  if (n_free >= 14) l.max_time_s = 1.0;
  return l;
}

std::string status_of(const outer::StartResult& r) {
  if (!r.feasible) return "failed";
  if (r.nlopt_result == "maxeval_reached" || r.nlopt_result == "maxtime_reached") return "limit_reached";
  return "converged";
}

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

std::string fmt(const char* f, double v) {
  if (!std::isfinite(v)) return "-";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, f, v);
  return buffer;
}

std::string ms(double s) { return fmt(s < 0.01 ? "%.2f" : (s < 1.0 ? "%.1f" : "%.0f"), 1000.0 * s); }

std::string today() {
  std::time_t t = std::time(nullptr);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%d", std::gmtime(&t));
  return buffer;
}

// outer-plots.gp, drawing the data files of OUT_DIR. Curves that lie on each other (strategies
// that stop at once, or agree) stay apart by their dash type and by a marker, each strategy its
// own shape, where each run stopped.
void write_plot_script(const std::string& out_dir, const std::vector<const outer::AlgorithmInfo*>& strategies,
                       const std::vector<std::string>& traced) {
  std::ofstream gp(out_dir + "/outer-plots.gp");
  std::string names;
  for (const outer::AlgorithmInfo* s : strategies) names += (names.empty() ? "" : " ") + s->name;
  gp << "# Generated by bench/bench_outer.cpp; run from the folder it is in (scripts/bench-outer.sh does).\n"
     << "names = \"" << names << "\"\nN = words(names)\n"
     << "# eleven distinct colours, point types and dash types cycling through five\n"
     << "colors = \"#1f77b4 #ff7f0e #2ca02c #d62728 #9467bd #8c564b #e377c2 #000000 #bcbd22 #17becf #7f7f7f\"\n"
     << "points = \"6 4 8 2 12 10 1 14 3 5 7\"\n"
     << "style(i) = (i - 1) % 5 + 1\n"
     << "set key outside right\nset grid\nset logscale xy\nset format y '1e%T'\n"
     << "# last[i]: strategy i's final evaluation count (its trace's largest x), where the marker goes\n"
     << "array last[N]\n";
  for (const std::string& term : {std::string("pngcairo size 1000,600"), std::string("svg size 1000,600")}) {
    const std::string ext = term.rfind("png", 0) == 0 ? "png" : "svg";
    for (const std::string& name : traced) {
      const std::string data = "'outer-trace-" + name + ".dat'";
      gp << "do for [i=1:N] { stats " << data << " index (i-1) using 1 nooutput; last[i] = exists(\"STATS_max\") ? STATS_max : NaN }\n"
         << "set terminal " << term << "\nset output 'outer-gap-" << name << "." << ext << "'\n"
         << "set title 'Outer strategies on " << name
         << ": relative energy gap to the best known, start 0 (marker: end of run)'\n"
         << "set xlabel 'evaluations'\nset ylabel '(J - J_{best}) / J_{best}'\n"
         << "plot for [i=1:N] " << data
         << " index (i-1) using 1:2 with steps lw 2 lc rgb word(colors, i) dt style(i) notitle, \\\n"
         << "     for [i=1:N] " << data
         << " index (i-1) using 1:($1 == last[i] ? $2 : NaN) with linespoints lw 2 lc rgb word(colors, i) "
            "dt style(i) pt int(word(points, i)) ps 2 title word(names, i)\n";
    }
    gp << "set terminal " << term << "\nset output 'outer-time." << ext << "'\n"
       << "set title 'Wall time from the default start (search + certificate) against the number of sections'\n"
       << "set xlabel 'sections'\nset ylabel 'wall time [s] (median over scenarios)'\nset format y '%g'\n"
       << "plot for [i=1:N] 'outer-time.dat' index (i-1) using 1:2 with linespoints lw 2 lc rgb word(colors, i) "
          "dt style(i) pt int(word(points, i)) ps 1.5 title word(names, i)\n"
       << "set format y '1e%T'\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"ttsep outer benchmark: every strategy x scenario x start", "bench_outer"};
  std::vector<std::string> scenario_files;
  std::string out_dir = "results/bench", reference_file;
  int starts = 3;
  std::vector<std::string> only;
  std::vector<std::string> trace_scenarios = {"seed-example", "line64-tight"};
  bool plots_only = false;
  cli.add_option("scenarios", scenario_files, "Scenario TOML files (required unless --plots-only)");
  cli.add_flag("--plots-only", plots_only,
               "Only rewrite outer-plots.gp for the data files already in --out (no runs)");
  cli.add_option("--out", out_dir, "Output directory")->capture_default_str();
  cli.add_option("--reference", reference_file,
                 "JSON object: scenario name -> `ttsep reference --json` output (or {\"error\": ...})");
  cli.add_option("--starts", starts, "Starts per local strategy (start 0 = the default start)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cli.add_option("--strategies", only, "Only these strategies (default: all)");
  cli.add_option("--trace", trace_scenarios, "Scenarios whose gap-vs-evaluations is plotted")
      ->capture_default_str();
  CLI11_PARSE(cli, argc, argv);

  try {
    std::vector<const outer::AlgorithmInfo*> strategies;
    for (const outer::AlgorithmInfo& s : outer::algorithm_registry()) {
      if (only.empty() || std::find(only.begin(), only.end(), s.name) != only.end()) strategies.push_back(&s);
    }
    if (plots_only) {
      std::vector<std::string> traced;
      for (const std::string& name : trace_scenarios) {
        if (std::filesystem::exists(out_dir + "/outer-trace-" + name + ".dat")) traced.push_back(name);
      }
      write_plot_script(out_dir, strategies, traced);
      return 0;
    }
    if (scenario_files.empty()) throw std::runtime_error("no scenario files given (and no --plots-only)");
    std::optional<json> reference;
    if (!reference_file.empty()) {
      std::ifstream in(reference_file);
      if (!in) throw std::runtime_error("cannot read --reference " + reference_file);
      reference = json::parse(in);
    }

    std::vector<app::Scenario> scenarios;
    for (const std::string& f : scenario_files) scenarios.push_back(app::load_scenario(f));
    std::stable_sort(scenarios.begin(), scenarios.end(), [](const app::Scenario& a, const app::Scenario& b) {
      return a.n_sections() < b.n_sections();
    });
    std::vector<Run> runs;
    std::map<std::string, double> best;          // best known energy per scenario
    std::map<std::string, double> alone;         // J_1 + J_2 of the trains alone (lower bound)
    std::map<std::string, int> sections;
    for (const app::Scenario& sc : scenarios) {
      const outer::SeparationProblem problem(app::line_of(sc));
      sections[sc.name] = sc.n_sections();
      alone[sc.name] = problem.leader_alone().energy + problem.follower_alone().energy;
      for (const outer::AlgorithmInfo* s : strategies) {
        const Limits l = limits_for(*s, problem.n_free(), starts);
        outer::OuterSearchOptions o;
        o.strategy = s->name;
        o.starts = l.starts;
        o.threads = 1;
        o.max_evals = l.max_evals;
        o.max_time_s = l.max_time_s;
        o.run_id = "bench";
        TraceSink sink;
        const outer::SearchSummary summary = outer::run_outer_search(problem, o, &sink);
        if (summary.status == outer::SearchStatus::kInvalidInput ||
            summary.status == outer::SearchStatus::kInfeasible) {
          std::cerr << sc.name << " / " << s->name << ": " << summary.short_report() << "\n";
        }
        for (const outer::StartResult& r : summary.starts) {
          Run run;
          run.scenario = sc.name;
          run.strategy = s->name;
          run.n_sections = sc.n_sections();
          run.start = r.start_index;
          run.status = status_of(r);
          run.stop = r.nlopt_result;
          run.message = r.message;
          run.feasible = r.feasible;
          run.energy = r.total_energy;
          run.evaluations = r.evaluations;
          run.infeasible_evaluations = r.infeasible_evaluations;
          run.check_evaluations = r.check_evaluations;
          run.moved = r.moved_free_times;
          run.evaluation_s = r.evaluation_s;
          run.unconverged = r.unconverged_evaluations;
          run.unconverged_s = r.unconverged_s;
          run.n_free = problem.n_free();
          run.search_s = r.wall_s;
          run.trace = sink.trace(r.start_index);
          if (r.feasible) {
            // Every start is certified (the search certifies only its best), and timed, as
            // `ttsep optimize` would for a single start.
            const auto t0 = std::chrono::steady_clock::now();
            run.certificate = outer::certify(problem, r.best, o.certificate);
            run.certificate_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            auto [it, fresh] = best.emplace(sc.name, r.total_energy);
            if (!fresh) it->second = std::min(it->second, r.total_energy);
          }
          std::cerr << sc.name << " / " << s->name << " / start " << r.start_index << ": " << run.status
                    << ", J = " << fmt("%.9f", run.feasible ? run.energy : NAN) << ", " << run.evaluations
                    << " evaluations, " << ms(run.total_s()) << " ms\n";
          runs.push_back(std::move(run));
        }
        if (summary.starts.empty()) {
          Run run;
          run.scenario = sc.name;
          run.strategy = s->name;
          run.n_sections = sc.n_sections();
          run.status = "failed";
          run.message = summary.message;
          runs.push_back(std::move(run));
        }
      }
    }

    auto gap_rel = [&](const Run& r) -> double {
      if (!r.feasible || !best.count(r.scenario)) return NAN;
      const double b = best.at(r.scenario);
      return (r.energy - b) / std::abs(b);
    };
    auto solved = [&](const Run& r) { return r.feasible && gap_rel(r) <= kSolvedRel; };

    // --- raw results ---
    std::filesystem::create_directories(out_dir);
    json raw;
    raw["date"] = today();
    raw["solved_rel_tolerance"] = kSolvedRel;
    raw["best_known"] = best;
    raw["alone"] = alone;
    raw["runs"] = json::array();
    for (const Run& r : runs) {
      raw["runs"].push_back({{"scenario", r.scenario},
                             {"n_sections", r.n_sections},
                             {"strategy", r.strategy},
                             {"start", r.start},
                             {"status", r.status},
                             {"stop", r.stop},
                             {"message", r.message},
                             {"feasible", r.feasible},
                             {"total_energy", r.feasible ? json(r.energy) : json(nullptr)},
                             {"gap", r.feasible ? json(r.energy - best.at(r.scenario)) : json(nullptr)},
                             {"gap_rel", r.feasible ? json(gap_rel(r)) : json(nullptr)},
                             {"solved", solved(r)},
                             {"evaluations", r.evaluations},
                             {"infeasible_evaluations", r.infeasible_evaluations},
                             {"check_evaluations", r.check_evaluations},
                             {"moved_free_times", r.moved},
                             {"evaluation_seconds", r.evaluation_s},
                             {"unconverged_evaluations", r.unconverged},
                             {"unconverged_seconds", r.unconverged_s},
                             {"free_times", r.n_free},
                             {"search_seconds", r.search_s},
                             {"certificate_seconds", r.certificate_s},
                             {"kkt_residual_rel", r.certificate.kkt_residual_rel},
                             {"probe_ok", r.certificate.probe_ok},
                             {"kinks", r.certificate.kinks.size()}});
    }
    if (reference) raw["reference"] = *reference;
    std::ofstream(out_dir + "/outer-runs.json") << raw.dump(1) << "\n";

    // --- plot data ---
    std::vector<std::string> traced;
    for (const std::string& name : trace_scenarios) {
      if (!best.count(name)) continue;
      traced.push_back(name);
      std::ofstream f(out_dir + "/outer-trace-" + name + ".dat");
      f << "# gap (J - best) / |best| against evaluations, start 0; one block per strategy;\n"
        << "# gaps below 1e-16 are drawn at 1e-16 (log axis)\n";
      for (const outer::AlgorithmInfo* s : strategies) {
        f << "\"" << s->name << "\"\n";
        for (const Run& r : runs) {
          if (r.scenario != name || r.strategy != s->name || r.start != 0) continue;
          for (const auto& [e, j] : r.trace) {
            f << e << " " << std::max((j - best.at(name)) / std::abs(best.at(name)), 1e-16) << "\n";
          }
          if (!r.trace.empty()) {
            f << r.evaluations << " "
              << std::max((r.trace.back().second - best.at(name)) / std::abs(best.at(name)), 1e-16) << "\n";
          }
        }
        f << "\n\n";
      }
    }
    {
      std::ofstream f(out_dir + "/outer-time.dat");
      f << "# wall time of start 0 (search + certificate) [s] against sections, median over the\n"
        << "# scenarios of that size;\n"
        << "# one block per strategy\n";
      for (const outer::AlgorithmInfo* s : strategies) {
        f << "\"" << s->name << "\"\n";
        std::map<int, std::vector<double>> by_n;
        for (const Run& r : runs) {
          if (r.strategy == s->name && r.feasible && r.start == 0) by_n[r.n_sections].push_back(r.total_s());
        }
        for (const auto& [n, t] : by_n) f << n << " " << median(t) << "\n";
        f << "\n\n";
      }
    }
    write_plot_script(out_dir, strategies, traced);

    // --- the tables ---
    std::ostringstream md;
    md << "# Outer strategies: which one to choose\n\n"
       << "Regenerate: `scripts/bench-outer.sh` (" << today() << ", this project's 2-core machine; "
       << "raw results in `results/bench/outer-runs.json`, plots `outer-gap-*.png|svg`, `outer-time.png|svg`).\n\n"
       << "Every strategy of `ttsep optimize` on every scenario of `bench/scenarios/` (generated by "
       << "`bench/make_scenarios.cpp`), one thread per run. Local strategies run " << starts
       << " starts (start 0 is the scenario's default start, the others random, as `--starts`); "
       << "the global ones (direct-l, crs2) one start of at most 1000 evaluations. Limits per start: "
       << "2000 evaluations and 10 s, but **1 s on the lines (16, 64, 256 sections)**, where the "
       << "derivative-free methods without the certificate's guide (and every method from some random starts) "
       << "stop at the time limit (`limit_reached`) before they converge. "
       << "Time = the start's search plus its certificate (as `ttsep optimize` with one start). "
       << "*Best known* = the lowest energy of all runs on the scenario; gap = J − best; a run "
       << "*reaches the optimum* when gap ≤ " << fmt("%.0e", kSolvedRel) << " × best.\n\n";

    // Per strategy: from the default start (what `ttsep optimize` runs) and over all starts.
    // The recommended strategy: most scenarios at the optimum from the default start, then most
    // runs at the optimum over all starts, then the lowest median time from the default start.
    struct Row {
      std::string name;
      int runs = 0, solved = 0, failed = 0, limit = 0, certified = 0, default_solved = 0;
      double default_evals = NAN, default_time = NAN, median_time = NAN;
    };
    std::vector<Row> rows;
    for (const outer::AlgorithmInfo* s : strategies) {
      Row row;
      row.name = s->name;
      std::vector<double> evals0, times0, times;
      for (const Run& r : runs) {
        if (r.strategy != s->name) continue;
        ++row.runs;
        row.solved += solved(r);
        row.failed += !r.feasible;
        row.limit += r.status == "limit_reached";
        row.certified += r.feasible && r.certificate.probe_ok;
        times.push_back(r.total_s());
        if (r.start == 0) {
          row.default_solved += solved(r);
          evals0.push_back(r.evaluations);
          times0.push_back(r.total_s());
        }
      }
      row.default_evals = median(evals0);
      row.default_time = median(times0);
      row.median_time = median(times);
      rows.push_back(row);
    }
    std::vector<Row> ranked = rows;
    std::stable_sort(ranked.begin(), ranked.end(), [](const Row& a, const Row& b) {
      if (a.default_solved != b.default_solved) return a.default_solved > b.default_solved;
      if (a.solved * b.runs != b.solved * a.runs) return a.solved * b.runs > b.solved * a.runs;
      return a.default_time < b.default_time;
    });
    const std::string recommended = ranked.empty() ? "" : ranked.front().name;

    md << "## Reference solver (IPOPT direct transcription) beside ttsep\n\n";
    if (!reference) {
      md << "reference solver not built (`ttsep reference` is not available in this build).\n\n";
    } else {
      md << "ttsep: `" << recommended << "` (the recommended strategy below), start 0, time = search + "
         << "certificate (the ratio uses this total; the certificate's 2 probes per free time often "
         << "cost more than the search). Reference: `ttsep reference SCENARIO --points-per-km K --json`; its energy is "
         << "a discretisation (error shrinking with K), so it is compared, not counted as best known. "
         << "ΔJ = J_ref − J_ttsep.\n\n"
         << "| scenario | sections | ttsep J [J/kg] | ttsep time [ms] | of which search [ms] | reference status | K [points/km] | reference J [J/kg] | ΔJ / J | reference time [ms] | time ratio ref / ttsep |\n"
         << "|---|---|---|---|---|---|---|---|---|---|---|\n";
      std::vector<double> ratios;
      int not_higher = 0;
      for (const app::Scenario& sc : scenarios) {
        const Run* t = nullptr;
        for (const Run& r : runs) {
          if (r.scenario == sc.name && r.strategy == recommended && r.start == 0) t = &r;
        }
        md << "| " << sc.name << " | " << sc.n_sections() << " | "
           << (t && t->feasible ? fmt("%.6f", t->energy) : "-") << " | " << (t ? ms(t->total_s()) : "-") << " | "
           << (t ? ms(t->search_s) : "-") << " | ";
        const json* ref = reference->contains(sc.name) ? &(*reference)[sc.name] : nullptr;
        if (!ref || ref->contains("error")) {
          md << (ref ? (*ref)["error"].get<std::string>() : std::string("not run")) << " | - | - | - | - | - |\n";
          continue;
        }
        const std::string status = ref->value("status", std::string("?"));
        const double ref_j = ref->contains("total_energy") && (*ref)["total_energy"].is_number()
                                 ? (*ref)["total_energy"].get<double>() : NAN;
        const double ref_s = ref->contains("wall_s") && (*ref)["wall_s"].is_number() ? (*ref)["wall_s"].get<double>() : NAN;
        const double k = ref->contains("points_per_km") && (*ref)["points_per_km"].is_number()
                             ? (*ref)["points_per_km"].get<double>() : NAN;
        const bool ok = status == "optimal" && t && t->feasible;
        const double ratio = ok ? ref_s / t->total_s() : NAN;
        if (ok) {
          ratios.push_back(ratio);
          not_higher += t->energy <= ref_j + kSolvedRel * std::abs(ref_j);
        }
        md << status << " | " << fmt("%g", k) << " | " << fmt("%.6f", ref_j) << " | "
           << (ok ? fmt("%+.2e", (ref_j - t->energy) / t->energy) : "-") << " | " << ms(ref_s) << " | "
           << (ok ? fmt("%.0f", ratio) : "-") << " |\n";
      }
      md << "\n";
      if (!ratios.empty()) {
        md << "**Headline: ttsep (`" << recommended << "`) is " << fmt("%.0f", median(ratios))
           << "× faster than the reference solver (median over " << ratios.size() << " scenarios; min "
           << fmt("%.0f", *std::min_element(ratios.begin(), ratios.end())) << "×, max "
           << fmt("%.0f", *std::max_element(ratios.begin(), ratios.end())) << "×), at an energy no higher "
           << "than the reference's (to " << fmt("%.0e", kSolvedRel) << " relative) on " << not_higher << " of "
           << ratios.size() << ".**\n\n";
      }
    }

    md << "## Summary per strategy\n\n"
       << "*Default start*: start 0, what `ttsep optimize` runs without `--starts`, one row per scenario; "
       << "*all starts*: also the random ones. Sorted by scenarios at the optimum from the default start, "
       << "then the share of all runs at the optimum, then the median time from the default start.\n\n"
       << "| strategy | default start: scenarios at optimum | default start: median evaluations | "
       << "default start: median time [ms] | all starts: runs at optimum | all starts: median time [ms] | "
       << "limit reached | failed | certificate probe ok |\n"
       << "|---|---|---|---|---|---|---|---|---|\n";
    for (const Row& r : ranked) {
      md << "| " << r.name << (r.name == recommended ? " (recommended)" : "") << " | " << r.default_solved
         << " / " << scenarios.size() << " | " << fmt("%.0f", r.default_evals) << " | " << ms(r.default_time)
         << " | " << r.solved << " / " << r.runs << " | " << ms(r.median_time) << " | " << r.limit << " | "
         << r.failed << " | " << r.certified << " / " << (r.runs - r.failed) << " |\n";
    }
    md << "\n`failed`: no feasible point (the search reports `failed`); `limit reached`: stopped by "
       << "max_evals or the time limit with its best point (usable, maybe not optimal). Certificate: "
       << "the probe of `outer/certificate.hpp` (no ±0.5 s step lowers J).\n\n";

    // Per strategy and scale, from the default start: the derivative-free goal.
    {
      std::map<std::string, const Run*> lbfgs0;
      for (const Run& r : runs) {
        if (r.strategy == "lbfgs" && r.start == 0) lbfgs0[r.scenario] = &r;
      }
      std::map<int, int> scale_count;
      for (const app::Scenario& sc : scenarios) ++scale_count[sc.n_sections()];
      md << "## Per strategy and scale (default start)\n\n"
         << "Per number of sections, from the default start: how many scenarios the strategy ends "
         << "`converged` (its own stop: NLopt's tolerance, or, for cobyla and sbplx, the certificate), at the "
         << "optimum to " << fmt("%.0e", kGoalRel) << " relative, and within " << fmt("%.0f", kTimeRatio)
         << "× lbfgs's time on the same scenario (search + certificate); the largest time ratio to lbfgs; "
         << "the median evaluations (+ certificate-check evaluations). The goal for cobyla and sbplx is all three on "
         << "every scenario; the misses are listed below the table.\n\n"
         << "| strategy | sections | scenarios | converged | at optimum (1e-9) | within 10× lbfgs | all three | "
         << "max time / lbfgs | median evaluations + checks |\n|---|---|---|---|---|---|---|---|---|\n";
      std::vector<std::string> misses;
      for (const outer::AlgorithmInfo* s : strategies) {
        for (const auto& [n, count] : scale_count) {
          int conv = 0, opt = 0, fast = 0, all = 0;
          double worst_ratio = 0.0;
          std::vector<double> evals;
          for (const Run& r : runs) {
            if (r.strategy != s->name || r.start != 0 || r.n_sections != n) continue;
            const Run* l = lbfgs0.count(r.scenario) ? lbfgs0.at(r.scenario) : nullptr;
            const bool c = r.status == "converged";
            const bool o = r.feasible && gap_rel(r) <= kGoalRel;
            const double ratio = l ? r.total_s() / l->total_s() : NAN;
            const bool f = std::isfinite(ratio) && ratio <= kTimeRatio;
            conv += c;
            opt += o;
            fast += f;
            all += c && o && f;
            if (std::isfinite(ratio)) worst_ratio = std::max(worst_ratio, ratio);
            evals.push_back(r.evaluations + r.check_evaluations);
            if (s->guided && !(c && o && f)) {
              std::string why;
              if (!c) why += r.status + " (" + r.stop + ")";
              if (!o) why += std::string(why.empty() ? "" : ", ") + "gap " + fmt("%.2g", gap_rel(r));
              if (!f) why += std::string(why.empty() ? "" : ", ") + fmt("%.1f", ratio) + "× lbfgs's time";
              misses.push_back("- " + s->name + " on " + r.scenario + ": " + why +
                               (r.message.empty() ? "" : " — " + r.message));
            }
          }
          md << "| " << s->name << " | " << n << " | " << count << " | " << conv << " | " << opt << " | "
             << fast << " | " << all << " | " << fmt("%.1f", worst_ratio) << " | "
             << fmt("%.0f", median(evals)) << " |\n";
        }
      }
      md << "\n";
      if (misses.empty()) {
        md << "cobyla and sbplx meet the goal on every scenario.\n\n";
      } else {
        md << "Misses of cobyla and sbplx:\n\n";
        for (const std::string& m : misses) md << m << "\n";
        md << "\n";
      }

      // Random starts of the guided strategies: where their time goes (issue 15).
      md << "## Random starts of cobyla and sbplx: where the time goes\n\n"
         << "The random starts (start >= 1) of the guided strategies, per scenario: how many end `converged`, at the "
         << "optimum (1e-9) and at the limit; the median evaluations and time per evaluation; the share of the "
         << "search's time spent outside the evaluations (NLopt's own work: COBYLA's linear algebra grows as "
         << "n² per iteration and its first simplex alone takes n + 1 evaluations); the evaluations whose inner solve "
         << "did not converge (`not_converged`, no violation measure) and their share of the search's time.\n\n"
         << "| strategy | scenario | free times | runs | converged | at optimum (1e-9) | limit reached | median evaluations | "
         << "median ms / evaluation | median share outside evaluations | inner not converged (runs with any) | "
         << "share of time in them (all runs) |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
      for (const outer::AlgorithmInfo* s : strategies) {
        if (!s->guided) continue;
        for (const app::Scenario& sc : scenarios) {
          int runs_n = 0, conv = 0, opt = 0, lim = 0, with_unconverged = 0, unconverged = 0, n_free = 0;
          double search = 0.0, in_unconverged = 0.0;
          std::vector<double> evals, per_eval, outside;
          for (const Run& r : runs) {
            if (r.strategy != s->name || r.scenario != sc.name || r.start == 0) continue;
            ++runs_n;
            n_free = r.n_free;
            conv += r.status == "converged";
            opt += r.feasible && gap_rel(r) <= kGoalRel;
            lim += r.status == "limit_reached";
            evals.push_back(r.evaluations);
            if (r.evaluations > 0) per_eval.push_back(1e3 * r.evaluation_s / r.evaluations);
            if (r.search_s > 0.0) outside.push_back(std::max(0.0, 1.0 - r.evaluation_s / r.search_s));
            with_unconverged += r.unconverged > 0;
            unconverged += r.unconverged;
            search += r.search_s;
            in_unconverged += r.unconverged_s;
          }
          if (runs_n == 0) continue;
          md << "| " << s->name << " | " << sc.name << " | " << n_free << " | " << runs_n << " | " << conv << " | "
             << opt << " | " << lim << " | " << fmt("%.0f", median(evals)) << " | " << fmt("%.2f", median(per_eval))
             << " | " << fmt("%.0f %%", 100.0 * median(outside)) << " | " << unconverged << " (" << with_unconverged
             << ") | " << fmt("%.0f %%", search > 0.0 ? 100.0 * in_unconverged / search : 0.0) << " |\n";
        }
      }
      md << "\n";
    }

    md << "## Per scenario\n\n";
    for (const app::Scenario& sc : scenarios) {
      if (!best.count(sc.name)) {
        md << "### " << sc.name << " (" << sc.n_sections() << " sections): no run found a feasible point\n\n";
        continue;
      }
      md << "### " << sc.name << " (" << sc.n_sections() << " sections, " << std::max(0, sc.n_sections() - 2)
         << " free times)\n\nBest known J = " << fmt("%.9f", best.at(sc.name)) << " J/kg; the trains alone: "
         << fmt("%.9f", alone.at(sc.name)) << " J/kg.\n\n"
         << "| strategy | start | J − best [J/kg] | gap / best | evaluations (infeasible) + checks | moved | time [ms] | status (stop) | KKT residual (rel.) | kinks | probe |\n"
         << "|---|---|---|---|---|---|---|---|---|---|---|\n";
      for (const Run& r : runs) {
        if (r.scenario != sc.name) continue;
        md << "| " << r.strategy << " | " << r.start << " | "
           << (r.feasible ? fmt("%.3g", r.energy - best.at(sc.name)) : "-") << " | "
           << (r.feasible ? fmt("%.2g", gap_rel(r)) : "-") << " | " << r.evaluations << " ("
           << r.infeasible_evaluations << ")" << (r.check_evaluations ? " + " + std::to_string(r.check_evaluations) : "")
           << " | " << r.moved << " / " << r.n_free << " | " << ms(r.total_s())
           << " | " << r.status << (r.status == "failed" && !r.message.empty() ? " (" + r.message + ")" : "")
           << (r.status == "converged" ? " (" + r.stop + ")" : "")
           << " | " << (r.feasible ? fmt("%.2g", r.certificate.kkt_residual_rel) : "-") << " | "
           << r.certificate.kinks.size() << " | "
           << (r.feasible ? (r.certificate.probe_ok ? "ok" : "FAILED") : "-") << " |\n";
      }
      md << "\n";
    }
    std::ofstream(out_dir + "/outer-strategies.md") << md.str();
    std::cout << md.str();
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "bench_outer: error: " << e.what() << "\n";
    return 2;
  }
}
