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
/// The intensity modes along [tEnter, tExit]: premultiplied RGBA (optical model, "Blend modes").
/**
 * Calls f(segmentStart, segmentLength) for each segment of the reference, in order: segment m is
 * [t0 + m d, t0 + (m + 1) d], cut to each kept piece of the ray (the whole crossing where nothing
 * is cropped or clipped: the last segment cut at the exit); each is sampled at its midpoint and
 * weighted by its length, so a homogeneous slab of any thickness is integrated exactly, and
 * nothing outside the kept region is sampled.
 */
template <typename F>
void forEachSegment(
  const KeptInterval* pieces, int pieceCount, double tEnter, double step, const F& f)
{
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
      if (segmentStop > segmentStart)
      {
        f(segmentStart, segmentStop - segmentStart);
      }
    }
  }
}

template <typename T>
glm::dvec4 referenceIntensity(const Field<T>& field, const ReferenceFrame& frame,
  const glm::dvec3& origin, const glm::dvec3& direction, double tEnter,
  const KeptInterval* pieces, int pieceCount, double step)
{
  const bool maximum = frame.blendMode == BlendMode::MaximumIntensity;
  const bool extremum = maximum || frame.blendMode == BlendMode::MinimumIntensity;
  const double low = frame.scalarRange[0];
  const double range = frame.scalarRange[1] - frame.scalarRange[0];
  auto opacity = [&](double v) { return std::min(std::max(frame.opacity(v), 0.0), 1.0); };
  bool found = false;
  double best = 0.0;
  auto consider = [&](double v)
  {
    if (std::isfinite(v) && (!found || (maximum ? v > best : v < best)))
    {
      best = v;
      found = true;
    }
  };
  double weight = 0.0;
  double length = 0.0;
  // The segments of the composite reference; the extremum modes also take each kept piece's two
  // ends.
  for (int piece = 0; extremum && piece < pieceCount; ++piece)
  {
    if (pieces[piece].stop > pieces[piece].start)
    {
      consider(field.sample(origin + pieces[piece].start * direction));
      consider(field.sample(origin + pieces[piece].stop * direction));
    }
  }
  forEachSegment(pieces, pieceCount, tEnter, step, [&](double segmentStart, double segmentLength)
  {
      const double v = field.sample(origin + (segmentStart + 0.5 * segmentLength) * direction);
      if (extremum)
      {
        consider(v);
        return;
      }
      if (!std::isfinite(v))
      {
        return; // a non-finite scalar adds nothing (optical model)
      }
      if (frame.blendMode == BlendMode::AverageIntensity &&
        !(v >= frame.averageRange[0] && v <= frame.averageRange[1]))
      {
        return;
      }
      // f' in [0, 1] (a value beyond the range counts as its end, as the tables clamp it).
      const double normalized = range > 0.0 && std::isfinite(range)
        ? std::min(std::max((v - low) / range, 0.0), 1.0)
        : (std::isfinite(range) ? 1.0 : 0.0);
      weight += normalized * opacity(v) * segmentLength;
      length += segmentLength;
  });
  if (extremum)
  {
    if (!found)
    {
      return glm::dvec4(0.0);
    }
    const double a = opacity(best);
    return glm::dvec4(a * frame.red(best), a * frame.green(best), a * frame.blue(best), a);
  }
  double g = 0.0;
  if (frame.blendMode == BlendMode::AverageIntensity)
  {
    g = length > 0.0 ? std::min(std::max(weight / length, 0.0), 1.0) : 0.0;
  }
  else
  {
    g = std::min(weight / frame.unitDistance, 1.0);
  }
  return glm::dvec4(g, g, g, g);
}

template <typename T>
void referenceRow(const Field<T>& field, const ReferenceFrame& frame, const ViewGeometry& view,
  const IndexKeptRegion& kept, const glm::dmat4& worldToIndex, const glm::dmat3& gradientToWorld,
  double step, double minimumGradient, int py, float* rgb)
{
  const glm::dvec3 boxLow = frame.volume.boxLow();
  const glm::dvec3 boxMax = frame.volume.boxHigh();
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
          origin, direction, boxLow, boxMax, 0.0, ray.length, tEnter, tExit))
    {
      if (frame.sceneDepth && frame.sceneDepth[pixel] < 1.0f)
      {
        tExit = std::min(tExit, view.depthToDistance(ray, px, py, frame.sceneDepth[pixel]));
      }
      // The kept pieces of the ray, sampled segment by segment (forEachSegment).
      KeptInterval pieces[IndexKeptRegion::MaxIntervals];
      int pieceCount = kept.intervals(origin, direction, tEnter, tExit, pieces);
      if (frame.blendMode != BlendMode::Composite)
      {
        const glm::dvec4 rgba =
          referenceIntensity(field, frame, origin, direction, tEnter, pieces, pieceCount, step);
        acc.color = glm::dvec3(rgba);
        acc.alpha = rgba.a;
        pieceCount = 0; // nothing left to composite
      }
      forEachSegment(pieces, pieceCount, tEnter, step,
        [&](double segmentStart, double segmentLength)
        {
          const double t = segmentStart + 0.5 * segmentLength;
          const glm::dvec3 p = origin + t * direction;
          const glm::dvec3 x = ray.origin + t * ray.direction;
          if (!frame.components.empty())
          {
            // Independent components: extinctions and emissions add, weighted.
            double extinction = 0.0;
            glm::dvec3 emission(0.0);
            for (std::size_t c = 0; c < frame.components.size(); ++c)
            {
              const ReferenceComponent& component = frame.components[c];
              const Field<T> f(component.volume);
              const double vc = f.sample(p);
              if (!std::isfinite(vc))
              {
                continue;
              }
              double ac = std::min(component.opacity(vc), 1.0 - 1e-6);
              if (!(ac > 0.0))
              {
                continue;
              }
              glm::dvec3 gc(0.0);
              double mc = 0.0;
              if (component.shading.enabled || component.useGradientOpacity)
              {
                gc = gradientToWorld * f.centralDifference(p);
                mc = glm::length(gc);
              }
              if (component.useGradientOpacity)
              {
                ac *= std::min(
                  std::max(component.gradientOpacity(std::isfinite(mc) ? mc : 0.0), 0.0), 1.0);
                if (!(ac > 0.0))
                {
                  continue;
                }
              }
              const double sigma = -std::log1p(-ac) / component.unitDistance;
              glm::dvec3 cc(component.red(vc), component.green(vc), component.blue(vc));
              if (component.shading.enabled)
              {
                const double threshold = minimumGradient /
                  std::max(frame.scalarRange[1] - frame.scalarRange[0], 1e-300) *
                  (component.scalarRange[1] - component.scalarRange[0]);
                cc = std::isfinite(mc) && mc > threshold
                  ? shadeLights(cc, gc / mc, -ray.direction, x, component.shading, frame.lighting)
                  : shadeFlatLights(cc, x, component.shading, frame.lighting);
              }
              extinction += component.weight * sigma;
              emission += component.weight * sigma * cc;
            }
            if (extinction > 0.0)
            {
              acc.add(emission / extinction, -std::expm1(-extinction * segmentLength));
            }
            return;
          }
          const double v = field.sample(p);
          if (!std::isfinite(v))
          {
            return; // a non-finite scalar adds nothing (optical model)
          }
          double a = frame.opacity(v);
          if (a <= 0.0)
          {
            return;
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
              return;
            }
          }
          const double alpha = correctOpacity(a, segmentLength, frame.unitDistance);
          glm::dvec3 c;
          if (frame.colorComponents == 1)
          {
            // Dependent components: the colour of component 0 through the colour function.
            const double v0 = Field<T>(frame.colorVolumes[0]).sample(p);
            c = std::isfinite(v0) ? glm::dvec3(frame.red(v0), frame.green(v0), frame.blue(v0))
                                  : glm::dvec3(0.0);
          }
          else if (frame.colorComponents == 3)
          {
            // Dependent RGBA: the colour of components 0-2.
            for (int channel = 0; channel < 3; ++channel)
            {
              c[channel] = std::min(
                std::max(Field<T>(frame.colorVolumes[channel]).sample(p) * frame.colorScale, 0.0),
                1.0);
            }
          }
          else
          {
            c = glm::dvec3(frame.red(v), frame.green(v), frame.blue(v));
          }
          if (frame.shading.enabled)
          {
            const bool shaded = std::isfinite(magnitude) && magnitude > minimumGradient;
            c = shaded
              ? shadeLights(c, g / magnitude, -ray.direction, x, frame.shading, frame.lighting)
              : shadeFlatLights(c, x, frame.shading, frame.lighting);
          }
          acc.add(c, alpha);
        });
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
