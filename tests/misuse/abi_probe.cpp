// Compiled twice by tests/misuse.cmake, with the default IBRRT_SCALAR (float) and with
// IBRRT_SCALAR=double: the symbols each object needs from the library name the scalar
// (ibrrt::scalar_float::World<2>::finalize() against ibrrt::scalar_double::...), so a file built
// with another scalar than the library cannot link to it. abi_check.cmake reads them with nm.
#include "ibrrt/ibrrt.hpp"

// (Out-of-line library functions whose signatures name no Scalar: before the inline namespace,
// both builds needed the same symbols and linked, reading the structs with the wrong layout.)
ibrrt::Status abi_probe_finalize(ibrrt::World<2>& world) { return world.finalize(); }
ibrrt::Status abi_probe_step(ibrrt::IbRrtStar<2>& planner) { return planner.step(); }
