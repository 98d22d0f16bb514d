# libFuzzer targets (test/fuzz/README.md): only with -Dfuzz=true and clang, never by default.
# The libraries they link get coverage instrumentation from -Dcpp_args=-fsanitize=fuzzer-no-link
# at setup (README); the targets themselves link libFuzzer's main with -fsanitize=fuzzer.
if cxx.get_id() != 'clang'
  error('-Dfuzz=true needs clang (CXX=clang++): libFuzzer is part of clang')
endif
fuzz_probe = '''#include <cstddef>
#include <cstdint>
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }'''
if not cxx.links(fuzz_probe, args : ['-fsanitize=fuzzer'], name : 'libFuzzer (-fsanitize=fuzzer)')
  error('clang cannot link -fsanitize=fuzzer (Debian: apt-get install libclang-rt-14-dev)')
endif

fuzz_targets = {
  'fuzz_curve_json' : [io_dep],
  'fuzz_svg' : [io_dep],
  'fuzz_poly' : [io_dep],
  'fuzz_msh' : [io_dep],
  'fuzz_mesh_json' : [io_dep],
  'fuzz_mesher' : [pipeline_dep, io_dep],
}
foreach name, deps : fuzz_targets
  executable(name, name + '.cpp',
    dependencies : deps,
    cpp_args : ['-fsanitize=fuzzer'],
    link_args : ['-fsanitize=fuzzer'],
    build_by_default : false)
endforeach
