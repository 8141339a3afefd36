#include "hvReference.h"

#include "hvCulling.h"
#include "hvParallel.h"
#include "hvRayGeometry.h"
#include "hvTransferTable.h"

#include <algorithm>
#include <cmath>

namespace hv
{
double PiecewiseLinear::operator()(double v) const
{
  if (!this->clamp && (this->x.empty() || v < this->x.front() || v > this->x.back()))
  {
    return 0.0;
  }
  return evaluatePiecewiseLinear(this->x, this->y, v);
}

namespace
{
template <typename T>
void referenceRow(const Field<T>& field, const ReferenceFrame& frame, const ViewGeometry& view,
  const IndexKeptRegion& kept, const glm::dmat4& worldToIndex, const glm::dmat3& gradientToWorld,
  double step, double minimumGradient, int py, float* rgb)
{
  const glm::dvec3 boxMax(frame.volume.dims - 1);
  for (int px = 0; px < frame.width; ++px)
  {
    const std::size_t pixel = static_cast<std::size_t>(py) * frame.width + px;
    const Ray ray = view.pixelRay(px, py);
    const glm::dvec3 origin(worldToIndex * glm::dvec4(ray.origin, 1.0));
    const glm::dvec3 direction = glm::dmat3(worldToIndex) * ray.direction;
    BasicAccumulator<double> acc;
    double tEnter = 0.0;
    double tExit = 0.0;
    if (clipSegmentToBox(
          origin, direction, glm::dvec3(0.0), boxMax, 0.0, ray.length, tEnter, tExit))
    {
      if (frame.sceneDepth && frame.sceneDepth[pixel] < 1.0f)
      {
        tExit = std::min(tExit, view.depthToDistance(ray, px, py, frame.sceneDepth[pixel]));
      }
      // Segment m is [t0 + m d, t0 + (m + 1) d], cut to each kept piece of the ray (the whole
      // crossing where nothing is cropped or clipped: the last segment cut at the exit); each is
      // sampled at its midpoint and weighted by its length, so a homogeneous slab of any
      // thickness is integrated exactly, and nothing outside the kept region is sampled.
      KeptInterval pieces[IndexKeptRegion::MaxIntervals];
      const int pieceCount = kept.intervals(origin, direction, tEnter, tExit, pieces);
      for (int piece = 0; piece < pieceCount; ++piece)
      {
        const double pieceStart = pieces[piece].start;
        const double pieceStop = pieces[piece].stop;
        for (long m = static_cast<long>(std::floor((pieceStart - tEnter) / step));; ++m)
        {
          const double segmentStart = std::max(tEnter + m * step, pieceStart);
          const double segmentStop = std::min(tEnter + (m + 1) * step, pieceStop);
          if (segmentStart >= pieceStop)
          {
            break;
          }
          if (!(segmentStop > segmentStart))
          {
            continue;
          }
          const double segmentLength = segmentStop - segmentStart;
          const double t = segmentStart + 0.5 * segmentLength;
          const glm::dvec3 p = origin + t * direction;
          const double v = field.sample(p);
          if (!std::isfinite(v))
          {
            continue; // a non-finite scalar adds nothing (optical model)
          }
          double a = frame.opacity(v);
          if (a <= 0.0)
          {
            continue;
          }
          glm::dvec3 g(0.0);
          double magnitude = 0.0;
          if (frame.shading.enabled || frame.useGradientOpacity)
          {
            g = gradientToWorld * field.centralDifference(p);
            magnitude = glm::length(g);
          }
          if (frame.useGradientOpacity)
          {
            // A gradient that is not finite counts as zero.
            a *= std::min(
              std::max(frame.gradientOpacity(std::isfinite(magnitude) ? magnitude : 0.0), 0.0),
              1.0);
            if (!(a > 0.0))
            {
              continue;
            }
          }
          const double alpha = correctOpacity(a, segmentLength, frame.unitDistance);
          glm::dvec3 c(frame.red(v), frame.green(v), frame.blue(v));
          if (frame.shading.enabled)
          {
            const glm::dvec3 x = ray.origin + t * ray.direction;
            const bool shaded = std::isfinite(magnitude) && magnitude > minimumGradient;
            c = shaded
              ? shadeLights(c, g / magnitude, -ray.direction, x, frame.shading, frame.lighting)
              : shadeFlatLights(c, x, frame.shading, frame.lighting);
          }
          acc.add(c, alpha);
        }
      }
    }
    const glm::dvec3 color = acc.color + (1.0 - acc.alpha) * frame.background;
    for (int channel = 0; channel < 3; ++channel)
    {
      rgb[3 * pixel + channel] = static_cast<float>(color[channel]);
    }
  }
}
}

double renderReference(const ReferenceFrame& frame, float* rgb)
{
  const glm::dmat3 linear(frame.indexToWorld);
  const double spacing = smallestSpacing(frame.indexToWorld);
  const double step = spacing * frame.stepFraction;
  if (frame.width <= 0 || frame.height <= 0 || !(step > 0.0))
  {
    return step;
  }
  const ViewGeometry view(frame.worldToNdc, frame.width, frame.height);
  const glm::dmat4 worldToIndex = glm::inverse(frame.indexToWorld);
  const IndexKeptRegion kept(frame.kept, frame.indexToWorld);
  const glm::dmat3 gradientToWorld = glm::transpose(glm::inverse(linear));
  // Flat shading below 1e-6 of the scalar range per (smallest) voxel spacing: the same threshold
  // at any scale of the data or of its spacing.
  const double minimumGradient = 1e-6 * (frame.scalarRange[1] - frame.scalarRange[0]) / spacing;
  dispatchField(frame.volume,
    [&](const auto& field)
    {
      parallelFor(frame.height, frame.threads,
        [&](int py, int)
        {
          referenceRow(field, frame, view, kept, worldToIndex, gradientToWorld, step,
            minimumGradient, py, rgb);
        });
    });
  return step;
}
}
