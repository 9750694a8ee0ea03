// ibrrt host port — the assert sink: lib's programmer-error reports, printed where a user sees
// them. Overrides the weak default in lib/src/status.cpp (which only traps).
#include <cstdio>
#include <cstdlib>

extern "C" void ibrrt_assert_failed(const char* file, int line, const char* expression) {
  std::fprintf(stderr, "%s:%d: assertion failed: %s\n", file, line, expression);
  std::fflush(stderr);
  std::abort();
}
