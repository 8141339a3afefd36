// The part of a volume that cropping and clipping planes keep (optical model, "Cropping and
// clipping planes"): the field exists only inside it, elsewhere extinction is zero.
#ifndef hvKeptRegion_h
#define hvKeptRegion_h

#include "hvRenderingCoreModule.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace hv
{
/**
 * The kept region as vtkVolumeMapper defines it: the intersection of
 * - cropping (where `cropping` is on): six planes perpendicular to the axes of the cropping
 *   coordinates (vtkVolumeMapper::CroppingRegionPlanes: xmin, xmax, ymin, ymax, zmin, zmax, in the
 *   image's data coordinates, before the vtkVolume's matrix) split space into 27 regions; region
 *   (rx, ry, rz), each in {0, 1, 2}, is kept where bit rx + 3 ry + 9 rz of `croppingFlags` is
 *   set (the bit order of vtkVolumeMapper::CroppingRegionFlags). Along axis a, region 0 is
 *   x < min, 1 is min <= x < max, 2 is x >= max, with max taken as at least min (VTK's GPU mapper
 *   classifies so);
 * - every clipping plane: the world half-space dot(n, x) + w >= 0 of plane (n, w), the side its
 *   normal points to (vtkVolumeMapper::ClippingPlanes, as VTK's ray casters keep it).
 * Everything is kept where cropping is off and there are no planes.
 */
struct HVRENDERINGCORE_EXPORT KeptRegion
{
  bool cropping = false;
  /// Voxel index space to the coordinates of the cropping planes (the image's data coordinates).
  glm::dmat4 indexToCropping{ 1.0 };
  double croppingPlanes[6] = { 0.0, 1.0, 0.0, 1.0, 0.0, 1.0 };
  std::uint32_t croppingFlags = 0x2000;   ///< VTK_CROP_SUBVOLUME: the middle region only
  std::vector<glm::dvec4> clippingPlanes; ///< world: kept where dot(xyz, p) + w >= 0

  bool keepsEverything() const { return !this->cropping && this->clippingPlanes.empty(); }
};

/// One kept piece [start, stop] of a ray, as ray parameters.
struct KeptInterval
{
  double start = 0.0;
  double stop = 0.0;
};

/**
 * A KeptRegion in voxel index space, ready for rays: each cropping axis and each clipping plane is
 * an affine function of the index-space position p, dot(xyz, p) + w. Built once per frame.
 */
class HVRENDERINGCORE_EXPORT IndexKeptRegion
{
public:
  /// The most pieces a ray can have: 6 cropping planes cut it into at most 7.
  static constexpr int MaxIntervals = 7;

  IndexKeptRegion() = default;
  IndexKeptRegion(const KeptRegion& region, const glm::dmat4& indexToWorld);

  bool keepsEverything() const { return !this->Cropping && this->Planes.empty(); }

  /**
   * The kept parts of the segment origin + t direction (index space), t in [t0, t1], ascending and
   * disjoint (touching kept regions are merged into one piece), into `out` (MaxIntervals
   * entries); returns how many. Exact up to the rounding of the plane crossings.
   */
  int intervals(const glm::dvec3& origin, const glm::dvec3& direction, double t0, double t1,
    KeptInterval* out) const;

  /// Whether index-space point p is kept.
  bool contains(const glm::dvec3& p) const;

  /**
   * False only where no point of the index-space box [lo, hi] is kept (conservative: a box partly
   * kept, or one whose status is not decided cheaply, gives true).
   */
  bool mayKeep(const glm::dvec3& lo, const glm::dvec3& hi) const;

  ///@{
  /// The index-space description, for shaders: cropping axis a is the cropping coordinate
  /// dot(xyz, p) + w of index point p, its regions split at low(a) and high(a) (>= low(a)).
  bool cropping() const { return this->Cropping; }
  std::uint32_t croppingFlags() const { return this->Flags; }
  const glm::dvec4& croppingAxis(int a) const { return this->CroppingAxes[a]; }
  double low(int a) const { return this->Low[a]; }
  double high(int a) const { return this->High[a]; }
  const std::vector<glm::dvec4>& planes() const { return this->Planes; }
  ///@}

private:
  /// The cropping region (0, 1, 2) of coordinate x along axis a.
  int croppingRegion(int axis, double x) const
  {
    return x < this->Low[axis] ? 0 : (x < this->High[axis] ? 1 : 2);
  }

  bool Cropping = false;
  std::uint32_t Flags = 0;
  glm::dvec4 CroppingAxes[3]{}; ///< index p -> cropping coordinate a: dot(xyz, p) + w
  double Low[3] = { 0.0, 0.0, 0.0 };
  double High[3] = { 0.0, 0.0, 0.0 };
  std::vector<glm::dvec4> Planes; ///< index space: kept where dot(xyz, p) + w >= 0
};
}

#endif
