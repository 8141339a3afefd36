#include "hvRayCaster.h"

#include "hvIsoSurface.h"
#include "hvParallel.h"
#include "hvRayGeometry.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace hv
{
namespace
{
constexpr int TileSize = 16;

/// The part of one ray that pass 2 traverses, as world distances along the ray.
struct Segment
{
  double entry = 0.0; ///< where the ray enters the volume (anchor of the sample grid)
  double start = 0.0; ///< first distance that must be covered by samples
  double stop = 0.0;  ///< last distance that must be covered by samples
};

class FrameCaster
{
public:
  explicit FrameCaster(const RayCastFrame& frame)
    : Frame(frame)
    , View(frame.worldToNdc, frame.width, frame.height)
    , WorldToIndex(glm::inverse(frame.indexToWorld))
    , GradientToWorld(glm::transpose(glm::inverse(glm::dmat3(frame.indexToWorld))))
    , BoxMax(glm::dvec3(frame.volume.dims - 1))
  {
  }

  /// Decides the traversed segment of pixel (px, py); false when no ray is needed.
  bool segment(int px, int py, const Ray& ray, glm::dvec3& indexOrigin, glm::dvec3& indexDirection,
    Segment& seg) const
  {
    indexOrigin = glm::dvec3(this->WorldToIndex * glm::dvec4(ray.origin, 1.0));
    indexDirection = glm::dmat3(this->WorldToIndex) * ray.direction;
    double tEnter = 0.0;
    double tExit = 0.0;
    if (!clipSegmentToBox(indexOrigin, indexDirection, glm::dvec3(0.0), this->BoxMax, 0.0,
          ray.length, tEnter, tExit))
    {
      return false;
    }
    const std::size_t pixel = static_cast<std::size_t>(py) * this->Frame.width + px;
    double tEnd = tExit;
    if (this->Frame.sceneDepth && this->Frame.sceneDepth[pixel] < 1.0f)
    {
      tEnd = std::min(tEnd, this->View.depthToDistance(ray, px, py, this->Frame.sceneDepth[pixel]));
    }
    seg.entry = tEnter;
    seg.start = tEnter;
    seg.stop = tEnd;
    if (this->Frame.usePassOneBounds)
    {
      this->applyBounds(px, py, pixel, ray, indexDirection, tEnter, tExit, seg);
    }
    return seg.stop > seg.start;
  }

  void applyBounds(int px, int py, std::size_t pixel, const Ray& ray,
    const glm::dvec3& indexDirection, double tEnter, double tExit, Segment& seg) const
  {
    const PassOneBounds& b = this->Frame.bounds;
    const int axis = b.stackAxis;
    const double along = std::abs(indexDirection[axis]);
    const double across =
      std::max(std::abs(indexDirection[(axis + 1) % 3]), std::abs(indexDirection[(axis + 2) % 3]));
    if (!(along > 0.0) || across > 2.0 * along)
    {
      return; // too oblique for the slab argument: cast the whole ray
    }
    // A ray that starts (ends) inside the volume may meet material in a slab whose centre slice
    // was clipped by the near (far) plane: there pass 1 says nothing and that end stays open.
    const bool nearOpen = tEnter <= 0.0;
    const bool farOpen = tExit >= ray.length;
    const float first = b.firstHitDepth[pixel];
    const float last = b.lastHitDepth[pixel];
    const bool hit = first <= 1.0f && last >= 0.0f;
    if (!hit)
    {
      if (!nearOpen && !farOpen)
      {
        seg.stop = seg.start; // pass 1 saw no material on this ray
      }
      return;
    }
    // Half a slab along the ray, in world distance, plus a little for depth precision.
    const double margin = b.halfSlabThickness / along * 1.0001 + 1e-6 * ray.length;
    // One step more at each end: the segment that straddles a bound is integrated as the
    // unbounded ray integrates it (its refinement looks at both of its ends).
    const double slack = margin + this->Frame.sampleDistance;
    if (!nearOpen)
    {
      seg.start = std::max(seg.start, this->View.depthToDistance(ray, px, py, first) - slack);
    }
    if (!farOpen)
    {
      seg.stop = std::min(seg.stop, this->View.depthToDistance(ray, px, py, last) + slack);
    }
  }

  template <typename T>
  void castTile(const Field<T>& field, int tile, float* rgba, RayCastStatistics& stats) const
  {
    const int tilesX = (this->Frame.width + TileSize - 1) / TileSize;
    const int x0 = (tile % tilesX) * TileSize;
    const int y0 = (tile / tilesX) * TileSize;
    const int x1 = std::min(x0 + TileSize, this->Frame.width);
    const int y1 = std::min(y0 + TileSize, this->Frame.height);
    for (int py = y0; py < y1; ++py)
    {
      for (int px = x0; px < x1; ++px)
      {
        float* out = rgba + 4 * (static_cast<std::size_t>(py) * this->Frame.width + px);
        out[0] = out[1] = out[2] = out[3] = 0.0f;
        float* hitDistance = this->Frame.firstHitDistance
          ? this->Frame.firstHitDistance + static_cast<std::size_t>(py) * this->Frame.width + px
          : nullptr;
        if (hitDistance)
        {
          *hitDistance = -1.0f;
        }
        const Ray ray = this->View.pixelRay(px, py);
        glm::dvec3 origin;
        glm::dvec3 direction;
        Segment seg;
        if (!this->segment(px, py, ray, origin, direction, seg))
        {
          continue;
        }
        if (this->Frame.isoCount > 0)
        {
          this->castIsoRay(field, ray, origin, direction, seg, out, hitDistance, stats);
        }
        else
        {
          this->castRay(field, ray, origin, direction, seg, out, hitDistance, stats);
        }
      }
    }
  }

  /// Colour of a classified sample at p, shaded when shading is on.
  template <typename T>
  glm::vec3 sampleColor(const Field<T>& field, const glm::vec3& p, const glm::vec4& classified,
    const glm::vec3& worldDirection) const
  {
    const glm::vec3 color(classified);
    const ShadingParameters& shading = this->Frame.shading;
    if (!shading.enabled)
    {
      return color;
    }
    const glm::vec3 g = this->GradientToWorld * field.gradient(p);
    const float magnitude = glm::length(g);
    return magnitude > this->Frame.minimumGradient
      ? shadeHeadlight(color, std::abs(glm::dot(g, worldDirection)) / magnitude, shading)
      : shadeFlat(color, shading);
  }

  /// Iso-surface mode: cell traversal from the segment's start to the first crossing.
  template <typename T>
  void castIsoRay(const Field<T>& field, const Ray& ray, const glm::dvec3& origin,
    const glm::dvec3& direction, const Segment& seg, float* out, float* hitDistance,
    RayCastStatistics& stats) const
  {
    if (!(seg.stop > seg.start))
    {
      return;
    }
    ++stats.raysCast;
    const IsoHit hit = firstIsoCrossing(
      field, origin, direction, seg.start, seg.stop, this->Frame.isoValues, this->Frame.isoCount);
    stats.cellsVisited += hit.cells;
    if (!hit.found)
    {
      return;
    }
    ++stats.samples;
    ++stats.oracleSamples;
    const glm::vec3 p(origin + hit.t * direction);
    const glm::vec4 classified(this->Frame.isoColors[hit.isoIndex], 1.0f);
    const glm::vec3 color = this->sampleColor(field, p, classified, glm::vec3(ray.direction));
    out[0] = color.r;
    out[1] = color.g;
    out[2] = color.b;
    out[3] = 1.0f;
    if (hitDistance)
    {
      *hitDistance = static_cast<float>(hit.t);
    }
  }

  template <typename T>
  void castRay(const Field<T>& field, const Ray& ray, const glm::dvec3& origin,
    const glm::dvec3& direction, const Segment& seg, float* out, float* hitDistance,
    RayCastStatistics& stats) const
  {
    const double step = this->Frame.sampleDistance;
    // Sample m lies at entry + (m + 1/2) step. Positions are computed from m, never accumulated,
    // so that a ray that skips takes bit-identical samples to one that does not.
    const long firstSample = firstSampleIndex(seg.start - seg.entry, step);
    const long endSample = static_cast<long>(std::ceil((seg.stop - seg.entry) / step - 0.5));
    if (firstSample >= endSample)
    {
      return;
    }
    ++stats.raysCast;
    const TransferTable& table = *this->Frame.table;
    const glm::vec3 worldDirection(ray.direction);
    const glm::vec3 entryPoint(origin + seg.entry * direction);
    const glm::vec3 delta(step * direction);
    const float termination = this->Frame.earlyTerminationOpacity;
    const float refinement = this->Frame.refinementThreshold;
    auto position = [&](float m) { return entryPoint + (m + 0.5f) * delta; };

    // The ray is a chain of segments [sample m, sample m + 1]. A segment whose two ends differ
    // in opacity by more than the refinement threshold (a steep transfer function crossing the
    // ray: a surface) is integrated with sub-steps; any other is represented by its first sample.
    Accumulator acc;
    long long samples = 1;
    glm::vec3 p = position(static_cast<float>(firstSample));
    glm::vec4 current = table.lookup(field.sample(p));
    long long firstVisible = -1;
    long long lastVisible = -1;
    for (long m = firstSample; m < endSample; ++m)
    {
      const bool hasNext = m + 1 < endSample;
      glm::vec3 nextP(0.0f);
      glm::vec4 next(0.0f);
      if (hasNext)
      {
        nextP = position(static_cast<float>(m + 1));
        next = table.lookup(field.sample(nextP));
        ++samples;
      }
      const float change = hasNext ? std::abs(next.a - current.a) : 0.0f;
      if (refinement > 0.0f && change > refinement)
      {
        const int substeps = std::min(16, static_cast<int>(std::ceil(change / refinement)));
        const float inverse = 1.0f / static_cast<float>(substeps);
        for (int j = 0; j < substeps && acc.alpha < termination; ++j)
        {
          const glm::vec3 q = position(static_cast<float>(m) + (j + 0.5f) * inverse);
          const glm::vec4 classified = table.lookup(field.sample(q));
          ++samples;
          if (classified.a <= 0.0f)
          {
            continue;
          }
          // Opacity of a sub-step: 1 - (1 - alpha)^(1 / substeps).
          const float alpha = 1.0f - std::pow(1.0f - classified.a, inverse);
          acc.add(this->sampleColor(field, q, classified, worldDirection), alpha);
          lastVisible = m;
          firstVisible = firstVisible < 0 ? m : firstVisible;
        }
      }
      else if (current.a > 0.0f)
      {
        acc.add(this->sampleColor(field, p, current, worldDirection), current.a);
        lastVisible = m;
        firstVisible = firstVisible < 0 ? m : firstVisible;
      }
      if (acc.alpha >= termination)
      {
        break;
      }
      p = nextP;
      current = next;
    }
    stats.samples += samples;
    stats.oracleSamples += firstVisible < 0 ? 0 : lastVisible - firstVisible + 1;
    if (hitDistance && firstVisible >= 0)
    {
      *hitDistance = static_cast<float>(seg.entry + (firstVisible + 0.5) * step);
    }
    out[0] = acc.color.r;
    out[1] = acc.color.g;
    out[2] = acc.color.b;
    out[3] = acc.alpha;
  }

private:
  const RayCastFrame& Frame;
  ViewGeometry View;
  glm::dmat4 WorldToIndex;
  glm::mat3 GradientToWorld;
  glm::dvec3 BoxMax;
};
}

RayCastStatistics castRays(const RayCastFrame& frame, float* rgba)
{
  RayCastStatistics total;
  if (frame.width <= 0 || frame.height <= 0 || !frame.table || frame.table->empty())
  {
    return total;
  }
  const FrameCaster caster(frame);
  const int tilesX = (frame.width + TileSize - 1) / TileSize;
  const int tilesY = (frame.height + TileSize - 1) / TileSize;
  const int threads = frame.threads > 0 ? frame.threads : hardwareThreads();
  std::vector<RayCastStatistics> perThread(threads);
  dispatchField(frame.volume,
    [&](const auto& field)
    {
      parallelFor(tilesX * tilesY, threads,
        [&](int tile, int thread) { caster.castTile(field, tile, rgba, perThread[thread]); });
    });
  for (const RayCastStatistics& s : perThread)
  {
    total.raysCast += s.raysCast;
    total.samples += s.samples;
    total.oracleSamples += s.oracleSamples;
    total.cellsVisited += s.cellsVisited;
  }
  return total;
}
}
