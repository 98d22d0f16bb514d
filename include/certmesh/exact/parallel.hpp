// certmesh/exact/parallel.hpp — a small thread pool for index ranges whose items are
// independent: parallel_for(threads, n, f) calls f(i) once for every i in [0, n).
//
// Determinism is the caller's half of the contract: f(i) writes only to slot i of storage
// sized n beforehand (results[i] = ...), reads only shared state that nobody writes during
// the call, and the caller merges the slots afterwards in index order. Then every output is
// the same for any number of threads (the mesher's output bytes do not depend on --threads).
//
// Scheduling: the calling thread and up to threads - 1 helper threads take indices in
// increasing order from one atomic counter, in small chunks. Helpers are std::threads kept
// by the process (started on first need, joined at exit); the caller waits only for helpers
// that took part. threads == 1, a short range, and a call while another one runs (nested
// or from another thread) run inline on the calling thread.
//
// Exceptions: the first f(i) that throws stops the hand-out of indices above i; every index
// below it is still run, so the exception rethrown (after all threads joined) is the one of
// the smallest failing index, the one a sequential loop would have thrown first. A limit
// (RunObserver::check_time inside f) thus stops a parallel loop as promptly as a
// sequential one.
//
// Lives in exact, the module every other one uses, beside error.hpp: like the error types,
// it is infrastructure of all modules and uses nothing but std.
#pragma once

#include <cstddef>
#include <functional>

namespace certmesh {

// The hardware's thread count (at least 1): the default of every --threads option.
unsigned default_thread_count();

// Calls f(i) for every i in [0, n) on up to `threads` threads (see above); threads >= 1.
void parallel_for(unsigned threads, std::size_t n, const std::function<void(std::size_t)>& f);

}  // namespace certmesh
