// The types shared by the host and the kernels, tied to their OpenCL C sizes and layouts: a
// buffer of hs_float4 on the host is a buffer of float4 on the device, and an hs_plane passed
// by value has the device's 80-byte layout.
#pragma once

#include <cstddef>

#include "cl/cl_config.h"
#include "common/double_point.h"
#include "common/plane.h"
#include "common/portable.h"
#include "common/slice.h"

namespace hs {

static_assert(sizeof(hs_float4) == sizeof(cl_float4), "hs_float4 is OpenCL's float4");
static_assert(sizeof(hs_int4) == sizeof(cl_int4), "hs_int4 is OpenCL's int4");
static_assert(sizeof(hs_uint4) == sizeof(cl_uint4), "hs_uint4 is OpenCL's uint4");
static_assert(sizeof(hs_uint) == sizeof(cl_uint) && sizeof(hs_int) == sizeof(cl_int), "32-bit integers");
static_assert(sizeof(hs_uchar) == sizeof(cl_uchar) && sizeof(float) == sizeof(cl_float), "uchar and float");
// OpenCL C: four float4 at 0, 16, 32, 48, then float d at 64, uint flip at 68 and uint axes at
// 72, rounded up to the struct's 16-byte alignment.
static_assert(sizeof(hs_plane) == 80 && alignof(hs_plane) == 16, "hs_plane as OpenCL lays it out");
static_assert(offsetof(hs_plane, e1) == 16 && offsetof(hs_plane, e3) == 48, "hs_plane basis");
static_assert(offsetof(hs_plane, d) == 64 && offsetof(hs_plane, flip) == 68 && offsetof(hs_plane, axes) == 72,
              "hs_plane offset, flip and axes");

// The slice's compact records: four 32-bit words.
static_assert(sizeof(hs_active) == 16 && offsetof(hs_active, first_vertex) == 12, "hs_active as OpenCL lays it out");

// The router's records: four gluing words, then a float4 at 16 (HS_RING_SLOT_WORDS words).
static_assert(sizeof(hs_ring_slot) == 32 && offsetof(hs_ring_slot, normal) == 16 &&
                  sizeof(hs_ring_slot) == 4 * HS_RING_SLOT_WORDS,
              "hs_ring_slot as OpenCL lays it out");

// The self-check's tree: one uint.
static_assert(sizeof(hs_dp_tree) == 4, "hs_dp_tree as OpenCL lays it out");

}  // namespace hs
