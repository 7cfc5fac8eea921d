#include "app/campaign_output.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

#include "app/output_lock.hpp"
#include "app/plots.hpp"
#include "app/scenario.hpp"

namespace ttsep::app {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json number_or_null(bool present, double v) {
  return present && std::isfinite(v) ? json(v) : json(nullptr);
}
double number_from(const json& j, const char* key) {
  const json& v = j.at(key);
  return v.is_null() ? std::numeric_limits<double>::quiet_NaN() : v.get<double>();
}

json profile_to_json(const SpeedProfile& p) {
  return {{"phase", p.phase}, {"x_m", p.x_m}, {"v_mps", p.v_mps}, {"t_s", p.t_s}};
}
SpeedProfile profile_from_json(const json& j) {
  SpeedProfile p;
  p.phase = j.at("phase").get<std::vector<int>>();
  p.x_m = j.at("x_m").get<std::vector<double>>();
  p.v_mps = j.at("v_mps").get<std::vector<double>>();
  p.t_s = j.at("t_s").get<std::vector<double>>();
  return p;
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += "\"\"";
    else if (c == '\n' || c == '\r') out += ' ';
    else out += c;
  }
  return out + "\"";
}

std::string csv_number(bool present, double v) {
  return present && std::isfinite(v) ? format_number(v) : std::string();
}

std::string param_text(const CampaignJob& job) {
  std::string out;
  for (const JobParameter& p : job.parameters) out += (out.empty() ? "" : ", ") + p.name + " = " + format_number(p.value);
  return out;
}

std::vector<const JobRecord*> shard_records(const CampaignManifest& manifest,
                                            const std::map<std::string, JobRecord>& records) {
  std::vector<const JobRecord*> out;
  for (const CampaignJob& job : manifest.jobs) {
    if (!manifest.shard.contains(job.index)) continue;
    if (auto it = records.find(job.id); it != records.end()) out.push_back(&it->second);
  }
  return out;
}

}  // namespace

void describe_job(JobRecord& r, const CampaignJob& job, const CampaignLimits& limits) {
  r.scenario = job.scenario_name;
  r.strategy = job.strategy;
  r.starts = job.starts;
  r.parameters = job.parameters;
  r.limits = limits;
  r.scenario_toml = job.scenario_toml;
}

namespace {
// The whole fleet's energy in kWh, only where every train has a mass (and the job an answer).
std::optional<double> total_energy_kwh(const JobRecord& r) {
  if (r.train_names.empty()) return std::nullopt;
  double total = 0.0;
  for (std::size_t i = 0; i < r.train_names.size(); ++i) {
    const double m_eff = i < r.train_effective_mass_kg.size() ? r.train_effective_mass_kg[i] : 0.0;
    if (!(m_eff > 0.0) || i >= r.train_energy.size()) return std::nullopt;
    total += r.train_energy[i] * m_eff / 3.6e6;
  }
  return total;
}
}  // namespace

json record_to_json(const JobRecord& r) {
  json conv = json::array();
  for (const auto& [e, best] : r.convergence) conv.push_back({e, best});
  json params = json::object();
  for (const JobParameter& p : r.parameters) params[p.name] = p.value;
  // Every train (a fleet's too): name, energy, times at the signals, sampled profile.
  json trains = json::array();
  for (std::size_t i = 0; i < r.train_names.size(); ++i) {
    json t = {{"name", r.train_names[i]},
              {"energy", number_or_null(i < r.train_energy.size(), i < r.train_energy.size() ? r.train_energy[i] : 0.0)},
              {"times", i < r.train_times_s.size() ? json(r.train_times_s[i]) : json::array()},
              {"profile", i < r.train_profiles.size() ? profile_to_json(r.train_profiles[i]) : json(nullptr)}};
    // The whole train's energy where its mass is given (records of per-unit trains unchanged).
    const double m_eff = i < r.train_effective_mass_kg.size() ? r.train_effective_mass_kg[i] : 0.0;
    if (m_eff > 0.0 && i < r.train_energy.size()) {
      t["effective_mass_kg"] = m_eff;
      t["energy_kwh"] = number_or_null(true, r.train_energy[i] * m_eff / 3.6e6);
    }
    trains.push_back(std::move(t));
  }
  json record = {{"id", r.id},
          {"scenario", r.scenario},
          {"strategy", r.strategy},
          {"starts", r.starts},
          {"parameters", params},
          {"limits", {{"max_evals", r.limits.max_evals}, {"max_time", r.limits.max_time_s}, {"xtol_rel", r.limits.xtol_rel}}},
          {"scenario_toml", r.scenario_toml},
          {"status", r.status},
          {"message", r.message},
          {"ok", r.ok},
          {"total_energy", number_or_null(r.ok, r.total_energy)},
          {"leader_energy", number_or_null(r.ok, r.leader_energy)},
          {"follower_energy", number_or_null(r.ok, r.follower_energy)},
          {"unconstrained_energy", number_or_null(r.has_unconstrained, r.unconstrained_energy)},
          {"evaluations", r.evaluations},
          {"wall_seconds", r.wall_s},
          {"certificate", r.certificate_computed
                              ? json{{"kkt_residual_rel", number_or_null(true, r.kkt_residual_rel)},
                                     {"probe_ok", r.probe_ok}}
                              : json(nullptr)},
          {"s", r.s},
          {"signals_m", r.signals_m},
          {"leader_times", r.leader_times_s},
          {"follower_times", r.follower_times_s},
          {"leader_profile", profile_to_json(r.leader_profile)},
          {"follower_profile", profile_to_json(r.follower_profile)},
          {"trains", trains},
          {"convergence", conv}};
  if (const auto kwh = total_energy_kwh(r)) record["total_energy_kwh"] = number_or_null(true, *kwh);
  // The line's profiles only where it has them: records of level lines stay as they were.
  if (!r.gradients.empty()) {
    json rows = json::array();
    for (const GradientChange& g : r.gradients) rows.push_back({g.start_m, g.permille});
    record["gradient"] = rows;
  }
  if (!r.speed_limits.empty()) {
    json rows = json::array();
    for (const SpeedLimitChange& l : r.speed_limits) rows.push_back({l.start_m, number_or_null(true, l.limit_mps)});
    record["speed_limit_mps"] = rows;
  }
  return record;
}

JobRecord record_from_json(const json& j) {
  try {
    JobRecord r;
    r.id = j.at("id").get<std::string>();
    // Records written before the job's description was added hold none of it; the manifest has it.
    r.scenario = j.value("scenario", std::string());
    r.strategy = j.value("strategy", std::string());
    r.starts = j.value("starts", 1);
    if (const auto p = j.find("parameters"); p != j.end()) {
      for (const auto& [name, value] : p->items()) r.parameters.push_back({name, value.get<double>()});
    }
    if (const auto l = j.find("limits"); l != j.end()) {
      r.limits.max_evals = l->at("max_evals").get<int>();
      r.limits.max_time_s = l->at("max_time").get<double>();
      r.limits.xtol_rel = l->at("xtol_rel").get<double>();
    }
    r.scenario_toml = j.value("scenario_toml", std::string());
    r.status = j.at("status").get<std::string>();
    r.message = j.at("message").get<std::string>();
    r.ok = j.at("ok").get<bool>();
    r.total_energy = number_from(j, "total_energy");
    r.leader_energy = number_from(j, "leader_energy");
    r.follower_energy = number_from(j, "follower_energy");
    r.has_unconstrained = !j.at("unconstrained_energy").is_null();
    r.unconstrained_energy = number_from(j, "unconstrained_energy");
    r.evaluations = j.at("evaluations").get<std::int64_t>();
    r.wall_s = j.at("wall_seconds").get<double>();
    const json& c = j.at("certificate");
    r.certificate_computed = !c.is_null();
    if (r.certificate_computed) {
      r.kkt_residual_rel = number_from(c, "kkt_residual_rel");
      r.probe_ok = c.at("probe_ok").get<bool>();
    }
    r.s = j.at("s").get<std::vector<double>>();
    r.signals_m = j.at("signals_m").get<std::vector<double>>();
    r.leader_times_s = j.at("leader_times").get<std::vector<double>>();
    r.follower_times_s = j.at("follower_times").get<std::vector<double>>();
    r.leader_profile = profile_from_json(j.at("leader_profile"));
    r.follower_profile = profile_from_json(j.at("follower_profile"));
    if (const auto t = j.find("trains"); t != j.end()) {  // records from before fleets have none
      for (const json& e : *t) {
        r.train_names.push_back(e.at("name").get<std::string>());
        r.train_energy.push_back(number_from(e, "energy"));
        r.train_times_s.push_back(e.at("times").get<std::vector<double>>());
        r.train_profiles.push_back(e.at("profile").is_null() ? SpeedProfile{} : profile_from_json(e.at("profile")));
        r.train_effective_mass_kg.push_back(e.value("effective_mass_kg", 0.0));
      }
    }
    for (const json& e : j.at("convergence")) r.convergence.emplace_back(e.at(0).get<std::int64_t>(), e.at(1).get<double>());
    if (const auto g = j.find("gradient"); g != j.end()) {
      for (const json& row : *g) r.gradients.push_back({row.at(0).get<double>(), row.at(1).get<double>()});
    }
    if (const auto l = j.find("speed_limit_mps"); l != j.end()) {
      for (const json& row : *l) {
        r.speed_limits.push_back({row.at(0).get<double>(), row.at(1).is_null() ? std::numeric_limits<double>::infinity()
                                                                              : row.at(1).get<double>()});
      }
    }
    return r;
  } catch (const json::exception& e) {
    throw std::runtime_error(std::string("malformed job record: ") + e.what());
  }
}

CampaignManifest manifest_of(const CampaignSpec& spec, ShardSpec shard) {
  CampaignManifest m;
  m.name = spec.name;
  m.spec_hash = spec.spec_hash;
  m.shard = shard;
  for (const SweepAxis& a : spec.sweeps) m.sweep_names.push_back(a.name);
  m.strategies = spec.strategies;
  for (CampaignJob job : spec.jobs) {
    job.point_key = stable_hash_hex(job.point_key);
    job.scenario_toml.clear();
    m.jobs.push_back(std::move(job));
  }
  return m;
}

json manifest_to_json(const CampaignManifest& m) {
  json jobs = json::array();
  for (const CampaignJob& job : m.jobs) {
    json params = json::array();
    for (const JobParameter& p : job.parameters) params.push_back({p.name, p.value});
    jobs.push_back({{"index", job.index},
                    {"id", job.id},
                    {"point", job.point_key},
                    {"scenario", job.scenario_name},
                    {"strategy", job.strategy},
                    {"starts", job.starts},
                    {"parameters", params},
                    {"error", job.error}});
  }
  return {{"campaign", m.name},
          {"spec_hash", m.spec_hash},
          {"shard", std::to_string(m.shard.index) + "/" + std::to_string(m.shard.count)},
          {"sweeps", m.sweep_names},
          {"strategies", m.strategies},
          {"jobs", jobs}};
}

CampaignManifest manifest_from_json(const json& j) {
  try {
    CampaignManifest m;
    m.name = j.at("campaign").get<std::string>();
    m.spec_hash = j.at("spec_hash").get<std::string>();
    m.shard = parse_shard(j.at("shard").get<std::string>());
    m.sweep_names = j.at("sweeps").get<std::vector<std::string>>();
    m.strategies = j.at("strategies").get<std::vector<std::string>>();
    for (const json& e : j.at("jobs")) {
      CampaignJob job;
      job.index = e.at("index").get<int>();
      job.id = e.at("id").get<std::string>();
      job.point_key = e.at("point").get<std::string>();
      job.scenario_name = e.at("scenario").get<std::string>();
      job.strategy = e.at("strategy").get<std::string>();
      job.starts = e.at("starts").get<int>();
      for (const json& p : e.at("parameters")) job.parameters.push_back({p.at(0).get<std::string>(), p.at(1).get<double>()});
      job.error = e.at("error").get<std::string>();
      m.jobs.push_back(std::move(job));
    }
    return m;
  } catch (const json::exception& e) {
    throw std::runtime_error(std::string("malformed campaign.json: ") + e.what());
  }
}

void write_file_atomically(const std::string& path, const std::string& text) {
  const fs::path target(path);
  std::string temp_name = target.filename().string();
  temp_name.insert(0, 1, '.');  // (not "." + name: GCC 12 -Wrestrict false positive)
  temp_name.append(".tmp");
  const fs::path temp = target.parent_path() / temp_name;
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw CampaignOutputError("cannot write " + temp.string() + ": " + std::strerror(errno));
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string why = std::strerror(errno);
      ::close(fd);
      throw CampaignOutputError("cannot write " + temp.string() + ": " + why);
    }
    done += static_cast<std::size_t>(n);
  }
  // The data must be on disk before the rename makes the file visible: after a crash a record
  // is either complete or absent.
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    throw CampaignOutputError("cannot write " + temp.string() + ": " + std::strerror(errno));
  }
  if (::rename(temp.c_str(), target.c_str()) != 0) {
    throw CampaignOutputError("cannot rename " + temp.string() + " to " + path + ": " + std::strerror(errno));
  }
}

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::string record_path(const std::string& dir, const std::string& id) {
  return (fs::path(dir) / "jobs" / (id + ".json")).string();
}

std::map<std::string, JobRecord> load_records(const std::string& dir, const CampaignManifest& manifest,
                                              std::ostream& warn) {
  std::map<std::string, int> index_of;
  for (const CampaignJob& job : manifest.jobs) index_of[job.id] = job.index;
  std::map<std::string, JobRecord> records;
  const fs::path jobs = fs::path(dir) / "jobs";
  if (!fs::is_directory(jobs)) return records;
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(jobs)) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  for (const fs::path& file : files) {
    const std::string name = file.filename().string();
    if (name.size() > 4 && name.compare(name.size() - 4, 4, ".tmp") == 0) {
      fs::remove(file);  // a write that was interrupted before its rename
      continue;
    }
    if (file.extension() != ".json") continue;
    try {
      JobRecord r = record_from_json(json::parse(read_text_file(file.string())));
      const auto it = index_of.find(r.id);
      if (it == index_of.end() || file.stem().string() != r.id) {
        warn << "ttsep: warning: " << file.string() << " is not a job of this campaign; ignored\n";
        continue;
      }
      r.index = it->second;  // a record holds no index: the same job may sit elsewhere in another spec
      records.emplace(r.id, std::move(r));
    } catch (const std::exception& e) {
      warn << "ttsep: warning: " << file.string() << ": " << e.what() << "; the job runs again\n";
    }
  }
  return records;
}

std::string runs_csv(const CampaignManifest& m, const std::map<std::string, JobRecord>& records) {
  std::ostringstream out;
  out << "job_index,id,scenario,strategy,starts";
  for (const std::string& name : m.sweep_names) out << "," << name;
  out << ",status,total_energy,leader_energy,follower_energy,unconstrained_energy,separation_cost,"
         "total_energy_kwh,evaluations,wall_s,kkt_residual_rel,probe_ok,message\n";
  for (const CampaignJob& job : m.jobs) {
    const auto it = records.find(job.id);
    if (it == records.end()) continue;
    const JobRecord& r = it->second;
    out << job.index << "," << csv_field(job.id) << "," << csv_field(job.scenario_name) << "," << job.strategy << ","
        << job.starts;
    for (const JobParameter& p : job.parameters) out << "," << format_number(p.value);
    const bool cost = r.ok && r.has_unconstrained;
    const std::optional<double> kwh = total_energy_kwh(r);
    out << "," << r.status << "," << csv_number(r.ok, r.total_energy) << "," << csv_number(r.ok, r.leader_energy)
        << "," << csv_number(r.ok, r.follower_energy) << "," << csv_number(r.has_unconstrained, r.unconstrained_energy)
        << "," << csv_number(cost, r.total_energy - r.unconstrained_energy) << ","
        << csv_number(r.ok && kwh.has_value(), kwh.value_or(0.0)) << "," << r.evaluations << ","
        << csv_number(true, r.wall_s) << "," << csv_number(r.certificate_computed, r.kkt_residual_rel) << ","
        // Every row true or false, so that a reader (pandas) gets a boolean column: false also
        // when no certificate was computed, which the empty kkt_residual_rel tells apart.
        << (r.certificate_computed && r.probe_ok ? "true" : "false") << "," << csv_field(r.message) << "\n";
  }
  return out.str();
}

const char* to_string(CampaignPhase phase) {
  switch (phase) {
    case CampaignPhase::kJobs: return "jobs";
    case CampaignPhase::kOutputs: return "outputs";
    case CampaignPhase::kPlots: return "plots";
    case CampaignPhase::kDone: return "done";
  }
  return "unknown";
}

std::string describe(CampaignPhase phase) {
  switch (phase) {
    case CampaignPhase::kJobs: return "running the jobs";
    case CampaignPhase::kOutputs: return "writing runs.csv, summary.json and profiles/";
    case CampaignPhase::kPlots: return "drawing the plots (gnuplot) into plots/";
    case CampaignPhase::kDone: return "done";
  }
  return "unknown";
}

void write_campaign_outputs(const std::string& dir, const CampaignManifest& m,
                            const std::map<std::string, JobRecord>& records, std::ostream& warn,
                            const CampaignOutputOptions& options) {
  if (options.on_phase) options.on_phase(CampaignPhase::kOutputs);
  const std::vector<const JobRecord*> mine = shard_records(m, records);
  std::map<std::string, const CampaignJob*> job_of;
  for (const CampaignJob& job : m.jobs) job_of[job.id] = &job;

  write_file_atomically((fs::path(dir) / "runs.csv").string(), runs_csv(m, records));

  // Per-job profiles.
  fs::create_directories(fs::path(dir) / "profiles");
  for (const JobRecord* r : mine) {
    if (!r->ok) continue;
    std::ostringstream csv;
    csv << "train,x_m,v_mps,t_s\n";
    // Every train by name (two trains from [leader]/[follower]: "leader", "follower").
    std::vector<std::pair<std::string, const SpeedProfile*>> trains;
    for (std::size_t i = 0; i < r->train_names.size() && i < r->train_profiles.size(); ++i) {
      trains.emplace_back(r->train_names[i], &r->train_profiles[i]);
    }
    if (trains.empty()) trains = {{"leader", &r->leader_profile}, {"follower", &r->follower_profile}};
    for (const auto& [name, p] : trains) {
      for (std::size_t i = 0; i < p->x_m.size(); ++i) {
        csv << name << "," << format_number(p->x_m[i]) << "," << format_number(p->v_mps[i]) << ","
            << format_number(p->t_s[i]) << "\n";
      }
    }
    write_file_atomically((fs::path(dir) / "profiles" / (r->id + ".csv")).string(), csv.str());
  }

  // Sweep points: the best usable job of each (lowest energy, then lowest index).
  struct Point {
    const CampaignJob* first = nullptr;
    const JobRecord* best = nullptr;
  };
  std::vector<std::string> point_order;
  std::map<std::string, Point> points;
  for (const JobRecord* r : mine) {
    const CampaignJob& job = *job_of.at(r->id);
    auto [it, inserted] = points.try_emplace(job.point_key);
    if (inserted) {
      point_order.push_back(job.point_key);
      it->second.first = &job;
    }
    if (r->ok && (!it->second.best || r->total_energy < it->second.best->total_energy)) it->second.best = r;
  }

  // summary.json
  int ok = 0, failed = 0;
  const JobRecord* best = nullptr;
  json failures = json::array();
  json strategies = json::object();
  for (const std::string& s : m.strategies) {
    strategies[s] = {{"jobs", 0}, {"ok", 0}, {"failed", 0}, {"evaluations", 0}, {"best_at_points", 0}};
  }
  for (const JobRecord* r : mine) {
    const CampaignJob& job = *job_of.at(r->id);
    json& st = strategies[job.strategy];
    st["jobs"] = st["jobs"].get<int>() + 1;
    st["evaluations"] = st["evaluations"].get<std::int64_t>() + r->evaluations;
    if (r->ok) {
      ++ok;
      st["ok"] = st["ok"].get<int>() + 1;
      if (!best || r->total_energy < best->total_energy) best = r;
    } else {
      ++failed;
      st["failed"] = st["failed"].get<int>() + 1;
      failures.push_back({{"id", r->id}, {"status", r->status}, {"message", r->message}});
    }
  }
  // A strategy is best at a point when it is within 1e-9 relative of the point's lowest energy
  // (the inner solver's accuracy): the last digits do not pick a winner.
  for (const JobRecord* r : mine) {
    const CampaignJob& job = *job_of.at(r->id);
    const JobRecord* b = points.at(job.point_key).best;
    if (r->ok && b && r->total_energy <= b->total_energy + 1e-9 * std::abs(b->total_energy)) {
      json& st = strategies[job.strategy];
      st["best_at_points"] = st["best_at_points"].get<int>() + 1;
    }
  }
  json point_list = json::array();
  for (const std::string& key : point_order) {
    const Point& p = points.at(key);
    json params = json::object();
    for (const JobParameter& jp : p.first->parameters) params[jp.name] = jp.value;
    json e = {{"scenario", p.first->scenario_name}, {"starts", p.first->starts}, {"parameters", params}};
    if (p.best) {
      const std::string& s = job_of.at(p.best->id)->strategy;
      e["best_job"] = p.best->id;
      e["best_strategy"] = s;
      e["total_energy"] = p.best->total_energy;
      e["separation_cost"] = number_or_null(p.best->has_unconstrained, p.best->total_energy - p.best->unconstrained_energy);
    } else {
      e["best_job"] = nullptr;
    }
    point_list.push_back(e);
  }
  int in_shard = 0;
  for (const CampaignJob& job : m.jobs) in_shard += m.shard.contains(job.index) ? 1 : 0;
  json summary = {{"campaign", m.name},
                  {"spec_hash", m.spec_hash},
                  {"shard", std::to_string(m.shard.index) + "/" + std::to_string(m.shard.count)},
                  {"jobs", in_shard},
                  {"finished", static_cast<int>(mine.size())},
                  {"ok", ok},
                  {"failed", failed},
                  {"best", best ? json{{"id", best->id}, {"total_energy", best->total_energy}} : json(nullptr)},
                  {"strategies", strategies},
                  {"points", point_list},
                  {"failures", failures}};
  write_file_atomically((fs::path(dir) / "summary.json").string(), summary.dump(2) + "\n");

  if (!options.plots) {
    fs::remove_all(fs::path(dir) / "plots");  // plots of earlier records would not match the data
    return;
  }
  if (options.on_phase) options.on_phase(CampaignPhase::kPlots);
  PlotSet plots;
  plots.campaign_name = m.name;
  for (const std::string& name : m.sweep_names) plots.parameter_labels.push_back(sweep_label(name));
  int x_axis = -1;
  {
    std::vector<std::set<double>> distinct(m.sweep_names.size());
    for (const CampaignJob& job : m.jobs) {
      for (std::size_t a = 0; a < job.parameters.size() && a < distinct.size(); ++a) distinct[a].insert(job.parameters[a].value);
    }
    for (std::size_t a = 0; a < distinct.size(); ++a) {
      if (distinct[a].size() > 1 && (x_axis < 0 || distinct[a].size() > distinct[static_cast<std::size_t>(x_axis)].size())) {
        x_axis = static_cast<int>(a);
      }
    }
  }
  if (x_axis >= 0) {
    const std::size_t xa = static_cast<std::size_t>(x_axis);
    plots.x_label = sweep_label(m.sweep_names[xa]);
    std::set<std::string> scenarios;
    std::set<int> starts;
    for (const CampaignJob& j : m.jobs) {
      scenarios.insert(j.scenario_name);
      starts.insert(j.starts);
    }
    // A panel per combination of the fixed values (scenario, other parameters): its jobs share
    // the trains-alone bound. Within it a series per strategy (and start count).
    struct Builder {
      EnergyPanel panel;
      std::map<std::string, std::size_t> series_of;
      std::map<double, double> bound;
    };
    std::vector<std::string> panel_order;
    std::map<std::string, Builder> panels;
    for (const JobRecord* r : mine) {
      if (!r->ok) continue;
      const CampaignJob& job = *job_of.at(r->id);
      std::string panel_title = scenarios.size() > 1 ? job.scenario_name : "";
      for (std::size_t a = 0; a < job.parameters.size(); ++a) {
        if (a == xa) continue;
        const std::string unit = sweep_unit(job.parameters[a].name);
        panel_title += (panel_title.empty() ? "" : ", ") + job.parameters[a].name + " = " +
                       format_number(job.parameters[a].value) + (unit.empty() ? "" : " " + unit);
      }
      const std::string series_title = job.strategy + (starts.size() > 1 ? " starts=" + std::to_string(job.starts) : "");
      auto [pit, new_panel] = panels.try_emplace(panel_title);
      Builder& b = pit->second;
      if (new_panel) {
        panel_order.push_back(panel_title);
        b.panel.title = panel_title;
      }
      auto [sit, new_series] = b.series_of.try_emplace(series_title, b.panel.series.size());
      if (new_series) b.panel.series.push_back({series_title, {}, {}});
      EnergySeries& s = b.panel.series[sit->second];
      s.x.push_back(job.parameters[xa].value);
      s.total_energy.push_back(r->total_energy);
      if (r->has_unconstrained) b.bound.emplace(job.parameters[xa].value, r->unconstrained_energy);
    }
    for (const std::string& t : panel_order) {
      Builder& b = panels.at(t);
      for (EnergySeries& s : b.panel.series) {
        std::vector<std::size_t> order(s.x.size());
        for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
        std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t k) { return s.x[i] < s.x[k]; });
        EnergySeries sorted{s.title, {}, {}};
        for (std::size_t i : order) {
          sorted.x.push_back(s.x[i]);
          sorted.total_energy.push_back(s.total_energy[i]);
        }
        s = std::move(sorted);
      }
      for (const auto& [x, e] : b.bound) {
        b.panel.bound_x.push_back(x);
        b.panel.bound_energy.push_back(e);
      }
      plots.energy.push_back(std::move(b.panel));
    }
  }
  for (const JobRecord* r : mine) {
    if (!r->ok || r->convergence.empty()) continue;
    const CampaignJob& job = *job_of.at(r->id);
    ConvergenceCurve c;
    c.strategy = job.strategy;
    c.reference_energy = points.at(job.point_key).best->total_energy;
    for (const auto& [e, b] : r->convergence) {
      c.evaluations.push_back(static_cast<double>(e));
      c.best_energy.push_back(b);
    }
    // Carry the final best to the last evaluation so each step curve ends where its job did.
    c.evaluations.push_back(static_cast<double>(r->evaluations));
    c.best_energy.push_back(r->convergence.back().second);
    plots.convergence.push_back(std::move(c));
  }
  for (const std::string& key : point_order) {
    const Point& p = points.at(key);
    if (!p.best) continue;
    const CampaignJob& job = *job_of.at(p.best->id);
    PlotRun run;
    run.file_stem = p.best->id;
    run.job_id = p.best->id;
    run.scenario = job.scenario_name;
    run.strategy = job.strategy;
    for (const JobParameter& jp : job.parameters) run.parameters.push_back(jp.value);
    run.total_energy = p.best->total_energy;
    run.links = {{"record", "../jobs/" + p.best->id + ".json"}, {"profile CSV", "../profiles/" + p.best->id + ".csv"}};
    run.title = job.scenario_name + (job.parameters.empty() ? "" : ", " + param_text(job)) + ", " + job.strategy +
                (p.best->train_names.size() > 2 ? ", J = " : ", J1 + J2 = ") + format_number(std::round(p.best->total_energy * 1000.0) / 1000.0) + " J/kg";
    run.signals_m = p.best->signals_m;
    run.gradients = p.best->gradients;
    run.speed_limits = p.best->speed_limits;
    run.leader_times_s = p.best->leader_times_s;
    run.follower_times_s = p.best->follower_times_s;
    run.leader = p.best->leader_profile;
    run.follower = p.best->follower_profile;
    if (p.best->train_names.size() != 2) {  // a fleet: every train (two trains keep the fields above)
      for (std::size_t i = 0; i < p.best->train_names.size(); ++i) {
        run.trains.push_back({p.best->train_names[i], i < p.best->train_times_s.size() ? p.best->train_times_s[i] : std::vector<double>{},
                              i < p.best->train_profiles.size() ? p.best->train_profiles[i] : SpeedProfile{}});
      }
    }
    plots.runs.push_back(std::move(run));
  }
  PlotSummary ps;
  try {
    ps = write_plots((fs::path(dir) / "plots").string(), plots, options.threads);
  } catch (const fs::filesystem_error& e) {
    throw CampaignOutputError(std::string("cannot write the plots: ") + e.what());
  } catch (const std::runtime_error& e) {
    // write_plots throws only when its folder cannot be written (plots.hpp).
    throw CampaignOutputError(e.what());
  }
  if (!ps.gnuplot_ran) warn << "ttsep: warning: plots not drawn: " << ps.message << "\n";
}

namespace {

// Merging into one of the inputs would turn that shard into the merged result.
void require_not_an_input(const std::string& out_dir, const std::vector<std::string>& dirs) {
  std::error_code ec;
  if (!fs::exists(out_dir, ec)) return;
  for (const std::string& dir : dirs) {
    if (fs::equivalent(out_dir, dir, ec)) {
      throw CampaignSpecError("merge: OUT = '" + out_dir + "' is also one of the folders to merge ('" + dir +
                              "'); write the merged campaign into another folder");
    }
  }
}

}  // namespace

void merge_campaigns(const std::string& out_dir, const std::vector<std::string>& dirs, std::ostream& warn,
                     const CampaignOutputOptions& options) {
  if (dirs.empty()) throw CampaignSpecError("merge: no shard folders given");
  require_not_an_input(out_dir, dirs);
  std::optional<CampaignManifest> first;
  std::string first_dir;
  std::map<std::string, JobRecord> all;
  std::map<std::string, std::string> text_of, dir_of;
  std::set<int> shard_counts;
  std::map<int, std::string> dir_of_shard;  // shard index -> folder
  for (const std::string& dir : dirs) {
    require_not_being_written(dir, "merge: folder");
    const std::string mpath = (fs::path(dir) / "campaign.json").string();
    CampaignManifest m;
    try {
      m = manifest_from_json(json::parse(read_text_file(mpath)));
    } catch (const std::exception& e) {
      throw CampaignSpecError("merge: " + mpath + ": " + e.what());
    }
    if (!first) {
      first = m;
      first_dir = dir;
    } else if (m.spec_hash != first->spec_hash) {
      throw CampaignSpecError("merge: " + dir + " holds campaign '" + m.name + "' with spec hash " + m.spec_hash +
                              ", but " + first_dir + " holds '" + first->name + "' with spec hash " +
                              first->spec_hash + ": not shards of the same spec");
    }
    shard_counts.insert(m.shard.count);
    dir_of_shard[m.shard.index] = dir;
    for (auto& [id, r] : load_records(dir, m, warn)) {
      if (auto it = dir_of.find(id); it != dir_of.end()) {
        throw CampaignSpecError("merge: job " + id + " is in both " + it->second + " and " + dir);
      }
      dir_of[id] = dir;
      text_of[id] = read_text_file(record_path(dir, id));
      all.emplace(id, std::move(r));
    }
  }
  CampaignManifest m = *first;
  m.shard = ShardSpec{};
  std::vector<std::string> missing;
  std::map<int, int> missing_of_shard, jobs_of_shard;  // by shard index, when all folders share N
  const int n = shard_counts.size() == 1 ? *shard_counts.begin() : 0;
  for (const CampaignJob& job : m.jobs) {
    if (n > 1) ++jobs_of_shard[job.index % n + 1];
    if (all.count(job.id)) continue;
    missing.push_back(job.id);
    if (n > 1) ++missing_of_shard[job.index % n + 1];
  }
  if (!missing.empty()) {
    std::string list;
    for (std::size_t i = 0; i < missing.size() && i < 5; ++i) list += (i ? ", " : "") + missing[i];
    std::string which;
    for (const auto& [index, count] : missing_of_shard) {
      const std::string shard = "shard " + std::to_string(index) + "/" + std::to_string(n);
      const auto given = dir_of_shard.find(index);
      which += (which.empty() ? "" : "; ") +
               (given == dir_of_shard.end()
                    ? shard + " is not among the folders given"
                    : shard + " in " + given->second + " is unfinished (" + std::to_string(count) + " of its " +
                          std::to_string(jobs_of_shard[index]) + " jobs missing)");
    }
    throw CampaignSpecError("merge: " + std::to_string(missing.size()) + " of " + std::to_string(m.jobs.size()) +
                            " jobs have no result in the folders given (" + list + (missing.size() > 5 ? ", ..." : "") +
                            "): " + (which.empty() ? "a shard is missing or unfinished" : which));
  }
  // Everything is checked; only now is OUT created, and removed again if writing it fails.
  std::error_code ec;
  const bool existed = fs::exists(out_dir, ec);
  try {
    fs::create_directories(out_dir, ec);
    if (ec || !fs::is_directory(out_dir)) {
      throw CampaignOutputError("merge OUT = '" + out_dir + "': cannot create the folder" +
                                (ec ? ": " + ec.message() : std::string(": not a folder")));
    }
    const OutputFolderLock lock(out_dir, "merge OUT", "ttsep merge of campaign '" + m.name + "'");
    fs::create_directories(fs::path(out_dir) / "jobs");
    write_file_atomically((fs::path(out_dir) / "campaign.json").string(), manifest_to_json(m).dump(2) + "\n");
    for (const auto& [id, text] : text_of) write_file_atomically(record_path(out_dir, id), text);
    write_campaign_outputs(out_dir, m, all, warn, options);
  } catch (...) {
    if (!existed) fs::remove_all(out_dir, ec);
    throw;
  }
}

}  // namespace ttsep::app
