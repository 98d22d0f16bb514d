# Module 'bezier' (see README Architecture). Add this module's .cpp files here.
bezier_sources = files(
)
bezier_lib = static_library('certmesh_bezier', bezier_sources,
  include_directories : inc, dependencies : [geom_dep])
bezier_dep = declare_dependency(link_with : bezier_lib, include_directories : inc,
  dependencies : [geom_dep])
