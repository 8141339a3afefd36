// Front-to-back compositing of a known sample sequence, opacity correction and shading.
#include "hvTestCheck.h"
#include "hvTransferTable.h"

#include <vector>

int TestCompositing(int, char*[])
{
  int failures = 0;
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
  return failures == 0 ? 0 : 1;
}
