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
  const glm::dmat4& worldToIndex, const glm::dmat3& gradientToWorld, double step,
  double minimumGradient, int py, float* rgb)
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
      // Segment m is [t0 + m d, t0 + (m + 1) d], the last one cut at the exit; each is sampled
      // at its midpoint and weighted by its length, so a homogeneous slab of any thickness is
      // integrated exactly.
      for (long m = 0;; ++m)
      {
        const double segmentStart = tEnter + m * step;
        if (segmentStart >= tExit)
        {
          break;
        }
        const double segmentLength = std::min(step, tExit - segmentStart);
        const double t = segmentStart + 0.5 * segmentLength;
        const glm::dvec3 p = origin + t * direction;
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
            const double a = std::min(component.opacity(vc), 1.0 - 1e-6);
            if (!(a > 0.0))
            {
              continue;
            }
            const double sigma = -std::log1p(-a) / component.unitDistance;
            glm::dvec3 cc(component.red(vc), component.green(vc), component.blue(vc));
            if (component.shading.enabled)
            {
              const double threshold =
                minimumGradient / std::max(frame.scalarRange[1] - frame.scalarRange[0], 1e-300) *
                (component.scalarRange[1] - component.scalarRange[0]);
              const glm::dvec3 g = gradientToWorld * f.centralDifference(p);
              const double magnitude = glm::length(g);
              cc = std::isfinite(magnitude) && magnitude > threshold
                ? shadeHeadlight(cc, std::abs(glm::dot(g, ray.direction)) / magnitude,
                    component.shading)
                : shadeFlat(cc, component.shading);
            }
            extinction += component.weight * sigma;
            emission += component.weight * sigma * cc;
          }
          if (extinction > 0.0)
          {
            acc.add(emission / extinction, -std::expm1(-extinction * segmentLength));
          }
          continue;
        }
        const double v = field.sample(p);
        if (!std::isfinite(v))
        {
          continue; // a non-finite scalar adds nothing (optical model)
        }
        const double a = frame.opacity(v);
        if (a <= 0.0)
        {
          continue;
        }
        const double alpha = correctOpacity(a, segmentLength, frame.unitDistance);
        glm::dvec3 c;
        if (frame.colorComponents == 1)
        {
          const double v0 = Field<T>(frame.colorVolumes[0]).sample(p);
          c = std::isfinite(v0) ? glm::dvec3(frame.red(v0), frame.green(v0), frame.blue(v0))
                                : glm::dvec3(0.0);
        }
        else if (frame.colorComponents == 3)
        {
          for (int channel = 0; channel < 3; ++channel)
          {
            c[channel] = std::min(std::max(Field<T>(frame.colorVolumes[channel]).sample(p) *
                                      frame.colorScale, 0.0), 1.0);
          }
        }
        else
        {
          c = glm::dvec3(frame.red(v), frame.green(v), frame.blue(v));
        }
        if (frame.shading.enabled)
        {
          const glm::dvec3 g = gradientToWorld * field.centralDifference(p);
          const double magnitude = glm::length(g);
          c = std::isfinite(magnitude) && magnitude > minimumGradient
            ? shadeHeadlight(c, std::abs(glm::dot(g, ray.direction)) / magnitude, frame.shading)
            : shadeFlat(c, frame.shading);
        }
        acc.add(c, alpha);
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
          referenceRow(
            field, frame, view, worldToIndex, gradientToWorld, step, minimumGradient, py, rgb);
        });
    });
  return step;
}
}
