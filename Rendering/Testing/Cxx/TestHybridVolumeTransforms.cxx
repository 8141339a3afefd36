// Any volume transform and both projections (issue 4, part 5): the engine with a rotated
// direction matrix, inside a vtkVolume rotated, scaled non-uniformly and translated; and a camera
// inside the volume. --case composite|iso|preview|slices|inside picks the frame compared with its
// baseline. Every case also checks that skipping stays lossless (bounded = entry to exit within
// 1/255), and the composite cases that the image agrees with the reference integrator (which
// follows the optical model's world-space conventions) to at least 38 dB.
#include "hvTestScenes.h"

#include "vtkHybridVolumeImageCompare.h"
#include "vtkHybridVolumeReference.h"
#include "vtkMath.h"
#include "vtkMatrix3x3.h"
#include "vtkRegressionTestImage.h"
#include "vtkTransform.h"

#include <cmath>

int TestHybridVolumeTransforms(int argc, char* argv[])
{
  const std::string which = hvtest::option(argc, argv, "--case", "composite");
  vtkSmartPointer<vtkImageData> original = hvtest::readDataSet(argc, argv, "engine");
  if (!original)
  {
    return EXIT_FAILURE;
  }
  // A rotated direction matrix (20 degrees about z) and an origin away from 0.
  vtkNew<vtkImageData> image;
  image->ShallowCopy(original);
  const double c = std::cos(20.0 * vtkMath::Pi() / 180.0);
  const double s = std::sin(20.0 * vtkMath::Pi() / 180.0);
  image->SetDirectionMatrix(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0);
  image->SetOrigin(-30.0, 12.0, 5.0);

  vtkNew<vtkHybridVolumeMapper> mapper;
  vtkSmartPointer<vtkVolume> volume =
    hvtest::makeVolume(image, mapper, "engine", which == "composite" ? "steep" : "smooth");
  if (which == "iso")
  {
    hvtest::makeIsoSurface(image, mapper, volume, "engine");
  }
  if (which == "slices")
  {
    mapper->SetPassOneModeToScalarSlices();
  }
  if (which == "preview")
  {
    mapper->SetInteractiveMode(vtkHybridVolumeMapper::INTERACTIVE_ALWAYS_PREVIEW);
  }
  vtkNew<vtkTransform> transform;
  transform->Translate(40.0, -20.0, 10.0);
  transform->RotateWXYZ(30.0, 1.0, 2.0, 3.0);
  transform->Scale(1.0, 1.6, 0.7);
  volume->SetUserTransform(transform);

  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  renderer->SetBackground(0.05, 0.05, 0.1);
  vtkSmartPointer<vtkRenderWindow> window = hvtest::makeWindow(160, 160);
  window->AddRenderer(renderer);
  hvtest::obliqueView(renderer, which == "iso" || which == "slices");
  renderer->GetActiveCamera()->Zoom(1.8); // the transformed bounds' sphere is loose around it
  if (which == "inside")
  {
    // The camera at the volume's centre, looking along a diagonal, the near plane close by.
    const double* b = volume->GetBounds();
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetPosition(0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]));
    camera->SetFocalPoint(b[1], b[3], 0.5 * (b[4] + b[5]));
    camera->SetViewUp(0.0, 0.0, 1.0);
    camera->SetViewAngle(60.0);
    camera->SetClippingRange(0.5, 1000.0);
  }

  int failures = 0;
  window->Render();
  hvtest::printStatistics(which.c_str(), mapper);
  const std::vector<unsigned char> bounded = hvtest::readPixels(window);
  const int black[3] = { 13, 13, 26 };
  if (hvtest::coveredPixels(bounded, black) < 500)
  {
    std::cerr << "the volume is hardly visible\n";
    ++failures;
  }
  if (which != "preview")
  {
    hvtest::BoundedAndFull frames;
    hvtest::renderBoundedAndFull(window, mapper, frames);
    const int difference = hvtest::maxDifference(frames.full, frames.bounded);
    std::cout << "bounded vs entry-to-exit: " << difference << "/255\n";
    // The scalar slices are the paper's lossy pass 1; the others must be lossless.
    if (which != "slices" && difference > 1)
    {
      ++failures;
    }
  }
  if (which == "composite" || which == "inside")
  {
    vtkNew<vtkHybridVolumeReference> reference;
    if (!reference->Compute(renderer, volume))
    {
      return EXIT_FAILURE;
    }
    // The window holds the bounded frame: measure it with the project's error filter.
    vtkNew<vtkHybridVolumeImageCompare> compare;
    hvtest::compare(hvtest::grabImage(window), reference->GetOutput(), compare);
    const double psnr = compare->GetPSNR();
    std::cout << "against the reference: " << psnr << " dB\n";
    failures += psnr >= 38.0 ? 0 : 1;
  }
  const int result = vtkRegressionTestImage(window);
  return (failures == 0 && result != vtkTesting::FAILED) ? EXIT_SUCCESS : EXIT_FAILURE;
}
