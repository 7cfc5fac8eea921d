#include "outer/lcm_progress_sink.hpp"

#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <ostream>

#include "ttsep/progress_v2_t.hpp"
#include "ttsep/result_v2_t.hpp"

namespace ttsep::outer {

namespace {

constexpr double kNoEnergy = std::numeric_limits<double>::quiet_NaN();

// The k-train view of an event. A producer fills either the fleet fields or only the two-train
// ones (leader/follower, s); every array is brought to the sizes the message declares, since
// lcm-gen's encoder reads n_trains entries whatever the vector holds.
template <class Event>
std::size_t train_count(const Event& e, std::size_t profiles) {
  if (!e.train_names.empty()) return e.train_names.size();
  if (!e.train_energy.empty()) return e.train_energy.size();
  if (profiles > 0) return profiles;
  if (!e.pair_s.empty()) return e.pair_s.size() + 1;
  return 2;
}

std::vector<std::string> train_names(const std::vector<std::string>& names, std::size_t k) {
  std::vector<std::string> out = names;
  if (out.empty() && k == 2) out = {"leader", "follower"};
  for (std::size_t i = out.size(); i < k; ++i) out.push_back("train " + std::to_string(i + 1));
  out.resize(k);
  return out;
}

template <class Event>
std::vector<double> train_energies(const Event& e, std::size_t k) {
  std::vector<double> out;
  if (e.feasible) {
    out = e.train_energy;
    if (out.empty() && k == 2) out = {e.leader_energy, e.follower_energy};
  }
  out.resize(k, kNoEnergy);
  return out;
}

template <class Event>
std::vector<std::vector<double>> pair_times(const Event& e, std::int32_t* n_s) {
  std::vector<std::vector<double>> out = e.pair_s;
  if (out.empty() && !e.s.empty()) out = {e.s};
  std::size_t width = 0;
  for (const std::vector<double>& p : out) width = std::max(width, p.size());
  for (std::vector<double>& p : out) p.resize(width, kNoEnergy);
  *n_s = static_cast<std::int32_t>(width);
  return out;
}

}  // namespace

std::string LcmProgressOptions::validate() const {
  if (progress_channel.empty()) return "progress_channel must not be empty";
  if (result_channel.empty()) return "result_channel must not be empty";
  if (every_n < 0) return "every_n = " + std::to_string(every_n) + ": must be >= 0 (0: rate-limited)";
  if (every_n == 0 && !(rate_hz > 0.0 && std::isfinite(rate_hz))) {
    return "rate_hz must be finite and > 0";
  }
  return {};
}

struct LcmProgressSink::Impl {
  LcmProgressOptions options;
  std::unique_ptr<lcm::LCM> lcm;
  mutable std::mutex mutex;
  LcmPublishStats stats;
  bool have_last = false;
  std::chrono::steady_clock::time_point last_publish;
  // The run being published: a new run_id starts a new one (published at once, whatever the rate).
  bool have_run = false;
  std::string run_id;
  std::int64_t run_start_utime = 0;

  // Returns true when run_id begins a new run; its start is timestamp_us - elapsed_s.
  bool enter_run(const std::string& id, std::int64_t timestamp_us, double elapsed_s) {
    if (have_run && id == run_id) return false;
    have_run = true;
    run_id = id;
    run_start_utime = timestamp_us - static_cast<std::int64_t>(std::llround(elapsed_s * 1e6));
    return true;
  }
};

LcmProgressSink::LcmProgressSink(LcmProgressOptions options, std::ostream* warn)
    : impl_(std::make_unique<Impl>()) {
  impl_->options = std::move(options);
  if (std::string e = impl_->options.validate(); !e.empty()) {
    if (warn) *warn << "ttsep: not broadcasting progress over LCM: " << e << "\n";
    return;
  }
  auto l = std::make_unique<lcm::LCM>(impl_->options.url);
  if (!l->good()) {
    if (warn) {
      *warn << "ttsep: not broadcasting progress: LCM could not be opened"
            << (impl_->options.url.empty() ? std::string(" (default URL)")
                                           : " at '" + impl_->options.url + "'")
            << "\n";
    }
    return;
  }
  impl_->lcm = std::move(l);
}

LcmProgressSink::~LcmProgressSink() = default;

bool LcmProgressSink::good() const { return impl_->lcm != nullptr; }

LcmPublishStats LcmProgressSink::stats() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->stats;
}

void LcmProgressSink::on_progress(const ProgressEvent& e) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  ++impl_->stats.progress_seen;
  if (!impl_->lcm) return;
  const auto t0 = std::chrono::steady_clock::now();
  const LcmProgressOptions& o = impl_->options;
  const bool new_run = impl_->enter_run(e.run_id, e.timestamp_us, e.elapsed_s);
  bool publish = false;
  if (o.every_n > 0) {
    publish = e.evaluation % o.every_n == 0;
  } else {
    publish = new_run || !impl_->have_last ||
              std::chrono::duration<double>(t0 - impl_->last_publish).count() >= 1.0 / o.rate_hz;
  }
  if (o.publish_new_best && e.new_best) publish = true;
  if (!publish) return;

  const std::size_t k = train_count(e, 0);
  ttsep::progress_v2_t m;
  m.utime = e.timestamp_us;
  m.run_id = e.run_id;
  m.run_start_utime = impl_->run_start_utime;
  m.run_start = new_run;
  m.scenario = e.scenario.empty() ? o.scenario : e.scenario;
  m.strategy = e.strategy;
  m.start_index = e.start_index;
  m.evaluation = e.evaluation;
  m.start_evaluation = e.start_evaluation;
  m.elapsed_s = e.elapsed_s;
  m.feasible = e.feasible;
  m.total_energy = e.feasible ? e.total_energy : kNoEnergy;
  m.has_best = e.has_best;
  m.best_total_energy = e.has_best ? e.best_total_energy : kNoEnergy;
  m.new_best = e.new_best;
  m.violation_s = e.violation_s;
  m.n_trains = static_cast<std::int32_t>(k);
  m.train_energy = train_energies(e, k);
  m.train_names = train_names(e.train_names, k);
  m.s = pair_times(e, &m.n_s);
  m.n_pairs = static_cast<std::int32_t>(m.s.size());
  if (impl_->lcm->publish(o.progress_channel, &m) == 0) {
    ++impl_->stats.progress_published;
  } else {
    ++impl_->stats.publish_failures;
  }
  impl_->have_last = true;
  impl_->last_publish = t0;
  impl_->stats.publish_s +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void LcmProgressSink::on_result(const ResultEvent& e) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (!impl_->lcm) return;
  const auto t0 = std::chrono::steady_clock::now();
  impl_->enter_run(e.run_id, e.timestamp_us, e.wall_s);
  std::vector<const SpeedProfile*> profiles;
  for (const SpeedProfile& p : e.train_profiles) profiles.push_back(&p);
  if (profiles.empty() && !(e.leader_profile.x_m.empty() && e.follower_profile.x_m.empty()))
    profiles = {&e.leader_profile, &e.follower_profile};
  const std::size_t k = train_count(e, profiles.size());
  ttsep::result_v2_t m;
  m.utime = e.timestamp_us;
  m.run_id = e.run_id;
  m.run_start_utime = impl_->run_start_utime;
  m.scenario = e.scenario.empty() ? impl_->options.scenario : e.scenario;
  m.strategy = e.strategy;
  m.status = e.status;
  m.message = e.message;
  m.feasible = e.feasible;
  m.total_energy = e.feasible ? e.total_energy : kNoEnergy;
  m.evaluations = e.evaluations;
  m.wall_s = e.wall_s;
  m.kkt_residual = e.kkt_residual;
  m.kkt_residual_rel = e.kkt_residual_rel;
  m.probe_ok = e.probe_ok;
  m.probe_worst_change = e.probe_worst_change;
  m.n_trains = static_cast<std::int32_t>(k);
  m.s = pair_times(e, &m.n_s);
  m.n_pairs = static_cast<std::int32_t>(m.s.size());
  const std::vector<double> energy = train_energies(e, k);
  const std::vector<std::string> names = train_names(e.train_names, k);
  m.trains.resize(k);
  for (std::size_t i = 0; i < k; ++i) {
    ttsep::train_result_t& t = m.trains[i];
    t.name = names[i];
    t.energy = energy[i];
    if (i < profiles.size()) {
      const SpeedProfile& p = *profiles[i];
      t.x_m = p.x_m;
      t.v_mps = p.v_mps;
      t.t_s = p.t_s;
    }
    const std::size_t n = std::min({t.x_m.size(), t.v_mps.size(), t.t_s.size()});
    t.x_m.resize(n);
    t.v_mps.resize(n);
    t.t_s.resize(n);
    t.n_points = static_cast<std::int32_t>(n);
  }
  if (impl_->lcm->publish(impl_->options.result_channel, &m) == 0) {
    ++impl_->stats.results_published;
  } else {
    ++impl_->stats.publish_failures;
  }
  impl_->stats.publish_s +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace ttsep::outer
