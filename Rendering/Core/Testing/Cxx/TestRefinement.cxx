// Refinement of the steps across which the opacity changes sharply (RayCastFrame::
// refinementThreshold): a steep transfer function makes a surface of a smooth blob, and a step
// that crosses it is split by bisection, each half again where its ends' opacities still differ,
// down to 1/16 of the step. The refined image must be much closer to the optical model's
// reference than the unrefined one (the surface is located to a fraction of the step), and the
// bisection must find it in few samples: a ray that crosses the surface takes fewer than 6 more
// samples than unrefined (sixteen equal sub-steps, the refinement before, took 7-8.5 more here). A threshold above every step's change
// refines nothing (bit for bit the unrefined image); a finer one refines more. Also for a table
// whose jump lies in one table cell (the steepest a transfer function gets).
#include "hvTestCheck.h"
#include "hvTestFields.h"
#include "hvTestRender.h"

#include "hvRayCaster.h"
#include "hvReference.h"
#include "hvTransferTable.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstdint>
#include <iostream>
#include <vector>

namespace
{
constexpr int N = 40;    // points per axis
constexpr int Size = 48; // pixels per image side
constexpr int TableSize = 256;
constexpr double Step = 0.5;

using hvtest::Render;
using hvtest::largestDifference;

/// The transfer function: transparent up to `edge`, opacity `top` from `edge + width` on
/// (linear between), colour from red at low values to blue at high ones.
struct Steep
{
  double edge;
  double width;
  double top;
  /// The refined image's error against the reference at most this times the unrefined one's.
  double gain;

  double opacity(double v) const
  {
    return v <= edge ? 0.0 : v >= edge + width ? top : top * (v - edge) / width;
  }
  hv::PiecewiseLinear opacityFunction() const
  {
    return hv::PiecewiseLinear{ { 0.0, edge, edge + width, 255.0 }, { 0.0, 0.0, top, top } };
  }
};

hv::TransferTable tableOf(const Steep& steep)
{
  std::vector<float> rgb(3 * TableSize);
  std::vector<float> alpha(TableSize);
  for (int i = 0; i < TableSize; ++i)
  {
    const double v = 255.0 * i / (TableSize - 1.0);
    rgb[3 * i] = static_cast<float>(1.0 - v / 255.0);
    rgb[3 * i + 1] = 0.5f;
    rgb[3 * i + 2] = static_cast<float>(v / 255.0);
    alpha[i] = static_cast<float>(steep.opacity(v));
  }
  hv::TransferTable table;
  table.build(rgb.data(), alpha.data(), TableSize, 0.0, 255.0, Step, 1.0);
  return table;
}

glm::dmat4 worldToNdc()
{
  const glm::dvec3 centre(0.5 * (N - 1));
  const glm::dvec3 eye = centre + 500.0 * glm::normalize(glm::dvec3(0.11, 0.07, 1.0));
  return glm::ortho(-14.0, 14.0, -14.0, 14.0, 1.0, 1000.0) *
    glm::lookAt(eye, centre, glm::dvec3(0, 1, 0));
}

/// The same Phong parameters for the ray caster (float) and the reference (double).
template <typename Real>
void shade(hv::BasicShading<Real>& s)
{
  s.enabled = true;
  s.ambient = Real(0.2);
  s.diffuse = Real(0.7);
  s.specular = Real(0.3);
  s.specularPower = Real(20);
}

Render render(const std::vector<std::uint8_t>& values, const hv::TransferTable& table,
  float refinement)
{
  hv::RayCastFrame frame;
  frame.volume = hv::VolumeView{ values.data(), hv::ScalarType::UInt8, glm::ivec3(N) };
  frame.worldToNdc = worldToNdc();
  frame.width = frame.height = Size;
  frame.table = &table;
  frame.sampleDistance = Step;
  frame.unitDistance = 1.0;
  shade(frame.shading);
  frame.refinementThreshold = refinement;
  frame.threads = 2;
  return hvtest::castRays(frame);
}

/// The optical model's image of the same frame (over black: the ray caster's premultiplied
/// colour is what it composites to).
std::vector<float> reference(const std::vector<std::uint8_t>& values, const Steep& steep)
{
  hv::ReferenceFrame frame;
  frame.volume = hv::VolumeView{ values.data(), hv::ScalarType::UInt8, glm::ivec3(N) };
  frame.worldToNdc = worldToNdc();
  frame.width = frame.height = Size;
  frame.red = hv::PiecewiseLinear{ { 0.0, 255.0 }, { 1.0, 0.0 } };
  frame.green = hv::PiecewiseLinear{ { 0.0, 255.0 }, { 0.5, 0.5 } };
  frame.blue = hv::PiecewiseLinear{ { 0.0, 255.0 }, { 0.0, 1.0 } };
  frame.opacity = steep.opacityFunction();
  frame.unitDistance = 1.0;
  shade(frame.shading);
  frame.scalarRange[0] = 0.0;
  frame.scalarRange[1] = 255.0;
  frame.stepFraction = 1.0 / 32.0;
  frame.threads = 2;
  std::vector<float> rgb(3 * Size * Size);
  hv::renderReference(frame, rgb.data());
  return rgb;
}

double rmse(const Render& image, const std::vector<float>& rgb)
{
  double sum = 0.0;
  for (int p = 0; p < Size * Size; ++p)
  {
    for (int c = 0; c < 3; ++c)
    {
      const double d = image.rgba[4 * p + c] - rgb[3 * p + c];
      sum += d * d;
    }
  }
  return std::sqrt(sum / (3.0 * Size * Size));
}

int surfaceRays(const Render& image)
{
  int hit = 0;
  for (int p = 0; p < Size * Size; ++p)
  {
    hit += image.rgba[4 * p + 3] > 0.5f ? 1 : 0;
  }
  return hit;
}
}

int TestRefinement(int, char*[])
{
  int failures = 0;
  HV_CHECK(hv::RayCastFrame().refinementThreshold == 1.0f / 16.0f); // the documented default
  // One smooth blob: 250 at its centre, falling off as a Gaussian; the steep tables make an
  // opaque shell of it at about 9 voxels from the centre.
  const std::vector<std::uint8_t> values =
    hvtest::blobField<std::uint8_t>(N, { { 19.3, 19.6, 19.8 } }, 250.0, 120.0);
  const Steep steeps[] = {
    // A steep ramp, a few table cells wide: refinement locates it, a third of the error.
    { 120.0, 12.0, 0.95, 0.5 },
    // A jump within one table cell: pre-integration has most of it already (the error left is
    // mostly the shading's), refinement still takes a sixth off.
    { 127.0, 1.0, 0.9, 0.9 },
  };
  for (const Steep& steep : steeps)
  {
    const hv::TransferTable table = tableOf(steep);
    const std::vector<float> truth = reference(values, steep);
    const Render refined = render(values, table, 1.0f / 16.0f);
    const Render unrefined = render(values, table, 0.0f);
    const double refinedError = rmse(refined, truth);
    const double unrefinedError = rmse(unrefined, truth);
    const int hit = surfaceRays(unrefined);
    const double extra =
      static_cast<double>(refined.stats.samples - unrefined.stats.samples) / std::max(hit, 1);
    std::cout << "ramp " << steep.edge << "+" << steep.width << ": RMSE refined " << refinedError
              << ", unrefined " << unrefinedError << "; samples " << refined.stats.samples
              << " and " << unrefined.stats.samples << " (" << extra << " more per ray of the "
              << hit << " that reach the shell)\n";
    HV_CHECK(hit > Size * Size / 4);
    // The surface located: closer to the reference.
    HV_CHECK(refinedError < steep.gain * unrefinedError);
    // Few samples to locate it: a bisection, not sixteen equal sub-steps.
    HV_CHECK(extra > 0.5);
    HV_CHECK(extra < 6.0);
    // A threshold above every step's change refines nothing.
    const Render above = render(values, table, 1.0f);
    HV_CHECK(above.stats.samples == unrefined.stats.samples);
    HV_CHECK(largestDifference(above.rgba, unrefined.rgba) == 0.0f);
    // A finer threshold refines more steps (down to 1/16 of the step), about as accurately
    // (within 5 %: sub-steps shorter than half a step are shaded at one point).
    const Render finer = render(values, table, 1.0f / 64.0f);
    const double finerError = rmse(finer, truth);
    std::cout << "  threshold 1/64: RMSE " << finerError << ", samples " << finer.stats.samples
              << "\n";
    HV_CHECK(finer.stats.samples > refined.stats.samples);
    HV_CHECK(finerError < 1.05 * refinedError);
  }
  return failures;
}
