# Module 'io' (see README Architecture). Add this module's .cpp files here.
io_sources = files(
  'atomic_file.cpp',
  'json.cpp',
  'sha256.cpp',
  'read_file.cpp',
  'curve_json.cpp',
  'mesh_json.cpp',
  'lagrange_triangle.cpp',
  'gmsh_msh_model.cpp',
  'gmsh_msh_write.cpp',
  'gmsh_msh_tokens.cpp',
  'gmsh_msh_read.cpp',
  'vtk_vtu.cpp',
  'triangle_files.cpp',
  'triangle_files_read.cpp',
  'svg_xml.cpp',
  'svg_path.cpp',
  'svg_input.cpp',
  'mesh_reader.cpp',
  'svg_picture.cpp',
)
io_lib = static_library('certmesh_io', io_sources,
  include_directories : inc, dependencies : [model_dep, bezier_dep])
io_dep = declare_dependency(link_with : io_lib, include_directories : inc,
  dependencies : [model_dep, bezier_dep])
