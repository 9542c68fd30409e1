// Helpers shared by the native tests and benchmarks: a minimal OBJ reader for fixtures
// (the product's parser is web/core/obj_parser.ts) and paths to test data.
#pragma once
#include <string>

#include "common/triangle_mesh.h"

namespace cagedeform::testing {

// Reads `v` and `f` records (polygons fan-triangulated, 1-based and negative indices).
// Throws std::runtime_error when the file cannot be read.
TriangleMesh readObj(const std::string& path);

std::string fixturePath(const std::string& name);     // tests/fixtures/<name>
std::string sharedDataPath(const std::string& name);  // ../shared/data/<name>
bool fileExists(const std::string& path);

// Every triangle split into four at its edge midpoints, each shared midpoint made once (a
// closed mesh stays closed and conforming); the old vertices keep their indices.
TriangleMesh subdivided(const TriangleMesh& mesh);

}  // namespace cagedeform::testing
