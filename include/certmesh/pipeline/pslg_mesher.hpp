// certmesh/pipeline/pslg_mesher.hpp — a quality mesh of a PSLG (Triangle's -pq), exactly.
//
// Paper Sec. 5.2 steps 2e and 3 on their own: the linear stage of the mesher
// applied to a plain PSLG, so that it can be compared one to one with `triangle -pq28.6`.
// Shared by `certmesh pslg` (src/cli/cmd_pslg.cpp) and bench/bench_pslg.cpp.
//
//   Pslg --scale by s--> integer coordinates --CDT in padded box--> segments as constraints
//        --regions (Triangle's rule: box-connected part and hole-seeded parts removed)-->
//        Chew refinement of the domain --> output vertices/triangles/segments / s
//
// Decisions
//  - Exact similarity: all coordinates are multiplied by s, the lcm of the denominators of
//    the vertex coordinates (decimals -> integers), so the CDT kernel runs on its integer
//    fast path; angles are unchanged, areas scale by s^2, output is divided by s again.
//  - Box: the bounding box of the vertices enlarged by half its larger side on every side
//    (rounded outward to integers), so every input point is strictly inside.
//  - A vertex in the interior of a segment splits it there (Triangle does the same; the
//    reader already rejected crossings). Both pieces keep the segment's marker.
//  - Output vertex numbering: the input vertices first, in input order and numbering base
//    (also those in holes, as Triangle keeps them unless -j), then the Steiner points in
//    insertion order. Triangles are counter-clockwise.
//  - Markers follow Triangle (its documented rules): an output segment gets the first
//    nonzero marker of the input segments it lies on, else 1 on the domain boundary, else 0;
//    a vertex keeps a nonzero input marker, else takes a nonzero marker of a segment it lies
//    on (the first in output order), else 1 on the boundary, else 0.
//  - Vertex attributes of Steiner points are interpolated linearly (exactly) over the
//    constrained Delaunay triangulation of the input, before refinement (Triangle
//    interpolates in the mesh at insertion time, so its values can differ slightly).
//  - Regional attributes: each triangle gets the attribute of the first region point lying
//    in its region (0 when none); regional area constraints are not supported (warning).
#pragma once

#include "certmesh/cdt/refine.hpp"
#include "certmesh/geom/angle.hpp"
#include "certmesh/model/pslg.hpp"

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace certmesh::pipeline {

struct PslgMeshOptions {
  Rational tan_min_angle = kDefaultTanPhi;  // 109/200, just below 28.6°
  std::optional<Rational> max_area;             // in input units
  std::size_t max_inserted_points = 10'000'000;  // LimitError beyond (also predicted from max_area)
  std::optional<long long> time_limit_seconds;    // LimitError once passed
  int rounding_k = 20;
  bool offcenters = false;  // Üngör's off-centers instead of circumcenters (cdt/refine.hpp)
};

struct PslgMesh {
  // Output vertices, output segments (subsegments of the input, with markers), the input's
  // holes and regions; numbering base and attribute count of the input.
  Pslg output;
  std::vector<std::array<std::size_t, 3>> triangles;  // CCW, 0-based into output.vertices
  std::vector<Rational> triangle_attributes;          // one per triangle iff input has regions
  cdt::RefineStats stats;
  std::size_t steiner_points = 0;
  Rational scale;                     // the similarity factor s
  std::vector<std::string> warnings;  // e.g. ignored regional area constraints
  long long triangulate_ms = 0, refine_ms = 0, collect_ms = 0;
};

// Throws InputError (segment conflicts, naming the segments and lines), LimitError (too many
// Steiner points). `input` must have been validated (io::validate_pslg).
PslgMesh mesh_pslg(const Pslg& input, const PslgMeshOptions& options);

// The largest d in tenths of a degree such that every triangle of `mesh` passes the exact
// test "all angles >= d" with a rational tan bound above tan(d) (so the printed d is <= the
// true smallest angle). Returns d (a multiple of 1/10, 0 when nothing better is proven).
// Exact tests, one pass per step of a binary search over d; after the first failing step
// only the triangles that failed there are tested again (the others pass at every lower d).
Rational certified_min_angle_degrees(const PslgMesh& mesh);

}  // namespace certmesh::pipeline
