// No heap, at link level — the negative control: a malloc call from the program's own objects,
// which --wrap must turn into the trap (ctest no_heap_link_trap_probe expects the crash).
#include <cstdio>
#include <cstdlib>

extern "C" void no_heap_probe_trap() {
  void* volatile p = std::malloc(16);
  std::printf("no_heap_link: malloc returned %p: the wrap is not in effect\n", p);
}
