// ibrrt — library-wide types and options. Platform facts live in ports/, not here.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>

// IBRRT_EIGEN_NO_MALLOC (CMake option of the same name): Eigen checks at run time that nothing
// allocates while Eigen::internal::set_is_malloc_allowed(false) holds, and its eigen_assert goes
// to the port's assert sink even under NDEBUG, so the check stays on in release builds. Eigen
// must not have been included yet, or its own eigen_assert is already fixed.
#ifdef IBRRT_EIGEN_NO_MALLOC
#if defined(EIGEN_WORLD_VERSION)
#error "IBRRT_EIGEN_NO_MALLOC: include an ibrrt header before any Eigen header"
#endif
#ifndef EIGEN_RUNTIME_NO_MALLOC
#define EIGEN_RUNTIME_NO_MALLOC
#endif
extern "C" void ibrrt_assert_failed(const char* file, int line, const char* expression);
#define eigen_assert(cond) ((cond) ? (void)0 : ibrrt_assert_failed(__FILE__, __LINE__, #cond))
#endif

#include <Eigen/Core>

// IBRRT_SCALAR (a one-token floating-point type: float, the default, or double) sets every
// struct that holds a Scalar, so it is part of the ABI: the library's contents live in the inline
// namespace ibrrt::scalar_<type> (ibrrt::scalar_float::World<2>, ...). A file built with another
// IBRRT_SCALAR than the library then names other symbols and fails to link, where it would
// otherwise link and read the structs wrongly (tests/abi.cmake checks the symbols). Code names
// everything as ibrrt::X, as before. Status (status.hpp) holds no Scalar and stays in ibrrt.
#define IBRRT_ABI_CAT_(a, b) a##b
#define IBRRT_ABI_CAT(a, b) IBRRT_ABI_CAT_(a, b)
#ifdef IBRRT_SCALAR
#define IBRRT_ABI IBRRT_ABI_CAT(scalar_, IBRRT_SCALAR)
#else
#define IBRRT_ABI scalar_float
#endif

namespace ibrrt::inline IBRRT_ABI {

// Node positions and costs. float halves the node pool against double and is ample for
// scenes of a few thousand units (cost rounding ~1e-7 relative per edge).
//
// The API takes Scalar: with float, a double argument (a literal such as 0.1, or a double
// variable) is narrowed at the caller's call site or assignment, where -Wfloat-conversion
// (part of -Wconversion) reports it when the value changes; the headers themselves narrow only
// by explicit casts, so they are clean under -Wconversion -Wfloat-conversion -Wdouble-promotion
// (tests/abi.cmake compiles them so). Brace initialisation (Params{.gamma = 0.1}) refuses the
// narrowing outright.
#ifdef IBRRT_SCALAR
using Scalar = IBRRT_SCALAR;
#else
using Scalar = float;
#endif
static_assert(std::numeric_limits<Scalar>::is_iec559, "IBRRT_SCALAR must be float or double");

template <int Dim>
using Vec = Eigen::Matrix<Scalar, Dim, 1>;

template <int Dim>
using Mat = Eigen::Matrix<Scalar, Dim, Dim>;

// Nodes are named by integer indices into the pool; kNoNode is "none".
using NodeIndex = std::int32_t;
inline constexpr NodeIndex kNoNode = -1;

inline constexpr Scalar kInfinity = std::numeric_limits<Scalar>::infinity();

// Alignment every caller-provided storage block must have.
inline constexpr std::size_t kStorageAlignment = 16;

}  // namespace ibrrt::inline IBRRT_ABI

// Programmer errors (broken invariants, misuse that a status cannot describe) go to the port's
// assert sink. lib/ gives a weak default that traps; a port defines ibrrt_assert_failed to report.
extern "C" void ibrrt_assert_failed(const char* file, int line, const char* expression);

#if defined(NDEBUG) && !defined(IBRRT_VALIDATE)
#define IBRRT_ASSERT(cond) ((void)0)
#else
#define IBRRT_ASSERT(cond) ((cond) ? (void)0 : ibrrt_assert_failed(__FILE__, __LINE__, #cond))
#endif
