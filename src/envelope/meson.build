# Module 'envelope' (see README Architecture). Add this module's .cpp files here.
envelope_sources = files(
  'apex.cpp',
  'corner.cpp',
  'overlap.cpp',
  'params.cpp',
  'virtual_bisector.cpp',
  'warp_quality.cpp',
  'warp.cpp',
)
envelope_lib = static_library('certmesh_envelope', envelope_sources,
  include_directories : inc, dependencies : [quality_dep, bezier_dep, geom_dep])
envelope_dep = declare_dependency(link_with : envelope_lib, include_directories : inc,
  dependencies : [quality_dep, bezier_dep, geom_dep])
