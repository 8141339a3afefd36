// The test scenes of every C++ test suite (target hvTestScenes): real data from the data folder
// (-D), the project's presets, the oblique view, an offscreen window, reading it back and the
// reference image. One definition of each, so that the suites render a scene the same way (the
// benchmark takes the same view and presets from vtkHybridVolumePresets).
#ifndef hvTestScenes_h
#define hvTestScenes_h

#include "vtkCamera.h"
#include "vtkContourValues.h"
#include "vtkDataArray.h"
#include "vtkHybridVolumeImageCompare.h"
#include "vtkHybridVolumeMapper.h"
#include "vtkHybridVolumePresets.h"
#include "vtkHybridVolumeReference.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTestUtilities.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkPiecewiseFunction.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"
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

/// Reads <name>.vti from -D's folder, else $HYBRIDVOLUME_DATA; null if absent or without scalars.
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
  if (!image->GetPointData()->GetScalars())
  {
    std::cerr << "No point scalars in " << path << "\n";
    return nullptr;
  }
  return image;
}

/// Sets the project's transfer function `kind` for data set `name` and its shading on `property`.
inline void applyPresets(
  vtkVolumeProperty* property, vtkImageData* image, const std::string& name, const char* kind)
{
  double range[2];
  image->GetPointData()->GetScalars()->GetRange(range);
  vtkHybridVolumePresets::ApplyTransferFunction(property, name.c_str(), range[0], range[1], kind);
  vtkHybridVolumePresets::ApplyShading(property);
}

/// A volume with the project's transfer function `kind` and shading for data set `name`.
inline vtkSmartPointer<vtkVolume> makeVolume(
  vtkImageData* image, vtkHybridVolumeMapper* mapper, const std::string& name, const char* kind)
{
  vtkNew<vtkVolumeProperty> property;
  applyPresets(property, image, name, kind);
  mapper->SetInputData(image);
  auto volume = vtkSmartPointer<vtkVolume>::New();
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  return volume;
}

/// Iso-surface blending at the data set's threshold plus 1% of its range, the surface opaque.
inline void makeIsoSurface(
  vtkImageData* image, vtkHybridVolumeMapper* mapper, vtkVolume* volume, const std::string& name)
{
  double range[2];
  image->GetPointData()->GetScalars()->GetRange(range);
  const double threshold = vtkHybridVolumePresets::GetThreshold(name.c_str(), range[0], range[1]);
  const double value = threshold + 0.01 * (range[1] - range[0]);
  volume->GetProperty()->GetIsoSurfaceValues()->SetValue(0, value);
  // Opaque (the paper's surfaces): a surface has the scalar opacity at its value.
  volume->GetProperty()->GetScalarOpacity()->AddPoint(value, 1.0);
  mapper->SetBlendModeToIsoSurface();
}

/// The oblique view of the tests and the benchmark (vtkHybridVolumePresets::ApplyObliqueView).
inline void obliqueView(vtkRenderer* renderer, bool parallel)
{
  vtkHybridVolumePresets::ApplyObliqueView(renderer, parallel);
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

/// The window's RGB pixels as an image for the error filter (re-rendered, back buffer).
inline vtkSmartPointer<vtkImageData> grabImage(vtkRenderWindow* window)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->SetInputBufferTypeToRGB();
  grab->Update();
  vtkSmartPointer<vtkImageData> pixels = grab->GetOutput();
  return pixels;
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
  vtkNew<vtkFloatArray> boundedImage; ///< the mapper's own float image (GetLastImage)
  vtkNew<vtkFloatArray> fullImage;
  vtkIdType boundedSamples = 0;
  vtkIdType fullSamples = 0;

  /// True where the two float images hold the same bits.
  bool identical() const
  {
    const vtkIdType n = this->fullImage->GetNumberOfValues();
    return n > 0 && n == this->boundedImage->GetNumberOfValues() &&
      std::memcmp(this->fullImage->GetPointer(0), this->boundedImage->GetPointer(0),
        sizeof(float) * static_cast<std::size_t>(n)) == 0;
  }
};

/// Renders `window` with every skip of `mapper` off (pass-1 bounds, empty-space leaping), then
/// with both on (left on).
inline void renderBoundedAndFull(
  vtkRenderWindow* window, vtkHybridVolumeMapper* mapper, BoundedAndFull& result)
{
  mapper->UsePassOneBoundsOff();
  mapper->UseEmptySpaceLeapingOff();
  window->Render();
  result.full = readPixels(window);
  result.fullSamples = mapper->GetLastSamples();
  mapper->GetLastImage(result.fullImage);
  mapper->UsePassOneBoundsOn();
  mapper->UseEmptySpaceLeapingOn();
  window->Render();
  result.bounded = readPixels(window);
  result.boundedSamples = mapper->GetLastSamples();
  mapper->GetLastImage(result.boundedImage);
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

/// Runs `filter` on image `a` against reference `b`; read its RMSE, PSNR, ... after.
inline void compare(vtkImageData* a, vtkImageData* b, vtkHybridVolumeImageCompare* filter)
{
  filter->SetInputData(0, a);
  filter->SetInputData(1, b);
  filter->Update();
}

/// The PSNR of image `a` against `b` (dB, vtkHybridVolumeImageCompare; infinite where equal).
inline double psnr(vtkImageData* a, vtkImageData* b)
{
  vtkNew<vtkHybridVolumeImageCompare> filter;
  compare(a, b, filter);
  return filter->GetPSNR();
}

/// One data set in its own window, with the presets, the oblique view and its reference image.
struct Scene
{
  vtkSmartPointer<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkHybridVolumeMapper> mapper;
  vtkNew<vtkVolume> volume;
  vtkNew<vtkVolumeProperty> property;
  vtkSmartPointer<vtkImageData> image;

  /// Reads data set `name` into a `size` x `size` window; false if it cannot be read.
  bool load(int argc, char* argv[], const std::string& name, int size)
  {
    this->image = readDataSet(argc, argv, name);
    if (!this->image)
    {
      return false;
    }
    this->mapper->SetInputData(this->image);
    this->volume->SetMapper(this->mapper);
    this->volume->SetProperty(this->property);
    this->renderer->AddVolume(this->volume);
    this->window = makeWindow(size, size);
    this->window->AddRenderer(this->renderer);
    return true;
  }

  /// Applies transfer function `kind` of data set `name` and the oblique view.
  void set(const std::string& name, const char* kind, bool parallel)
  {
    applyPresets(this->property, this->image, name, kind);
    obliqueView(this->renderer, parallel);
  }

  /// Renders the window and returns its pixels.
  vtkSmartPointer<vtkImageData> render()
  {
    this->window->Render();
    return grabImage(this->window);
  }

  /// The optical model's image of the scene, step `stepFraction` x smallest spacing; null on error.
  vtkSmartPointer<vtkImageData> reference(double stepFraction)
  {
    vtkNew<vtkHybridVolumeReference> reference;
    reference->SetStepFraction(stepFraction);
    if (!reference->Compute(this->renderer, this->volume))
    {
      return nullptr;
    }
    vtkSmartPointer<vtkImageData> result = reference->GetOutput();
    return result;
  }
};
}

#endif
