#include "inner/speed_profile.hpp"

#include <algorithm>

#include "inner/phase_integrals.hpp"

namespace ttsep {

SpeedProfile sample_speed_profile(const Train& train, const Strategy& strategy,
                                  int samples_per_phase) {
  SpeedProfile p;
  if (!strategy.ok()) return p;
  const int samples = std::max(samples_per_phase, 2);
  const PhaseIntegrals integrals(train);
  for (std::size_t k = 0; k < strategy.phases.size(); ++k) {
    const Phase& ph = strategy.phases[k];
    for (int i = 0; i < samples; ++i) {
      if (i == 0 && !p.x_m.empty()) continue;  // the previous phase ended here
      const double f = static_cast<double>(i) / (samples - 1);
      const double v = ph.v_start_mps + f * (ph.v_end_mps - ph.v_start_mps);
      double x = ph.x_start_m + f * (ph.x_end_m - ph.x_start_m);
      double t = ph.t_start_s + f * (ph.t_end_s - ph.t_start_s);
      const bool interior = i > 0 && i + 1 < samples;
      if (interior && ph.kind != PhaseKind::kHold && ph.v_start_mps != ph.v_end_mps) {
        ArcIntegrals a;
        switch (ph.kind) {
          case PhaseKind::kPower: a = integrals.power(ph.v_start_mps, v); break;
          case PhaseKind::kCoast: a = integrals.coast(ph.v_start_mps, v); break;
          case PhaseKind::kBrake: a = integrals.brake(ph.v_start_mps, v); break;
          case PhaseKind::kHold:
          case PhaseKind::kWait: break;
        }
        x = ph.x_start_m + a.distance_m;
        t = ph.t_start_s + a.time_s;
      }
      p.phase.push_back(static_cast<int>(k));
      p.x_m.push_back(x);
      p.v_mps.push_back(v);
      p.t_s.push_back(t);
    }
  }
  return p;
}

}  // namespace ttsep
