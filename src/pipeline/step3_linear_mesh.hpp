// src/pipeline/step3_linear_mesh.hpp — (internal) step 3 of Sec. 5.2: the linear mesh
// constrained by all envelope segments, refined with Chew's algorithm.
//
//  - Every envelope triangle's three edges become constraints of one exact CDT (owners:
//    element index * 4 + local edge); envelopes are disjoint by step 2, so a conflict
//    here is a bug and is reported as such. In box mode the padded box's sides are
//    constraints too (owners kBoxOwner + k).
//  - Faces: flood fill across all edges except those on input curves (and the box sides).
//    A face is kept iff the curve sides around it are domain sides (`domain`, from
//    domain/domain_sides.hpp; box sides count their inner side); each kept face is a
//    region (region tag r + 1 in the CDT, 0 outside). Every face must get one answer:
//    with envelopes on the domain side only, a curve that bulges past its straight edge
//    around another part of the input can break that; the outcome then names the curve
//    and has no mesh (the caller envelopes both sides, which cannot fail that way).
//  - Chew refinement inside the kept faces: angles >= phi inside envelopes (step 4 warps
//    those triangles, and mu_g of Sec. 5.4.1 assumes phi there), >= phi_l outside (Fig. 26's
//    phi_l: nothing is warped there, the element is its linear triangle, whose MIPS is at
//    most mu_phi(phi_l) <= mu; Sec. 7 notes this freedom); small angles exempt only at input
//    corners sharper than both.
#pragma once

#include "envelope_set.hpp"
#include "mesh_params.hpp"
#include "certmesh/pipeline/observer.hpp"

#include "certmesh/cdt/triangulation.hpp"
#include "certmesh/model/mesh.hpp"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace certmesh::pipeline {

inline constexpr cdt::ConstraintOwner kBoxOwner = 0xFFFFFFF0u;

// One envelope triangle (curve or corner) as steps 3 and 4 use it; points into an
// EnvelopeSet that must outlive it.
struct EnvelopeElement {
  const envelope::EnvelopeTriangle* tri = nullptr;
  std::array<std::optional<EdgeOnCurve>, 3> on_curve;
  ElementTag tag = ElementTag::Curve;
  // Corner triangles: the warp MIPS limit they meet (CornerTriangle::mips_limit; none:
  // exempt from mu). Curve envelopes meet MeshParams::mu_g.
  std::optional<Rational> corner_mips_limit;
  bool exempt() const { return tag == ElementTag::Corner && !corner_mips_limit; }
};

struct LinearMesh {
  cdt::Triangulation cdt;                 // region tag r + 1 for region r, 0 outside
  std::vector<EnvelopeElement> elements;  // curve envelopes, then corner triangles
  bool box_mode = false;
  std::array<Point2, 4> box;              // box mode: the padded box, CCW
};

struct LinearMeshOutcome {
  std::optional<LinearMesh> mesh;
  std::string face_mismatch;  // set when mesh is empty: which curve's edges failed the check
};

// The CDT of the envelope segments with its faces classified (before refinement).
LinearMeshOutcome constrained_linear_mesh(const CurveNetwork& net, const EnvelopeSet& env, const DomainSides& domain,
                                          bool box_mode, ElementStats& stats);

// Per domain triangle of the CDT, the envelope element it lies in (kNone: outside every
// envelope, a free element).
std::vector<std::size_t> envelope_of_triangles(const LinearMesh& m);

// The certified MIPS bound of a free element (its straight triangle, MIPS^2 = lin2), as
// step 4 writes it: the square root rounded up on a 2^-32 grid.
Rational free_mips_upper(const Rational& lin2);

// Marks the triangles inside envelopes by negating their region tags (while steps that
// insert or remove points run: new triangles take the tag of those they replace, so the
// marks follow), and takes the marks off again.
void mark_envelope_interiors(LinearMesh& m);
void unmark_envelope_interiors(LinearMesh& m);

// Chew's refinement of the kept faces; LimitError beyond --max-elements Steiner points, at
// the time limit, or when a coordinate needs more than --max-bits bits.
void refine_linear_mesh(LinearMesh& mesh, const MeshParams& params, ElementStats& stats, const RunObserver& observer);

}  // namespace certmesh::pipeline
