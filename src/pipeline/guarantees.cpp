// The mesher's promise on mu (pipeline/guarantees.hpp).
#include "certmesh/pipeline/guarantees.hpp"

#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/error.hpp"

#include <string>

namespace certmesh::pipeline {

namespace {

// The limitation behind a missing bound: free elements miss one only as projective maps
// beside curve points of weight != 1 (rational curves at the mesh order, step 4).
std::string why_uncertified(const MeshElement& e, const std::string& remedy) {
  if (e.tag == ElementTag::Free)
    return "a projective free element beside a weighted point of a rational curve at its own degree: --order one "
           "higher or " + remedy + " meshes it";
  return "a limitation of this version's corner envelopes: " + remedy + " meshes it; please report the input";
}

}  // namespace

bool misses_mu(const MeshElement& e, const Rational& mu) {
  return !e.sharp_corner && (!e.mips_upper || *e.mips_upper > mu);
}

void require_mu_away_from_sharp_corners(const Mesh& mesh, const Rational& mu) {
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const MeshElement& e = mesh.triangles[t];
    if (!misses_mu(e, mu)) continue;
    throw InputError("MIPS <= mu = " + to_decimal(mu, 6) + " could not be certified for element " + std::to_string(t) +
                         " (" + to_string(e.tag) + ", region " + std::to_string(e.region) + ", certified only <= " +
                         (e.mips_upper ? to_decimal(*e.mips_upper, 6) : std::string("nothing")) +
                         "), which is not in a corner sharper than phi; nothing written (" +
                         why_uncertified(e, "a larger --mu") + ")",
                     item_site("--mu"));
  }
}

void require_rho(const Mesh& mesh, const Rational& rho) {
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const MeshElement& e = mesh.triangles[t];
    if (e.sj_lower && *e.sj_lower >= rho) continue;
    throw InputError("scaled Jacobian >= rho = " + to_decimal(rho, 6) + " could not be certified for element " +
                         std::to_string(t) + " (" + to_string(e.tag) + ", region " + std::to_string(e.region) +
                         ", certified only >= " + (e.sj_lower ? to_decimal(*e.sj_lower, 6) : std::string("nothing")) +
                         "); nothing written (" + why_uncertified(e, "a smaller --rho") + ")",
                     item_site("--rho"));
  }
}

}  // namespace certmesh::pipeline
