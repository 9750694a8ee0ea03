// ibrrt-vs-ompl — the counting allocator (alloc_counter.hpp). glibc lets an executable define
// malloc and friends and exports its own as __libc_*; operator new calls malloc, so both C and
// C++ allocations of every library (OMPL, Boost, libstdc++) are counted. free needs no
// replacement for correctness, only for the live-byte count.
#include "alloc_counter.hpp"

#include <malloc.h>

#include <atomic>
#include <cerrno>
#include <cstddef>

namespace {

std::atomic<std::uint64_t> g_allocations{0};
std::atomic<std::int64_t> g_live{0};

}  // namespace

#if defined(__SANITIZE_ADDRESS__)
// Under AddressSanitizer the runtime owns malloc (replacing it would bypass the runtime and
// crash at start-up); its allocator calls these hooks instead. Declared here: GCC ships the
// runtime but not <sanitizer/allocator_interface.h>.
extern "C" {
int __sanitizer_install_malloc_and_free_hooks(void (*)(const volatile void*, std::size_t),
                                              void (*)(const volatile void*));
std::size_t __sanitizer_get_allocated_size(const volatile void* p);
}
namespace {
void on_malloc(const volatile void*, std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  g_live.fetch_add(static_cast<std::int64_t>(size), std::memory_order_relaxed);
}
void on_free(const volatile void* p) {
  g_live.fetch_sub(static_cast<std::int64_t>(__sanitizer_get_allocated_size(p)),
                   std::memory_order_relaxed);
}
[[maybe_unused]] const int g_hooks = __sanitizer_install_malloc_and_free_hooks(on_malloc, on_free);
}  // namespace
#else
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* p);
}

namespace {

void* counted(void* p) {
  if (p != nullptr) {
    g_allocations.fetch_add(1, std::memory_order_relaxed);
    g_live.fetch_add(static_cast<std::int64_t>(malloc_usable_size(p)), std::memory_order_relaxed);
  }
  return p;
}

void uncount(void* p) {
  if (p != nullptr) {
    g_live.fetch_sub(static_cast<std::int64_t>(malloc_usable_size(p)), std::memory_order_relaxed);
  }
}

}  // namespace

extern "C" {

void* malloc(std::size_t size) { return counted(__libc_malloc(size)); }
void* calloc(std::size_t count, std::size_t size) { return counted(__libc_calloc(count, size)); }
void* realloc(void* p, std::size_t size) {
  uncount(p);
  void* q = __libc_realloc(p, size);
  if (q == nullptr && size != 0) {  // failed: p is untouched and still live
    if (p != nullptr) g_live.fetch_add(static_cast<std::int64_t>(malloc_usable_size(p)));
    return nullptr;
  }
  return counted(q);
}
void free(void* p) {
  uncount(p);
  __libc_free(p);
}
void* memalign(std::size_t alignment, std::size_t size) {
  return counted(__libc_memalign(alignment, size));
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  return counted(__libc_memalign(alignment, size));
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  if (alignment < sizeof(void*) || (alignment & (alignment - 1)) != 0) return EINVAL;
  void* p = counted(__libc_memalign(alignment, size));
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}

}  // extern "C"
#endif  // __SANITIZE_ADDRESS__

namespace ibrrt::vs_ompl {

HeapCounts heap_counts() {
  HeapCounts c;
  c.allocations = g_allocations.load(std::memory_order_relaxed);
  c.live_bytes = g_live.load(std::memory_order_relaxed);
  return c;
}

}  // namespace ibrrt::vs_ompl
