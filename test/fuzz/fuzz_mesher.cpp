// Fuzz target: the whole mesher (pipeline::mesh_curves) on tiny curve JSON inputs: at most 6
// curves of degree <= 3, numbers of at most 64 bits, small limits (2000 elements, 200
// bisections), so that one input takes well under a second. Properties, checked independently
// of the mesher's own bookkeeping on every mesh it returns: each element is valid (det J > 0,
// quality/certified_tests.hpp) and no claimed scaled-Jacobian bound is refuted.
#include "fuzz_common.hpp"

#include "certmesh/io/curve_json.hpp"
#include "certmesh/pipeline/mesher.hpp"
#include "certmesh/quality/certified_tests.hpp"

using namespace certmesh;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 4096) return 0;
  fuzz::refusals_allowed([&] {
    const CurveInput in = io::parse_curve_json(fuzz::as_text(data, size), "fuzz.json", 64);
    if (in.curves.size() > 6) return;
    for (const InputCurve& c : in.curves)
      if (c.curve.degree() > 3) return;
    pipeline::MeshOptions options;
    options.max_elements = 2000;
    options.max_bisections = 200;
    const pipeline::MeshResult r = pipeline::mesh_curves(in, options);
    const SubdivisionLimits limits{6, 2000};
    for (std::size_t t = 0; t < r.mesh.triangles.size(); ++t) {
      const BezierTriangle map = r.mesh.element(t);
      if (validity(map, limits).answer == Certainty::Fails) fuzz::fuzz_fail("an element is not valid (det J <= 0 somewhere)");
      const auto& sj = r.mesh.triangles[t].sj_lower;
      if (sj && *sj > 0 && scaled_jacobian_at_least(map, *sj, limits).answer == Certainty::Fails)
        fuzz::fuzz_fail("a claimed scaled-Jacobian bound is refuted");
    }
  });
  return 0;
}
