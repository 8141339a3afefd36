// An opaque slab cutting through the engine and a sphere in front of it: the volume is hidden
// where the geometry is in front, rays end at the geometry's depth, and the volume shows over the
// geometry where the geometry is behind it.
#include "hvTestScenes.h"

#include "vtkActor.h"
#include "vtkCubeSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkSphereSource.h"

int TestHybridVolumeOpaqueActor(int argc, char* argv[])
{
  vtkSmartPointer<vtkImageData> image = hvtest::readDataSet(argc, argv, "engine");
  if (!image)
  {
    return EXIT_FAILURE;
  }
  vtkNew<vtkHybridVolumeMapper> mapper;
  vtkSmartPointer<vtkVolume> volume = hvtest::makeVolume(image, mapper, "engine", "smooth");
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.1, 0.1, 0.2);
  renderer->AddVolume(volume);
  vtkSmartPointer<vtkRenderWindow> window = hvtest::makeWindow(300, 300);
  window->AddRenderer(renderer);
  hvtest::obliqueView(renderer, false);

  // Without geometry first: the reference sample count.
  window->Render();
  const vtkIdType samplesAlone = mapper->GetLastSamples();

  const double* c = image->GetCenter();
  vtkNew<vtkCubeSource> slab; // a thin plate through the middle of the block, along y-z
  slab->SetCenter(c[0], c[1], c[2]);
  slab->SetXLength(6.0);
  slab->SetYLength(300.0);
  slab->SetZLength(200.0);
  vtkNew<vtkPolyDataMapper> slabMapper;
  slabMapper->SetInputConnection(slab->GetOutputPort());
  vtkNew<vtkActor> slabActor;
  slabActor->SetMapper(slabMapper);
  slabActor->GetProperty()->SetColor(0.2, 0.6, 1.0);
  renderer->AddActor(slabActor);

  vtkNew<vtkSphereSource> sphere; // in front of the block's corner, towards the camera
  sphere->SetCenter(c[0] + 60.0, c[1] + 20.0, c[2] + 90.0);
  sphere->SetRadius(25.0);
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(48);
  vtkNew<vtkPolyDataMapper> sphereMapper;
  sphereMapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> sphereActor;
  sphereActor->SetMapper(sphereMapper);
  sphereActor->GetProperty()->SetColor(0.3, 1.0, 0.3);
  renderer->AddActor(sphereActor);
  renderer->ResetCameraClippingRange();

  window->Render();
  hvtest::printStatistics("engine with geometry", mapper);
  const vtkIdType samplesWithGeometry = mapper->GetLastSamples();
  // Moving the sphere changes the depth the rays end at: the frame is cast again, not reused.
  sphereActor->SetPosition(0.0, -5.0, 0.0);
  window->Render();
  const bool recast = !mapper->GetLastFrameReused() && mapper->GetLastRaysCast() > 0;
  sphereActor->SetPosition(0.0, 0.0, 0.0);
  window->Render();
  int failures = 0;
  // Rays end at the slab: far fewer samples than without it.
  if (!(samplesWithGeometry < 0.8 * samplesAlone))
  {
    std::cerr << "samples with geometry " << samplesWithGeometry << " not below 80% of "
              << samplesAlone << "\n";
    ++failures;
  }
  if (!recast)
  {
    std::cerr << "moving opaque geometry did not make the mapper cast rays again\n";
    ++failures;
  }
  const int result = vtkRegressionTestImage(window);
  return (failures == 0 && result != vtkTesting::FAILED) ? EXIT_SUCCESS : EXIT_FAILURE;
}
