// Automatic cage generation, native: for each mesh (tests/fixtures, or every mesh of
// ../shared/data/meshes when present) at 300 / 500 / 1000 target faces and at s_F 0.2 / 0.5 / 0.8:
// cage size, seconds per step and process CPU seconds (medians of `runs` runs), enclosure, intersections and
// tightness (evaluateCage: meanDistance, hausdorff, volumeRatio), next to the same figures
// for the reference cages (<mesh>_cage<N>.obj by nested cages, <mesh>_lazycage<N>.obj).
// Prints one JSON object on stdout and the same figures as a Markdown table on stderr.
// Usage: bench_cage [runs] [--generator N] [--settings faces300,sF0.5,...] [mesh name filter...]
// (--generator: the generator version, default the current one; --settings: only those columns)
#include <dirent.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "cage/generate_cage.h"
#include "test_support.h"

using namespace cagedeform;

namespace {

std::vector<std::string> listObj(const std::string& dir) {
  std::vector<std::string> names;
  if (DIR* d = opendir(dir.c_str())) {
    while (dirent* e = readdir(d)) {
      const std::string n = e->d_name;
      if (n.size() > 4 && n.compare(n.size() - 4, 4, ".obj") == 0) names.push_back(n);
    }
    closedir(d);
  }
  std::sort(names.begin(), names.end());
  return names;
}

// <stem>_cage<N>.obj (nested cages) or <stem>_lazycage<N>.obj; not the generator fixtures
// such as spot_cage300_generator2_c85bf92.obj.
bool isReferenceCage(const std::string& file, const std::string& stem) {
  for (const std::string prefix : {stem + "_cage", stem + "_lazycage"}) {
    if (file.rfind(prefix, 0) != 0 || file.size() <= prefix.size() + 4) continue;
    const std::string digits = file.substr(prefix.size(), file.size() - prefix.size() - 4);
    if (file.compare(file.size() - 4, 4, ".obj") == 0 &&
        std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
      return true;
  }
  return false;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void printQuality(const CageQuality& q) {
  std::printf("\"closed\": %s, \"manifold\": %s, \"outward\": %s, \"inside\": %.6f, \"intersections\": %d, "
              "\"selfIntersections\": %d, \"meanDistance\": %.5f, \"hausdorff\": %.5f, \"volumeRatio\": %.4f",
              q.closed ? "true" : "false", q.manifold ? "true" : "false", q.outward ? "true" : "false",
              q.insideFraction, q.intersections, q.selfIntersections, q.meanDistance, q.hausdorff, q.volumeRatio);
}

// One cell of the table: "dist / hausdorff / volume (faces, seconds)", with "!" when the
// cage breaks a promise (not closed/manifold/outward, a vertex outside, an intersection).
std::string cell(const CageQuality& q, int faces, double seconds) {
  const bool valid = q.closed && q.manifold && q.outward && q.insideFraction == 1.0 && q.intersections == 0 &&
                     q.selfIntersections == 0;
  char buf[128];
  if (seconds >= 0.0)
    std::snprintf(buf, sizeof buf, "%.4f / %.3f / %.2f (%d, %.2f s)%s", q.meanDistance, q.hausdorff, q.volumeRatio,
                  faces, seconds, valid ? "" : " !");
  else
    std::snprintf(buf, sizeof buf, "%.4f / %.3f / %.2f (%d)%s", q.meanDistance, q.hausdorff, q.volumeRatio, faces,
                  valid ? "" : " !");
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 3;
  int generator = kCageGeneratorVersion;
  std::string only;  // comma-separated setting labels; empty: all
  std::vector<std::string> filters;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (a == 1 && std::atoi(argv[a]) > 0) runs = std::atoi(argv[a]);
    else if (arg == "--generator" && a + 1 < argc) generator = std::atoi(argv[++a]);
    else if (arg == "--settings" && a + 1 < argc) only = "," + std::string(argv[++a]) + ",";
    else filters.push_back(arg);
  }
  const std::string sharedMeshes = testing::sharedDataPath("meshes");
  const std::string sharedCages = testing::sharedDataPath("cages");
  std::vector<std::string> names = listObj(sharedMeshes);
  const bool shared = !names.empty();
  std::string meshDir = sharedMeshes, cageDir = sharedCages;
  std::vector<std::string> cageFiles = listObj(sharedCages);
  if (!shared) {
    meshDir = testing::fixturePath("");
    cageDir = meshDir;
    names.clear();
    for (const std::string& n : listObj(meshDir))
      if (n.find("cage") == std::string::npos && n.find("generator") == std::string::npos) names.push_back(n);
    cageFiles = listObj(meshDir);
  }

  struct Setting {
    const char* label;
    const char* heading;
    double sparseness;
    int targetFaces;
  };
  const Setting settings[] = {{"faces300", "300 faces", 0.5, 300}, {"faces500", "500 faces", 0.5, 500},
                              {"faces1000", "1000 faces", 0.5, 1000}, {"sF0.2", "s_F 0.2", 0.2, 0},
                              {"sF0.5", "s_F 0.5", 0.5, 0},          {"sF0.8", "s_F 0.8", 0.8, 0}};
  std::string heading = "| mesh | vertices |", rule = "|---|---|";
  for (const Setting& s : settings)
    if (only.empty() || only.find("," + std::string(s.label) + ",") != std::string::npos) {
      heading += std::string(" ") + s.heading + " |";
      rule += "---|";
    }
  std::vector<std::string> table;

  std::printf("{\n  \"bench\": \"cage\",\n  \"runs\": %d,\n  \"generator\": %d,\n  \"meshSource\": \"%s\",\n  \"meshes\": [",
              runs, generator, shared ? "../shared/data/meshes" : "tests/fixtures");
  bool firstMesh = true;
  for (const std::string& name : names) {
    if (!filters.empty() && std::none_of(filters.begin(), filters.end(), [&](const std::string& f) {
          return name.find(f) != std::string::npos;
        }))
      continue;
    const std::string stem = name.substr(0, name.size() - 4);
    const TriangleMesh mesh = testing::readObj(meshDir + "/" + name);
    std::fprintf(stderr, "%s (%d vertices)\n", name.c_str(), mesh.vertexCount());
    std::printf("%s\n    {\"mesh\": \"%s\", \"vertices\": %d, \"triangles\": %d,\n     \"cages\": [", firstMesh ? "" : ",",
                stem.c_str(), mesh.vertexCount(), mesh.triangleCount());
    firstMesh = false;
    std::string row = "| " + stem + " | " + std::to_string(mesh.vertexCount()) + " |";
    bool firstSetting = true;
    for (const Setting& s : settings) {
      if (!only.empty() && only.find("," + std::string(s.label) + ",") == std::string::npos) continue;
      CageParams params;
      params.generatorVersion = generator;
      params.sparseness = s.sparseness;
      params.targetFaces = s.targetFaces;
      std::vector<std::vector<double>> steps(8);
      std::vector<double> cpu;  // process CPU seconds: the figure to trust on a busy machine
      TriangleMesh cage;
      bool deterministic = true;
      Status status = Status::Ok;
      for (int r = 0; r < runs && status == Status::Ok; ++r) {
        TriangleMesh out;
        CageTimings t;
        const std::clock_t cpuStart = std::clock();
        status = generateCage(mesh, params, out, t);
        cpu.push_back(static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC);
        const double values[8] = {t.pca, t.voxelize, t.floodFill, t.extract, t.smooth, t.enclose, t.simplify, t.total};
        for (int k = 0; k < 8; ++k) steps[k].push_back(values[k]);
        if (r > 0)
          deterministic &= out.vertices.size() == cage.vertices.size() &&
                           std::memcmp(out.vertices.data(), cage.vertices.data(), out.vertices.size() * 8) == 0;
        cage = std::move(out);
      }
      std::printf("%s\n       {\"setting\": \"%s\", ", firstSetting ? "" : ",", s.label);
      firstSetting = false;
      if (status != Status::Ok) {
        std::printf("\"status\": %d}", static_cast<int>(status));
        row += " status " + std::to_string(static_cast<int>(status)) + " |";
        continue;
      }
      CageQuality q;
      evaluateCage(mesh, cage, q);
      row += " " + cell(q, cage.triangleCount(), median(cpu)) + " |";
      const char* keys[8] = {"pca", "voxelize", "floodFill", "extract", "smooth", "enclose", "simplify", "total"};
      std::printf("\"vertices\": %d, \"faces\": %d, \"deterministic\": %s, ", cage.vertexCount(), cage.triangleCount(),
                  deterministic ? "true" : "false");
      printQuality(q);
      std::printf(",\n        \"cpuSeconds\": %.5f, \"seconds\": {", median(cpu));
      for (int k = 0; k < 8; ++k) std::printf("%s\"%s\": %.5f", k ? ", " : "", keys[k], median(steps[k]));
      std::printf("}}");
    }
    std::printf("],\n     \"referenceCages\": [");
    bool firstRef = true;
    std::string nested, lazy;
    for (const std::string& file : cageFiles) {
      if (!isReferenceCage(file, stem)) continue;
      const TriangleMesh ref = testing::readObj(cageDir + "/" + file);
      CageQuality q;
      const Status st = evaluateCage(mesh, ref, q);
      std::printf("%s\n       {\"file\": \"%s\", \"vertices\": %d, \"faces\": %d, ", firstRef ? "" : ",", file.c_str(),
                  ref.vertexCount(), ref.triangleCount());
      firstRef = false;
      if (st != Status::Ok) {
        std::printf("\"status\": %d}", static_cast<int>(st));
        continue;
      }
      printQuality(q);
      std::printf("}");
      std::string& column = file.rfind(stem + "_cage", 0) == 0 ? nested : lazy;
      column += (column.empty() ? "" : "<br>") + cell(q, ref.triangleCount(), -1.0);
    }
    std::printf("]}");
    table.push_back(row + " " + (nested.empty() ? "–" : nested) + " | " + (lazy.empty() ? "–" : lazy) + " |");
    std::fflush(stdout);
  }
  std::printf("\n  ]\n}\n");
  std::fprintf(stderr,
               "\nmean distance / Hausdorff (over the bbox diagonal) / volume ratio (faces, CPU seconds); ! = "
               "broken promise\n%s nested cages | lazy cage |\n%s---|---|\n", heading.c_str(), rule.c_str());
  for (const std::string& line : table) std::fprintf(stderr, "%s\n", line.c_str());
  return 0;
}
