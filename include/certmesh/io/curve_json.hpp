// certmesh/io/curve_json.hpp — the curve JSON input (FORMATS.md; TriWild / Bézier Guarding).
//
//   [{"type": "BezierCurve", "curve_id": 0, "degree": 3, "poles": [[x, y], ...]},
//    {"type": "Line", "start": [x, y], "end": [x, y]},
//    {"type": "RationalBezier", "poles": [[x, y], ...], "weights": [w, ...]}]
//
// RationalBezier (TriWild's type name; its spelling "weigths" is accepted for "weights", not
// both): one weight per pole, each > 0; refused by name otherwise, and when the curve is not
// regular (bezier/rational_curve.hpp). Equal weights give the polynomial curve (no weights).
//
// Numbers are exact as written ("0.1" is 1/10); "p/q" strings are accepted as coordinates.
// A stated degree must equal poles - 1. Rejected with an InputError naming file, line and
// curve (index and curve_id): fewer than 2 poles, all poles equal (zero-length curve),
// unknown type, missing fields, non-numeric coordinates. Fields paras and v_ids are ignored.
// Errors carry ErrorSite{file, line, curves}. Numbers over max_bits bits (numerator or
// denominator, exact/decimal.hpp) are a LimitError "--max-bits" naming file, line and value.
// Only the file's own structure is checked here; the domain (joints, crossings, regularity,
// paper Sec. 3.1) is validated by the pipeline.
#pragma once

#include "certmesh/exact/decimal.hpp"
#include "certmesh/model/curve_input.hpp"

#include <cstddef>
#include <ostream>
#include <string>
#include <string_view>

namespace certmesh::io {

CurveInput read_curve_json(const std::string& path, std::size_t max_bits = kDefaultMaxBits);

// Same, from text already in memory; `source_name` names it in messages.
CurveInput parse_curve_json(std::string_view text, const std::string& source_name,
                            std::size_t max_bits = kDefaultMaxBits);

// Writes curves so that read_curve_json gives them back exactly: every curve as a
// "BezierCurve" (or "RationalBezier" with "weights") with its curve_id, integers as numbers,
// other rationals as "p/q" strings.
void write_curve_json(std::ostream& out, const CurveInput& input);

}  // namespace certmesh::io
