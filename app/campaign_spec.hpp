#pragma once
// A campaign specification (TOML) and the job list it stands for: the cross product of its
// scenarios, parameter sweeps, strategies and start counts. Every job has a stable id that
// depends only on its content (scenario text after the sweep, strategy, starts, limits), so it
// survives reordering or extending the spec. See README.md, "Campaigns", for the format.
//
// Parsing errors are CampaignSpecError (a ScenarioError: exit code 2) naming the field and value.
// A job whose swept scenario is bad (e.g. a negative power) is not a parsing error: the job
// carries the message in `error` and the campaign records it as a failed row.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "app/scenario.hpp"

namespace ttsep::app {

class CampaignSpecError : public ScenarioError {
 public:
  using ScenarioError::ScenarioError;
};

// One swept parameter: its name (e.g. "follower.depart", "follower.r1") and its values.
struct SweepAxis {
  std::string name;
  std::vector<double> values;
};

// The names a sweep may use: {leader,follower}.{power,brake,r0,r1,r2,journey_time} and
// follower.depart.
const std::vector<std::string>& sweepable_parameters();
// A fleet's per-train sweep keys: train.<name or 0-based position>.<key> for these keys, and
// fleet.headway (train i departs i * headway after the first).
const std::vector<std::string>& fleet_train_keys();
// The unit of a sweepable parameter ("s", "W/kg", "m/s²", "1/s", "1/m"); empty for other names.
std::string sweep_unit(const std::string& name);
// "name [unit]" for axis labels and table headers (the bare name when the unit is unknown).
std::string sweep_label(const std::string& name);

struct JobParameter {
  std::string name;
  double value = 0.0;
};

struct CampaignJob {
  int index = 0;            // position in the spec's cross product (runs.csv order)
  std::string id;           // "<scenario>-<strategy>-<16 hex>": stable, content-derived
  std::string point_key;    // the job's canonical text without the strategy (same sweep point)
  std::string scenario_name;
  std::string strategy;
  int starts = 1;
  std::vector<JobParameter> parameters;  // one per sweep axis, in spec order
  std::string scenario_toml;  // the job's scenario after the sweep (canonical TOML text)
  std::string error;          // non-empty: the swept scenario is invalid (the job fails)
};

struct CampaignLimits {
  int max_evals = 500;        // per start
  double max_time_s = 120.0;  // per start, a guard only (results must not depend on load)
  double xtol_rel = 1e-9;
};

struct CampaignSpec {
  std::string name;          // spec's `name`, default: file stem
  std::string source;        // the spec file (for messages)
  CampaignLimits limits;
  std::vector<std::string> strategies;
  std::vector<int> starts;
  std::vector<SweepAxis> sweeps;
  std::vector<CampaignJob> jobs;
  std::string spec_hash;     // 16 hex digits over every job's id in order and the limits
};

// Parses a spec. `base_dir` resolves relative scenario file names (the spec's folder).
CampaignSpec parse_campaign_spec(std::string_view toml_text, const std::string& source,
                                 const std::string& base_dir);
CampaignSpec load_campaign_spec(const std::string& path);

// 64-bit FNV-1a of text as 16 lower-case hex digits (stable across platforms and builds).
std::string stable_hash_hex(std::string_view text);

// Shards (1-based `--shard I/N`): job k belongs to shard (k mod N) + 1.
struct ShardSpec {
  int index = 1;  // I
  int count = 1;  // N
  bool contains(int job_index) const { return job_index % count + 1 == index; }
};
// Parses "I/N"; throws CampaignSpecError naming --shard and the value.
ShardSpec parse_shard(const std::string& text);

// The value of an environment variable, or nullopt when it is unset (a parameter rather than
// std::getenv so that the tests can pass their own environment).
using EnvLookup = std::function<std::optional<std::string>(const std::string&)>;

// The shard of a Slurm array task: N = SLURM_ARRAY_TASK_COUNT and
// I = (SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN) / SLURM_ARRAY_TASK_STEP + 1, so that
// `--array=0-7`, `--array=1-8` and `--array=1-15:2` all give the shards 1/8..8/8. Throws
// CampaignSpecError naming the variable and its value when one is missing, not an integer, or
// the array is not an evenly spaced range (e.g. `--array=1,2,7`).
ShardSpec shard_from_slurm(const EnvLookup& env);

// The value of `--shard`: "I/N", or "slurm" for shard_from_slurm(env).
ShardSpec parse_shard_option(const std::string& text, const EnvLookup& env);

}  // namespace ttsep::app
