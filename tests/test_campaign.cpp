// Campaigns (app/campaign_*): spec parsing and job ids, shards, the runner (threads, resume,
// bad jobs), outputs and merge. The numbers of a job are checked against independent
// computations: the trains alone (ttsep solve's own solver on unconstrained windows), a
// re-evaluation of J at the reported s, and the physics of the headway sweep (J never rises
// with a later follower, and costs nothing once the trains alone keep the separation).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <unistd.h>

#include "app/campaign_command.hpp"
#include "app/campaign_output.hpp"
#include "app/campaign_runner.hpp"
#include "app/campaign_spec.hpp"
#include "app/optimize_command.hpp"
#include "app/output_lock.hpp"
#include "app/plots.hpp"
#include "app/scenario.hpp"
#include "expect_close.hpp"
#include "inner/single_train_solver.hpp"
#include "outer/separation_problem.hpp"
#ifdef TTSEP_HAVE_LCM
#include <lcm/lcm-cpp.hpp>

#include "app/campaign_lcm_observer.hpp"
#include "ttsep/campaign_t.hpp"
#endif

namespace ttsep::app {
namespace {

namespace fs = std::filesystem;

CampaignSpec spec_of(const std::string& text) { return parse_campaign_spec(text, "spec.toml", "."); }

std::string spec_error(const std::string& text) {
  try {
    spec_of(text);
  } catch (const CampaignSpecError& e) {
    return e.what();
  }
  return "(no error)";
}

fs::path fresh_dir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("ttsep_test_campaign_" + std::to_string(::getpid())) / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The cells of runs.csv, row by row (quotes kept: fields with commas are quoted).
std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::string cell;
    bool quoted = false;
    for (char c : line) {
      if (c == '"') quoted = !quoted;
      if (c == ',' && !quoted) {
        cells.push_back(cell);
        cell.clear();
      } else {
        cell += c;
      }
    }
    cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
}

// runs.csv with the wall_s column blanked: the one column that measures the machine.
std::string masked_runs(const fs::path& dir) {
  std::string out;
  int wall = -1;
  bool header = true;
  for (std::vector<std::string> cells : csv_rows(read(dir / "runs.csv"))) {
    if (header) {
      wall = static_cast<int>(std::find(cells.begin(), cells.end(), "wall_s") - cells.begin());
      header = false;
    } else if (wall < static_cast<int>(cells.size())) {
      cells[static_cast<std::size_t>(wall)] = "-";
    }
    for (std::size_t i = 0; i < cells.size(); ++i) out += (i ? "," : "") + cells[i];
    out += "\n";
  }
  return out;
}

CampaignRunSummary run(const CampaignSpec& spec, const fs::path& dir, int threads, ShardSpec shard = {},
                       bool resume = false) {
  CampaignRunOptions o;
  o.out_dir = dir.string();
  o.threads = threads;
  o.shard = shard;
  o.resume = resume;
  std::ostringstream warn;
  return run_campaign(spec, o, nullptr, warn);
}

const char* kSweep = R"(name = "t"
strategies = ["slsqp", "cobyla"]
[limits]
max_evals = 300
[sweep.follower]
depart = { from = 1200, to = 1800, step = 300 }
)";

TEST(CampaignSpec, FromToStepAndListsMakeTheCrossProduct) {
  const CampaignSpec s = spec_of(R"(name = "x"
strategies = ["cobyla", "slsqp"]
starts = [1, 2]
[sweep.follower]
depart = { from = 900, to = 1500, step = 300 }
power = [2.5, 3.0]
)");
  ASSERT_EQ(s.sweeps.size(), 2u);
  EXPECT_EQ(s.sweeps[0].name, "follower.depart");
  EXPECT_EQ(s.sweeps[0].values, (std::vector<double>{900, 1200, 1500}));
  EXPECT_EQ(s.sweeps[1].name, "follower.power");
  EXPECT_EQ(s.sweeps[1].values, (std::vector<double>{2.5, 3.0}));
  ASSERT_EQ(s.jobs.size(), 3u * 2u * 2u * 2u);
  // Order: first axis slowest, then starts, strategy innermost.
  EXPECT_EQ(s.jobs[0].strategy, "cobyla");
  EXPECT_EQ(s.jobs[1].strategy, "slsqp");
  EXPECT_EQ(s.jobs[2].starts, 2);
  EXPECT_EQ(s.jobs[4].parameters[1].value, 3.0);
  EXPECT_EQ(s.jobs[8].parameters[0].value, 1200.0);
  for (int k = 0; k < static_cast<int>(s.jobs.size()); ++k) EXPECT_EQ(s.jobs[static_cast<std::size_t>(k)].index, k);
  // The sweep really reaches the scenario the job runs.
  const Scenario sc = parse_scenario(s.jobs[8].scenario_toml, "job");
  EXPECT_EQ(sc.follower_depart_s, 1200.0);
  EXPECT_EQ(sc.follower.power_w_per_kg, 2.5);
  EXPECT_FALSE(sc.times.has_value());
  // A step that does not divide the range stops before `to`, without drift.
  const CampaignSpec d = spec_of("[sweep.leader]\nr1 = { from = 0, to = 0.001, step = 0.0003 }\n");
  EXPECT_EQ(d.sweeps[0].values, (std::vector<double>{0, 0.0003, 0.0006, 0.0003 * 3}));
  EXPECT_EQ(parse_scenario(d.jobs[2].scenario_toml, "job").leader.r1_per_s, 0.0006);
}

TEST(CampaignSpec, ErrorsNameTheFieldAndValue) {
  EXPECT_NE(spec_error("[sweep.follower]\ndepart = { from = 900, to = 1500, step = -1 }\n")
                .find("sweep.follower.depart.step = -1: must be > 0"), std::string::npos);
  EXPECT_NE(spec_error("[sweep.follower]\ndepart = { from = 900, to = 800, step = 1 }\n")
                .find("sweep.follower.depart.to = 800: must be >= sweep.follower.depart.from = 900"),
            std::string::npos);
  EXPECT_NE(spec_error("[sweep.follower]\npowr = [1]\n").find("unknown key 'sweep.follower.powr'"), std::string::npos);
  EXPECT_NE(spec_error("[sweep.leader]\ndepart = [1]\n").find("unknown key 'sweep.leader.depart'"), std::string::npos);
  EXPECT_NE(spec_error("[sweep.follower]\ndepart = [900, \"x\"]\n").find("sweep.follower.depart[1] = \"x\": expected a number"),
            std::string::npos);
  EXPECT_NE(spec_error("strategies = [\"simplex\"]\n").find("strategies[0] = \"simplex\": unknown strategy"),
            std::string::npos);
  EXPECT_NE(spec_error("starts = 0\n").find("starts = 0: expected an integer in 1..10000"), std::string::npos);
  EXPECT_NE(spec_error("[limits]\nmax_evals = -5\n").find("limits.max_evals = -5"), std::string::npos);
  EXPECT_NE(spec_error("scenarios = [\"/nonexistent.toml\"]\n").find("scenarios[0] = \"/nonexistent.toml\": cannot read"),
            std::string::npos);
  EXPECT_NE(spec_error("[[scenario]]\nname = \"bad\"\n").find("scenario[0]"), std::string::npos);
  EXPECT_NE(spec_error("[sweep.follower]\ndepart = [900, 900]\n").find("listed twice"), std::string::npos);
  EXPECT_NE(spec_error("bogus = 1\n").find("unknown key 'bogus'"), std::string::npos);
  EXPECT_NE(spec_error("name = 3 [").find("TOML parse error"), std::string::npos);
}

TEST(CampaignSpec, IdsDependOnContentOnly) {
  const CampaignSpec a = spec_of(R"(strategies = ["cobyla", "slsqp"]
[sweep.follower]
depart = [900, 1200]
)");
  const CampaignSpec b = spec_of(R"(name = "other"
strategies = ["slsqp", "sbplx", "cobyla"]
[sweep.follower]
depart = [1500, 1200, 900]
)");
  std::set<std::string> ids_b;
  for (const CampaignJob& j : b.jobs) ids_b.insert(j.id);
  for (const CampaignJob& j : a.jobs) EXPECT_TRUE(ids_b.count(j.id)) << j.id << " changed when the spec was reordered";
  std::set<std::string> ids_a;
  for (const CampaignJob& j : a.jobs) ids_a.insert(j.id);
  EXPECT_EQ(ids_a.size(), a.jobs.size());
  // A different limit or value is a different job.
  const CampaignSpec c = spec_of("strategies = [\"cobyla\", \"slsqp\"]\n[limits]\nmax_evals = 7\n[sweep.follower]\ndepart = [900, 1200]\n");
  for (const CampaignJob& j : c.jobs) EXPECT_FALSE(ids_a.count(j.id));
  EXPECT_EQ(a.jobs[0].id.rfind("seed-example-cobyla-", 0), 0u) << a.jobs[0].id;
  EXPECT_NE(a.spec_hash, b.spec_hash);
  EXPECT_EQ(a.spec_hash, spec_of("strategies = [\"cobyla\", \"slsqp\"]\n[sweep.follower]\ndepart = [900, 1200]\n").spec_hash);
}

// Sweeps change the per-unit keys; a train given in absolute units says which key to use.
TEST(CampaignSpec, SweepsOfATrainInAbsoluteUnitsNameTheKey) {
  const fs::path dir = fresh_dir("absolute");
  std::ofstream(dir / "real.toml") << "name = \"real\"\n[track]\nsignals = [0, 2000, 4000, 6000, 8000]\n"
                                      "[leader]\nmass = 391000\nrho = 0.06\npower_w = 2157000\nbrake = 0.66\n"
                                      "davis_n = [5854, 74.16, 12.96]\njourney_time = 480\n"
                                      "[follower]\npower = 3\nbrake = 0.3\nresistance = [6.75e-3, 0, 5e-5]\n"
                                      "depart = 120\njourney_time = 480\n";
  const auto spec = [&](const std::string& text) {
    return parse_campaign_spec("scenarios = [\"real.toml\"]\n" + text, "spec.toml", dir.string());
  };
  const CampaignSpec r0 = spec("[sweep.leader]\nr0 = [0.01]\n");
  ASSERT_EQ(r0.jobs.size(), 1u);
  EXPECT_NE(r0.jobs[0].error.find("leader gives its resistance in N (davis_n); leader.r0 sweeps the per-unit "
                                  "resistance: give leader.resistance instead"),
            std::string::npos)
      << r0.jobs[0].error;
  const CampaignSpec power = spec("[sweep.leader]\npower = [5.0]\n");
  ASSERT_EQ(power.jobs.size(), 1u);
  EXPECT_NE(power.jobs[0].error.find("leader.power and leader.power_w both given"), std::string::npos)
      << power.jobs[0].error;
  // The per-unit follower sweeps as before.
  const CampaignSpec ok = spec("[sweep.follower]\npower = [2.5]\n");
  ASSERT_EQ(ok.jobs.size(), 1u);
  EXPECT_TRUE(ok.jobs[0].error.empty()) << ok.jobs[0].error;
}

TEST(CampaignSpec, FleetSweepsAddressTrainsByNameOrPosition) {
  const fs::path dir = fresh_dir("fleet");
  std::ofstream(dir / "fleet.toml") << R"(name = "fleet"
[track]
signals = [0, 2500, 5200, 7400, 10100]
[[train]]
name = "A"
power = 1.0
brake = 0.5
resistance = [0.006, 1e-4, 2e-5]
journey_time = 700
[[train]]
name = "B"
power = 1.2
brake = 0.55
resistance = [0.011, 7e-5, 2.8e-5]
depart = 215
journey_time = 700
[[train]]
name = "C"
power = 0.9
brake = 0.5
resistance = [0.007, 1e-4, 2e-5]
depart = 430
journey_time = 700
)";
  const auto spec = [&](const std::string& text) {
    return parse_campaign_spec("scenarios = [\"fleet.toml\"]\n" + text, "spec.toml", dir.string());
  };
  const CampaignSpec s = spec("[sweep.train.B]\npower = [1.3, 1.4]\n[sweep.train.2]\nr1 = [2e-4]\n[sweep.fleet]\nheadway = [250]\n");
  ASSERT_EQ(s.jobs.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    ASSERT_TRUE(s.jobs[i].error.empty()) << s.jobs[i].error;
    const Scenario sc = parse_scenario(s.jobs[i].scenario_toml, "job");
    ASSERT_EQ(sc.n_trains(), 3);
    EXPECT_EQ(sc.trains[1].train.power_w_per_kg, i == 0 ? 1.3 : 1.4);
    EXPECT_EQ(sc.trains[2].train.r1_per_s, 2e-4);  // position 2: C
    EXPECT_EQ(sc.trains[0].train.r1_per_s, 1e-4);
    EXPECT_EQ(sc.trains[1].depart_s, 250.0);      // headway: i * 250 after A
    EXPECT_EQ(sc.trains[2].depart_s, 500.0);
  }
  ASSERT_EQ(s.jobs[0].parameters.size(), 3u);  // [sweep.train] in the order of its keys, then [sweep.fleet]
  EXPECT_EQ(s.jobs[0].parameters[0].name, "train.2.r1");
  EXPECT_EQ(s.jobs[0].parameters[1].name, "train.B.power");
  EXPECT_EQ(s.jobs[0].parameters[2].name, "fleet.headway");
  EXPECT_EQ(sweep_unit("train.B.power"), "W/kg");
  EXPECT_EQ(sweep_unit("fleet.headway"), "s");
  EXPECT_EQ(sweep_unit("train.B.colour"), "");
  // A train the scenario does not have: the job fails, naming it.
  const CampaignSpec missing = spec("[sweep.train.Z]\npower = [1.3]\n");
  ASSERT_EQ(missing.jobs.size(), 1u);
  EXPECT_NE(missing.jobs[0].error.find("no train named or numbered 'Z'"), std::string::npos) << missing.jobs[0].error;
  const auto error_of = [&](const std::string& text) {
    try {
      spec(text);
    } catch (const CampaignSpecError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_NE(error_of("[sweep.train.B]\npowr = [1]\n").find("unknown key 'sweep.train.B.powr'"), std::string::npos);
  EXPECT_NE(error_of("[sweep.fleet]\ngap = [1]\n").find("unknown key 'sweep.fleet.gap'"), std::string::npos);
}

TEST(CampaignSpec, ScenarioNamesAreUniqueAndCountInTheId) {
  const fs::path dir = fresh_dir("names");
  const std::string seed(default_scenario_toml());
  const auto without_name = [&] {
    std::istringstream in(seed);
    std::string line, out;
    while (std::getline(in, line)) {
      if (line.rfind("name", 0) != 0) out += line + "\n";
    }
    return out;
  }();
  ASSERT_NE(without_name, seed);
  std::ofstream(dir / "copy.toml") << seed;            // the seed's own name, seed-example
  std::ofstream(dir / "line.toml") << without_name;    // named after the file: "line"
  const auto error_in = [&](const std::string& text) {
    try {
      parse_campaign_spec(text, "spec.toml", dir.string());
    } catch (const CampaignSpecError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  // A copy of the seed under the seed's name: the message names both entries and the name.
  EXPECT_NE(error_in("scenarios = [\"default\", \"copy.toml\"]\n")
                .find("scenarios[1] = \"copy.toml\": scenario name 'seed-example' is already used by "
                      "scenarios[0] = \"default\""),
            std::string::npos)
      << error_in("scenarios = [\"default\", \"copy.toml\"]\n");
  std::string inline_seed = seed;  // its tables as [scenario.*]
  for (std::size_t at = 0; (at = inline_seed.find("\n[", at)) != std::string::npos; at += 2) {
    inline_seed.insert(at + 2, "scenario.");
  }
  EXPECT_NE(error_in("scenarios = [\"default\"]\n[[scenario]]\n" + inline_seed)
                .find("scenario[0]: scenario name 'seed-example' is already used by scenarios[0] = \"default\""),
            std::string::npos);
  // The same line under another name: other jobs, whose ids differ in the hash, not only in
  // the name prefix.
  const CampaignSpec s = parse_campaign_spec("scenarios = [\"default\", \"line.toml\"]\n", "spec.toml", dir.string());
  ASSERT_EQ(s.jobs.size(), 2u);
  EXPECT_EQ(s.jobs[0].scenario_name, "seed-example");
  EXPECT_EQ(s.jobs[1].scenario_name, "line");
  const auto hash_of = [](const std::string& id) { return id.substr(id.rfind('-') + 1); };
  EXPECT_NE(hash_of(s.jobs[0].id), hash_of(s.jobs[1].id)) << s.jobs[0].id << " " << s.jobs[1].id;
  EXPECT_EQ(s.jobs[1].id.rfind("line-cobyla-", 0), 0u) << s.jobs[1].id;
  // A value listed twice: the message lists the job's fields one by one.
  EXPECT_NE(spec_error("[sweep.follower]\ndepart = [900, 900]\n[sweep.leader]\npower = [3]\n")
                .find("(scenario 'seed-example', strategy cobyla, starts 1, follower.depart = 900, "
                      "leader.power = 3): a sweep value or start count is listed twice"),
            std::string::npos)
      << spec_error("[sweep.follower]\ndepart = [900, 900]\n[sweep.leader]\npower = [3]\n");
}

TEST(CampaignSpec, ShardsAreDisjointAndCover) {
  for (int n : {1, 2, 3, 7, 30}) {
    for (int k = 0; k < 25; ++k) {
      int owners = 0;
      for (int i = 1; i <= n; ++i) owners += ShardSpec{i, n}.contains(k) ? 1 : 0;
      EXPECT_EQ(owners, 1) << "job " << k << " of " << n << " shards";
    }
  }
  EXPECT_EQ(parse_shard("3/8").index, 3);
  EXPECT_EQ(parse_shard("3/8").count, 8);
  for (const char* bad : {"0/3", "4/3", "a/3", "3", "1/0", "-1/3", "1/3x"}) {
    try {
      parse_shard(bad);
      ADD_FAILURE() << bad << " accepted";
    } catch (const CampaignSpecError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("--shard = '") + bad + "'"), std::string::npos) << e.what();
    }
  }
}

// `--shard slurm`: the shard of an array task from SLURM_ARRAY_TASK_*, whatever the array's base.
TEST(CampaignSpec, ShardFromSlurmMapsEveryArrayTaskToOneShard) {
  using Env = std::map<std::string, std::string>;
  const auto shard_of = [](const Env& env) {
    return shard_from_slurm([&env](const std::string& name) -> std::optional<std::string> {
      const auto it = env.find(name);
      return it == env.end() ? std::nullopt : std::optional<std::string>(it->second);
    });
  };
  // --array=MIN-MAX:STEP with N tasks: every task gets a different shard of N, in task order.
  for (const auto& [min, step, n] : std::vector<std::tuple<int, int, int>>{{0, 1, 8}, {1, 1, 8}, {5, 2, 3}, {1, 1, 1}}) {
    std::set<int> seen;
    for (int k = 0; k < n; ++k) {
      const int id = min + k * step;
      Env env{{"SLURM_ARRAY_TASK_ID", std::to_string(id)},
              {"SLURM_ARRAY_TASK_MIN", std::to_string(min)},
              {"SLURM_ARRAY_TASK_MAX", std::to_string(min + (n - 1) * step)},
              {"SLURM_ARRAY_TASK_COUNT", std::to_string(n)}};
      if (step != 1) env["SLURM_ARRAY_TASK_STEP"] = std::to_string(step);
      const ShardSpec s = shard_of(env);
      EXPECT_EQ(s.index, k + 1) << "task " << id;
      EXPECT_EQ(s.count, n);
      seen.insert(s.index);
    }
    EXPECT_EQ(static_cast<int>(seen.size()), n);
  }
  const Env good{{"SLURM_ARRAY_TASK_ID", "3"}, {"SLURM_ARRAY_TASK_MIN", "1"}, {"SLURM_ARRAY_TASK_COUNT", "4"}};
  EXPECT_EQ(parse_shard_option("slurm", [&](const std::string& name) -> std::optional<std::string> {
              return good.count(name) ? std::optional<std::string>(good.at(name)) : std::nullopt;
            }).index,
            3);
  EXPECT_EQ(parse_shard_option("2/5", [](const std::string&) { return std::nullopt; }).index, 2);
  // Each bad environment names the variable at fault (and its value).
  const std::vector<std::pair<Env, std::string>> bad{
      {{{"SLURM_ARRAY_TASK_COUNT", "4"}, {"SLURM_ARRAY_TASK_MIN", "1"}}, "SLURM_ARRAY_TASK_ID is not set"},
      {{{"SLURM_ARRAY_TASK_ID", "2"}, {"SLURM_ARRAY_TASK_MIN", "1"}}, "SLURM_ARRAY_TASK_COUNT is not set"},
      {{{"SLURM_ARRAY_TASK_ID", "2"}, {"SLURM_ARRAY_TASK_COUNT", "4"}}, "SLURM_ARRAY_TASK_MIN is not set"},
      {{{"SLURM_ARRAY_TASK_ID", "x2"}, {"SLURM_ARRAY_TASK_MIN", "1"}, {"SLURM_ARRAY_TASK_COUNT", "4"}},
       "SLURM_ARRAY_TASK_ID = 'x2'"},
      {{{"SLURM_ARRAY_TASK_ID", "2"}, {"SLURM_ARRAY_TASK_MIN", "1"}, {"SLURM_ARRAY_TASK_COUNT", "-4"}},
       "SLURM_ARRAY_TASK_COUNT = '-4'"},
      {{{"SLURM_ARRAY_TASK_ID", "2"}, {"SLURM_ARRAY_TASK_MIN", "1"}, {"SLURM_ARRAY_TASK_COUNT", "0"}},
       "SLURM_ARRAY_TASK_COUNT = 0"},
      {{{"SLURM_ARRAY_TASK_ID", "9"}, {"SLURM_ARRAY_TASK_MIN", "1"}, {"SLURM_ARRAY_TASK_COUNT", "4"}},
       "the task is not in the array"},
      {{{"SLURM_ARRAY_TASK_ID", "2"}, {"SLURM_ARRAY_TASK_MIN", "1"}, {"SLURM_ARRAY_TASK_COUNT", "3"},
        {"SLURM_ARRAY_TASK_STEP", "2"}},
       "the task is not in the array"},
      {{{"SLURM_ARRAY_TASK_ID", "2"}, {"SLURM_ARRAY_TASK_MIN", "1"}, {"SLURM_ARRAY_TASK_MAX", "7"},
        {"SLURM_ARRAY_TASK_COUNT", "3"}},
       "SLURM_ARRAY_TASK_MAX = 7, SLURM_ARRAY_TASK_COUNT = 3: the array is not an evenly spaced range"},
  };
  for (const auto& [env, expected] : bad) {
    try {
      const ShardSpec s = shard_of(env);
      ADD_FAILURE() << expected << ": accepted as " << s.index << "/" << s.count;
    } catch (const CampaignSpecError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind("--shard slurm: ", 0), 0u) << what;
      EXPECT_NE(what.find(expected), std::string::npos) << what;
    }
  }
}

TEST(CampaignRunner, SameResultsForOneAndTwoThreadsAndChecksTheNumbers) {
  const CampaignSpec spec = spec_of(kSweep);
  const fs::path d1 = fresh_dir("threads1"), d2 = fresh_dir("threads2");
  const CampaignRunSummary s1 = run(spec, d1, 1);
  const CampaignRunSummary s2 = run(spec, d2, 2);
  EXPECT_EQ(s1.status, CampaignRunStatus::kAllOk) << s1.short_report();
  EXPECT_EQ(s2.threads_used, 2);
  EXPECT_EQ(masked_runs(d1), masked_runs(d2));
  EXPECT_EQ(read(d1 / "summary.json"), read(d2 / "summary.json"));
  EXPECT_EQ(read(d1 / "campaign.json"), read(d2 / "campaign.json"));
  EXPECT_EQ(read(d1 / "plots" / "energy.dat"), read(d2 / "plots" / "energy.dat"));
  if (std::system("command -v gnuplot > /dev/null 2>&1") == 0) {
    for (const char* f : {"energy.png", "energy.svg", "convergence.png", "convergence.svg"}) {
      EXPECT_GT(fs::file_size(d1 / "plots" / f), 1000u) << f;
    }
    EXPECT_FALSE(fs::exists(d1 / "plots" / ".plots-0.gp"));
  }

  std::ostringstream warn;
  const auto records = load_records(d1.string(), manifest_of(spec, {}), warn);
  ASSERT_EQ(records.size(), spec.jobs.size());
  double previous = 1e300;
  for (const CampaignJob& job : spec.jobs) {
    const JobRecord& r = records.at(job.id);
    ASSERT_TRUE(r.ok) << r.status << " " << r.message;
    const Scenario sc = parse_scenario(job.scenario_toml, job.id);
    // The trains alone, solved directly on unconstrained windows.
    const SingleTrainSolver solver;
    const Strategy l = solver.solve(sc.leader, sc.track, leader_windows(sc, std::nullopt));
    const Strategy f = solver.solve(sc.follower, sc.track, follower_windows(sc, std::nullopt));
    EXPECT_CLOSE(r.unconstrained_energy, l.energy + f.energy, 1e-12);
    // J at the reported s, evaluated afresh.
    const outer::SeparationProblem problem(line_of(sc));
    const outer::SeparationEvaluation e = problem.evaluate_full(r.s);
    ASSERT_TRUE(e.feasible);
    EXPECT_CLOSE(r.total_energy, e.total_energy, 1e-9);
    EXPECT_CLOSE(r.leader_energy + r.follower_energy, r.total_energy, 1e-12);
    EXPECT_GE(r.total_energy, r.unconstrained_energy * (1 - 1e-9));
    EXPECT_EQ(r.s[1], sc.follower_depart_s);
    // Profiles end at the last signal, at rest, on time.
    EXPECT_EQ(r.leader_profile.x_m.back(), sc.track.signals_m.back());
    EXPECT_CLOSE(r.follower_profile.t_s.back(), sc.follower_arrive_s(), 1e-9);
    EXPECT_CLOSE(r.leader_times_s.back(), sc.leader_journey_s, 1e-9);
    ASSERT_FALSE(r.convergence.empty());
    EXPECT_EQ(r.convergence.back().second, r.total_energy);
    // A later follower never costs more (its windows only widen); slsqp is each point's first job.
    if (job.strategy == "slsqp") {
      EXPECT_LE(r.total_energy, previous * (1 + 1e-9));
      previous = r.total_energy;
    }
  }
}

TEST(CampaignRunner, SeparationCostsNothingOnceTheTrainsAloneAreSeparated) {
  // The seed's longest section takes the leader alone 3136.17 s: from there on, no cost.
  const CampaignSpec spec = spec_of("strategies = [\"slsqp\"]\n[sweep.follower]\ndepart = [3300]\n");
  const fs::path d = fresh_dir("nocost");
  ASSERT_EQ(run(spec, d, 1).status, CampaignRunStatus::kAllOk);
  std::ostringstream warn;
  const JobRecord r = load_records(d.string(), manifest_of(spec, {}), warn).begin()->second;
  EXPECT_CLOSE(r.total_energy, r.unconstrained_energy, 1e-9);
}

TEST(CampaignRunner, BadJobsAreRecordedAndTheCampaignGoesOn) {
  const CampaignSpec spec = spec_of(R"(strategies = ["slsqp"]
[sweep.follower]
depart = [100, 1200]
power = [-1, 3]
)");
  const fs::path d = fresh_dir("bad");
  const CampaignRunSummary s = run(spec, d, 2);
  EXPECT_EQ(s.status, CampaignRunStatus::kSomeFailed);
  EXPECT_EQ(s.failed, 3);
  const std::string csv = read(d / "runs.csv");
  EXPECT_NE(csv.find("bad_input,,,,,,,0,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("follower.power = -1: must be finite and > 0"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",infeasible,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("cannot pass x_1 by s_1 = 100 s"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",1200,3,converged,"), std::string::npos) << csv;
  EXPECT_NE(read(d / "summary.json").find("\"failed\": 3"), std::string::npos);
  // probe_ok is true or false on every row (a reader gets a boolean column): false for the
  // failed jobs, which have no certificate (empty kkt_residual_rel).
  const auto rows = csv_rows(csv);
  const std::size_t probe = column(rows[0], "probe_ok"), kkt = column(rows[0], "kkt_residual_rel"),
                    status = column(rows[0], "status");
  ASSERT_LT(probe, rows[0].size());
  ASSERT_EQ(rows.size(), 5u);
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const std::string& v = rows[i].at(probe);
    EXPECT_TRUE(v == "true" || v == "false") << "row " << i << ": probe_ok = '" << v << "'";
    if (rows[i].at(status) != "converged") {
      EXPECT_EQ(v, "false") << "row " << i;
      EXPECT_EQ(rows[i].at(kkt), "") << "row " << i;
    }
  }
}

TEST(CampaignRunner, ResumeRunsOnlyWhatIsMissing) {
  const CampaignSpec spec = spec_of(kSweep);
  const fs::path full = fresh_dir("resume_full"), part = fresh_dir("resume_part");
  run(spec, full, 2);
  run(spec, part, 2);
  // Lose two records, leave a torn temp file behind, as a kill would.
  fs::remove(record_path(part.string(), spec.jobs[1].id));
  fs::remove(record_path(part.string(), spec.jobs[4].id));
  fs::remove(part / "runs.csv");
  std::ofstream(part / "jobs" / ("." + spec.jobs[1].id + ".json.tmp")) << "{\"id\": \"trunc";
  const CampaignRunSummary s = run(spec, part, 2, {}, true);
  EXPECT_EQ(s.ran, 2);
  EXPECT_EQ(s.resumed, static_cast<int>(spec.jobs.size()) - 2);
  EXPECT_EQ(masked_runs(full), masked_runs(part));
  EXPECT_EQ(read(full / "summary.json"), read(part / "summary.json"));
  EXPECT_FALSE(fs::exists(part / "jobs" / ("." + spec.jobs[1].id + ".json.tmp")));
  // --resume into the folder of another campaign is refused.
  EXPECT_THROW(run(spec_of("name = \"other\"\nstrategies = [\"sbplx\"]\n"), part, 1, {}, true), CampaignSpecError);
}

TEST(CampaignRunner, ResumeOfAReorderedAndExtendedSpecRunsOnlyTheNewJobs) {
  const CampaignSpec first = spec_of(kSweep);
  const CampaignSpec extended = spec_of(R"(name = "t"
strategies = ["cobyla", "slsqp"]
[limits]
max_evals = 300
[sweep.follower]
depart = [2100, 1800, 1500, 1200]
)");
  const fs::path dir = fresh_dir("extend"), fresh = fresh_dir("extend_fresh");
  run(first, dir, 2);
  const CampaignRunSummary s = run(extended, dir, 2, {}, true);
  EXPECT_EQ(s.resumed, static_cast<int>(first.jobs.size()));
  EXPECT_EQ(s.ran, 2);
  run(extended, fresh, 2);
  EXPECT_EQ(masked_runs(dir), masked_runs(fresh));
  EXPECT_EQ(read(dir / "summary.json"), read(fresh / "summary.json"));
  EXPECT_EQ(read(dir / "campaign.json"), read(fresh / "campaign.json"));
}

// What the runner tells its observers, one entry per call but jobs.
class PhaseLog final : public CampaignObserver {
 public:
  void on_begin(const CampaignStatus& s) override { entries.push_back(std::string("begin ") + to_string(s.phase)); }
  void on_job(const JobRecord&, const CampaignStatus& s) override {
    ++jobs;
    if (s.phase != CampaignPhase::kJobs) entries.push_back("job in phase " + std::string(to_string(s.phase)));
  }
  void on_phase(const CampaignStatus& s) override {
    // While the outputs are written every job is done and there is no ETA to give.
    entries.push_back(std::string(to_string(s.phase)) + (s.done == s.total ? "" : " (jobs not done)") +
                      (s.eta_s < 0.0 ? "" : " (with an ETA)"));
  }
  void on_end(const CampaignStatus& s) override { entries.push_back(std::string("end ") + to_string(s.phase)); }
  std::vector<std::string> entries;
  int jobs = 0;
};

TEST(CampaignRunner, ObserversAreToldEachOutputPhaseAndNoPlotsSkipsThePlots) {
  const CampaignSpec spec = spec_of(kSweep);
  const fs::path d = fresh_dir("phases");
  CampaignRunOptions o;
  o.out_dir = d.string();
  o.threads = 2;
  std::ostringstream warn;
  PhaseLog log;
  run_campaign(spec, o, &log, warn);
  EXPECT_EQ(log.entries, (std::vector<std::string>{"begin jobs", "outputs", "plots", "end done"}));
  EXPECT_EQ(log.jobs, static_cast<int>(spec.jobs.size()));
  EXPECT_TRUE(fs::exists(d / "plots" / "plots.gp"));

  // --no-plots on a resume: the data outputs again, and no stale plots of the earlier records.
  PhaseLog no_plots;
  o.resume = true;
  o.plots = false;
  run_campaign(spec, o, &no_plots, warn);
  EXPECT_EQ(no_plots.entries, (std::vector<std::string>{"begin jobs", "outputs", "end done"}));
  EXPECT_TRUE(fs::exists(d / "runs.csv"));
  EXPECT_TRUE(fs::exists(d / "summary.json"));
  EXPECT_FALSE(fs::exists(d / "plots"));
}

TEST(CampaignRunner, TerminalProgressEndsTheBarAndNamesEachOutputPhase) {
  std::ostringstream out;
  TerminalCampaignProgress terminal(out, true);
  CampaignStatus s;
  s.campaign = "t";
  s.total = 2;
  terminal.on_begin(s);
  JobRecord r;
  r.id = "job";
  for (int k = 1; k <= 2; ++k) {
    s.done = k;
    terminal.on_job(r, s);
  }
  s.phase = CampaignPhase::kOutputs;
  s.elapsed_s = 3.0;
  terminal.on_phase(s);
  s.phase = CampaignPhase::kPlots;
  s.elapsed_s = 5.0;
  terminal.on_phase(s);
  s.phase = CampaignPhase::kDone;
  terminal.on_end(s);
  const std::string text = out.str();
  const std::size_t bar = text.rfind("] 2/2");
  const std::size_t outputs = text.find("\nwriting runs.csv, summary.json and profiles/ ...  (elapsed 3s)\n");
  const std::size_t plots = text.find("\ndrawing the plots (gnuplot) into plots/ ...  (elapsed 5s)\n");
  const std::size_t done = text.find("\ndone: 2/2 jobs");
  ASSERT_NE(bar, std::string::npos) << text;
  ASSERT_NE(outputs, std::string::npos) << text;
  ASSERT_NE(plots, std::string::npos) << text;
  ASSERT_NE(done, std::string::npos) << text;
  EXPECT_TRUE(bar < outputs && outputs < plots && plots < done) << text;
  EXPECT_EQ(text.find("\n\n"), std::string::npos) << text;  // the bar's line is ended once
}

TEST(CampaignOutput, MergedShardsEqualOneMachine) {
  const CampaignSpec spec = spec_of(kSweep);
  const fs::path single = fresh_dir("single"), a = fresh_dir("shard1"), b = fresh_dir("shard2"),
                 c = fresh_dir("shard3"), merged = fresh_dir("merged");
  run(spec, single, 2);
  run(spec, a, 1, {1, 3});
  run(spec, b, 1, {2, 3});
  run(spec, c, 1, {3, 3});
  std::ostringstream warn;
  // A shard missing, or one that did not finish: the message names the shard and its folder.
  const auto merge_error = [&](const std::vector<std::string>& dirs) -> std::string {
    try {
      merge_campaigns(merged.string(), dirs, warn);
    } catch (const CampaignSpecError& e) {
      return e.what();
    }
    return "merged";
  };
  EXPECT_NE(merge_error({a.string(), b.string()}).find("shard 3/3 is not among the folders given"), std::string::npos)
      << merge_error({a.string(), b.string()});
  const fs::path unfinished = fresh_dir("shard2_unfinished");
  fs::copy(b, unfinished, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  fs::remove(fs::directory_iterator(unfinished / "jobs")->path());
  const std::string error = merge_error({a.string(), unfinished.string(), c.string()});
  EXPECT_NE(error.find("1 of " + std::to_string(spec.jobs.size()) + " jobs have no result"), std::string::npos) << error;
  int jobs_of_shard2 = 0;
  for (const CampaignJob& job : spec.jobs) jobs_of_shard2 += ShardSpec{2, 3}.contains(job.index) ? 1 : 0;
  EXPECT_NE(error.find("shard 2/3 in " + unfinished.string() + " is unfinished (1 of its " +
                       std::to_string(jobs_of_shard2) + " jobs missing)"),
            std::string::npos)
      << error;
  EXPECT_THROW(merge_campaigns(merged.string(), {a.string(), a.string(), b.string(), c.string()}, warn),
               CampaignSpecError);  // duplicated
  const fs::path other = fresh_dir("other");
  run(spec_of("strategies = [\"slsqp\"]\n"), other, 1);
  EXPECT_THROW(merge_campaigns(merged.string(), {a.string(), b.string(), c.string(), other.string()}, warn),
               CampaignSpecError);  // another spec
  // The command says what it is doing while it reads, writes and draws.
  std::ostringstream merge_out, merge_err;
  ASSERT_EQ(run_merge_command(merged.string(), {c.string(), a.string(), b.string()}, merge_out, merge_err), 0)
      << merge_err.str();
  const std::string said = merge_out.str();
  const std::size_t reading = said.find("merge: reading 3 folders ...\n");
  const std::size_t writing = said.find(describe(CampaignPhase::kOutputs) + " ...\n");
  const std::size_t drawing = said.find(describe(CampaignPhase::kPlots) + " ...\n");
  const std::size_t merged_line = said.find("merged 3 folders into " + merged.string());
  ASSERT_NE(reading, std::string::npos) << said;
  ASSERT_NE(merged_line, std::string::npos) << said;
  EXPECT_TRUE(reading < writing && writing < drawing && drawing < merged_line) << said;
  EXPECT_EQ(masked_runs(single), masked_runs(merged));
  for (const char* f : {"summary.json", "campaign.json", "plots/energy.dat", "plots/plots.gp",
                        "plots/convergence-slsqp.dat"}) {
    EXPECT_EQ(read(single / f), read(merged / f)) << f;
  }
  for (const CampaignJob& job : spec.jobs) {
    if (fs::exists(single / "profiles" / (job.id + ".csv"))) {
      EXPECT_EQ(read(single / "profiles" / (job.id + ".csv")), read(merged / "profiles" / (job.id + ".csv")));
    }
  }
}

TEST(Plots, WithoutGnuplotTheDataAndScriptAreStillWritten) {
  const fs::path d = fresh_dir("nognuplot");
  PlotSet set;
  set.campaign_name = "x";
  set.x_label = "follower.depart [s]";
  set.energy.push_back({"", {{"slsqp", {1200, 1500}, {9534.5, 9079.9}}}, {1200, 1500}, {7964.4, 7964.4}});
  const char* old = std::getenv("PATH");
  const std::string saved = old ? old : "";
  ::setenv("PATH", "/nonexistent", 1);
  const PlotSummary s = write_plots(d.string(), set);
  ::setenv("PATH", saved.c_str(), 1);
  EXPECT_FALSE(s.gnuplot_ran);
  EXPECT_NE(s.message.find("gnuplot not found"), std::string::npos) << s.message;
  EXPECT_EQ(read(d / "energy.dat"),
            "# follower.depart [s], J1 + J2 [J/kg]; per panel one block per series, then one block of both trains "
            "alone (the lower bound)\n# slsqp\n1200 9534.5\n1500 9079.9\n\n\n# both trains alone\n"
            "1200 7964.4\n1500 7964.4\n\n\n");
  EXPECT_TRUE(fs::exists(d / "index.html"));
  EXPECT_NE(read(d / "plots.gp").find("set output \"energy.png\""), std::string::npos);
  EXPECT_NE(read(d / "plots.gp").find("set output \"energy.svg\""), std::string::npos);
}

TEST(CampaignSpec, EverySweepableParameterHasItsUnit) {
  // The scenario file's units (README, "Units"), listed here independently of the code.
  const std::map<std::string, std::string> unit = {{"depart", "s"}, {"journey_time", "s"}, {"power", "W/kg"},
                                                   {"brake", "m/s²"}, {"r0", "m/s²"}, {"r1", "1/s"},
                                                   {"r2", "1/m"}};
  for (const std::string& name : sweepable_parameters()) {
    const std::string key = name.substr(name.find('.') + 1);
    ASSERT_TRUE(unit.count(key)) << name;
    EXPECT_EQ(sweep_unit(name), unit.at(key)) << name;
    EXPECT_EQ(sweep_label(name), name + " [" + unit.at(key) + "]");
  }
  EXPECT_EQ(sweep_unit("leader.depart"), "");
  EXPECT_EQ(sweep_label("leader.depart"), "leader.depart");
}

// energy.dat as blocks: each block's comment line (without "# ") and its rows of numbers.
std::vector<std::pair<std::string, std::vector<std::vector<double>>>> dat_blocks(const std::string& text) {
  std::vector<std::pair<std::string, std::vector<std::vector<double>>>> blocks;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);  // the file's header
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (line.rfind("# ", 0) == 0) {
      blocks.push_back({line.substr(2), {}});
      continue;
    }
    std::istringstream cells(line);
    std::vector<double> row;
    for (double v; cells >> v;) row.push_back(v);
    if (!blocks.empty()) blocks.back().second.push_back(row);
  }
  return blocks;
}

const char* kTwoAxes = R"(name = "two"
strategies = ["slsqp", "cobyla"]
[limits]
max_evals = 300
[sweep.follower]
depart = [1200, 1500, 1800]
power = [2.5, 3]
)";

TEST(CampaignOutput, TwoSweptParametersGiveAPanelWithItsOwnBoundPerFixedValue) {
  const CampaignSpec spec = spec_of(kTwoAxes);
  const fs::path d = fresh_dir("two_axes");
  ASSERT_EQ(run(spec, d, 2).status, CampaignRunStatus::kAllOk);
  std::ostringstream warn;
  const auto records = load_records(d.string(), manifest_of(spec, {}), warn);
  ASSERT_EQ(records.size(), spec.jobs.size());

  // energy.dat: per value of follower.power a block per strategy and the bound of exactly those
  // jobs (both trains alone, from their records), against follower.depart.
  const auto blocks = dat_blocks(read(d / "plots" / "energy.dat"));
  ASSERT_EQ(blocks.size(), 2u * 3u);
  std::map<std::string, std::size_t> block_of;
  for (std::size_t i = 0; i < blocks.size(); ++i) block_of[blocks[i].first] = i;
  for (double power : {2.5, 3.0}) {
    const std::string panel = "follower.power = " + format_number(power) + " W/kg: ";
    ASSERT_TRUE(block_of.count(panel + "both trains alone")) << panel;
    const auto& bound = blocks[block_of.at(panel + "both trains alone")].second;
    ASSERT_EQ(bound.size(), 3u);
    for (const CampaignJob& job : spec.jobs) {
      if (job.parameters[1].value != power) continue;
      const JobRecord& r = records.at(job.id);
      const double depart = job.parameters[0].value;
      const auto at = [&](const std::vector<std::vector<double>>& rows) {
        for (const auto& row : rows) {
          if (row.at(0) == depart) return row.at(1);
        }
        return -1.0;
      };
      EXPECT_EQ(at(bound), r.unconstrained_energy) << job.id;
      ASSERT_TRUE(block_of.count(panel + job.strategy)) << panel << job.strategy;
      EXPECT_EQ(at(blocks[block_of.at(panel + job.strategy)].second), r.total_energy) << job.id;
    }
  }

  // plots.gp: two panels, each plotting its own bound first, without a key over the curves;
  // one key for both (the bound and the two strategies) in a strip of its own; the axis names
  // the unit.
  const std::string gp = read(d / "plots" / "plots.gp");
  EXPECT_NE(gp.find("set multiplot title"), std::string::npos);
  EXPECT_NE(gp.find("set xlabel \"follower.depart [s]\""), std::string::npos);
  const auto entries_of = [](const std::string& line) {
    std::size_t entries = 0;
    for (std::size_t at = line.find(" title "); at != std::string::npos; at = line.find(" title ", at + 1)) ++entries;
    return entries;
  };
  std::istringstream lines(gp);
  std::set<int> bounds_drawn;
  int energy_plots = 0, keys = 0;
  bool key_shown = true;
  for (std::string line; std::getline(lines, line);) {
    if (line == "unset key") key_shown = false;
    if (line.rfind("set key", 0) == 0) key_shown = true;
    if (line.rfind("plot NaN", 0) == 0) {
      ++keys;
      EXPECT_TRUE(key_shown);
      EXPECT_EQ(entries_of(line), 3u) << line;  // the bound and two strategies
    }
    if (line.rfind("plot \"energy.dat\"", 0) != 0) continue;
    ++energy_plots;
    EXPECT_FALSE(key_shown) << line;
    EXPECT_EQ(entries_of(line), 3u) << line;
    const int first = std::stoi(line.substr(line.find("index ") + 6));
    EXPECT_EQ(blocks.at(static_cast<std::size_t>(first)).first.find("both trains alone") != std::string::npos, true)
        << line;
    bounds_drawn.insert(first);
  }
  EXPECT_EQ(energy_plots, 2 * 2);  // two panels, PNG and SVG
  EXPECT_EQ(keys, 2);
  EXPECT_EQ(bounds_drawn.size(), 2u);

  // index.html links every figure drawn and every link resolves; each sweep point's row names
  // its best job (the lowest energy, the first in job order on a tie) and its energy.
  const std::string index = read(d / "plots" / "index.html");
  std::set<std::string> hrefs;
  for (std::size_t at = index.find("href=\""); at != std::string::npos; at = index.find("href=\"", at + 1)) {
    const std::size_t from = at + 6;
    hrefs.insert(index.substr(from, index.find('"', from) - from));
  }
  for (const std::string& h : hrefs) EXPECT_TRUE(fs::exists(d / "plots" / h)) << h;
  if (std::system("command -v gnuplot > /dev/null 2>&1") == 0) {
    int figures = 0;
    for (const auto& e : fs::directory_iterator(d / "plots")) {
      const std::string ext = e.path().extension().string();
      if (ext != ".png" && ext != ".svg") continue;
      ++figures;
      EXPECT_TRUE(hrefs.count(e.path().filename().string())) << e.path() << " is not in index.html";
    }
    EXPECT_EQ(figures, 2 * (2 + 2 * 6));  // energy, convergence; per point speed and time-distance
  }
  std::map<std::string, const JobRecord*> best_of;
  for (const CampaignJob& job : spec.jobs) {
    const std::string key = format_number(job.parameters[0].value) + "," + format_number(job.parameters[1].value);
    const JobRecord& r = records.at(job.id);
    if (!best_of.count(key) || r.total_energy < best_of[key]->total_energy) best_of[key] = &r;
  }
  ASSERT_EQ(best_of.size(), 6u);
  for (const auto& [key, r] : best_of) {
    EXPECT_NE(index.find("<td>" + r->id + "</td>"), std::string::npos) << key;
    EXPECT_NE(index.find("<td>" + format_number(r->total_energy) + "</td>"), std::string::npos) << key;
  }
  EXPECT_NE(index.find("<th>follower.depart [s]</th><th>follower.power [W/kg]</th>"), std::string::npos);

  // runs.csv: job_index (pandas keeps `index` for its own), in job order.
  const auto rows = csv_rows(read(d / "runs.csv"));
  EXPECT_EQ(rows[0][0], "job_index");
  EXPECT_EQ(column(rows[0], "index"), rows[0].size());
  for (std::size_t i = 1; i < rows.size(); ++i) EXPECT_EQ(rows[i][0], std::to_string(i - 1));

  // A record says what it ran without campaign.json.
  for (const CampaignJob& job : spec.jobs) {
    const nlohmann::json j = nlohmann::json::parse(read(record_path(d.string(), job.id)));
    EXPECT_EQ(j.at("scenario"), job.scenario_name);
    EXPECT_EQ(j.at("strategy"), job.strategy);
    EXPECT_EQ(j.at("starts"), job.starts);
    EXPECT_EQ(j.at("parameters").at("follower.depart"), job.parameters[0].value);
    EXPECT_EQ(j.at("parameters").at("follower.power"), job.parameters[1].value);
    EXPECT_EQ(j.at("limits").at("max_evals"), 300);
    EXPECT_EQ(j.at("limits").at("max_time"), spec.limits.max_time_s);
    EXPECT_EQ(j.at("limits").at("xtol_rel"), spec.limits.xtol_rel);
    const Scenario sc = parse_scenario(j.at("scenario_toml").get<std::string>(), job.id);
    EXPECT_EQ(sc.follower_depart_s, job.parameters[0].value);
    EXPECT_EQ(sc.follower.power_w_per_kg, job.parameters[1].value);
  }
}

TEST(Plots, TheIndexEscapesTextAndLinksEveryRunsFiles) {
  const fs::path d = fresh_dir("index_escape");
  PlotSet set;
  set.campaign_name = "a<b & \"c\"";
  set.parameter_labels = {"follower.depart [s]"};
  PlotRun run;
  run.file_stem = run.job_id = "j-1";
  run.scenario = "x<y>";
  run.strategy = "slsqp";
  run.parameters = {1200};
  run.total_energy = 9534.5;
  run.links = {{"record", "../jobs/j-1.json"}};
  set.runs.push_back(run);
  const char* old = std::getenv("PATH");
  const std::string saved = old ? old : "";
  ::setenv("PATH", "/nonexistent", 1);  // the index does not need gnuplot
  write_plots(d.string(), set);
  ::setenv("PATH", saved.c_str(), 1);
  const std::string index = read(d / "index.html");
  EXPECT_NE(index.find("<h1>Campaign a&lt;b &amp; &quot;c&quot;</h1>"), std::string::npos) << index;
  EXPECT_NE(index.find("<td>x&lt;y&gt;</td>"), std::string::npos) << index;
  EXPECT_EQ(index.find("x<y"), std::string::npos);
  EXPECT_NE(index.find("<th>follower.depart [s]</th>"), std::string::npos);
  EXPECT_NE(index.find("<td>1200</td>"), std::string::npos);
  EXPECT_NE(index.find("<td>9534.5</td>"), std::string::npos);
  for (const char* href : {"j-1-speed.png", "j-1-speed.svg", "j-1-time-distance.png", "j-1-time-distance.svg",
                           "j-1-profile.dat", "../jobs/j-1.json"}) {
    EXPECT_NE(index.find(std::string("href=\"") + href + "\""), std::string::npos) << href;
  }
}

// A real line's speed limit is drawn over the speed profiles and its gradient in a panel below
// (issue 14); a level line without limits keeps today's figure and writes no line data.
TEST(Plots, GradientAndSpeedLimitUnderTheSpeedProfile) {
  const fs::path d = fresh_dir("real_line_plot");
  PlotSet set;
  set.campaign_name = "real";
  PlotRun run;
  run.file_stem = run.job_id = "graded";
  run.title = "graded";
  run.signals_m = {0.0, 2000.0, 5000.0};
  run.gradients = {{0.0, 2.5}, {1500.0, -4.0}};
  run.speed_limits = {{0.0, 100.0 / 3.6}, {4000.0, 80.0 / 3.6}};
  run.leader_times_s = run.follower_times_s = {0.0, 100.0, 250.0};
  run.leader.x_m = run.follower.x_m = {0.0, 2500.0, 5000.0};
  run.leader.v_mps = run.follower.v_mps = {0.0, 25.0, 0.0};
  run.leader.t_s = run.follower.t_s = {0.0, 120.0, 250.0};
  run.leader.phase = run.follower.phase = {0, 0, 0};
  PlotRun level = run;
  level.file_stem = level.job_id = "level";
  level.gradients = {{0.0, 0.0}};
  level.speed_limits.clear();
  set.runs = {run, level};
  const PlotSummary summary = write_plots(d.string(), set, 1);
  // The line data: steps closed at the line's end, limits in km/h.
  EXPECT_EQ(read(d / "graded-line.dat"),
            "# x_km limit_kmh (block 0); x_km gradient_permille (block 1); piecewise constant from each row on\n"
            "0 100\n4 80\n5 80\n\n\n0 2.5\n1.5 -4\n5 -4\n\n\n");
  EXPECT_FALSE(fs::exists(d / "level-line.dat"));
  const std::string gp = read(d / "plots.gp");
  const std::string graded_block = gp.substr(gp.find("set output \"graded-speed.png\""));
  const std::string speed = graded_block.substr(0, graded_block.find("unset output"));
  EXPECT_NE(speed.find("\"graded-line.dat\" index 0 using 1:2 with steps"), std::string::npos) << speed;
  EXPECT_NE(speed.find("title \"speed limit\""), std::string::npos);
  EXPECT_NE(speed.find("set multiplot"), std::string::npos);
  EXPECT_NE(speed.find("\"graded-line.dat\" index 1 using 1:2 with steps"), std::string::npos);
  EXPECT_NE(speed.find("gradient [per mille]"), std::string::npos);
  const std::string level_block = gp.substr(gp.find("set output \"level-speed.png\""));
  const std::string level_speed = level_block.substr(0, level_block.find("unset output"));
  EXPECT_EQ(level_speed.find("multiplot"), std::string::npos) << level_speed;
  EXPECT_EQ(level_speed.find("line.dat"), std::string::npos);
  if (summary.gnuplot_ran) {  // gnuplot accepted the script: the figures exist
    EXPECT_GT(fs::file_size(d / "graded-speed.png"), 1000u);
    EXPECT_GT(fs::file_size(d / "graded-speed.svg"), 1000u);
  } else {
    EXPECT_NE(summary.message.find("not found"), std::string::npos) << summary.message;
  }
}

// A job whose trains have masses records their energies in kWh too (docs/real-lines.md).
TEST(CampaignRecords, EnergyKwhWhereTheTrainsHaveMasses) {
  CampaignJob job;
  job.id = "kwh-slsqp-0";
  job.scenario_name = "kwh";
  job.strategy = "slsqp";
  job.scenario_toml = "name = \"kwh\"\n[track]\nsignals = [0, 20000, 84000, 132000, 144000]\n"
                      "[leader]\nmass = 4e5\nrho = 0.06\npower = 3\nbrake = 0.3\nresistance = [6.75e-3, 0, 5e-5]\n"
                      "journey_time = 7200\n[follower]\nmass = 2.5e5\npower = 3\nbrake = 0.3\n"
                      "resistance = [6.75e-3, 0, 5e-5]\ndepart = 1200\njourney_time = 7200\n";
  CampaignLimits limits;
  limits.max_evals = 200;
  const JobRecord r = run_job(job, limits);
  ASSERT_TRUE(r.ok) << r.status << ": " << r.message;
  const nlohmann::json j = record_to_json(r);
  const double e1 = j.at("trains").at(0).at("energy").get<double>(), e2 = j.at("trains").at(1).at("energy").get<double>();
  EXPECT_CLOSE(j.at("trains").at(0).at("energy_kwh").get<double>(), e1 * 4e5 * 1.06 / 3.6e6, 1e-15);
  EXPECT_CLOSE(j.at("trains").at(1).at("energy_kwh").get<double>(), e2 * 2.5e5 / 3.6e6, 1e-15);
  EXPECT_CLOSE(j.at("total_energy_kwh").get<double>(), (e1 * 4e5 * 1.06 + e2 * 2.5e5) / 3.6e6, 1e-15);
  const JobRecord back = record_from_json(j);
  EXPECT_EQ(record_to_json(back).at("total_energy_kwh"), j.at("total_energy_kwh"));
  // Without masses: no kWh keys.
  JobRecord level = r;
  level.train_effective_mass_kg.assign(2, 0.0);
  EXPECT_EQ(record_to_json(level).dump().find("energy_kwh"), std::string::npos);

  // runs.csv carries the same total, and an empty cell for a job without masses.
  CampaignManifest m;
  m.jobs = {job};
  const std::map<std::string, JobRecord> with_mass = {{job.id, r}}, without = {{job.id, level}};
  const auto rows = csv_rows(runs_csv(m, with_mass));
  ASSERT_EQ(rows.size(), 2u);
  const std::size_t kwh = column(rows[0], "total_energy_kwh");
  ASSERT_LT(kwh, rows[0].size());
  EXPECT_CLOSE(std::stod(rows[1][kwh]), j.at("total_energy_kwh").get<double>(), 1e-15);
  EXPECT_EQ(csv_rows(runs_csv(m, without))[1][kwh], "");
}

TEST(CampaignRecords, LineProfilesRoundTripAndStayOutOfLevelRecords) {
  JobRecord r;
  r.id = "j";
  r.status = "converged";
  r.gradients = {{0.0, 2.5}, {1500.0, -4.0}};
  r.speed_limits = {{0.0, 25.0}};
  const nlohmann::json j = record_to_json(r);
  EXPECT_EQ(j.at("gradient"), nlohmann::json::parse("[[0.0, 2.5], [1500.0, -4.0]]"));
  const JobRecord back = record_from_json(j);
  EXPECT_EQ(back.gradients, r.gradients);
  EXPECT_EQ(back.speed_limits, r.speed_limits);
  JobRecord level;
  level.id = "k";
  EXPECT_FALSE(record_to_json(level).contains("gradient"));
  EXPECT_FALSE(record_to_json(level).contains("speed_limit_mps"));
}

TEST(Plots, PastNinePanelsTheEnergyFigureContinuesOnAnotherPage) {
  const fs::path d = fresh_dir("pages");
  PlotSet set;
  set.campaign_name = "pages";
  set.x_label = "follower.depart [s]";
  for (int k = 0; k < 10; ++k) {
    set.energy.push_back({"leader.power = " + std::to_string(k) + " W/kg", {{"slsqp", {1200, 1500}, {9534.5, 9079.9}}},
                          {1200, 1500}, {7964.4, 7964.4}});
  }
  const char* old = std::getenv("PATH");
  const std::string saved = old ? old : "";
  ::setenv("PATH", "/nonexistent", 1);
  write_plots(d.string(), set);
  ::setenv("PATH", saved.c_str(), 1);
  const std::string gp = read(d / "plots.gp");
  const auto count = [&](const std::string& what) {
    int n = 0;
    for (std::size_t at = gp.find(what); at != std::string::npos; at = gp.find(what, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("set output \"energy.png\""), 1);
  EXPECT_EQ(count("set output \"energy-2.png\""), 1);
  EXPECT_EQ(count("set output \"energy-3.png\""), 0);
  EXPECT_EQ(count("(1 of 2)"), 2);  // PNG and SVG
  EXPECT_EQ(count("plot \"energy.dat\""), 2 * 10);
  const std::string index = read(d / "index.html");
  for (const char* f : {"energy.png", "energy.svg", "energy-2.png", "energy-2.svg"}) {
    EXPECT_NE(index.find(std::string("href=\"") + f + "\""), std::string::npos) << f;
  }
}

#ifdef TTSEP_HAVE_LCM
TEST(CampaignLcm, StatusAfterEveryJobDecodesFromAFileLog) {
  const CampaignSpec spec = spec_of(kSweep);
  const fs::path d = fresh_dir("lcm");
  const std::string log_path = (d / "status.lcmlog").string();
  {
    LcmCampaignObserver lcm_observer("file://" + log_path + "?mode=w", "1/1", nullptr);
    ASSERT_TRUE(lcm_observer.good());
    CampaignRunOptions o;
    o.out_dir = (d / "out").string();
    o.threads = 2;
    std::ostringstream warn;
    run_campaign(spec, o, &lcm_observer, warn);
    // begin, one per job, outputs, plots, end
    EXPECT_EQ(lcm_observer.published(), static_cast<long long>(spec.jobs.size()) + 4);
  }
  std::vector<ttsep::campaign_t> msgs;
  lcm::LogFile log(log_path, "r");
  ASSERT_TRUE(log.good());
  for (const lcm::LogEvent* e = log.readNextEvent(); e; e = log.readNextEvent()) {
    ASSERT_EQ(e->channel, "TTSEP_CAMPAIGN");
    ttsep::campaign_t m;
    ASSERT_EQ(m.decode(e->data, 0, e->datalen), e->datalen);
    msgs.push_back(m);
  }
  const std::size_t jobs = spec.jobs.size();
  ASSERT_EQ(msgs.size(), jobs + 4);
  EXPECT_EQ(msgs.front().last_status, "begin");
  EXPECT_EQ(msgs.back().last_status, "end");
  // The phase: jobs until the last job, then the outputs and the plots (without an ETA), done.
  for (std::size_t i = 0; i <= jobs; ++i) EXPECT_EQ(msgs[i].phase, "jobs") << i;
  EXPECT_EQ(msgs[jobs + 1].phase, "outputs");
  EXPECT_EQ(msgs[jobs + 1].last_status, "outputs");
  EXPECT_TRUE(std::isnan(msgs[jobs + 1].eta_s));
  EXPECT_EQ(msgs[jobs + 2].phase, "plots");
  EXPECT_TRUE(std::isnan(msgs[jobs + 2].eta_s));
  // No plottable best before the first finished job (lcm-spy draws no point for NaN).
  EXPECT_FALSE(msgs.front().has_best);
  EXPECT_TRUE(std::isnan(msgs.front().best_total_energy));
  EXPECT_EQ(msgs.back().phase, "done");
  EXPECT_EQ(msgs.back().eta_s, 0.0);
  for (std::size_t i = 0; i < msgs.size(); ++i) {
    EXPECT_EQ(msgs[i].jobs_total, static_cast<int>(spec.jobs.size()));
    EXPECT_EQ(msgs[i].jobs_done, static_cast<int>(std::min(i, spec.jobs.size())));
    EXPECT_EQ(msgs[i].campaign, "t");
  }
  // The last best is the lowest energy among the records.
  std::ostringstream warn;
  double best = 1e300;
  std::string best_id;
  for (const auto& [id, r] : load_records((d / "out").string(), manifest_of(spec, {}), warn)) {
    if (r.ok && r.total_energy < best) {
      best = r.total_energy;
      best_id = id;
    }
  }
  EXPECT_TRUE(msgs.back().has_best);
  EXPECT_EQ(msgs.back().best_total_energy, best);
  EXPECT_EQ(msgs.back().best_job, best_id);
}
#endif


// ---------------------------------------------------------------------------------------------
// Faults (issue 11): spec errors, one writer per folder, merge, unwritable outputs

TEST(CampaignSpec, XtolRelZeroIsASpecError) {
  // It made every job a bad_input row (exit 1).
  EXPECT_NE(spec_error("[limits]\nxtol_rel = 0\n").find("limits.xtol_rel = 0: must be > 0"), std::string::npos);
}

TEST(CampaignSpec, ScenarioThatIsNotARegularFileIsASpecError) {
  const fs::path dir = fresh_dir("not_a_file");
  for (const std::string& name : {std::string("/dev/zero"), std::string(""), std::string("."), dir.string()}) {
    const std::string e = spec_error("scenarios = [\"" + name + "\"]\n");
    EXPECT_NE(e.find("spec.toml: scenarios[0] = "), std::string::npos) << e;
    EXPECT_NE(e.find(" is a "), std::string::npos) << e;
  }
}

TEST(CampaignRunner, SecondWriterOfAFolderIsRefusedAndToldWhoHoldsIt) {
  const CampaignSpec spec = spec_of("strategies = [\"slsqp\"]\n");
  const fs::path dir = fresh_dir("locked");
  {
    const OutputFolderLock holder(dir.string(), "--out", "the test");
    try {
      run(spec, dir, 1);
      ADD_FAILURE() << "a second writer ran";
    } catch (const CampaignOutputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("--out = '" + dir.string() + "' is being written by another ttsep (pid " +
                       std::to_string(::getpid()) + " on "),
                std::string::npos)
          << m;
      EXPECT_NE(m.find(": the test)"), std::string::npos) << m;
    }
    EXPECT_FALSE(fs::exists(dir / "campaign.json"));
    std::ostringstream warn;
    EXPECT_THROW(merge_campaigns((dir.parent_path() / "locked_merged").string(), {dir.string()}, warn),
                 CampaignOutputError);  // a shard still being written is not merged
  }
  EXPECT_EQ(run(spec, dir, 1).ran, 1);  // released with the holder
}

TEST(CampaignOutput, MergeIntoOneOfItsInputsIsRefusedAndAFailedMergeLeavesNothing) {
  const CampaignSpec spec = spec_of(kSweep);
  const fs::path a = fresh_dir("m_shard1"), b = fresh_dir("m_shard2");
  run(spec, a, 1, {1, 2});
  run(spec, b, 1, {2, 2});
  const std::string before = read(a / "campaign.json");
  std::ostringstream warn;
  try {
    merge_campaigns(a.string(), {a.string(), b.string()}, warn);
    ADD_FAILURE() << "merged into its own input";
  } catch (const CampaignSpecError& e) {
    EXPECT_NE(std::string(e.what()).find("is also one of the folders to merge"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read(a / "campaign.json"), before);  // the shard is untouched
  const fs::path out = a.parent_path() / "m_never";
  fs::remove_all(out);
  EXPECT_THROW(merge_campaigns(out.string(), {a.string()}, warn), CampaignSpecError);  // shard 2 missing
  EXPECT_FALSE(fs::exists(out));
  merge_campaigns(out.string(), {a.string(), b.string()}, warn);
  EXPECT_TRUE(fs::exists(out / "runs.csv"));
}

TEST(CampaignOutput, UnwritablePlotsAreAnOutputErrorNotAnInternalOne) {
  // On a full disk the plot writer's generic error made the campaign exit 3.
  const CampaignSpec spec = spec_of("strategies = [\"slsqp\"]\n");
  const fs::path dir = fresh_dir("plots_blocked");
  run(spec, dir, 1);
  const CampaignManifest m = manifest_of(spec, {});
  std::ostringstream warn;
  const auto records = load_records(dir.string(), m, warn);
  ASSERT_EQ(records.size(), 1u);
  CampaignOutputOptions one_gnuplot;
  one_gnuplot.threads = 1;
  fs::remove_all(dir / "plots");
  fs::create_directories(dir / "plots" / (spec.jobs[0].id + "-profile.dat"));  // a folder where a file goes
  EXPECT_THROW(write_campaign_outputs(dir.string(), m, records, warn, one_gnuplot), CampaignOutputError);
  fs::remove_all(dir / "plots");
  { std::ofstream(dir / "plots") << "a file where the folder goes"; }
  EXPECT_THROW(write_campaign_outputs(dir.string(), m, records, warn, one_gnuplot), CampaignOutputError);
}

}  // namespace
}  // namespace ttsep::app
