#pragma once
// A train as a scenario gives it (docs/real-lines.md, "Scenario keys"): each quantity either per
// unit effective mass m (1 + rho), as the seed's keys, or in absolute units (N, W) with the
// mass. to_model_train is the one place where such a train becomes the model's Train
// (inner/train.hpp, per unit effective mass); `ttsep import` fills a TrainInput from data and
// writes it with to_toml, so that the imported file is read back through the same conversion.

#include <array>
#include <optional>
#include <string>

#include "inner/train.hpp"

namespace ttsep::app {

struct TrainInput {
  std::optional<double> mass_kg;                 // mass
  std::optional<double> rho;                     // rho (rotating-mass allowance, a fraction)
  std::optional<double> power_w_per_kg;          // power (W/kg)
  std::optional<double> power_w;                 // power_w (W; needs mass)
  std::optional<double> brake_mps2;              // brake (m/s^2)
  std::optional<double> brake_n;                 // brake_n (N; needs mass)
  std::optional<std::array<double, 3>> resistance;  // resistance = [r0 m/s^2, r1 1/s, r2 1/m]
  std::optional<std::array<double, 3>> davis_n;  // davis_n = [A N, B N/(m/s), C N/(m/s)^2] (needs mass)
  std::optional<double> max_force_mps2;          // max_force (m/s^2)
  std::optional<double> max_force_n;             // max_force_n (N; needs mass)
  std::optional<double> max_speed_kmh;           // max_speed (km/h, as the track's speed limits)
};

// The model's train. Throws ScenarioError naming the field (prefix.key) and its value for a
// missing quantity, two keys for one quantity, absolute units without a mass, a value that is
// not finite or not positive, or one outside the supported ranges (README, "Supported
// ranges"), checked per unit effective mass. None of mass, rho, max_force, max_speed: the
// seed's per-unit-mass Train, bit for bit.
Train to_model_train(const TrainInput& input, const std::string& prefix);

// The keys of `input` that are set, one `key = value` line each, in the order of the struct,
// numbers in shortest round-trip form (so that to_model_train of the parsed text is exact).
std::string to_toml(const TrainInput& input);

}  // namespace ttsep::app
