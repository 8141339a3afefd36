// The self-attenuation of a step (StepNodes, StepQuadrature): the rule for the weight
// W(u) = tau exp(-tau u) / alpha over a step (u = 0 its front, 1 its back) against numerical
// integration, its limits (Gauss-Legendre for a transparent step, Gauss-Laguerre for an opaque
// one), the table against the exact rule; then the ray caster on a field whose value rises
// linearly along the rays, with a constant extinction and a colour linear in the value: the
// pixel is known in closed form, and steps of a quarter to two voxels must reach it within 1e-4
// (each step's mean colour, without its self-attenuation, misses it by 5.6e-5 at a quarter
// voxel and 2.9e-3 at two: measured with the correction switched off).
#include "hvTestCheck.h"

#include "hvRayCaster.h"
#include "hvStepQuadrature.h"
#include "hvTransferTable.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <iostream>
#include <vector>

namespace
{
/// The integral of u^k W(u) over [0, 1] for optical depth tau, by Simpson's rule (4000 panels).
double moment(double tau, int k)
{
  const int n = 4000;
  auto f = [tau, k](double u) { return std::pow(u, k) * tau * std::exp(-tau * u); };
  double sum = f(0.0) + f(1.0);
  for (int i = 1; i < n; ++i)
  {
    sum += (i % 2 ? 4.0 : 2.0) * f(static_cast<double>(i) / n);
  }
  return sum / (3.0 * n) / -std::expm1(-tau);
}

/// How far the rule is from integrating u^k (k = 0..3) under W exactly, and its mean from W's.
double ruleError(const hv::StepNodes& r, double tau)
{
  double error = std::abs(r.mean - moment(tau, 1));
  for (int k = 0; k < 4; ++k)
  {
    const double rule =
      r.frontWeight * std::pow(r.front, k) + (1.0 - r.frontWeight) * std::pow(r.back, k);
    error = std::max(error, std::abs(rule - moment(tau, k)));
  }
  return error;
}

constexpr int N = 33;   // values along z: v = z
constexpr int Side = 4; // points across
constexpr int Size = 8; // pixels per image side

int checkRays(double step)
{
  int failures = 0;
  std::vector<float> values(Side * Side * N);
  for (int z = 0; z < N; ++z)
  {
    for (int i = 0; i < Side * Side; ++i)
    {
      values[z * Side * Side + i] = static_cast<float>(z);
    }
  }
  // Opacity 0.3 per unit distance everywhere; red rises and green falls with the value.
  const int n = 256;
  const double a = 0.3;
  std::vector<float> rgb(3 * n);
  std::vector<float> alpha(n, static_cast<float>(a));
  for (int i = 0; i < n; ++i)
  {
    const double v = i / (n - 1.0);
    rgb[3 * i] = static_cast<float>(v);
    rgb[3 * i + 1] = static_cast<float>(1.0 - v);
    rgb[3 * i + 2] = 0.5f;
  }
  hv::TransferTable table;
  table.build(rgb.data(), alpha.data(), n, 0.0, N - 1.0, step, 1.0);

  hv::RayCastFrame frame;
  frame.volume =
    hv::VolumeView{ values.data(), hv::ScalarType::Float32, glm::ivec3(Side, Side, N) };
  // Rays along -z from the side of high values: the front is v = 32, the back v = 0.
  const glm::dvec3 centre(0.5 * (Side - 1), 0.5 * (Side - 1), 0.5 * (N - 1));
  frame.worldToNdc = glm::ortho(-0.8, 0.8, -0.8, 0.8, 1.0, 1000.0) *
    glm::lookAt(centre + glm::dvec3(0.0, 0.0, 500.0), centre, glm::dvec3(0, 1, 0));
  frame.width = frame.height = Size;
  frame.table = &table;
  frame.sampleDistance = step;
  frame.unitDistance = 1.0;
  frame.earlyTerminationOpacity = 1.0f; // the whole path
  frame.tailOpacity = 1.0f;
  frame.threads = 1;
  std::vector<float> out(4 * Size * Size, 0.0f);
  hv::castRays(frame, out.data());

  // Closed form over the path of length D = 32: tau = sigma D, colour c(u) = front + (back -
  // front) u, pixel = alpha front + (back - front) (alpha / tau - (1 - alpha)) (premultiplied).
  const double tau = -std::log1p(-a) * (N - 1);
  const double opacity = -std::expm1(-tau);
  const double weight = opacity / tau - (1.0 - opacity);
  const glm::dvec3 front(1.0, 0.0, 0.5);
  const glm::dvec3 back(0.0, 1.0, 0.5);
  const glm::dvec3 expected = opacity * front + weight * (back - front);
  double largest = 0.0;
  for (int p = 0; p < Size * Size; ++p)
  {
    for (int c = 0; c < 3; ++c)
    {
      largest = std::max(largest, std::abs(out[4 * p + c] - expected[c]));
    }
    HV_CHECK_NEAR(out[4 * p + 3], opacity, 1e-5);
  }
  std::cout << "step " << step << ": pixel (" << out[0] << ", " << out[1] << ", " << out[2]
            << "), closed form (" << expected.r << ", " << expected.g << ", " << expected.b
            << "), largest difference " << largest << "\n";
  HV_CHECK(largest < 1e-4);
  return failures;
}
}

int TestStepQuadrature(int, char*[])
{
  int failures = 0;
  // The exact rule integrates cubics under W, at every depth and on both sides of the switch
  // between the series and the recursion (tau = 2); the table is within 2e-5 of it.
  const hv::StepQuadrature& table = hv::StepQuadrature::instance();
  for (double tau : { 1e-6, 1e-3, 0.05, 0.3, 1.0, 1.999, 2.0, 2.001, 4.7, 11.3, 25.0, 31.99 })
  {
    const hv::StepNodes exact = hv::StepNodes::exact(tau);
    const double error = ruleError(exact, tau);
    if (!(error < 1e-7))
    {
      std::cerr << "tau " << tau << ": rule error " << error << "\n";
    }
    HV_CHECK(error < 1e-7);
    HV_CHECK(exact.front >= 0.0f && exact.front < exact.mean && exact.mean < exact.back &&
      exact.back <= 1.0f);
  }
  double tableError = 0.0;
  float lastMean = 0.6f;
  for (int i = 0; i <= 40000; ++i)
  {
    const double tau = i * 1e-3;
    const hv::StepNodes e = hv::StepNodes::exact(tau);
    const hv::StepNodes t = table(tau);
    tableError =
      std::max({ tableError, std::abs(double(e.mean) - t.mean), std::abs(double(e.front) - t.front),
        std::abs(double(e.back) - t.back), std::abs(double(e.frontWeight) - t.frontWeight) });
    HV_CHECK(t.mean <= lastMean); // the front counts more as the step grows opaque
    lastMean = t.mean;
  }
  std::cout << "table against the exact rule, tau in [0, 40]: " << tableError << "\n";
  HV_CHECK(tableError < 2e-5);

  // A transparent step: the middle, and Gauss-Legendre's nodes with equal weights.
  const hv::StepNodes clear = table(0.0);
  HV_CHECK_NEAR(clear.mean, 0.5, 1e-7);
  HV_CHECK_NEAR(clear.front, 0.5 - 0.5 / std::sqrt(3.0), 1e-7);
  HV_CHECK_NEAR(clear.back, 0.5 + 0.5 / std::sqrt(3.0), 1e-7);
  HV_CHECK_NEAR(clear.frontWeight, 0.5, 1e-7);
  // An opaque one: W is exp(-tau u) tau on [0, inf), Gauss-Laguerre's nodes over tau.
  const hv::StepNodes opaque = table(200.0);
  HV_CHECK_NEAR(opaque.mean, 1.0 / 200.0, 1e-8);
  HV_CHECK_NEAR(opaque.front, (2.0 - std::sqrt(2.0)) / 200.0, 1e-8);
  HV_CHECK_NEAR(opaque.back, (2.0 + std::sqrt(2.0)) / 200.0, 1e-8);
  HV_CHECK_NEAR(opaque.frontWeight, (2.0 + std::sqrt(2.0)) / 4.0, 1e-7);
  HV_CHECK(ruleError(opaque, 200.0) < 1e-6);
  // A depth that is not a number, or not positive, is a transparent step's.
  for (double tau : { std::nan(""), -1.0, 0.0 })
  {
    const hv::StepNodes r = table(tau);
    HV_CHECK(r.mean == 0.5f && r.frontWeight == 0.5f);
  }

  // The ray caster: steps of a quarter, half, one and two voxels reach the closed form.
  for (double step : { 0.25, 0.5, 1.0, 2.0 })
  {
    failures += checkRays(step);
  }
  return failures == 0 ? 0 : 1;
}
