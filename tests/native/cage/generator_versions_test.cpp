// Generator versions stay stable: a share link or session that names a generated cage by its
// settings and generator version must rebuild it bit for bit, so every old version's output
// for fixed inputs is pinned by a hash of its bytes (FNV-1a 64 over the vertex doubles, then
// the triangle indices). The hashes were taken from the build that introduced each version
// (versions 1-4: before generator 5 was added; 5, 6, 7 and 8: when each was added); a change here means old links rebuild another
// cage. The current version is pinned too, so that changing it means adding a version.
#include <gtest/gtest.h>

#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <string>

#include "cage/generate_cage.h"
#include "test_support.h"

namespace cagedeform {
namespace {

uint64_t fnv1a(const void* data, size_t bytes, uint64_t h) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}

uint64_t cageHash(const TriangleMesh& cage) {
  uint64_t h = 14695981039346656037ull;
  h = fnv1a(cage.vertices.data(), cage.vertices.size() * sizeof(double), h);
  return fnv1a(cage.triangles.data(), cage.triangles.size() * sizeof(int32_t), h);
}

struct Pinned {
  const char* mesh;
  int version;
  double sparseness;
  int targetFaces;
  uint64_t hash;
  int symmetry = -1;
};

class GeneratorVersion : public ::testing::TestWithParam<Pinned> {};

TEST_P(GeneratorVersion, RebuildsTheSameCage) {
  const Pinned& c = GetParam();
  const TriangleMesh mesh = testing::readObj(testing::fixturePath(c.mesh));
  CageParams params;
  params.generatorVersion = c.version;
  params.sparseness = c.sparseness;
  params.targetFaces = c.targetFaces;
  params.symmetryAxis = c.symmetry;
  TriangleMesh cage;
  CageTimings timings;
  ASSERT_EQ(generateCage(mesh, params, cage, timings), Status::Ok);
  const uint64_t h = cageHash(cage);
  EXPECT_EQ(h, c.hash) << "got 0x" << std::hex << h << " (" << std::dec << cage.triangleCount() << " faces)";
}

std::string pinnedName(const ::testing::TestParamInfo<Pinned>& info) {
  std::string name = info.param.mesh;
  name = name.substr(0, name.find('.'));
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  name += "_v" + std::to_string(info.param.version);
  name += info.param.targetFaces > 0 ? "_faces" + std::to_string(info.param.targetFaces)
                                     : "_sF" + std::to_string(static_cast<int>(info.param.sparseness * 10 + 0.5));
  if (info.param.symmetry >= 0) name += "_sym" + std::string(1, "xyz"[info.param.symmetry]);
  return name;
}

INSTANTIATE_TEST_SUITE_P(Pinned, GeneratorVersion,
                         ::testing::Values(Pinned{"spot.obj", 1, 0.5, 300, 0xd2c53cc91f9d4987ull}, Pinned{"spot.obj", 2, 0.5, 300, 0x5b7d494486ca9d3eull},
                                           Pinned{"spot.obj", 3, 0.5, 300, 0x3275299eb7efbe0dull}, Pinned{"spot.obj", 4, 0.5, 300, 0x39e6f7de6f29628full},
                                           Pinned{"spot.obj", 1, 0.5, 0, 0xf5adec4f5b36c17cull}, Pinned{"spot.obj", 4, 0.5, 0, 0xf5adec4f5b36c17cull},
                                           Pinned{"bunny-small.obj", 4, 0.8, 0, 0xbeb2726418eb7a76ull},
                                           Pinned{"bunny-small.obj", 4, 0.5, 500, 0x94721c132e576717ull},
                                           Pinned{"cow.obj", 4, 0.5, 1000, 0xc9f124101d5b217full},
                                           Pinned{"spot.obj", 5, 0.5, 300, 0x02a7687db49623deull},
                                           Pinned{"spot.obj", 5, 0.5, 0, 0x96cadbca0b3961b5ull},
                                           Pinned{"spot.obj", 5, 0.5, 300, 0x0ef6573bd33089feull, 1},
                                           Pinned{"spot.obj", 6, 0.5, 300, 0x673afd07a007709full},
                                           Pinned{"spot.obj", 6, 0.5, 0, 0xaabb5e97b55e7e40ull},
                                           Pinned{"spot.obj", 6, 0.5, 300, 0x47bc5df33c2bdbebull, 1},
                                           Pinned{"cow.obj", 6, 0.5, 1000, 0x9a25436304796b1cull},
                                           Pinned{"spot.obj", 7, 0.5, 300, 0x75c543150406a7c7ull},
                                           Pinned{"spot.obj", 7, 0.5, 0, 0x80a547623912d03bull},
                                           Pinned{"spot.obj", 7, 0.5, 300, 0x47bc5df33c2bdbebull, 1},  // as 6: no redistribution with symmetry
                                           Pinned{"cow.obj", 7, 0.5, 1000, 0x0725ad375f0884adull},
                                           Pinned{"spot.obj", 8, 0.5, 300, 0xe555a8f86744d34dull},
                                           Pinned{"spot.obj", 8, 0.5, 0, 0x75641d86375d713bull},
                                           Pinned{"spot.obj", 8, 0.5, 300, 0x47bc5df33c2bdbebull, 1},  // as 6: no redistribution nor optimisation with symmetry
                                           Pinned{"cow.obj", 8, 0.5, 1000, 0x842a4be01540564full}),
                         pinnedName);

}  // namespace
}  // namespace cagedeform
