// A refined step, shaded (RayCastFrame::refinementThreshold, shadingPoints): its sub-steps are
// composited unshaded and the step is shaded once, where their light comes from. Where the
// normal is the same everywhere (a planar field) that is the image of shading every sub-step,
// to float rounding, with the same samples; on curved surfaces (blobs, a steep table, where
// refinement matters) it is as close to the reference integrator's image as shading every
// sub-step is, and closer than shading the group at one point. Shading every
// sub-step is what the ray caster does with a gradient opacity, here one that is 1 everywhere
// (it changes no opacity).
#include "hvTestCheck.h"
#include "hvTestFields.h"
#include "hvTestRender.h"

#include "hvRayCaster.h"
#include "hvReference.h"
#include "hvTransferTable.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <vector>

namespace
{
constexpr int Size = 40; // pixels per image side

using hvtest::Render;
using hvtest::largestDifference;

/// The steep table's functions: transparent below 100, opacity 0.95 per unit from 104 on, a
/// colour that changes with the value (nothing clamps when shaded).
hv::PiecewiseLinear opacityNodes() { return { { 0.0, 100.0, 104.0, 255.0 }, { 0.0, 0.0, 0.95, 0.95 } }; }
hv::PiecewiseLinear redNodes() { return { { 0.0, 255.0 }, { 0.2, 0.7 } }; }
hv::PiecewiseLinear greenNodes() { return { { 0.0, 255.0 }, { 0.6, 0.6 } }; }
hv::PiecewiseLinear blueNodes() { return { { 0.0, 255.0 }, { 0.7, 0.3 } }; }

struct Scene
{
  hv::VolumeView volume;
  glm::dmat4 worldToNdc{ 1.0 };
  hv::TransferTable table;
  double step = 0.5;
};

hv::RayCastFrame frameOf(const Scene& scene, int shadingPoints, float refinement,
  const hv::SampledFunction* gradientOpacity)
{
  hv::RayCastFrame frame;
  frame.volume = scene.volume;
  frame.worldToNdc = scene.worldToNdc;
  frame.width = frame.height = Size;
  frame.table = &scene.table;
  frame.sampleDistance = scene.step;
  frame.unitDistance = 1.0;
  frame.shading.enabled = true;
  frame.shading.ambient = 0.2f;
  frame.shading.diffuse = 0.6f;
  frame.shading.specular = 0.15f;
  frame.shading.specularPower = 20.0f;
  frame.shadingPoints = shadingPoints;
  frame.refinementThreshold = refinement;
  frame.gradientOpacity = gradientOpacity;
  frame.threads = 2;
  return frame;
}

Render render(const Scene& scene, int shadingPoints = 2,
  float refinement = hv::RayCastFrame().refinementThreshold,
  const hv::SampledFunction* gradientOpacity = nullptr)
{
  return hvtest::castRays(frameOf(scene, shadingPoints, refinement, gradientOpacity));
}

void buildTable(Scene& scene)
{
  const int n = 256;
  std::vector<float> rgb(3 * n);
  std::vector<float> alpha(n);
  const hv::PiecewiseLinear opacity = opacityNodes(), red = redNodes(), green = greenNodes(),
                            blue = blueNodes();
  for (int i = 0; i < n; ++i)
  {
    rgb[3 * i] = static_cast<float>(red(i));
    rgb[3 * i + 1] = static_cast<float>(green(i));
    rgb[3 * i + 2] = static_cast<float>(blue(i));
    alpha[i] = static_cast<float>(opacity(i));
  }
  scene.table.build(rgb.data(), alpha.data(), n, 0.0, 255.0, scene.step, 1.0);
}

/// Root mean square difference of the rgb of a ray-cast image and of a reference image.
double rmsAgainst(const std::vector<float>& rgba, const std::vector<float>& rgb)
{
  double sum = 0.0;
  for (int p = 0; p < Size * Size; ++p)
  {
    for (int c = 0; c < 3; ++c)
    {
      const double d = rgba[4 * p + c] - rgb[3 * p + c];
      sum += d * d;
    }
  }
  return std::sqrt(sum / (3.0 * Size * Size));
}
}

int TestRefinedShading(int, char*[])
{
  int failures = 0;
  hv::SampledFunction one; // a gradient opacity of 1 everywhere: every sub-step shaded
  one.values = { 1.0f, 1.0f };
  one.low = 0.0f;
  one.high = 1.0f;
  one.below = one.above = 1.0f;

  {
    // A planar field (float: exactly linear, so the gradient is one vector everywhere), seen
    // across its ramp from its low side: the table's steep rise is crossed inside steps, which
    // are refined (the field is linear along the rays, so refining changes little here).
    const int n = 32;
    std::vector<float> values(static_cast<std::size_t>(n) * n * n);
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
          values[i + n * (j + static_cast<std::size_t>(n) * k)] =
            static_cast<float>(4.0 * k + 1.0 * i + 0.5 * j);
    Scene scene;
    scene.volume = hv::VolumeView{ values.data(), hv::ScalarType::Float32, glm::ivec3(n) };
    const glm::dvec3 centre(0.5 * (n - 1));
    scene.worldToNdc = glm::ortho(-12.0, 12.0, -12.0, 12.0, 1.0, 1000.0) *
      glm::lookAt(centre + 500.0 * glm::normalize(glm::dvec3(0.1, 0.07, -1.0)), centre,
        glm::dvec3(0, 1, 0));
    buildTable(scene);
    const Render grouped = render(scene);
    const Render each = render(scene, 2, hv::RayCastFrame().refinementThreshold, &one);
    const Render unrefined = render(scene, 2, 0.0f);
    int hit = 0;
    for (int p = 0; p < Size * Size; ++p)
    {
      hit += grouped.rgba[4 * p + 3] > 0.5f ? 1 : 0;
    }
    std::cout << "planar: " << hit << " pixels hit; samples grouped " << grouped.stats.samples
              << ", each sub-step " << each.stats.samples << ", unrefined "
              << unrefined.stats.samples << "; largest difference grouped vs each "
              << largestDifference(grouped.rgba, each.rgba) << "\n";
    HV_CHECK(hit > Size * Size / 2);
    HV_CHECK(grouped.stats.samples == each.stats.samples);
    HV_CHECK(grouped.stats.samples > unrefined.stats.samples + Size * Size);
    HV_CHECK(largestDifference(grouped.rgba, each.rgba) < 2e-5f);
  }

  {
    // Curved surfaces: two blobs under the steep table, against the reference integrator.
    const int n = 40;
    const std::vector<std::uint8_t> values = hvtest::blobField<std::uint8_t>(
      n, { { 17, 19, 16 }, { 23, 20, 24 } }, 250.0, 40.0, 250.0);
    Scene scene;
    scene.volume = hv::VolumeView{ values.data(), hv::ScalarType::UInt8, glm::ivec3(n) };
    const glm::dvec3 centre(0.5 * (n - 1));
    scene.worldToNdc = glm::ortho(-13.0, 13.0, -13.0, 13.0, 1.0, 1000.0) *
      glm::lookAt(centre + 500.0 * glm::normalize(glm::dvec3(0.3, 0.2, 1.0)), centre,
        glm::dvec3(0, 1, 0));
    buildTable(scene);
    hv::ReferenceFrame reference;
    reference.volume = scene.volume;
    reference.worldToNdc = scene.worldToNdc;
    reference.width = reference.height = Size;
    reference.red = redNodes();
    reference.green = greenNodes();
    reference.blue = blueNodes();
    reference.opacity = opacityNodes();
    reference.unitDistance = 1.0;
    reference.shading.enabled = true;
    reference.shading.ambient = 0.2;
    reference.shading.diffuse = 0.6;
    reference.shading.specular = 0.15;
    reference.shading.specularPower = 20.0;
    reference.scalarRange[0] = 0.0;
    reference.scalarRange[1] = 255.0;
    reference.threads = 2;
    std::vector<float> rgb(3 * Size * Size);
    hv::renderReference(reference, rgb.data());

    const Render grouped = render(scene);
    const Render groupedOnePoint = render(scene, 1);
    const Render each = render(scene, 2, hv::RayCastFrame().refinementThreshold, &one);
    const Render unrefined = render(scene, 2, 0.0f);
    const double errorGrouped = rmsAgainst(grouped.rgba, rgb);
    const double errorOnePoint = rmsAgainst(groupedOnePoint.rgba, rgb);
    const double errorEach = rmsAgainst(each.rgba, rgb);
    const double errorUnrefined = rmsAgainst(unrefined.rgba, rgb);
    std::cout << "blobs, rms against the reference: grouped " << errorGrouped
              << ", grouped at one point " << errorOnePoint << ", each sub-step " << errorEach
              << ", unrefined " << errorUnrefined << "; largest difference grouped vs each "
              << largestDifference(grouped.rgba, each.rgba) << "\n";
    HV_CHECK(grouped.stats.samples == each.stats.samples);
    HV_CHECK(errorUnrefined > 1.5 * errorEach); // refinement matters here
    HV_CHECK(errorGrouped <= 1.05 * errorEach);
    HV_CHECK(errorGrouped < errorOnePoint);
  }
  return failures == 0 ? 0 : 1;
}
