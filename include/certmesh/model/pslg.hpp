// certmesh/model/pslg.hpp — a planar straight line graph (PSLG) as Shewchuk's Triangle
// describes it in a .poly file: vertices, segments between them, hole points and region
// points. Plain data, exactly as read; validation lives in the reader (io/triangle_files.hpp).
//
// Conventions
//  - Indices are 0-based in memory (vertices[i], segments[s]); `first_index` (0 or 1)
//    is the numbering of the file, kept so that output files number from the same base
//    and messages quote the numbers the user wrote.
//  - Boundary markers are integers; 0 means "no marker" (Triangle's convention: output
//    markers are derived from the segments, see triangle_files.hpp).
//  - Coordinates and attributes are exact Rationals (decimals read exactly).
//
//        v3 -------- s2 -------- v2         hole point h: every triangle reachable from
//        |                        |         it without crossing a segment is removed
//        s3    h .   [hole]       s1        region point r: the triangles reachable from
//        |                  r .   |         it get attribute r.attribute
//        v0 -------- s0 -------- v1
//
// This is the input of the linear refinement stage (paper Sec. 5.2, steps 2e and 3) when
// it is used alone, as the `certmesh pslg` command.
#pragma once

#include "certmesh/geom/point.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace certmesh {

struct PslgVertex {
  Point2 p;
  std::vector<Rational> attributes;  // Pslg::attribute_count values
  long long marker = 0;
  int source_line = 0;               // 1-based line in its file (0: not from a file)
};

struct PslgSegment {
  std::size_t a = 0, b = 0;  // 0-based vertex indices
  long long marker = 0;
  int source_line = 0;
};

struct PslgRegion {
  Point2 p;                          // a point strictly inside the region
  Rational attribute;
  std::optional<Rational> max_area;  // Triangle's per-region area constraint (if > 0)
  int source_line = 0;
};

struct Pslg {
  std::string source_name;      // file name, for messages
  std::string vertex_source;    // the file the vertices came from (.poly or a .node beside it)
  int first_index = 0;          // numbering base of the file: 0 or 1
  std::size_t attribute_count = 0;
  bool has_vertex_markers = false;
  bool has_segment_markers = false;
  std::vector<PslgVertex> vertices;
  std::vector<PslgSegment> segments;
  std::vector<Point2> holes;
  std::vector<PslgRegion> regions;
};

}  // namespace certmesh
