// Status codes that cross the C ABI. Their names (kStatusNames) are exported too
// (cd_status_name), and the TypeScript wrapper (web/core/status.ts) is tested against them.
#pragma once

namespace cagedeform {

enum class Status : int {
  Ok = 0,
  InvalidArgument = 1,      // null pointer, negative count, index out of range
  NonFiniteInput = 2,       // NaN or Inf in coordinates
  EmptyMesh = 3,            // no vertices or no triangles
  OpenCage = 4,             // cage has boundary edges
  NonManifoldCage = 5,      // an edge shared by more than two triangles, or inconsistent orientation
  OutOfMemory = 6,          // allocation failed
  Cancelled = 7,            // caller asked to stop
  InternalError = 8,        // a computation failed (e.g. factorization); a bug
};

// Names by value, the source of the TypeScript list.
inline constexpr const char* kStatusNames[] = {
    "ok", "invalidArgument", "nonFiniteInput", "emptyMesh", "openCage", "nonManifoldCage", "outOfMemory", "cancelled",
    "internalError",
};
inline constexpr int kStatusCount = static_cast<int>(sizeof(kStatusNames) / sizeof(kStatusNames[0]));
static_assert(kStatusCount == static_cast<int>(Status::InternalError) + 1, "one name per status");

}  // namespace cagedeform
