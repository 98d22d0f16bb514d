# The `certmesh` executable. Each subcommand is one cmd_<name>.cpp that registers
# itself (command.hpp); add it to this list. It is compiled into the executable (not
# a library) so that the static registrations are never dropped by the linker.
cli_sources = files(
  'main.cpp',
  'cmd_pslg.cpp',
  'cmd_certify.cpp',
  'cmd_mesh.cpp',
  'cmd_verify.cpp',
  'cmd_render.cpp',
  'cmd_stats.cpp',
  'cmd_batch.cpp',
  'batch_manifest.cpp',
  'batch_merge.cpp',
  'batch_process.cpp',
  'batch_summary.cpp',
  'mesh_options.cpp',
  'input_domain.cpp',
  'failure_dump.cpp',
  'output_paths.cpp',
  'mesh_outputs.cpp',
  'cmd_convert.cpp',
)
certmesh_exe = executable('certmesh', cli_sources,
  cpp_args : ['-DCERTMESH_VERSION="' + meson.project_version() + '"'],
  dependencies : [pipeline_dep, verify_dep, io_dep],
  install : true)
