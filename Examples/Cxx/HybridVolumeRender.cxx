// Renders a volume with vtkHybridVolumeMapper, in a window or to a PNG file, and prints the
// per-pass times of the paper's Table 1.
//
//   HybridVolumeRender [volume.vti|.mha|.mhd|.nrrd] [--output image.png] [--size 512]
//                      [--transfer-function steep|smooth] [--view axis|oblique|close]
//                      [--parallel] [--no-shade] [--frames 3] [--window]
//
// Without a volume it renders aneurism.vti from the data folder (HYBRIDVOLUME_DATA, else the
// folder configured at build time); where no file is found it says so and renders a built-in
// analytic volume instead.
#include "vtkHybridVolumeMapper.h"
#include "vtkHybridVolumePresets.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMetaImageReader.h"
#include "vtkNew.h"
#include "vtkNrrdReader.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkRTAnalyticSource.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"
#include "vtkXMLImageDataReader.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

#ifndef HYBRIDVOLUME_DATA_DIR
#define HYBRIDVOLUME_DATA_DIR "../shared/data"
#endif

namespace
{
bool endsWith(const std::string& s, const std::string& suffix)
{
  return s.size() >= suffix.size() &&
    s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool fileExists(const std::string& path)
{
  return std::ifstream(path).good();
}

vtkSmartPointer<vtkImageData> readVolume(const std::string& path)
{
  vtkSmartPointer<vtkAlgorithm> reader;
  if (endsWith(path, ".vti"))
  {
    auto xml = vtkSmartPointer<vtkXMLImageDataReader>::New();
    xml->SetFileName(path.c_str());
    reader = xml;
  }
  else if (endsWith(path, ".mha") || endsWith(path, ".mhd"))
  {
    auto meta = vtkSmartPointer<vtkMetaImageReader>::New();
    meta->SetFileName(path.c_str());
    reader = meta;
  }
  else if (endsWith(path, ".nrrd") || endsWith(path, ".nhdr"))
  {
    auto nrrd = vtkSmartPointer<vtkNrrdReader>::New();
    nrrd->SetFileName(path.c_str());
    reader = nrrd;
  }
  else
  {
    std::cerr << "Unknown volume format: " << path << " (use .vti, .mha, .mhd or .nrrd)\n";
    return nullptr;
  }
  reader->Update();
  vtkImageData* image = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!image || !image->GetPointData()->GetScalars())
  {
    std::cerr << "Could not read a volume with scalars from " << path << "\n";
    return nullptr;
  }
  return image;
}

}

int main(int argc, char* argv[])
{
  std::string input;
  std::string output;
  std::string kind = "smooth";
  std::string view = "oblique";
  int size = 512;
  int frames = 3;
  bool shade = true;
  bool parallel = false;
  bool window = false;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    auto next = [&]() -> std::string
    {
      if (i + 1 >= argc)
      {
        std::cerr << arg << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (arg == "--output" || arg == "-o")
      output = next();
    else if (arg == "--size")
      size = std::max(16, std::atoi(next().c_str()));
    else if (arg == "--transfer-function")
      kind = next();
    else if (arg == "--view")
      view = next();
    else if (arg == "--frames")
      frames = std::max(1, std::atoi(next().c_str()));
    else if (arg == "--no-shade")
      shade = false;
    else if (arg == "--parallel")
      parallel = true;
    else if (arg == "--window")
      window = true;
    else if (arg == "--help" || arg == "-h")
    {
      std::cout << "usage: " << argv[0]
                << " [volume.vti|.mha|.mhd|.nrrd] [--output image.png] [--size N]"
                   " [--transfer-function steep|smooth] [--view axis|oblique|close]"
                   " [--parallel] [--no-shade] [--frames N] [--window]\n";
      return 0;
    }
    else if (!arg.empty() && arg[0] == '-')
    {
      std::cerr << "unknown option " << arg << " (see --help)\n";
      return 2;
    }
    else
      input = arg;
  }
  if (kind != "steep" && kind != "smooth")
  {
    std::cerr << "--transfer-function must be steep or smooth\n";
    return 2;
  }
  if (output.empty() && !window)
  {
    output = "hybridvolume.png";
  }

  vtkSmartPointer<vtkImageData> image;
  if (input.empty())
  {
    const char* dataDir = std::getenv("HYBRIDVOLUME_DATA");
    input = std::string(dataDir ? dataDir : HYBRIDVOLUME_DATA_DIR) + "/aneurism.vti";
  }
  if (fileExists(input))
  {
    image = readVolume(input);
    if (!image)
    {
      return 1;
    }
  }
  else
  {
    std::cout << "No data file at " << input
              << ": rendering the built-in analytic volume (vtkRTAnalyticSource, 128^3) instead.\n";
    vtkNew<vtkRTAnalyticSource> source;
    source->SetWholeExtent(-63, 64, -63, 64, -63, 64);
    source->Update();
    image = source->GetOutput();
    input = "analytic";
  }
  int dims[3];
  image->GetDimensions(dims);
  double range[2];
  image->GetPointData()->GetScalars()->GetRange(range);
  std::cout << "Volume " << input << ": " << dims[0] << " x " << dims[1] << " x " << dims[2] << ", "
            << image->GetPointData()->GetScalars()->GetDataTypeAsString() << ", range " << range[0]
            << " .. " << range[1] << "\n";

  vtkNew<vtkHybridVolumeMapper> mapper;
  mapper->SetInputData(image);
  vtkNew<vtkVolumeProperty> property;
  vtkHybridVolumePresets::ApplyTransferFunction(
    property, input.c_str(), range[0], range[1], kind.c_str());
  vtkHybridVolumePresets::ApplyShading(property);
  property->SetShade(shade);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);

  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  renderer->SetBackground(0.0, 0.0, 0.0);
  vtkNew<vtkRenderWindow> renWin;
  renWin->SetSize(size, size);
  renWin->SetMultiSamples(0);
  renWin->SetOffScreenRendering(window ? 0 : 1);
  renWin->AddRenderer(renderer);

  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetParallelProjection(parallel);
  renderer->ResetCamera();
  if (view == "oblique")
  {
    camera->Azimuth(35.0);
    camera->Elevation(25.0);
    camera->OrthogonalizeViewUp();
  }
  else if (view == "close")
  {
    camera->Azimuth(20.0);
    camera->Elevation(15.0);
    camera->OrthogonalizeViewUp();
    camera->Dolly(2.2);
  }
  renderer->ResetCameraClippingRange();

  std::cout << "frame  #Smp  TexRnd  ZbOps  RayCast  Display  Total  (seconds, " << size << "x"
            << size << ")\n";
  for (int f = 0; f < frames; ++f)
  {
    renWin->Render();
    std::printf("%5d %5.1f %7.3f %6.3f %8.3f %8.3f %6.3f\n", f, mapper->GetLastSamplesPerRay(),
      mapper->GetLastPassOneTime(), mapper->GetLastReadBackTime(), mapper->GetLastRayCastTime(),
      mapper->GetLastDisplayTime(), mapper->GetLastTotalTime());
  }
  std::cout << "rays cast " << mapper->GetLastRaysCast() << ", samples " << mapper->GetLastSamples()
            << "\n";

  if (!output.empty())
  {
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(renWin);
    grab->ReadFrontBufferOff();
    vtkNew<vtkPNGWriter> writer;
    writer->SetFileName(output.c_str());
    writer->SetInputConnection(grab->GetOutputPort());
    writer->Write();
    std::cout << "Wrote " << output << "\n";
  }
  if (window)
  {
    vtkNew<vtkRenderWindowInteractor> interactor;
    interactor->SetRenderWindow(renWin);
    interactor->Start();
  }
  return 0;
}
