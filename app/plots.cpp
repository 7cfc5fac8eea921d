#include "app/plots.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <iterator>
#include <stdexcept>
#include <thread>

#include "app/scenario.hpp"
#include "outer/thread_pool.hpp"

namespace ttsep::app {

namespace {

namespace fs = std::filesystem;

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.flush();  // a full disk shows at the flush, not at the destructor's close
  if (!out) throw std::runtime_error("cannot write " + path.string() + ": " + std::strerror(errno));
}

std::string num(double v) { return format_number(v); }

// Gnuplot string literal (double quotes; backslashes and quotes escaped).
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string safe_file(const std::string& text) {
  std::string out;
  for (char c : text) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '-' || c == '_' || c == '.';
    out += ok ? c : '_';
  }
  return out;
}

const char* kLeaderColour = "#1f5fa8";
const char* kFollowerColour = "#d9641e";

// Emits `body` once per terminal (PNG and SVG) with its output file, as one self-contained
// block of the script (blocks are drawn in parallel).
void both_terminals(std::vector<std::string>& blocks, const std::string& stem, const std::string& body,
                    int width = 1000, int height = 620) {
  std::ostringstream gp;
  gp << "set terminal pngcairo size " << width << "," << height << " noenhanced font \"sans,10\"\n"
     << "set output " << quoted(stem + ".png") << "\n"
     << body << "unset output\n"
     << "set terminal svg size " << width << "," << height << " noenhanced font \"sans,10\" background \"white\"\n"
     << "set output " << quoted(stem + ".svg") << "\n"
     << body << "unset output\n\n";
  blocks.push_back(gp.str());
}

std::string signal_lines(const std::vector<double>& signals_m, bool vertical) {
  std::ostringstream b;
  if (!signals_m.empty()) {
    b << "set xrange [" << num(signals_m.front() / 1000.0) << ":" << num(signals_m.back() / 1000.0) << "]\n";
  }
  for (double x : signals_m) {
    const std::string km = num(x / 1000.0);
    if (vertical) {
      b << "set arrow from " << km << ", graph 0 to " << km
        << ", graph 1 nohead dashtype 3 linecolor rgb \"#808080\"\n";
    }
  }
  return b.str();
}

// The trains of a run with their colours: a fleet's from the series palette, two trains the
// leader's and the follower's.
struct DrawnTrain {
  std::string name;
  const std::vector<double>* times_s;
  const SpeedProfile* profile;
  const char* colour;
};

std::vector<DrawnTrain> drawn_trains(const PlotRun& run);

std::string profile_data(const PlotRun& run) {
  std::ostringstream d;
  d << "# x_km v_kmh t_min; one block per train in running order";
  for (const DrawnTrain& t : drawn_trains(run)) d << ", " << t.name;
  d << "\n";
  for (const DrawnTrain& t : drawn_trains(run)) {
    const SpeedProfile* p = t.profile;
    for (std::size_t i = 0; i < p->x_m.size(); ++i) {
      d << num(p->x_m[i] / 1000.0) << " " << num(p->v_mps[i] * 3.6) << " " << num(p->t_s[i] / 60.0) << "\n";
    }
    d << "\n\n";
  }
  return d.str();
}

// Rows of a piecewise-constant profile as gnuplot `steps` data (x km, value), closed at the
// line's end; values scaled by `scale`, rows without a finite value break the line.
template <class Rows, class Value>
std::string step_rows(const Rows& rows, double end_m, Value value, double scale) {
  std::ostringstream d;
  for (const auto& r : rows) {
    const double v = value(r);
    d << num(r.start_m / 1000.0) << " " << (std::isfinite(v) ? num(v * scale) : std::string("NaN")) << "\n";
  }
  if (!rows.empty()) {
    const double v = value(rows.back());
    d << num(end_m / 1000.0) << " " << (std::isfinite(v) ? num(v * scale) : std::string("NaN")) << "\n";
  }
  return d.str();
}

bool has_limits(const PlotRun& run) {
  for (const SpeedLimitChange& l : run.speed_limits)
    if (std::isfinite(l.limit_mps)) return true;
  return false;
}

bool has_gradient(const PlotRun& run) {
  for (const GradientChange& g : run.gradients)
    if (g.permille != 0.0) return true;
  return false;
}

// <stem>-line.dat: block 0 the speed limit (x km, km/h), block 1 the gradient (x km, per mille).
std::string line_data(const PlotRun& run) {
  const double end_m = run.signals_m.empty() ? 0.0 : run.signals_m.back();
  std::ostringstream d;
  d << "# x_km limit_kmh (block 0); x_km gradient_permille (block 1); piecewise constant from each row on\n"
    << step_rows(run.speed_limits, end_m, [](const SpeedLimitChange& l) { return l.limit_mps; }, 3.6) << "\n\n"
    << step_rows(run.gradients, end_m, [](const GradientChange& g) { return g.permille; }, 1.0) << "\n\n";
  return d.str();
}

std::string speed_body(const PlotRun& run, const std::string& data, const std::string& line) {
  const bool limits = has_limits(run), gradient = has_gradient(run);
  std::ostringstream b;
  b << "reset\n";
  // With a gradient: the speeds in the upper 70 %, the gradient below on the same distances.
  if (gradient) b << "set multiplot\nset lmargin 10\nset rmargin 3\nset origin 0,0.3\nset size 1,0.7\n";
  b << "set title " << quoted("Speed profiles v(x): " + run.title) << "\n"
    << (gradient ? "unset xlabel\n" : "set xlabel \"distance [km]\"\n")
    << "set ylabel \"speed [km/h]\"\nset grid\nset key top right\n"
    << "set yrange [0:*]\n" << (limits ? "set offsets 0, 0, graph 0.06, 0\n" : "")  // the limit off the frame
    << signal_lines(run.signals_m, true) << "plot ";
  const std::vector<DrawnTrain> trains = drawn_trains(run);
  for (std::size_t i = 0; i < trains.size(); ++i) {
    b << (i ? ", " : "") << quoted(data) << " index " << i << " using 1:2 with lines linewidth 2 linecolor rgb \""
      << trains[i].colour << "\" title " << quoted(trains[i].name);
  }
  if (limits) {
    b << ", " << quoted(line) << " index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb \"#b00000\" "
      << "title \"speed limit\"";
  }
  b << "\n";
  if (gradient) {
    b << "unset title\nunset arrow\nset origin 0,0\nset size 1,0.3\nset xlabel \"distance [km]\"\n"
      << "set ylabel \"gradient [per mille]\"\n"
      << "set yrange [*:*]\nset offsets 0, 0, graph 0.12, graph 0.12\nset key top right\n"
      << signal_lines(run.signals_m, true)
      << "plot " << quoted(line) << " index 1 using 1:2 with steps linewidth 1.5 linecolor rgb \"#4d4d4d\" "
      << "title \"gradient (uphill > 0)\", 0 with lines dashtype 3 linecolor rgb \"#808080\" notitle\n"
      << "unset multiplot\n";
  }
  return b.str();
}

// Distance horizontal, time vertical running downwards (the railway graph's convention). A
// train occupies section j (x_{j-1}, x_j) from passing x_{j-1} until passing x_j: one box per
// train and section. The separation rule keeps the two trains' boxes of a section apart in time.
std::string time_distance_body(const PlotRun& run, const std::string& data) {
  std::ostringstream b;
  b << "reset\nset title " << quoted("Time-distance diagram (boxes: signal sections occupied): " + run.title) << "\n"
    << "set xlabel \"distance [km]\"\nset ylabel \"time [min]\"\nset grid\nset key outside bottom center horizontal\n"
    << "set yrange [*:*] reverse\n"
    << signal_lines(run.signals_m, true);
  int object = 1;
  const auto boxes = [&](const std::vector<double>& t, const char* colour) {
    for (std::size_t j = 1; j < run.signals_m.size() && j < t.size(); ++j) {
      b << "set object " << object++ << " rectangle from " << num(run.signals_m[j - 1] / 1000.0) << ","
        << num(t[j - 1] / 60.0) << " to " << num(run.signals_m[j] / 1000.0) << "," << num(t[j] / 60.0)
        << " fillcolor rgb \"" << colour << "\" fillstyle transparent solid 0.25 border linecolor rgb \"" << colour
        << "\" behind\n";
    }
  };
  const std::vector<DrawnTrain> trains = drawn_trains(run);
  for (const DrawnTrain& t : trains) boxes(*t.times_s, t.colour);
  b << "plot ";
  for (std::size_t i = 0; i < trains.size(); ++i) {
    b << (i ? ", " : "") << quoted(data) << " index " << i << " using 1:3 with lines linewidth 2 linecolor rgb \""
      << trains[i].colour << "\" title " << quoted(trains[i].name + " t(x)");
  }
  for (const DrawnTrain& t : trains) {
    b << ", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb \"" << t.colour << "\" title "
      << quoted("section occupied by the " + t.name);
  }
  b << "\n";
  return b.str();
}


// Series k keeps its colour, point and dash type in every panel: open points of decreasing
// size on top of the lines, so that curves which coincide (strategies that agree) stay visible.
const char* const kSeriesColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                      "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#7f7f7f"};
const int kSeriesPoints[] = {6, 4, 8, 2, 12, 10, 1, 14, 3};

std::vector<DrawnTrain> drawn_trains(const PlotRun& run) {
  if (run.trains.empty()) {
    return {{"leader", &run.leader_times_s, &run.leader, kLeaderColour},
            {"follower", &run.follower_times_s, &run.follower, kFollowerColour}};
  }
  std::vector<DrawnTrain> v;
  for (std::size_t i = 0; i < run.trains.size(); ++i) {
    v.push_back({"train " + run.trains[i].name, &run.trains[i].times_s, &run.trains[i].profile,
                 kSeriesColours[i % std::size(kSeriesColours)]});
  }
  return v;
}

std::string series_style(std::size_t k) {
  std::ostringstream st;
  st << "with linespoints linewidth 1.5 linecolor rgb \"" << kSeriesColours[k % std::size(kSeriesColours)]
     << "\" dashtype " << (k % 5 + 1) << " pointtype " << kSeriesPoints[k % std::size(kSeriesPoints)]
     << " pointsize " << num(std::max(0.8, 1.8 - 0.3 * static_cast<double>(k % 4)));
  return st.str();
}

// A long panel title is broken after its commas (a gnuplot "\n" escape) to fit above the panel.
std::string panel_title(const std::string& text) {
  std::string literal = quoted(text);
  if (text.size() <= 60) return literal;
  for (std::size_t at = literal.find(", "); at != std::string::npos; at = literal.find(", ", at + 3)) {
    literal.replace(at, 2, ",\\n");
  }
  return literal;
}

constexpr std::size_t kPanelsPerFigure = 9;
const char* const kBoundTitle = "both trains alone (lower bound)";

// energy.dat (per panel: one block per series, x J; then the bound, x J_alone) and the energy
// figures; returns their stems.
std::vector<std::string> energy_figures(const std::string& dir, const PlotSet& plots, std::vector<std::string>& gp) {
  std::map<std::string, std::size_t> series_index;  // by title, in order of first appearance
  for (const EnergyPanel& p : plots.energy) {
    for (const EnergySeries& s : p.series) series_index.try_emplace(s.title, series_index.size());
  }
  std::ostringstream d;
  d << "# " << plots.x_label << ", J1 + J2 [J/kg]; per panel one block per series, then one block of both "
       "trains alone (the lower bound)\n";
  std::vector<std::string> plot_commands;
  int block = 0;
  for (const EnergyPanel& p : plots.energy) {
    std::ostringstream cmd;
    cmd << "plot \"energy.dat\" index " << (block + static_cast<int>(p.series.size()))
        << " using 1:2 with lines dashtype 2 linewidth 2 linecolor rgb \"black\" title " << quoted(kBoundTitle);
    for (const EnergySeries& s : p.series) {
      d << "# " << (p.title.empty() ? "" : p.title + ": ") << s.title << "\n";
      for (std::size_t i = 0; i < s.x.size(); ++i) d << num(s.x[i]) << " " << num(s.total_energy[i]) << "\n";
      d << "\n\n";
      cmd << ", \"energy.dat\" index " << block++ << " using 1:2 " << series_style(series_index.at(s.title)) << " title "
          << quoted(s.title);
    }
    d << "# " << (p.title.empty() ? "" : p.title + ": ") << "both trains alone\n";
    for (std::size_t i = 0; i < p.bound_x.size(); ++i) d << num(p.bound_x[i]) << " " << num(p.bound_energy[i]) << "\n";
    d << "\n\n";
    ++block;
    plot_commands.push_back(cmd.str() + "\n");
  }
  write_text(fs::path(dir) / "energy.dat", d.str());

  const std::string title = "Energy J1 + J2 against " + plots.x_label + ": " + plots.campaign_name;
  const std::string axes = "set xlabel " + quoted(plots.x_label) + "\nset ylabel \"J1 + J2 [J/kg]\"\nset grid\n";
  std::vector<std::string> stems;
  // Many curves in one plot hide each other and need a key larger than the plot: one panel per
  // combination of the values held fixed, each with its own bound. A curve has the same style
  // in every panel, so one key, in a strip below the title, serves them all (and, drawn apart,
  // never covers a curve or an axis label).
  std::vector<std::string> key_entries(series_index.size());
  for (const auto& [t, k] : series_index) key_entries[k] = t;
  const std::size_t pages = (plots.energy.size() + kPanelsPerFigure - 1) / kPanelsPerFigure;
  for (std::size_t page = 0; page < pages; ++page) {
    const std::size_t first = page * kPanelsPerFigure;
    const std::size_t count = std::min(kPanelsPerFigure, plots.energy.size() - first);
    const std::size_t cols = std::min<std::size_t>(3, count), rows = (count + cols - 1) / cols;
    const bool single = plots.energy.size() == 1;
    const int width = single ? 1000 : static_cast<int>(cols) * 560, panel_height = single ? 560 : 420,
              title_height = 28;
    // Key entries are about 260 px wide; it wraps into as many rows as that needs.
    const int per_row = std::max(1, width / 260);
    const int key_rows = (static_cast<int>(key_entries.size()) + 1 + per_row - 1) / per_row;
    const int key_height = 18 * key_rows + 14;
    const int height = static_cast<int>(rows) * panel_height + title_height + key_height;
    const double top = 1.0 - static_cast<double>(title_height + key_height) / height;
    std::ostringstream b;
    const std::string& fixed = plots.energy[0].title;
    b << "reset\nset multiplot title "
      << quoted(title + (single && !fixed.empty() ? " (" + fixed + ")" : "") +
                (pages > 1 ? " (" + std::to_string(page + 1) + " of " + std::to_string(pages) + ")" : ""))
      << "\n" << axes << "unset key\n";
    for (std::size_t k = first; k < first + count; ++k) {
      const std::size_t col = (k - first) % cols, row = (k - first) / cols;
      b << "set origin " << num(static_cast<double>(col) / cols) << ","
        << num(top - static_cast<double>(row + 1) * top / rows) << "\nset size " << num(1.0 / cols) << ","
        << num(top / rows) << "\n" << (single ? "unset title" : "set title " + panel_title(plots.energy[k].title))
        << "\n" << plot_commands[k];
    }
    // The key: a plot of nothing spanning the strip below the title.
    b << "set origin 0," << num(top) << "\nset size 1," << num(static_cast<double>(key_height) / height) << "\n"
      << "unset title\nunset xlabel\nunset ylabel\nunset tics\nunset border\nunset grid\n"
      << "set xrange [0:1]\nset yrange [0:1]\nset lmargin 0\nset rmargin 0\nset tmargin 0\nset bmargin 0\n"
      << "set key center center horizontal maxcols " << per_row << " samplen 3\n"
      << "plot NaN with lines dashtype 2 linewidth 2 linecolor rgb \"black\" title " << quoted(kBoundTitle);
    for (std::size_t k = 0; k < key_entries.size(); ++k) b << ", NaN " << series_style(k) << " title " << quoted(key_entries[k]);
    b << "\nunset multiplot\n";
    const std::string stem = page == 0 ? "energy" : "energy-" + std::to_string(page + 1);
    both_terminals(gp, stem, b.str(), width, height);
    stems.push_back(stem);
  }
  return stems;
}

std::string html(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string link(const std::string& href, const std::string& text) {
  return "<a href=\"" + html(href) + "\">" + html(text) + "</a>";
}

// A static page with relative links only, so that the folder can be moved or served as it is.
std::string index_html(const PlotSet& plots, const std::vector<std::string>& figures) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>"
    << html("Campaign " + plots.campaign_name + ": plots") << "</title>\n"
    << "<style>body{font-family:sans-serif}table{border-collapse:collapse}"
       "td,th{border:1px solid #bbb;padding:2px 6px;text-align:left}img{max-width:100%}</style>\n"
    << "</head>\n<body>\n<h1>" << html("Campaign " + plots.campaign_name) << "</h1>\n"
    << "<p>Every figure in this folder, as PNG and SVG. Drawn by gnuplot from the data files here; "
       "to redraw, run <code>gnuplot plots.gp</code> in this folder ("
    << link("plots.gp", "plots.gp") << ").</p>\n";
  for (const std::string& stem : figures) {
    h << "<h2>" << html(stem) << "</h2>\n<p>" << link(stem + ".png", "PNG") << " " << link(stem + ".svg", "SVG")
      << "</p>\n<p><a href=\"" << html(stem + ".png") << "\"><img src=\"" << html(stem + ".png") << "\" alt=\""
      << html(stem) << "\"></a></p>\n";
  }
  if (!plots.runs.empty()) {
    h << "<h2>Best job of each sweep point</h2>\n<table>\n<tr><th>#</th><th>scenario</th>";
    for (const std::string& label : plots.parameter_labels) h << "<th>" << html(label) << "</th>";
    h << "<th>strategy</th><th>J1 + J2 [J/kg]</th><th>job</th><th>speed v(x)</th><th>time-distance</th>"
         "<th>data</th></tr>\n";
    int row = 0;
    for (const PlotRun& run : plots.runs) {
      const std::string stem = safe_file(run.file_stem);
      h << "<tr><td>" << ++row << "</td><td>" << html(run.scenario) << "</td>";
      for (std::size_t i = 0; i < plots.parameter_labels.size(); ++i) {
        h << "<td>" << (i < run.parameters.size() ? html(num(run.parameters[i])) : "") << "</td>";
      }
      h << "<td>" << html(run.strategy) << "</td><td>" << html(num(run.total_energy)) << "</td><td>"
        << html(run.job_id) << "</td><td>" << link(stem + "-speed.png", "PNG") << " "
        << link(stem + "-speed.svg", "SVG") << "</td><td>" << link(stem + "-time-distance.png", "PNG") << " "
        << link(stem + "-time-distance.svg", "SVG") << "</td><td>" << link(stem + "-profile.dat", "plot data");
      for (const auto& [text, href] : run.links) h << " " << link(href, text);
      h << "</td></tr>\n";
    }
    h << "</table>\n";
  }
  h << "</body>\n</html>\n";
  return h.str();
}

}  // namespace

PlotSummary write_plots(const std::string& dir, const PlotSet& plots, int threads) {
  fs::create_directories(dir);
  std::vector<std::string> gp;

  std::vector<std::string> figures;  // stems of the overview figures, for the index
  if (!plots.x_label.empty() && !plots.energy.empty()) {
    for (std::string& stem : energy_figures(dir, plots, gp)) figures.push_back(std::move(stem));
  }

  if (!plots.convergence.empty()) {
    std::map<std::string, std::ostringstream> per_strategy;
    for (const ConvergenceCurve& c : plots.convergence) {
      std::ostringstream& d = per_strategy[c.strategy];
      // The excess over the best final energy at the point; a curve that reaches it is drawn
      // down to 1e-9 relative so that the log axis can show it.
      const double floor = 1e-9 * std::max(1.0, std::abs(c.reference_energy));
      for (std::size_t i = 0; i < c.evaluations.size(); ++i) {
        d << num(c.evaluations[i]) << " " << num(std::max(c.best_energy[i] - c.reference_energy, floor)) << "\n";
      }
      d << "\n";
    }
    std::ostringstream b;
    b << "reset\nset title " << quoted("Convergence: best J1 + J2 so far minus the best final J at the same point: " +
                                       plots.campaign_name)
      << "\nset xlabel \"evaluations\"\nset ylabel \"excess energy [J/kg]\"\nset logscale y\nset format y \"%.0e\"\nset grid\nset key top right\n"
      << "plot ";
    int k = 0;
    for (const auto& [strategy, data] : per_strategy) {
      const std::string file = "convergence-" + safe_file(strategy) + ".dat";
      write_text(fs::path(dir) / file, data.str());
      b << (k ? ", " : "") << quoted(file) << " using 1:2 with steps linewidth 1 linecolor " << (k + 1) << " title "
        << quoted(strategy);
      ++k;
    }
    b << "\n";
    both_terminals(gp, "convergence", b.str());
    figures.push_back("convergence");
  }

  for (const PlotRun& run : plots.runs) {
    const std::string stem = safe_file(run.file_stem);
    const std::string data = stem + "-profile.dat";
    write_text(fs::path(dir) / data, profile_data(run));
    const std::string line = stem + "-line.dat";
    if (has_limits(run) || has_gradient(run)) write_text(fs::path(dir) / line, line_data(run));
    both_terminals(gp, stem + "-speed", speed_body(run, data, line), 1000, has_gradient(run) ? 820 : 620);
    both_terminals(gp, stem + "-time-distance", time_distance_body(run, data), 1000, 800);
  }
  std::string script = "# Campaign '" + plots.campaign_name + "': run `gnuplot plots.gp` in this folder.\n\n";
  for (const std::string& block : gp) script += block;
  write_text(fs::path(dir) / "plots.gp", script);
  write_text(fs::path(dir) / "index.html", index_html(plots, figures));

  PlotSummary summary;
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) {
    summary.message = "gnuplot not found: the data and " + dir +
                      "/plots.gp are written; install gnuplot and run `gnuplot plots.gp` there";
    return summary;
  }
  if (dir.find('\'') != std::string::npos) {
    summary.message = "the output folder's name contains a quote; run `gnuplot plots.gp` in " + dir;
    return summary;
  }
  // plots.gp is what a user reruns; to draw, its blocks are split over a few gnuplot processes.
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int chunks = std::max(1, std::min(threads, static_cast<int>(gp.size())));
  std::vector<int> rc(static_cast<std::size_t>(chunks), 0);
  outer::parallel_for(chunks, chunks, [&](int k) {
    std::string part;
    for (std::size_t i = static_cast<std::size_t>(k); i < gp.size(); i += static_cast<std::size_t>(chunks)) part += gp[i];
    const std::string name = ".plots-" + std::to_string(k);
    write_text(fs::path(dir) / (name + ".gp"), part);
    const std::string cmd = "cd '" + dir + "' && gnuplot " + name + ".gp > " + name + ".log 2>&1";
    rc[static_cast<std::size_t>(k)] = std::system(cmd.c_str());
  });
  bool failed = false;
  std::string log_text;
  for (int k = 0; k < chunks; ++k) {
    const fs::path base = fs::path(dir) / (".plots-" + std::to_string(k));
    if (rc[static_cast<std::size_t>(k)] != 0) {
      failed = true;
      std::ifstream in(base.string() + ".log");
      log_text += std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    fs::remove(base.string() + ".gp");
    fs::remove(base.string() + ".log");
  }
  if (failed) {
    write_text(fs::path(dir) / "gnuplot.log", log_text);
    summary.message = "gnuplot failed (see " + dir + "/gnuplot.log)";
    return summary;
  }
  fs::remove(fs::path(dir) / "gnuplot.log");
  summary.gnuplot_ran = true;
  return summary;
}

}  // namespace ttsep::app
