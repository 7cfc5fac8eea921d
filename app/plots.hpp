#pragma once
// Campaign plots drawn by gnuplot (pngcairo and svg terminals): this module writes the data
// files and one gnuplot script into a folder and runs gnuplot there. Without gnuplot the data
// and the script are still written and a warning says how to draw them later.

#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "inner/speed_profile.hpp"
#include "inner/track.hpp"

namespace ttsep::app {

// One optimum as the plots need it.
struct PlotRun {
  std::string file_stem;   // output names: <stem>-speed.{png,svg}, <stem>-time-distance.{png,svg}
  std::string title;
  // For index.html: the job and its sweep point (parameters match PlotSet::parameter_labels).
  std::string job_id, scenario, strategy;
  std::vector<double> parameters;
  double total_energy = 0.0;  // J/kg
  std::vector<std::pair<std::string, std::string>> links;  // further files of the job: text, relative URL
  std::vector<double> signals_m;                         // x_0..x_n
  // The line's profiles (inner/track.hpp), drawn under the speed profiles where given: the
  // speed limit as a ceiling on the speed axis, the gradient in a panel below.
  std::vector<GradientChange> gradients;
  std::vector<SpeedLimitChange> speed_limits;
  std::vector<double> leader_times_s, follower_times_s;  // at x_0..x_n
  SpeedProfile leader, follower;
  // A fleet: every train in running order (when empty, the two trains above).
  struct Train {
    std::string name;
    std::vector<double> times_s;  // at x_0..x_n
    SpeedProfile profile;
  };
  std::vector<Train> trains;
};

// A curve of the energy against the swept parameter: one strategy (and start count).
struct EnergySeries {
  std::string title;
  std::vector<double> x, total_energy;
};

// The jobs that differ only in strategy, start count and the swept parameter: their curves and
// their common lower bound, both trains alone (it does not depend on the strategy).
struct EnergyPanel {
  std::string title;  // the values held fixed ("" when there is one panel)
  std::vector<EnergySeries> series;
  std::vector<double> bound_x, bound_energy;  // sorted by x
};

// One job's best-so-far energy against its evaluation count.
struct ConvergenceCurve {
  std::string strategy;
  double reference_energy = 0.0;  // best final energy at the same sweep point (all strategies)
  std::vector<double> evaluations, best_energy;
};

struct PlotSet {
  std::string campaign_name;
  std::string x_label;  // the swept parameter with its unit; empty: no energy plot
  std::vector<EnergyPanel> energy;  // more than one: a grid of panels, at most 9 per figure
  std::vector<ConvergenceCurve> convergence;
  std::vector<std::string> parameter_labels;  // of PlotRun::parameters, with units
  std::vector<PlotRun> runs;
};

struct PlotSummary {
  bool gnuplot_ran = false;
  std::string message;  // why not, or gnuplot's complaint
};

// Writes DIR/*.dat, DIR/plots.gp and DIR/index.html (every figure, and a table of the runs with
// their sweep point, job, strategy and energy, linking their files) and draws them with up to
// `threads` gnuplot processes (0: all cores; the script's blocks are split between them). Throws std::runtime_error when DIR
// cannot be written; a missing or failing gnuplot is reported in the summary.
PlotSummary write_plots(const std::string& dir, const PlotSet& plots, int threads = 0);

}  // namespace ttsep::app
