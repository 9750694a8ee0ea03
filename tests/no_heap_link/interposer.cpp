// No heap, at link level — the interposer. --wrap cannot reach into shared libraries
// (libccd.so, libstdc++.so, libc.so), so the program defines malloc and friends here: the dynamic
// linker binds every shared library's calls to these definitions (the executable comes first in
// symbol lookup). They count the calls made while armed and pass them to glibc.
#include <cstddef>
#include <cstring>

extern "C" {

void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);

static volatile bool g_armed = false;
static volatile long g_calls = 0;  // allocation calls while armed

static void note() {
  if (g_armed) g_calls = g_calls + 1;
}
void* malloc(std::size_t n) {
  note();
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t m) {
  note();
  return __libc_calloc(n, m);
}
void* realloc(void* p, std::size_t n) {
  note();
  return __libc_realloc(p, n);
}
void free(void* p) {
  if (p != nullptr) note();
  __libc_free(p);
}
void* aligned_alloc(std::size_t a, std::size_t n) {
  note();
  return __libc_memalign(a, n);
}
void* memalign(std::size_t a, std::size_t n) {
  note();
  return __libc_memalign(a, n);
}
int posix_memalign(void** out, std::size_t a, std::size_t n) {
  note();
  *out = __libc_memalign(a, n);
  return *out != nullptr || n == 0 ? 0 : 12;  // ENOMEM
}

void no_heap_arm(bool on) { g_armed = on; }
long no_heap_calls() { return g_calls; }

// The interposer is live: an allocation by a shared library (libc's strdup) while armed is
// counted. Leaves the count at zero.
bool no_heap_interposer_live() {
  g_calls = 0;
  g_armed = true;
  char* s = strdup("x");
  g_armed = false;
  const bool seen = g_calls == 1;
  __libc_free(s);
  g_calls = 0;
  return seen;
}

}  // extern "C"
