// certmesh/io/triangle_files.hpp — Shewchuk's Triangle file formats: read .poly (and a
// .node beside it), write .node, .ele and .poly, so that `certmesh pslg` can be compared
// one to one with `triangle -pq28.6`.
//
// Formats (as documented for Triangle 1.6; one record per line, '#' starts a comment,
// blank lines are skipped, fields are separated by blanks or tabs):
//   .node   <#vertices> <dim = 2> <#attributes> <#markers 0|1>
//           <vertex#> <x> <y> [attributes...] [marker]
//   .poly   a vertex section as in .node (or "0 2 A M": the vertices are in NAME.node)
//           <#segments> <#markers 0|1> / <segment#> <endpoint> <endpoint> [marker]
//           <#holes> / <hole#> <x> <y>
//           optional: <#regions> / <region#> <x> <y> <attribute> [<max area>]
//   .ele    <#triangles> <3> <#attributes> / <triangle#> <n0> <n1> <n2> [attributes...]
//           (n0, n1, n2 counter-clockwise)
// Numbering starts at 0 or 1: the first vertex number decides and every later number in
// the file (vertex numbers, segment endpoints) uses the same base; outputs keep it.
//
// Reader decisions (all violations are InputError "FILE:LINE: what, which item"):
//  - vertex numbers must be consecutive; segment, hole and region numbers are not
//    checked (Triangle ignores them); fields after the expected ones are ignored
//    (Triangle does the same); content after the last section is an error (it usually
//    means a wrong count).
//  - numbers are read exactly (exact/decimal.hpp: 0.1 is 1/10; "p/q" is accepted, so
//    files written with NumberStyle::Exact read back exactly); one over max_bits bits
//    (numerator or denominator) is a LimitError "--max-bits" naming FILE:LINE and the value.
//  - errors carry ErrorSite{file, line}.
//  - a region's max area <= 0 or missing means "no constraint" (Triangle's convention).
//  - validation after reading: duplicate points (both vertex numbers), zero-length
//    segments, and segments that cross (interiors meet in exactly one point; both segment
//    numbers and the crossing point) are errors. A vertex in the interior of a segment
//    and collinear overlapping segments are accepted, as Triangle accepts them: the mesher
//    splits the segment there (see src/cli/cmd_pslg.cpp).
//
// Writers format the whole file in memory first, then write it with
// write_file_atomically (io/atomic_file.hpp): a failure never leaves a partial file.
// Coordinates and attributes: correctly rounded decimals with 17 significant digits, or
// exact "p/q" (NumberStyle::Exact).
#pragma once

#include "certmesh/exact/decimal.hpp"
#include "certmesh/model/pslg.hpp"

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace certmesh::io {

// Parses .poly text. When its vertex section has 0 vertices, they are read from
// `node_text` (named `node_name` in messages); an empty node_name then is an InputError
// ("vertices are in a separate .node file"). Validates the result (see above).
Pslg parse_poly(std::string_view poly_text, const std::string& poly_name,
                std::string_view node_text = {}, const std::string& node_name = {},
                std::size_t max_bits = kDefaultMaxBits);

// Reads PATH (a .poly file) and, if needed, the .node file beside it (PATH with its
// ".poly" suffix replaced by ".node"). Missing or unreadable files are InputErrors.
Pslg read_poly_file(const std::string& path, std::size_t max_bits = kDefaultMaxBits);

// The checks parse_poly runs after reading: duplicate points, zero-length and crossing
// segments (sweep over x-sorted bounding boxes, exact segment_relation on candidates).
void validate_pslg(const Pslg& pslg);

enum class NumberStyle { Decimal17, Exact };

// One output triangle: 0-based vertex indices, counter-clockwise.
using TriangleNodes = std::array<std::size_t, 3>;

// A .node file of pslg's vertices (markers are written when pslg.has_vertex_markers).
std::string format_node(const Pslg& pslg, NumberStyle style);
// A .poly file. vertices_inline: the vertex section is written in full (an input file);
// otherwise "0 2 A M", the vertices being in the .node file beside it (Triangle's output
// style). Segment markers are written when pslg.has_segment_markers. Holes always, the
// regions section only when there are regions (max area -1 when none).
std::string format_poly(const Pslg& pslg, NumberStyle style, bool vertices_inline);
// A .ele file; `attributes` is empty (no attribute column) or has one value per triangle.
std::string format_ele(const std::vector<TriangleNodes>& triangles,
                       const std::vector<Rational>& attributes, int first_index,
                       NumberStyle style);

// Writes the (path, contents) files all together or not at all: inside an OutputGroup
// (io/atomic_file.hpp), the one open or else one of its own.
void write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files);

// Text of an exact number in an output file.
std::string format_number(const Rational& r, NumberStyle style);

}  // namespace certmesh::io
