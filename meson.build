project('certmesh', 'cpp',
  version : '0.1.0',
  license : 'MIT',
  meson_version : '>= 1.0.0',
  # Project defaults only: a parent project's settings win (warnings as errors are asked
  # for by test/run-tests with -Dwerror=true, never forced here).
  default_options : ['cpp_std=c++20', 'warning_level=2', 'buildtype=release', 'b_ndebug=if-release'])

# Debian packages are the normal route; wraps in subprojects/ are fallbacks only
# (configure with --wrap-mode=nodownload to forbid any network access).
gmp_dep = dependency('gmp')
boost_dep = dependency('boost')
# exact/parallel (the thread pool of every --threads) needs std::thread.
threads_dep = dependency('threads')
number_deps = [gmp_dep, boost_dep, threads_dep]

cxx = meson.get_compiler('cpp')
# GCC 12 at -O3 reports -Wrestrict false positives inside std::string's operator+
# (GCC bug 105329); they are not in our code, so that one warning is off for GCC 12.
if cxx.get_id() == 'gcc' and cxx.version().version_compare('>=12') and cxx.version().version_compare('<13')
  add_project_arguments('-Wno-restrict', language : 'cpp')
endif

inc = include_directories('include')

# Each module has its own static library; the subdir order is the include
# direction of DESIGN.md (a module only sees the ones configured before it).
subdir('src/exact')
subdir('src/geom')
subdir('src/bezier')
subdir('src/quality')
subdir('src/cdt')
subdir('src/envelope')
subdir('src/model')
subdir('src/domain')
subdir('src/verify')
subdir('src/io')
subdir('src/pipeline')

# The library face: one library of all modules, its headers (include/certmesh, the public
# API with the umbrella certmesh/certmesh.hpp; the pipeline's steps are private headers in
# src/pipeline and are not installed), a pkg-config file, and `certmesh_dep` /
# dependency('certmesh') for a parent project.
certmesh_lib = library('certmesh',
  link_whole : [exact_lib, geom_lib, bezier_lib, quality_lib, cdt_lib, envelope_lib, model_lib, domain_lib,
                verify_lib, io_lib, pipeline_lib],
  dependencies : number_deps,
  version : meson.project_version(),
  install : true)
certmesh_dep = declare_dependency(link_with : certmesh_lib, include_directories : inc,
  dependencies : number_deps)
meson.override_dependency('certmesh', certmesh_dep)
install_subdir('include/certmesh', install_dir : get_option('includedir'))
import('pkgconfig').generate(certmesh_lib,
  name : 'certmesh',
  description : 'Certified higher-order triangle meshing of 2D Bezier domains, in exact arithmetic',
  requires : ['gmp'])

subdir('src/cli')

main_project = not meson.is_subproject()
if get_option('tests').enabled() or (get_option('tests').auto() and main_project)
  subdir('test')
endif
if get_option('bench').enabled() or (get_option('bench').auto() and main_project)
  subdir('bench')
endif
if get_option('fuzz')
  subdir('test/fuzz')
endif
