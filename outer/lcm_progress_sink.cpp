#include "outer/lcm_progress_sink.hpp"

#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <cmath>
#include <ostream>

#include "ttsep/progress_t.hpp"
#include "ttsep/result_t.hpp"

namespace ttsep::outer {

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
  bool publish = false;
  if (o.every_n > 0) {
    publish = e.evaluation % o.every_n == 0;
  } else {
    publish = !impl_->have_last ||
              std::chrono::duration<double>(t0 - impl_->last_publish).count() >= 1.0 / o.rate_hz;
  }
  if (o.publish_new_best && e.new_best) publish = true;
  if (!publish) return;

  ttsep::progress_t m;
  m.utime = e.timestamp_us;
  m.run_id = e.run_id;
  m.strategy = e.strategy;
  m.start_index = e.start_index;
  m.evaluation = e.evaluation;
  m.start_evaluation = e.start_evaluation;
  m.n_s = static_cast<int32_t>(e.s.size());
  m.s = e.s;
  m.feasible = e.feasible;
  m.leader_energy = e.leader_energy;
  m.follower_energy = e.follower_energy;
  m.total_energy = e.total_energy;
  m.has_best = e.has_best;
  m.best_total_energy = e.best_total_energy;
  m.new_best = e.new_best;
  m.violation_s = e.violation_s;
  m.elapsed_s = e.elapsed_s;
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
  ttsep::result_t m;
  m.utime = e.timestamp_us;
  m.run_id = e.run_id;
  m.strategy = e.strategy;
  m.status = e.status;
  m.message = e.message;
  m.n_s = static_cast<int32_t>(e.s.size());
  m.s = e.s;
  m.feasible = e.feasible;
  m.leader_energy = e.leader_energy;
  m.follower_energy = e.follower_energy;
  m.total_energy = e.total_energy;
  m.evaluations = e.evaluations;
  m.wall_s = e.wall_s;
  m.kkt_residual = e.kkt_residual;
  m.kkt_residual_rel = e.kkt_residual_rel;
  m.probe_ok = e.probe_ok;
  m.probe_worst_change = e.probe_worst_change;
  m.n_leader = static_cast<int32_t>(e.leader_profile.x_m.size());
  m.leader_x_m = e.leader_profile.x_m;
  m.leader_v_mps = e.leader_profile.v_mps;
  m.leader_t_s = e.leader_profile.t_s;
  m.n_follower = static_cast<int32_t>(e.follower_profile.x_m.size());
  m.follower_x_m = e.follower_profile.x_m;
  m.follower_v_mps = e.follower_profile.v_mps;
  m.follower_t_s = e.follower_profile.t_s;
  if (impl_->lcm->publish(impl_->options.result_channel, &m) == 0) {
    ++impl_->stats.results_published;
  } else {
    ++impl_->stats.publish_failures;
  }
  impl_->stats.publish_s +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace ttsep::outer
