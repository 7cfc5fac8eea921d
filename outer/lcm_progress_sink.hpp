#pragma once
// A ProgressSink that publishes over LCM: ttsep.progress_v2_t on the progress channel
// (rate-limited: at most rate_hz messages a second, plus every new best and the first evaluation
// of every run; or every N-th evaluation), and ttsep.result_v2_t on the result channel; k trains,
// per-train arrays. Events that carry only the two-train fields (no train_names, pair_s,
// train_energy, train_profiles) are published as the fleet of two they are. Energies of an
// infeasible evaluation are published as NaN, never as 0. If LCM cannot be opened it says so once
// (to the `warn` stream given) and drops everything: the optimisation runs on regardless.
// The version-1 types (progress_t, result_t) are no longer published (README, "Progress over LCM").
//
// No LCM type appears in this header.

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <mutex>
#include <string>

#include "outer/progress_sink.hpp"

namespace ttsep::outer {

struct LcmProgressOptions {
  std::string url;  // empty: LCM's default (UDP multicast); tests use memq:// or file://
  std::string progress_channel = "TTSEP_PROGRESS";
  std::string result_channel = "TTSEP_RESULT";
  double rate_hz = 20.0;  // steady progress rate when every_n == 0
  int every_n = 0;        // > 0: publish every N-th evaluation instead (1: all)
  bool publish_new_best = true;
  std::string scenario;   // the scenario's name, for events that do not carry one
  std::string validate() const;
};

struct LcmPublishStats {
  std::int64_t progress_seen = 0;
  std::int64_t progress_published = 0;
  std::int64_t results_published = 0;
  std::int64_t publish_failures = 0;
  double publish_s = 0.0;  // time spent encoding and publishing (the cost of broadcasting)
};

class LcmProgressSink final : public ProgressSink {
 public:
  // `warn` receives the one-line notice when LCM cannot be opened (may be null).
  explicit LcmProgressSink(LcmProgressOptions options, std::ostream* warn = nullptr);
  ~LcmProgressSink() override;
  LcmProgressSink(const LcmProgressSink&) = delete;
  LcmProgressSink& operator=(const LcmProgressSink&) = delete;

  bool good() const;  // LCM is open
  void on_progress(const ProgressEvent& event) override;
  void on_result(const ResultEvent& event) override;
  LcmPublishStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ttsep::outer
