// Golden summaries: for every domain in test/data/domains and test/data/bezier-guarding,
// under two option sets, the counts, certified bounds, bit lengths and the sha256 of the
// exact JSON are compared with test/golden/<dir>-<name>.<options>.txt, so that any change
// of behaviour or output bytes shows up here (a refused input records its message).
// To accept a change on purpose: CERTMESH_UPDATE_GOLDEN=1 build/test/test_golden, then
// review `git diff test/golden`.
#include <doctest/doctest.h>

#include "certmesh/geom/angle_degrees.hpp"
#include "certmesh/pipeline/min_angle.hpp"
#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/io/curve_json.hpp"
#include "certmesh/io/mesh_json.hpp"
#include "certmesh/io/sha256.hpp"
#include "certmesh/pipeline/mesher.hpp"
#include "mesh_checks.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace certmesh;
namespace fs = std::filesystem;

namespace {

struct OptionSet {
  const char* name;
  pipeline::MeshOptions options;
};

std::vector<OptionSet> option_sets() {
  pipeline::MeshOptions loose;
  loose.mu = 50;
  loose.rho = 0;
  return {{"default", {}}, {"mu50-rho0", loose}};
}

std::string bound(const std::optional<Rational>& r) { return r ? to_fraction_string(*r) : "none"; }

std::string summary(const CurveInput& in, const pipeline::MeshOptions& opt) {
  std::ostringstream o;
  pipeline::MeshResult r;
  try {
    r = pipeline::mesh_curves(in, opt);
  } catch (const InputError& e) {
    o << "refused: " << e.what() << '\n';
    return o.str();
  }
  test::check_mesh(in, r.mesh, opt, true);
  const auto& s = r.stats;
  const auto& e = s.elements;
  std::ostringstream json;
  io::write_mesh_json(json, r.mesh);
  const pipeline::SmallestAngle smallest = pipeline::smallest_angle_away_from_sharp(r.mesh);
  o << "order " << r.mesh.order << (s.box_mode ? ", padded box" : ", closed domain") << '\n'
    << "network curves " << s.network_curves << ", joints " << s.joints << ", virtual bisectors "
    << s.envelopes.virtual_curves << '\n'
    << "envelopes: curve " << s.curve_envelopes << ", corner " << s.corner_envelopes << ", bisections "
    << s.envelopes.bisections << ", radius halvings " << s.envelopes.radius_halvings << '\n'
    << "elements " << r.mesh.triangles.size() << ": corner " << e.corner_elements << " (sharp "
    << e.sharp_corner_elements << "), curve " << e.curve_elements << ", free " << e.free_elements << '\n'
    << "points " << r.mesh.points.size() << ", curve edges " << r.mesh.curve_edges.size() << '\n'
    << "min sj " << bound(e.min_sj) << ", max mips away from sharp corners " << bound(e.max_mips_away_from_corners)
    << ", in sharp corners " << bound(e.max_mips_sharp_corners) << '\n'
    << "smallest angle away from sharp corners: cot " << bound(smallest.cot) << " (>= "
    << (smallest.cot && !smallest.unknown ? to_decimal(cot_angle_degrees_below(*smallest.cot, 10), 4) : std::string("0"))
    << " degrees)\n"
    << "max coordinate bits " << e.max_bits << '\n'
    << "both sides fallback " << (s.both_sides_fallback ? "yes" : "no") << '\n'
    << "exact json sha256 " << io::sha256_hex(json.str()) << '\n';
  return o.str();
}

std::vector<fs::path> domains() {
  std::vector<fs::path> out;
  for (const char* dir : {"domains", "bezier-guarding"})
    for (const auto& entry : fs::directory_iterator(fs::path(CERTMESH_TEST_DATA) / dir))
      if (entry.path().extension() == ".json") out.push_back(entry.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::string read_text(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("golden summaries of every test domain") {
  const bool update = std::getenv("CERTMESH_UPDATE_GOLDEN") != nullptr;
  const std::vector<fs::path> inputs = domains();
  REQUIRE(inputs.size() >= 10);
  for (const fs::path& input : inputs) {
    // summaries are independent of where the checkout lies: the input named by its folder
    const std::string name = input.parent_path().filename().string() + "-" + input.stem().string();
    CurveInput in = io::read_curve_json(input.string());
    in.source_name = input.parent_path().filename().string() + "/" + input.filename().string();
    for (const OptionSet& set : option_sets()) {
      const fs::path golden = fs::path(CERTMESH_GOLDEN) / (name + "." + set.name + ".txt");
      CAPTURE(golden.string());
      const std::string now = summary(in, set.options);
      if (update) {
        std::ofstream(golden, std::ios::binary) << now;
        continue;
      }
      REQUIRE_MESSAGE(fs::exists(golden), "missing golden file (CERTMESH_UPDATE_GOLDEN=1 writes it)");
      CHECK(read_text(golden) == now);
    }
  }
}
