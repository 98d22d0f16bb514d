// Fuzz target: the Gmsh MSH 2.2 / 4.1 reader (io/gmsh_msh.hpp). Property: an accepted mesh
// has elements whose node indices are all in range, with (n+1)(n+2)/2 nodes each.
#include "fuzz_common.hpp"

#include "certmesh/io/gmsh_msh.hpp"

using namespace certmesh;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::refusals_allowed([&] {
    const Mesh m = io::parse_msh(fuzz::as_text(data, size), "fuzz.msh");
    const std::size_t per = static_cast<std::size_t>((m.order + 1) * (m.order + 2) / 2);
    for (const MeshElement& e : m.triangles) {
      if (e.nodes.size() != per) fuzz::fuzz_fail("an element with the wrong number of nodes");
      for (std::size_t n : e.nodes)
        if (n >= m.points.size()) fuzz::fuzz_fail("a node index out of range");
    }
  });
  return 0;
}
