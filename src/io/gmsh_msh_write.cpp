// Writing of certmesh/io/gmsh_msh.hpp: MSH 4.1 and 2.2 ASCII printers of the model of
// src/io/gmsh_msh_model.hpp (format facts: Gmsh reference manual, "MSH file format",
// versions 4.1 and 2.2; what Gmsh 4.8 itself writes for physical groups sharing an entity).
#include "certmesh/io/gmsh_msh.hpp"

#include <algorithm>
#include <ostream>

#include "certmesh/exact/binary64.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/io/atomic_file.hpp"
#include "certmesh/io/lagrange_triangle.hpp"
#include "gmsh_msh_model.hpp"

namespace certmesh::io {
namespace {

using msh::Model;

// Coordinates printed once per node: the shortest decimal of the nearest binary64.
std::vector<std::string> node_coordinates(const Model& m) {
  std::vector<std::string> out;
  out.reserve(m.nodes.size());
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    try {
      out.push_back(binary64_decimal(m.nodes[i].x) + ' ' + binary64_decimal(m.nodes[i].y) + " 0");
    } catch (const InputError& e) {
      throw InputError("MSH output: node " + std::to_string(i + 1) + ": " + e.what());
    }
  }
  return out;
}

// Exact bounding box of some nodes, printed by the same rounding (rounding is monotone, so
// the printed box contains the printed nodes).
std::string bounding_box(const Model& m, const std::vector<const std::vector<std::size_t>*>& node_lists) {
  bool empty = true;
  Rational min_x, min_y, max_x, max_y;
  for (const std::vector<std::size_t>* ids : node_lists)
    for (std::size_t id : *ids) {
      const Point2& p = m.nodes[id];
      if (empty) {
        min_x = max_x = p.x;
        min_y = max_y = p.y;
        empty = false;
        continue;
      }
      if (p.x < min_x) min_x = p.x;
      if (p.x > max_x) max_x = p.x;
      if (p.y < min_y) min_y = p.y;
      if (p.y > max_y) max_y = p.y;
    }
  return binary64_decimal(min_x) + ' ' + binary64_decimal(min_y) + " 0 " + binary64_decimal(max_x) + ' ' +
         binary64_decimal(max_y) + " 0";
}

void write_physical_names(std::ostream& out, const Model& m) {
  out << "$PhysicalNames\n" << m.groups.size() << '\n';
  for (const msh::PhysicalGroup& g : m.groups) out << g.dim << ' ' << g.tag << " \"" << g.name << "\"\n";
  out << "$EndPhysicalNames\n";
}

void write_node_ids(std::ostream& out, const std::vector<std::size_t>& ids) {
  for (std::size_t id : ids) out << ' ' << id + 1;
  out << '\n';
}

void write_v41(std::ostream& out, const Model& m) {
  const std::vector<std::string> xyz = node_coordinates(m);
  out << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  write_physical_names(out, m);

  out << "$Entities\n0 " << m.curves.size() << ' ' << m.surfaces.size() << " 0\n";
  for (const msh::CurveEntity& c : m.curves) {
    std::vector<const std::vector<std::size_t>*> lists;
    for (std::size_t li : c.lines) lists.push_back(&m.lines[li]);
    out << c.tag << ' ' << bounding_box(m, lists) << ' ' << c.physical_tags.size();
    for (int p : c.physical_tags) out << ' ' << p;
    out << " 0\n";  // no bounding points
  }
  for (const msh::SurfaceEntity& s : m.surfaces) {
    std::vector<const std::vector<std::size_t>*> lists;
    for (std::size_t t : s.triangles) lists.push_back(&m.triangle_nodes[t]);
    out << s.tag << ' ' << bounding_box(m, lists) << " 1 " << s.physical_tag << ' ' << s.bounding_curves.size();
    for (int b : s.bounding_curves) out << ' ' << b;
    out << '\n';
  }
  out << "$EndEntities\n";

  out << "$Nodes\n" << m.node_blocks.size() << ' ' << m.nodes.size() << ' ' << (m.nodes.empty() ? 0 : 1) << ' '
      << m.nodes.size() << '\n';
  for (const msh::NodeBlock& b : m.node_blocks) {
    out << b.dim << ' ' << b.tag << " 0 " << b.end - b.begin << '\n';
    for (std::size_t i = b.begin; i < b.end; ++i) out << i + 1 << '\n';
    for (std::size_t i = b.begin; i < b.end; ++i) out << xyz[i] << '\n';
  }
  out << "$EndNodes\n";

  // Element tags: triangle t is t + 1 (its index in the mesh), line elements follow.
  const std::size_t triangles = m.triangle_nodes.size(), total = triangles + m.lines.size();
  out << "$Elements\n" << m.curves.size() + m.surfaces.size() << ' ' << total << ' ' << (total ? 1 : 0) << ' '
      << total << '\n';
  for (const msh::CurveEntity& c : m.curves) {
    out << "1 " << c.tag << ' ' << msh::kLineTypes[m.order] << ' ' << c.lines.size() << '\n';
    for (std::size_t li : c.lines) {
      out << triangles + li + 1;
      write_node_ids(out, m.lines[li]);
    }
  }
  for (const msh::SurfaceEntity& s : m.surfaces) {
    out << "2 " << s.tag << ' ' << msh::kTriangleTypes[m.order] << ' ' << s.triangles.size() << '\n';
    for (std::size_t t : s.triangles) {
      out << t + 1;
      write_node_ids(out, m.triangle_nodes[t]);
    }
  }
  out << "$EndElements\n";
}

// Elements exempt from mu (MeshElement::sharp_corner) as the element view "sharp_corner"
// (0 or 1 per triangle; Gmsh shows it as a view, meshio reads it as cell data); only when
// some element is flagged, so that other meshes' files stay as they were. Triangle t is
// element t + 1 in both versions.
void write_sharp_corner_data(std::ostream& out, const Mesh& mesh) {
  if (std::none_of(mesh.triangles.begin(), mesh.triangles.end(), [](const MeshElement& e) { return e.sharp_corner; }))
    return;
  out << "$ElementData\n1\n\"sharp_corner\"\n1\n0\n3\n0\n1\n" << mesh.triangles.size() << '\n';
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) out << t + 1 << ' ' << (mesh.triangles[t].sharp_corner ? 1 : 0) << '\n';
  out << "$EndElementData\n";
}

// MSH 2.2 gives each element one physical tag: a line element on coinciding input curves
// is written once, in the group of the lowest-index curve (the first of its entity's
// tags). Listing it once per group, as Gmsh writes 2.2, makes `gmsh -check` report
// duplicate elements and doubles integrals over all lines.
void write_v22(std::ostream& out, const Model& m) {
  const std::vector<std::string> xyz = node_coordinates(m);
  out << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n";
  write_physical_names(out, m);
  out << "$Nodes\n" << m.nodes.size() << '\n';
  for (std::size_t i = 0; i < m.nodes.size(); ++i) out << i + 1 << ' ' << xyz[i] << '\n';
  out << "$EndNodes\n";
  const std::size_t triangles = m.triangle_nodes.size();
  out << "$Elements\n" << triangles + m.lines.size() << '\n';
  std::vector<const msh::SurfaceEntity*> surface_of(triangles);
  for (const msh::SurfaceEntity& s : m.surfaces)
    for (std::size_t t : s.triangles) surface_of[t] = &s;
  for (std::size_t t = 0; t < triangles; ++t) {
    // tags: physical group, elementary entity
    out << t + 1 << ' ' << msh::kTriangleTypes[m.order] << " 2 " << surface_of[t]->physical_tag << ' '
        << surface_of[t]->tag;
    write_node_ids(out, m.triangle_nodes[t]);
  }
  for (std::size_t li = 0; li < m.lines.size(); ++li) {
    const msh::CurveEntity& c = m.curves[m.line_entity[li]];
    out << triangles + li + 1 << ' ' << msh::kLineTypes[m.order] << " 2 " << c.physical_tags.front() << ' ' << c.tag;
    write_node_ids(out, m.lines[li]);
  }
  out << "$EndElements\n";
}

}  // namespace

int gmsh_triangle_type(int order) {
  if (order < 1 || order > kMaxLagrangeOrder) throw InputError("no Gmsh triangle type for order " + std::to_string(order));
  return msh::kTriangleTypes[order];
}

int gmsh_line_type(int order) {
  if (order < 1 || order > kMaxLagrangeOrder) throw InputError("no Gmsh line type for order " + std::to_string(order));
  return msh::kLineTypes[order];
}

void write_msh(std::ostream& out, const Mesh& mesh, const MshWriteOptions& options) {
  if (options.version != 4 && options.version != 2)
    throw InputError("MSH version " + std::to_string(options.version) +
                     " is not supported (2 writes 2.2, 4 writes 4.1)");
  const Model model = msh::build_model(mesh);
  if (options.version == 4) write_v41(out, model);
  else write_v22(out, model);
  write_sharp_corner_data(out, mesh);
}

void write_msh_file(const std::string& path, const Mesh& mesh, const MshWriteOptions& options) {
  write_file_atomically(path, [&](std::ostream& out) { write_msh(out, mesh, options); });
}

}  // namespace certmesh::io
