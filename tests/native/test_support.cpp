#include "test_support.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace cagedeform::testing {

TriangleMesh readObj(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  TriangleMesh mesh;
  std::string line;
  std::vector<int32_t> polygon;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string tag;
    fields >> tag;
    if (tag == "v") {
      double x, y, z;
      fields >> x >> y >> z;
      mesh.vertices.insert(mesh.vertices.end(), {x, y, z});
    } else if (tag == "f") {
      polygon.clear();
      std::string corner;
      while (fields >> corner) {
        const long index = std::stol(corner.substr(0, corner.find('/')));
        polygon.push_back(static_cast<int32_t>(index < 0 ? mesh.vertexCount() + index : index - 1));
      }
      for (size_t k = 2; k < polygon.size(); ++k)
        mesh.triangles.insert(mesh.triangles.end(), {polygon[0], polygon[k - 1], polygon[k]});
    }
  }
  return mesh;
}

std::string fixturePath(const std::string& name) { return std::string(CD_FIXTURES) + "/" + name; }
std::string sharedDataPath(const std::string& name) { return std::string(CD_SHARED_DATA) + "/" + name; }
bool fileExists(const std::string& path) { return std::ifstream(path).good(); }

TriangleMesh subdivided(const TriangleMesh& m) {
  TriangleMesh out = m;
  out.triangles.clear();
  std::map<std::pair<int32_t, int32_t>, int32_t> midpoint;
  const auto mid = [&](int32_t a, int32_t b) {
    const auto key = std::minmax(a, b);
    const auto found = midpoint.find(key);
    if (found != midpoint.end()) return found->second;
    const int32_t id = out.vertexCount();
    for (int k = 0; k < 3; ++k) out.vertices.push_back(0.5 * (m.vertices[3 * a + k] + m.vertices[3 * b + k]));
    midpoint.emplace(key, id);
    return id;
  };
  for (int f = 0; f < m.triangleCount(); ++f) {
    const int32_t a = m.triangles[3 * f], b = m.triangles[3 * f + 1], c = m.triangles[3 * f + 2];
    const int32_t ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
    out.triangles.insert(out.triangles.end(), {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca});
  }
  return out;
}

}  // namespace cagedeform::testing
