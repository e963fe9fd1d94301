/* Definitions that let one header be compiled both as OpenCL C and as C++17.
 *
 * Per-tetrahedron logic (permutations, tnext, the slicing tables and steps) is written once,
 * in headers that include this file, so the OpenCL path and the sequential path cannot drift
 * apart. Arithmetic is spelled out operation by operation (no dot(), no fused multiply-add:
 * the kernels turn FP_CONTRACT off and the host is built with -ffp-contract=off), so both
 * paths compute edge points to the same bits. */
#ifndef HS_KERNELS_COMMON_PORTABLE_H
#define HS_KERNELS_COMMON_PORTABLE_H

#ifdef __OPENCL_VERSION__
#pragma OPENCL FP_CONTRACT OFF
#define HS_GLOBAL __global
#define HS_CONSTANT __constant
#define HS_INLINE static inline
typedef uint hs_uint;
typedef uchar hs_uchar;
typedef int hs_int;
typedef float4 hs_float4;
typedef int4 hs_int4;
typedef uint4 hs_uint4;
#define HS_F4(a, b, c, d) ((float4)((a), (b), (c), (d)))
#define HS_SQRT(x) sqrt(x)
#define HS_RSQRT(x) rsqrt(x)
#define HS_FLOOR(x) floor(x)
#define HS_FMIN(a, b) fmin((a), (b))
#define HS_FMAX(a, b) fmax((a), (b))
#define HS_FABS(x) fabs(x)
#define HS_AS_UINT(x) as_uint(x)
#define HS_CLZ(x) clz(x)
/* PoCL's prefetch() is empty on the CPU; its compiler, Clang, has the builtin. */
#if defined(__clang__) && (defined(__x86_64__) || defined(__aarch64__))
#define HS_PREFETCH(p) __builtin_prefetch(p)
#else
#define HS_PREFETCH(p) prefetch((p), 1)
#endif
#define HS_ALWAYS_INLINE static inline __attribute__((always_inline))
#define HS_ALIGN16 /* float4 is 16-byte aligned in OpenCL C already */
#else
#include <cmath>
#include <cstdint>
#include <glm/vec4.hpp>
#define HS_GLOBAL
#define HS_CONSTANT inline constexpr
#define HS_INLINE inline
typedef std::uint32_t hs_uint;
typedef std::uint8_t hs_uchar;
typedef std::int32_t hs_int;
typedef glm::vec4 hs_float4;
typedef glm::ivec4 hs_int4;
typedef glm::uvec4 hs_uint4;
#define HS_F4(a, b, c, d) glm::vec4((a), (b), (c), (d))
#define HS_SQRT(x) std::sqrt(x)
#define HS_RSQRT(x) (1.0f / std::sqrt(x))
#define HS_FLOOR(x) std::floor(x)
#define HS_FMIN(a, b) std::fmin((a), (b))
#define HS_FMAX(a, b) std::fmax((a), (b))
#define HS_FABS(x) std::fabs(x)
#include <cstring>
inline std::uint32_t hs_as_uint(float x) {
  std::uint32_t u;
  std::memcpy(&u, &x, sizeof u);
  return u;
}
#define HS_AS_UINT(x) hs_as_uint(x)
/* Leading zero bits of a nonzero 32-bit value. */
#define HS_CLZ(x) ((hs_uint)__builtin_clz(x))
/* A hint to bring p's cache line in: no effect on results. */
#define HS_PREFETCH(p) __builtin_prefetch(p)
/* For a function whose only effects are prefetches: GCC deems such a function pure and drops
 * the call as dead before it would inline it (measured: no prefetch left), unless it is
 * inlined first. */
#define HS_ALWAYS_INLINE __attribute__((always_inline)) inline
/* glm::vec4 is 4-byte aligned; a struct shared with OpenCL C must align its float4 members as
 * the device does (host/engine/kernel_abi.h checks the sizes). */
#define HS_ALIGN16 alignas(16)
#endif

#endif
