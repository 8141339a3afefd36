// Voxel storage views, trilinear sampling and on-the-fly gradients (paper section 3.2).
#ifndef hvVolume_h
#define hvVolume_h

#include "hvRenderingCoreModule.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>

namespace hv
{
/// Scalar types the ray caster reads directly, without a converted copy.
enum class ScalarType
{
  UInt8,
  Int16,
  UInt16,
  Float32
};

/// A non-owning view of a one-component scalar volume, x fastest in memory. Every axis must
/// have at least two samples.
struct VolumeView
{
  const void* data = nullptr;
  ScalarType type = ScalarType::UInt8;
  glm::ivec3 dims{ 0 };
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

  /// Index-space gradient (scalar units per voxel) at p: central differences at the grid points,
  /// interpolated trilinearly (paper section 3.2).
  glm::vec3 gradient(const glm::vec3& p) const
  {
    int cell[3];
    float w[3];
    this->locate(p, cell, w);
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

  /// Index-space gradient of the trilinear field by central differences of one voxel at p itself
  /// (the optical model's reference gradient), in double precision.
  glm::dvec3 centralDifference(const glm::dvec3& p) const
  {
    glm::dvec3 g;
    for (int axis = 0; axis < 3; ++axis)
    {
      glm::dvec3 lo = p;
      glm::dvec3 hi = p;
      lo[axis] -= 1.0;
      hi[axis] += 1.0;
      g[axis] = 0.5 * (this->sample(hi) - this->sample(lo));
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

  const T* Values;
  glm::ivec3 Dims;
  std::ptrdiff_t StrideY;
  std::ptrdiff_t StrideZ;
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
    case ScalarType::UInt8:
    default:
      return f(Field<std::uint8_t>(view));
  }
}
}

#endif
