#include "app/campaign_lcm_observer.hpp"

#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <limits>
#include <mutex>
#include <ostream>

#include "ttsep/campaign_t.hpp"

namespace ttsep::app {

struct LcmCampaignObserver::Impl {
  std::unique_ptr<lcm::LCM> lcm;
  std::string shard, channel;
  std::mutex mutex;
  long long published = 0;

  void publish(const CampaignStatus& s, const std::string& last_job, const std::string& last_status) {
    std::lock_guard<std::mutex> lock(mutex);
    if (!lcm) return;
    ttsep::campaign_t m;
    m.utime = std::chrono::duration_cast<std::chrono::microseconds>(
                  std::chrono::system_clock::now().time_since_epoch())
                  .count();
    m.campaign = s.campaign;
    m.shard = shard;
    m.jobs_total = s.total;
    m.jobs_done = s.done;
    m.jobs_failed = s.failed;
    m.has_best = s.has_best;
    // NaN, not 0, while there is no best (and for an unknown ETA): lcm-spy plots no point for
    // NaN, whereas a 0 would drag every chart's scale down to zero.
    m.best_total_energy = s.has_best ? s.best_total_energy : std::numeric_limits<double>::quiet_NaN();
    m.best_job = s.best_job;
    m.last_job = last_job;
    m.last_status = last_status;
    m.elapsed_s = s.elapsed_s;
    m.eta_s = s.eta_s >= 0.0 ? s.eta_s : std::numeric_limits<double>::quiet_NaN();
    m.phase = to_string(s.phase);
    if (lcm->publish(channel, &m) == 0) ++published;
  }
};

LcmCampaignObserver::LcmCampaignObserver(const std::string& url, std::string shard, std::ostream* warn,
                                         std::string channel)
    : impl_(std::make_unique<Impl>()) {
  impl_->shard = std::move(shard);
  impl_->channel = std::move(channel);
  auto l = std::make_unique<lcm::LCM>(url);
  if (!l->good()) {
    if (warn) {
      *warn << "ttsep: not broadcasting campaign status: LCM could not be opened"
            << (url.empty() ? std::string(" (default URL)") : " at '" + url + "'") << "\n";
    }
    return;
  }
  impl_->lcm = std::move(l);
}

LcmCampaignObserver::~LcmCampaignObserver() = default;

bool LcmCampaignObserver::good() const { return impl_->lcm != nullptr; }

long long LcmCampaignObserver::published() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->published;
}

void LcmCampaignObserver::on_begin(const CampaignStatus& s) { impl_->publish(s, "", "begin"); }
void LcmCampaignObserver::on_job(const JobRecord& r, const CampaignStatus& s) { impl_->publish(s, r.id, r.status); }
void LcmCampaignObserver::on_phase(const CampaignStatus& s) { impl_->publish(s, "", to_string(s.phase)); }
void LcmCampaignObserver::on_end(const CampaignStatus& s) { impl_->publish(s, "", "end"); }

}  // namespace ttsep::app
