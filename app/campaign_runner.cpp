#include "app/campaign_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <set>

#include "app/optimize_command.hpp"
#include "app/output_lock.hpp"
#include "app/scenario.hpp"
#include "inner/speed_profile.hpp"
#include "outer/outer_search.hpp"
#include "outer/progress_sink.hpp"
#include "outer/algorithm_registry.hpp"
#include "outer/thread_pool.hpp"

namespace ttsep::app {

namespace {

namespace fs = std::filesystem;

// Keeps the best-so-far energy at each improving evaluation (the convergence curve).
class ConvergenceSink final : public outer::ProgressSink {
 public:
  void on_progress(const outer::ProgressEvent& e) override {
    if (!e.new_best) return;
    std::lock_guard<std::mutex> lock(mutex_);
    curve_.emplace_back(e.evaluation, e.best_total_energy);
  }
  void on_result(const outer::ResultEvent&) override {}
  std::vector<std::pair<std::int64_t, double>> curve() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return curve_;
  }

 private:
  mutable std::mutex mutex_;
  std::vector<std::pair<std::int64_t, double>> curve_;
};

std::string fmt(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

std::string duration_text(double s) {
  if (s < 0.0) return "?";
  if (s < 60.0) return fmt("%.0fs", s);
  if (s < 3600.0) return fmt("%.0fm", std::floor(s / 60.0)) + fmt("%02.0fs", std::fmod(s, 60.0));
  return fmt("%.0fh", std::floor(s / 3600.0)) + fmt("%02.0fm", std::floor(std::fmod(s, 3600.0) / 60.0));
}

// A rough relative cost, so that long jobs start first and the pool's tail stays short.
double estimated_cost(const CampaignJob& job, const CampaignLimits& limits) {
  const outer::AlgorithmInfo* info = outer::find_algorithm(job.strategy);
  double per_start = 1.0;
  if (info) {
    if (info->global) per_start = static_cast<double>(limits.max_evals);
    else if (info->uses_gradient) per_start = 0.3;
    else if (info->formulation == outer::Formulation::kUnitBox) per_start = 3.0;
  }
  return per_start * job.starts;
}

}  // namespace

JobRecord run_job(const CampaignJob& job, const CampaignLimits& limits) {
  const auto t0 = std::chrono::steady_clock::now();
  JobRecord r;
  r.id = job.id;
  r.index = job.index;
  const auto finish = [&]() -> JobRecord {
    describe_job(r, job, limits);
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  };
  if (!job.error.empty()) {
    r.status = "bad_input";
    r.message = job.error;
    return finish();
  }
  try {
    const Scenario sc = parse_scenario(job.scenario_toml, job.id);
    r.signals_m = sc.track.signals_m;
    r.gradients = sc.track.gradients;
    r.speed_limits = sc.track.speed_limits;
    outer::OuterSearchOptions options;
    options.strategy = job.strategy;
    options.starts = job.starts;
    options.threads = 1;
    options.max_evals = limits.max_evals;
    options.max_time_s = limits.max_time_s;
    options.xtol_rel = limits.xtol_rel;
    options.run_id = job.id;
    if (std::string e = options.validate(); !e.empty()) {
      r.status = "bad_input";
      r.message = e;
      return finish();
    }
    options.scenario = sc.name;
    // One thread per job, its evaluations' pool too: the campaign's own pool keeps the cores busy.
    const outer::SeparationProblem problem(fleet_of(sc), options.inner, options.bound_margin_s, 1);
    if (problem.alone_ok()) {
      r.has_unconstrained = true;
      r.unconstrained_energy = problem.alone_energy();
    }
    ConvergenceSink sink;
    const outer::SearchSummary s = outer::run_outer_search(problem, options, &sink);
    r.status = outer::to_string(s.status);
    r.message = s.message;
    r.evaluations = s.evaluations;
    r.ok = outer::usable(s.status);
    r.convergence = sink.curve();
    if (r.ok) {
      r.total_energy = s.best.total_energy;
      r.leader_energy = s.best.leader_energy;
      r.follower_energy = s.best.follower_energy;
      r.s = s.s;
      for (std::size_t i = 0; i < s.best.trains.size(); ++i) {
        r.train_names.push_back(sc.trains[i].name);
        r.train_energy.push_back(s.best.trains[i].energy);
        const Train& model = sc.trains[i].train;
        r.train_effective_mass_kg.push_back(model.mass_kg > 0.0 ? model.mass_kg * (1.0 + model.rotating_mass_factor) : 0.0);
        r.train_times_s.push_back(s.best.trains[i].signal_times_s);
        r.train_profiles.push_back(sample_speed_profile(sc.trains[i].train, s.best.trains[i]));
      }
      if (r.train_profiles.size() == 2) {
        r.leader_times_s = r.train_times_s[0];
        r.follower_times_s = r.train_times_s[1];
        r.leader_profile = r.train_profiles[0];
        r.follower_profile = r.train_profiles[1];
      }
      r.certificate_computed = s.certificate.computed;
      r.kkt_residual_rel = s.certificate.kkt_residual_rel;
      r.probe_ok = s.certificate.probe_ok;
    }
  } catch (const ScenarioError& e) {
    r = JobRecord{};
    r.id = job.id;
    r.index = job.index;
    r.status = "bad_input";
    r.message = e.what();
  } catch (const std::exception& e) {
    r = JobRecord{};
    r.id = job.id;
    r.index = job.index;
    r.status = "error";
    r.message = std::string("internal error: ") + e.what();
  }
  return finish();
}

void TerminalCampaignProgress::on_begin(const CampaignStatus& s) {
  out_ << "ttsep campaign '" << s.campaign << "': " << s.total << " jobs";
  if (s.resumed > 0) out_ << " (" << s.resumed << " already done)";
  out_ << "\n" << std::flush;
}

void TerminalCampaignProgress::on_job(const JobRecord& r, const CampaignStatus& s) {
  const std::string best = s.has_best ? fmt("%.6f", s.best_total_energy) + " J/kg (" + s.best_job + ")" : "-";
  if (tty_) {
    const int width = 30;
    const int filled = s.total > 0 ? width * s.done / s.total : width;
    out_ << "\r[" << std::string(static_cast<std::size_t>(filled), '#')
         << std::string(static_cast<std::size_t>(width - filled), '.') << "] " << s.done << "/" << s.total
         << " failed " << s.failed << "  elapsed " << duration_text(s.elapsed_s) << "  ETA "
         << duration_text(s.eta_s) << "  best " << (s.has_best ? fmt("%.3f", s.best_total_energy) : "-")
         << "   " << std::flush;
    bar_open_ = true;
  } else {
    out_ << "[" << s.done << "/" << s.total << "] " << r.id << " " << r.status;
    if (r.ok) out_ << fmt(" J=%.6f", r.total_energy);
    out_ << " evals=" << r.evaluations << fmt(" %.3fs", r.wall_s) << " | elapsed " << duration_text(s.elapsed_s)
         << " ETA " << duration_text(s.eta_s) << " best " << best << "\n" << std::flush;
  }
}

void TerminalCampaignProgress::end_bar() {
  if (bar_open_) out_ << "\n";
  bar_open_ = false;
}

void TerminalCampaignProgress::on_phase(const CampaignStatus& s) {
  end_bar();
  out_ << describe(s.phase) << " ...  (elapsed " << duration_text(s.elapsed_s) << ")\n" << std::flush;
}

void TerminalCampaignProgress::on_end(const CampaignStatus& s) {
  end_bar();
  out_ << "done: " << s.done << "/" << s.total << " jobs, " << s.failed << " failed, "
       << duration_text(s.elapsed_s) << "\n" << std::flush;
}

std::string CampaignRunOptions::validate() const {
  if (out_dir.empty()) return "--out must not be empty";
  if (threads < 0) return "--threads = " + std::to_string(threads) + ": must be >= 0 (0: all cores)";
  if (shard.count < 1 || shard.index < 1 || shard.index > shard.count) {
    return "--shard = " + std::to_string(shard.index) + "/" + std::to_string(shard.count) + ": I must be in 1..N";
  }
  return {};
}

const char* to_string(CampaignRunStatus status) {
  switch (status) {
    case CampaignRunStatus::kAllOk: return "all_ok";
    case CampaignRunStatus::kSomeFailed: return "some_failed";
  }
  return "unknown";
}

std::string CampaignRunSummary::short_report() const {
  return std::string("campaign ") + to_string(status) + ": " + std::to_string(jobs) + " jobs, " +
         std::to_string(ran) + " run, " + std::to_string(resumed) + " resumed, " + std::to_string(failed) +
         " failed, " + std::to_string(threads_used) + " threads, " + fmt("%.3f s", wall_s) +
         fmt(" (jobs %.3f s", jobs_wall_s) + fmt(", outputs %.3f s)", outputs_wall_s) +
         (message.empty() ? "" : " (" + message + ")");
}

CampaignRunSummary run_campaign(const CampaignSpec& spec, const CampaignRunOptions& options,
                                CampaignObserver* observer, std::ostream& warn) {
  if (std::string e = options.validate(); !e.empty()) throw CampaignSpecError(e);
  const auto t0 = std::chrono::steady_clock::now();
  const fs::path dir(options.out_dir);
  const CampaignManifest manifest = manifest_of(spec, options.shard);
  const std::string manifest_path = (dir / "campaign.json").string();
  // Held until the outputs are written: a second campaign (or merge) into DIR is refused.
  std::error_code ec;
  fs::create_directories(dir, ec);  // a folder that cannot be made fails at its lock file
  const OutputFolderLock lock(options.out_dir, "--out",
                              "ttsep campaign '" + spec.name + "' shard " + std::to_string(options.shard.index) +
                                  "/" + std::to_string(options.shard.count));

  std::map<std::string, JobRecord> records;
  if (options.resume && fs::exists(manifest_path)) {
    CampaignManifest old;
    try {
      old = manifest_from_json(nlohmann::json::parse(read_text_file(manifest_path)));
    } catch (const std::exception& e) {
      throw CampaignSpecError("--resume: " + manifest_path + ": " + e.what());
    }
    if (old.name != manifest.name) {
      throw CampaignSpecError("--resume: " + options.out_dir + " holds campaign '" + old.name +
                              "', not '" + manifest.name + "'; use another --out or run without --resume");
    }
    // Job ids are content-derived, so the records of a reordered or extended spec stay valid:
    // the jobs still in the spec are kept, the others are left out of the outputs.
    records = load_records(options.out_dir, manifest, warn);
    if (old.spec_hash != manifest.spec_hash) {
      warn << "ttsep: note: the spec changed since " << manifest_path << " was written; reusing the "
           << records.size() << " finished jobs it still contains\n";
    }
  } else {
    // A fresh run replaces an earlier one in the same folder.
    fs::remove_all(dir / "jobs");
    fs::remove_all(dir / "profiles");
    fs::remove_all(dir / "plots");
    fs::remove(dir / "runs.csv");
    fs::remove(dir / "summary.json");
  }
  fs::create_directories(dir / "jobs");
  write_file_atomically(manifest_path, manifest_to_json(manifest).dump(2) + "\n");

  std::vector<const CampaignJob*> pending;
  CampaignStatus status;
  status.campaign = spec.name;
  const auto note_best = [&](const JobRecord& r) {
    if (r.ok && (!status.has_best || r.total_energy < status.best_total_energy)) {
      status.has_best = true;
      status.best_total_energy = r.total_energy;
      status.best_job = r.id;
    }
  };
  for (const CampaignJob& job : spec.jobs) {
    if (!options.shard.contains(job.index)) continue;
    ++status.total;
    if (auto it = records.find(job.id); it != records.end()) {
      ++status.done;
      ++status.resumed;
      if (!it->second.ok) ++status.failed;
      note_best(it->second);
    } else {
      pending.push_back(&job);
    }
  }
  std::stable_sort(pending.begin(), pending.end(), [&](const CampaignJob* a, const CampaignJob* b) {
    return estimated_cost(*a, spec.limits) > estimated_cost(*b, spec.limits);
  });
  if (observer) observer->on_begin(status);

  std::mutex mutex;
  int ran = 0;
  const int threads = outer::parallel_for(static_cast<int>(pending.size()), options.threads, [&](int k) {
    const CampaignJob& job = *pending[static_cast<std::size_t>(k)];
    JobRecord r = run_job(job, spec.limits);
    // Each job's own file, so no lock is needed for the write itself.
    write_file_atomically(record_path(options.out_dir, job.id), record_to_json(r).dump() + "\n");
    std::lock_guard<std::mutex> lock(mutex);
    ++ran;
    ++status.done;
    if (!r.ok) ++status.failed;
    note_best(r);
    status.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const int left = status.total - status.done;
    status.eta_s = ran > 0 ? status.elapsed_s / ran * left : -1.0;
    if (observer) observer->on_job(r, status);
    std::string id = r.id;
    records.emplace(std::move(id), std::move(r));
  });
  const auto t_jobs = std::chrono::steady_clock::now();

  // The jobs are done but the outputs may take as long: the status says so, without an ETA.
  CampaignOutputOptions output_options;
  output_options.threads = options.threads;
  output_options.plots = options.plots;
  output_options.on_phase = [&](CampaignPhase phase) {
    status.phase = phase;
    status.eta_s = -1.0;
    status.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (observer) observer->on_phase(status);
  };
  write_campaign_outputs(options.out_dir, manifest, records, warn, output_options);
  status.phase = CampaignPhase::kDone;
  status.eta_s = 0.0;
  status.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (observer) observer->on_end(status);

  CampaignRunSummary summary;
  summary.jobs = status.total;
  summary.ran = ran;
  summary.resumed = status.resumed;
  summary.failed = status.failed;
  summary.threads_used = threads;
  summary.status = status.failed == 0 ? CampaignRunStatus::kAllOk : CampaignRunStatus::kSomeFailed;
  if (status.failed > 0) summary.message = std::to_string(status.failed) + " jobs failed (see runs.csv)";
  const auto t_end = std::chrono::steady_clock::now();
  summary.wall_s = std::chrono::duration<double>(t_end - t0).count();
  summary.jobs_wall_s = std::chrono::duration<double>(t_jobs - t0).count();
  summary.outputs_wall_s = std::chrono::duration<double>(t_end - t_jobs).count();
  return summary;
}

}  // namespace ttsep::app
