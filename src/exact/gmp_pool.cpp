// Pooled allocation for GMP (exact/gmp_pool.hpp).
#include "certmesh/exact/gmp_pool.hpp"

#include <gmp.h>
#include <sys/mman.h>

#include <atomic>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace certmesh {

namespace {

constexpr std::size_t kGranule = 16;
constexpr std::size_t kClasses = 64;  // blocks of 16 .. 1024 bytes
constexpr std::size_t kLargest = kGranule * kClasses;
constexpr std::size_t kSlab = std::size_t{1} << 18;

char* region_base = nullptr;
std::size_t region_size = 0;
std::atomic<std::size_t> region_used{0};

struct FreeBlock {
  FreeBlock* next;
};

struct ThreadCache {
  FreeBlock* free_list[kClasses];
  char* bump;
  char* bump_end;
};
// Trivially destructible: usable during exit. The initial-exec model turns each access into
// one load from the thread pointer instead of a __tls_get_addr call from the shared library
// (half of the pool's instructions before); the 528 bytes fit the static TLS that glibc
// keeps for libraries, also when the library is loaded with dlopen.
[[gnu::tls_model("initial-exec")]] thread_local ThreadCache cache{};

std::size_t class_of(std::size_t n) { return n == 0 ? 0 : (n - 1) / kGranule; }

bool in_region(const void* p) {
  const char* c = static_cast<const char*>(p);
  return c >= region_base && c < region_base + region_size;
}

[[noreturn]] void out_of_memory(std::size_t n) {
  std::fprintf(stderr, "certmesh: out of memory (GMP asked for %zu bytes)\n", n);
  std::abort();
}

void* system_alloc(std::size_t n) {
  void* p = std::malloc(n == 0 ? 1 : n);
  if (p == nullptr) out_of_memory(n);
  return p;
}

void* pool_alloc(std::size_t n) {
  if (n > kLargest) return system_alloc(n);
  const std::size_t c = class_of(n);
  ThreadCache& t = cache;
  if (FreeBlock* b = t.free_list[c]) {
    t.free_list[c] = b->next;
    return b;
  }
  const std::size_t bytes = (c + 1) * kGranule;
  if (t.bump == nullptr || static_cast<std::size_t>(t.bump_end - t.bump) < bytes) {
    const std::size_t at = region_used.fetch_add(kSlab, std::memory_order_relaxed);
    if (at + kSlab > region_size) return system_alloc(n);  // the range is used up
    t.bump = region_base + at;
    t.bump_end = t.bump + kSlab;
  }
  void* p = t.bump;
  t.bump += bytes;
  return p;
}

void pool_free(void* p, std::size_t n) {
  if (p == nullptr) return;
  if (!in_region(p)) {
    std::free(p);
    return;
  }
  FreeBlock* b = static_cast<FreeBlock*>(p);
  const std::size_t c = class_of(n);
  b->next = cache.free_list[c];
  cache.free_list[c] = b;
}

void* pool_realloc(void* p, std::size_t old_n, std::size_t new_n) {
  if (p == nullptr) return pool_alloc(new_n);
  if (!in_region(p) && new_n > kLargest) {
    void* q = std::realloc(p, new_n);
    if (q == nullptr) out_of_memory(new_n);
    return q;
  }
  if (in_region(p) && new_n <= kLargest && class_of(old_n) == class_of(new_n)) return p;
  void* q = pool_alloc(new_n);
  std::memcpy(q, p, old_n < new_n ? old_n : new_n);
  pool_free(p, old_n);
  return q;
}

}  // namespace

bool install_gmp_pool() {
  static const bool installed = [] {
    // Reserve address space only (MAP_NORESERVE: pages are committed when touched); try
    // smaller ranges where the system's overcommit policy refuses a large one.
    for (std::size_t size = std::size_t{1} << 36; size >= (std::size_t{1} << 28); size /= 2) {
      void* p = mmap(nullptr, size, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
      if (p == MAP_FAILED) continue;
      region_base = static_cast<char*>(p);
      region_size = size;
      mp_set_memory_functions(pool_alloc, pool_realloc, pool_free);
      return true;
    }
    return false;
  }();
  return installed;
}

}  // namespace certmesh
