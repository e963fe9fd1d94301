/* The constant tables of a tetrahedron and of its 16 slicing cases (docs/DESIGN.md,
 * "Numbering" and "The 16 cases"). Constant tables, not switches: measured faster on PoCL.
 *
 *  - Local edge e joins labels HS_EDGE_END[e][0] < HS_EDGE_END[e][1]:
 *    0:01 1:02 2:03 3:12 4:13 5:23.
 *  - The case index of a tetrahedron is sum(state_i << i) over its labels, state 1 when the
 *    vertex is above or on the hyperplane.
 *  - HS_CASE_EDGES lists each case's triangles as local edges, generated on a positively
 *    oriented tetrahedron with the normal pointing from the side above to the side below; a
 *    quadrilateral (two and two) is two triangles with a fixed diagonal.
 *
 * Valid in C++17 and OpenCL C. */
#ifndef HS_KERNELS_COMMON_TABLES_H
#define HS_KERNELS_COMMON_TABLES_H

#include "common/portable.h"

HS_CONSTANT hs_uchar HS_EDGE_END[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
/* Cell-tuple labels (a, b, c, d) whose edge p0p1 is local edge e. */
HS_CONSTANT hs_uchar HS_EDGE_TUPLE[6] = {0xE4, 0x78, 0x9C, 0xC9, 0x2D, 0x4E};
/* Local edge of labels (a, b), a != b; 255 on the diagonal. */
HS_CONSTANT hs_uchar HS_EDGE_OF[4][4] = {{255, 0, 1, 2}, {0, 255, 3, 4}, {1, 3, 255, 5}, {2, 4, 5, 255}};
/* Per case: triangles, crossed-edge mask, and the triangles' local edges. */
HS_CONSTANT hs_uchar HS_CASE_TRIANGLES[16] = {0, 1, 1, 2, 1, 2, 2, 1, 1, 2, 2, 1, 2, 1, 1, 0};
HS_CONSTANT hs_uchar HS_CASE_CROSSED[16] = {0x00, 0x07, 0x19, 0x1E, 0x2A, 0x2D, 0x33, 0x34,
                                            0x34, 0x33, 0x2D, 0x2A, 0x1E, 0x19, 0x07, 0x00};
HS_CONSTANT hs_uchar HS_CASE_EDGES[16][6] = {
    {255, 255, 255, 255, 255, 255}, {2, 0, 1, 255, 255, 255}, {3, 0, 4, 255, 255, 255},
    {3, 1, 2, 3, 2, 4},             {5, 1, 3, 255, 255, 255}, {5, 2, 0, 5, 0, 3},
    {5, 1, 0, 5, 0, 4},             {5, 2, 4, 255, 255, 255}, {4, 2, 5, 255, 255, 255},
    {4, 0, 1, 4, 1, 5},             {3, 0, 2, 3, 2, 5},       {3, 1, 5, 255, 255, 255},
    {4, 2, 1, 4, 1, 3},             {4, 0, 3, 255, 255, 255}, {1, 0, 2, 255, 255, 255},
    {255, 255, 255, 255, 255, 255}};

/* Per case: the crossed edges in ascending order, and how many (3 or 4; 0 for cases 0, 15). */
HS_CONSTANT hs_uchar HS_CASE_NCROSSED[16] = {0, 3, 3, 4, 3, 4, 4, 3, 3, 4, 4, 3, 4, 3, 3, 0};
HS_CONSTANT hs_uchar HS_CASE_CROSSED_LIST[16][4] = {
    {0, 0, 0, 0}, {0, 1, 2, 0}, {0, 3, 4, 0}, {1, 2, 3, 4}, {1, 3, 5, 0}, {0, 2, 3, 5}, {0, 1, 4, 5}, {2, 4, 5, 0},
    {2, 4, 5, 0}, {0, 1, 4, 5}, {0, 2, 3, 5}, {1, 3, 5, 0}, {1, 2, 3, 4}, {0, 3, 4, 0}, {0, 1, 2, 0}, {0, 0, 0, 0}};
/* The index of the lowest set bit of a nonzero 32-bit mask. */
/* HS_CASE_TRIANGLES and HS_CASE_EDGES of a case in one word: the triangle count in bits 0-3,
 * then the six local edges, four bits each (unused ones 0). The triangle step's one load per
 * case, in place of the count and six bytes. */
HS_CONSTANT hs_uint HS_CASE_TRIANGLE_WORD[16] = {
    0x0000000u, 0x0001021u, 0x0004031u, 0x4232132u, 0x0003151u, 0x3050252u, 0x4050152u, 0x0004251u,
    0x0005241u, 0x5141042u, 0x5232032u, 0x0005131u, 0x3141242u, 0x0003041u, 0x0002011u, 0x0000000u};
/* Local edge i (0..5) of the case's triangle list in such a word. */
HS_INLINE hs_uint hs_word_edge(hs_uint word, hs_uint i) { return (word >> (4u + 4u * i)) & 15u; }

HS_INLINE hs_uint hs_lowest_bit(hs_uint m) { return 31u - HS_CLZ(m & (0u - m)); }

HS_CONSTANT hs_uchar HS_POPCOUNT6[64] = {0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4, 1, 2, 2, 3, 2, 3,
                                         3, 4, 2, 3, 3, 4, 3, 4, 4, 5, 1, 2, 2, 3, 2, 3, 3, 4, 2, 3, 3, 4,
                                         3, 4, 4, 5, 2, 3, 3, 4, 3, 4, 4, 5, 3, 4, 4, 5, 4, 5, 5, 6};
HS_INLINE hs_uint hs_popcount6(hs_uint m) { return HS_POPCOUNT6[m & 63u]; }

#endif
