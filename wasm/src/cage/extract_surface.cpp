#include "cage/extract_surface.h"

namespace cagedeform {
namespace {

// Corners of the face of cell (0,0,0) on side `d` (0: -x, 1: +x, 2: -y, 3: +y, 4: -z, 5: +z),
// counter-clockwise seen from outside.
constexpr int kFaceCorners[6][4][3] = {
    {{0, 0, 0}, {0, 0, 1}, {0, 1, 1}, {0, 1, 0}},  // -x
    {{1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {1, 0, 1}},  // +x
    {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}},  // -y
    {{0, 1, 0}, {0, 1, 1}, {1, 1, 1}, {1, 1, 0}},  // +y
    {{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}},  // -z
    {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}},  // +z
};
constexpr int kStep[6][3] = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};

template <class Emit>
void forEachBoundaryFace(const VoxelGrid& grid, Emit&& emit) {
  for (int k = 0; k < grid.dims[2]; ++k)
    for (int j = 0; j < grid.dims[1]; ++j)
      for (int i = 0; i < grid.dims[0]; ++i) {
        if (!grid.solid(i, j, k)) continue;
        for (int d = 0; d < 6; ++d)
          if (!grid.solid(i + kStep[d][0], j + kStep[d][1], k + kStep[d][2])) emit(i, j, k, d);
      }
}

// Whether the face (cell, side d) is split along its corners 0-2 (else 1-3): a checkerboard,
// and with a mirror axis, in the upper half the reflection of the mirror face's choice.
bool splitAlong02(const VoxelGrid& grid, int i, int j, int k, int d, int axis) {
  int c[3] = {i, j, k};
  const int n = grid.dims[axis < 0 ? 0 : axis];
  if (axis < 0 || 2 * c[axis] < n) return ((i + j + k) & 1) != 0;
  int m[3] = {c[0], c[1], c[2]};
  m[axis] = n - 1 - c[axis];
  const int md = d / 2 == axis ? d ^ 1 : d;
  const bool mirrored02 = ((m[0] + m[1] + m[2]) & 1) != 0;
  // One end of the mirror face's diagonal, reflected (grid point x -> n - x along the axis).
  const int corner = mirrored02 ? 0 : 1;
  int p[3];
  for (int t = 0; t < 3; ++t) p[t] = m[t] + kFaceCorners[md][corner][t];
  p[axis] = n - p[axis];
  for (int q : {0, 2}) {
    bool same = true;
    for (int t = 0; t < 3; ++t) same &= c[t] + kFaceCorners[d][q][t] == p[t];
    if (same) return true;
  }
  return false;
}

}  // namespace

void extractVoxelSurface(const VoxelGrid& grid, std::vector<Vec3>& corners,
                         std::vector<std::array<int32_t, 3>>& triangles, int mirrorAxis,
                         std::vector<int32_t>* mirror) {
  corners.clear();
  triangles.clear();
  const int64_t vx = grid.dims[0] + 1, vy = grid.dims[1] + 1, vz = grid.dims[2] + 1;
  std::vector<int32_t> id(static_cast<size_t>(vx * vy * vz), -1);
  forEachBoundaryFace(grid, [&](int i, int j, int k, int d) {
    int32_t q[4];
    for (int c = 0; c < 4; ++c) {
      const int x = i + kFaceCorners[d][c][0], y = j + kFaceCorners[d][c][1], z = k + kFaceCorners[d][c][2];
      int32_t& slot = id[static_cast<size_t>((z * vy + y) * vx + x)];
      if (slot < 0) {
        slot = static_cast<int32_t>(corners.size());
        corners.push_back(grid.corner(x, y, z));
      }
      q[c] = slot;
    }
    // Alternate the diagonal in a checkerboard so the triangulation has no preferred direction.
    if (splitAlong02(grid, i, j, k, d, mirrorAxis)) {
      triangles.push_back({q[0], q[1], q[2]});
      triangles.push_back({q[0], q[2], q[3]});
    } else {
      triangles.push_back({q[0], q[1], q[3]});
      triangles.push_back({q[1], q[2], q[3]});
    }
  });
  if (mirrorAxis < 0 || !mirror) return;
  mirror->assign(corners.size(), -1);
  const int64_t n = grid.dims[mirrorAxis];
  for (int64_t z = 0; z < vz; ++z)
    for (int64_t y = 0; y < vy; ++y)
      for (int64_t x = 0; x < vx; ++x) {
        const int32_t v = id[static_cast<size_t>((z * vy + y) * vx + x)];
        if (v < 0) continue;
        int64_t p[3] = {x, y, z};
        p[mirrorAxis] = n - p[mirrorAxis];
        (*mirror)[v] = id[static_cast<size_t>((p[2] * vy + p[1]) * vx + p[0])];
      }
}

int64_t countVoxelSurfaceTriangles(const VoxelGrid& grid) {
  int64_t count = 0;
  forEachBoundaryFace(grid, [&](int, int, int, int) { count += 2; });
  return count;
}

}  // namespace cagedeform
