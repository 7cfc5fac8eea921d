#pragma once
// Campaign plots drawn by gnuplot (pngcairo and svg terminals): this module writes the data
// files and one gnuplot script into a folder and runs gnuplot there. Without gnuplot the data
// and the script are still written and a warning says how to draw them later.

#include <ostream>
#include <string>
#include <vector>

#include "inner/speed_profile.hpp"

namespace ttsep::app {

// One optimum as the plots need it.
struct PlotRun {
  std::string file_stem;   // output names: <stem>-speed.{png,svg}, <stem>-time-distance.{png,svg}
  std::string title;
  std::vector<double> signals_m;                         // x_0..x_n
  std::vector<double> leader_times_s, follower_times_s;  // at x_0..x_n
  SpeedProfile leader, follower;
};

// A curve of the energy against the swept parameter (one per strategy and fixed rest).
struct EnergySeries {
  std::string title;
  std::vector<double> x, total_energy, unconstrained_energy;  // unconstrained: NaN when unknown
};

// One job's best-so-far energy against its evaluation count.
struct ConvergenceCurve {
  std::string strategy;
  double reference_energy = 0.0;  // best final energy at the same sweep point (all strategies)
  std::vector<double> evaluations, best_energy;
};

struct PlotSet {
  std::string campaign_name;
  std::string x_label;  // the swept parameter; empty: no energy plot
  std::vector<EnergySeries> energy;
  std::vector<ConvergenceCurve> convergence;
  std::vector<PlotRun> runs;
};

struct PlotSummary {
  bool gnuplot_ran = false;
  std::string message;  // why not, or gnuplot's complaint
};

// Writes DIR/*.dat and DIR/plots.gp and draws them with up to `threads` gnuplot processes
// (0: all cores; the script's blocks are split between them). Throws std::runtime_error when DIR
// cannot be written; a missing or failing gnuplot is reported in the summary.
PlotSummary write_plots(const std::string& dir, const PlotSet& plots, int threads = 0);

}  // namespace ttsep::app
