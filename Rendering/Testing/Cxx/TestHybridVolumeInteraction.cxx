// Interaction (paper section 4, Figure 6), driven through a vtkRenderWindowInteractor: while the
// user drags (an interactive render) the window shows pass 1's composited slices and casts no
// rays; the still frame after the release casts rays. --frame preview|still picks which frame is
// compared with the baseline. Also: a transfer-function edit shows the preview when asked to.
#include "hvTestScenes.h"

#include "vtkCommand.h"
#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindowInteractor.h"

int TestHybridVolumeInteraction(int argc, char* argv[])
{
  const bool comparePreview = hvtest::option(argc, argv, "--frame", "preview") == "preview";
  vtkSmartPointer<vtkImageData> image = hvtest::readDataSet(argc, argv, "engine");
  if (!image)
  {
    return EXIT_FAILURE;
  }
  vtkNew<vtkHybridVolumeMapper> mapper;
  vtkSmartPointer<vtkVolume> volume = hvtest::makeVolume(image, mapper, "engine", "smooth");
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  vtkSmartPointer<vtkRenderWindow> window = hvtest::makeWindow(200, 200);
  window->AddRenderer(renderer);
  hvtest::obliqueView(renderer, false);
  vtkNew<vtkRenderWindowInteractor> interactor;
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  interactor->SetInteractorStyle(style);
  interactor->SetRenderWindow(window);
  interactor->Initialize();

  int failures = 0;
  auto expect = [&](bool ok, const std::string& what)
  {
    std::cout << (ok ? "ok   " : "FAIL ") << what << "\n";
    failures += ok ? 0 : 1;
  };

  // A still frame first.
  window->Render();
  expect(
    !mapper->GetLastFrameWasPreview() && mapper->GetLastRaysCast() > 0, "still frame: rays cast");

  // Press, drag: the style renders interactively (DesiredUpdateRate 15).
  interactor->SetEventInformation(100, 100);
  interactor->InvokeEvent(vtkCommand::LeftButtonPressEvent);
  interactor->SetEventInformation(106, 103);
  interactor->InvokeEvent(vtkCommand::MouseMoveEvent);
  expect(window->GetDesiredUpdateRate() >= mapper->GetInteractiveUpdateRate(),
    "dragging: the window asks for interactive frames");
  expect(mapper->GetLastFrameWasPreview() && mapper->GetLastRaysCast() == 0 &&
      mapper->GetLastSamples() == 0,
    "interactive frame: the preview, no rays");
  int result = vtkTesting::PASSED;
  if (comparePreview)
  {
    // The comparison renders the window again; that frame must be the preview too, whichever
    // of the preview and the ray-cast frame was measured the faster.
    mapper->SetInteractiveMode(vtkHybridVolumeMapper::INTERACTIVE_ALWAYS_PREVIEW);
    result = vtkRegressionTestImage(window);
    mapper->SetInteractiveMode(vtkHybridVolumeMapper::INTERACTIVE_AUTO);
    expect(mapper->GetLastFrameWasPreview(), "the compared frame is the preview");
  }

  const double previewSeconds = mapper->GetLastTotalTime();

  // Release: the style renders the still frame.
  interactor->InvokeEvent(vtkCommand::LeftButtonReleaseEvent);
  expect(!mapper->GetLastFrameWasPreview() && mapper->GetLastRaysCast() > 0,
    "still frame after the release: rays cast");
  double stillSeconds = mapper->GetLastTotalTime();

  if (!comparePreview)
  {
    result = vtkRegressionTestImage(window);
    // The regression test may render again; a frame that casts rays is the still time the mapper
    // compares the next preview with (a reused image is not).
    if (!mapper->GetLastFrameReused() && !mapper->GetLastFrameWasPreview())
    {
      stillSeconds = mapper->GetLastTotalTime();
    }
  }

  // The next drag previews again only if the preview was the faster of the two (on a CPU-only
  // OpenGL the rays can be faster than pass 1's slices).
  interactor->SetEventInformation(100, 100);
  interactor->InvokeEvent(vtkCommand::LeftButtonPressEvent);
  interactor->SetEventInformation(104, 102);
  interactor->InvokeEvent(vtkCommand::MouseMoveEvent);
  const bool previewed = mapper->GetLastFrameWasPreview() != 0;
  std::cout << "preview " << previewSeconds << " s, still " << stillSeconds << " s: the next "
            << "interactive frame " << (previewed ? "previews" : "casts rays") << "\n";
  expect(previewed == (previewSeconds <= stillSeconds),
    "second drag: preview exactly when the preview was faster");
  interactor->InvokeEvent(vtkCommand::LeftButtonReleaseEvent);
  double lastPreview = previewSeconds;

  // The forced modes and the preview after a transfer-function edit.
  mapper->SetInteractiveMode(vtkHybridVolumeMapper::INTERACTIVE_ALWAYS_PREVIEW);
  window->Render();
  expect(mapper->GetLastFrameWasPreview(), "INTERACTIVE_ALWAYS_PREVIEW: preview");
  lastPreview = mapper->GetLastTotalTime();
  mapper->SetInteractiveMode(vtkHybridVolumeMapper::INTERACTIVE_NEVER_PREVIEW);
  window->SetDesiredUpdateRate(30.0);
  window->Render();
  expect(!mapper->GetLastFrameWasPreview() && mapper->GetLastRaysCast() > 0,
    "INTERACTIVE_NEVER_PREVIEW while interactive: rays cast");
  mapper->SetInteractiveMode(vtkHybridVolumeMapper::INTERACTIVE_AUTO);
  window->SetDesiredUpdateRate(0.0001);
  // A volume given little render time (a level-of-detail application's way) is interactive too:
  // it previews where the preview was the faster.
  // A frame that casts rays (not one that reuses the last image, which takes no time to speak
  // of): its time is the one the mapper compares the preview with.
  mapper->ReuseUnchangedFramesOff();
  window->Render();
  mapper->ReuseUnchangedFramesOn();
  const double lastStill = mapper->GetLastTotalTime();
  volume->SetAllocatedRenderTime(0.01, renderer);
  mapper->Render(renderer, volume);
  expect((mapper->GetLastFrameWasPreview() != 0) == (lastPreview <= lastStill),
    "allocated render time 0.01 s: interactive (preview exactly when it was the faster)");
  window->Render(); // the renderer gives the volume its share of a still frame again
  expect(!mapper->GetLastFrameWasPreview(), "still allocated time again: rays cast");
  mapper->PreviewAfterTransferFunctionEditOn();
  volume->GetProperty()->GetScalarOpacity()->AddPoint(200.0, 0.5);
  window->Render();
  expect(mapper->GetLastFrameWasPreview(), "transfer function edited: preview");
  window->Render();
  expect(!mapper->GetLastFrameWasPreview() && mapper->GetLastRaysCast() > 0,
    "next frame without an edit: rays cast");
  return (failures == 0 && result != vtkTesting::FAILED) ? EXIT_SUCCESS : EXIT_FAILURE;
}
