#include "test_support.h"

#include <fstream>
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

}  // namespace cagedeform::testing
