// Fuzz target: the exact mesh JSON reader (io/mesh_json.hpp). Property: an accepted mesh is
// written so that it reads back to the same bytes when written again (exact, deterministic).
#include "fuzz_common.hpp"

#include "certmesh/io/mesh_json.hpp"

#include <sstream>

using namespace certmesh;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::refusals_allowed([&] {
    const Mesh m = io::parse_mesh_json(fuzz::as_text(data, size), "fuzz.json");
    std::ostringstream once, twice;
    io::write_mesh_json(once, m);
    io::write_mesh_json(twice, io::parse_mesh_json(once.str(), "fuzz-back.json"));
    if (once.str() != twice.str()) fuzz::fuzz_fail("a mesh JSON written does not read back to itself");
  });
  return 0;
}
