# Benchmark programs (never run as tests; results recorded in bench/README.md).
# Add each bench_<name>.cpp here.
executable('bench_predicates', 'bench_predicates.cpp', dependencies : [geom_dep])
