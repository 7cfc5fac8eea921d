#pragma once
// How progress leaves the optimiser: an observer interface. The search calls on_progress once
// per evaluation (from whichever worker thread ran it, so implementations must be thread-safe)
// and on_result once at the end. LCM publishing is one implementation (lcm_progress_sink.hpp),
// the terminal status line another (terminal_progress_sink.hpp), RecordingProgressSink (tests)
// a third; FanOutProgressSink feeds several.

#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "inner/speed_profile.hpp"

namespace ttsep::outer {

struct ProgressEvent {
  std::string run_id;
  std::string strategy;
  int start_index = 0;
  std::int64_t evaluation = 0;        // 1-based, counted over the whole run (all starts)
  std::int64_t start_evaluation = 0;  // 1-based, within this start
  std::string scenario;               // the scenario's name
  std::vector<double> s;              // s_0 .. s_{n+1} (two trains: the one pair's times)
  // k trains (fleet): names in running order, and pair p's (trains p, p+1) appointed times
  // s^p_0 .. s^p_{n+1}. For two trains pair_s = {s}.
  std::vector<std::string> train_names;
  std::vector<std::vector<double>> pair_s;
  bool feasible = false;
  double leader_energy = 0.0, follower_energy = 0.0, total_energy = 0.0;  // 0 unless feasible
  std::vector<double> train_energy;   // J_i per train, J/kg (empty unless feasible)
  double best_total_energy = 0.0;  // best feasible over the run so far (0 while there is none)
  bool has_best = false;
  bool new_best = false;           // this evaluation improved best_total_energy
  double violation_s = 0.0;        // > 0 when infeasible
  double elapsed_s = 0.0;          // since the run started
  std::int64_t timestamp_us = 0;   // wall clock, microseconds since the Unix epoch
};

struct ResultEvent {
  std::string run_id;
  std::string strategy;
  std::string status;   // to_string(SearchStatus)
  std::string message;
  std::string scenario;
  std::vector<double> s;
  std::vector<std::string> train_names;          // as in ProgressEvent
  std::vector<std::vector<double>> pair_s;
  bool feasible = false;
  double leader_energy = 0.0, follower_energy = 0.0, total_energy = 0.0;
  std::vector<double> train_energy;              // J/kg per train
  std::int64_t evaluations = 0;
  double wall_s = 0.0;
  double kkt_residual = 0.0;      // J/kg per s
  double kkt_residual_rel = 0.0;
  bool probe_ok = false;
  double probe_worst_change = 0.0;  // min over probes of J(probe) - J(result), J/kg
  SpeedProfile leader_profile, follower_profile;
  std::vector<SpeedProfile> train_profiles;      // per train, running order
  std::int64_t timestamp_us = 0;
};

class ProgressSink {
 public:
  virtual ~ProgressSink() = default;
  virtual void on_progress(const ProgressEvent& event) = 0;
  virtual void on_result(const ResultEvent& event) = 0;
};

class NullProgressSink final : public ProgressSink {
 public:
  void on_progress(const ProgressEvent&) override {}
  void on_result(const ResultEvent&) override {}
};

// Sends every event to each of several sinks (e.g. LCM and the terminal). Adds no locking: each
// sink is thread-safe on its own.
class FanOutProgressSink final : public ProgressSink {
 public:
  void add(ProgressSink* sink) {
    if (sink) sinks_.push_back(sink);
  }
  bool empty() const { return sinks_.empty(); }
  void on_progress(const ProgressEvent& event) override {
    for (ProgressSink* s : sinks_) s->on_progress(event);
  }
  void on_result(const ResultEvent& event) override {
    for (ProgressSink* s : sinks_) s->on_result(event);
  }

 private:
  std::vector<ProgressSink*> sinks_;
};

// Keeps every event in memory (tests).
class RecordingProgressSink final : public ProgressSink {
 public:
  void on_progress(const ProgressEvent& event) override {
    std::lock_guard<std::mutex> lock(mutex_);
    progress_.push_back(event);
  }
  void on_result(const ResultEvent& event) override {
    std::lock_guard<std::mutex> lock(mutex_);
    results_.push_back(event);
  }
  std::vector<ProgressEvent> progress() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return progress_;
  }
  std::vector<ResultEvent> results() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return results_;
  }

 private:
  mutable std::mutex mutex_;
  std::vector<ProgressEvent> progress_;
  std::vector<ResultEvent> results_;
};

}  // namespace ttsep::outer
