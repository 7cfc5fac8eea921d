#include "inner/strategy.hpp"

#include <algorithm>
#include <sstream>

namespace ttsep {

const char* to_string(PhaseKind kind) {
  switch (kind) {
    case PhaseKind::kPower: return "power";
    case PhaseKind::kHold: return "hold";
    case PhaseKind::kCoast: return "coast";
    case PhaseKind::kBrake: return "brake";
    case PhaseKind::kWait: return "wait";
  }
  return "?";
}

const char* to_string(SolveStatus status) {
  switch (status) {
    case SolveStatus::kOptimal: return "optimal";
    case SolveStatus::kInfeasible: return "infeasible";
    case SolveStatus::kInvalidInput: return "invalid_input";
    case SolveStatus::kNotConverged: return "not_converged";
  }
  return "?";
}

int Strategy::blocks_without_hold() const {
  return static_cast<int>(
      std::count_if(blocks.begin(), blocks.end(), [](const Block& b) { return !b.has_hold; }));
}

std::string Strategy::short_report() const {
  std::ostringstream o;
  o << to_string(status);
  if (status == SolveStatus::kOptimal) {
    o.precision(10);
    o << ": energy " << energy << " J/kg, " << blocks.size() << " block(s), " << active.size()
      << " active window(s), " << newton_iterations << " Newton iterations";
  } else if (!message.empty()) {
    o << ": " << message;
  }
  return o.str();
}

namespace detail {

Strategy cleared_keeping_storage(Strategy&& old) {
  Strategy s;
  auto take = [](auto& to, auto& from) {
    to.swap(from);
    to.clear();
  };
  take(s.hold_speeds_mps, old.hold_speeds_mps);
  take(s.signal_speeds_mps, old.signal_speeds_mps);
  take(s.signal_times_s, old.signal_times_s);
  take(s.active, old.active);
  take(s.active_bound, old.active_bound);
  take(s.d_energy_d_earliest, old.d_energy_d_earliest);
  take(s.d_energy_d_latest, old.d_energy_d_latest);
  take(s.blocks, old.blocks);
  take(s.phases, old.phases);
  return s;
}

}  // namespace detail

}  // namespace ttsep
