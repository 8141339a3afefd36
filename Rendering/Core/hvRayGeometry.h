// Rays from camera matrices, ray-box clipping and the first-sample alignment (paper section 3).
#ifndef hvRayGeometry_h
#define hvRayGeometry_h

#include "hvRenderingCoreModule.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace hv
{
/// A ray in world space: origin on the near plane, unit direction, length to the far plane.
struct Ray
{
  glm::dvec3 origin{ 0.0 };
  glm::dvec3 direction{ 0.0, 0.0, -1.0 };
  double length = 0.0;
};

/**
 * The viewing geometry of one viewport: the world-to-NDC matrix (VTK's composite projection
 * transform, column-major as in GLM) and the viewport size in pixels. Pixel (px, py) has NDC
 * x = 2 (px + 0.5) / width - 1 and its ray runs from NDC z = -1 to z = +1, covering exactly the
 * near-far range (optical model, "Geometry"). Depth-buffer values (window z in [0, 1]) map back
 * to distances along that ray: the paper's S (PM)^-1 V of section 3.1.
 */
class HVRENDERINGCORE_EXPORT ViewGeometry
{
public:
  ViewGeometry(const glm::dmat4& worldToNdc, int width, int height);

  int width() const { return this->Width; }
  int height() const { return this->Height; }

  /// World-space ray through the centre of pixel (px, py).
  Ray pixelRay(int px, int py) const;

  /// Distance along `ray` (pixelRay(px, py)) of the point whose window depth is `depth` in [0,1].
  double depthToDistance(const Ray& ray, int px, int py, double depth) const;

  /// Window depth in [0,1] of the point at `distance` along `ray`: the inverse of depthToDistance.
  double distanceToDepth(const Ray& ray, double distance) const;

  /// World position of window coordinates (pixel centre px, py; depth in [0,1]).
  glm::dvec3 unproject(int px, int py, double depth) const;

private:
  glm::dmat4 WorldToNdc;
  glm::dmat4 NdcToWorld;
  int Width;
  int Height;
};

/// The smallest voxel edge of an index-to-world map: the length of its shortest column.
inline double smallestSpacing(const glm::dmat4& indexToWorld)
{
  const glm::dmat3 linear(indexToWorld);
  return std::min({ glm::length(linear[0]), glm::length(linear[1]), glm::length(linear[2]) });
}

/**
 * Clips the parametric segment origin + t direction, t in [tMin, tMax], against the axis-aligned
 * box [boxMin, boxMax] (slab method; zero direction components allowed). Returns false when the
 * segment misses the box; otherwise tEnter <= tExit is the part inside.
 */
HVRENDERINGCORE_EXPORT bool clipSegmentToBox(const glm::dvec3& origin, const glm::dvec3& direction,
  const glm::dvec3& boxMin, const glm::dvec3& boxMax, double tMin, double tMax, double& tEnter,
  double& tExit);

/**
 * Index of the first sample of a ray whose traversal starts `distanceToStart` behind its entry
 * point e into the volume (section 3.2, Figure 5: the first sample is e + floor(t/s) s d). All rays
 * keep the same sample grid, anchored at the entry, whether or not they skip: samples lie at
 * e + (m + 1/2) s d (midpoints of the steps), so that skipping never moves a sample.
 */
inline long firstSampleIndex(double distanceToStart, double step)
{
  // In double, and bounded, so that no distance or step (however small) overflows the index.
  constexpr double largest = static_cast<double>(std::numeric_limits<long>::max() / 4);
  const double m = distanceToStart > 0.0 && step > 0.0 ? std::floor(distanceToStart / step) : 0.0;
  return static_cast<long>(std::min(m, largest));
}
}

#endif
