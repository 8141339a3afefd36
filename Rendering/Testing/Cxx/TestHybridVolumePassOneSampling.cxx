// View-independent sampling in pass 1 (paper section 2.1, Figure 2), PassOneMode SCALAR_SLICES:
// a plate one voxel thick (visible where |x - 16| <= 0.3) seen from oblique views. With the
// interpolated slices (bound 0.5 voxel under parallel projection; 0.4 on the central ray under
// perspective, at most 0.4 / cos(21.3 degrees) = 0.43 on the others) every pixel whose ray runs
// through the plate for longer than the bound gets a first hit, on the plate; with the plain stack
// many are missed (counted and printed). Crossings shortened below the bound by the volume's faces
// are counted apart. The conservative BRICK_FACES mode misses none either.
#include "hvTestScenes.h"

#include <cmath>

#include "hvRayGeometry.h"

#include "vtkFloatArray.h"
#include "vtkPiecewiseFunction.h"
#include "vtkUnsignedCharArray.h"

namespace
{
glm::dvec3 displayToWorld(vtkRenderer* renderer, double x, double y, double depth)
{
  renderer->SetDisplayPoint(x, y, depth);
  renderer->DisplayToWorld();
  const double* w = renderer->GetWorldPoint();
  return glm::dvec3(w[0], w[1], w[2]) / w[3];
}
}

int TestHybridVolumePassOneSampling(int, char*[])
{
  const int n = 33;
  vtkNew<vtkImageData> plate;
  plate->SetDimensions(n, n, n);
  vtkNew<vtkUnsignedCharArray> scalars;
  scalars->SetNumberOfTuples(n * n * n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        scalars->SetValue(i + n * (j + n * k), i == 16 ? 200 : 0);
  plate->GetPointData()->SetScalars(scalars);

  vtkNew<vtkHybridVolumeMapper> mapper;
  vtkSmartPointer<vtkVolume> volume = hvtest::makeVolume(plate, mapper, "plate", "steep");
  vtkNew<vtkPiecewiseFunction> opacity; // visible where 200 (1 - |x - 16|) > 140
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(140.0, 0.0);
  opacity->AddPoint(140.01, 1.0);
  opacity->AddPoint(255.0, 1.0);
  volume->GetProperty()->SetScalarOpacity(opacity);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  const int size = 96;
  vtkSmartPointer<vtkRenderWindow> window = hvtest::makeWindow(size, size);
  window->AddRenderer(renderer);

  int failures = 0;
  vtkNew<vtkFloatArray> first;
  vtkNew<vtkFloatArray> last;
  // Views turned about y by 20..44 degrees from the z stack: along a ray the plate's visible part
  // is 0.6 / sin(angle) long, the plain stack's slices 1 / cos(angle) apart.
  for (bool parallel : { true, false })
  {
    for (double angle : { 20.0, 30.0, 36.0, 40.0, 44.0 })
    {
      vtkCamera* camera = renderer->GetActiveCamera();
      camera->SetParallelProjection(parallel);
      camera->SetFocalPoint(16, 16, 16);
      camera->SetPosition(16, 16, 17);
      camera->SetViewUp(0, 1, 0);
      renderer->ResetCamera();
      camera->Azimuth(angle);
      camera->Elevation(7.0);
      camera->OrthogonalizeViewUp();
      renderer->ResetCameraClippingRange();
      int crossing = 0;
      int missed[3] = { 0, 0, 0 };
      int shortMissed = 0;
      int offPlate = 0;
      const double bound = parallel ? 0.5 : 0.4 / std::cos(21.3 * 3.14159265358979 / 180.0);
      for (int mode = 0; mode < 3; ++mode) // view-independent, plain stack, brick ranges
      {
        mapper->SetPassOneMode(
          mode == 2 ? vtkHybridVolumeMapper::BRICK_FACES : vtkHybridVolumeMapper::SCALAR_SLICES);
        mapper->SetViewIndependentSampling(mode == 0);
        mapper->SetPassOneSampleBound(parallel ? 0.5 : 0.4);
        window->Render();
        mapper->GetLastHitDepths(first, last);
        if (first->GetNumberOfTuples() != size * size)
        {
          std::cerr << "no pass-1 depths\n";
          return EXIT_FAILURE;
        }
        crossing = 0;
        for (int py = 0; py < size; ++py)
        {
          for (int px = 0; px < size; ++px)
          {
            const glm::dvec3 nearPoint = displayToWorld(renderer, px + 0.5, py + 0.5, 0.0);
            const glm::dvec3 farPoint = displayToWorld(renderer, px + 0.5, py + 0.5, 1.0);
            const glm::dvec3 direction = glm::normalize(farPoint - nearPoint);
            double t0 = 0.0, t1 = 0.0;
            // Shrunk by 0.02 on each side: texture filtering quantizes positions a little.
            const bool crosses = hv::clipSegmentToBox(nearPoint, direction,
              glm::dvec3(15.72, 0.0, 0.0), glm::dvec3(16.28, n - 1.0, n - 1.0), 0.0,
              glm::length(farPoint - nearPoint), t0, t1);
            if (!crosses)
            {
              continue;
            }
            const bool longer = t1 - t0 > bound;
            crossing += longer ? 1 : 0;
            const float depth = first->GetValue(py * size + px);
            if (!std::isfinite(depth))
            {
              // Every mode is judged on the crossings longer than the bound; the view-independent
              // slices' misses of shorter ones are counted apart.
              if (longer)
              {
                ++missed[mode];
              }
              else if (mode == 0)
              {
                ++shortMissed;
              }
              continue;
            }
            // The point of the pixel's ray at that eye depth (distance along the camera's
            // direction of projection from its position).
            const double* eye = camera->GetPosition();
            const double* dop = camera->GetDirectionOfProjection();
            const glm::dvec3 forward(dop[0], dop[1], dop[2]);
            const double nearDepth = glm::dot(nearPoint - glm::dvec3(eye[0], eye[1], eye[2]), forward);
            const glm::dvec3 hit =
              nearPoint + (depth - nearDepth) / glm::dot(direction, forward) * direction;
            if (mode == 0 && std::abs(hit.x - 16.0) > 0.32)
            {
              ++offPlate;
            }
          }
        }
      }
      std::printf("%s %4.1f deg: %d pixels cross the plate over more than %.2f voxel; missed: %d "
                  "view-independent (and %d shorter crossings), %d plain stack, %d brick ranges; "
                  "%d view-independent hits off the plate\n",
        parallel ? "parallel   " : "perspective", angle, crossing, bound, missed[0], shortMissed,
        missed[1], missed[2], offPlate);
      failures += (crossing > 100 && missed[0] == 0 && missed[2] == 0 && offPlate == 0) ? 0 : 1;
    }
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
