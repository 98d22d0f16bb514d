// certmesh/cdt/ids.hpp — strong index types of the constrained Delaunay triangulation.
//
// VertexId and TriangleId are distinct types so that a vertex index can never be passed
// where a triangle index is expected. Both wrap a 32-bit slot index; kNone (all ones) is
// the sentinel for "no vertex / no triangle" (e.g. the neighbour beyond a box edge).
// Ids are stable: a vertex keeps its id until removed, a removed vertex's id is never reused;
// triangle slots are reused after a mutation (a TriangleId is only valid until the next one).
// Used by the CDT of paper Sec. 5.2 steps 2e/3 and the incremental test of Sec. 5.2.2.
#pragma once

#include <cstdint>
#include <functional>

namespace certmesh::cdt {

inline constexpr std::uint32_t kNoneIndex = 0xffffffffu;

struct VertexId {
  std::uint32_t value = kNoneIndex;
  constexpr bool valid() const { return value != kNoneIndex; }
  friend constexpr bool operator==(VertexId a, VertexId b) { return a.value == b.value; }
  friend constexpr bool operator!=(VertexId a, VertexId b) { return a.value != b.value; }
  friend constexpr bool operator<(VertexId a, VertexId b) { return a.value < b.value; }
};

struct TriangleId {
  std::uint32_t value = kNoneIndex;
  constexpr bool valid() const { return value != kNoneIndex; }
  friend constexpr bool operator==(TriangleId a, TriangleId b) { return a.value == b.value; }
  friend constexpr bool operator!=(TriangleId a, TriangleId b) { return a.value != b.value; }
  friend constexpr bool operator<(TriangleId a, TriangleId b) { return a.value < b.value; }
};

inline constexpr VertexId kNoVertex{};
inline constexpr TriangleId kNoTriangle{};

// The caller's tag for a constraint (e.g. an input segment index or a curve id).
using ConstraintOwner = std::uint32_t;

// Local indices of a triangle's vertices and edges go round 0 -> 1 -> 2 -> 0 (CCW).
inline constexpr int next_local(int i) { return i == 2 ? 0 : i + 1; }
inline constexpr int prev_local(int i) { return i == 0 ? 2 : i - 1; }

}  // namespace certmesh::cdt

template <>
struct std::hash<certmesh::cdt::VertexId> {
  std::size_t operator()(certmesh::cdt::VertexId v) const noexcept { return v.value; }
};
template <>
struct std::hash<certmesh::cdt::TriangleId> {
  std::size_t operator()(certmesh::cdt::TriangleId t) const noexcept { return t.value; }
};
