// certmesh/verify/verify_mesh.hpp — the oracle: certification and conformity of any
// higher-order triangle mesh (ours or anyone's), as a structured report.
//
//   per element   validity with a witness, certified enclosures of the scaled Jacobian and
//                 of max MIPS, the requested bounds, the file's own claims (element_check)
//   mesh-wide     shared edges (edge_conformity), with input curves the exact conformity of
//                 curve_edges and the cover of every curve (curve_conformity; for the line
//                 elements of Lagrange files line_conformity), and the exact
//                 area: the sum of the integrals of det J (bezier/jacobian.hpp signed_area)
//
// Rational elements (Mesh::point_weights): validity, bounds and claims by
// quality/rational_certificate.hpp; shared edges must agree in poles and weights
// (edge_conformity); curve conformity (--curves) is not available for them yet.
//
// With max_edge: the exact corner-to-corner distances of every element are compared.
// pass(): every element certified valid, every requested bound and claim proven, edges
// conforming and, with curves, curve edges (or, for Lagrange files, line elements:
// verify/line_conformity.hpp) conforming. Undecided counts as not passing.
// MIPS relative to the equilateral triangle; mu is not asked of elements flagged
// sharp_corner (FORMATS.md; our Gmsh and VTK files carry the flag too) and, in exact JSON of
// older writers without the flag, of elements tagged corner (element_exempt_from_mu).
#pragma once

#include "certmesh/model/curve_input.hpp"
#include "certmesh/model/mesh.hpp"
#include "certmesh/verify/curve_conformity.hpp"
#include "certmesh/verify/edge_conformity.hpp"
#include "certmesh/verify/element_check.hpp"
#include "certmesh/verify/line_conformity.hpp"

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace certmesh::verify {

struct VerifyOptions {
  std::optional<Rational> rho, mu;  // bounds to prove for every element (mu: not exempt ones)
  std::optional<Rational> max_edge;  // every element's corners at most this far apart (exact)
  bool check_claims = true;         // re-prove each element's sj_lower / mips_upper
  bool tags_known = true;           // element tags and curve_edges are meaningful
  int depth = 10;                   // adaptive subdivision levels
  const CurveInput* curves = nullptr;  // the input, for curve conformity (may be null)
  // Input curves that need not be covered all (a drawing's stroke-only curves outside every
  // filled shape, pieces between unfilled areas: domain/prepare.hpp curves_not_required);
  // their curve_edges must still be exact. Empty: every curve must be covered.
  std::vector<bool> curves_not_required;
  // The line elements of a Lagrange file (MSH), checked against `curves` by the half-ulp
  // rule of verify/line_conformity.hpp instead of curve_edges (null: none).
  const std::vector<LineElement>* lines = nullptr;
  int line_depth = 160;  // subdivision levels per node search (binary64 cells are ~2^-53 wide)
  // Threads for the per-element certificates (exact/parallel.hpp); the report does not
  // depend on it. 1: none started.
  unsigned threads = 1;
};

// Totals over a set of elements.
struct QualitySummary {
  std::size_t elements = 0, not_valid = 0;  // not_valid: invalid or undecided
  std::optional<Rational> min_sj;    // smallest certified lower bound (0 for invalid)
  std::optional<Rational> max_mips;  // largest certified upper bound
  bool mips_unbounded = false;       // some element has no finite MIPS bound

  void add(const ElementCheck& e);
};

// One finding about one element, in words ("not valid: det J = -1/8 <= 0 at ...").
struct ElementFinding {
  std::size_t element = 0;
  std::string what;
};

struct VerifyReport {
  std::vector<ElementCheck> elements;       // per element, in mesh order
  QualitySummary all;
  std::map<std::string, QualitySummary> per_tag;  // "corner", "curve", "free" (or "all")
  std::size_t invalid = 0, validity_undecided = 0;
  std::size_t rho_failed = 0, rho_undecided = 0, mu_failed = 0, mu_undecided = 0;
  std::size_t claims_verified = 0, claims_refuted = 0, claims_undecided = 0;
  std::size_t size_failed = 0;              // elements with corners farther apart than max_edge
  std::vector<ElementFinding> findings;     // every element finding, in mesh order
  EdgeConformity edges;
  std::optional<CurveConformity> curves;    // with VerifyOptions::curves (no lines)
  std::optional<LineConformity> lines;      // with VerifyOptions::curves and lines
  // Exact, the sum of the elements' signed areas; none for rational elements (the integral
  // of D / w^3 is not a polynomial one).
  std::optional<Rational> area;

  bool pass() const;
};

// InputError for a mesh without triangles.
VerifyReport verify_mesh(const Mesh& mesh, const VerifyOptions& options);

}  // namespace certmesh::verify
