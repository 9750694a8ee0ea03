// ibrrt host port — SVG line plots and box plots (see plot_svg.hpp).
#include "report/plot_svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>

namespace ibrrt::host {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

std::string label_num(double v) {
  char buf[32];
  const double a = std::fabs(v);
  if (a != 0 && (a >= 1e6 || a < 1e-3)) {
    std::snprintf(buf, sizeof buf, "%.0e", v);
  } else {
    std::snprintf(buf, sizeof buf, "%.6g", v);
  }
  return buf;
}

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// One axis: data range, scale kind, and pixel span.
struct Axis {
  double lo = 0, hi = 1;  // data range (positive when log)
  bool log = false;
  double p0 = 0, p1 = 1;  // pixels of lo and hi

  double f(double v) const { return log ? std::log10(v) : v; }
  double map(double v) const {
    const double a = f(lo), b = f(hi);
    const double t = b > a ? (f(v) - a) / (b - a) : 0.5;
    return p0 + t * (p1 - p0);
  }
  // Clamps v into the range (infinities to the ends); NaN stays NaN.
  double clamp(double v) const {
    if (std::isnan(v)) return v;
    return std::min(std::max(v, lo), hi);
  }
  std::vector<double> ticks() const {
    std::vector<double> t;
    if (log) {
      const int a = static_cast<int>(std::floor(std::log10(lo) + 1e-9));
      const int b = static_cast<int>(std::ceil(std::log10(hi) - 1e-9));
      // Within a decade or so every multiple, within two 1-2-5, else decades only.
      const std::vector<double> mult = b - a <= 1   ? std::vector<double>{1, 2, 3, 4, 5, 6, 7, 8, 9}
                                       : b - a <= 2 ? std::vector<double>{1, 2, 5}
                                                    : std::vector<double>{1};
      for (int e = a; e <= b; ++e) {
        for (double m : mult) {
          const double v = m * std::pow(10.0, e);
          if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) t.push_back(v);
        }
      }
      return t;
    }
    const double span = hi - lo;
    if (!(span > 0)) return {lo};
    const double raw = span / 6;
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    double step = mag;
    for (double m : {1.0, 2.0, 5.0, 10.0}) {
      if (m * mag >= raw) {
        step = m * mag;
        break;
      }
    }
    for (double v = std::ceil(lo / step) * step; v <= hi + step * 1e-9; v += step) {
      t.push_back(std::fabs(v) < step * 1e-9 ? 0.0 : v);
    }
    return t;
  }
};

// Fits an axis to values (finite, and positive when log), keeping given ends.
Axis fit_axis(const std::vector<double>& values, bool log, double fixed_lo, double fixed_hi,
              bool pad) {
  double lo = kInf, hi = -kInf;
  for (double v : values) {
    if (!std::isfinite(v) || (log && !(v > 0))) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (std::isfinite(fixed_lo)) lo = fixed_lo;
  if (std::isfinite(fixed_hi)) hi = fixed_hi;
  if (!std::isfinite(lo) || !std::isfinite(hi)) {
    lo = log ? 1 : 0;
    hi = log ? 10 : 1;
  }
  if (!(hi > lo)) {
    if (log) {
      lo /= 2;
      hi = hi * 2;
    } else {
      const double d = lo != 0 ? std::fabs(lo) * 0.05 : 1;
      lo -= d;
      hi += d;
    }
  } else if (pad && !log) {
    const double d = (hi - lo) * 0.04;
    if (!std::isfinite(fixed_lo)) lo -= d;
    if (!std::isfinite(fixed_hi)) hi += d;
  }
  Axis a;
  a.lo = lo;
  a.hi = hi;
  a.log = log;
  return a;
}

constexpr double kLeft = 80, kRight = 190, kTop = 44, kBottom = 56;

void frame(std::string& s, double width, double height, const std::string& title) {
  s += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(width) + "\" height=\"" +
       num(height) + "\" viewBox=\"0 0 " + num(width) + " " + num(height) +
       "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  s += "<title>" + escape(title) + "</title>\n";
  s += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s += "<text x=\"" + num(width / 2) + "\" y=\"24\" text-anchor=\"middle\" font-size=\"15\">" +
       escape(title) + "</text>\n";
}

void y_axis(std::string& s, const Axis& y, double x0, double x1, const std::string& label) {
  for (double t : y.ticks()) {
    const double py = y.map(t);
    s += "<line x1=\"" + num(x0) + "\" y1=\"" + num(py) + "\" x2=\"" + num(x1) + "\" y2=\"" +
         num(py) + "\" stroke=\"#e4e4e4\"/>\n";
    s += "<text x=\"" + num(x0 - 6) + "\" y=\"" + num(py + 4) + "\" text-anchor=\"end\">" +
         label_num(t) + "</text>\n";
  }
  const double mid = (y.p0 + y.p1) / 2;
  s += "<text x=\"18\" y=\"" + num(mid) + "\" text-anchor=\"middle\" transform=\"rotate(-90 18 " +
       num(mid) + ")\">" + escape(label) + "</text>\n";
}

void legend(std::string& s, double x, double y, const std::vector<std::string>& names,
            const std::vector<std::string>& colours) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    const double py = y + 20 * static_cast<double>(i);
    s += "<rect x=\"" + num(x) + "\" y=\"" + num(py - 9) + "\" width=\"18\" height=\"10\" fill=\"" +
         colours[i] + "\" fill-opacity=\"0.8\"/>\n";
    s += "<text x=\"" + num(x + 24) + "\" y=\"" + num(py) + "\">" + escape(names[i]) + "</text>\n";
  }
}

}  // namespace

LinePlot::LinePlot() : x_min(kNaN), x_max(kNaN), y_min(kNaN), y_max(kNaN) {}

const char* plot_colour(std::size_t i) {
  static const char* const kPalette[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728",
                                         "#9467bd", "#8c564b", "#e377c2", "#7f7f7f"};
  return kPalette[i % (sizeof kPalette / sizeof kPalette[0])];
}

double quantile(std::vector<double> values, double q) {
  values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return std::isnan(v); }),
               values.end());
  if (values.empty()) return kNaN;
  std::sort(values.begin(), values.end());
  const double pos = q * static_cast<double>(values.size() - 1);
  const std::size_t i = static_cast<std::size_t>(std::floor(pos));
  if (i + 1 >= values.size()) return values.back();
  const double t = pos - static_cast<double>(i);
  if (t == 0) return values[i];
  if (std::isinf(values[i + 1]) || std::isinf(values[i])) return values[i + 1];
  return values[i] + t * (values[i + 1] - values[i]);
}

BoxStats box_stats(std::vector<double> values) {
  values.erase(
      std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }),
      values.end());
  BoxStats b;
  b.count = static_cast<int>(values.size());
  if (values.empty()) return b;
  std::sort(values.begin(), values.end());
  b.min = values.front();
  b.max = values.back();
  b.q1 = quantile(values, 0.25);
  b.median = quantile(values, 0.5);
  b.q3 = quantile(values, 0.75);
  return b;
}

std::string render_line_plot(const LinePlot& plot) {
  const double width = 760, height = 460;
  std::vector<double> xs, ys;
  for (const PlotSeries& se : plot.series) {
    xs.insert(xs.end(), se.x.begin(), se.x.end());
    ys.insert(ys.end(), se.y.begin(), se.y.end());
  }
  for (const ReferenceLine& r : plot.references) ys.push_back(r.y);
  Axis x = fit_axis(xs, plot.log_x, plot.x_min, plot.x_max, false);
  Axis y = fit_axis(ys, plot.log_y, plot.y_min, plot.y_max, true);
  x.p0 = kLeft;
  x.p1 = width - kRight;
  y.p0 = height - kBottom;
  y.p1 = kTop;

  std::string s;
  frame(s, width, height, plot.title);
  s += "<defs><clipPath id=\"plot-area\"><rect x=\"" + num(x.p0) + "\" y=\"" + num(y.p1) +
       "\" width=\"" + num(x.p1 - x.p0) + "\" height=\"" + num(y.p0 - y.p1) +
       "\"/></clipPath></defs>\n";
  y_axis(s, y, x.p0, x.p1, plot.y_label);
  for (double t : x.ticks()) {
    const double px = x.map(t);
    s += "<line x1=\"" + num(px) + "\" y1=\"" + num(y.p1) + "\" x2=\"" + num(px) + "\" y2=\"" +
         num(y.p0) + "\" stroke=\"#e4e4e4\"/>\n";
    s += "<text x=\"" + num(px) + "\" y=\"" + num(y.p0 + 16) + "\" text-anchor=\"middle\">" +
         label_num(t) + "</text>\n";
  }
  s += "<text x=\"" + num((x.p0 + x.p1) / 2) + "\" y=\"" + num(height - 14) +
       "\" text-anchor=\"middle\">" + escape(plot.x_label) + "</text>\n";
  s += "<rect x=\"" + num(x.p0) + "\" y=\"" + num(y.p1) + "\" width=\"" + num(x.p1 - x.p0) +
       "\" height=\"" + num(y.p0 - y.p1) + "\" fill=\"none\" stroke=\"#333\"/>\n";

  for (const ReferenceLine& r : plot.references) {
    if (!std::isfinite(r.y) || r.y < y.lo || r.y > y.hi) continue;
    const double py = y.map(r.y);
    s += "<g class=\"reference\"><line x1=\"" + num(x.p0) + "\" y1=\"" + num(py) + "\" x2=\"" +
         num(x.p1) + "\" y2=\"" + num(py) +
         "\" stroke=\"#000\" stroke-dasharray=\"6 4\" stroke-width=\"1.2\"/>";
    s += "<text x=\"" + num(x.p1 + 6) + "\" y=\"" + num(py + 4) + "\">" + escape(r.label) +
         "</text></g>\n";
  }

  std::vector<std::string> names, colours;
  for (std::size_t k = 0; k < plot.series.size(); ++k) {
    const PlotSeries& se = plot.series[k];
    const std::string colour = se.colour.empty() ? plot_colour(k) : se.colour;
    names.push_back(se.name);
    colours.push_back(colour);
    s += "<g class=\"series\" data-series=\"" + escape(se.name) +
         "\" clip-path=\"url(#plot-area)\">\n";
    auto usable_x = [&](std::size_t i) {
      return std::isfinite(se.x[i]) && (!x.log || se.x[i] > 0);
    };
    // The band: one polygon per run of points where both ends are usable.
    if (se.lo.size() == se.x.size() && se.hi.size() == se.x.size()) {
      std::size_t i = 0;
      while (i < se.x.size()) {
        auto ok = [&](std::size_t j) {
          return usable_x(j) && !std::isnan(se.lo[j]) && !std::isnan(se.hi[j]) &&
                 !(std::isinf(se.lo[j]) && std::isinf(se.hi[j]) && se.lo[j] == se.hi[j]);
        };
        if (!ok(i)) {
          ++i;
          continue;
        }
        std::size_t j = i;
        while (j < se.x.size() && ok(j)) ++j;
        std::string d;
        for (std::size_t k2 = i; k2 < j; ++k2) {
          d += (k2 == i ? "M" : "L") + num(x.map(se.x[k2])) + " " + num(y.map(y.clamp(se.hi[k2]))) +
               " ";
        }
        for (std::size_t k2 = j; k2-- > i;) {
          d += "L" + num(x.map(se.x[k2])) + " " + num(y.map(y.clamp(se.lo[k2]))) + " ";
        }
        s += "<path class=\"band\" d=\"" + d + "Z\" fill=\"" + colour +
             "\" fill-opacity=\"0.18\" stroke=\"none\"/>\n";
        i = j;
      }
    }
    std::string d;
    bool pen = false;
    for (std::size_t i = 0; i < se.x.size() && i < se.y.size(); ++i) {
      const bool ok = usable_x(i) && std::isfinite(se.y[i]) && (!y.log || se.y[i] > 0);
      if (!ok) {
        pen = false;
        continue;
      }
      d += (pen ? "L" : "M") + num(x.map(se.x[i])) + " " + num(y.map(y.clamp(se.y[i]))) + " ";
      pen = true;
    }
    s += "<path class=\"line\" d=\"" + d + "\" fill=\"none\" stroke=\"" + colour +
         "\" stroke-width=\"2\"/>\n</g>\n";
  }
  legend(s, x.p1 + 14, y.p1 + 40, names, colours);
  s += "</svg>\n";
  return s;
}

std::string render_box_plot(const BoxPlot& plot) {
  const std::size_t n_series = std::max<std::size_t>(1, plot.series.size());
  const double box_w = 14, gap = 22;
  const double group_w = static_cast<double>(n_series) * (box_w + 4) + gap;
  const double plot_w = std::max(420.0, group_w * static_cast<double>(plot.groups.size()));
  const double bottom = 110;  // room for slanted group labels
  const double width = kLeft + plot_w + kRight, height = 480;
  std::vector<double> ys;
  for (const BoxGroup& g : plot.groups) {
    for (const BoxStats& b : g.boxes) {
      if (b.count == 0) continue;
      ys.push_back(b.min);
      ys.push_back(b.max);
    }
  }
  Axis y = fit_axis(ys, plot.log_y, kNaN, kNaN, true);
  if (plot.log_y) {
    y.lo /= 1.5;
    y.hi *= 1.5;
  }
  y.p0 = height - bottom;
  y.p1 = kTop;
  const double x0 = kLeft, x1 = kLeft + plot_w;

  std::string s;
  frame(s, width, height, plot.title);
  y_axis(s, y, x0, x1, plot.y_label);
  s += "<rect x=\"" + num(x0) + "\" y=\"" + num(y.p1) + "\" width=\"" + num(plot_w) +
       "\" height=\"" + num(y.p0 - y.p1) + "\" fill=\"none\" stroke=\"#333\"/>\n";
  const double slot = plot_w / static_cast<double>(std::max<std::size_t>(1, plot.groups.size()));
  for (std::size_t g = 0; g < plot.groups.size(); ++g) {
    const double cx = x0 + slot * (static_cast<double>(g) + 0.5);
    const double ly = y.p0 + 14;
    s += "<text x=\"" + num(cx) + "\" y=\"" + num(ly) +
         "\" text-anchor=\"end\" transform=\"rotate(-30 " + num(cx) + " " + num(ly) + ")\">" +
         escape(plot.groups[g].label) + "</text>\n";
  }
  std::vector<std::string> colours;
  for (std::size_t k = 0; k < plot.series.size(); ++k) {
    const std::string colour = k < plot.colours.size() ? plot.colours[k] : plot_colour(k);
    colours.push_back(colour);
    s += "<g class=\"series\" data-series=\"" + escape(plot.series[k]) + "\">\n";
    for (std::size_t g = 0; g < plot.groups.size(); ++g) {
      if (k >= plot.groups[g].boxes.size()) continue;
      const BoxStats& b = plot.groups[g].boxes[k];
      if (b.count == 0) continue;
      const double cx =
          x0 + slot * (static_cast<double>(g) + 0.5) +
          (static_cast<double>(k) - (static_cast<double>(n_series) - 1) / 2) * (box_w + 4);
      const double top = y.map(b.q3), bot = y.map(b.q1);
      s += "<g class=\"box\"><line x1=\"" + num(cx) + "\" y1=\"" + num(y.map(b.max)) + "\" x2=\"" +
           num(cx) + "\" y2=\"" + num(y.map(b.min)) + "\" stroke=\"" + colour + "\"/>";
      s += "<rect x=\"" + num(cx - box_w / 2) + "\" y=\"" + num(top) + "\" width=\"" + num(box_w) +
           "\" height=\"" + num(std::max(1.0, bot - top)) + "\" fill=\"" + colour +
           "\" fill-opacity=\"0.35\" stroke=\"" + colour + "\"/>";
      s += "<line x1=\"" + num(cx - box_w / 2) + "\" y1=\"" + num(y.map(b.median)) + "\" x2=\"" +
           num(cx + box_w / 2) + "\" y2=\"" + num(y.map(b.median)) +
           "\" stroke=\"#000\" stroke-width=\"2\"/></g>\n";
    }
    s += "</g>\n";
  }
  legend(s, x1 + 14, y.p1 + 40, plot.series, colours);
  s += "</svg>\n";
  return s;
}

bool write_text_file(const std::string& file, const std::string& text, std::string& err) {
  std::ofstream out(file, std::ios::binary);
  if (out) out << text;
  out.close();
  if (!out) {
    err = "cannot write '" + file + "'";
    return false;
  }
  return true;
}

}  // namespace ibrrt::host
