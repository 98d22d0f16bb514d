project('certmesh', 'cpp',
  version : '0.1.0',
  license : 'MIT',
  meson_version : '>= 1.0.0',
  default_options : ['cpp_std=c++20', 'warning_level=2', 'werror=true',
                     'buildtype=release', 'b_ndebug=if-release'])

# Debian packages are the normal route; wraps in subprojects/ are fallbacks only
# (configure with --wrap-mode=nodownload to forbid any network access).
gmp_dep = dependency('gmp')
boost_dep = dependency('boost')
number_deps = [gmp_dep, boost_dep]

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
subdir('src/io')
subdir('src/pipeline')
subdir('src/cli')

subdir('test')
subdir('bench')
if get_option('fuzz')
  subdir('test/fuzz')
endif
