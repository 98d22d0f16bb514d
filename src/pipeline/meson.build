# Module 'pipeline' (see README Architecture). Add this module's .cpp files here.
pipeline_sources = files(
  'network.cpp',
  'domain_sides.cpp',
  'validate.cpp',
  'envelope_set.cpp',
  'assemble.cpp',
  'mesher.cpp',
  'pslg_mesher.cpp',
  'split_crossings.cpp',
)
pipeline_lib = static_library('certmesh_pipeline', pipeline_sources,
  include_directories : inc, dependencies : [envelope_dep, cdt_dep, quality_dep, model_dep])
pipeline_dep = declare_dependency(link_with : pipeline_lib, include_directories : inc,
  dependencies : [envelope_dep, cdt_dep, quality_dep, model_dep])
