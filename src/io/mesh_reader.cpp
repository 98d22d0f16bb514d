// Implementation of certmesh/io/mesh_reader.hpp.
#include "certmesh/io/mesh_reader.hpp"

#include "certmesh/exact/error.hpp"
#include "certmesh/io/mesh_json.hpp"
#include "certmesh/io/read_file.hpp"

namespace certmesh::io {

const char* to_string(MeshFormat f) { return f == MeshFormat::GmshMsh ? "Gmsh MSH" : "certmesh JSON"; }

MeshFile parse_mesh_any(std::string_view text, const std::string& source_name, std::size_t max_bits) {
  std::size_t k = 0;
  if (text.substr(0, 3) == "\xEF\xBB\xBF") k = 3;  // UTF-8 byte order mark
  while (k < text.size() && (text[k] == ' ' || text[k] == '\t' || text[k] == '\n' || text[k] == '\r')) ++k;
  MeshFile f;
  if (k < text.size() && text[k] == '{') {
    f.mesh = parse_mesh_json(text, source_name, max_bits);
    f.format = MeshFormat::CertmeshJson;
    f.tags_known = true;
  } else if (text.substr(k, 11) == "$MeshFormat") {
    MshContents contents = parse_msh_contents(text, source_name);
    f.mesh = std::move(contents.mesh);
    f.lines = std::move(contents.lines);
    f.format = MeshFormat::GmshMsh;
    f.tags_known = false;
  } else {
    throw InputError(source_name + ": not a mesh file (expected certmesh mesh JSON starting with '{' "
                     "or a Gmsh MSH file starting with $MeshFormat)");
  }
  return f;
}

MeshFile read_mesh_any(const std::string& path, std::size_t max_bits) {
  return parse_mesh_any(read_file_bytes(path), path, max_bits);
}

}  // namespace certmesh::io
