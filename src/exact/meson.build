# Module 'exact' (see README Architecture). Add this module's .cpp files here.
exact_sources = files(
  'binary64.cpp',
  'bits.cpp',
  'decimal.cpp',
  'gmp_pool.cpp',
  'parallel.cpp',
  'simplest_rational.cpp',
  'sqrt_bounds.cpp',
  'tan_bounds.cpp',
)
exact_lib = static_library('certmesh_exact', exact_sources,
  include_directories : inc, dependencies : [number_deps])
exact_dep = declare_dependency(link_with : exact_lib, include_directories : inc,
  dependencies : [number_deps])
