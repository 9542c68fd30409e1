// Status codes that cross the C ABI. The TypeScript wrapper (web/core/status.ts)
// maps each to a readable message; keep the two lists in the same order.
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

}  // namespace cagedeform
