// C ABI of the live cage checks (wasm/src/cage/cage_contacts.h): a mesh prepared once, addressed
// by an integer handle until cd_contacts_free, then checked against cages as they are edited.
// Statuses are cagedeform::Status as int.
#include <emscripten/emscripten.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "cage/cage_contacts.h"

namespace {

std::vector<std::unique_ptr<cagedeform::CageContacts>> contacts;  // handle h -> contacts[h - 1]

}  // namespace

extern "C" {

// Builds the mesh's tree; writes the handle to *handle.
EMSCRIPTEN_KEEPALIVE int cd_contacts_prepare(const double* V, int nV, const int32_t* F, int nF, int32_t* handle) {
  if (!V || !F || !handle || nV < 0 || nF < 0) return static_cast<int>(cagedeform::Status::InvalidArgument);
  auto prepared = std::make_unique<cagedeform::CageContacts>();
  const cagedeform::Status status = prepared->prepare(cagedeform::TriangleMesh::copyOf(V, nV, F, nF));
  if (status != cagedeform::Status::Ok) return static_cast<int>(status);
  contacts.push_back(std::move(prepared));
  *handle = static_cast<int32_t>(contacts.size());
  return 0;
}

// Writes one byte per mesh vertex (1: outside) and per cage triangle (1: touches the mesh), and
// counts[0] = outside vertices, counts[1] = crossing triangles, counts[2] = vertices tested.
EMSCRIPTEN_KEEPALIVE int cd_contacts_check(int32_t handle, const double* cageV, int nCV, const int32_t* cageF, int nCF,
                                           uint8_t* outside, uint8_t* crossing, int32_t* counts) {
  if (handle < 1 || handle > static_cast<int32_t>(contacts.size()) || !contacts[handle - 1] || !cageV || !cageF || !outside ||
      !crossing || !counts || nCV < 0 || nCF < 0)
    return static_cast<int>(cagedeform::Status::InvalidArgument);
  std::vector<uint8_t> out, cross;
  cagedeform::CageContacts& c = *contacts[handle - 1];
  const cagedeform::Status status = c.check(cagedeform::TriangleMesh::copyOf(cageV, nCV, cageF, nCF), out, cross);
  if (status != cagedeform::Status::Ok) return static_cast<int>(status);
  int32_t outsideCount = 0, crossingCount = 0;
  for (size_t i = 0; i < out.size(); ++i) outsideCount += (outside[i] = out[i]);
  for (size_t i = 0; i < cross.size(); ++i) crossingCount += (crossing[i] = cross[i]);
  counts[0] = outsideCount;
  counts[1] = crossingCount;
  counts[2] = c.lastTestedVertices();
  return 0;
}

EMSCRIPTEN_KEEPALIVE void cd_contacts_free(int32_t handle) {
  if (handle >= 1 && handle <= static_cast<int32_t>(contacts.size())) contacts[handle - 1].reset();
}

}  // extern "C"
