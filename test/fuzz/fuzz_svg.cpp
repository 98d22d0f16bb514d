// Fuzz target: the SVG reader (io/svg_input.hpp, from memory), with and without arcs to cubics.
// Property: every curve it returns has at least two poles and is not a point.
#include "fuzz_common.hpp"

#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/io/svg_input.hpp"

using namespace certmesh;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  for (const bool arcs : {false, true}) {
    fuzz::refusals_allowed([&] {
      io::SvgOptions options;
      options.arcs_to_cubics = arcs;
      const io::SvgReadResult r = io::parse_svg(fuzz::as_text(data, size), "fuzz.svg", options);
      if (r.labels.size() != r.curves.curves.size()) fuzz::fuzz_fail("one label per curve");
      for (const InputCurve& c : r.curves.curves)
        if (c.curve.poles.size() < 2 || is_constant(c.curve)) fuzz::fuzz_fail("a curve of zero length");
    });
  }
  return 0;
}
