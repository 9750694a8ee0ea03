// ibrrt-vs-ompl — counts every heap allocation of the process (malloc and its kin, which
// operator new calls) and the bytes live, for "heap allocations per iteration" and "bytes per
// vertex". Only this tool links it: it replaces glibc's malloc entry points for the process.
#pragma once

#include <cstdint>

namespace ibrrt::vs_ompl {

struct HeapCounts {
  std::uint64_t allocations = 0;  // malloc, calloc, realloc, memalign-family calls
  std::int64_t live_bytes = 0;    // usable bytes allocated and not yet freed
};

HeapCounts heap_counts();

}  // namespace ibrrt::vs_ompl
