// certmesh/exact/gmp_pool.hpp — an opt-in pooled allocator for GMP's limbs.
//
// Why: exact arithmetic on small numbers is dominated by allocation. Every Rational is two
// GMP integers whose limbs live on the heap, and a temporary is created and freed per
// operation; in `certmesh mesh` and `certmesh pslg` malloc, free and realloc were about a
// fifth to a third of all instructions (bench/README "Pooled GMP allocation"). GMP passes
// the block size to its free and realloc functions, so a pool needs no block headers:
//
//   one reserved address range (mmap, MAP_NORESERVE), carved into per-thread slabs
//      |- slab of thread A -|- slab of thread B -|- slab of thread A -| ...  (bump pointer)
//   per thread: one free list per size class (16-byte steps up to 1 KiB)
//   larger blocks, and every block allocated before the pool was installed: malloc/free
//
// A block freed by another thread than the one that allocated it joins the freeing thread's
// list (every block is just memory of its class). Memory is never returned to the system,
// as glibc rarely does for small blocks either. Values and output bytes do not depend on
// the allocator.
//
// Process-wide, so the library never installs it by itself (no settings forced on a parent
// project): the `certmesh` command calls install_gmp_pool() first thing in main. Before
// that, and when the address range cannot be reserved, GMP keeps its default functions.
#pragma once

namespace certmesh {

// Installs the pool as GMP's memory functions (mp_set_memory_functions) for the rest of the
// process; idempotent. Returns whether the pool is in use.
bool install_gmp_pool();

}  // namespace certmesh
