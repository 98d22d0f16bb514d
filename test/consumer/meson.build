# A tiny project that uses certmesh the way another project would: as a meson subproject
# or as an installed library found through pkg-config (-Dvia=...). Built and run by
# test/consumer/run.sh.
project('certmesh-consumer', 'cpp', default_options : ['cpp_std=c++20'])
if get_option('via') == 'subproject'
  subproject('certmesh', default_options : ['tests=disabled', 'bench=disabled'])
  certmesh = dependency('certmesh')
else
  certmesh = dependency('certmesh', method : 'pkg-config')
endif
executable('consumer', 'consumer.cpp', dependencies : certmesh)
