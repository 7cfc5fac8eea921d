#pragma once
// Samples of a train's optimal run along the track (x, v, t), from its phases and the closed-form
// phase integrals: power, coast and brake phases evenly in speed, holds evenly in distance.

#include "inner/strategy.hpp"
#include "inner/train.hpp"
#include "outer/progress_sink.hpp"

namespace ttsep::outer {

SpeedProfile sample_speed_profile(const Train& train, const Strategy& strategy,
                                  int samples_per_phase = 20);

}  // namespace ttsep::outer
