#pragma once
// What a campaign writes: one record per finished job (DIR/jobs/<id>.json, written atomically:
// temp file, fsync, rename), the manifest (DIR/campaign.json: the spec's hash and job list),
// and, from those alone, runs.csv, summary.json, profiles/<id>.csv and the plots. Because the
// final outputs are a function of the manifest and the records, a resumed or merged campaign
// gives the same files as an uninterrupted one (except the wall-time column of runs.csv and
// the wall_seconds of the records, which measure this machine).

#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <map>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "app/campaign_spec.hpp"
#include "inner/speed_profile.hpp"
#include "inner/track.hpp"

namespace ttsep::app {

// The outcome of one job.
struct JobRecord {
  std::string id;
  int index = 0;        // in this campaign's job list (not stored: records are content-only)
  // What the job ran, so that a record reads without campaign.json: all of it is part of the
  // job's content (its id), except max_time, a guard.
  std::string scenario, strategy;
  int starts = 1;
  std::vector<JobParameter> parameters;  // the swept values (in the JSON an object by name)
  CampaignLimits limits;
  std::string scenario_toml;  // the scenario after the sweep (as `ttsep optimize` reads it)
  std::string status;   // to_string(SearchStatus), or "bad_input" (bad swept scenario), "error"
  std::string message;
  bool ok = false;      // a usable optimum: energies, s and profiles are meaningful
  double total_energy = 0.0, leader_energy = 0.0, follower_energy = 0.0;  // J/kg, if ok
  bool has_unconstrained = false;
  double unconstrained_energy = 0.0;  // each train alone (lower bound), J/kg
  std::int64_t evaluations = 0;
  double wall_s = 0.0;  // varies between runs (machine, load)
  bool certificate_computed = false;
  double kkt_residual_rel = 0.0;
  bool probe_ok = false;
  std::vector<double> s;                       // s_0..s_{n+1}, if ok
  std::vector<double> signals_m;               // x_0..x_n
  std::vector<GradientChange> gradients;       // the line's profiles, for the plots (may be empty)
  std::vector<SpeedLimitChange> speed_limits;
  std::vector<double> leader_times_s, follower_times_s;  // at x_0..x_n, if ok
  SpeedProfile leader_profile, follower_profile;         // if ok (two trains)
  // Every train (a fleet; two trains too), running order, if ok.
  std::vector<std::string> train_names;
  std::vector<double> train_energy;
  // m (1 + rho) of each train whose mass is given, 0 where none: its energy in kWh is
  // train_energy * m (1 + rho) / 3.6e6 (docs/real-lines.md).
  std::vector<double> train_effective_mass_kg;
  std::vector<std::vector<double>> train_times_s;
  std::vector<SpeedProfile> train_profiles;
  // Best-so-far total energy after each improving evaluation (evaluation number, J/kg).
  std::vector<std::pair<std::int64_t, double>> convergence;
};

// Copies what the job ran (scenario, strategy, starts, parameters, limits) into the record.
void describe_job(JobRecord& record, const CampaignJob& job, const CampaignLimits& limits);
nlohmann::json record_to_json(const JobRecord& record);
// Throws std::runtime_error on a malformed record.
JobRecord record_from_json(const nlohmann::json& j);

// DIR/campaign.json: enough to write every output without the spec file.
struct CampaignManifest {
  std::string name;
  std::string spec_hash;
  ShardSpec shard;
  std::vector<std::string> sweep_names;
  std::vector<CampaignJob> jobs;  // all jobs of the spec (not just this shard's); no scenario text
  std::vector<std::string> strategies;
};
CampaignManifest manifest_of(const CampaignSpec& spec, ShardSpec shard);
nlohmann::json manifest_to_json(const CampaignManifest& manifest);
CampaignManifest manifest_from_json(const nlohmann::json& j);

// An output file or folder that cannot be written (exit code 2, like an unwritable --profile-csv).
class CampaignOutputError : public ScenarioError {
 public:
  using ScenarioError::ScenarioError;
};

// Writes `text` to `path` atomically: a temp file in the same folder, fsync, rename.
// Throws CampaignOutputError naming the path when the file cannot be written.
void write_file_atomically(const std::string& path, const std::string& text);
std::string read_text_file(const std::string& path);

// The record file of a job inside DIR.
std::string record_path(const std::string& dir, const std::string& id);
// Every readable record in DIR/jobs whose id is in the manifest; stray temp files are removed,
// unreadable records reported to `warn` and ignored (the job runs again).
std::map<std::string, JobRecord> load_records(const std::string& dir, const CampaignManifest& manifest,
                                              std::ostream& warn);

// runs.csv text: a header, then one row per record, sorted by job index.
std::string runs_csv(const CampaignManifest& manifest, const std::map<std::string, JobRecord>& records);

// What a campaign is doing: its jobs, then the data outputs, then the plots.
enum class CampaignPhase { kJobs, kOutputs, kPlots, kDone };
const char* to_string(CampaignPhase phase);  // "jobs", "outputs", "plots", "done"
std::string describe(CampaignPhase phase);   // for people: "writing runs.csv, ..."

struct CampaignOutputOptions {
  int threads = 0;    // gnuplot processes (0: all cores)
  bool plots = true;  // false: no plots/ folder (a shard's plots are drawn again by merge)
  std::function<void(CampaignPhase)> on_phase;  // told as kOutputs and kPlots begin (may be empty)
};

// Writes runs.csv, summary.json, profiles/*.csv and the plots (plots.hpp) into DIR, from the
// manifest and the records of the jobs that belong to the manifest's shard.
// Plot problems (no gnuplot) go to `warn`; the data and scripts are written regardless.
void write_campaign_outputs(const std::string& dir, const CampaignManifest& manifest,
                            const std::map<std::string, JobRecord>& records, std::ostream& warn,
                            const CampaignOutputOptions& options = {});

// `ttsep merge OUT DIR...`: checks that every DIR holds the same campaign (spec hash) and that
// together they have every job exactly once, then writes OUT as a single-machine run would.
// Throws CampaignSpecError (exit 2) naming the folder and job on any mismatch, and when OUT is
// one of the DIRs; CampaignOutputError when a DIR or OUT is being written by another process.
// OUT is created only after every check, and removed again (if it did not exist) on failure.
void merge_campaigns(const std::string& out_dir, const std::vector<std::string>& dirs, std::ostream& warn,
                     const CampaignOutputOptions& options = {});

}  // namespace ttsep::app
