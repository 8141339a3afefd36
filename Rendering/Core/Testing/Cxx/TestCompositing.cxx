// Front-to-back compositing of a known sample sequence, opacity correction and shading.
#include "hvTestCheck.h"
#include "hvLighting.h"
#include "hvTransferTable.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

namespace
{
/// A table of 33 random entries (colours in [0, 1], opacities in [0, 0.9] with runs of zero),
/// over scalars [0, 32], the step and unit distance 1.
hv::TransferTable randomTable(std::mt19937& random, std::vector<float>& rgb,
  std::vector<float>& opacity)
{
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  const int size = 33;
  rgb.resize(3 * size);
  opacity.resize(size);
  for (int i = 0; i < size; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      rgb[3 * i + c] = unit(random);
    }
    opacity[i] = (i / 4) % 3 == 1 ? 0.0f : 0.9f * unit(random);
  }
  hv::TransferTable table;
  table.build(rgb.data(), opacity.data(), size, 0.0, 32.0, 1.0, 1.0);
  return table;
}

/// integrate() of steps between random table coordinates against the exact integrals of the
/// table's piecewise-linear extinction sigma and emission q (the entries' sigma c), summed piece
/// by piece in double: opacity 1 - exp(-length mean(sigma)), colour integral(q) / integral(sigma).
/// And the ray caster's colour correction, shiftedColor, against entry() and its formula, bit for
/// bit.
int checkStepIntegrals()
{
  int failures = 0;
  std::mt19937 random(5);
  std::vector<float> rgb;
  std::vector<float> opacity;
  const hv::TransferTable table = randomTable(random, rgb, opacity);
  auto sigma = [&](int i) { return -std::log(1.0 - static_cast<double>(opacity[i])); };
  auto emission = [&](int i, int c)
  { return sigma(i) * static_cast<double>(table.entry(static_cast<float>(i))[c]); };
  // The integral of a piecewise-linear f (node values f(i)) over [a, b], a <= b, exactly.
  auto integral = [](double a, double b, auto&& f)
  {
    double sum = 0.0;
    for (double s = a; s < b;)
    {
      const int i = std::min(static_cast<int>(std::floor(s)), 31);
      const double t = std::min(b, static_cast<double>(i + 1));
      auto at = [&](double x) { return f(i) + (x - i) * (f(i + 1) - f(i)); };
      sum += 0.5 * (t - s) * (at(s) + at(t));
      s = t;
    }
    return sum;
  };
  std::uniform_real_distribution<float> coordinate(0.0f, 32.0f);
  std::uniform_real_distribution<float> signedUnit(-1.0f, 1.0f);
  int visible = 0;
  for (int n = 0; n < 3000; ++n)
  {
    const float x0 = coordinate(random);
    const float x1 = n % 5 == 0 ? x0 : std::min(std::max(x0 + 4.0f * signedUnit(random), 0.0f), 32.0f);
    const double length = 0.25 + 2.0 * (n % 7) / 7.0;
    double depth;
    const glm::vec4 step = table.integrate(
      x0, x1, table.extinctionIntegral(x0), table.extinctionIntegral(x1), length, depth);
    const double a = std::min<double>(x0, x1);
    const double b = std::max<double>(x0, x1);
    if (b - a < 1e-3)
    {
      continue; // the value in the middle (nearly constant): not this integral
    }
    const double extinction = integral(a, b, sigma);
    HV_CHECK_NEAR(depth, extinction / (b - a) * length, 1e-9 * (1.0 + depth));
    HV_CHECK_NEAR(step.a, -std::expm1(-extinction / (b - a) * length), 1e-6);
    if (extinction > 1e-6)
    {
      ++visible;
      for (int c = 0; c < 3; ++c)
      {
        const double mean =
          integral(a, b, [&](int i) { return emission(i, c); }) / extinction;
        HV_CHECK_NEAR(step[c], std::min(std::max(mean, 0.0), 1.0), 1e-5);
      }
    }
    else
    {
      HV_CHECK(step.a < 1e-5f);
    }
    // shiftedColor: clamp(mean + shift (entry(x1) - entry(x0)), 0, 1), bit for bit.
    const glm::vec3 mean(1.4f * signedUnit(random), 0.5f + 0.6f * signedUnit(random),
      0.5f * (1.0f + signedUnit(random)));
    const float shift = 0.5f * signedUnit(random);
    const glm::vec3 shifted = table.shiftedColor(x0, x1, mean, shift);
    const glm::vec4 c0 = table.entry(x0);
    const glm::vec4 c1 = table.entry(x1);
    for (int c = 0; c < 3; ++c)
    {
      const float expected = std::min(std::max(mean[c] + shift * (c1[c] - c0[c]), 0.0f), 1.0f);
      HV_CHECK(std::memcmp(&shifted[c], &expected, sizeof(float)) == 0);
    }
  }
  HV_CHECK(visible > 1000);
  return failures;
}

#if HV_TRANSFER_TABLE_AVX2
/// meanColorAvx2 (the x86-64-v3 kernel's) against meanColor: within 1e-6, the same bits where
/// the step is nearly constant.
HV_TARGET_AVX2 int checkMeanColorAvx2()
{
  int failures = 0;
  std::mt19937 random(9);
  std::vector<float> rgb;
  std::vector<float> opacity;
  const hv::TransferTable table = randomTable(random, rgb, opacity);
  std::uniform_real_distribution<float> coordinate(0.0f, 32.0f);
  std::uniform_real_distribution<float> signedUnit(-1.0f, 1.0f);
  for (int n = 0; n < 3000; ++n)
  {
    const float x0 = coordinate(random);
    const float x1 = n % 5 == 0 ? x0 + 1e-4f * signedUnit(random)
                                : std::min(std::max(x0 + 4.0f * signedUnit(random), 0.0f), 32.0f);
    const double e0 = table.extinctionIntegral(std::max(x0, 0.0f));
    const double e1 = table.extinctionIntegral(std::max(x1, 0.0f));
    float alpha;
    double depth;
    if (!table.integrateOpacity(std::max(x0, 0.0f), std::max(x1, 0.0f), e0, e1, 1.0, alpha, depth))
    {
      continue;
    }
    const glm::vec3 expected = table.meanColor(std::max(x0, 0.0f), std::max(x1, 0.0f), e0, e1);
    const glm::vec3 fast = table.meanColorAvx2(std::max(x0, 0.0f), std::max(x1, 0.0f), e0, e1);
    for (int c = 0; c < 3; ++c)
    {
      if (n % 5 == 0)
      {
        HV_CHECK(std::memcmp(&fast[c], &expected[c], sizeof(float)) == 0);
      }
      else
      {
        HV_CHECK_NEAR(fast[c], expected[c], 1e-6);
      }
    }
  }
  return failures;
}
#endif
}

int TestCompositing(int, char*[])
{
  int failures = 0;
  failures += checkStepIntegrals();
#if HV_TRANSFER_TABLE_AVX2
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))
  {
    failures += checkMeanColorAvx2();
  }
#endif
  // Three samples: red 0.5, green 0.5, blue 1.0 opacity.
  hv::Accumulator acc;
  acc.add({ 1, 0, 0 }, 0.5f);
  acc.add({ 0, 1, 0 }, 0.5f);
  acc.add({ 0, 0, 1 }, 1.0f);
  // C = 0.5 red + 0.5*0.5 green + 0.25*1 blue, A = 1.
  HV_CHECK_NEAR(acc.color.r, 0.5, 1e-6);
  HV_CHECK_NEAR(acc.color.g, 0.25, 1e-6);
  HV_CHECK_NEAR(acc.color.b, 0.25, 1e-6);
  HV_CHECK_NEAR(acc.alpha, 1.0, 1e-6);

  // n samples of opacity a give 1 - (1 - a)^n.
  hv::Accumulator fog;
  for (int i = 0; i < 10; ++i)
  {
    fog.add({ 1, 1, 1 }, 0.1f);
  }
  HV_CHECK_NEAR(fog.alpha, 1.0 - std::pow(0.9, 10), 1e-6);
  HV_CHECK_NEAR(fog.color.r, fog.alpha, 1e-6); // white, premultiplied

  // A step's opacity from its optical depth (the ray caster's inline 1 - exp(-d)): within 1e-9
  // of -expm1(-d), relative, from depths far below a float's resolution to saturation; 0 at 0,
  // 1 from 40 on and for +Inf, NaN for NaN, and never above 1.
  {
    double worst = 0.0;
    for (double d = 1e-12; d < 60.0; d *= 1.01)
    {
      for (const double x : { d, d * 0.999999, std::nextafter(d, 0.0) })
      {
        const double exact = -std::expm1(-x);
        const double fast = hv::opacityOfDepth(x);
        worst = std::max(worst, std::abs(fast - exact) / exact);
        HV_CHECK(fast <= 1.0);
      }
    }
    for (const double x : { 0.34657359027997264, 0.34657359027997270, 0.69314718055994529,
           1.0397207708399179, 39.999999, 40.0 })
    {
      const double exact = -std::expm1(-x);
      worst = std::max(worst, std::abs(hv::opacityOfDepth(x) - exact) / exact);
    }
    HV_CHECK(worst < 1e-9);
    HV_CHECK(hv::opacityOfDepth(0.0) == 0.0);
    HV_CHECK(hv::opacityOfDepth(std::numeric_limits<double>::infinity()) == 1.0);
    HV_CHECK(std::isnan(hv::opacityOfDepth(std::numeric_limits<double>::quiet_NaN())));
  }

  // Opacity correction: two half steps compose to one full step exactly.
  const double full = hv::correctOpacity(0.4, 1.0, 1.0);
  const double half = hv::correctOpacity(0.4, 0.5, 1.0);
  HV_CHECK_NEAR(full, 0.4, 1e-12);
  HV_CHECK_NEAR(1.0 - (1.0 - half) * (1.0 - half), 0.4, 1e-12);
  HV_CHECK_NEAR(hv::correctOpacity(0.0, 0.5, 1.0), 0.0, 1e-15);
  HV_CHECK(hv::correctOpacity(1.0, 0.5, 1.0) < 1.0); // clamped to 1 - 1e-6 before the power

  // The table interpolates linearly and clamps.
  const std::vector<float> rgb = { 0, 0, 0, 1, 0.5f, 0.25f };
  const std::vector<float> opacity = { 0, 1 };
  hv::TransferTable table;
  table.build(rgb.data(), opacity.data(), 2, 100.0, 200.0, 1.0, 1.0);
  HV_CHECK_NEAR(table.lookup(150.0f).r, 0.5, 1e-6);
  HV_CHECK_NEAR(table.lookup(150.0f).g, 0.25, 1e-6);
  HV_CHECK_NEAR(table.lookup(50.0f).r, 0.0, 1e-6);
  HV_CHECK_NEAR(table.lookup(250.0f).b, 0.25, 1e-6);
  HV_CHECK_NEAR(table.lookup(200.0f).a, hv::correctOpacity(1.0, 1.0, 1.0), 1e-6);

  // Headlight shading: c (ka + kd |n.l|) + ks |n.h|^p, clamped.
  hv::ShadingParameters s;
  s.ambient = 0.1f;
  s.diffuse = 0.6f;
  s.specular = 0.3f;
  s.specularPower = 2.0f;
  const glm::vec3 c = hv::shadeHeadlight({ 0.5f, 1.0f, 0.0f }, 0.5f, s);
  HV_CHECK_NEAR(c.r, 0.5 * (0.1 + 0.3) + 0.3 * 0.25, 1e-6);
  HV_CHECK_NEAR(c.g, 1.0 * (0.1 + 0.3) + 0.075, 1e-6);
  HV_CHECK_NEAR(c.b, 0.075, 1e-6);
  s.specular = 2.0f;
  HV_CHECK_NEAR(hv::shadeHeadlight({ 1, 1, 1 }, 1.0f, s).r, 1.0, 1e-6);
  HV_CHECK_NEAR(hv::shadeFlat({ 0.5f, 0.5f, 0.5f }, s).r, 0.5 * 0.7, 1e-6);

  // Several lights: a headlight in the general form equals shadeHeadlight.
  s.specular = 0.3f;
  hv::BasicShading<double> sd;
  sd.ambient = 0.1;
  sd.diffuse = 0.6;
  sd.specular = 0.3;
  sd.specularPower = 2.0;
  hv::BasicLighting<double> lighting;
  const glm::dvec3 n = glm::normalize(glm::dvec3(0.0, 1.0, 1.0));
  const glm::dvec3 e(0.0, 0.0, 1.0);
  const glm::dvec3 color(0.5, 1.0, 0.25);
  const glm::dvec3 head = hv::shadeLights(color, n, e, glm::dvec3(0.0), sd, lighting);
  const glm::dvec3 fast = hv::shadeHeadlight(color, std::abs(glm::dot(n, e)), sd);
  HV_CHECK_NEAR(head.r, fast.r, 1e-12);
  HV_CHECK_NEAR(head.g, fast.g, 1e-12);
  HV_CHECK_NEAR(head.b, fast.b, 1e-12);
  // A red directional light along the normal: ka c + kd c (1, 0, 0) + ks |n.h|^p (1, 0, 0).
  using DLight = hv::BasicLight<double>;
  DLight red;
  red.kind = DLight::Kind::Directional;
  red.toLight = n;
  red.diffuse = red.specular = glm::dvec3(1.0, 0.0, 0.0);
  lighting.lights = { red };
  const glm::dvec3 h = glm::normalize(n + e);
  const glm::dvec3 lit = hv::shadeLights(color, n, e, glm::dvec3(0.0), sd, lighting);
  HV_CHECK_NEAR(lit.r, 0.5 * (0.1 + 0.6) + 0.3 * std::pow(glm::dot(n, h), 2.0), 1e-12);
  HV_CHECK_NEAR(lit.g, 1.0 * 0.1, 1e-12);
  HV_CHECK_NEAR(lit.b, 0.25 * 0.1, 1e-12);
  // Two-sided: the light behind the surface lights it the same.
  lighting.lights[0].toLight = -n;
  const glm::dvec3 behind = hv::shadeLights(color, n, -e, glm::dvec3(0.0), sd, lighting);
  HV_CHECK_NEAR(behind.r, lit.r, 1e-12);
  // A positional light at distance 2 with attenuation 1 + d: a third; outside its cone: nothing.
  DLight spot;
  spot.kind = DLight::Kind::Positional;
  spot.position = 2.0 * n;
  spot.axis = -n;
  spot.attenuation = glm::dvec3(1.0, 1.0, 0.0);
  spot.coneCos = std::cos(0.1);
  spot.exponent = 1.0;
  sd.specular = 0.0;
  lighting.lights = { spot };
  const glm::dvec3 near = hv::shadeLights(color, n, e, glm::dvec3(0.0), sd, lighting);
  HV_CHECK_NEAR(near.g, 1.0 * (0.1 + 0.6 / 3.0), 1e-12);
  lighting.lights[0].axis = glm::normalize(glm::dvec3(1.0, 0.0, 0.0));
  const glm::dvec3 outside = hv::shadeLights(color, n, e, glm::dvec3(0.0), sd, lighting);
  HV_CHECK_NEAR(outside.g, 0.1, 1e-12);
  // No light: the ambient term alone.
  lighting.lights.clear();
  HV_CHECK_NEAR(hv::shadeLights(color, n, e, glm::dvec3(0.0), sd, lighting).g, 0.1, 1e-12);

  // Gradient opacity scales a step's opacity as if the unit opacity were scaled: exact for a
  // constant scalar, whatever the step.
  const double unit = 2.0;
  const double length = 0.5;
  const float alpha = static_cast<float>(hv::correctOpacity(0.6, length, unit));
  HV_CHECK_NEAR(hv::scaleStepOpacity(alpha, 0.25f, length, unit),
    hv::correctOpacity(0.6 * 0.25, length, unit), 1e-6);
  HV_CHECK(hv::scaleStepOpacity(alpha, 1.0f, length, unit) == alpha);
  HV_CHECK(hv::scaleStepOpacity(alpha, 0.0f, length, unit) == 0.0f);
  hv::SampledFunction f;
  f.values = { 0.0f, 1.0f };
  f.low = 10.0f;
  f.high = 20.0f;
  f.below = 0.0f;
  f.above = 1.0f;
  HV_CHECK_NEAR(f(15.0f), 0.5, 1e-6);
  HV_CHECK(f(5.0f) == 0.0f && f(25.0f) == 1.0f && f(std::nanf("")) == 0.0f);
  return failures == 0 ? 0 : 1;
}
