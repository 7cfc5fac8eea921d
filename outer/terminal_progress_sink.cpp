#include "outer/terminal_progress_sink.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

namespace ttsep::outer {

std::string TerminalProgressOptions::validate() const {
  const auto bad = [](const char* name, double v, const char* rule) {
    char text[160];
    std::snprintf(text, sizeof text, "%s = %g: %s", name, v, rule);
    return std::string(text);
  };
  if (!(after_s >= 0.0) || !std::isfinite(after_s)) return bad("after_s", after_s, "must be finite and >= 0");
  if (!(interval_s > 0.0) || !std::isfinite(interval_s)) {
    return bad("interval_s", interval_s, "must be finite and > 0");
  }
  if (!(refresh_s > 0.0) || !std::isfinite(refresh_s)) return bad("refresh_s", refresh_s, "must be finite and > 0");
  if (has_bound && !std::isfinite(bound_total_energy)) {
    return bad("bound_total_energy", bound_total_energy, "must be finite");
  }
  return {};
}

TerminalProgressSink::Clock TerminalProgressSink::steady_clock() {
  return [] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  };
}

TerminalProgressSink::TerminalProgressSink(TerminalProgressOptions options, std::ostream& out, Clock clock)
    : options_(std::move(options)), out_(out), clock_(std::move(clock)), start_s_(clock_()) {}

std::int64_t TerminalProgressSink::updates() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return updates_;
}

void TerminalProgressSink::show(std::int64_t evaluations, bool has_best, double best, double now_s,
                                const char* suffix) {
  char text[256];
  int n = std::snprintf(text, sizeof text, "%s: %lld evaluations, ", options_.label.c_str(),
                        static_cast<long long>(evaluations));
  const auto room = [&] { return sizeof text - static_cast<std::size_t>(n); };
  if (!has_best) {
    n += std::snprintf(text + n, room(), "no feasible point yet");
  } else {
    n += std::snprintf(text + n, room(), "best J = %.6f J/kg", best);
    if (options_.has_bound) {
      const double gap = best - options_.bound_total_energy;
      n += std::snprintf(text + n, room(), " (%+.6f J/kg, %+.4f %% over the trains alone)", gap,
                         100.0 * gap / std::abs(options_.bound_total_energy));
    }
  }
  std::snprintf(text + n, room(), ", %.1f s%s", now_s - start_s_, suffix);
  if (options_.tty) {
    out_ << '\r' << text << "\033[K" << std::flush;
  } else {
    out_ << text << '\n' << std::flush;
  }
  ++updates_;
  last_s_ = now_s;
}

void TerminalProgressSink::on_progress(const ProgressEvent& e) {
  std::lock_guard<std::mutex> lock(mutex_);
  const double now_s = clock_();
  if (now_s - start_s_ < options_.after_s) return;
  const double every_s = options_.tty ? options_.refresh_s : options_.interval_s;
  if (updates_ > 0 && now_s - last_s_ < every_s) return;
  show(e.evaluation, e.has_best, e.best_total_energy, now_s, "");
}

void TerminalProgressSink::on_result(const ResultEvent& e) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (updates_ == 0) return;  // a short run: nothing was shown, nothing to close
  show(e.evaluations, e.feasible, e.total_energy, clock_(), ", done");
  if (options_.tty) out_ << '\n' << std::flush;
}

}  // namespace ttsep::outer
