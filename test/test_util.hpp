// test/test_util.hpp — small helpers shared by the doctest suites.
#pragma once

#include "certmesh/bezier/barycentric.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/io/mesh_json.hpp"
#include "certmesh/model/curve_input.hpp"

#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace certmesh::test {

// The message of the InputError that f throws ("" when none is thrown).
template <class F>
std::string input_error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The exact mesh JSON text of m, as `certmesh mesh` writes it (for byte comparisons).
inline std::string mesh_json_text(const Mesh& m) {
  std::ostringstream s;
  io::write_mesh_json(s, m);
  return s.str();
}

inline bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// A straight input curve from (x0, y0) to (x1, y1).
inline InputCurve segment(long long id, Rational x0, Rational y0, Rational x1, Rational y1) {
  return InputCurve{id, BezierCurve(std::vector<Point2>{Point2(x0, y0), Point2(x1, y1)}), 0};
}

// A closed polygon as segments through the given corners (divided by scale) in order.
inline void add_polygon(CurveInput& in, const std::vector<std::pair<int, int>>& corners, int scale = 1) {
  for (std::size_t k = 0; k < corners.size(); ++k) {
    const auto [x0, y0] = corners[k];
    const auto [x1, y1] = corners[(k + 1) % corners.size()];
    in.curves.push_back(segment(static_cast<long long>(in.curves.size()), Rational(x0, scale), Rational(y0, scale),
                                Rational(x1, scale), Rational(y1, scale)));
  }
}

// The barycentrics (i, j, q - i - j) / q of the domain: a lattice of exact sample points.
inline std::vector<Bary> sample_barycentrics(int q) {
  std::vector<Bary> out;
  for (int i = 0; i <= q; ++i)
    for (int j = 0; i + j <= q; ++j) out.push_back({Rational(i, q), Rational(j, q), Rational(q - i - j, q)});
  return out;
}

}  // namespace certmesh::test
