// ibrrt host port — small SVG charts written without a plotting runtime: line plots with an
// optional band per series (median and interquartile range over seeds), log or linear axes and
// horizontal reference lines; and box plots, one box per series in each group.
//
// Every series is drawn inside one <g class="series" data-series="NAME">, so a reader (or a
// test) can count the series of a chart. Non-finite values are gaps: a line breaks there, a band
// is not drawn there, a box with no values is left out.
#pragma once

#include <string>
#include <vector>

namespace ibrrt::host {

struct PlotSeries {
  std::string name;
  std::string colour;          // any SVG colour; empty: the palette colour of the series' index
  std::vector<double> x, y;    // the line
  std::vector<double> lo, hi;  // the band, empty or the size of x
};

struct ReferenceLine {
  std::string label;
  double y = 0;
};

struct LinePlot {
  std::string title, x_label, y_label;
  bool log_x = false, log_y = false;
  // Axis ranges; an unset (non-finite) end is taken from the data.
  double x_min, x_max, y_min, y_max;
  std::vector<PlotSeries> series;
  std::vector<ReferenceLine> references;
  LinePlot();
};

// Five-number summary of one box (Tukey whiskers are not used: the whiskers are min and max).
struct BoxStats {
  double min = 0, q1 = 0, median = 0, q3 = 0, max = 0;
  int count = 0;  // 0: no box
};

// Quartiles by linear interpolation between order statistics (values need not be sorted;
// non-finite values are ignored).
BoxStats box_stats(std::vector<double> values);
// The q-quantile (0 <= q <= 1) of values by the same rule; NaN when there is none. Infinite
// values count (a +inf median means most runs have no value).
double quantile(std::vector<double> values, double q);

struct BoxGroup {
  std::string label;
  std::vector<BoxStats> boxes;  // one per series name of the plot, in that order
};

struct BoxPlot {
  std::string title, y_label;
  bool log_y = false;
  std::vector<std::string> series;   // names (legend)
  std::vector<std::string> colours;  // per series; empty: the palette
  std::vector<BoxGroup> groups;
};

// The palette colour of series i (stable: planner k always gets the same colour).
const char* plot_colour(std::size_t i);

std::string render_line_plot(const LinePlot& plot);
std::string render_box_plot(const BoxPlot& plot);

// Writes text to file; false and a message when it cannot.
bool write_text_file(const std::string& file, const std::string& text, std::string& err);

}  // namespace ibrrt::host
