// No heap, at link level — the traps. tests/no_heap_link.cmake links the program with
// -Wl,--wrap=SYMBOL for each allocation function below, so every reference to SYMBOL from an
// object or archive of the link (the planning loop, libibrrt.a) calls __wrap_SYMBOL here and
// dies. (A reference inside a file that also defines SYMBOL is not wrapped, which is why the
// interposer is in a file of its own.)
#include <cstddef>

extern "C" {

[[noreturn]] static void trap() { __builtin_trap(); }
void* __wrap_malloc(std::size_t) { trap(); }
void* __wrap_calloc(std::size_t, std::size_t) { trap(); }
void* __wrap_realloc(void*, std::size_t) { trap(); }
void __wrap_free(void*) { trap(); }
void* __wrap_aligned_alloc(std::size_t, std::size_t) { trap(); }
int __wrap_posix_memalign(void**, std::size_t, std::size_t) { trap(); }
void* __wrap_memalign(std::size_t, std::size_t) { trap(); }
void* __wrap_valloc(std::size_t) { trap(); }
// operator new / new[] (plain, nothrow, aligned, aligned nothrow) and every operator delete.
void* __wrap__Znwm(std::size_t) { trap(); }
void* __wrap__Znam(std::size_t) { trap(); }
void* __wrap__ZnwmRKSt9nothrow_t(std::size_t, const void*) { trap(); }
void* __wrap__ZnamRKSt9nothrow_t(std::size_t, const void*) { trap(); }
void* __wrap__ZnwmSt11align_val_t(std::size_t, std::size_t) { trap(); }
void* __wrap__ZnamSt11align_val_t(std::size_t, std::size_t) { trap(); }
void* __wrap__ZnwmSt11align_val_tRKSt9nothrow_t(std::size_t, std::size_t, const void*) { trap(); }
void* __wrap__ZnamSt11align_val_tRKSt9nothrow_t(std::size_t, std::size_t, const void*) { trap(); }
void __wrap__ZdlPv(void*) { trap(); }
void __wrap__ZdaPv(void*) { trap(); }
void __wrap__ZdlPvm(void*, std::size_t) { trap(); }
void __wrap__ZdaPvm(void*, std::size_t) { trap(); }
void __wrap__ZdlPvSt11align_val_t(void*, std::size_t) { trap(); }
void __wrap__ZdaPvSt11align_val_t(void*, std::size_t) { trap(); }
void __wrap__ZdlPvmSt11align_val_t(void*, std::size_t, std::size_t) { trap(); }
void __wrap__ZdaPvmSt11align_val_t(void*, std::size_t, std::size_t) { trap(); }

}  // extern "C"
