// Fuzz target: the curve JSON reader (io/curve_json.hpp). Property: what it accepts, its writer
// writes so that it reads back exactly (the failure dumps of certmesh mesh rely on it).
#include "fuzz_common.hpp"

#include "certmesh/io/curve_json.hpp"

#include <sstream>

using namespace certmesh;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::refusals_allowed([&] {
    const CurveInput in = io::parse_curve_json(fuzz::as_text(data, size), "fuzz.json");
    std::ostringstream once;
    io::write_curve_json(once, in);
    const CurveInput back = io::parse_curve_json(once.str(), "fuzz-back.json");
    if (back.curves.size() != in.curves.size()) fuzz::fuzz_fail("curve count changed in a round trip");
    for (std::size_t i = 0; i < in.curves.size(); ++i)
      if (back.curves[i].curve.poles != in.curves[i].curve.poles || back.curves[i].id != in.curves[i].id)
        fuzz::fuzz_fail("a curve changed in a round trip");
  });
  return 0;
}
