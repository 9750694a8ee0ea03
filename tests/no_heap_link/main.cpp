// No heap, at link level: a program that uses lib/ only (tests/no_heap_link/planning_loop.hpp:
// every planner, every robot among every obstacle kind, 2D and 3D, over StaticWorld and
// StaticPlanner storage). tests/no_heap_link.cmake builds it with -fno-exceptions -fno-rtti and
// links it with malloc, calloc, realloc, free, aligned allocation and every operator new and
// delete wrapped (-Wl,--wrap=...) to traps (traps.cpp): any call from this program's objects or
// from the static libibrrt.a kills it, whether or not a test would have looked.
//
// --wrap cannot reach into shared libraries (libccd.so, libstdc++, libc), so the program also
// defines malloc and friends (interposer.cpp), which count every shared library's calls while the
// planning loop runs. The count must be zero. What each part covers: docs/robustness.md.
#include <sys/wait.h>
#include <unistd.h>

#include <cstddef>
#include <cstdio>
#include <cstring>

#include "planning_loop.hpp"

extern "C" {
void no_heap_arm(bool on);       // interposer.cpp
long no_heap_calls();            // interposer.cpp
bool no_heap_interposer_live();  // interposer.cpp
void no_heap_probe_trap();       // probe.cpp
}

int main(int argc, char** argv) {
  // The trap is live: with --probe-trap a child process calls malloc from the program's own
  // objects and must die of the trap's signal (ctest no_heap_link_trap_probe).
  if (argc > 1 && std::strcmp(argv[1], "--probe-trap") == 0) {
    std::fflush(nullptr);
    const pid_t child = fork();
    if (child == 0) {
      no_heap_probe_trap();
      _exit(0);
    }
    int status = 0;
    const bool trapped = child > 0 && waitpid(child, &status, 0) == child && WIFSIGNALED(status);
    std::printf("no_heap_link: a malloc call from the program %s\n",
                trapped ? "hit the trap" : "was not trapped");
    return trapped ? 0 : 1;
  }
  // The interposer is live (it counts a shared library's allocation), so the zero below means
  // something.
  if (!no_heap_interposer_live()) {
    std::printf("no_heap_link: the interposer did not see libc's strdup allocate\n");
    return 1;
  }

  long runs = 0;
  const bool ok = ibrrt::no_heap::every_robot_every_planner(
      [] { no_heap_arm(true); }, [] { no_heap_arm(false); },
      [&runs](const char* name, const ibrrt::no_heap::Outcome& o) {
        ++runs;
        std::printf(
            "no_heap_link: %-12s init %s, solve %s, %d nodes, %u narrowphase tests, "
            "%u libccd calls in the obstacle probes\n",
            name, ibrrt::to_string(o.init), ibrrt::to_string(o.solve), o.nodes, o.narrowphase,
            o.probe_ccd_calls);
      });
  std::printf("no_heap_link: %ld planning loops, %ld allocation calls from shared libraries\n",
              runs, no_heap_calls());
  return ok && runs == 24 && no_heap_calls() == 0 ? 0 : 1;
}
