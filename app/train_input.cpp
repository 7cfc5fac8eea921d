#include "app/train_input.hpp"

#include <cmath>

#include "app/scenario.hpp"

namespace ttsep::app {

namespace {

// The ranges ttsep supports (README, "Supported ranges"), per unit effective mass: seeded random
// scenarios across them are all solved; outside them the inner solver was seen to end
// not_converged (no resistance at rest, r0 = 0; power 1e300).
struct Range {
  double lo, hi;
  const char* unit;
};
constexpr Range kPowerRange{0.1, 100.0, "W/kg"};
constexpr Range kBrakeRange{0.01, 10.0, "m/s^2"};
constexpr Range kR0Range{1e-5, 0.1, "m/s^2"};
constexpr Range kR1Range{1e-6, 0.1, "1/s"};   // or 0
constexpr Range kR2Range{1e-7, 0.01, "1/m"};  // or 0
constexpr Range kForceRange{1e-3, 100.0, "m/s^2"};
constexpr Range kMassRange{1.0, 1e8, "kg"};
constexpr Range kRhoRange{0.0, 1.0, "(a fraction: 0.06 is 6 %)"};
constexpr Range kMaxSpeedRange{1.0, 1000.0, "km/h"};

[[noreturn]] void fail(const std::string& what) { throw ScenarioError(what); }

void require_positive(const std::string& field, double value) {
  if (!(std::isfinite(value) && value > 0.0)) fail(field + " = " + format_number(value) + ": must be finite and > 0");
}

void require_non_negative(const std::string& field, double value) {
  if (!(std::isfinite(value) && value >= 0.0)) fail(field + " = " + format_number(value) + ": must be finite and >= 0");
}

void require_in(const std::string& field, double value, const Range& range, bool zero_allowed = false) {
  if (zero_allowed && value == 0.0) return;
  if (!(value >= range.lo && value <= range.hi)) {
    fail(field + " = " + format_number(value) + ": outside the supported range [" + format_number(range.lo) + ", " +
         format_number(range.hi) + "] " + range.unit + (zero_allowed ? " (or 0)" : ""));
  }
}

// One quantity given per unit effective mass or in absolute units (which need the mass); which
// of the two keys gave it. Neither: nullopt, or an error when the quantity is required.
template <class T>
struct Given {
  T value;
  std::string field;  // prefix.key, for messages
  bool absolute;
};

template <class T>
std::optional<Given<T>> one_of(const std::string& prefix, const char* per_unit_key, const std::optional<T>& per_unit,
                               const char* absolute_key, const std::optional<T>& absolute, bool has_mass,
                               bool required) {
  const std::string pu = prefix + "." + per_unit_key, ab = prefix + "." + absolute_key;
  if (per_unit && absolute) {
    fail(pu + " and " + ab + " both given: use one (per unit effective mass, or absolute with " + prefix + ".mass)");
  }
  if (absolute && !has_mass) {
    fail(ab + " is in absolute units and needs " + prefix + ".mass (kg): give " + prefix + ".mass, or " + pu +
         " per unit effective mass");
  }
  if (per_unit) return Given<T>{*per_unit, pu, false};
  if (absolute) return Given<T>{*absolute, ab, true};
  if (required) fail("missing required key '" + pu + "' (or '" + ab + "' with " + prefix + ".mass)");
  return std::nullopt;
}

}  // namespace

Train to_model_train(const TrainInput& in, const std::string& prefix) {
  Train train;
  if (in.mass_kg) {
    require_positive(prefix + ".mass", *in.mass_kg);
    require_in(prefix + ".mass", *in.mass_kg, kMassRange);
    train.mass_kg = *in.mass_kg;
  }
  if (in.rho) {
    require_non_negative(prefix + ".rho", *in.rho);
    require_in(prefix + ".rho", *in.rho, kRhoRange);
    train.rotating_mass_factor = *in.rho;
  }
  const bool has_mass = train.mass_kg > 0.0;
  const double effective_kg = train.mass_kg * (1.0 + train.rotating_mass_factor);
  // Per unit effective mass, checked against its supported range; a message about an absolute
  // value shows it and what it is per unit.
  const auto per_unit = [&](const std::string& field, double value, bool absolute, const Range& range,
                            const char* unit, bool zero_allowed = false) {
    const double v = absolute ? value / effective_kg : value;
    if (!absolute || (zero_allowed && v == 0.0) || (v >= range.lo && v <= range.hi)) {
      require_in(field, v, range, zero_allowed);
      return v;
    }
    fail(field + " = " + format_number(value) + " " + unit + " is " + format_number(v) + " " + range.unit +
         " per unit effective mass (" + prefix + ".mass (1 + " + prefix + ".rho) = " + format_number(effective_kg) +
         " kg): outside the supported range [" + format_number(range.lo) + ", " + format_number(range.hi) + "] " +
         range.unit + (zero_allowed ? " (or 0)" : ""));
  };
  const auto scalar = [&](const Given<double>& g, const Range& range, const char* unit) {
    require_positive(g.field, g.value);
    return per_unit(g.field, g.value, g.absolute, range, unit);
  };

  train.power_w_per_kg =
      scalar(*one_of(prefix, "power", in.power_w_per_kg, "power_w", in.power_w, has_mass, true), kPowerRange, "W");
  train.brake_mps2 =
      scalar(*one_of(prefix, "brake", in.brake_mps2, "brake_n", in.brake_n, has_mass, true), kBrakeRange, "N");

  const Given<std::array<double, 3>> davis =
      *one_of(prefix, "resistance", in.resistance, "davis_n", in.davis_n, has_mass, true);
  const std::array<double, 3>& c = davis.value;
  for (std::size_t i = 0; i < 3; ++i) require_non_negative(davis.field + "[" + std::to_string(i) + "]", c[i]);
  if (!(c[1] + c[2] > 0.0)) {
    fail(davis.field + " = [" + format_number(c[0]) + ", " + format_number(c[1]) + ", " + format_number(c[2]) +
         "]: " + (davis.absolute ? "B + C" : "r1 + r2") + " must be > 0");
  }
  train.r0_mps2 = per_unit(davis.field + "[0]", c[0], davis.absolute, kR0Range, "N");
  train.r1_per_s = per_unit(davis.field + "[1]", c[1], davis.absolute, kR1Range, "N/(m/s)", true);
  train.r2_per_m = per_unit(davis.field + "[2]", c[2], davis.absolute, kR2Range, "N/(m/s)^2", true);

  if (const auto force = one_of(prefix, "max_force", in.max_force_mps2, "max_force_n", in.max_force_n, has_mass, false)) {
    train.force_limit_mps2 = scalar(*force, kForceRange, "N");
    // Below the resistance at rest the train cannot start, even on level track.
    if (!(train.force_limit_mps2 > train.r0_mps2)) {
      fail(force->field + " = " + format_number(force->value) + ": the traction force limit (" +
           format_number(train.force_limit_mps2) + " m/s^2 per unit effective mass) must exceed the resistance at rest (" +
           format_number(train.r0_mps2) + " m/s^2), or the train cannot start");
    }
  }
  if (in.max_speed_kmh) {
    require_positive(prefix + ".max_speed", *in.max_speed_kmh);
    require_in(prefix + ".max_speed", *in.max_speed_kmh, kMaxSpeedRange);
    train.max_speed_mps = *in.max_speed_kmh / 3.6;
  }
  // The inner library's own checks, as a backstop.
  if (const std::string msg = train.validate(prefix); !msg.empty()) fail(msg);
  return train;
}

std::string to_toml(const TrainInput& in) {
  std::string out;
  const auto line = [&](const char* key, const std::optional<double>& v) {
    if (v) out += std::string(key) + " = " + format_number(*v) + "\n";
  };
  const auto triple = [&](const char* key, const std::optional<std::array<double, 3>>& v) {
    if (v) {
      out += std::string(key) + " = [" + format_number((*v)[0]) + ", " + format_number((*v)[1]) + ", " +
             format_number((*v)[2]) + "]\n";
    }
  };
  line("mass", in.mass_kg);
  line("rho", in.rho);
  line("power", in.power_w_per_kg);
  line("power_w", in.power_w);
  line("brake", in.brake_mps2);
  line("brake_n", in.brake_n);
  triple("resistance", in.resistance);
  triple("davis_n", in.davis_n);
  line("max_force", in.max_force_mps2);
  line("max_force_n", in.max_force_n);
  line("max_speed", in.max_speed_kmh);
  return out;
}

}  // namespace ttsep::app
