# Module 'quality' (see README Architecture). Add this module's .cpp files here.
quality_sources = files(
  'jacobian_subnet.cpp',
  'certified_tests.cpp',
  'enclosures.cpp',
  'element_certificate.cpp',
  'rational_certificate.cpp',
)
quality_lib = static_library('certmesh_quality', quality_sources,
  include_directories : inc, dependencies : [bezier_dep])
quality_dep = declare_dependency(link_with : quality_lib, include_directories : inc,
  dependencies : [bezier_dep])
