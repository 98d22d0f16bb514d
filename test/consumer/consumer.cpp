// A consumer of the public API only (certmesh/certmesh.hpp): reads a curve JSON file,
// meshes it, certifies the mesh with the oracle and prints one line. Exit 0 iff the mesh
// passes verification with the curves.
#include <certmesh/certmesh.hpp>

#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: consumer CURVES.json\n";
    return 2;
  }
  try {
    const certmesh::CurveInput input = certmesh::io::read_curve_json(argv[1]);
    certmesh::pipeline::MeshOptions options;
    options.order = 3;
    const certmesh::pipeline::MeshResult result = certmesh::pipeline::mesh_curves(input, options);
    certmesh::verify::VerifyOptions check;
    check.rho = options.rho;
    check.mu = options.mu;
    check.curves = &input;
    const certmesh::verify::VerifyReport report = certmesh::verify::verify_mesh(result.mesh, check);
    std::cout << "elements " << result.mesh.triangles.size() << ", area " << (report.area ? certmesh::to_decimal(*report.area, 10) : std::string("none"))
              << ", " << (report.pass() ? "PASS" : "FAIL") << '\n';
    return report.pass() ? 0 : 1;
  } catch (const certmesh::InputError& e) {
    std::cerr << "bad input: " << e.what() << '\n';
    return 2;
  }
}
