// bench/gen_wavy_pslg.cpp — writes the benchmark PSLG of bench/README.md: a wavy closed outer loop
// with four wavy hole loops, 1000 segments in all, coordinates as 4-decimal numbers.
//
//   usage: gen_wavy_pslg [OUT.poly]        (default: standard output)
//
// Deterministic on every machine: the waves use Bhaskara's rational approximation of the
// sine in degrees, sin(d) ~ 4 d (180 - d) / (40500 - d (180 - d)) for 0 <= d <= 180, in
// exact arithmetic, and each coordinate is rounded to 4 decimals exactly. The committed
// test/data/pslg/wavy1000.poly is its output.
//
//   outer loop: r(theta) = 10 + 0.6 sin(12 theta), 600 segments, marker 2
//   hole h:     centre (+-4.5, +-4.5), r = 1.5 + 0.2 sin(7 theta), 100 segments, marker 3+h
#include "certmesh/exact/bits.hpp"
#include "certmesh/io/atomic_file.hpp"
#include "certmesh/io/triangle_files.hpp"

#include <iostream>
#include <string>

using certmesh::Point2;
using certmesh::Rational;

namespace {

// Bhaskara's sine for any angle in degrees (reduced to [0, 360)).
Rational approximate_sin_degrees(Rational d) {
  const Rational full(360);
  while (d < 0) d += full;
  while (d >= full) d -= full;
  const bool negative = d >= 180;
  if (negative) d -= 180;
  const Rational p = d * (Rational(180) - d);
  const Rational s = Rational(4) * p / (Rational(40500) - p);
  return negative ? Rational(-s) : s;
}

Rational approximate_cos_degrees(const Rational& d) { return approximate_sin_degrees(d + 90); }

Rational four_decimals(const Rational& x) {
  return Rational(certmesh::round_half_even(x * 10000), 10000);
}

// A closed wavy loop of n vertices around `centre`: r = radius + amplitude sin(waves theta).
void add_loop(certmesh::Pslg& g, const Point2& centre, const Rational& radius,
              const Rational& amplitude, int waves, int n, long long marker) {
  const std::size_t first = g.vertices.size();
  for (int k = 0; k < n; ++k) {
    const Rational theta = Rational(360 * k, n);
    const Rational r = radius + amplitude * approximate_sin_degrees(theta * waves);
    certmesh::PslgVertex v;
    v.p = Point2(four_decimals(centre.x + r * approximate_cos_degrees(theta)),
                 four_decimals(centre.y + r * approximate_sin_degrees(theta)));
    g.vertices.push_back(v);
  }
  for (int k = 0; k < n; ++k) {
    g.segments.push_back({first + static_cast<std::size_t>(k),
                          first + static_cast<std::size_t>((k + 1) % n), marker, 0});
  }
}

}  // namespace

int main(int argc, char** argv) {
  certmesh::Pslg g;
  g.source_name = "wavy1000.poly";
  g.has_segment_markers = true;
  add_loop(g, Point2(Rational(0), Rational(0)), Rational(10), Rational(3, 5), 12, 600, 2);
  const Rational c(9, 2);
  const Point2 centres[4] = {{c, c}, {-c, c}, {-c, -c}, {c, -c}};
  for (int h = 0; h < 4; ++h) {
    add_loop(g, centres[h], Rational(3, 2), Rational(1, 5), 7, 100, 3 + h);
    g.holes.push_back(centres[h]);
  }
  // Refuse to write anything the reader would reject (crossings after rounding, ...).
  certmesh::io::validate_pslg(g);
  const std::string text =
      "# wavy1000.poly: 1000-segment wavy PSLG with 4 holes (bench/gen_wavy_pslg.cpp)\n" +
      certmesh::io::format_poly(g, certmesh::io::NumberStyle::Decimal17, true);
  if (argc > 1) {
    certmesh::io::write_file_atomically(argv[1], [&](std::ostream& os) { os << text; });
  } else {
    std::cout << text;
  }
  return 0;
}
