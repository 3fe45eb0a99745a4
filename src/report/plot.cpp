#include "report/plot.h"

#include <plstream.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace amr {
namespace {

constexpr int kInk = 1, kGrid = 2, kFirstSeries = 3;

struct Stream {
  plstream pls;
  explicit Stream(const std::string& path, const PlotFrame& f) {
    pls.sdev("pngcairo");
    pls.sfnam(path.c_str());
    pls.spage(0, 0, f.width_px, f.height_px, 0, 0);
    pls.scolbg(255, 255, 255);
    pls.init();
    pls.scol0(kInk, 30, 30, 30);
    pls.scol0(kGrid, 215, 215, 215);
  }
};

// The plot box leaves the page's right part to the legend, so that no legend covers data.
constexpr double kBoxLeft = 0.11, kBoxRight = 0.66, kBoxBottom = 0.12, kBoxTop = 0.9;

void axes(plstream& pls, const PlotFrame& f, double x0, double x1, double y0, double y1) {
  pls.col0(kInk);
  pls.adv(0);
  if (f.equal_aspect)  // one metre as long across as up (a path): the largest such box
    pls.vpas(kBoxLeft, kBoxRight, kBoxBottom, kBoxTop, (y1 - y0) / (x1 - x0));
  else
    pls.vpor(kBoxLeft, kBoxRight, kBoxBottom, kBoxTop);
  pls.wind(x0, x1, y0, y1);
  pls.col0(kGrid);
  pls.width(1);
  pls.box("g", 0, 0, "g", 0, 0);
  pls.col0(kInk);
  pls.box("bcnst", 0, 0, "bcnstv", 0, 0);
  pls.lab(f.x_label.c_str(), f.y_label.c_str(), f.title.c_str());
}

// A legend beside the box has the page's right part, 1 − kBoxRight of its width: on a 900 px page
// at text scale 0.9, 25 characters of DejaVu Sans after the line sample (measured on the sweep
// chart). A longer label is set smaller, down to 0.65 (34 characters), so that it is read whole,
// not cut at the page's edge; labels are kept shorter than that.
constexpr double kLegendScale = 0.9, kLegendSmallest = 0.65;
constexpr double kLegendChars = 25, kLegendPage_px = 900;

void legend(plstream& pls, const PlotFrame& f, const std::vector<std::string>& labels,
            const std::vector<int>& opts, const std::vector<int>& colours,
            const std::vector<double>& widths, const std::vector<int>& styles, bool outside) {
  const int n = static_cast<int>(labels.size());
  std::size_t longest = 0;
  for (const auto& l : labels) longest = std::max(longest, l.size());
  const double fits = kLegendChars * f.width_px / kLegendPage_px;
  const double text_scale = outside && static_cast<double>(longest) > fits
                                ? kLegendScale * fits / static_cast<double>(longest)
                                : kLegendScale;
  std::vector<const char*> text;
  for (const auto& l : labels) text.push_back(l.c_str());
  std::vector<PLINT> opt(opts.begin(), opts.end()), col(colours.begin(), colours.end()),
      tcol(n, kInk), sty(styles.begin(), styles.end()), pat(n, 0);
  std::vector<PLFLT> w(widths.begin(), widths.end()), scale(n, 1.0);
  PLFLT lx, ly;
  // Outside: beside the box on the right, vertically centred; inside: the top right corner.
  pls.legend(&lx, &ly, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX,
             outside ? PL_POSITION_RIGHT | PL_POSITION_OUTSIDE
                     : PL_POSITION_TOP | PL_POSITION_RIGHT | PL_POSITION_INSIDE,
             0.02, 0.02, 0.08, 0, kInk, 1, 0, 0, n, opt.data(), 1.0, text_scale, 2.0, 0.0,
             tcol.data(), text.data(), col.data(), pat.data(), scale.data(), w.data(), col.data(),
             sty.data(), w.data(), nullptr, nullptr, nullptr, nullptr);
}

// PLplot's cairo driver reports no write errors: a chart is written when its file ends with the
// PNG end chunk (a full disk leaves it short).
void requireWritten(const std::string& path) {
  static const char kIend[] = {'I', 'E', 'N', 'D', '\xAE', '\x42', '\x60', '\x82'};
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  char tail[sizeof kIend] = {};
  const bool whole = in && in.tellg() >= static_cast<std::streamoff>(sizeof kIend) &&
                     in.seekg(-static_cast<std::streamoff>(sizeof kIend), std::ios::end) &&
                     in.read(tail, sizeof tail) && std::equal(tail, tail + sizeof tail, kIend);
  if (!whole)
    throw std::runtime_error("PLplot could not write '" + path + "' whole (a full disk?)");
}

}  // namespace

void linePlot(const std::string& path, const PlotFrame& f, const std::vector<Series>& series) {
  double x0 = std::numeric_limits<double>::max(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const auto& s : series)
    for (size_t i = 0; i < s.x.size(); ++i) {
      x0 = std::min(x0, s.x[i]);
      x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, s.y[i]);
      y1 = std::max(y1, s.y[i]);
    }
  // No point at all (every circle left out): an empty unit frame, not one at ±DBL_MAX, where
  // PLplot's axis ticks never end.
  if (x1 < x0) x0 = y0 = 0, x1 = y1 = 1;
  if (!(x1 > x0)) x1 = x0 + 1;
  if (!(y1 > y0)) y1 = y0 + 1;
  const double pad = 0.06 * (y1 - y0);
  {
    Stream st(path, f);
    plstream& pls = st.pls;
    const double xpad = f.equal_aspect ? 0.06 * (x1 - x0) : 0.0;
    axes(pls, f, x0 - xpad, x1 + xpad, y0 - pad, y1 + pad);
    std::vector<std::string> labels;
    std::vector<int> opts, cols, styles;
    std::vector<double> widths;
    for (size_t k = 0; k < series.size(); ++k) {
      const Series& s = series[k];
      const int c = kFirstSeries + static_cast<int>(k);
      pls.scol0(c, s.rgb[0], s.rgb[1], s.rgb[2]);
      pls.col0(c);
      pls.width(s.width);
      pls.lsty(s.dashed ? 2 : 1);
      pls.line(static_cast<PLINT>(s.x.size()), s.x.data(), s.y.data());
      if (s.markers) pls.poin(static_cast<PLINT>(s.x.size()), s.x.data(), s.y.data(), 17);
      labels.push_back(s.label);
      opts.push_back(PL_LEGEND_LINE);
      cols.push_back(c);
      styles.push_back(s.dashed ? 2 : 1);
      widths.push_back(s.width);
    }
    pls.lsty(1);
    legend(pls, f, labels, opts, cols, widths, styles, true);
  }  // the file is written when the stream ends
  requireWritten(path);
}

void barPlot(const std::string& path, const PlotFrame& f,
             const std::vector<std::string>& categories, const std::vector<BarGroup>& groups) {
  double top = 0;
  for (const auto& g : groups)
    for (double v : g.values) top = std::max(top, v);
  if (!(top > 0)) top = 1;
  {
    Stream st(path, f);
    plstream& pls = st.pls;
    const int n = static_cast<int>(categories.size());
    pls.col0(kInk);
    // Headroom above the tallest bar for the legend's rows (top right), so it covers no bar.
    pls.env(0, n, 0, top * (1.1 + 0.15 * static_cast<double>(groups.size())), 0, -2);
    pls.col0(kGrid);
    pls.box("", 0, 0, "g", 0, 0);
    pls.col0(kInk);
    pls.box("bc", 1, 0, "bcnstv", 0, 0);
    for (int i = 0; i < n; ++i) pls.mtex("b", 1.5, (i + 0.5) / n, 0.5, categories[i].c_str());
    pls.lab("", f.y_label.c_str(), f.title.c_str());
    const double slot = 0.8 / static_cast<double>(std::max<size_t>(1, groups.size()));
    std::vector<std::string> labels;
    std::vector<int> opts, cols, styles;
    std::vector<double> widths;
    for (size_t g = 0; g < groups.size(); ++g) {
      const int c = kFirstSeries + static_cast<int>(g);
      pls.scol0(c, groups[g].rgb[0], groups[g].rgb[1], groups[g].rgb[2]);
      pls.col0(c);
      for (int i = 0; i < n; ++i) {
        const double x0 = i + 0.1 + static_cast<double>(g) * slot,
                     v = std::max(0.0, groups[g].values[i]);
        PLFLT xs[4] = {x0, x0, x0 + slot * 0.9, x0 + slot * 0.9}, ys[4] = {0, v, v, 0};
        pls.fill(4, xs, ys);
      }
      labels.push_back(groups[g].label);
      opts.push_back(PL_LEGEND_LINE);
      cols.push_back(c);
      styles.push_back(1);
      widths.push_back(8);
    }
    legend(pls, f, labels, opts, cols, widths, styles, false);  // above the bars: headroom
  }
  requireWritten(path);
}

Eigen::Vector3i backendColour(const std::string& b) {
  if (b == "command") return {90, 90, 90};
  if (b == "analytic:paper") return {255, 127, 14};
  if (b == "analytic:extended") return {44, 160, 44};
  if (b == "physics") return {31, 119, 180};
  if (b == "physics:tracked") return {148, 103, 189};
  return {140, 86, 75};
}

}  // namespace amr
