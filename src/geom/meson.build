# Module 'geom' (see README Architecture). Add this module's .cpp files here.
geom_sources = files(
  'angle.cpp',
  'angle_degrees.cpp',
  'bounding_box.cpp',
  'circumcenter.cpp',
  'integer_predicates.cpp',
  'mips.cpp',
  'predicates.cpp',
  'segment.cpp',
)
geom_lib = static_library('certmesh_geom', geom_sources,
  include_directories : inc, dependencies : [exact_dep])
geom_dep = declare_dependency(link_with : geom_lib, include_directories : inc,
  dependencies : [exact_dep])
