// certmesh/cdt/refine.hpp — Chew's second Delaunay refinement on an exact CDT.
//
// Paper Sec. 5.2 step 3 (the linear part of the mesh, minimum angle phi, 28.6° in the paper).
// Chew 1993 "Guaranteed-quality mesh generation for curved surfaces"; Shewchuk 2002
// "Delaunay refinement algorithms for triangular mesh generation".
//
// A triangle of the domain is bad when some angle is < phi (exact test tan(phi) * max dot <=
// twice the area, geom/angle.hpp) or, with max_area, its area exceeds it. For a bad triangle t:
//
//     c = circumcenter(t) rounded to a dyadic grid within 2^-k r        (DESIGN.md: bit growth)
//     c must still be strictly inside t's circumcircle, else finer grids k + 8, k + 16, k + 24
//     are tried, and finally the exact circumcenter
//     walk from t to c:  visible      -> insert c (a deletable "free" vertex)
//                        blocked by s -> split subsegment s, delete the free vertices strictly
//                                        inside its diametral circle
//
// Visibility is decided for the rounded point: if rounding moved it behind (or onto) a segment,
// that segment is split. The exact center is then within 2^-k r of the segment, so it nearly
// encroaches it anyway; Chew's case analysis is unchanged up to that factor.
//
// Subsegment splits are dyadic: at the midpoint, or — for a subsegment with one end at a sharp
// input corner (two input segments meeting at < 60°) — on a concentric shell around that
// apex: at distance 2^j from it (2^j in (L/3, 2L/3], L the subsegment length, realised within
// relative 2^-30 along the input segment, so the points stay exactly on it). Shell points of the
// two segments of a corner are then (nearly) equidistant from the apex, and a bad triangle whose
// shortest edge joins two such points (distance ratio within 2^-10 of 1) is left alone: its small
// angle is caused by the input corner (Shewchuk's rule in Triangle; without it the splitting
// cascades). Such triangles are counted in RefineStats::exempt_triangles.
//
// Coordinates: every inserted point is dyadic relative to its neighbourhood: bit lengths are
// bounded by about log2(box / shortest edge) + k + the input's bits (RefineStats reports the max).
// Off-centers (RefineOptions::offcenters, Üngör 2009, what Triangle 1.6 inserts): for a triangle
// that is bad by its angle, the point on the bisector of its shortest edge pq at which the
// triangle over pq has angle exactly phi (src/cdt/offcenter.hpp), when that is nearer to pq
// than the circumcenter; exact with a rational scale below the irrational one, then rounded
// to the grid 2^-k |pq| and re-checked like a circumcenter (strictly inside the bad
// triangle's circumcircle, so that inserting it destroys that triangle; finer grids, then the
// exact point). Visibility and segment splitting are Chew's, unchanged. Default off:
// Üngör proves termination and size optimality for off-centers in Ruppert's algorithm
// (radius-edge bound sqrt 2, angles up to 20.7°); for Chew's 28.6° we know of no proof, so
// there the point limit (max_inserted_points) is the guard. Measured (bench/README.md): never
// more triangles on the PSLGs of test_refine (9% fewer in all), but 9% more on the wavy
// benchmark PSLG, where the largest-circumradius-first order suits circumcenters better.
//
// Order: largest circumradius first (kernel_circumradius_key), first-in-first-out among equal
// keys; fed in triangle-id order, so no pointer or hash order anywhere.
#pragma once

#include "certmesh/cdt/triangulation.hpp"
#include "certmesh/exact/number.hpp"

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace certmesh::cdt {

// Relative precision of shell radii: far below the 2^-10 equidistance tolerance, whatever k.
inline constexpr int kShellPrecisionBits = 30;

struct RefineOptions {
  Rational tan_min_angle = Rational(109, 200);  // phi = 28.59°, just below 28.6° (DESIGN.md)
  std::optional<Rational> max_area;             // optional area bound
  std::optional<Rational> max_edge;             // optional bound on every edge length
  std::size_t max_inserted_points = 10'000'000;  // safety limit -> LimitError
  std::string limit_name = "max_inserted_points";  // the caller's name for it, in the message
  // Called before every insertion (may throw, e.g. a time limit); may be empty.
  std::function<void()> on_insertion;
  int rounding_k = 20;                           // Steiner points within 2^-k r of the center
  // Which live triangles to refine; empty means region_tag(t) >= 0 (see apply_region_tags).
  std::function<bool(TriangleId)> in_domain;
  // With a value t, the sharp-corner exemption applies only at input corners whose angle is
  // below atan(t) (the curved mesher passes tan(phi): its envelope segments meet at >= phi,
  // so only real input corners sharper than phi may keep small angles); without, at every
  // input corner below 60° as in Triangle. Concentric shells are used below 60° either way.
  std::optional<Rational> tan_exempt_corner_below;
  // Off-centers instead of circumcenters for triangles with a small angle (see above).
  bool offcenters = false;
  // Per-triangle angle bounds: when set, triangle t must have all angles >= atan of
  // tan_min_angle_of(t) instead of tan_min_angle (the curved mesher asks phi inside envelopes,
  // which are warped, and a smaller angle outside them). Every value must be positive and at
  // most tan 28.6° for Chew's termination argument, which bounds each triangle's own
  // circumradius-to-shortest-edge ratio; off-centers use tan_min_angle's scale.
  std::function<const Rational&(TriangleId)> tan_min_angle_of;
  // The fine order key (2^-20 in log2 R^2, kernel_circumradius_key) also for dyadic points
  // beyond 62 bits, e.g. 17-digit input scaled to 111-bit integers (8% fewer triangles there);
  // off keeps the order that wide points had before (floor log2 R^2 only).
  bool fine_order_at_any_width = false;
};

struct RefineStats {
  std::size_t inserted_circumcenters = 0;
  std::size_t inserted_offcenters = 0;    // with RefineOptions::offcenters
  std::size_t split_segments = 0;
  std::size_t deleted_vertices = 0;
  std::size_t finer_rounding_retries = 0;  // rounded center left the circumcircle: k += 8
  std::size_t exact_center_fallbacks = 0;  // ... even with k + 24: exact center used
  std::size_t exempt_triangles = 0;        // bad triangles kept at sharp input corners (at end)
  std::size_t max_coordinate_bits = 0;     // largest bit_length of a live vertex coordinate
};

RefineStats refine(Triangulation& t, const RefineOptions& options);

// The core of the sharp-corner exemption: input segments (apex, end1) and (apex, end2) meet at
// an angle < 60°, and u, w (on them) are equidistant from the apex within relative 2^-10.
bool is_sharp_corner_pair(const Point2& apex, const Point2& end1, const Point2& end2,
                          const Point2& u, const Point2& w);

// The exemption for a triangle given the input segments (the constrained edges present when
// refinement started): its shortest edge (u, w) has u on one segment and w on another that
// share an end point and satisfy is_sharp_corner_pair. For tests and reports (linear in the
// number of segments).
bool is_sharp_corner_triangle(const Triangulation& t, TriangleId tri,
                              const std::vector<std::array<Point2, 2>>& input_segments);

}  // namespace certmesh::cdt
