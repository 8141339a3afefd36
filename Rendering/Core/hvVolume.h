// Voxel storage views, trilinear sampling and on-the-fly gradients (paper section 3.2).
#ifndef hvVolume_h
#define hvVolume_h

#include "hvInline.h"
#include "hvRenderingCoreModule.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

// SSE2 (every x86-64 CPU) for the ray caster's float sampling and gradients; HV_VOLUME_SCALAR=1
// selects the portable code that other CPUs run (the tests build both).
#if !defined(HV_VOLUME_SCALAR) && (defined(__SSE2__) || defined(_M_X64))
#define HV_VOLUME_SSE2 1
#include <emmintrin.h>
#else
#define HV_VOLUME_SSE2 0
#endif
// The x86-64-v3 kernel's gradient pair (hvInline.h: HV_AVX2).
#if HV_VOLUME_SSE2 && HV_AVX2
#define HV_VOLUME_AVX2 1
#include <immintrin.h>
#else
#define HV_VOLUME_AVX2 0
#endif

namespace hv
{
#if HV_VOLUME_SSE2
namespace simd
{
// (HV_ALWAYS_INLINE, hvInline.h: each ray-casting kernel reads voxels with its own instructions,
// not through an out-of-line call, once per sample and per gradient stencil.)
/// Four voxels (p[0], p[1], q[0], q[1]) as floats: the conversion is exact for every type, as
/// static_cast<float> is.
HV_ALWAYS_INLINE inline __m128 pairs(const std::uint8_t* p, const std::uint8_t* q)
{
  std::uint16_t a;
  std::uint16_t b;
  std::memcpy(&a, p, 2);
  std::memcpy(&b, q, 2);
  const __m128i zero = _mm_setzero_si128();
  const __m128i v = _mm_cvtsi32_si128(static_cast<int>(a | (static_cast<std::uint32_t>(b) << 16)));
  return _mm_cvtepi32_ps(_mm_unpacklo_epi16(_mm_unpacklo_epi8(v, zero), zero));
}
HV_ALWAYS_INLINE inline __m128 pairs(const std::int16_t* p, const std::int16_t* q)
{
  std::int32_t a;
  std::int32_t b;
  std::memcpy(&a, p, 4);
  std::memcpy(&b, q, 4);
  const __m128i v = _mm_unpacklo_epi32(_mm_cvtsi32_si128(a), _mm_cvtsi32_si128(b));
  return _mm_cvtepi32_ps(_mm_srai_epi32(_mm_unpacklo_epi16(v, v), 16));
}
HV_ALWAYS_INLINE inline __m128 pairs(const std::uint16_t* p, const std::uint16_t* q)
{
  std::int32_t a;
  std::int32_t b;
  std::memcpy(&a, p, 4);
  std::memcpy(&b, q, 4);
  const __m128i v = _mm_unpacklo_epi32(_mm_cvtsi32_si128(a), _mm_cvtsi32_si128(b));
  return _mm_cvtepi32_ps(_mm_unpacklo_epi16(v, _mm_setzero_si128()));
}
HV_ALWAYS_INLINE inline __m128 pairs(const float* p, const float* q)
{
  double a;
  double b;
  std::memcpy(&a, p, 8);
  std::memcpy(&b, q, 8);
  return _mm_castpd_ps(_mm_unpacklo_pd(_mm_set_sd(a), _mm_set_sd(b)));
}

/// Four consecutive voxels p[0..3] as floats.
HV_ALWAYS_INLINE inline __m128 row(const std::uint8_t* p)
{
  std::int32_t a;
  std::memcpy(&a, p, 4);
  const __m128i zero = _mm_setzero_si128();
  const __m128i v = _mm_cvtsi32_si128(a);
  return _mm_cvtepi32_ps(_mm_unpacklo_epi16(_mm_unpacklo_epi8(v, zero), zero));
}
HV_ALWAYS_INLINE inline __m128 row(const std::int16_t* p)
{
  const __m128i v = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(p));
  return _mm_cvtepi32_ps(_mm_srai_epi32(_mm_unpacklo_epi16(v, v), 16));
}
HV_ALWAYS_INLINE inline __m128 row(const std::uint16_t* p)
{
  const __m128i v = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(p));
  return _mm_cvtepi32_ps(_mm_unpacklo_epi16(v, _mm_setzero_si128()));
}
HV_ALWAYS_INLINE inline __m128 row(const float* p)
{
  return _mm_loadu_ps(p);
}

// The other types: each voxel converted as static_cast<float> converts it (round to nearest, as
// the portable code), so that sampling gives the portable formula's bits for every type.
HV_ALWAYS_INLINE inline __m128 pairs(const std::int8_t* p, const std::int8_t* q)
{
  std::uint16_t a;
  std::uint16_t b;
  std::memcpy(&a, p, 2);
  std::memcpy(&b, q, 2);
  const __m128i v = _mm_cvtsi32_si128(static_cast<int>(a | (static_cast<std::uint32_t>(b) << 16)));
  // Each byte to the top of its 32-bit lane, then an arithmetic shift back: sign extension.
  const __m128i words = _mm_unpacklo_epi8(v, v);
  return _mm_cvtepi32_ps(_mm_srai_epi32(_mm_unpacklo_epi16(words, words), 24));
}
HV_ALWAYS_INLINE inline __m128 row(const std::int8_t* p)
{
  std::int32_t a;
  std::memcpy(&a, p, 4);
  const __m128i v = _mm_cvtsi32_si128(a);
  const __m128i words = _mm_unpacklo_epi8(v, v);
  return _mm_cvtepi32_ps(_mm_srai_epi32(_mm_unpacklo_epi16(words, words), 24));
}
HV_ALWAYS_INLINE inline __m128 pairs(const std::int32_t* p, const std::int32_t* q)
{
  const __m128i a = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(p));
  const __m128i b = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(q));
  return _mm_cvtepi32_ps(_mm_unpacklo_epi64(a, b));
}
HV_ALWAYS_INLINE inline __m128 row(const std::int32_t* p)
{
  return _mm_cvtepi32_ps(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)));
}
HV_ALWAYS_INLINE inline __m128 pairs(const double* p, const double* q)
{
  return _mm_movelh_ps(_mm_cvtpd_ps(_mm_loadu_pd(p)), _mm_cvtpd_ps(_mm_loadu_pd(q)));
}
HV_ALWAYS_INLINE inline __m128 row(const double* p)
{
  return _mm_movelh_ps(_mm_cvtpd_ps(_mm_loadu_pd(p)), _mm_cvtpd_ps(_mm_loadu_pd(p + 2)));
}
/// unsigned int and the 64-bit integers: converted one by one (SSE2 has no such conversion).
template <typename T>
HV_ALWAYS_INLINE inline __m128 pairs(const T* p, const T* q)
{
  return _mm_set_ps(static_cast<float>(q[1]), static_cast<float>(q[0]), static_cast<float>(p[1]),
    static_cast<float>(p[0]));
}
template <typename T>
HV_ALWAYS_INLINE inline __m128 row(const T* p)
{
  return _mm_set_ps(static_cast<float>(p[3]), static_cast<float>(p[2]), static_cast<float>(p[1]),
    static_cast<float>(p[0]));
}

template <int Lane>
__m128 broadcast(__m128 v)
{
  return _mm_shuffle_ps(v, v, _MM_SHUFFLE(Lane, Lane, Lane, Lane));
}

/// a + t (b - a), lane by lane: the scalar lerp's operations in the same order (same bits).
inline __m128 lerp(__m128 a, __m128 b, __m128 t)
{
  return _mm_add_ps(a, _mm_mul_ps(t, _mm_sub_ps(b, a)));
}
}
#endif

/**
 * Scalar types the ray caster reads directly, without a converted copy: every numeric type of a
 * vtkImageData. The ray caster reads each voxel as a float (static_cast<float>): exact for the
 * 8- and 16-bit types and for integers up to 2^24 in magnitude; larger 32- and 64-bit integers
 * and doubles keep float's 24 significant bits (a relative rounding of at most 6e-8 of the
 * value). Doubles beyond float's range would read as infinite: the mapper refuses such data.
 * The reference integrator reads every type in double (64-bit integers beyond 2^53 rounded).
 */
enum class ScalarType
{
  UInt8,
  Int16,
  UInt16,
  Float32,
  Int8,
  Int32,
  UInt32,
  Int64,
  UInt64,
  Float64
};

/// The ScalarType of C++ type T (the fixed-width integers, float and double).
template <typename T>
constexpr ScalarType scalarTypeFor()
{
  static_assert(std::is_arithmetic<T>::value, "a numeric type");
  if constexpr (std::is_floating_point<T>::value)
  {
    static_assert(sizeof(T) == 4 || sizeof(T) == 8, "float or double");
    return sizeof(T) == 4 ? ScalarType::Float32 : ScalarType::Float64;
  }
  else if constexpr (sizeof(T) == 1)
  {
    return std::is_signed<T>::value ? ScalarType::Int8 : ScalarType::UInt8;
  }
  else if constexpr (sizeof(T) == 2)
  {
    return std::is_signed<T>::value ? ScalarType::Int16 : ScalarType::UInt16;
  }
  else if constexpr (sizeof(T) == 4)
  {
    return std::is_signed<T>::value ? ScalarType::Int32 : ScalarType::UInt32;
  }
  else
  {
    static_assert(sizeof(T) == 8, "at most 64 bits");
    return std::is_signed<T>::value ? ScalarType::Int64 : ScalarType::UInt64;
  }
}

/// Whether values of `type` may be NaN or infinite (the floating-point types).
inline bool isFloatingPoint(ScalarType type)
{
  return type == ScalarType::Float32 || type == ScalarType::Float64;
}

/// Bytes per voxel of `type`.
inline std::size_t scalarSize(ScalarType type)
{
  switch (type)
  {
    case ScalarType::UInt8:
    case ScalarType::Int8:
      return 1;
    case ScalarType::Int16:
    case ScalarType::UInt16:
      return 2;
    case ScalarType::Float32:
    case ScalarType::Int32:
    case ScalarType::UInt32:
      return 4;
    default:
      return 8;
  }
}

/// A non-owning view of a one-component scalar volume, x fastest in memory. Every axis must
/// have at least two samples.
struct VolumeView
{
  const void* data = nullptr;
  ScalarType type = ScalarType::UInt8;
  glm::ivec3 dims{ 0 };
  /// Index units by which the volume's box reaches beyond its outermost samples on every side;
  /// the field there is that of the nearest point of the samples' box (Field clamps). 0: the box
  /// is [0, dims - 1] (point data); 0.5 for cell data, whose samples sit at the cell centres and
  /// whose box is the image's point bounds, [-1/2, dims - 1/2].
  double boxMargin = 0.0;

  glm::dvec3 boxLow() const { return glm::dvec3(-this->boxMargin); }
  glm::dvec3 boxHigh() const { return glm::dvec3(this->dims - 1) + this->boxMargin; }
};

/// The points e + t d of a ray in double precision, rounded to float where they are sampled:
/// at(t) is glm::vec3(e + t * d), and atSse2(t) the same three floats in lanes 0-2 (lane 3 zero).
struct RayPoints
{
  glm::dvec3 entry{ 0.0 };
  glm::dvec3 delta{ 0.0 };

  RayPoints() = default;
  RayPoints(const glm::dvec3& e, const glm::dvec3& d)
    : entry(e)
    , delta(d)
  {
#if HV_VOLUME_SSE2
    this->EntryXY = _mm_set_pd(e.y, e.x);
    this->DeltaXY = _mm_set_pd(d.y, d.x);
    for (int a = 0; a < 3; ++a)
    {
      this->Entry[a] = _mm_set1_pd(e[a]);
      this->Delta[a] = _mm_set1_pd(d[a]);
    }
#endif
  }

  glm::vec3 at(double t) const { return glm::vec3(this->entry + t * this->delta); }

#if HV_VOLUME_SSE2
  /// The same operations as at(t) lane by lane (x and y packed, z alone): the same bits.
  __m128 atSse2(double t) const
  {
    const __m128d xy = _mm_add_pd(this->EntryXY, _mm_mul_pd(_mm_set1_pd(t), this->DeltaXY));
    const __m128d z = _mm_set_sd(this->entry.z + t * this->delta.z);
    return _mm_movelh_ps(_mm_cvtpd_ps(xy), _mm_cvtsd_ss(_mm_setzero_ps(), z));
  }

  /// Axis a of the points at t (two lanes) and u (two lanes): the four coordinates as floats.
  __m128 axisSse2(int a, __m128d t, __m128d u) const
  {
    return _mm_movelh_ps(
      _mm_cvtpd_ps(_mm_add_pd(this->Entry[a], _mm_mul_pd(t, this->Delta[a]))),
      _mm_cvtpd_ps(_mm_add_pd(this->Entry[a], _mm_mul_pd(u, this->Delta[a]))));
  }

private:
  __m128d EntryXY = _mm_setzero_pd();
  __m128d DeltaXY = _mm_setzero_pd();
  __m128d Entry[3] = { _mm_setzero_pd(), _mm_setzero_pd(), _mm_setzero_pd() }; ///< per axis, twice
  __m128d Delta[3] = { _mm_setzero_pd(), _mm_setzero_pd(), _mm_setzero_pd() };
#endif
};

/**
 * A scalar field over a voxel grid, sampled in index space (voxel (i,j,k) at (i,j,k)). Values are
 * trilinearly interpolated; gradients are central differences at the eight grid points around the
 * sample (one-sided at the border), trilinearly interpolated: no gradient volume is stored.
 */
template <typename T>
class Field
{
public:
  explicit Field(const VolumeView& view)
    : Values(static_cast<const T*>(view.data))
    , Dims(view.dims)
    , StrideY(static_cast<std::ptrdiff_t>(view.dims.x))
    , StrideZ(static_cast<std::ptrdiff_t>(view.dims.x) * view.dims.y)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      this->LastF[axis] = static_cast<float>(view.dims[axis] - 1);
      this->LastCellF[axis] = static_cast<float>(view.dims[axis] - 2);
#if HV_VOLUME_SSE2
      this->LastV[axis] = _mm_set1_ps(this->LastF[axis]);
      this->LastCellV[axis] = _mm_set1_ps(this->LastCellF[axis]);
#endif
    }
  }

  const glm::ivec3& dims() const { return this->Dims; }

  float value(int i, int j, int k) const
  {
    return static_cast<float>(this->Values[i + j * this->StrideY + k * this->StrideZ]);
  }

  /// Trilinear interpolation at index-space position p (clamped into the grid), in the precision
  /// of p: float for the ray caster, double for the reference integrator.
  template <typename Real>
  Real sample(const glm::vec<3, Real>& p) const
  {
#if HV_VOLUME_SSE2
    if constexpr (std::is_same<Real, float>::value)
    {
      return this->sampleSse2(p);
    }
#endif
    int cell[3];
    Real w[3];
    this->locate(p, cell, w);
    const T* c = this->Values + cell[0] + cell[1] * this->StrideY + cell[2] * this->StrideZ;
    const std::ptrdiff_t sy = this->StrideY;
    const std::ptrdiff_t sz = this->StrideZ;
    const Real x00 = lerp<Real>(c[0], c[1], w[0]);
    const Real x10 = lerp<Real>(c[sy], c[sy + 1], w[0]);
    const Real x01 = lerp<Real>(c[sz], c[sz + 1], w[0]);
    const Real x11 = lerp<Real>(c[sy + sz], c[sy + sz + 1], w[0]);
    return lerp<Real>(lerp<Real>(x00, x10, w[1]), lerp<Real>(x01, x11, w[1]), w[2]);
  }

  /// sample(points.at(t)), bit for bit: the point of a ray at parameter t, converted to float
  /// and sampled, without leaving SSE registers on the way.
  HV_ALWAYS_INLINE float sampleAlong(const RayPoints& points, double t) const
  {
#if HV_VOLUME_SSE2
    return this->sampleSse2(points.atSse2(t));
#else
    return this->sample(points.at(t));
#endif
  }

  /// sampleAlong(points, ((first + k) + 0.5) + shift) for k = 0..3, bit for bit: four samples
  /// of a ray's lattice (`first` a whole number) at once. With SSE2 the positions, cells, weights
  /// and interpolations of the four share registers, one lane each; every lane does the scalar
  /// code's operations in its order.
  HV_ALWAYS_INLINE void sampleLattice4(
    const RayPoints& points, double first, double shift, float out[4]) const
  {
#if HV_VOLUME_SSE2
    if (this->StrideZ > static_cast<std::ptrdiff_t>(0xffffffffLL))
    {
      // Strides beyond 32 bits (a slice of more than 2^32 voxels): one sample at a time.
      for (int k = 0; k < 4; ++k)
      {
        out[k] = this->sampleAlong(points, ((first + k) + 0.5) + shift);
      }
      return;
    }
    const __m128d half = _mm_set1_pd(0.5);
    const __m128d phase = _mm_set1_pd(shift);
    const __m128d base = _mm_set1_pd(first);
    const __m128d t01 =
      _mm_add_pd(_mm_add_pd(_mm_add_pd(base, _mm_set_pd(1.0, 0.0)), half), phase);
    const __m128d t23 =
      _mm_add_pd(_mm_add_pd(_mm_add_pd(base, _mm_set_pd(3.0, 2.0)), half), phase);
    // locateSse2 per axis, lanes = the four samples.
    __m128 w[3];
    __m128i cell[3];
    for (int a = 0; a < 3; ++a)
    {
      const __m128 x = _mm_min_ps(
        this->LastV[a], _mm_max_ps(_mm_setzero_ps(), points.axisSse2(a, t01, t23)));
      cell[a] = _mm_cvttps_epi32(_mm_min_ps(this->LastCellV[a], x));
      w[a] = _mm_sub_ps(x, _mm_cvtepi32_ps(cell[a]));
    }
    // The cells' first voxels, i + j sy + k sz, in 64 bits (cells >= 0, strides < 2^32): lanes
    // 0 and 2, then 1 and 3, of the cells' 32-bit lanes.
    const __m128i sy2 = _mm_set1_epi64x(static_cast<long long>(this->StrideY));
    const __m128i sz2 = _mm_set1_epi64x(static_cast<long long>(this->StrideZ));
    const __m128i low32 = _mm_set1_epi64x(0xffffffffLL);
    auto offsets = [&](__m128i i, __m128i j, __m128i k)
    {
      return _mm_add_epi64(_mm_and_si128(i, low32),
        _mm_add_epi64(_mm_mul_epu32(j, sy2), _mm_mul_epu32(k, sz2)));
    };
    alignas(16) std::int64_t offset[4];
    const __m128i even = offsets(cell[0], cell[1], cell[2]); // samples 0, 2
    const __m128i odd = offsets(_mm_srli_epi64(cell[0], 32), _mm_srli_epi64(cell[1], 32),
      _mm_srli_epi64(cell[2], 32)); // samples 1, 3
    _mm_store_si128(reinterpret_cast<__m128i*>(offset), _mm_unpacklo_epi64(even, odd));
    _mm_store_si128(reinterpret_cast<__m128i*>(offset + 2), _mm_unpackhi_epi64(even, odd));
    const std::ptrdiff_t sy = this->StrideY;
    const std::ptrdiff_t sz = this->StrideZ;
    // Each sample's eight corners as sampleSse2 reads them: z0 = c000 c100 c010 c110 and
    // z1 = c001 c101 c011 c111; then transposed, so that each vector holds one corner of the four.
    __m128 z0[4];
    __m128 z1[4];
    for (int k = 0; k < 4; ++k)
    {
      const T* c = this->Values + offset[k];
      z0[k] = simd::pairs(c, c + sy);
      z1[k] = simd::pairs(c + sz, c + sy + sz);
    }
    _MM_TRANSPOSE4_PS(z0[0], z0[1], z0[2], z0[3]); // c000, c100, c010, c110 of the four
    _MM_TRANSPOSE4_PS(z1[0], z1[1], z1[2], z1[3]); // c001, c101, c011, c111
    const __m128 x00 = simd::lerp(z0[0], z0[1], w[0]);
    const __m128 x10 = simd::lerp(z0[2], z0[3], w[0]);
    const __m128 x01 = simd::lerp(z1[0], z1[1], w[0]);
    const __m128 x11 = simd::lerp(z1[2], z1[3], w[0]);
    const __m128 y0 = simd::lerp(x00, x10, w[1]);
    const __m128 y1 = simd::lerp(x01, x11, w[1]);
    _mm_storeu_ps(out, simd::lerp(y0, y1, w[2]));
#else
    for (int k = 0; k < 4; ++k)
    {
      out[k] = this->sampleAlong(points, ((first + k) + 0.5) + shift);
    }
#endif
  }

  /// Index-space gradient (scalar units per voxel) at p: central differences at the grid points,
  /// interpolated trilinearly (paper section 3.2). Equal to interpolatedGridGradient(p) within
  /// float rounding: in a cell whose 4x4x4 neighbourhood lies inside the grid, it reads the 32
  /// distinct voxels of the eight central differences once (instead of 48 reads and 24 divisions)
  /// and interpolates them axis by axis; at the border it is interpolatedGridGradient itself.
  HV_ALWAYS_INLINE glm::vec3 gradient(const glm::vec3& p) const
  {
#if HV_VOLUME_SSE2
    return this->gradientSse2(p);
#else
    return this->gradientScalar(p);
#endif
  }

  /// What gradient(p, cache) keeps of the last interior cell it read (its first voxel and the
  /// differences of its 4x4x4 neighbourhood); empty without SSE2. Defined below.
  struct GradientCache;

  /// gradient(p), bit for bit, keeping the differences of p's cell in `cache`: points of one
  /// cell in a row (a ray's shading points, the sub-steps of a refined step) read and difference
  /// its 32 voxels once. A cache belongs to one Field.
  HV_ALWAYS_INLINE glm::vec3 gradient(const glm::vec3& p, GradientCache& cache) const
  {
#if HV_VOLUME_SSE2
    int cell[4];
    __m128 w;
    const T* c = this->locateSse2(p, cell, w);
    if (c != cache.cell)
    {
      if (!this->interior(cell))
      {
        return this->gradientInCell(c, cell, w);
      }
      cache.stencil = this->stencilSse2(c);
      cache.cell = c;
    }
    return weighStencil(cache.stencil, w);
#else
    static_cast<void>(cache);
    return this->gradientScalar(p);
#endif
  }

  /// gradient(p) and gradient(q), bit for bit as two calls (two points of one cell, such as a
  /// step's two shading points, share the voxel reads).
  void gradientPair(const glm::vec3& p, const glm::vec3& q, glm::vec3& gp, glm::vec3& gq) const
  {
    GradientCache cache;
    gp = this->gradient(p, cache);
    gq = this->gradient(q, cache);
  }

#if HV_VOLUME_AVX2
  /// gradient(p, cache) and gradient(q, cache) as two calls give them, in lanes 0-2 and 4-6 of
  /// the result (lanes 3 and 7 zero), and `cache` as the two calls leave it; for the x86-64-v3
  /// kernel (callers compiled for AVX2 and FMA only). Where both cells are interior, each
  /// point's stencil (the cached one, or its own) is weighed in one 128-bit half with
  /// weighStencil's operations, its lines' two products summed by an explicit FMA: within float
  /// rounding of the two calls, and the same operations for every T. Elsewhere it is the two
  /// calls.
  HV_ALWAYS_INLINE HV_TARGET_AVX2 __m256 gradientPairAvx2(
    const glm::vec3& p, const glm::vec3& q, GradientCache& cache) const
  {
    int cellP[4];
    int cellQ[4];
    __m128 wp;
    __m128 wq;
    const T* cp = this->locateSse2(p, cellP, wp);
    const T* cq = this->locateSse2(q, cellQ, wq);
    // (A cached cell is interior: only those are cached.)
    if (!((cp == cache.cell || this->interior(cellP)) && (cq == cache.cell || this->interior(cellQ))))
    {
      const glm::vec3 gp = this->gradient(p, cache);
      const glm::vec3 gq = this->gradient(q, cache);
      return _mm256_set_ps(0.0f, gq.z, gq.y, gq.x, 0.0f, gp.z, gp.y, gp.x);
    }
    if (cp != cache.cell)
    {
      cache.stencil = this->stencilSse2(cp);
      cache.cell = cp;
    }
    const Stencil sp = cache.stencil;
    if (cq != cache.cell)
    {
      cache.stencil = this->stencilSse2(cq);
      cache.cell = cq;
    }
    const Stencil& sq = cache.stencil;
    const __m256 w = _mm256_set_m128(wq, wp);
    const __m256 u = _mm256_sub_ps(_mm256_set1_ps(1.0f), w);
    const __m256 gx = weighLinesAvx2(_mm256_set_m128(sq.x0, sp.x0), _mm256_set_m128(sq.x1, sp.x1),
      _mm256_permute_ps(u, _MM_SHUFFLE(0, 0, 0, 0)), _mm256_permute_ps(w, _MM_SHUFFLE(0, 0, 0, 0)));
    const __m256 gy = weighLinesAvx2(_mm256_set_m128(sq.y0, sp.y0), _mm256_set_m128(sq.y1, sp.y1),
      _mm256_permute_ps(u, _MM_SHUFFLE(1, 1, 1, 1)), _mm256_permute_ps(w, _MM_SHUFFLE(1, 1, 1, 1)));
    const __m256 gz = weighLinesAvx2(_mm256_set_m128(sq.z0, sp.z0), _mm256_set_m128(sq.z1, sp.z1),
      _mm256_permute_ps(u, _MM_SHUFFLE(2, 2, 2, 2)), _mm256_permute_ps(w, _MM_SHUFFLE(2, 2, 2, 2)));
    // weighStencil's bilinear weights and horizontal sums, in each half.
    const __m256 uw = _mm256_unpacklo_ps(u, w);                              // u0 w0 u1 w1
    const __m256 xPair = _mm256_permute_ps(uw, _MM_SHUFFLE(1, 0, 1, 0));   // u0 w0 u0 w0
    const __m256 yPair = _mm256_permute_ps(uw, _MM_SHUFFLE(3, 2, 3, 2));   // u1 w1 u1 w1
    const __m256 ySpread = _mm256_shuffle_ps(u, w, _MM_SHUFFLE(1, 1, 1, 1)); // u1 u1 w1 w1
    const __m256 zSpread = _mm256_shuffle_ps(u, w, _MM_SHUFFLE(2, 2, 2, 2)); // u2 u2 w2 w2
    const __m256 a = _mm256_mul_ps(gx, _mm256_mul_ps(yPair, zSpread));
    const __m256 b = _mm256_mul_ps(gy, _mm256_mul_ps(xPair, zSpread));
    const __m256 d = _mm256_mul_ps(gz, _mm256_mul_ps(xPair, ySpread));
    const __m256 zero = _mm256_setzero_ps();
    const __m256 ab = _mm256_add_ps(_mm256_unpacklo_ps(a, b), _mm256_unpackhi_ps(a, b));
    const __m256 dz = _mm256_add_ps(_mm256_unpacklo_ps(d, zero), _mm256_unpackhi_ps(d, zero));
    // movelh(ab, dz) + movehl(dz, ab) in each half: (gx, gy, gz, 0).
    return _mm256_mul_ps(_mm256_set1_ps(0.5f),
      _mm256_add_ps(_mm256_shuffle_ps(ab, dz, _MM_SHUFFLE(1, 0, 1, 0)),
        _mm256_shuffle_ps(ab, dz, _MM_SHUFFLE(3, 2, 3, 2))));
  }
#endif

  /// The definition of gradient(p): the eight grid points' central differences (gridGradient),
  /// weighted trilinearly. Used at the border, and by the tests as the reference of gradient().
  glm::vec3 interpolatedGridGradient(const glm::vec3& p) const
  {
    int cell[3];
    float w[3];
    this->locate(p, cell, w);
    return this->interpolatedGridGradient(cell, w);
  }

  /// Index-space gradient of the trilinear field by central differences of one voxel at p itself
  /// (the optical model's reference gradient), in double precision. Within a voxel of a face the
  /// differences read the field continued linearly past the face (the slope of its last cell
  /// along that axis), so that a face keeps the field's own slope: clamping the field there
  /// instead would halve the gradient's component across the face and tilt the normals of cut
  /// surfaces towards it. (Inside, this equals the grid points' central differences
  /// interpolated; at a face, their one-sided differences.)
  glm::dvec3 centralDifference(const glm::dvec3& p) const
  {
    glm::dvec3 g(0.0);
    for (int axis = 0; axis < 3; ++axis)
    {
      const double last = static_cast<double>(this->Dims[axis] - 1);
      if (last < 1.0)
      {
        continue; // one grid plane: no slope along this axis
      }
      // The field at coordinate x along `axis` (p's other coordinates), continued linearly.
      auto continued = [&](double x)
      {
        glm::dvec3 q = p;
        const double face = x > last ? last : x < 0.0 ? 0.0 : x;
        q[axis] = face;
        const double value = this->sample(q);
        if (face == x)
        {
          return value;
        }
        // Outwards, the field changes by (its value at the face - at the grid plane inside)
        // per voxel.
        q[axis] = face == last ? last - 1.0 : 1.0;
        return value + std::abs(x - face) * (value - this->sample(q));
      };
      g[axis] = 0.5 * (continued(p[axis] + 1.0) - continued(p[axis] - 1.0));
    }
    return g;
  }

  /// Central-difference gradient at grid point (i, j, k), one-sided at the border.
  glm::vec3 gridGradient(int i, int j, int k) const
  {
    glm::vec3 g;
    const int index[3] = { i, j, k };
    for (int axis = 0; axis < 3; ++axis)
    {
      int lo[3] = { i, j, k };
      int hi[3] = { i, j, k };
      lo[axis] = std::max(index[axis] - 1, 0);
      hi[axis] = std::min(index[axis] + 1, this->Dims[axis] - 1);
      g[axis] = (this->value(hi[0], hi[1], hi[2]) - this->value(lo[0], lo[1], lo[2])) /
        static_cast<float>(hi[axis] - lo[axis]);
    }
    return g;
  }

private:
  /// True where the cell's 4x4x4 neighbourhood (the voxels of its corners' central differences)
  /// lies inside the grid.
  HV_ALWAYS_INLINE bool interior(const int cell[3]) const
  {
    return cell[0] >= 1 && cell[0] + 2 < this->Dims[0] && cell[1] >= 1 &&
      cell[1] + 2 < this->Dims[1] && cell[2] >= 1 && cell[2] + 2 < this->Dims[2];
  }

  /// gradient() without SIMD: the 32 voxels read once each, interpolated axis by axis.
  glm::vec3 gradientScalar(const glm::vec3& p) const
  {
    int cell[3];
    float w[3];
    this->locate(p, cell, w);
    if (!this->interior(cell))
    {
      return this->interpolatedGridGradient(cell, w);
    }
    const std::ptrdiff_t sy = this->StrideY;
    const std::ptrdiff_t sz = this->StrideZ;
    const T* c = this->Values + cell[0] + cell[1] * sy + cell[2] * sz;
    // The cell's corners v[a][b][c] (offsets a + b sy + c sz), read once.
    const float v000 = static_cast<float>(c[0]);
    const float v100 = static_cast<float>(c[1]);
    const float v010 = static_cast<float>(c[sy]);
    const float v110 = static_cast<float>(c[sy + 1]);
    const float v001 = static_cast<float>(c[sz]);
    const float v101 = static_cast<float>(c[sz + 1]);
    const float v011 = static_cast<float>(c[sy + sz]);
    const float v111 = static_cast<float>(c[sy + sz + 1]);
    // Along one axis, a line of four voxels lo, v0, v1, hi: the central differences (times 2)
    // at its two corners, weighted by 1 - t and t. Weighted sums rather than a + t (b - a): no
    // difference of two differences, which could overflow where the differences do not.
    auto line = [](float lo, float v0, float v1, float hi, float u, float t)
    { return u * (v1 - lo) + t * (hi - v0); };
    auto bilerp = [](float f00, float f10, float f01, float f11, float us, float s, float ut,
                    float t) { return ut * (us * f00 + s * f10) + t * (us * f01 + s * f11); };
    const float u[3] = { 1.0f - w[0], 1.0f - w[1], 1.0f - w[2] };
    auto at = [c](std::ptrdiff_t offset) { return static_cast<float>(c[offset]); };
    // x: the four lines (b, c), interpolated in y and z.
    const float gx = bilerp(line(at(-1), v000, v100, at(2), u[0], w[0]),
      line(at(sy - 1), v010, v110, at(sy + 2), u[0], w[0]),
      line(at(sz - 1), v001, v101, at(sz + 2), u[0], w[0]),
      line(at(sy + sz - 1), v011, v111, at(sy + sz + 2), u[0], w[0]), u[1], w[1], u[2], w[2]);
    // y: the four lines (a, c), interpolated in x and z.
    const float gy = bilerp(line(at(-sy), v000, v010, at(2 * sy), u[1], w[1]),
      line(at(1 - sy), v100, v110, at(1 + 2 * sy), u[1], w[1]),
      line(at(sz - sy), v001, v011, at(sz + 2 * sy), u[1], w[1]),
      line(at(1 + sz - sy), v101, v111, at(1 + sz + 2 * sy), u[1], w[1]), u[0], w[0], u[2], w[2]);
    // z: the four lines (a, b), interpolated in x and y.
    const float gz = bilerp(line(at(-sz), v000, v001, at(2 * sz), u[2], w[2]),
      line(at(1 - sz), v100, v101, at(1 + 2 * sz), u[2], w[2]),
      line(at(sy - sz), v010, v011, at(sy + 2 * sz), u[2], w[2]),
      line(at(1 + sy - sz), v110, v111, at(1 + sy + 2 * sz), u[2], w[2]), u[0], w[0], u[1], w[1]);
    return 0.5f * glm::vec3(gx, gy, gz);
  }

  HV_NOINLINE glm::vec3 interpolatedGridGradient(const int cell[3], const float w[3]) const
  {
    glm::vec3 result(0.0f);
    for (int c = 0; c < 2; ++c)
    {
      const float wz = c ? w[2] : 1.0f - w[2];
      for (int b = 0; b < 2; ++b)
      {
        const float wy = b ? w[1] : 1.0f - w[1];
        for (int a = 0; a < 2; ++a)
        {
          const float weight = (a ? w[0] : 1.0f - w[0]) * wy * wz;
          result += weight * this->gridGradient(cell[0] + a, cell[1] + b, cell[2] + c);
        }
      }
    }
    return result;
  }

  template <typename Real>
  static Real lerp(Real a, Real b, Real t)
  {
    return a + t * (b - a);
  }

  template <typename Real>
  void locate(const glm::vec<3, Real>& p, int cell[3], Real w[3]) const
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      const Real last = static_cast<Real>(this->Dims[axis] - 1);
      const Real x = std::min(std::max(p[axis], Real(0)), last);
      cell[axis] = std::min(static_cast<int>(x), this->Dims[axis] - 2);
      w[axis] = x - static_cast<Real>(cell[axis]);
    }
  }

#if HV_VOLUME_SSE2
  /// locate() for float, three axes at once, with the same results: x = min(max(p, 0), last),
  /// cell = min(int(x), dims - 2) (as int(min(x, dims - 2)), equal for x >= 0), w = x - cell.
  /// Returns the cell's first voxel; cell and w are written, w as (w0, w1, w2, 0).
  HV_ALWAYS_INLINE const T* locateSse2(const glm::vec3& p, int cell[4], __m128& w) const
  {
    return this->locateSse2(_mm_set_ps(0.0f, p.z, p.y, p.x), cell, w);
  }

  /// locateSse2 of the point (x, y, z, 0) in the lanes of p.
  HV_ALWAYS_INLINE const T* locateSse2(__m128 p, int cell[4], __m128& w) const
  {
    const __m128 last = _mm_loadu_ps(this->LastF);
    const __m128 lastCell = _mm_loadu_ps(this->LastCellF);
    // _mm_max_ps(a, b) is (a > b ? a : b) and _mm_min_ps(a, b) (a < b ? a : b): with these
    // operand orders, std::max(p, 0) and std::min(x, last) exactly.
    const __m128 x = _mm_min_ps(last, _mm_max_ps(_mm_setzero_ps(), p));
    const __m128i c = _mm_cvttps_epi32(_mm_min_ps(lastCell, x));
    w = _mm_sub_ps(x, _mm_cvtepi32_ps(c));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(cell), c);
    return this->Values + cell[0] + cell[1] * this->StrideY + cell[2] * this->StrideZ;
  }

  /// sample<float> with SSE2: the same operations in the same order, so the same bits.
  HV_ALWAYS_INLINE float sampleSse2(const glm::vec3& p) const
  {
    return this->sampleSse2(_mm_set_ps(0.0f, p.z, p.y, p.x));
  }

  /// sampleSse2 at the point (x, y, z, 0) in the lanes of p.
  HV_ALWAYS_INLINE float sampleSse2(__m128 p) const
  {
    int cell[4];
    __m128 w;
    const T* c = this->locateSse2(p, cell, w);
    const std::ptrdiff_t sy = this->StrideY;
    const std::ptrdiff_t sz = this->StrideZ;
    const __m128 z0 = simd::pairs(c, c + sy);           // c000 c100 c010 c110 (x fastest)
    const __m128 z1 = simd::pairs(c + sz, c + sy + sz); // c001 c101 c011 c111
    // Along x: lanes (y, z) = 00 10 01 11, i.e. x00 x10 x01 x11 of the scalar code.
    const __m128 x = simd::lerp(_mm_shuffle_ps(z0, z1, _MM_SHUFFLE(2, 0, 2, 0)),
      _mm_shuffle_ps(z0, z1, _MM_SHUFFLE(3, 1, 3, 1)), simd::broadcast<0>(w));
    // Along y: lerp(x00, x10), lerp(x01, x11) in lanes 0, 1.
    const __m128 y = simd::lerp(_mm_shuffle_ps(x, x, _MM_SHUFFLE(2, 0, 2, 0)),
      _mm_shuffle_ps(x, x, _MM_SHUFFLE(3, 1, 3, 1)), simd::broadcast<1>(w));
    // Along z.
    return _mm_cvtss_f32(simd::lerp(y, simd::broadcast<1>(y), simd::broadcast<2>(w)));
  }

  /// The central differences (times 2) of a cell's 4x4x4 neighbourhood, along each axis at the
  /// two ends of the cell's four lines along it (lanes as in gradientSse2): all that
  /// gradientSse2 reads, so that points of one cell share the reads.
  struct Stencil
  {
    __m128 x0, x1; ///< x: the lines' differences at x = 0 and x = 1, lanes (y, z) = 00 10 01 11
    __m128 y0, y1; ///< y: lanes (x, z)
    __m128 z0, z1; ///< z: lanes (x, y)
  };

  /// The Stencil of the interior cell whose first voxel is c.
  HV_ALWAYS_INLINE Stencil stencilSse2(const T* c) const
  {
    const std::ptrdiff_t sy = this->StrideY;
    const std::ptrdiff_t sz = this->StrideZ;
    // x: rows (y, z) = 00 10 01 11 of voxels x = -1..2, transposed so that X[k] holds x = k - 1
    // of the four rows.
    __m128 x0 = simd::row(c - 1);
    __m128 x1 = simd::row(c + sy - 1);
    __m128 x2 = simd::row(c + sz - 1);
    __m128 x3 = simd::row(c + sy + sz - 1);
    _MM_TRANSPOSE4_PS(x0, x1, x2, x3);
    // The cell's corners: x1 = c000 c010 c001 c011, x2 = c100 c110 c101 c111.
    const __m128 lo = _mm_unpacklo_ps(x1, x2); // c000 c100 c010 c110: lanes (x, y) at z = 0
    const __m128 hi = _mm_unpackhi_ps(x1, x2); // c001 c101 c011 c111: lanes (x, y) at z = 1
    Stencil st;
    st.x0 = _mm_sub_ps(x2, x0);
    st.x1 = _mm_sub_ps(x3, x1);
    // y: lanes (x, z) = 00 10 01 11; y = 0 and y = 1 from the corners, y = -1 and y = 2 read.
    st.y0 = _mm_sub_ps(_mm_movehl_ps(hi, lo), simd::pairs(c - sy, c - sy + sz));
    st.y1 = _mm_sub_ps(simd::pairs(c + 2 * sy, c + 2 * sy + sz), _mm_movelh_ps(lo, hi));
    // z: lanes (x, y) = 00 10 01 11.
    st.z0 = _mm_sub_ps(hi, simd::pairs(c - sz, c - sz + sy));
    st.z1 = _mm_sub_ps(simd::pairs(c + 2 * sz, c + 2 * sz + sy), lo);
    return st;
  }

  /// The gradient at the point with weights w (and u = 1 - w) in the cell of stencil st: each
  /// line's two differences weighted by 1 - t and t, then bilinearly over the other two axes.
  HV_ALWAYS_INLINE static glm::vec3 weighStencil(const Stencil& st, __m128 w)
  {
    const __m128 u = _mm_sub_ps(_mm_set1_ps(1.0f), w);
    auto lines = [](__m128 d0, __m128 d1, __m128 ut, __m128 t)
    { return _mm_add_ps(_mm_mul_ps(ut, d0), _mm_mul_ps(t, d1)); };
    const __m128 gx = lines(st.x0, st.x1, simd::broadcast<0>(u), simd::broadcast<0>(w));
    const __m128 gy = lines(st.y0, st.y1, simd::broadcast<1>(u), simd::broadcast<1>(w));
    const __m128 gz = lines(st.z0, st.z1, simd::broadcast<2>(u), simd::broadcast<2>(w));
    // Bilinear weights of the lanes: (1-a)(1-b), a(1-b), (1-a)b, ab for the two other axes.
    const __m128 uw = _mm_unpacklo_ps(u, w);                            // u0 w0 u1 w1
    const __m128 xPair = _mm_shuffle_ps(uw, uw, _MM_SHUFFLE(1, 0, 1, 0)); // u0 w0 u0 w0
    const __m128 yPair = _mm_shuffle_ps(uw, uw, _MM_SHUFFLE(3, 2, 3, 2)); // u1 w1 u1 w1
    const __m128 ySpread = _mm_shuffle_ps(u, w, _MM_SHUFFLE(1, 1, 1, 1)); // u1 u1 w1 w1
    const __m128 zSpread = _mm_shuffle_ps(u, w, _MM_SHUFFLE(2, 2, 2, 2)); // u2 u2 w2 w2
    const __m128 a = _mm_mul_ps(gx, _mm_mul_ps(yPair, zSpread));
    const __m128 b = _mm_mul_ps(gy, _mm_mul_ps(xPair, zSpread));
    const __m128 d = _mm_mul_ps(gz, _mm_mul_ps(xPair, ySpread));
    // Horizontal sums of a, b, d into lanes 0, 1, 2.
    const __m128 ab = _mm_add_ps(_mm_unpacklo_ps(a, b), _mm_unpackhi_ps(a, b));
    const __m128 dz = _mm_add_ps(_mm_unpacklo_ps(d, _mm_setzero_ps()),
      _mm_unpackhi_ps(d, _mm_setzero_ps()));
    float g[4];
    _mm_storeu_ps(g,
      _mm_mul_ps(_mm_set1_ps(0.5f), _mm_add_ps(_mm_movelh_ps(ab, dz), _mm_movehl_ps(dz, ab))));
    return glm::vec3(g[0], g[1], g[2]);
  }

#if HV_VOLUME_AVX2
  /// weighStencil's lines, ut d0 + t d1, in eight lanes: t d1 rounded, then one FMA.
  HV_ALWAYS_INLINE HV_TARGET_AVX2 static __m256 weighLinesAvx2(
    __m256 d0, __m256 d1, __m256 ut, __m256 t)
  {
    return _mm256_fmadd_ps(ut, d0, _mm256_mul_ps(t, d1));
  }
#endif

  /// gradient() with SSE2: the 32 voxels read once each (four rows of four along x, and pairs
  /// for y and z), the twelve lines of four interpolated four at a time, within float rounding
  /// of interpolatedGridGradient.
  HV_ALWAYS_INLINE glm::vec3 gradientSse2(const glm::vec3& p) const
  {
    int cell[4];
    __m128 w;
    const T* c = this->locateSse2(p, cell, w);
    return this->gradientInCell(c, cell, w);
  }

  /// gradientSse2 at the point that locateSse2 put in `cell` (first voxel c) with weights w.
  HV_ALWAYS_INLINE glm::vec3 gradientInCell(const T* c, const int cell[4], __m128 w) const
  {
    if (!this->interior(cell))
    {
      float wf[4];
      _mm_storeu_ps(wf, w);
      return this->interpolatedGridGradient(cell, wf);
    }
    return weighStencil(this->stencilSse2(c), w);
  }

public:
  struct GradientCache
  {
    const T* cell = nullptr; ///< the cell's first voxel; nullptr: none yet
    Stencil stencil;
  };

private:
#else
public:
  struct GradientCache
  {
  };

private:
#endif

  const T* Values;
  glm::ivec3 Dims;
  std::ptrdiff_t StrideY;
  std::ptrdiff_t StrideZ;
  float LastF[4] = { 0.0f, 0.0f, 0.0f, 0.0f };     ///< dims - 1 per axis, as float
  float LastCellF[4] = { 0.0f, 0.0f, 0.0f, 0.0f }; ///< dims - 2 per axis, as float
#if HV_VOLUME_SSE2
  __m128 LastV[3];     ///< LastF[axis] in every lane
  __m128 LastCellV[3]; ///< LastCellF[axis] in every lane
#endif
};

/// Calls f(Field<T>) with the field type matching view.type.
template <typename Functor>
auto dispatchField(const VolumeView& view, Functor&& f)
{
  switch (view.type)
  {
    case ScalarType::Int16:
      return f(Field<std::int16_t>(view));
    case ScalarType::UInt16:
      return f(Field<std::uint16_t>(view));
    case ScalarType::Float32:
      return f(Field<float>(view));
    case ScalarType::Int8:
      return f(Field<std::int8_t>(view));
    case ScalarType::Int32:
      return f(Field<std::int32_t>(view));
    case ScalarType::UInt32:
      return f(Field<std::uint32_t>(view));
    case ScalarType::Int64:
      return f(Field<std::int64_t>(view));
    case ScalarType::UInt64:
      return f(Field<std::uint64_t>(view));
    case ScalarType::Float64:
      return f(Field<double>(view));
    case ScalarType::UInt8:
    default:
      return f(Field<std::uint8_t>(view));
  }
}
}

#endif
