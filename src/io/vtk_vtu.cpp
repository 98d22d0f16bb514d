// Implementation of certmesh/io/vtk_vtu.hpp (format: VTK File Formats, "XML File Formats",
// UnstructuredGrid; higher-order cells since VTK 9).
#include "certmesh/io/vtk_vtu.hpp"

#include <ostream>

#include "certmesh/exact/binary64.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/io/atomic_file.hpp"
#include "certmesh/io/lagrange_triangle.hpp"

namespace certmesh::io {
namespace {

int tag_code(ElementTag tag) {
  switch (tag) {
    case ElementTag::Corner: return 0;
    case ElementTag::Curve: return 1;
    case ElementTag::Free: return 2;
  }
  return 2;
}

void open_array(std::ostream& out, const char* type, const char* name, int components) {
  out << "        <DataArray type=\"" << type << "\" Name=\"" << name
      << "\" NumberOfComponents=\"" << components << "\" format=\"ascii\">\n";
}

void close_array(std::ostream& out) { out << "\n        </DataArray>\n"; }

// Values written six per line (readable, and no single huge line).
template <class Range, class Print>
void values(std::ostream& out, const Range& range, Print print) {
  std::size_t k = 0;
  for (const auto& v : range) {
    out << (k == 0 ? "          " : (k % 6 == 0 ? "\n          " : " "));
    print(v);
    ++k;
  }
}

}  // namespace

void write_vtu(std::ostream& out, const Mesh& mesh, VtkCellKind kind) {
  const int n = mesh.order;
  if (n < 1 || n > kMaxLagrangeOrder)
    throw InputError("VTU output supports element orders 1.." + std::to_string(kMaxLagrangeOrder) +
                     ", the mesh has order " + std::to_string(n));
  const auto order = lagrange_node_order(n);

  std::vector<Point2> points;
  std::vector<std::vector<std::size_t>> cells;
  if (kind == VtkCellKind::Lagrange) {
    LagrangeMesh lagrange = lagrange_mesh(mesh);
    points = std::move(lagrange.nodes);
    cells = std::move(lagrange.elements);
  } else {
    points = mesh.points;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      const MeshElement& e = mesh.triangles[t];
      if (e.nodes.size() != triangle_net_size(n))
        throw InputError("mesh element " + std::to_string(t) + " has " +
                         std::to_string(e.nodes.size()) + " nodes, order " + std::to_string(n) +
                         " needs " + std::to_string(triangle_net_size(n)));
      std::vector<std::size_t> ids;
      for (const auto& ijk : order) ids.push_back(e.nodes.at(triangle_net_index(n, ijk[0], ijk[1])));
      for (std::size_t id : ids)
        if (id >= points.size())
          throw InputError("mesh element " + std::to_string(t) + " refers to point " +
                           std::to_string(id) + " of " + std::to_string(points.size()));
      cells.push_back(std::move(ids));
    }
  }
  const int cell_type = kind == VtkCellKind::Bezier ? kVtkBezierTriangle : kVtkLagrangeTriangle;

  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
      << "  <UnstructuredGrid>\n"
      << "    <Piece NumberOfPoints=\"" << points.size() << "\" NumberOfCells=\"" << cells.size()
      << "\">\n";

  if (kind == VtkCellKind::Bezier) {
    out << "      <PointData RationalWeights=\"RationalWeights\">\n";
    open_array(out, "Float64", "RationalWeights", 1);
    // One weight per point (Mesh::point_weights), as VTK's rational Bézier cells take them:
    // the points are the poles, the weights separate (vtkBezierTriangle, "RationalWeights").
    std::vector<std::size_t> ids(points.size());
    for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = i;
    values(out, ids, [&](std::size_t i) {
      if (mesh.point_weights.empty()) out << '1';
      else out << binary64_decimal(mesh.point_weights.at(i));
    });
    close_array(out);
    out << "      </PointData>\n";
    out << "      <CellData HigherOrderDegrees=\"HigherOrderDegrees\">\n";
    open_array(out, "Float64", "HigherOrderDegrees", 3);
    values(out, cells, [&](const auto&) { out << n << ' ' << n << ' ' << n; });
    close_array(out);
  } else {
    out << "      <CellData>\n";
  }
  open_array(out, "Int32", "tag", 1);
  values(out, mesh.triangles, [&](const MeshElement& e) { out << tag_code(e.tag); });
  close_array(out);
  open_array(out, "Int32", "sharp_corner", 1);  // 1: exempt from mu (FORMATS.md)
  values(out, mesh.triangles, [&](const MeshElement& e) { out << (e.sharp_corner ? 1 : 0); });
  close_array(out);
  open_array(out, "Int32", "region", 1);
  values(out, mesh.triangles, [&](const MeshElement& e) { out << e.region; });
  close_array(out);
  open_array(out, "Float64", "sj_lower", 1);
  values(out, mesh.triangles,
         [&](const MeshElement& e) { out << (e.sj_lower ? binary64_decimal(*e.sj_lower) : "-1"); });
  close_array(out);
  open_array(out, "Float64", "mips_upper", 1);
  values(out, mesh.triangles, [&](const MeshElement& e) {
    out << (e.mips_upper ? binary64_decimal(*e.mips_upper) : "-1");
  });
  close_array(out);
  out << "      </CellData>\n";

  out << "      <Points>\n";
  open_array(out, "Float64", "Points", 3);
  values(out, points, [&](const Point2& p) {
    out << binary64_decimal(p.x) << ' ' << binary64_decimal(p.y) << " 0";
  });
  close_array(out);
  out << "      </Points>\n";

  out << "      <Cells>\n";
  open_array(out, "Int64", "connectivity", 1);
  std::vector<std::size_t> flat;
  for (const auto& c : cells) flat.insert(flat.end(), c.begin(), c.end());
  values(out, flat, [&](std::size_t id) { out << id; });
  close_array(out);
  open_array(out, "Int64", "offsets", 1);
  std::vector<std::size_t> offsets;
  for (std::size_t c = 0; c < cells.size(); ++c) offsets.push_back((c + 1) * order.size());
  values(out, offsets, [&](std::size_t o) { out << o; });
  close_array(out);
  open_array(out, "UInt8", "types", 1);
  values(out, cells, [&](const auto&) { out << cell_type; });
  close_array(out);
  out << "      </Cells>\n"
      << "    </Piece>\n"
      << "  </UnstructuredGrid>\n"
      << "</VTKFile>\n";
}

void write_vtu_file(const std::string& path, const Mesh& mesh, VtkCellKind kind) {
  write_file_atomically(path, [&](std::ostream& out) { write_vtu(out, mesh, kind); });
}

}  // namespace certmesh::io
