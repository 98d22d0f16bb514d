// certmesh/io/mesh_reader.hpp — read a higher-order triangle mesh in any format we know,
// for `certmesh verify`, `render` and `stats`.
//
// The format is taken from the content, not the name: a file whose first non-blank byte is
// '{' is our exact mesh JSON (io/mesh_json.hpp), one that starts with "$MeshFormat" is Gmsh
// MSH 2.2 or 4.1 (io/gmsh_msh.hpp: Lagrange nodes read exactly and converted exactly to
// Bernstein form). Anything else is an InputError naming the file.
// Element tags (corner / curve / free) and curve_edges exist only in our JSON: for MSH,
// tags_known is false and every element reads as Free. Both readers refuse a file without
// triangles (InputError "no triangles").
#pragma once

#include "certmesh/exact/decimal.hpp"
#include "certmesh/io/gmsh_msh.hpp"
#include "certmesh/model/mesh.hpp"

#include <string>
#include <string_view>

namespace certmesh::io {

enum class MeshFormat { CertmeshJson, GmshMsh };

const char* to_string(MeshFormat f);  // "certmesh JSON", "Gmsh MSH"

struct MeshFile {
  Mesh mesh;
  MeshFormat format = MeshFormat::CertmeshJson;
  bool tags_known = false;  // element tags and curve_edges are meaningful
  // MSH only (empty for JSON): the file's line elements, in file order, each with its exact
  // Bernstein control points (converted from its Lagrange nodes), its curve entity and its
  // physical tags and names (io/gmsh_msh.hpp), so that they can be checked exactly against
  // the input curves (our files: group "curve c KIND" holds the edges of input curve c).
  std::vector<MshLineElement> lines;
};

// max_bits bounds the numbers of our JSON (io/mesh_json.hpp); MSH numbers keep the default.
MeshFile parse_mesh_any(std::string_view text, const std::string& source_name, std::size_t max_bits = kDefaultMaxBits);
MeshFile read_mesh_any(const std::string& path, std::size_t max_bits = kDefaultMaxBits);

}  // namespace certmesh::io
