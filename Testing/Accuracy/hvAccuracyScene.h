// Shared by the accuracy tests: one data set in a window, with the project's transfer functions,
// the standard oblique view, the window's pixels and the reference image.
#ifndef hvAccuracyScene_h
#define hvAccuracyScene_h

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkHybridVolumeImageCompare.h"
#include "vtkHybridVolumeMapper.h"
#include "vtkHybridVolumePresets.h"
#include "vtkHybridVolumeReference.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTestUtilities.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"
#include "vtkXMLImageDataReader.h"

#include <cstdio>
#include <iostream>
#include <string>

namespace hvaccuracy
{
/// A window, renderer and volume for one data set, transfer function and projection.
struct Scene
{
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkHybridVolumeMapper> mapper;
  vtkNew<vtkVolume> volume;
  vtkNew<vtkVolumeProperty> property;
  vtkSmartPointer<vtkImageData> image;

  bool load(int argc, char* argv[], const std::string& data, int size)
  {
    char* path = vtkTestUtilities::ExpandDataFileName(argc, argv, (data + ".vti").c_str());
    vtkNew<vtkXMLImageDataReader> reader;
    reader->SetFileName(path);
    delete[] path;
    reader->Update();
    this->image = reader->GetOutput();
    if (!this->image->GetPointData()->GetScalars())
    {
      std::cerr << "could not read " << data << ".vti\n";
      return false;
    }
    this->mapper->SetInputData(this->image);
    this->volume->SetMapper(this->mapper);
    this->volume->SetProperty(this->property);
    this->renderer->AddVolume(this->volume);
    this->window->SetOffScreenRendering(1);
    this->window->SetMultiSamples(0);
    this->window->SetSize(size, size);
    this->window->AddRenderer(this->renderer);
    return true;
  }

  void set(const std::string& data, const char* tf, bool parallel)
  {
    double range[2];
    this->image->GetPointData()->GetScalars()->GetRange(range);
    vtkHybridVolumePresets::ApplyTransferFunction(
      this->property, data.c_str(), range[0], range[1], tf);
    vtkHybridVolumePresets::ApplyShading(this->property);
    vtkCamera* camera = this->renderer->GetActiveCamera();
    camera->SetParallelProjection(parallel);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetPosition(0, 0, 1);
    camera->SetViewUp(0, 1, 0);
    this->renderer->ResetCamera();
    camera->Azimuth(35.0);
    camera->Elevation(25.0);
    camera->OrthogonalizeViewUp();
    this->renderer->ResetCameraClippingRange();
  }

  vtkSmartPointer<vtkImageData> render()
  {
    this->window->Render();
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(this->window);
    grab->ReadFrontBufferOff();
    grab->SetInputBufferTypeToRGB();
    grab->Update();
    vtkSmartPointer<vtkImageData> pixels = grab->GetOutput();
    return pixels;
  }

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

inline void compare(vtkImageData* a, vtkImageData* b, vtkHybridVolumeImageCompare* filter)
{
  filter->SetInputData(0, a);
  filter->SetInputData(1, b);
  filter->Update();
}
}

#endif
