// Skipping is lossless: on real data, with steep and smooth transfer functions and in
// iso-surface mode, under perspective and parallel projection, for several brick sizes, the frame
// bounded by pass 1's brick faces and leaping over invisible bricks holds the same bits as the
// frame of the same ray caster run from entry to exit without leaping, with fewer samples; with
// jittering too (each ray's own shifted lattice), at brick size 8; and leaping over cells too
// (UseCellLeaping), with fewer samples than over bricks alone.
#include "hvTestScenes.h"

#include <array>

int TestHybridVolumeLossless(int argc, char* argv[])
{
  int failures = 0;
  vtkNew<vtkRenderer> renderer;
  vtkSmartPointer<vtkRenderWindow> window = hvtest::makeWindow(160, 160);
  window->AddRenderer(renderer);
  for (const char* data : { "aneurism", "engine", "cthead8" })
  {
    vtkSmartPointer<vtkImageData> image = hvtest::readDataSet(argc, argv, data);
    if (!image)
    {
      return EXIT_FAILURE;
    }
    for (const char* tf : { "steep", "smooth", "iso" })
    {
      for (bool parallel : { false, true })
      {
        vtkIdType withoutCells = 0;
        for (int run = 0; run < 5; ++run)
        {
          const int brickSize = run < 3 ? std::array<int, 3>{ 8, 3, 16 }[run] : 8;
          const bool jitter = run == 3;
          const bool cells = run == 4;
          vtkNew<vtkHybridVolumeMapper> mapper;
          mapper->SetBrickSize(brickSize);
          mapper->SetUseJittering(jitter);
          mapper->SetUseCellLeaping(cells);
          const bool iso = std::string(tf) == "iso";
          vtkSmartPointer<vtkVolume> volume =
            hvtest::makeVolume(image, mapper, data, iso ? "steep" : tf);
          if (iso)
          {
            hvtest::makeIsoSurface(image, mapper, volume, data);
          }
          renderer->RemoveAllViewProps();
          renderer->AddVolume(volume);
          hvtest::obliqueView(renderer, parallel);

          hvtest::BoundedAndFull frames;
          hvtest::renderBoundedAndFull(window, mapper, frames);
          const vtkIdType boundedSamples = frames.boundedSamples;
          const vtkIdType fullSamples = frames.fullSamples;
          const int difference = hvtest::maxDifference(frames.full, frames.bounded);
          std::cout << data << " " << tf << (parallel ? " parallel" : " perspective")
                    << " brick size " << brickSize << (jitter ? " jittered" : "")
                    << (cells ? " cells" : "")
                    << ": max difference " << difference
                    << "/255, samples " << boundedSamples << " bounded vs " << fullSamples
                    << " entry-to-exit\n";
          if (!frames.identical() || difference != 0)
          {
            std::cerr << "  skipping changed the image (window pixels by " << difference
                      << "/255)\n";
            ++failures;
          }
          // Iso-surface mode counts shaded intersections, the same with and without skipping.
          if (iso ? boundedSamples != fullSamples : !(boundedSamples < fullSamples))
          {
            std::cerr << "  unexpected sample counts\n";
            ++failures;
          }
          // Leaping over cells too takes fewer samples than over bricks alone (same lattice).
          withoutCells = run == 0 ? boundedSamples : withoutCells;
          if (cells && !iso && !(boundedSamples < withoutCells))
          {
            std::cerr << "  cell leaping took " << boundedSamples << " samples, not fewer than "
                      << withoutCells << "\n";
            ++failures;
          }
        }
      }
    }
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
