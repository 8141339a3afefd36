// Renders a volume with vtkHybridVolumeMapper, in a window or to a PNG file, and prints the
// per-pass times of the paper's Table 1 for each frame.
//
//   HybridVolumeRender [volume.vti|.mha|.mhd|.nrrd] [--output image.png] [--size 512]
//                      [--transfer-function steep|smooth] [--view axis|oblique|close]
//                      [--parallel] [--no-shade] [--frames 3] [--turn 0.5] [--window]
//
// The camera turns by --turn degrees about the view up between frames and reaches the chosen
// view at the last frame (the one written to the file), so that every frame casts its rays: a
// frame whose inputs are all unchanged shows the last image again (ReuseUnchangedFrames), and
// the table labels such frames "reused" (--turn 0 shows it). The summary line is that of the
// last frame that cast rays.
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
#include <chrono>
#include <cstdio>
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
  double turn = 0.5;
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
    else if (arg == "--turn")
      turn = std::atof(next().c_str());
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
                   " [--parallel] [--no-shade] [--frames N] [--turn DEGREES] [--window]\n"
                   "  --turn: the camera turns this much about the view up between frames and\n"
                   "  reaches the view at the last frame (default 0.5; 0: a fixed camera, whose\n"
                   "  frames after the first reuse the first image)\n";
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
  // Start (frames - 1) turns before the view, so that the last frame is at the view itself.
  camera->Azimuth((frames - 1) * turn);
  renderer->ResetCameraClippingRange();

  std::cout << "frame  kind      render s  #Smp  TexRnd  ZbOps  RayCast  Display  Total  (seconds, "
            << size << "x" << size << ", camera turning " << turn << " degrees a frame)\n";
  struct RayCastFrame
  {
    int index = -1;
    vtkIdType rays = 0;
    vtkIdType samples = 0;
    double samplesPerRay = 0.0;
    double oracleSamplesPerRay = 0.0;
  } lastRayCast;
  int reusedFrames = 0;
  for (int f = 0; f < frames; ++f)
  {
    if (f > 0 && turn != 0.0)
    {
      camera->Azimuth(-turn);
      renderer->ResetCameraClippingRange();
    }
    const auto start = std::chrono::steady_clock::now();
    renWin->Render();
    const double renderSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (mapper->GetLastFrameReused())
    {
      // Nothing was cast: the pass figures would be zeros, not this view's cost.
      ++reusedFrames;
      std::printf("%5d  %-8s %9.3f %5s %7s %6s %8s %8s %6s\n", f, "reused", renderSeconds, "-", "-",
        "-", "-", "-", "-");
      continue;
    }
    const bool preview = mapper->GetLastFrameWasPreview();
    std::printf("%5d  %-8s %9.3f %5.1f %7.3f %6.3f %8.3f %8.3f %6.3f\n", f,
      preview ? "preview" : "ray cast", renderSeconds, mapper->GetLastSamplesPerRay(),
      mapper->GetLastPassOneTime(), mapper->GetLastReadBackTime(), mapper->GetLastRayCastTime(),
      mapper->GetLastDisplayTime(), mapper->GetLastTotalTime());
    if (!preview)
    {
      lastRayCast.index = f;
      lastRayCast.rays = mapper->GetLastRaysCast();
      lastRayCast.samples = mapper->GetLastSamples();
      lastRayCast.samplesPerRay = mapper->GetLastSamplesPerRay();
      lastRayCast.oracleSamplesPerRay = mapper->GetLastOracleSamplesPerRay();
    }
  }
  if (reusedFrames > 0)
  {
    std::cout << reusedFrames << " frame(s) reused the image before them (inputs unchanged; "
              << "--turn moves the camera between frames)\n";
  }
  if (lastRayCast.index >= 0)
  {
    std::printf("last ray-cast frame (%d): rays cast %lld, samples %lld (%.1f per ray; an ideal "
                "skipper would take %.1f)\n",
      lastRayCast.index, static_cast<long long>(lastRayCast.rays),
      static_cast<long long>(lastRayCast.samples), lastRayCast.samplesPerRay,
      lastRayCast.oracleSamplesPerRay);
  }
  else
  {
    std::cout << "no frame cast rays\n";
  }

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
