// Microbenchmark of the CPU pass-2 kernels (Google Benchmark): samples per second on one core of
//   - trilinear sampling + classification (table coordinate and extinction integral),
//   - gradient + headlight shading (Field::gradient, as the ray caster shades one point), a
//     visible step's two shading points (through one cache of the cell's differences, both
//     shadings in one shadeHeadlightMean, as the baseline kernel does it), and the gradient
//     alone,
//   - pre-integration + compositing (TransferTable::integrate + Accumulator::add),
//   - parallelFor's own cost per call (an empty loop: thread start-up and hand-out),
// on a synthetic volume, and a whole hv::castRays frame on a real data set (the engine by
// default) at 1 and 2 threads. Not a test: it never fails on time.
//
//   hvKernelBenchmark [--dataset engine] [--data DIR] [--size 512] [--dump DIR]
//                     [Google Benchmark flags]
//
// Writes a table to stdout and every figure as JSON to hvKernelBenchmark.json (or wherever
// --benchmark_out says). samples_per_s is per thread of the benchmark: per core for the kernels
// (one thread); for castRays it is the frame's throughput, samples_per_s_per_thread its share per
// worker, and cpu_per_wall tells whether the cores were free (about `threads` when they were).
#include "hvParallel.h"
#include "hvRayCaster.h"
#include "hvRayGeometry.h"
#include "hvTransferTable.h"
#include "hvVolume.h"

#include <benchmark/benchmark.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <iostream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#ifdef HV_BENCHMARK_WITH_VTK
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkXMLImageDataReader.h"
#endif

#ifndef HV_BENCHMARK_DATA_DIR
#define HV_BENCHMARK_DATA_DIR ""
#endif

namespace
{
constexpr double Pi = 3.14159265358979323846;
// Entries of the pass-2 table, as vtkHybridVolumeMapper builds it.
constexpr int TableSize = 4096;

std::string DataSet = "engine";
std::string DataDir = HV_BENCHMARK_DATA_DIR;
int ImageSize = 512;
std::string DumpDir; ///< --dump DIR: each castRays case writes its RGBA floats there

/// A piecewise-linear function through (x[i], y[i]), clamped outside.
double piecewise(const std::vector<double>& x, const std::vector<double>& y, double v)
{
  if (v <= x.front())
  {
    return y.front();
  }
  for (std::size_t i = 1; i < x.size(); ++i)
  {
    if (v <= x[i])
    {
      const double t = x[i] > x[i - 1] ? (v - x[i - 1]) / (x[i] - x[i - 1]) : 1.0;
      return y[i - 1] + t * (y[i] - y[i - 1]);
    }
  }
  return y.back();
}

/// The project's "steep" or "smooth" preset (vtkHybridVolumePresets) as a pass-2 table over
/// [low, high], for sample distance `step` and unit distance 1.
void buildPresetTable(
  hv::TransferTable& table, double low, double high, double threshold, bool steep, double step)
{
  const double width = high - low;
  std::vector<double> ox, oy;
  if (steep)
  {
    ox = { low, threshold, threshold + 0.02 * width, high };
    oy = { 0.0, 0.0, 1.0, 1.0 };
  }
  else
  {
    ox = { low, threshold, threshold + 0.3 * (high - threshold), high };
    oy = { 0.0, 0.0, 0.15, 0.6 };
  }
  const std::vector<double> cx = { low, threshold, threshold + 0.5 * (high - threshold), high };
  const std::vector<double> r = { 0.3, 0.9, 1.0, 1.0 };
  const std::vector<double> g = { 0.1, 0.5, 0.9, 1.0 };
  const std::vector<double> b = { 0.05, 0.3, 0.75, 1.0 };
  std::vector<float> rgb(3 * TableSize);
  std::vector<float> opacity(TableSize);
  for (int i = 0; i < TableSize; ++i)
  {
    const double v = low + i * width / (TableSize - 1);
    rgb[3 * i] = static_cast<float>(piecewise(cx, r, v));
    rgb[3 * i + 1] = static_cast<float>(piecewise(cx, g, v));
    rgb[3 * i + 2] = static_cast<float>(piecewise(cx, b, v));
    opacity[i] = static_cast<float>(piecewise(ox, oy, v));
  }
  table.build(rgb.data(), opacity.data(), TableSize, low, high, step, 1.0);
}

/// The project's shading preset (vtkHybridVolumePresets::ApplyShading), with the whole-number
/// power the ray caster sets for it (its shading raises to it by repeated squaring, not std::pow).
hv::ShadingParameters presetShading()
{
  hv::ShadingParameters s;
  s.enabled = true;
  s.ambient = 0.2f;
  s.diffuse = 0.7f;
  s.specular = 0.3f;
  s.specularPower = 20.0f;
  s.integerPower = hv::integerSpecularPower(s.specularPower);
  return s;
}

/// A synthetic 128^3 volume of type T: smooth blobs plus a little noise, spread over the type's
/// range (uint8: 0..255; int16: 0..4095), and sample positions along rays through it at steps of
/// half a voxel, as the ray caster takes them (coherent in memory).
template <typename T>
struct Synthetic
{
  static constexpr int N = 128;
  std::vector<T> voxels;
  hv::VolumeView view;
  double high = 0.0;
  std::vector<glm::vec3> positions;  ///< along rays, ray after ray
  std::vector<int> rayStart;         ///< index of each ray's first position, plus the end
  std::vector<glm::vec3> directions; ///< per position: its ray's world (= index) direction
  hv::TransferTable table;

  Synthetic()
  {
    this->high = sizeof(T) == 1 ? 255.0 : 4095.0;
    this->voxels.resize(static_cast<std::size_t>(N) * N * N);
    std::mt19937 random(7);
    std::uniform_real_distribution<double> noise(-0.02, 0.02);
    for (int k = 0; k < N; ++k)
    {
      for (int j = 0; j < N; ++j)
      {
        for (int i = 0; i < N; ++i)
        {
          const double x = (i + 0.5) / N, y = (j + 0.5) / N, z = (k + 0.5) / N;
          double f = 0.5 + 0.25 * std::sin(9.0 * x + 2.0) * std::cos(7.0 * y - 1.0) +
            0.2 * std::sin(11.0 * z + 5.0 * x) + noise(random);
          f = std::min(std::max(f, 0.0), 1.0);
          this->voxels[i + N * (j + static_cast<std::size_t>(N) * k)] =
            static_cast<T>(std::lround(f * this->high));
        }
      }
    }
    this->view.data = this->voxels.data();
    this->view.type = sizeof(T) == 1 ? hv::ScalarType::UInt8 : hv::ScalarType::Int16;
    this->view.dims = glm::ivec3(N);
    // 512 rays between random points on two opposite-ish faces of the box.
    std::uniform_real_distribution<float> u(0.0f, static_cast<float>(N - 1));
    for (int ray = 0; ray < 512; ++ray)
    {
      const glm::vec3 a(u(random), u(random), 0.0f);
      const glm::vec3 b(u(random), static_cast<float>(N - 1), u(random));
      const glm::vec3 d = glm::normalize(b - a);
      const int steps = static_cast<int>(glm::length(b - a) / 0.5f);
      this->rayStart.push_back(static_cast<int>(this->positions.size()));
      for (int m = 0; m < steps; ++m)
      {
        this->positions.push_back(a + (m + 0.5f) * 0.5f * d);
        this->directions.push_back(d);
      }
    }
    this->rayStart.push_back(static_cast<int>(this->positions.size()));
    // The smooth preset: most of the volume is visible, as in a semi-transparent rendering.
    buildPresetTable(this->table, 0.0, this->high, 0.3 * this->high, false, 0.5);
  }
};

template <typename T>
const Synthetic<T>& synthetic()
{
  static const Synthetic<T> volume;
  return volume;
}

void setRate(benchmark::State& state, std::int64_t perIteration)
{
  state.counters["samples_per_s"] =
    benchmark::Counter(static_cast<double>(perIteration), benchmark::Counter::kIsIterationInvariantRate);
  state.SetItemsProcessed(state.iterations() * perIteration);
}

/// Trilinear sample + table coordinate + extinction integral: the ray caster's classify().
template <typename T>
void BM_TrilinearClassify(benchmark::State& state)
{
  const Synthetic<T>& s = synthetic<T>();
  const hv::Field<T> field(s.view);
  for (auto _ : state)
  {
    double sum = 0.0;
    for (const glm::vec3& p : s.positions)
    {
      const float x = s.table.coordinate(field.sample(p));
      sum += x < 0.0f ? 0.0 : s.table.extinctionIntegral(x);
    }
    benchmark::DoNotOptimize(sum);
  }
  setRate(state, static_cast<std::int64_t>(s.positions.size()));
}

/// Field::gradient + world transform + headlight shading: the ray caster's sampleColor() with
/// shading on.
template <typename T>
void BM_GradientShade(benchmark::State& state)
{
  const Synthetic<T>& s = synthetic<T>();
  const hv::Field<T> field(s.view);
  const hv::ShadingParameters shading = presetShading();
  const glm::mat3 toWorld(1.0f / static_cast<float>(s.high)); // range over one voxel: length 1
  const glm::vec3 color(0.9f, 0.5f, 0.3f);
  const float minimumGradient = 1e-6f;
  for (auto _ : state)
  {
    glm::vec3 sum(0.0f);
    for (std::size_t n = 0; n < s.positions.size(); ++n)
    {
      const glm::vec3 g = toWorld * field.gradient(s.positions[n]);
      const float magnitude = glm::length(g);
      sum += std::isfinite(magnitude) && magnitude > minimumGradient
        ? hv::shadeHeadlight(color, std::abs(glm::dot(g, s.directions[n])) / magnitude, shading)
        : hv::shadeFlat(color, shading);
    }
    benchmark::DoNotOptimize(sum);
  }
  setRate(state, static_cast<std::int64_t>(s.positions.size()));
}

/// A visible step's two-point shading as the baseline kernel does it under the headlight: the
/// gradients at the step's two Gauss-Legendre points through one cache of the last cell's
/// differences (Field::gradient(p, cache)), their world transforms, and the weighted mean of
/// both shadings (shadeHeadlightMean). Rate: steps (one per lattice sample) per second.
template <typename T>
void BM_StepShadeTwoPoints(benchmark::State& state)
{
  const Synthetic<T>& s = synthetic<T>();
  const hv::Field<T> field(s.view);
  const hv::ShadingParameters shading = presetShading();
  const glm::mat3 toWorld(1.0f / static_cast<float>(s.high));
  const glm::vec3 color(0.9f, 0.5f, 0.3f);
  const float minimumGradient = 1e-6f;
  // The Gauss-Legendre nodes of a step, as fractions of it.
  const float front = 0.5f - 0.5f / std::sqrt(3.0f);
  const float back = 0.5f + 0.5f / std::sqrt(3.0f);
  std::int64_t steps = 0;
  for (std::size_t ray = 0; ray + 1 < s.rayStart.size(); ++ray)
  {
    steps += s.rayStart[ray + 1] - s.rayStart[ray] - 1;
  }
  for (auto _ : state)
  {
    glm::vec3 sum(0.0f);
    for (std::size_t ray = 0; ray + 1 < s.rayStart.size(); ++ray)
    {
      typename hv::Field<T>::GradientCache cache;
      for (int n = s.rayStart[ray]; n + 1 < s.rayStart[ray + 1]; ++n)
      {
        const glm::vec3& a = s.positions[n];
        const glm::vec3& b = s.positions[n + 1];
        const glm::vec3 g = toWorld * field.gradient(a + front * (b - a), cache);
        const glm::vec3 h = toWorld * field.gradient(a + back * (b - a), cache);
        const float mg = glm::length(g);
        const float mh = glm::length(h);
        const glm::vec3& d = s.directions[n];
        sum += std::isfinite(mg) && mg > minimumGradient && std::isfinite(mh) &&
            mh > minimumGradient
          ? hv::shadeHeadlightMean(
              color, std::abs(glm::dot(g, d)) / mg, std::abs(glm::dot(h, d)) / mh, 0.5f, shading)
          : hv::shadeFlat(color, shading);
      }
    }
    benchmark::DoNotOptimize(sum);
  }
  setRate(state, steps);
}

/// Field::gradient alone (the part of BM_GradientShade that reads voxels).
template <typename T>
void BM_Gradient(benchmark::State& state)
{
  const Synthetic<T>& s = synthetic<T>();
  const hv::Field<T> field(s.view);
  for (auto _ : state)
  {
    glm::vec3 sum(0.0f);
    for (const glm::vec3& p : s.positions)
    {
      sum += field.gradient(p);
    }
    benchmark::DoNotOptimize(sum);
  }
  setRate(state, static_cast<std::int64_t>(s.positions.size()));
}

/// Pre-integration of the step between consecutive samples + front-to-back compositing, for the
/// steps the ray caster integrates (those with some extinction), ray after ray.
template <typename T>
void BM_IntegrateComposite(benchmark::State& state)
{
  const Synthetic<T>& s = synthetic<T>();
  const hv::Field<T> field(s.view);
  struct Step
  {
    float x0, x1;
    double e0, e1;
  };
  std::vector<Step> steps;
  std::vector<int> rayEnd;
  for (std::size_t ray = 0; ray + 1 < s.rayStart.size(); ++ray)
  {
    float px = -1.0f;
    double pe = 0.0;
    for (int n = s.rayStart[ray]; n < s.rayStart[ray + 1]; ++n)
    {
      const float x = s.table.coordinate(field.sample(s.positions[n]));
      const double e = s.table.extinctionIntegral(x);
      if (n > s.rayStart[ray] && !(pe == e && (px != x || s.table.entry(px).a <= 0.0f)))
      {
        steps.push_back({ px, x, pe, e });
      }
      px = x;
      pe = e;
    }
    rayEnd.push_back(static_cast<int>(steps.size()));
  }
  for (auto _ : state)
  {
    glm::vec3 sum(0.0f);
    std::size_t n = 0;
    for (const int end : rayEnd)
    {
      hv::Accumulator acc;
      for (; n < static_cast<std::size_t>(end); ++n)
      {
        const Step& q = steps[n];
        const glm::vec4 c = s.table.integrate(q.x0, q.x1, q.e0, q.e1, 0.5);
        acc.add(glm::vec3(c), c.a);
      }
      sum += acc.color + glm::vec3(acc.alpha);
    }
    benchmark::DoNotOptimize(sum);
  }
  setRate(state, static_cast<std::int64_t>(steps.size()));
}

/// What one parallelFor call costs beyond its work: 256 empty items (a 256x256 frame's tiles).
void BM_ParallelForOverhead(benchmark::State& state)
{
  const int threads = static_cast<int>(state.range(0));
  std::vector<int> touched(256);
  for (auto _ : state)
  {
    hv::parallelFor(256, threads, [&](int item, int) { touched[item] += 1; });
    benchmark::ClobberMemory();
  }
  state.counters["calls_per_s"] = benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
}

// ---- A whole frame on a real data set ----

struct RealScene
{
  std::vector<unsigned char> bytes; ///< the voxels, in their own type
  hv::VolumeView view;
  double range[2] = { 0.0, 1.0 };
  hv::TransferTable steep;
  hv::TransferTable smooth;
  hv::RayCastFrame frame;
  std::string problem;
};

double thresholdOf(const std::string& name, double low, double high)
{
  // vtkHybridVolumePresets' known thresholds for the data sets of ../shared/data.
  static const std::pair<const char*, double> known[] = { { "aneurism", 60.0 },
    { "engine", 90.0 }, { "cthead", 70.0 }, { "mrhead", 60.0 }, { "cranium", 300.0 },
    { "stent", 300.0 }, { "teapot", 60.0 }, { "walnut", 6000.0 }, { "bunny", 1000.0 },
    { "tooth", 60.0 }, { "neghip", 40.0 }, { "bucky", 60.0 }, { "lidc", 100.0 } };
  for (const auto& k : known)
  {
    if (name.find(k.first) != std::string::npos && k.second > low && k.second < high)
    {
      return k.second;
    }
  }
  return low + 0.3 * (high - low);
}

/// The oblique perspective view of the tests (vtkHybridVolumePresets::ApplyObliqueView): the
/// camera reset to the bounding sphere (view angle 30 degrees), turned 35 degrees about up and 25
/// about right.
glm::dmat4 obliqueView(const glm::dvec3& boundsMin, const glm::dvec3& boundsMax, int w, int h)
{
  const glm::dvec3 centre = 0.5 * (boundsMin + boundsMax);
  const double radius = 0.5 * glm::length(boundsMax - boundsMin);
  const double angle = 30.0 * Pi / 180.0;
  const double distance = radius / std::sin(0.5 * angle);
  const double azimuth = 35.0 * Pi / 180.0;
  const double elevation = 25.0 * Pi / 180.0;
  const glm::dvec3 direction(std::sin(azimuth) * std::cos(elevation), std::sin(elevation),
    std::cos(azimuth) * std::cos(elevation));
  const glm::dvec3 eye = centre + distance * direction;
  const glm::dmat4 view = glm::lookAt(eye, centre, glm::dvec3(0.0, 1.0, 0.0));
  const double nearPlane = std::max(distance - 1.01 * radius, 1e-3 * distance);
  const double farPlane = distance + 1.01 * radius;
  const glm::dmat4 projection =
    glm::perspective(angle, static_cast<double>(w) / h, nearPlane, farPlane);
  return projection * view;
}

#ifdef HV_BENCHMARK_WITH_VTK
std::unique_ptr<RealScene> loadScene()
{
  auto scene = std::make_unique<RealScene>();
  const std::string path = DataDir + "/" + DataSet + ".vti";
  vtkNew<vtkXMLImageDataReader> reader;
  if (!reader->CanReadFile(path.c_str()))
  {
    scene->problem = "cannot read " + path + " (--data DIR, --dataset NAME)";
    return scene;
  }
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!scalars || scalars->GetNumberOfComponents() != 1)
  {
    scene->problem = "no one-component point scalars in " + path;
    return scene;
  }
  hv::ScalarType type;
  switch (scalars->GetDataType())
  {
    case VTK_UNSIGNED_CHAR:
      type = hv::ScalarType::UInt8;
      break;
    case VTK_SHORT:
      type = hv::ScalarType::Int16;
      break;
    case VTK_UNSIGNED_SHORT:
      type = hv::ScalarType::UInt16;
      break;
    case VTK_FLOAT:
      type = hv::ScalarType::Float32;
      break;
    default:
      scene->problem = "unsupported scalar type in " + path;
      return scene;
  }
  int dims[3];
  image->GetDimensions(dims);
  double spacing[3];
  image->GetSpacing(spacing);
  const std::size_t size = static_cast<std::size_t>(scalars->GetNumberOfValues()) *
    static_cast<std::size_t>(scalars->GetDataTypeSize());
  scene->bytes.assign(static_cast<const unsigned char*>(scalars->GetVoidPointer(0)),
    static_cast<const unsigned char*>(scalars->GetVoidPointer(0)) + size);
  scalars->GetRange(scene->range);
  scene->view.data = scene->bytes.data();
  scene->view.type = type;
  scene->view.dims = glm::ivec3(dims[0], dims[1], dims[2]);

  hv::RayCastFrame& f = scene->frame;
  f.volume = scene->view;
  f.indexToWorld = glm::scale(glm::dmat4(1.0), glm::dvec3(spacing[0], spacing[1], spacing[2]));
  const glm::dvec3 extent = glm::dvec3(scene->view.dims - 1) * glm::dvec3(spacing[0], spacing[1],
    spacing[2]);
  f.worldToNdc = obliqueView(glm::dvec3(0.0), extent, ImageSize, ImageSize);
  f.width = ImageSize;
  f.height = ImageSize;
  f.shading = presetShading();
  // The mapper's default sample distance: half the smallest voxel edge.
  f.sampleDistance = 0.5 * hv::smallestSpacing(f.indexToWorld);
  f.minimumGradient = 1e-6f;
  const double threshold = thresholdOf(DataSet, scene->range[0], scene->range[1]);
  buildPresetTable(scene->steep, scene->range[0], scene->range[1], threshold, true,
    f.sampleDistance);
  buildPresetTable(scene->smooth, scene->range[0], scene->range[1], threshold, false,
    f.sampleDistance);
  return scene;
}
#else
std::unique_ptr<RealScene> loadScene()
{
  auto scene = std::make_unique<RealScene>();
  scene->problem = "built without VTK: no reader for the real data sets";
  return scene;
}
#endif

RealScene& realScene()
{
  static std::unique_ptr<RealScene> scene = loadScene();
  return *scene;
}

/// One whole castRays frame (512x512, oblique perspective, shading on, pass-1 bounds off) with
/// the steep (range(0) = 1) or smooth (0) preset on range(1) threads.
void BM_CastRays(benchmark::State& state)
{
  RealScene& scene = realScene();
  if (!scene.problem.empty())
  {
    state.SkipWithError(scene.problem.c_str());
    return;
  }
  hv::RayCastFrame frame = scene.frame;
  frame.table = state.range(0) ? &scene.steep : &scene.smooth;
  frame.threads = static_cast<int>(state.range(1));
  std::vector<float> rgba(4 * static_cast<std::size_t>(frame.width) * frame.height);
  hv::RayCastStatistics stats;
  // The process's CPU time (all threads) over wall time: about `threads` when nothing else
  // competed for the cores during the repetition, less when something did (the machine is shared:
  // a 2-thread time is only meaningful where this is close to 2).
  const std::clock_t cpuStart = std::clock();
  const auto wallStart = std::chrono::steady_clock::now();
  for (auto _ : state)
  {
    stats = hv::castRays(frame, rgba.data());
    benchmark::DoNotOptimize(rgba.data());
  }
  const double cpu = static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC;
  const double wall =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  state.counters["cpu_per_wall"] = wall > 0.0 ? cpu / wall : 0.0;
  const double samples = static_cast<double>(stats.samples);
  state.counters["samples_per_s"] =
    benchmark::Counter(samples, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["samples_per_s_per_thread"] = benchmark::Counter(
    samples / frame.threads, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["samples"] = samples;
  state.counters["rays"] = static_cast<double>(stats.raysCast);
  double sum = 0.0;
  for (float v : rgba)
  {
    sum += v;
  }
  state.counters["image_sum"] = sum; // a checksum: equal across runs of the same code
  if (!DumpDir.empty())
  {
    // Raw premultiplied RGBA floats, bottom-up: to compare two builds' images bit for bit.
    const std::string path = DumpDir + "/castrays_" + DataSet + (state.range(0) ? "_steep" : "_smooth") +
      "_" + std::to_string(frame.width) + ".rgba32f";
    if (std::FILE* file = std::fopen(path.c_str(), "wb"))
    {
      std::fwrite(rgba.data(), sizeof(float), rgba.size(), file);
      std::fclose(file);
    }
  }
}

BENCHMARK_TEMPLATE(BM_TrilinearClassify, std::uint8_t);
BENCHMARK_TEMPLATE(BM_TrilinearClassify, std::int16_t);
BENCHMARK_TEMPLATE(BM_GradientShade, std::uint8_t);
BENCHMARK_TEMPLATE(BM_GradientShade, std::int16_t);
BENCHMARK_TEMPLATE(BM_StepShadeTwoPoints, std::uint8_t);
BENCHMARK_TEMPLATE(BM_Gradient, std::uint8_t);
BENCHMARK_TEMPLATE(BM_IntegrateComposite, std::uint8_t);
// Wall time: the cost is mostly waiting for (and waking) the other thread.
BENCHMARK(BM_ParallelForOverhead)->Arg(1)->Arg(2)->UseRealTime();
// Frames take a large fraction of a second: wall time (the workers are other threads), and the
// median over repetitions (the machine is noisy).
BENCHMARK(BM_CastRays)
  ->ArgNames({ "steep", "threads" })
  ->Args({ 1, 1 })
  ->Args({ 1, 2 })
  ->Args({ 0, 1 })
  ->Args({ 0, 2 })
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime()
  ->MinTime(1.0)
  ->Repetitions(5)
  ->ComputeStatistics("min", [](const std::vector<double>& v)
    { return *std::min_element(v.begin(), v.end()); })
  ->DisplayAggregatesOnly(true);
}

int main(int argc, char** argv)
{
  // Our options first (Google Benchmark rejects flags it does not know), then a default JSON
  // output unless the command line names one.
  std::vector<char*> args;
  bool hasOut = false;
  bool dataGiven = false;
  for (int i = 0; i < argc; ++i)
  {
    const std::string a = argv[i];
    if ((a == "--dataset" || a == "--data" || a == "--size" || a == "--dump") && i + 1 < argc)
    {
      const std::string value = argv[++i];
      if (a == "--dataset")
      {
        DataSet = value;
      }
      else if (a == "--dump")
      {
        DumpDir = value;
      }
      else if (a == "--data")
      {
        DataDir = value;
        dataGiven = true;
      }
      else
      {
        ImageSize = std::max(1, std::atoi(value.c_str()));
      }
      continue;
    }
    hasOut = hasOut || a.rfind("--benchmark_out=", 0) == 0;
    args.push_back(argv[i]);
  }
  if (!dataGiven && std::getenv("HYBRIDVOLUME_DATA"))
  {
    DataDir = std::getenv("HYBRIDVOLUME_DATA");
  }
  std::string out = "--benchmark_out=hvKernelBenchmark.json";
  std::string format = "--benchmark_out_format=json";
  if (!hasOut)
  {
    args.push_back(&out[0]);
    args.push_back(&format[0]);
  }
  int count = static_cast<int>(args.size());
  args.push_back(nullptr);
  benchmark::Initialize(&count, args.data());
  if (benchmark::ReportUnrecognizedArguments(count, args.data()))
  {
    return 1;
  }
  benchmark::AddCustomContext("dataset", DataSet);
  benchmark::AddCustomContext("data_dir", DataDir);
  benchmark::AddCustomContext("image_size", std::to_string(ImageSize));
  benchmark::AddCustomContext("hardware_threads", std::to_string(hv::hardwareThreads()));
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  if (!hasOut)
  {
    std::cout << "Wrote hvKernelBenchmark.json\n";
  }
  return 0;
}
