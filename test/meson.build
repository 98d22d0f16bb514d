# Test suites: one doctest executable per module suite (test_<suite>.cpp), plus
# repository checks (scripts). A suite file is picked up when it exists, so modules
# can land one at a time. Map: suite name -> dependency it links.
doctest_dep = dependency('doctest', method : 'cmake',
  fallback : ['doctest', 'doctest_dep'])

test_main = static_library('certmesh_test_main', 'test_main.cpp',
  dependencies : [doctest_dep])

fs = import('fs')
suites = {
  'exact' : exact_dep,
  'binary64' : exact_dep,
  'geom' : geom_dep,
  'bezier_curve' : bezier_dep,
  'bezier_triangle' : bezier_dep,
  'bezier_rational' : quality_dep,
  'quality' : quality_dep,
  'cdt' : cdt_dep,
  'refine' : cdt_dep,
  'envelope' : envelope_dep,
  'model' : model_dep,
  'io' : io_dep,
  'msh' : io_dep,
  'svg' : io_dep,
  'triangle_files' : io_dep,
  'verify' : [verify_dep, io_dep],
  'domain' : [pipeline_dep, verify_dep, io_dep],
  'pslg_mesher' : [pipeline_dep, io_dep],
  'steps' : [pipeline_dep, verify_dep, io_dep],
  'mesher' : [pipeline_dep, verify_dep, io_dep],
  'coarsen' : [pipeline_dep, verify_dep, io_dep],
  'split' : [pipeline_dep, verify_dep, io_dep],
  'golden' : [pipeline_dep, verify_dep, io_dep],
}
foreach name, dep : suites
  src = 'test_' + name + '.cpp'
  if fs.exists(src)
    exe = executable('test_' + name, src,
      link_with : test_main, dependencies : [dep, doctest_dep],
      include_directories : pipeline_private_inc,
      cpp_args : ['-DCERTMESH_TEST_DATA="' + meson.current_source_dir() / 'data' + '"',
                  '-DCERTMESH_GOLDEN="' + meson.current_source_dir() / 'golden' + '"'])
    test(name, exe, timeout : 600)
  endif
endforeach

# Repository rules (README "Rules"): no floating point, module include direction.
test('no_floating_point', find_program('check_no_floating_point.sh'),
  args : [meson.project_source_root()], timeout : 300)
test('include_direction', find_program('check_include_direction.sh'),
  args : [meson.project_source_root()], timeout : 300)

# The CLI end to end (scripts that run the built `certmesh`).
if fs.exists('cli_tests.sh')
  test('cli', find_program('cli_tests.sh'),
    args : [certmesh_exe.full_path(), meson.current_source_dir() / 'data',
            meson.project_source_root()],
    depends : certmesh_exe, timeout : 900)
endif

# The library face: a consumer project built against the installed library (pkg-config)
# and as a subproject. Not under sanitizers (the consumer is built without them).
if get_option('b_sanitize') == 'none'
  test('consumer', find_program('consumer/run.sh'),
    args : [meson.project_build_root(), meson.project_source_root()],
    depends : [certmesh_lib], timeout : 1200, is_parallel : false)
endif
