/* Definitions that let one header be compiled both as OpenCL C and as C++17.
 *
 * Per-tetrahedron logic (permutations, tnext, the slicing tables) is written once, in headers
 * that include this file, so the OpenCL path and the sequential path cannot drift apart. */
#ifndef HS_KERNELS_COMMON_PORTABLE_H
#define HS_KERNELS_COMMON_PORTABLE_H

#ifdef __OPENCL_VERSION__
#define HS_GLOBAL __global
#define HS_CONSTANT __constant
#define HS_INLINE inline
typedef uint hs_uint;
typedef uchar hs_uchar;
typedef int hs_int;
#else
#include <cstdint>
#define HS_GLOBAL
#define HS_CONSTANT static constexpr
#define HS_INLINE inline
typedef std::uint32_t hs_uint;
typedef std::uint8_t hs_uchar;
typedef std::int32_t hs_int;
#endif

#endif
