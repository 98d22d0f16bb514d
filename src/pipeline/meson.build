# Module 'pipeline' (see README Architecture): steps 1-4 of Sec. 5.2, one file per step.
# Its private headers (the steps) live beside their sources and are not installed.
pipeline_sources = files(
  'mesh_params.cpp',
  'observer.cpp',
  'envelope_set.cpp',
  'envelope_triangles.cpp',
  'step1_corners.cpp',
  'step2_criteria.cpp',
  'step2e_gap.cpp',
  'step2e_disjoint.cpp',
  'step2_merge.cpp',
  'split_parameter.cpp',
  'step2_loop.cpp',
  'step3_linear_mesh.cpp',
  'step3_coarsen.cpp',
  'step4_warp.cpp',
  'mesher.cpp',
  'uniform_refinement.cpp',
  'min_angle.cpp',
  'guarantees.cpp',
  'pslg_mesher.cpp',
)
pipeline_private_inc = include_directories('.')
pipeline_lib = static_library('certmesh_pipeline', pipeline_sources,
  include_directories : inc, dependencies : [domain_dep, envelope_dep, cdt_dep, quality_dep, model_dep])
pipeline_dep = declare_dependency(link_with : pipeline_lib, include_directories : inc,
  dependencies : [domain_dep, envelope_dep, cdt_dep, quality_dep, model_dep])
