#pragma once
// Samples of one train's run along the track (x, v, t), from its phases and the closed-form
// phase integrals: power, coast and brake phases evenly in speed, holds evenly in distance.
// Each phase's last sample is its exact end, so the profile ends at x_n and t_n.

#include <vector>

#include "inner/strategy.hpp"
#include "inner/train.hpp"

namespace ttsep {

struct SpeedProfile {
  std::vector<int> phase;  // index into Strategy::phases
  std::vector<double> x_m, v_mps, t_s;
};

// Empty for a strategy that is not optimal. Shared phase ends are sampled once.
SpeedProfile sample_speed_profile(const Train& train, const Strategy& strategy,
                                  int samples_per_phase = 20);

}  // namespace ttsep
