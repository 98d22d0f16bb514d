// Implementation of certmesh/io/svg_picture.hpp.
#include "certmesh/io/svg_picture.hpp"

#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/bezier/rational_triangle.hpp"
#include "certmesh/bezier/triangle_ops.hpp"
#include "certmesh/bezier/weighted_curve.hpp"
#include "certmesh/exact/bits.hpp"
#include "certmesh/exact/decimal.hpp"

#include <algorithm>
#include <ostream>

namespace certmesh::io {
namespace {

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

class PathText {
 public:
  explicit PathText(int digits) : digits_(digits) {}
  void point(const Point2& p) {
    text_ += to_decimal(p.x, digits_);
    text_ += ' ';
    text_ += to_decimal(-p.y, digits_);  // flipped: SVG's y points down
  }
  void move(const Point2& p) {
    text_ += 'M';
    point(p);
  }
  // Appends the curve c with its weights (empty: polynomial); its first point is the
  // current point.
  void curve(const BezierCurve& c, const std::vector<Rational>& weights = {}) {
    const int n = c.degree();
    if (!weights.empty() || n >= 4) {
      // a rational curve's speed varies more along it (the quarter circle (1, 1, 2): 2 to 1):
      // 8 pieces keep the drawn arc within about 3e-5 of its radius (4e-4 with 4)
      hermite_pieces(c, weights, weights.empty() ? 4 : 8);
    } else if (n <= 1) {
      text_ += 'L';
      point(c.back());
    } else if (n == 2) {
      text_ += 'Q';
      point(c.poles[1]);
      text_ += ' ';
      point(c.poles[2]);
    } else {
      cubic(c.poles[1], c.poles[2], c.poles[3]);
    }
  }
  void close() { text_ += 'Z'; }
  const std::string& str() const { return text_; }

 private:
  void cubic(const Point2& a, const Point2& b, const Point2& c) {
    text_ += 'C';
    point(a);
    text_ += ' ';
    point(b);
    text_ += ' ';
    point(c);
  }
  // Drawing only: the pieces [k/n, (k+1)/n], each as the cubic with the piece's exact end
  // points and end tangents (c' / (3n) at both ends: a piece's own derivative over 3).
  void hermite_pieces(const BezierCurve& c, const std::vector<Rational>& weights, int n) {
    const Rational h(1, 3 * n);
    Point2 a = c.front(), da = derivative_at(c, weights, Rational(0));  // the piece's start, carried on
    for (int k = 1; k <= n; ++k) {
      const Rational t(k, n);
      const Point2 b = k == n ? c.back() : evaluate(c, weights, t), db = derivative_at(c, weights, t);
      cubic(a + h * da, b - h * db, b);
      a = b;
      da = db;
    }
  }
  int digits_;
  std::string text_;
};

std::string element_path(const Mesh& mesh, bool rational, std::size_t t, int digits) {
  PathText p(digits);
  if (!rational) {
    const BezierTriangle e = mesh.element(t);
    p.move(e.net[triangle_corner_index(e.degree, 0)]);
    for (int l = 0; l < 3; ++l) p.curve(BezierCurve(edge_net(e, l)));
  } else {
    const RationalBezierTriangle e = mesh.rational_element(t);
    p.move(e.poles.net[triangle_corner_index(e.poles.degree, 0)]);
    for (int l = 0; l < 3; ++l) {
      RationalBezierCurve c = edge_curve(e, l);
      const bool unit = std::all_of(c.weights.begin(), c.weights.end(), [](const Rational& w) { return w == 1; });
      p.curve(BezierCurve(std::move(c.poles)), unit ? std::vector<Rational>{} : c.weights);
    }
  }
  p.close();
  return p.str();
}

std::string hex2(long v) {
  const char* h = "0123456789abcdef";
  v = std::clamp(v, 0L, 255L);
  return {h[v / 16], h[v % 16]};
}

std::string num(const Rational& r) { return to_decimal(r, 6); }

}  // namespace

std::string color_ramp(const Rational& t_in) {
  const Rational t = std::clamp(t_in, Rational(0), Rational(1));
  // green (40, 170, 60) -> yellow (240, 200, 40) -> red (210, 40, 40)
  auto mix = [](long a, long b, const Rational& s) {
    return static_cast<long>(round_half_even(Rational(a) + (Rational(b) - a) * s));
  };
  long r, g, b;
  if (t <= Rational(1, 2)) {
    const Rational s = 2 * t;
    r = mix(40, 240, s), g = mix(170, 200, s), b = mix(60, 40, s);
  } else {
    const Rational s = 2 * t - 1;
    r = mix(240, 210, s), g = mix(200, 40, s), b = mix(40, 40, s);
  }
  std::string c(1, '#');  // appended: GCC 12 warns falsely on "#" + std::string
  c += hex2(r);
  c += hex2(g);
  c += hex2(b);
  return c;
}

Rational log2_lower(const Integer& x, int bits) {
  if (x < 1) return Rational(0);
  const long e = floor_log2(Rational(x));
  Rational y = Rational(x) / power_of_two(e);  // in [1, 2)
  Rational result(e);
  Rational place(1, 2);
  for (int k = 0; k < bits; ++k, place /= 2) {
    y = floor_to_dyadic(y * y, bits + 8);  // rounding down keeps the result a lower bound
    if (y >= 2) {
      result += place;
      y /= 2;
    }
  }
  return result;
}

void write_mesh_picture(std::ostream& out, const Mesh& mesh, const MeshPicture& pic) {
  std::vector<Point2> all = mesh.points;
  if (pic.curves)
    for (const auto& c : pic.curves->curves) all.insert(all.end(), c.curve.poles.begin(), c.curve.poles.end());
  Rational x0(0), x1(1), y0(0), y1(1);
  if (!all.empty()) {
    x0 = x1 = all[0].x;
    y0 = y1 = all[0].y;
    for (const auto& p : all) {
      x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
      y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
    }
  }
  Rational w = x1 - x0, h = y1 - y0;  // bounding box of everything drawn
  if (w == 0) w = h == 0 ? Rational(1) : h;
  if (h == 0) h = w;
  const Rational pad = std::max(w, h) / 25;
  const Rational vx = x0 - pad, vy = -y1 - pad, vw = w + 2 * pad, vh = h + 2 * pad;
  const Rational stroke = std::max(vw, vh) / 1500;
  // Pixel frame outside, mesh coordinates inside a nested <svg>: legend text is sized in
  // pixels (text sized in tiny user units renders badly in some viewers).
  const long legend_px = pic.legend.empty() ? 0 : 22 * static_cast<long>(pic.legend.size()) + 10;
  const long height_px = static_cast<long>(round_half_even(Rational(pic.width_px) * vh / vw));
  const int d = pic.digits;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << pic.width_px << "\" height=\"" << height_px + legend_px
      << "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  if (!pic.legend.empty()) {
    out << "<g font-family=\"sans-serif\" font-size=\"15\" fill=\"black\">\n";
    for (std::size_t k = 0; k < pic.legend.size(); ++k)
      out << "<text x=\"12\" y=\"" << 22 * static_cast<long>(k) + 22 << "\">" << xml_escape(pic.legend[k]) << "</text>\n";
    out << "</g>\n";
  }
  out << "<svg x=\"0\" y=\"" << legend_px << "\" width=\"" << pic.width_px << "\" height=\"" << height_px
      << "\" viewBox=\"" << to_decimal(vx, d) << ' ' << to_decimal(vy, d) << ' ' << to_decimal(vw, d) << ' '
      << to_decimal(vh, d) << "\">\n";
  const bool rational = mesh.is_rational();  // a scan of the weights: once
  out << "<g stroke=\"#333333\" stroke-width=\"" << to_decimal(stroke, 4) << "\" stroke-linejoin=\"round\">\n";
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const std::string fill = t < pic.fill.size() && !pic.fill[t].empty() ? pic.fill[t] : "#dddddd";
    out << "<path d=\"" << element_path(mesh, rational, t, d) << "\" fill=\"" << fill << "\"><title>element " << t
        << "</title></path>\n";
  }
  out << "</g>\n<g fill=\"none\" stroke-width=\"" << to_decimal(stroke * 3, 4) << "\" stroke-linejoin=\"round\">\n";
  for (std::size_t t = 0; t < mesh.triangles.size() && t < pic.highlight.size(); ++t)
    if (!pic.highlight[t].empty())
      out << "<path d=\"" << element_path(mesh, rational, t, d) << "\" stroke=\"" << pic.highlight[t] << "\"/>\n";
  out << "</g>\n";
  if (pic.curves) {
    out << "<g fill=\"none\" stroke=\"black\" stroke-width=\"" << to_decimal(stroke * 4, 4)
        << "\" stroke-linecap=\"round\">\n";
    for (const auto& c : pic.curves->curves) {
      PathText p(d);
      p.move(c.curve.front());
      p.curve(c.curve, c.weights);
      out << "<path d=\"" << p.str() << "\"><title>curve " << c.id << "</title></path>\n";
    }
    out << "</g>\n";
  }
  out << "</svg>\n";  // the nested mesh frame
  out << "</svg>\n";
}

void write_histogram_picture(std::ostream& out, const std::vector<HistogramPanel>& panels, const std::string& title) {
  // Pixel layout (integers): each panel 900 x 300 plus margins.
  const long panel_w = 900, panel_h = 300, left = 70, top = 60, gap = 110;
  const long total_h = top + static_cast<long>(panels.size()) * (panel_h + gap);
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\""
      << panel_w + left + 40 << "\" height=\"" << total_h << "\" font-family=\"sans-serif\" font-size=\"13\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << left << "\" y=\"28\" font-size=\"17\">" << xml_escape(title) << "</text>\n";
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const HistogramPanel& hp = panels[p];
    const long y_base = top + static_cast<long>(p) * (panel_h + gap) + panel_h;
    std::size_t max_count = 1;
    for (const auto& s : hp.counts)
      for (std::size_t c : s) max_count = std::max(max_count, c);
    const Rational scale_top = log2_lower(Integer(max_count) + 1) + Rational(1, 2);
    auto bar_h = [&](std::size_t c) { return Rational(panel_h) * log2_lower(Integer(c) + 1) / scale_top; };
    out << "<g>\n<text x=\"" << left << "\" y=\"" << y_base - panel_h - 10 << "\" font-size=\"15\">"
        << xml_escape(hp.title) << "</text>\n";
    // Axes and log ticks 1, 10, 100, ...
    out << "<line x1=\"" << left << "\" y1=\"" << y_base << "\" x2=\"" << left + panel_w << "\" y2=\"" << y_base
        << "\" stroke=\"black\"/>\n<line x1=\"" << left << "\" y1=\"" << y_base << "\" x2=\"" << left << "\" y2=\""
        << y_base - panel_h << "\" stroke=\"black\"/>\n";
    for (std::size_t tick = 1; tick <= max_count * 10; tick *= 10) {
      const Rational y = Rational(y_base) - bar_h(tick);
      if (y < Rational(y_base - panel_h)) break;
      out << "<line x1=\"" << left - 5 << "\" y1=\"" << num(y) << "\" x2=\"" << left + panel_w << "\" y2=\"" << num(y)
          << "\" stroke=\"#cccccc\"/><text x=\"" << left - 8 << "\" y=\"" << num(y + 4)
          << "\" text-anchor=\"end\">" << tick << "</text>\n";
    }
    const std::size_t bins = hp.bin_labels.size(), series = hp.counts.size();
    if (bins > 0 && series > 0) {
      const Rational bin_w = Rational(panel_w) / static_cast<long>(bins);
      const Rational bar_w = bin_w * Rational(8, 10) / static_cast<long>(series);
      for (std::size_t b = 0; b < bins; ++b) {
        const Rational bx = Rational(left) + bin_w * static_cast<long>(b) + bin_w / 10;
        for (std::size_t s = 0; s < series; ++s) {
          const std::size_t c = b < hp.counts[s].size() ? hp.counts[s][b] : 0;
          if (c == 0) continue;
          const Rational hh = bar_h(c);
          out << "<rect x=\"" << num(bx + bar_w * static_cast<long>(s)) << "\" y=\"" << num(Rational(y_base) - hh)
              << "\" width=\"" << num(bar_w) << "\" height=\"" << num(hh) << "\" fill=\""
              << (s < hp.colors.size() ? hp.colors[s] : std::string("#888888")) << "\"><title>"
              << xml_escape(hp.series[s] + " " + hp.bin_labels[b] + ": " + std::to_string(c)) << "</title></rect>\n";
        }
        if (b % std::max<std::size_t>(1, bins / 10) == 0)
          out << "<text x=\"" << num(bx) << "\" y=\"" << y_base + 16 << "\" font-size=\"11\">"
              << xml_escape(hp.bin_labels[b]) << "</text>\n";
      }
    }
    for (std::size_t s = 0; s < hp.series.size(); ++s) {
      const long lx = left + panel_w - 260 + static_cast<long>(s) * 90;
      out << "<rect x=\"" << lx << "\" y=\"" << y_base - panel_h - 24 << "\" width=\"12\" height=\"12\" fill=\""
          << (s < hp.colors.size() ? hp.colors[s] : std::string("#888888")) << "\"/><text x=\"" << lx + 16
          << "\" y=\"" << y_base - panel_h - 13 << "\">" << xml_escape(hp.series[s]) << "</text>\n";
    }
    out << "<text x=\"" << left + panel_w / 2 << "\" y=\"" << y_base + 40 << "\" text-anchor=\"middle\">"
        << "bins (lower edge); bar height: log(1 + count)</text>\n</g>\n";
  }
  out << "</svg>\n";
}

}  // namespace certmesh::io
