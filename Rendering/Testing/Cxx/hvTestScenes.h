// Shared set-up of the rendering tests: real data from the data folder (-D), the project's
// transfer functions, standard views, and reading the window back.
#ifndef hvTestScenes_h
#define hvTestScenes_h

#include "vtkCamera.h"
#include "vtkContourValues.h"
#include "vtkHybridVolumeMapper.h"
#include "vtkHybridVolumePresets.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTestUtilities.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkXMLImageDataReader.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace hvtest
{
/// Value of "--name value" on the command line, or `fallback`.
inline std::string option(int argc, char* argv[], const char* name, const char* fallback)
{
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::strcmp(argv[i], name) == 0)
    {
      return argv[i + 1];
    }
  }
  return fallback;
}

/// Reads <data folder>/<name>.vti (the folder from -D, else HYBRIDVOLUME_DATA); null if absent.
inline vtkSmartPointer<vtkImageData> readDataSet(int argc, char* argv[], const std::string& name)
{
  const std::string file = name + ".vti";
  char* expanded = vtkTestUtilities::ExpandDataFileName(argc, argv, file.c_str());
  std::string path = expanded;
  delete[] expanded;
  if (!std::ifstream(path).good() && std::getenv("HYBRIDVOLUME_DATA"))
  {
    path = std::string(std::getenv("HYBRIDVOLUME_DATA")) + "/" + file;
  }
  if (!std::ifstream(path).good())
  {
    std::cerr << "Data set not found: " << path << "\n";
    return nullptr;
  }
  vtkNew<vtkXMLImageDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkSmartPointer<vtkImageData> image = reader->GetOutput();
  return image;
}

/// A volume with the project's transfer function `kind` and shading for data set `name`.
inline vtkSmartPointer<vtkVolume> makeVolume(
  vtkImageData* image, vtkHybridVolumeMapper* mapper, const std::string& name, const char* kind)
{
  double range[2];
  image->GetPointData()->GetScalars()->GetRange(range);
  vtkNew<vtkVolumeProperty> property;
  vtkHybridVolumePresets::ApplyTransferFunction(property, name.c_str(), range[0], range[1], kind);
  vtkHybridVolumePresets::ApplyShading(property);
  mapper->SetInputData(image);
  auto volume = vtkSmartPointer<vtkVolume>::New();
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  return volume;
}

/// Iso-surface blending at the data set's threshold plus 1% of its range.
inline void makeIsoSurface(
  vtkImageData* image, vtkHybridVolumeMapper* mapper, vtkVolume* volume, const std::string& name)
{
  double range[2];
  image->GetPointData()->GetScalars()->GetRange(range);
  const double threshold = vtkHybridVolumePresets::GetThreshold(name.c_str(), range[0], range[1]);
  volume->GetProperty()->GetIsoSurfaceValues()->SetValue(
    0, threshold + 0.01 * (range[1] - range[0]));
  mapper->SetBlendModeToIsoSurface();
}

/// The oblique view of the tests, the same whatever the camera did before: looking down -z with
/// y up, reset to the bounds, then turned 35 degrees about up and 25 about right.
inline void obliqueView(vtkRenderer* renderer, bool parallel)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetParallelProjection(parallel);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(0.0, 0.0, 1.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  renderer->ResetCamera();
  camera->Azimuth(35.0);
  camera->Elevation(25.0);
  camera->OrthogonalizeViewUp();
  renderer->ResetCameraClippingRange();
}

/// An offscreen window of the given size without multisampling.
inline vtkSmartPointer<vtkRenderWindow> makeWindow(int width, int height)
{
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetSize(width, height);
  window->SetMultiSamples(0);
  window->SetOffScreenRendering(1);
  return window;
}

/// The window's RGB pixels after the last render (back buffer), bottom-up.
inline std::vector<unsigned char> readPixels(vtkRenderWindow* window)
{
  const int* size = window->GetSize();
  vtkNew<vtkUnsignedCharArray> pixels;
  window->GetPixelData(0, 0, size[0] - 1, size[1] - 1, 0, pixels);
  const unsigned char* p = pixels->GetPointer(0);
  return std::vector<unsigned char>(p, p + 3 * static_cast<std::size_t>(size[0]) * size[1]);
}

/// Largest absolute channel difference of two equally sized images.
inline int maxDifference(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b)
{
  int largest = a.size() == b.size() ? 0 : 255;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
  {
    largest = std::max(largest, std::abs(int(a[i]) - int(b[i])));
  }
  return largest;
}

/// Number of pixels that differ from the background colour `rgb` (0..255).
inline std::size_t coveredPixels(const std::vector<unsigned char>& image, const int rgb[3])
{
  std::size_t count = 0;
  for (std::size_t i = 0; i + 2 < image.size(); i += 3)
  {
    count += (image[i] != rgb[0] || image[i + 1] != rgb[1] || image[i + 2] != rgb[2]) ? 1 : 0;
  }
  return count;
}

/// One frame with pass-1 bounds and one of the same ray caster from entry to exit.
struct BoundedAndFull
{
  std::vector<unsigned char> bounded;
  std::vector<unsigned char> full;
  vtkIdType boundedSamples = 0;
  vtkIdType fullSamples = 0;
};

/// Renders `window` with `mapper`'s pass-1 bounds off, then on (left on).
inline BoundedAndFull renderBoundedAndFull(vtkRenderWindow* window, vtkHybridVolumeMapper* mapper)
{
  BoundedAndFull result;
  mapper->UsePassOneBoundsOff();
  window->Render();
  result.full = readPixels(window);
  result.fullSamples = mapper->GetLastSamples();
  mapper->UsePassOneBoundsOn();
  window->Render();
  result.bounded = readPixels(window);
  result.boundedSamples = mapper->GetLastSamples();
  return result;
}

/// Prints the last frame's statistics in the paper's Table 1 columns.
inline void printStatistics(const char* label, vtkHybridVolumeMapper* mapper)
{
  std::cout << label << ": #Smp " << mapper->GetLastSamplesPerRay() << ", TexRnd "
            << mapper->GetLastPassOneTime() << " s, ZbOps " << mapper->GetLastReadBackTime()
            << " s, RayCast " << mapper->GetLastRayCastTime() << " s, Total "
            << mapper->GetLastTotalTime() << " s, rays " << mapper->GetLastRaysCast()
            << ", samples " << mapper->GetLastSamples() << "\n";
}
}

#endif
