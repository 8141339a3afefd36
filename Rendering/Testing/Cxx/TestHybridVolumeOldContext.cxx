// A window whose OpenGL context is older than 3.2 (run with MESA_GL_VERSION_OVERRIDE=3.1): the
// mapper reports it through vtkErrorMacro, draws nothing and does not crash. Skipped (code 125)
// where the driver ignores the override.
#include "hvTestScenes.h"

#include "vtkOpenGLRenderWindow.h"
#include "vtkTestErrorObserver.h"
#include "vtkUnsignedCharArray.h"

int TestHybridVolumeOldContext(int, char*[])
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(8, 8, 8);
  vtkNew<vtkUnsignedCharArray> scalars;
  scalars->SetNumberOfTuples(512);
  scalars->Fill(200);
  image->GetPointData()->SetScalars(scalars);

  vtkNew<vtkHybridVolumeMapper> mapper;
  vtkSmartPointer<vtkVolume> volume = hvtest::makeVolume(image, mapper, "box", "steep");
  vtkNew<vtkTest::ErrorObserver> errors;
  mapper->AddObserver(vtkCommand::ErrorEvent, errors);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  vtkSmartPointer<vtkRenderWindow> window = hvtest::makeWindow(32, 32);
  window->AddRenderer(renderer);
  renderer->ResetCamera();
  window->Render();

  int major = 0;
  int minor = 0;
  static_cast<vtkOpenGLRenderWindow*>(window.Get())->GetOpenGLVersion(major, minor);
  std::cout << "context version " << major << "." << minor << "\n";
  if (major > 3 || (major == 3 && minor >= 2))
  {
    std::cout << "the driver gave a 3.2+ context: nothing to test here\n";
    return 125;
  }
  const std::string message = errors->GetError() ? errors->GetErrorMessage() : "";
  std::cout << "error: " << message << "\n";
  const int black[3] = { 0, 0, 0 };
  const bool drawn = hvtest::coveredPixels(hvtest::readPixels(window), black) != 0;
  return (message.find("OpenGL 3.2") != std::string::npos && !drawn) ? EXIT_SUCCESS : EXIT_FAILURE;
}
