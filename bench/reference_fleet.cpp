// Times the reference solver (reference/) on a fleet made from a two-train scenario: k trains
// alternating the scenario's leader and follower (running order leader, follower, leader, ...).
// Train i has its type's journey time less i %, and departs i * d + that 1 % of every train
// ahead of it (d: the scenario's follower departure), so that the arrivals keep the scenario's
// headway (its tight last sections stay feasible) while every train catches up with the one
// ahead on the way (reported: the separation rows with less than 1 ms of slack). For the fleet
// benchmark's "time against the reference" until `ttsep reference` reads fleet scenarios.
// Prints one JSON object:
//   build/bench/reference_fleet SCENARIO.toml TRAINS [POINTS_PER_KM]      (default mesh: 10 per km)

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "app/reference_command.hpp"
#include "app/scenario.hpp"
#include "reference/reference_problem.hpp"

int main(int argc, char** argv) {
  if (argc < 3 || argc > 4) {
    std::cerr << "usage: reference_fleet SCENARIO.toml TRAINS [POINTS_PER_KM]\n";
    return 2;
  }
  using namespace ttsep;
  try {
    const app::Scenario sc = app::load_scenario(argv[1]);
    const int k = std::atoi(argv[2]);
    if (k < 1 || k > 64) {
      std::cerr << "reference_fleet: TRAINS = '" << argv[2] << "': must be in 1..64\n";
      return 2;
    }
    const reference::ReferenceProblem two = app::reference_problem_of(sc);
    reference::ReferenceProblem fleet = two;
    fleet.trains.clear();
    double shift_s = 0.0;  // the time taken off the trains ahead
    for (int i = 0; i < k; ++i) {
      reference::ReferenceTrain t = two.trains[static_cast<std::size_t>(i % 2)];
      const double type_journey_s = t.arrive_s - t.depart_s;
      t.depart_s = i * sc.follower_depart_s + shift_s;
      t.arrive_s = i * sc.follower_depart_s + type_journey_s;
      shift_s += 0.01 * type_journey_s;
      t.name = (i % 2 == 0 ? "leader-type-" : "follower-type-") + std::to_string(i + 1);
      fleet.trains.push_back(t);
    }
    reference::ReferenceOptions o;
    if (argc == 4) o.points_per_km = std::atof(argv[3]);
    const reference::ReferenceSummary r = reference::solve_reference(fleet, o);
    nlohmann::json j;
    j["scenario"] = sc.name;
    j["trains"] = k;
    j["sections"] = sc.n_sections();
    j["points_per_km"] = o.points_per_km;
    j["status"] = reference::to_string(r.status);
    j["total_energy"] = r.ok() ? nlohmann::json(r.total_energy) : nlohmann::json(nullptr);
    j["iterations"] = r.iterations;
    j["wall_s"] = r.wall_s;
    j["n_variables"] = r.n_variables;
    j["n_constraints"] = r.n_constraints;
    j["message"] = r.message;
    int binding = 0;
    for (std::size_t i = 0; r.ok() && i + 1 < r.trains.size(); ++i)
      for (const reference::SeparationPair& p : fleet.separation)
        binding += r.trains[i + 1].clearance_s[p.follower_signal] - r.trains[i].clearance_s[p.leader_signal] < 1e-3;
    j["binding_separation_rows"] = binding;
    std::cout << j.dump() << "\n";
    return r.ok() ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "reference_fleet: " << e.what() << "\n";
    return 2;
  }
}
