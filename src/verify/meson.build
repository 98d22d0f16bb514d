# Module 'verify' (see README Architecture): the oracle, certification and conformity of
# any higher-order triangle mesh.
verify_sources = files(
  'element_check.cpp',
  'edge_conformity.cpp',
  'curve_conformity.cpp',
  'line_conformity.cpp',
  'verify_mesh.cpp',
)
verify_lib = static_library('certmesh_verify', verify_sources,
  include_directories : inc, dependencies : [quality_dep, model_dep])
verify_dep = declare_dependency(link_with : verify_lib, include_directories : inc,
  dependencies : [quality_dep, model_dep])
