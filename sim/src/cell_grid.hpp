#pragma once
// The cell grid of the event-driven engine (private to sim/): geometry of the periodic box, singly linked cell
// lists threaded through Body::cnext, and one occupancy bit per cell.
//
// Cells are addressed as (x, row = z nc + y); c = row nc + x. No integer division on the event path. Cell lists
// are singly linked: a cell holds 0.2 particles on average at phi = 0.1, so a removal finds its predecessor at
// once, and an insertion writes no other particle's record.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "engine_state.hpp"
#include "huge_pages.hpp"

namespace roughcool::sim::detail {

struct CellGrid {
  double L = 0, halfL = 0, cw = 1;
  int nc = 3;
  int stride[3] = {1, 1, 1};  // cell-index step per dimension
  int offset27[27] = {};      // cell-index offsets of the 3x3x3 neighbourhood (no wrap)
  int offset9[3][9] = {};     // of the 3x3 slab across dimension d, relative to the cell ahead
  // The two dimensions spanning the slab across d, x last where possible (runs of three along x).
  static constexpr int slab_dims[3][2] = {{2, 1}, {2, 0}, {1, 0}};
  unsigned interior_span = 0;  // nc - 2 interior coordinates 1 ... nc - 2 (none when nc < 4)
  big_vector<std::int32_t> head;
  big_vector<std::uint64_t> occ;  // occupancy bit per cell (by cell index)

  CellGrid() = default;
  CellGrid(std::size_t N, double box) : L(box), halfL(0.5 * box) {
    // Cell width L/nc >= 1 = diameter, at least 5 cells per side (see validate()), and at most 8 cells per sphere
    // (or 5 per side): in a dilute gas (phi < pi/48) the grid would otherwise outgrow the particles (phi = 1e-6,
    // N = 500: 2.6e8 cells), while wider cells only make a search look at more empty space. At phi = 0.101 the
    // cap is never reached (4.8 cells per sphere at N = 3250).
    nc = static_cast<int>(std::floor(std::min(L, std::max(5.0, std::cbrt(8.0 * static_cast<double>(N))))));
    if (nc > 30000) nc = 30000;  // int16 cell coordinates
    cw = L / nc;
    interior_span = nc >= 4 ? static_cast<unsigned>(nc - 2) : 0u;
    stride[0] = 1;
    stride[1] = nc;
    stride[2] = nc * nc;
    for (int m = 0, dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) offset27[m++] = dz * stride[2] + dy * stride[1] + dx;
    for (int d = 0; d < 3; ++d)
      for (int m = 0, o1 = -1; o1 <= 1; ++o1)
        for (int o2 = -1; o2 <= 1; ++o2) offset9[d][m++] = o1 * stride[slab_dims[d][0]] + o2 * stride[slab_dims[d][1]];
  }

  std::size_t cells() const { return static_cast<std::size_t>(nc) * nc * nc; }
  int cell_index(int x, int y, int z) const { return (z * nc + y) * nc + x; }
  int cell_index(const std::int16_t cc[3]) const { return cell_index(cc[0], cc[1], cc[2]); }
  int wrap(int c) const { return c < 0 ? c + nc : (c >= nc ? c - nc : c); }
  double min_image(double d) const { return d > halfL ? d - L : (d < -halfL ? d + L : d); }
  /// Cell coordinate of position x (clamped into the box).
  std::int16_t coordinate(double x) const {
    return static_cast<std::int16_t>(std::clamp(static_cast<int>(std::floor(x / cw)), 0, nc - 1));
  }

  // Cell coordinate x has a neighbour on both sides without wrapping. With nc >= 4 an interior neighbourhood spans
  // less than L/2 in every dimension, so the direct separation is the nearest image.
  bool interior(int x) const { return static_cast<unsigned>(x - 1) < interior_span; }
  bool interior(const std::int16_t cc[3]) const { return interior(cc[0]) && interior(cc[1]) && interior(cc[2]); }

  bool occupied(int c) const { return (occ[static_cast<std::size_t>(c) >> 6] >> (c & 63)) & 1u; }
  // Occupancy bits of cells c, c + 1, c + 2 (consecutive along x).
  std::uint32_t occupied3(int c) const {
    const std::size_t w = static_cast<std::size_t>(c) >> 6;
    const int sh = c & 63;
    std::uint64_t bits = occ[w] >> sh;
    if (sh > 61) bits |= occ[w + 1] << (64 - sh);
    return static_cast<std::uint32_t>(bits & 7u);
  }

  /// Empties every cell.
  void clear() {
    head.assign(cells(), -1);
    occ.assign((cells() + 63) / 64 + 1, 0);  // + 1: occupied3 may read past
  }
  void insert(ParticleState& s, std::int32_t i, const std::int16_t cc[3]) {
    const int c = cell_index(cc);
    s.slot[i].cell = c;
    occ[static_cast<std::size_t>(c) >> 6] |= std::uint64_t{1} << (c & 63);
    s.body[i].cnext = head[c];
    head[c] = i;
  }
  void remove(ParticleState& s, std::int32_t i) {
    const int c = s.slot[i].cell;
    std::int32_t* link = &head[c];
    while (*link != i) link = &s.body[*link].cnext;
    *link = s.body[i].cnext;
    if (head[c] < 0) occ[static_cast<std::size_t>(c) >> 6] &= ~(std::uint64_t{1} << (c & 63));
  }
  std::size_t memory_bytes() const { return head.capacity() * 4 + occ.capacity() * 8; }
};

}  // namespace roughcool::sim::detail
