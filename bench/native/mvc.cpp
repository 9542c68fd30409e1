// Speed of mean value coordinates, native: median ns per point–triangle pair of the plain
// reference loop (mvc_reference.h) and of the optimized kernel (mean_value_coordinates.h),
// and of the optimized Green coordinates kernel (green/green_coordinates.h) on the same
// points in the same run (green_over_mvc), per mesh/cage pair (tests/fixtures, plus ../shared/data pairs when present).
// Each measurement repeats the kernel on a point subset for ≥ 0.25 s; medians of 5.
// Prints one JSON object on one line (scripts/bench.sh keeps the last line); progress goes to
// stderr. Usage: bench_mvc [seconds per measurement]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "green/green_coordinates.h"
#include "mvc/mean_value_coordinates.h"
#include "mvc/mvc_reference.h"
#include "test_support.h"

using namespace cagedeform;
using Clock = std::chrono::steady_clock;

namespace {

struct Pair {
  std::string label, meshPath, cagePath;
};

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

// Every k-th mesh vertex, `count` of them (cycling if the mesh is smaller).
std::vector<double> subsample(const TriangleMesh& mesh, int count) {
  std::vector<double> points;
  const int n = mesh.vertexCount();
  const int step = std::max(1, n / std::max(count, 1));
  for (int i = 0; i < count; ++i) {
    const int v = static_cast<int>((static_cast<long>(i) * step + i / n) % n);
    points.insert(points.end(), &mesh.vertices[3 * v], &mesh.vertices[3 * v + 3]);
  }
  return points;
}

// Median ns/pair over `repetitions` measurements of at least `budget` seconds each.
template <class Run>
double medianNsPerPair(Run run, double pairsPerCall, double budget, int repetitions) {
  std::vector<double> samples;
  for (int r = 0; r < repetitions; ++r) {
    int calls = 0;
    const auto start = Clock::now();
    auto now = start;
    do {
      run();
      ++calls;
      now = Clock::now();
    } while (seconds(start, now) < budget);
    samples.push_back(seconds(start, now) * 1e9 / (calls * pairsPerCall));
  }
  std::sort(samples.begin(), samples.end());
  return samples[samples.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const double budget = argc > 1 ? std::atof(argv[1]) : 0.25;
  const int repetitions = 5;
  std::vector<Pair> pairs;
  for (auto [mesh, cage] : {std::pair{"spot", "spot_cage200"}, {"cow", "cow_lazycage200"}, {"camel", "camel_lazycage500"},
                            {"man", "man_cage320"}, {"diplodocus", "diplodocus_cage200"}, {"bunny", "bunny_cage200"}})
    pairs.push_back({std::string(mesh) + "+" + cage, testing::fixturePath(std::string(mesh) + ".obj"),
                     testing::fixturePath(std::string(cage) + ".obj")});
  // The seed's horse (the figure in ../shared/PERFORMANCE.md) and a 500-vertex cage.
  struct Shared { const char *label, *mesh, *cage; };
  for (const Shared& s : {Shared{"seed Horse_2+Horse_2_Cage", "seed/Horse_2.obj", "seed/Horse_2_Cage.obj"},
                          Shared{"armadillo+armadillo_cage500", "meshes/armadillo.obj", "cages/armadillo_cage500.obj"}})
    if (testing::fileExists(testing::sharedDataPath(s.mesh)) && testing::fileExists(testing::sharedDataPath(s.cage)))
      pairs.push_back({s.label, testing::sharedDataPath(s.mesh), testing::sharedDataPath(s.cage)});

  std::string json = "{\"benchmark\": \"mvc_native\", \"unit\": \"ns per point-triangle pair (median of " +
                     std::to_string(repetitions) + ")\", ";
#if defined(__AVX__)
  json += "\"simd\": \"avx (f64x4)\", ";
#else
  json += "\"simd\": \"sse2 (f64x2)\", ";
#endif
  json += "\"seconds_per_measurement\": " + std::to_string(budget) + ", \"pairs\": [";
  std::vector<double> ratios, greenRatios;
  for (size_t i = 0; i < pairs.size(); ++i) {
    const TriangleMesh mesh = testing::readObj(pairs[i].meshPath);
    const TriangleMesh cage = testing::readObj(pairs[i].cagePath);
    const int c = cage.vertexCount(), t = cage.triangleCount();

    // Size the subsets from a quick probe so one call takes about a tenth of the budget.
    auto probe = [&](auto kernel, int count) {
      const std::vector<double> points = subsample(mesh, count);
      const auto start = Clock::now();
      kernel(points, count);
      return seconds(start, Clock::now()) / (static_cast<double>(count) * t);
    };
    std::vector<double> referenceOut, fastOut;
    auto reference = [&](const std::vector<double>& points, int count) {
      referenceOut.resize(static_cast<size_t>(count) * c);
      meanValueCoordinatesReference(points.data(), count, cage.vertices.data(), c, cage.triangles.data(), t,
                                    referenceOut.data());
    };
    std::vector<float> fastWeights;
    auto fast = [&](const std::vector<double>& points, int count) {
      fastWeights.resize(static_cast<size_t>(count) * c);
      meanValueCoordinates(points.data(), count, cage.vertices.data(), c, cage.triangles.data(), t, fastWeights.data());
    };
    const int referenceCount = std::clamp(static_cast<int>(0.1 * budget / (probe(reference, 64) * t)), 16, 20000);
    const int fastCount = std::clamp(static_cast<int>(0.1 * budget / (probe(fast, 512) * t)), 64, mesh.vertexCount());
    const std::vector<double> referencePoints = subsample(mesh, referenceCount);
    const std::vector<double> fastPoints = subsample(mesh, fastCount);
    const double referenceNs = medianNsPerPair([&] { reference(referencePoints, referenceCount); },
                                               static_cast<double>(referenceCount) * t, budget, repetitions);
    const double fastNs = medianNsPerPair([&] { fast(fastPoints, fastCount); }, static_cast<double>(fastCount) * t,
                                          budget, repetitions);
    // Green against MVC on the same points, interleaved (MVC, Green, MVC, Green, …) so that
    // load from other processes hits both alike; the ratio is the median of adjacent pairs.
    std::vector<float> greenOut(static_cast<size_t>(fastCount) * (c + t));
    auto green = [&] {
      greenCoordinates(fastPoints.data(), fastCount, cage.vertices.data(), c, cage.triangles.data(), t, greenOut.data());
    };
    std::vector<double> pairRatios, greenSamples;
    for (int r = 0; r < 3 * repetitions; ++r) {
      const double mvcSample = medianNsPerPair([&] { fast(fastPoints, fastCount); }, static_cast<double>(fastCount) * t, budget / 3, 1);
      const double greenSample = medianNsPerPair(green, static_cast<double>(fastCount) * t, budget / 3, 1);
      pairRatios.push_back(greenSample / mvcSample);
      greenSamples.push_back(greenSample);
    }
    std::sort(pairRatios.begin(), pairRatios.end());
    std::sort(greenSamples.begin(), greenSamples.end());
    const double greenNs = greenSamples[greenSamples.size() / 2];
    const double greenOverMvc = pairRatios[pairRatios.size() / 2];
    greenRatios.push_back(greenOverMvc);
    // Agreement on the reference subset, as a sanity check of what was timed.
    fast(referencePoints, referenceCount);
    double worst = 0;
    for (size_t k = 0; k < referenceOut.size(); ++k) worst = std::max(worst, std::abs(fastWeights[k] - referenceOut[k]));
    ratios.push_back(fastNs / referenceNs);
    char line[640];
    std::snprintf(line, sizeof line,
                  "{\"pair\": \"%s\", \"mesh_vertices\": %d, \"cage_vertices\": %d, \"cage_triangles\": %d, "
                  "\"reference_points\": %d, \"optimized_points\": %d, \"reference_ns_per_pair\": %.2f, "
                  "\"optimized_ns_per_pair\": %.2f, \"optimized_over_reference\": %.3f, "
                  "\"max_abs_weight_difference\": %.2e, \"green_ns_per_pair\": %.2f, \"green_over_mvc\": %.3f}",
                  pairs[i].label.c_str(), mesh.vertexCount(), c, t, referenceCount, fastCount, referenceNs, fastNs,
                  fastNs / referenceNs, worst, greenNs, greenOverMvc);
    json += std::string(i ? ", " : "") + line;
    std::fprintf(stderr, "%s\n", line);
  }
  std::sort(ratios.begin(), ratios.end());
  std::sort(greenRatios.begin(), greenRatios.end());
  char tail[160];
  std::snprintf(tail, sizeof tail, "], \"median_optimized_over_reference\": %.3f, \"median_green_over_mvc\": %.3f}",
                ratios[ratios.size() / 2], greenRatios[greenRatios.size() / 2]);
  std::printf("%s%s\n", json.c_str(), tail);
  return 0;
}
