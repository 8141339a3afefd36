// Trilinear sampling and central-difference gradients against hand-computed values.
#include "hvTestCheck.h"
#include "hvVolume.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <type_traits>
#include <vector>

namespace
{
/// A volume of `dims` voxels of type T, uniformly random in [0, scale).
template <typename T>
std::vector<T> randomVoxels(const glm::ivec3& dims, double scale, std::mt19937& random)
{
  std::vector<T> voxels(static_cast<std::size_t>(dims.x) * dims.y * dims.z);
  std::uniform_real_distribution<double> value(0.0, scale);
  for (T& v : voxels)
  {
    v = static_cast<T>(value(random));
  }
  return voxels;
}

/// gradient() (32 reads in the interior) against its definition, interpolatedGridGradient()
/// (the eight grid points' central differences, weighted), at random points of a random volume of
/// type T whose cells are interior, at the border and outside: equal within float rounding;
/// and gradientPair and gradient(p, cache) along walks against gradient() calls, bit for bit.
template <typename T>
int checkFastGradient(double scale)
{
  int failures = 0;
  const glm::ivec3 dims(7, 5, 6);
  std::mt19937 random(11);
  const std::vector<T> voxels = randomVoxels<T>(dims, scale, random);
  const hv::VolumeView view{ voxels.data(), hv::scalarTypeFor<T>(), dims };
  const hv::Field<T> field(view);
  std::uniform_real_distribution<float> x(-0.5f, dims.x - 0.5f);
  std::uniform_real_distribution<float> y(-0.5f, dims.y - 0.5f);
  std::uniform_real_distribution<float> z(-0.5f, dims.z - 0.5f);
  std::uniform_real_distribution<float> unitStep(-1.0f, 1.0f);
  for (int n = 0; n < 2000; ++n)
  {
    // Every fourth point on a grid plane, where a weight is exactly 0 or 1.
    glm::vec3 p(x(random), y(random), z(random));
    if (n % 4 == 0)
    {
      p[n % 3] = std::floor(p[n % 3]);
    }
    // sample<float> (SSE2 where the CPU has it) gives the bits of the portable formula.
    float cell[3];
    float w[3];
    int index[3];
    for (int axis = 0; axis < 3; ++axis)
    {
      const float x = std::min(std::max(p[axis], 0.0f), static_cast<float>(dims[axis] - 1));
      index[axis] = std::min(static_cast<int>(x), dims[axis] - 2);
      cell[axis] = static_cast<float>(index[axis]);
      w[axis] = x - cell[axis];
    }
    auto at = [&](int a, int b, int c)
    { return field.value(index[0] + a, index[1] + b, index[2] + c); };
    auto lerp = [](float a, float b, float t) { return a + t * (b - a); };
    const float expected = lerp(
      lerp(lerp(at(0, 0, 0), at(1, 0, 0), w[0]), lerp(at(0, 1, 0), at(1, 1, 0), w[0]), w[1]),
      lerp(lerp(at(0, 0, 1), at(1, 0, 1), w[0]), lerp(at(0, 1, 1), at(1, 1, 1), w[0]), w[1]), w[2]);
    const float sampled = field.sample(p);
    HV_CHECK(std::memcmp(&sampled, &expected, sizeof(float)) == 0);

    const glm::vec3 fast = field.gradient(p);
    const glm::vec3 definition = field.interpolatedGridGradient(p);
    for (int axis = 0; axis < 3; ++axis)
    {
      HV_CHECK_NEAR(fast[axis], definition[axis], 1e-6 * scale);
    }
    // gradientPair (a step's two shading points, sharing the reads in one cell) gives the two
    // gradients bit for bit: q near p (mostly in p's cell), or anywhere (mostly another one).
    const glm::vec3 q = n % 2
      ? p + 0.3f * glm::vec3(unitStep(random), unitStep(random), unitStep(random))
      : glm::vec3(x(random), y(random), z(random));
    glm::vec3 gp;
    glm::vec3 gq;
    field.gradientPair(p, q, gp, gq);
    const glm::vec3 expectedQ = field.gradient(q);
    HV_CHECK(std::memcmp(&gp, &fast, sizeof(glm::vec3)) == 0);
    HV_CHECK(std::memcmp(&gq, &expectedQ, sizeof(glm::vec3)) == 0);
  }
  // gradient(p, cache), as the ray caster calls it along a ray (one cache for the whole walk:
  // hits in the cell of the point before, misses into another cell, border cells that are not
  // kept), gives gradient(p) bit for bit; so does a cache that a walk through another part of
  // the volume left behind.
  typename hv::Field<T>::GradientCache cache;
  for (int walk = 0; walk < 100; ++walk)
  {
    const glm::vec3 start(x(random), y(random), z(random));
    const glm::vec3 step(0.15f * unitStep(random), 0.15f * unitStep(random),
      0.15f * unitStep(random));
    for (int k = 0; k < 40; ++k)
    {
      const glm::vec3 p = start + static_cast<float>(k) * step;
      const glm::vec3 cached = field.gradient(p, cache);
      const glm::vec3 expected = field.gradient(p);
      HV_CHECK(std::memcmp(&cached, &expected, sizeof(glm::vec3)) == 0);
    }
  }
  // The ray caster's lattice samples, four at a time (sampleLattice4) and one at a time
  // (sampleAlong), give sample(points.at(t)) bit for bit, inside the grid and outside it.
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int ray = 0; ray < 200; ++ray)
  {
    const glm::dvec3 entry(x(random), y(random), z(random));
    const glm::dvec3 delta(0.7 * unit(random), 0.7 * unit(random), 0.7 * unit(random));
    const hv::RayPoints points(entry, delta);
    const double shift = ray % 2 ? 0.0 : 0.5 * unit(random);
    for (long first = -1; first < 12; first += 3)
    {
      float four[4];
      field.sampleLattice4(points, static_cast<double>(first), shift, four);
      for (int k = 0; k < 4; ++k)
      {
        const double t = ((static_cast<double>(first) + k) + 0.5) + shift;
        const float expected = field.sample(points.at(t));
        const float along = field.sampleAlong(points, t);
        HV_CHECK(std::memcmp(&four[k], &expected, sizeof(float)) == 0);
        HV_CHECK(std::memcmp(&along, &expected, sizeof(float)) == 0);
      }
    }
  }
  return failures;
}

#if HV_VOLUME_AVX2
/// gradientPairAvx2 (the x86-64-v3 kernel's two shading points) against two gradient(p, cache)
/// calls, at random point pairs of a random volume of type T along walks of one cache each (q
/// in p's cell, in a neighbouring one, or anywhere; the border and outside included): within
/// float rounding where both cells are interior (FMA), bit for bit elsewhere (the two calls);
/// lanes 3 and 7 zero; and the cache left as the two calls leave it.
template <typename T>
HV_TARGET_AVX2 int checkGradientPairAvx2(double scale)
{
  int failures = 0;
  const glm::ivec3 dims(9, 8, 7);
  std::mt19937 random(23);
  const std::vector<T> voxels = randomVoxels<T>(dims, scale, random);
  const hv::Field<T> field(hv::VolumeView{ voxels.data(), hv::scalarTypeFor<T>(), dims });
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  std::uniform_real_distribution<float> unitStep(-1.0f, 1.0f);
  int interiorPairs = 0;
  int borderPairs = 0;
  for (int walk = 0; walk < 200; ++walk)
  {
    typename hv::Field<T>::GradientCache pairCache;
    typename hv::Field<T>::GradientCache callCache;
    glm::vec3 p;
    for (int axis = 0; axis < 3; ++axis)
    {
      p[axis] = -0.5f + unit(random) * static_cast<float>(dims[axis]);
    }
    for (int k = 0; k < 20; ++k)
    {
      const float reach = k % 3 == 0 ? 0.2f : k % 3 == 1 ? 0.8f : 0.0f;
      glm::vec3 q;
      for (int axis = 0; axis < 3; ++axis)
      {
        q[axis] = reach > 0.0f ? p[axis] + reach * unitStep(random)
                               : -0.5f + unit(random) * static_cast<float>(dims[axis]);
      }
      const __m256 pair = field.gradientPairAvx2(p, q, pairCache);
      float lanes[8];
      _mm256_storeu_ps(lanes, pair);
      const glm::vec3 gp = field.gradient(p, callCache);
      const glm::vec3 gq = field.gradient(q, callCache);
      // Both cells interior: every cell index in [1, dims - 3] (as Field locates them).
      bool interior = true;
      for (const glm::vec3* point : { &p, &q })
      {
        for (int axis = 0; axis < 3; ++axis)
        {
          const float x =
            std::min(std::max((*point)[axis], 0.0f), static_cast<float>(dims[axis] - 1));
          const int cell = std::min(static_cast<int>(x), dims[axis] - 2);
          interior = interior && cell >= 1 && cell + 2 < dims[axis];
        }
      }
      (interior ? interiorPairs : borderPairs) += 1;
      for (int axis = 0; axis < 3; ++axis)
      {
        if (interior)
        {
          HV_CHECK_NEAR(lanes[axis], gp[axis], 1e-6 * scale);
          HV_CHECK_NEAR(lanes[4 + axis], gq[axis], 1e-6 * scale);
        }
        else
        {
          HV_CHECK(std::memcmp(&lanes[axis], &gp[axis], sizeof(float)) == 0);
          HV_CHECK(std::memcmp(&lanes[4 + axis], &gq[axis], sizeof(float)) == 0);
        }
      }
      HV_CHECK(lanes[3] == 0.0f && lanes[7] == 0.0f);
      HV_CHECK(pairCache.cell == callCache.cell);
      if (pairCache.cell && pairCache.cell == callCache.cell)
      {
        HV_CHECK(std::memcmp(&pairCache.stencil, &callCache.stencil, sizeof(pairCache.stencil)) == 0);
      }
      p = reach > 0.0f ? q : p;
    }
  }
  // Both kinds of pairs were met.
  HV_CHECK(interiorPairs > 500 && borderPairs > 500);
  return failures;
}
#endif

/// Field<T> of one type: a 3x2x2 volume whose voxels are i + 3 j + 6 k (times `scale`, plus
/// `offset`) read back by value(), sample<float> and sample<double> through dispatchField (the
/// view's type picks T); a negative offset for the signed types.
template <typename T>
int checkType(double scale, double offset)
{
  int failures = 0;
  std::vector<T> voxels(12);
  for (int n = 0; n < 12; ++n)
  {
    voxels[n] = static_cast<T>(offset + scale * n);
  }
  const hv::VolumeView view{ voxels.data(), hv::scalarTypeFor<T>(), { 3, 2, 2 } };
  const double at =
    hv::dispatchField(view, [](const auto& f) { return static_cast<double>(f.value(2, 1, 1)); });
  HV_CHECK_NEAR(at, static_cast<float>(offset + scale * 11), 0.0);
  // f = offset + scale (x + 3 y + 6 z): exact at (1.5, 0.5, 0.25) in double, within float
  // rounding in float.
  const double expected = offset + scale * (1.5 + 1.5 + 1.5);
  const double inDouble =
    hv::dispatchField(view, [](const auto& f) { return f.sample(glm::dvec3(1.5, 0.5, 0.25)); });
  HV_CHECK_NEAR(inDouble, expected, 1e-12 * std::max(std::abs(expected), 1.0));
  const double inFloat = hv::dispatchField(view,
    [](const auto& f) { return static_cast<double>(f.sample(glm::vec3(1.5f, 0.5f, 0.25f))); });
  HV_CHECK_NEAR(inFloat, expected, 1e-6 * (std::abs(offset) + 12 * scale));
  // The gradient is (1, 3, 6) scale everywhere (one-sided at the border).
  const glm::vec3 g =
    hv::dispatchField(view, [](const auto& f) { return f.gradient(glm::vec3(0.5f, 0.5f, 0.5f)); });
  HV_CHECK_NEAR(g.x, scale, 1e-6 * scale);
  HV_CHECK_NEAR(g.y, 3.0 * scale, 3e-6 * scale);
  HV_CHECK_NEAR(g.z, 6.0 * scale, 6e-6 * scale);
  return failures;
}

int checkTypes()
{
  int failures = 0;
  failures += checkType<std::uint8_t>(20.0, 10.0);
  failures += checkType<std::int8_t>(20.0, -110.0);
  failures += checkType<std::int16_t>(2000.0, -11000.0);
  failures += checkType<std::uint16_t>(5000.0, 3.0);
  failures += checkType<std::int32_t>(1.0e8, -5.5e8);
  failures += checkType<std::uint32_t>(3.0e8, 7.0);
  failures += checkType<std::int64_t>(1.0e17, -5.5e17);
  failures += checkType<std::uint64_t>(1.5e18, 11.0);
  failures += checkType<float>(0.25f, -1.5f);
  failures += checkType<double>(1e30, -5e30);

  // The reference reads a double volume in double: a step of 2^-40 above 1, which float rounds
  // away, survives sample<double>.
  std::vector<double> fine(8, 1.0);
  fine[1] = 1.0 + std::ldexp(1.0, -40);
  const hv::Field<double> fineField(
    hv::VolumeView{ fine.data(), hv::ScalarType::Float64, { 2, 2, 2 } });
  HV_CHECK(fineField.sample(glm::dvec3(1.0, 0.0, 0.0)) == fine[1]);
  HV_CHECK(fineField.sample(glm::dvec3(0.5, 0.0, 0.0)) == 1.0 + std::ldexp(1.0, -41));
  HV_CHECK(fineField.sample(glm::vec3(1.0f, 0.0f, 0.0f)) == 1.0f);

  // Beyond float's range too (the mapper refuses such data; the reference reads it).
  std::vector<double> huge(8, 1e300);
  huge[1] = -1e300;
  const hv::Field<double> hugeField(
    hv::VolumeView{ huge.data(), hv::ScalarType::Float64, { 2, 2, 2 } });
  HV_CHECK_NEAR(hugeField.sample(glm::dvec3(0.25, 0.0, 0.0)), 0.5e300, 1e285);

  // A 64-bit integer reads exactly in double up to 2^53 (float keeps 24 bits).
  std::vector<std::int64_t> big(8, 0);
  big[7] = (std::int64_t(1) << 53) - 1;
  const hv::Field<std::int64_t> bigField(
    hv::VolumeView{ big.data(), hv::ScalarType::Int64, { 2, 2, 2 } });
  HV_CHECK(bigField.sample(glm::dvec3(1.0, 1.0, 1.0)) == static_cast<double>(big[7]));

  // NaN and infinities in double data read as such (the callers treat them as empty).
  std::vector<double> special(8, 0.0);
  special[0] = std::numeric_limits<double>::quiet_NaN();
  special[7] = std::numeric_limits<double>::infinity();
  const hv::Field<double> specialField(
    hv::VolumeView{ special.data(), hv::ScalarType::Float64, { 2, 2, 2 } });
  HV_CHECK(std::isnan(specialField.sample(glm::dvec3(0.5, 0.5, 0.5))));
  HV_CHECK(std::isnan(specialField.sample(glm::vec3(0.5f, 0.5f, 0.5f))));
  HV_CHECK(!std::isfinite(specialField.sample(glm::vec3(1.0f, 1.0f, 1.0f))));
  HV_CHECK(std::isinf(specialField.value(1, 1, 1)));
  return failures;
}
}

int TestTrilinearSampling(int, char*[])
{
  int failures = 0;
  // 2x2x2 corners 0..7 as value = i + 2 j + 4 k: the field is f = x + 2y + 4z exactly.
  std::vector<std::uint8_t> cube = { 0, 1, 2, 3, 4, 5, 6, 7 };
  hv::VolumeView view{ cube.data(), hv::ScalarType::UInt8, { 2, 2, 2 } };
  hv::Field<std::uint8_t> field(view);
  HV_CHECK_NEAR(field.sample(glm::vec3{ 0.0f, 0.0f, 0.0f }), 0.0, 1e-6);
  HV_CHECK_NEAR(field.sample(glm::vec3{ 1.0f, 1.0f, 1.0f }), 7.0, 1e-6);
  HV_CHECK_NEAR(field.sample(glm::vec3{ 0.5f, 0.5f, 0.5f }), 3.5, 1e-6);
  HV_CHECK_NEAR(field.sample(glm::vec3{ 0.25f, 0.75f, 0.1f }), 0.25 + 1.5 + 0.4, 1e-6);
  // Clamped outside the grid.
  HV_CHECK_NEAR(field.sample(glm::vec3{ -1.0f, 0.0f, 0.0f }), 0.0, 1e-6);
  HV_CHECK_NEAR(field.sample(glm::vec3{ 3.0f, 1.0f, 1.0f }), 7.0, 1e-6);
  // The double-precision path gives the same field.
  HV_CHECK_NEAR(field.sample(glm::dvec3{ 0.25, 0.75, 0.1 }), 0.25 + 1.5 + 0.4, 1e-12);
  // A linear field has a constant gradient (one-sided differences at the border are exact).
  const glm::vec3 g = field.gradient({ 0.3f, 0.6f, 0.9f });
  HV_CHECK_NEAR(g.x, 1.0, 1e-6);
  HV_CHECK_NEAR(g.y, 2.0, 1e-6);
  HV_CHECK_NEAR(g.z, 4.0, 1e-6);

  // A non-linear case by hand: corners c000 = 10, c111 = 80, all others 0 (short data).
  std::vector<std::int16_t> corners(8, 0);
  corners[0] = 10;
  corners[7] = 80;
  hv::VolumeView shortView{ corners.data(), hv::ScalarType::Int16, { 2, 2, 2 } };
  hv::Field<std::int16_t> shortField(shortView);
  // f(x,y,z) = 10 (1-x)(1-y)(1-z) + 80 x y z at (0.5, 0.25, 0.75): 10*0.5*0.75*0.25 +
  // 80*0.5*0.25*0.75
  HV_CHECK_NEAR(shortField.sample(glm::vec3{ 0.5f, 0.25f, 0.75f }), 0.9375 + 7.5, 1e-5);

  // Central differences in the interior of a 4x1x1-in-x ramp of squares: f(i) = i^2.
  std::vector<float> squares;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 4; ++i)
        squares.push_back(static_cast<float>(i * i));
  hv::VolumeView floatView{ squares.data(), hv::ScalarType::Float32, { 4, 2, 2 } };
  hv::Field<float> squareField(floatView);
  // Grid gradients: i=0: 1 (one-sided), i=1: (4-0)/2 = 2, i=2: (9-1)/2 = 4, i=3: 9-4 = 5.
  HV_CHECK_NEAR(squareField.gridGradient(0, 0, 0).x, 1.0, 1e-6);
  HV_CHECK_NEAR(squareField.gridGradient(1, 0, 0).x, 2.0, 1e-6);
  HV_CHECK_NEAR(squareField.gridGradient(2, 1, 1).x, 4.0, 1e-6);
  HV_CHECK_NEAR(squareField.gridGradient(3, 0, 1).x, 5.0, 1e-6);
  // Interpolated between grid points 1 and 2 at x = 1.25: 2 + 0.25 (4 - 2) = 2.5.
  HV_CHECK_NEAR(squareField.gradient({ 1.25f, 0.5f, 0.5f }).x, 2.5, 1e-6);
  HV_CHECK_NEAR(squareField.sample(glm::vec3{ 1.5f, 0.0f, 0.0f }), 2.5, 1e-6);

  // The reference's central difference at the sample itself: (f(x+1) - f(x-1)) / 2 of the
  // trilinear field, at x = 1.5: (f(2.5) - f(0.5)) / 2 = (6.5 - 0.5) / 2 = 3.
  HV_CHECK_NEAR(squareField.centralDifference(glm::dvec3{ 1.5, 0.5, 0.5 }).x, 3.0, 1e-12);
  HV_CHECK_NEAR(squareField.centralDifference(glm::dvec3{ 1.5, 0.5, 0.5 }).y, 0.0, 1e-12);
  // Within a voxel of a face the field is continued with its last cell's slope: at x = 2.5,
  // f(3.5) = 9 + 0.5 (9 - 4) = 11.5, f(1.5) = 2.5: (11.5 - 2.5) / 2 = 4.5, the grid gradients
  // 4 and 5 interpolated (clamping f(3.5) to 9 would give 3.25); at x = 0.25, f(-0.75) =
  // 0 - 0.75 (1 - 0) = -0.75, f(1.25) = 1.75: 1.25, the grid gradients 1 and 2 interpolated.
  HV_CHECK_NEAR(squareField.centralDifference(glm::dvec3{ 2.5, 0.5, 0.5 }).x, 4.5, 1e-12);
  HV_CHECK_NEAR(squareField.centralDifference(glm::dvec3{ 2.5, 0.5, 0.5 }).x,
    squareField.gradient(glm::vec3{ 2.5f, 0.5f, 0.5f }).x, 1e-5);
  HV_CHECK_NEAR(squareField.centralDifference(glm::dvec3{ 0.25, 0.5, 0.5 }).x, 1.25, 1e-12);
  HV_CHECK_NEAR(squareField.centralDifference(glm::dvec3{ 0.25, 0.5, 0.5 }).x,
    squareField.gradient(glm::vec3{ 0.25f, 0.5f, 0.5f }).x, 1e-5);

  // unsigned short dispatch reads the right type.
  std::vector<std::uint16_t> wide(8, 60000);
  hv::VolumeView wideView{ wide.data(), hv::ScalarType::UInt16, { 2, 2, 2 } };
  const float wideValue = hv::dispatchField(wideView,
    [](const auto& f) {
      return f.sample(glm::vec3{ 0.5f, 0.5f, 0.5f });
    });
  HV_CHECK_NEAR(wideValue, 60000.0, 1e-2);

  failures += checkTypes();
  failures += checkFastGradient<std::uint8_t>(255.0);
  failures += checkFastGradient<std::int8_t>(127.0);
  failures += checkFastGradient<std::int32_t>(2.0e9);
  failures += checkFastGradient<std::uint32_t>(4.0e9);
  failures += checkFastGradient<std::int64_t>(9.0e18);
  failures += checkFastGradient<std::uint64_t>(1.8e19);
  failures += checkFastGradient<double>(1e30);
  failures += checkFastGradient<std::int16_t>(32767.0);
  failures += checkFastGradient<std::uint16_t>(65535.0);
  failures += checkFastGradient<float>(1e30);
#if HV_VOLUME_AVX2
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))
  {
    failures += checkGradientPairAvx2<std::uint8_t>(255.0);
    failures += checkGradientPairAvx2<std::int16_t>(32767.0);
    failures += checkGradientPairAvx2<std::uint16_t>(65535.0);
    failures += checkGradientPairAvx2<float>(1e30);
    failures += checkGradientPairAvx2<double>(1e30);
  }
#endif
  return failures == 0 ? 0 : 1;
}
