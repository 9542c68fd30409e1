// C ABI of the Green coordinates module (wasm/src/green): coordinates (optimized and
// reference) and the per-frame ψ pass. Statuses are cagedeform::Status as int. The φ pass of a
// deformation is the MVC interpolation (mvc_api.cpp) on the φ block.
#include <emscripten/emscripten.h>

#include <cstdint>

#include "green/green_cage.h"
#include "green/green_coordinates.h"
#include "green/green_interpolate.h"
#include "green/green_reference.h"

extern "C" {

// coordinates: (#C + #T) by #P float32, φ rows then ψ rows (coordinates[row * rowStride + p];
// rowStride 0 means pointCount).
EMSCRIPTEN_KEEPALIVE int cd_green_coordinates(const double* points, int pointCount, const double* cageVertices,
                                              int cageVertexCount, const int32_t* cageTriangles,
                                              int cageTriangleCount, float* coordinates, double rowStride) {
  return static_cast<int>(cagedeform::greenCoordinates(points, pointCount, cageVertices, cageVertexCount,
                                                       cageTriangles, cageTriangleCount, coordinates,
                                                       static_cast<int64_t>(rowStride)));
}

// Same layout in double, from the paper's Algorithm 1 (test oracle; interior points only).
EMSCRIPTEN_KEEPALIVE int cd_green_coordinates_reference(const double* points, int pointCount,
                                                        const double* cageVertices, int cageVertexCount,
                                                        const int32_t* cageTriangles, int cageTriangleCount,
                                                        double* coordinates) {
  return static_cast<int>(cagedeform::greenCoordinatesReference(points, pointCount, cageVertices, cageVertexCount,
                                                                cageTriangles, cageTriangleCount, coordinates));
}

// +1 when the triangles' winding gives outward normals, −1 when inward.
EMSCRIPTEN_KEEPALIVE int cd_green_orientation(const double* cageVertices, const int32_t* cageTriangles,
                                              int cageTriangleCount) {
  return cagedeform::greenCageOrientation(cageVertices, cageTriangles, cageTriangleCount);
}

// out[k] = s n'(cage) − s n'(reference) of face faces[k] (reference, faces may be null).
EMSCRIPTEN_KEEPALIVE void cd_green_face_vectors(const double* restCage, const double* cage, const double* reference,
                                                const int32_t* triangles, int orientation, const int32_t* faces,
                                                int faceCount, double* out) {
  cagedeform::greenFaceVectors(restCage, cage, reference, triangles, orientation, faces, faceCount, out);
}

// out += Σ_k psi[faces[k]] · vectors[k] (faces may be null).
EMSCRIPTEN_KEEPALIVE void cd_green_add_face_columns(const float* psi, int pointCount, const int32_t* faces,
                                                    int faceCount, const double* vectors, float* out) {
  cagedeform::addFaceColumns(psi, pointCount, faces, faceCount, vectors, out);
}

// The same on ψ / psiScale stored as 16-bit codes (cd_floats_to_weights16).
EMSCRIPTEN_KEEPALIVE void cd_green_add_face_columns16(const uint16_t* psi, double psiScale, int pointCount,
                                                      const int32_t* faces, int faceCount, const double* vectors,
                                                      float* out) {
  cagedeform::addFaceColumns16(psi, psiScale, pointCount, faces, faceCount, vectors, out);
}

}  // extern "C"
