// castRays' kernels (RayCastKernel): the same source compiled for x86-64's baseline and, where
// the compiler targets it, for x86-64-v3 (AVX2, FMA). The kernel asked for is the one that runs
// (the statistics say which), Automatic is x86-64-v3 exactly where it is available (and the
// environment does not ask for the baseline), and the two kernels' images agree to within float
// rounding (FMA rounds a * b + c once) on scenes that take every path of the composite ray:
// shading with two points per step, refined steps, leaping (with the fine bricks' occupancy
// masks), the tail, a jittered lattice, cropping, gradient opacity, and the intensity and
// iso-surface modes; both leap over the same bricks and take the same samples.
#include "hvTestCheck.h"
#include "hvTestFields.h"
#include "hvTestRender.h"

#include "hvCulling.h"
#include "hvIntensity.h"
#include "hvLighting.h"
#include "hvRayCaster.h"
#include "hvTransferTable.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

namespace
{
constexpr int N = 40;    // points per axis
constexpr int Size = 40; // pixels per image side

enum class Scene
{
  Composite,
  Jittered,
  Cropped,
  GradientOpacity,
  Maximum,
  Iso
};

const char* nameOf(Scene scene)
{
  switch (scene)
  {
    case Scene::Composite:
      return "composite";
    case Scene::Jittered:
      return "jittered";
    case Scene::Cropped:
      return "cropped";
    case Scene::GradientOpacity:
      return "gradient opacity";
    case Scene::Maximum:
      return "maximum intensity";
    case Scene::Iso:
      return "iso-surface";
  }
  return "?";
}

using hvtest::Render;
using hvtest::largestDifference;

Render render(const std::vector<std::uint8_t>& values, const hv::TransferTable& table,
  const hv::IntensityTable& intensity, const hv::BrickGrid& grid,
  const std::vector<std::uint8_t>& visible, const hv::FineOccupancy& occupancy, Scene scene,
  hv::RayCastKernel kernel)
{
  hv::RayCastFrame frame;
  frame.volume = hv::VolumeView{ values.data(), hv::ScalarType::UInt8, glm::ivec3(N) };
  const glm::dvec3 centre(0.5 * (N - 1));
  const glm::dvec3 eye = centre + 400.0 * glm::normalize(glm::dvec3(0.3, 0.2, 1.0));
  frame.worldToNdc = glm::perspective(glm::radians(8.0), 1.0, 10.0, 1000.0) *
    glm::lookAt(eye, centre, glm::dvec3(0, 1, 0));
  frame.width = frame.height = Size;
  frame.table = &table;
  frame.sampleDistance = table.step();
  frame.unitDistance = 1.0;
  frame.shading.enabled = true;
  frame.shading.ambient = 0.1f;
  frame.shading.diffuse = 0.7f;
  frame.shading.specular = 0.4f;
  frame.shading.specularPower = 20.0f;
  frame.threads = 2;
  frame.kernel = kernel;
  frame.bricks = &grid;
  frame.rangeVisible = visible.data();
  frame.fineOccupancy = &occupancy;
  hv::SampledFunction gradientOpacity;
  const double isoValue = 120.0;
  const glm::vec3 isoColor(0.9f, 0.8f, 0.6f);
  switch (scene)
  {
    case Scene::Composite:
      break;
    case Scene::Jittered:
      frame.jitter = true;
      break;
    case Scene::Cropped:
    {
      const double planes[6] = { 8.5, 30.0, 6.0, 33.5, 9.25, 27.0 };
      std::copy(planes, planes + 6, frame.kept.croppingPlanes);
      frame.kept.croppingFlags = 0x2000 | 0x10; // the middle region and one beside it
      frame.kept.cropping = true;
    }
      break;
    case Scene::GradientOpacity:
      // Rising from 0 to 1 over |grad f| in [0, 40] scalar units per world unit.
      gradientOpacity.values = { 0.0f, 1.0f };
      gradientOpacity.low = 0.0f;
      gradientOpacity.high = 40.0f;
      gradientOpacity.above = 1.0f;
      frame.gradientOpacity = &gradientOpacity;
      break;
    case Scene::Maximum:
      frame.blendMode = hv::BlendMode::MaximumIntensity;
      frame.intensity = &intensity;
      break;
    case Scene::Iso:
      frame.isoValues = &isoValue;
      frame.isoColors = &isoColor;
      frame.isoCount = 1;
      break;
  }
  return hvtest::castRays(frame);
}
}

int TestRayCastKernels(int, char*[])
{
  int failures = 0;
  using hv::RayCastKernel;
  HV_CHECK(hv::rayCastKernelAvailable(RayCastKernel::Baseline));
  HV_CHECK(hv::rayCastKernelAvailable(RayCastKernel::Automatic));
  HV_CHECK(hv::resolveRayCastKernel(RayCastKernel::Baseline) == RayCastKernel::Baseline);
  const bool v3 = hv::rayCastKernelAvailable(RayCastKernel::X86_64_V3);
  const char* asked = std::getenv("HYBRIDVOLUME_RAY_CAST_KERNEL");
  const bool baselineAsked = asked && std::strcmp(asked, "baseline") == 0;
  const RayCastKernel automatic = hv::resolveRayCastKernel(RayCastKernel::Automatic);
  HV_CHECK(automatic ==
    (v3 && !baselineAsked ? RayCastKernel::X86_64_V3 : RayCastKernel::Baseline));
  HV_CHECK(hv::resolveRayCastKernel(RayCastKernel::X86_64_V3) ==
    (v3 ? RayCastKernel::X86_64_V3 : RayCastKernel::Baseline));
  HV_CHECK(std::string(hv::rayCastKernelName(RayCastKernel::X86_64_V3)) == "x86-64-v3");
  HV_CHECK(std::string(hv::rayCastKernelName(RayCastKernel::Baseline)) == "baseline");
  std::cout << "x86-64-v3 kernel " << (v3 ? "available" : "not available") << "; automatic: "
            << hv::rayCastKernelName(automatic) << "\n";

  // Three blobs, steep and smooth parts in one table: opaque shells (refined steps), dense
  // interiors (the tail), and empty space between them (leaping).
  const std::vector<std::uint8_t> values = hvtest::blobField<std::uint8_t>(N,
    { { 14, 15, 12 }, { 25, 24, 20 }, { 18, 26, 29 } }, 240.0, 40.0, 240.0);
  hv::TransferTable table;
  hv::IntensityTable intensity;
  {
    const int n = 256;
    std::vector<float> rgb(3 * n);
    std::vector<float> alpha(n);
    for (int i = 0; i < n; ++i)
    {
      const double v = i / (n - 1.0);
      rgb[3 * i] = static_cast<float>(0.3 + 0.7 * v);
      rgb[3 * i + 1] = static_cast<float>(0.8 - 0.6 * v);
      rgb[3 * i + 2] = static_cast<float>(0.5 + 0.4 * std::sin(7.0 * v));
      alpha[i] = i < 50 ? 0.0f : i < 60 ? 0.9f : static_cast<float>(0.05 + 0.3 * v);
    }
    table.build(rgb.data(), alpha.data(), n, 0.0, 255.0, 0.5, 1.0);
    intensity.build(rgb.data(), alpha.data(), n, 0.0, 255.0, 1.0, 0.0, 255.0);
  }
  const hv::BrickGrid grid =
    hv::computeBrickGrid(hv::VolumeView{ values.data(), hv::ScalarType::UInt8, glm::ivec3(N) },
      hv::ValueBins(0.0, 255.0), 8, 2, 2);
  const std::vector<std::uint8_t> visible = hv::rangeVisibility(grid.bins, table);
  const hv::FineOccupancy occupancy = hv::computeFineOccupancy(grid, visible, 2);
  HV_CHECK(!occupancy.empty());

  for (Scene scene : { Scene::Composite, Scene::Jittered, Scene::Cropped,
         Scene::GradientOpacity, Scene::Maximum, Scene::Iso })
  {
    auto with = [&](RayCastKernel kernel)
    { return render(values, table, intensity, grid, visible, occupancy, scene, kernel); };
    const Render base = with(RayCastKernel::Baseline);
    const Render fast = with(RayCastKernel::X86_64_V3);
    const Render chosen = with(RayCastKernel::Automatic);
    HV_CHECK(base.stats.kernel == RayCastKernel::Baseline);
    HV_CHECK(fast.stats.kernel == (v3 ? RayCastKernel::X86_64_V3 : RayCastKernel::Baseline));
    HV_CHECK(chosen.stats.kernel == automatic);
    // Something is drawn (the comparison below is not between two empty images).
    float alphaSum = 0.0f;
    for (int i = 0; i < Size * Size; ++i)
    {
      alphaSum += base.rgba[4 * i + 3];
    }
    HV_CHECK(alphaSum > 0.02f * Size * Size);
    HV_CHECK(base.stats.raysCast > 0 && base.stats.raysCast == fast.stats.raysCast);
    const float difference = largestDifference(base.rgba, fast.rgba);
    std::cout << nameOf(scene) << ": rays " << base.stats.raysCast << ", samples "
              << base.stats.samples << " / " << fast.stats.samples << ", bricks leapt "
              << base.stats.bricksLeapt << " / " << fast.stats.bricksLeapt << ", largest difference "
              << difference << ", coverage " << alphaSum / (Size * Size) << "\n";
    // Float rounding, accumulated over a ray's steps: far below an 8-bit step (1/255).
    HV_CHECK(difference <= 1e-4f);
    // The walk over the bricks (with the fine bricks' occupancy masks) decides alike in both
    // kernels: the same bricks leapt, the same samples taken (on these scenes no sample
    // position that FMA rounds differently lies on a brick's face).
    HV_CHECK(base.stats.bricksLeapt == fast.stats.bricksLeapt);
    HV_CHECK(base.stats.samples == fast.stats.samples);
    if (!v3)
    {
      HV_CHECK(difference == 0.0f); // the same kernel twice
    }
  }
  return failures;
}
