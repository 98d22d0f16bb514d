// Fuzz target: the Triangle .poly/.node reader (io/triangle_files.hpp). The input is the .poly
// text, optionally followed by a line "%%node" and the .node text (used when the .poly's
// vertex count is 0). Property: an accepted PSLG written exactly (NumberStyle::Exact, vertices
// inline) reads back to the same text.
#include "fuzz_common.hpp"

#include "certmesh/io/triangle_files.hpp"

#include <string>

using namespace certmesh;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = fuzz::as_text(data, size);
  const std::size_t cut = text.find("\n%%node\n");
  const std::string_view poly = text.substr(0, cut);
  const std::string_view node = cut == std::string_view::npos ? std::string_view() : text.substr(cut + 8);
  fuzz::refusals_allowed([&] {
    const Pslg g = io::parse_poly(poly, "fuzz.poly", node, cut == std::string_view::npos ? "" : "fuzz.node");
    const std::string once = io::format_poly(g, io::NumberStyle::Exact, true);
    const std::string twice = io::format_poly(io::parse_poly(once, "fuzz-back.poly"), io::NumberStyle::Exact, true);
    if (once != twice) fuzz::fuzz_fail("a .poly written exactly does not read back to itself");
  });
  return 0;
}
