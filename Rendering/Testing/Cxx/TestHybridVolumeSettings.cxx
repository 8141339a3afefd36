// Each setting of vtkHybridVolumeMapper has the effect it documents, PrintSelf reports it, and
// ReleaseGraphicsResources leaves the mapper able to render the same image again.
#include "hvTestScenes.h"

#include "vtkPiecewiseFunction.h"
#include "vtkTransform.h"

#include <sstream>

int TestHybridVolumeSettings(int argc, char* argv[])
{
  vtkSmartPointer<vtkImageData> image = hvtest::readDataSet(argc, argv, "cthead8");
  if (!image)
  {
    return EXIT_FAILURE;
  }
  int failures = 0;
  auto expect = [&](bool ok, const std::string& what)
  {
    std::cout << (ok ? "ok   " : "FAIL ") << what << "\n";
    failures += ok ? 0 : 1;
  };
  vtkNew<vtkHybridVolumeMapper> mapper;
  vtkSmartPointer<vtkVolume> volume = hvtest::makeVolume(image, mapper, "cthead8", "steep");
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  vtkSmartPointer<vtkRenderWindow> window = hvtest::makeWindow(128, 128);
  window->AddRenderer(renderer);
  hvtest::obliqueView(renderer, false);

  // Defaults.
  expect(mapper->GetSampleDistance() == 0.0 && mapper->GetSliceDistance() == 1 &&
      mapper->GetAlphaTestThreshold() == 0.0 && mapper->GetEarlyRayTerminationOpacity() == 1.0 - 0.5 / 255.0 &&
      mapper->GetNumberOfThreads() == 0 && mapper->GetUsePassOneBounds() == 1 &&
      mapper->GetRefinementThreshold() == 1.0 / 16.0 &&
      mapper->GetPassOneMode() == vtkHybridVolumeMapper::BRICK_FACES &&
      mapper->GetBrickSize() == 8 && mapper->GetUseEmptySpaceLeaping() == 1 &&
      mapper->GetUseCellLeaping() == 0 &&
      mapper->GetViewIndependentSampling() == 1 && mapper->GetPassOneSampleBound() == 0.5 &&
      mapper->GetInteractiveMode() == vtkHybridVolumeMapper::INTERACTIVE_AUTO &&
      mapper->GetInteractiveUpdateRate() == 1.0 &&
      mapper->GetPreviewAfterTransferFunctionEdit() == 0 && mapper->GetCullingFunction() == nullptr,
    "defaults: automatic step, slice distance 1, threshold 0, termination 1 - 0.5/255, all "
    "threads");
  window->Render();
  const std::vector<unsigned char> reference = hvtest::readPixels(window);
  const vtkIdType referenceSamples = mapper->GetLastSamples();
  expect(mapper->GetLastSampleDistance() == 0.5, "automatic step: half the smallest spacing (0.5)");
  expect(std::abs(mapper->GetLastSamplesPerRay() -
           double(mapper->GetLastSamples()) / double(mapper->GetLastRaysCast())) < 1e-12,
    "samples per ray = samples / rays");
  expect(mapper->GetLastTotalTime() >= mapper->GetLastRayCastTime() &&
      mapper->GetLastRayCastTime() > 0.0 && mapper->GetLastPassOneTime() > 0.0,
    "times: total covers the ray casting; pass 1 and ray casting took time");

  // A frame that repeats the last one reuses its image; any change of camera, transfer function
  // or setting casts rays again; with reuse off every frame casts rays.
  window->Render();
  expect(mapper->GetLastFrameReused() && mapper->GetLastRaysCast() == 0 &&
      hvtest::maxDifference(hvtest::readPixels(window), reference) == 0,
    "unchanged frame: image reused, no rays, same pixels");
  renderer->GetActiveCamera()->Azimuth(1.0);
  window->Render();
  expect(!mapper->GetLastFrameReused() && mapper->GetLastRaysCast() > 0,
    "camera moved: rays cast again");
  renderer->GetActiveCamera()->Azimuth(-1.0);
  window->Render();
  // (The edit is undone from a copy: the function may already have a node at 250.)
  vtkNew<vtkPiecewiseFunction> saved;
  saved->DeepCopy(volume->GetProperty()->GetScalarOpacity());
  volume->GetProperty()->GetScalarOpacity()->AddPoint(250.0, 1.0);
  window->Render();
  expect(!mapper->GetLastFrameReused() && mapper->GetLastRaysCast() > 0,
    "transfer function edited: rays cast again");
  volume->GetProperty()->GetScalarOpacity()->DeepCopy(saved);
  window->Render();
  const vtkIdType restoredSamples = mapper->GetLastSamples();
  mapper->ReuseUnchangedFramesOff();
  window->Render();
  expect(!mapper->GetLastFrameReused() && mapper->GetLastSamples() == restoredSamples,
    "reuse off: repeated frames cast rays");
  mapper->ReuseUnchangedFramesOn();

  // The automatic step follows the volume's scale (world units).
  vtkNew<vtkTransform> scale;
  scale->Scale(2.0, 2.0, 2.0);
  volume->SetUserTransform(scale);
  hvtest::obliqueView(renderer, false);
  window->Render();
  expect(mapper->GetLastSampleDistance() == 1.0, "automatic step under a 2x scale: 1.0");
  volume->SetUserTransform(nullptr);
  hvtest::obliqueView(renderer, false);

  // An explicit step is used as given; a coarser step takes fewer samples.
  mapper->SetSampleDistance(2.0);
  window->Render();
  expect(mapper->GetLastSampleDistance() == 2.0 && mapper->GetLastSamples() < referenceSamples,
    "SampleDistance 2: used, fewer samples");
  mapper->SetSampleDistance(0.0);

  // The oracle never needs more samples than were taken.
  expect(mapper->GetLastOracleSamples() > 0 && mapper->GetLastOracleSamples() <= referenceSamples &&
      mapper->GetLastOracleSamplesPerRay() <= mapper->GetLastSamplesPerRay(),
    "oracle samples: positive, at most the samples taken");

  // Refinement off: fewer samples (no sub-steps at the surfaces), a different image.
  expect(mapper->GetRefinementThreshold() == 1.0 / 16.0, "default refinement threshold 1/16");
  mapper->SetRefinementThreshold(0.0);
  window->Render();
  expect(mapper->GetLastSamples() < referenceSamples &&
      hvtest::maxDifference(hvtest::readPixels(window), reference) > 0,
    "refinement off: fewer samples, a different image");
  mapper->SetRefinementThreshold(1.0 / 16.0);

  // Early ray termination at the paper's 0.95: fewer samples; off: more.
  mapper->SetEarlyRayTerminationOpacity(0.95);
  window->Render();
  expect(mapper->GetLastSamples() < referenceSamples, "termination opacity 0.95: fewer samples");
  mapper->SetEarlyRayTerminationOpacity(1.0);
  window->Render();
  expect(mapper->GetLastSamples() > referenceSamples, "termination opacity 1: more samples");
  mapper->SetEarlyRayTerminationOpacity(1.0 - 0.5 / 255.0);

  // One thread gives the same image as all of them.
  mapper->SetNumberOfThreads(1);
  window->Render();
  expect(hvtest::maxDifference(hvtest::readPixels(window), reference) == 0 &&
      mapper->GetLastSamples() == referenceSamples,
    "one thread: identical image and samples");
  mapper->SetNumberOfThreads(0);

  // The alpha test threshold culls low-opacity material in pass 1 (smooth TF peaks at 0.6).
  double range[2];
  image->GetPointData()->GetScalars()->GetRange(range);
  vtkHybridVolumePresets::ApplyTransferFunction(
    volume->GetProperty(), "cthead8", range[0], range[1], "smooth");
  window->Render();
  const vtkIdType smoothSamples = mapper->GetLastSamples();
  const vtkIdType smoothRays = mapper->GetLastRaysCast();
  mapper->SetAlphaTestThreshold(0.3);
  window->Render();
  expect(mapper->GetLastSamples() < smoothSamples && mapper->GetLastRaysCast() < smoothRays,
    "alpha test threshold 0.3: fewer rays and samples");
  mapper->SetAlphaTestThreshold(0.0);
  vtkHybridVolumePresets::ApplyTransferFunction(
    volume->GetProperty(), "cthead8", range[0], range[1], "steep");

  // Coarser bricks bound the rays less tightly: more samples, the same image; leaping off: more
  // samples, the same image, no brick leapt.
  window->Render();
  expect(mapper->GetLastBricksLeapt() > 0 && mapper->GetLastPassOneTriangles() > 0,
    "defaults: bricks leapt, brick faces drawn");
  mapper->SetBrickSize(32);
  window->Render();
  expect(mapper->GetLastSamples() > referenceSamples &&
      hvtest::maxDifference(hvtest::readPixels(window), reference) == 0,
    "brick size 32: more samples, same image");
  mapper->SetBrickSize(8);
  mapper->UseEmptySpaceLeapingOff();
  window->Render();
  expect(mapper->GetLastSamples() > referenceSamples && mapper->GetLastBricksLeapt() == 0 &&
      hvtest::maxDifference(hvtest::readPixels(window), reference) == 0,
    "leaping off: more samples, same image");
  mapper->UseEmptySpaceLeapingOn();
  mapper->UseCellLeapingOn();
  window->Render();
  expect(mapper->GetLastSamples() < referenceSamples &&
      hvtest::maxDifference(hvtest::readPixels(window), reference) == 0,
    "cell leaping: fewer samples, same image");
  mapper->UseCellLeapingOff();
  window->Render();
  expect(mapper->GetLastSamples() == referenceSamples &&
      hvtest::maxDifference(hvtest::readPixels(window), reference) == 0,
    "cell leaping off again: the samples and the image of the default");

  // The paper's own pass 1 (scalar slices) bounds the rays too: fewer samples than entry to exit,
  // nearly the same image on this data (it may miss thin material between slices).
  mapper->SetPassOneModeToScalarSlices();
  window->Render();
  const vtkIdType sliceSamples = mapper->GetLastSamples();
  const std::vector<unsigned char> slices = hvtest::readPixels(window);
  std::size_t differing = 0;
  for (std::size_t i = 0; i < slices.size(); i += 3)
  {
    int largest = 0;
    for (int c = 0; c < 3; ++c)
    {
      largest = std::max(largest, std::abs(int(slices[i + c]) - int(reference[i + c])));
    }
    differing += largest > 2 ? 1 : 0;
  }
  const double fraction = double(differing) / double(slices.size() / 3);
  mapper->UsePassOneBoundsOff();
  window->Render();
  expect(sliceSamples < mapper->GetLastSamples() && fraction < 0.005,
    "SCALAR_SLICES: fewer samples than entry to exit; " + std::to_string(100.0 * fraction) +
      "% of pixels more than 2/255 from the lossless image (< 0.5%)");
  mapper->UsePassOneBoundsOn();
  mapper->SetPassOneModeToBrickRanges();

  // Clamped ranges.
  mapper->SetAlphaTestThreshold(7.0);
  mapper->SetSliceDistance(0);
  expect(mapper->GetAlphaTestThreshold() == 1.0 && mapper->GetSliceDistance() == 1,
    "settings clamp to their ranges");
  mapper->SetAlphaTestThreshold(0.0);

  // PrintSelf reports the settings and the statistics.
  mapper->SetSliceDistance(3);
  std::ostringstream printed;
  mapper->Print(printed);
  for (const char* word :
    { "SampleDistance", "SliceDistance: 3", "AlphaTestThreshold", "EarlyRayTerminationOpacity",
      "NumberOfThreads", "UsePassOneBounds", "LastRayCastTime", "LastSamplesPerRay" })
  {
    expect(printed.str().find(word) != std::string::npos, std::string("PrintSelf: ") + word);
  }
  mapper->SetSliceDistance(1);

  // Releasing the graphics resources, then rendering again: the same image.
  mapper->ReleaseGraphicsResources(window);
  window->Render();
  expect(hvtest::maxDifference(hvtest::readPixels(window), reference) == 0,
    "after ReleaseGraphicsResources: identical image");
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
