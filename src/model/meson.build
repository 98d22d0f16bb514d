# Module 'model' (see README Architecture). Add this module's .cpp files here.
model_sources = files(
  'mesh.cpp',
  'curve_input.cpp',
)
model_lib = static_library('certmesh_model', model_sources,
  include_directories : inc, dependencies : [bezier_dep])
model_dep = declare_dependency(link_with : model_lib, include_directories : inc,
  dependencies : [bezier_dep])
