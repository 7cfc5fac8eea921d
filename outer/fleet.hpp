#pragma once
// A fleet: k >= 2 trains in running order on one track (docs/fleet.md). Train i departs x_0 at
// depart_s and arrives at x_n at depart_s + journey_s; none overtakes another. The two-train
// problem (TwoTrainLine, docs/theory.md §4) is the fleet {leader, follower}.

#include <optional>
#include <string>
#include <vector>

#include "inner/track.hpp"
#include "inner/train.hpp"

namespace ttsep::outer {

struct FleetTrain {
  std::string name;
  Train train;
  double depart_s = 0.0;
  double journey_s = 0.0;
  double arrive_s() const { return depart_s + journey_s; }
};

struct FleetLine {
  Track track;
  std::vector<FleetTrain> trains;  // running order
  // A given timetable: pair p's (trains p, p+1) appointed times s^p_0 .. s^p_{n+1}.
  std::optional<std::vector<std::vector<double>>> reference_pair_times_s;

  int n_sections() const { return track.n_sections(); }
  int n_trains() const { return static_cast<int>(trains.size()); }
  int n_pairs() const { return n_trains() >= 1 ? n_trains() - 1 : 0; }
};

}  // namespace ttsep::outer
