// Cropping and clipping planes (vtkVolumeMapper's Cropping, CroppingRegionPlanes,
// CroppingRegionFlags; ClippingPlanes), on the engine in a small window:
//   --case cropping: the five flag presets (sub-volume, fence, inverted fence, cross, inverted
//     cross) against the reference (>= 40 dB), skipping lossless (bit-identical with and without
//     pass-1 bounds and leaping) and cheaper, all 27 flags the same bits as no cropping,
//     iso-surface mode cropped and lossless, cropping under a vtkVolume matrix; baseline: the
//     inverted cross.
//   --case clipping: one, two and three planes against the reference and lossless, a plane that
//     keeps nothing draws nothing, a plane through the camera, planes moved between frames (the
//     frame is cast again, not reused); baseline: two planes.
//   --case slices: PassOneMode SCALAR_SLICES honours the kept region (against the reference,
//     still skipping), and the interaction preview shows only the kept region; baseline: the
//     cropped and clipped preview.
//   --case vtk: the same scenes with vtkFixedPointVolumeRayCastMapper and
//     vtkGPUVolumeRayCastMapper (Debian's VTK): ours agrees with each, cropped and clipped, as
//     well as the reference does (within 1.5 dB: each peer's own departures from the model), and
//     against the GPU mapper our cropped image is more than 10 dB closer than our uncropped one
//     (both keep the same region).
#include "hvTestScenes.h"

#include "vtkFixedPointVolumeRayCastMapper.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkRegressionTestImage.h"
#include "vtkTransform.h"

#include <cmath>
#include <functional>

namespace
{
constexpr int WindowSize = 96;
constexpr double RequiredPSNR = 40.0;

struct Preset
{
  const char* name;
  int flags;
};
const Preset Presets[] = { { "sub-volume", VTK_CROP_SUBVOLUME }, { "fence", VTK_CROP_FENCE },
  { "inverted fence", VTK_CROP_INVERTED_FENCE }, { "cross", VTK_CROP_CROSS },
  { "inverted cross", VTK_CROP_INVERTED_CROSS } };

/// Cropping planes at fractions of the image's bounds (data coordinates), off the voxel grid.
void setCroppingPlanes(vtkVolumeMapper* mapper, vtkImageData* image)
{
  const double* b = image->GetBounds();
  const double lo = 0.31;
  const double hi = 0.68;
  mapper->SetCroppingRegionPlanes(b[0] + lo * (b[1] - b[0]), b[0] + hi * (b[1] - b[0]),
    b[2] + lo * (b[3] - b[2]), b[2] + hi * (b[3] - b[2]), b[4] + 0.27 * (b[5] - b[4]),
    b[4] + 0.71 * (b[5] - b[4]));
}

/// Up to three oblique clipping planes through the volume (world coordinates).
void setClippingPlanes(vtkVolumeMapper* mapper, vtkImageData* image, int count)
{
  mapper->RemoveAllClippingPlanes();
  const double* b = image->GetBounds();
  const double centre[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  const double normals[3][3] = { { 1.0, 0.4, 0.2 }, { -0.3, 1.0, 0.5 }, { 0.2, -0.4, -1.0 } };
  const double offsets[3] = { -20.0, -35.0, 10.0 };
  for (int i = 0; i < count; ++i)
  {
    vtkNew<vtkPlane> plane;
    plane->SetNormal(normals[i][0], normals[i][1], normals[i][2]);
    const double length = std::sqrt(normals[i][0] * normals[i][0] + normals[i][1] * normals[i][1] +
      normals[i][2] * normals[i][2]);
    double origin[3];
    for (int a = 0; a < 3; ++a)
    {
      origin[a] = centre[a] + offsets[i] * normals[i][a] / length;
    }
    plane->SetOrigin(origin);
    mapper->AddClippingPlane(plane);
  }
}

/// PSNR of image a against b (and the other figures, printed with `label`).
double psnr(vtkImageData* a, vtkImageData* b, const std::string& label)
{
  vtkNew<vtkHybridVolumeImageCompare> filter;
  hvtest::compare(a, b, filter);
  std::cout << "  " << label << ": PSNR " << filter->GetPSNR() << " dB, max "
            << filter->GetMaximumDifference() << "/255, bad " << filter->GetBadPixelFraction()
            << "\n";
  return filter->GetPSNR();
}

/// Our frame against the reference, and skipping on against off (same bits, fewer samples).
int checkFrame(hvtest::Scene& scene, const std::string& label, bool iso = false)
{
  int failures = 0;
  hvtest::BoundedAndFull frames;
  hvtest::renderBoundedAndFull(scene.window, scene.mapper, frames);
  std::cout << label << ": samples " << frames.boundedSamples << " bounded vs "
            << frames.fullSamples << " entry-to-exit, rays " << scene.mapper->GetLastRaysCast()
            << "\n";
  if (!frames.identical() || hvtest::maxDifference(frames.full, frames.bounded) != 0)
  {
    std::cerr << "  " << label << ": skipping changed the image\n";
    ++failures;
  }
  if (iso ? frames.boundedSamples != frames.fullSamples
          : !(frames.boundedSamples < frames.fullSamples))
  {
    std::cerr << "  " << label << ": skipping took no fewer samples\n";
    ++failures;
  }
  if (!iso)
  {
    vtkSmartPointer<vtkImageData> reference = scene.reference(1.0 / 16.0);
    vtkSmartPointer<vtkImageData> ours = scene.render();
    if (!reference || psnr(ours, reference, "against the reference") < RequiredPSNR)
    {
      std::cerr << "  " << label << ": below " << RequiredPSNR << " dB against the reference\n";
      ++failures;
    }
  }
  return failures;
}

bool load(hvtest::Scene& scene, int argc, char* argv[])
{
  if (!scene.load(argc, argv, "engine", WindowSize))
  {
    return false;
  }
  scene.set("engine", "smooth", false);
  return true;
}

int testCropping(hvtest::Scene& scene)
{
  int failures = 0;
  scene.window->Render();
  vtkNew<vtkFloatArray> uncropped;
  scene.mapper->GetLastImage(uncropped);
  const vtkIdType uncroppedSamples = scene.mapper->GetLastSamples();
  const vtkIdType uncroppedTriangles = scene.mapper->GetLastPassOneTriangles();

  // All 27 regions kept: the same bits as no cropping.
  setCroppingPlanes(scene.mapper, scene.image);
  scene.mapper->CroppingOn();
  scene.mapper->SetCroppingRegionFlags(0x7ffffff);
  scene.window->Render();
  vtkNew<vtkFloatArray> everything;
  scene.mapper->GetLastImage(everything);
  if (everything->GetNumberOfValues() != uncropped->GetNumberOfValues() ||
    std::memcmp(everything->GetPointer(0), uncropped->GetPointer(0),
      sizeof(float) * uncropped->GetNumberOfValues()) != 0)
  {
    std::cerr << "cropping that keeps all 27 regions changed the image\n";
    ++failures;
  }

  for (const Preset& preset : Presets)
  {
    scene.mapper->SetCroppingRegionFlags(preset.flags);
    failures += checkFrame(scene, preset.name);
    // Fewer samples than uncropped; pass 1 leaves out the bricks with no kept point, and the
    // sub-volume is bounded by fewer faces (the other presets' regions have more faces).
    std::cout << "  pass 1: " << scene.mapper->GetLastPassOneTriangles() << " triangles ("
              << uncroppedTriangles << " uncropped)\n";
    if (!(scene.mapper->GetLastSamples() < uncroppedSamples))
    {
      std::cerr << "  " << preset.name << ": no fewer samples than the uncropped frame\n";
      ++failures;
    }
    if (preset.flags == VTK_CROP_SUBVOLUME &&
      !(scene.mapper->GetLastPassOneTriangles() < uncroppedTriangles))
    {
      std::cerr << "  pass 1 drew the bricks that the sub-volume crops\n";
      ++failures;
    }
  }

  // Under a vtkVolume matrix the planes move with the volume (data coordinates).
  vtkNew<vtkTransform> placement;
  placement->Translate(20.0, -10.0, 5.0);
  placement->RotateWXYZ(25.0, 0.3, 1.0, 0.2);
  scene.volume->SetUserTransform(placement);
  scene.mapper->SetCroppingRegionFlagsToFence();
  failures += checkFrame(scene, "fence under a volume matrix");
  scene.volume->SetUserTransform(nullptr);

  // Iso-surface mode: the nearest crossing inside the kept region, skipping lossless; all 27
  // flags give the uncropped image.
  hvtest::makeIsoSurface(scene.image, scene.mapper, scene.volume, "engine");
  scene.mapper->SetCroppingRegionFlags(0x7ffffff);
  scene.window->Render();
  vtkNew<vtkFloatArray> isoEverything;
  scene.mapper->GetLastImage(isoEverything);
  scene.mapper->CroppingOff();
  scene.window->Render();
  vtkNew<vtkFloatArray> isoUncropped;
  scene.mapper->GetLastImage(isoUncropped);
  if (std::memcmp(isoEverything->GetPointer(0), isoUncropped->GetPointer(0),
        sizeof(float) * isoUncropped->GetNumberOfValues()) != 0)
  {
    std::cerr << "iso-surface: cropping that keeps all 27 regions changed the image\n";
    ++failures;
  }
  scene.mapper->CroppingOn();
  scene.mapper->SetCroppingRegionFlagsToInvertedCross();
  failures += checkFrame(scene, "iso-surface, inverted cross", true);
  vtkNew<vtkFloatArray> isoCropped;
  scene.mapper->GetLastImage(isoCropped);
  if (std::memcmp(isoCropped->GetPointer(0), isoUncropped->GetPointer(0),
        sizeof(float) * isoUncropped->GetNumberOfValues()) == 0)
  {
    std::cerr << "iso-surface: cropping did not change the image\n";
    ++failures;
  }
  scene.mapper->SetBlendModeToComposite();

  // The baseline: the inverted cross.
  scene.mapper->SetCroppingRegionFlagsToInvertedCross();
  scene.window->Render();
  return failures;
}

int testClipping(hvtest::Scene& scene)
{
  int failures = 0;
  const int black[3] = { 0, 0, 0 };
  for (int count = 1; count <= 3; ++count)
  {
    setClippingPlanes(scene.mapper, scene.image, count);
    failures += checkFrame(scene, std::to_string(count) + " clipping planes");
  }

  // A plane that keeps nothing draws nothing and casts no ray.
  scene.mapper->RemoveAllClippingPlanes();
  vtkNew<vtkPlane> away;
  const double* b = scene.image->GetBounds();
  away->SetOrigin(b[1] + 1.0, 0.0, 0.0);
  away->SetNormal(1.0, 0.0, 0.0);
  scene.mapper->AddClippingPlane(away);
  scene.window->Render();
  const std::size_t covered = hvtest::coveredPixels(hvtest::readPixels(scene.window), black);
  std::cout << "a plane that keeps nothing: " << covered << " pixels drawn, "
            << scene.mapper->GetLastRaysCast() << " rays\n";
  if (covered != 0 || scene.mapper->GetLastRaysCast() != 0)
  {
    std::cerr << "  a plane that keeps nothing drew something\n";
    ++failures;
  }

  // A plane through the camera: the half of the view on its normal's side is kept.
  scene.mapper->RemoveAllClippingPlanes();
  vtkNew<vtkPlane> throughCamera;
  vtkCamera* camera = scene.renderer->GetActiveCamera();
  throughCamera->SetOrigin(camera->GetPosition());
  const double* up = camera->GetViewUp();
  throughCamera->SetNormal(up[0], up[1], up[2]);
  scene.mapper->AddClippingPlane(throughCamera);
  failures += checkFrame(scene, "a plane through the camera");

  // The camera inside the volume, a plane through it and a second one ahead: the rays start
  // inside (pass 1 cannot bound their near end), and the pieces start at the planes.
  {
    vtkNew<vtkCamera> saved;
    saved->DeepCopy(camera);
    const double centre[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
    camera->SetPosition(centre[0] - 40.0, centre[1] - 30.0, centre[2]);
    camera->SetFocalPoint(centre[0] + 60.0, centre[1] + 50.0, centre[2] + 10.0);
    camera->SetViewUp(0.0, 0.0, 1.0);
    camera->SetClippingRange(0.5, 600.0);
    throughCamera->SetOrigin(camera->GetPosition());
    throughCamera->SetNormal(0.0, 0.3, 1.0);
    vtkNew<vtkPlane> ahead;
    ahead->SetOrigin(centre[0], centre[1], centre[2]);
    ahead->SetNormal(1.0, 0.8, 0.0);
    scene.mapper->AddClippingPlane(ahead);
    failures += checkFrame(scene, "the camera inside, two planes");
    camera->DeepCopy(saved);
  }

  // Planes edited between frames: the frame is not reused, and matches the new reference.
  setClippingPlanes(scene.mapper, scene.image, 2);
  scene.window->Render();
  scene.window->Render();
  if (!scene.mapper->GetLastFrameReused())
  {
    std::cerr << "an unchanged frame was not reused\n";
    ++failures;
  }
  vtkPlane* first = scene.mapper->GetClippingPlanes()->GetItem(0);
  double origin[3];
  first->GetOrigin(origin);
  first->SetOrigin(origin[0] + 15.0, origin[1], origin[2]);
  scene.window->Render();
  if (scene.mapper->GetLastFrameReused())
  {
    std::cerr << "a frame whose clipping plane moved was reused\n";
    ++failures;
  }
  failures += checkFrame(scene, "a plane moved between frames");
  first->SetOrigin(origin);
  scene.window->Render();
  return failures;
}

/// Pixels covered (not background) in one image and not in the other, of either.
std::size_t coverageDifference(
  const std::vector<unsigned char>& a, const std::vector<unsigned char>& b)
{
  std::size_t count = 0;
  for (std::size_t i = 0; i + 2 < a.size() && i + 2 < b.size(); i += 3)
  {
    const bool inA = a[i] != 0 || a[i + 1] != 0 || a[i + 2] != 0;
    const bool inB = b[i] != 0 || b[i + 1] != 0 || b[i + 2] != 0;
    count += inA != inB ? 1 : 0;
  }
  return count;
}

int testSlices(hvtest::Scene& scene)
{
  int failures = 0;
  const int black[3] = { 0, 0, 0 };
  // Pass 1 in SCALAR_SLICES mode honours the kept region (conservatively): the frames keep
  // their accuracy and still skip.
  scene.mapper->SetPassOneModeToScalarSlices();
  setCroppingPlanes(scene.mapper, scene.image);
  scene.mapper->CroppingOn();
  for (const Preset& preset : { Presets[0], Presets[4] })
  {
    scene.mapper->SetCroppingRegionFlags(preset.flags);
    scene.window->Render();
    failures += checkFrame(scene, std::string("slices, ") + preset.name);
  }
  scene.mapper->CroppingOff();
  setClippingPlanes(scene.mapper, scene.image, 2);
  failures += checkFrame(scene, "slices, 2 clipping planes");
  scene.mapper->SetPassOneModeToBrickFaces();

  // The preview shows the kept region: nothing for a plane that keeps nothing, and about the
  // pixels of the ray-cast image otherwise.
  auto preview = [&]()
  {
    scene.mapper->SetInteractiveMode(vtkHybridVolumeMapper::INTERACTIVE_ALWAYS_PREVIEW);
    scene.window->Render();
    std::vector<unsigned char> pixels = hvtest::readPixels(scene.window);
    scene.mapper->SetInteractiveMode(vtkHybridVolumeMapper::INTERACTIVE_NEVER_PREVIEW);
    return pixels;
  };
  scene.mapper->RemoveAllClippingPlanes();
  const std::vector<unsigned char> uncroppedPreview = preview();
  vtkNew<vtkPlane> away;
  const double* b = scene.image->GetBounds();
  away->SetOrigin(b[1] + 1.0, 0.0, 0.0);
  away->SetNormal(1.0, 0.0, 0.0);
  scene.mapper->AddClippingPlane(away);
  const std::size_t nothing = hvtest::coveredPixels(preview(), black);
  std::cout << "preview with a plane that keeps nothing: " << nothing << " pixels drawn\n";
  if (nothing != 0)
  {
    std::cerr << "  the preview drew what a clipping plane removes\n";
    ++failures;
  }
  scene.mapper->RemoveAllClippingPlanes();
  setClippingPlanes(scene.mapper, scene.image, 1);
  scene.mapper->CroppingOn();
  scene.mapper->SetCroppingRegionFlagsToSubVolume();
  scene.window->Render();
  const std::vector<unsigned char> rayCast = hvtest::readPixels(scene.window);
  const std::vector<unsigned char> croppedPreview = preview();
  const std::size_t covered = hvtest::coveredPixels(rayCast, black);
  const std::size_t differ = coverageDifference(rayCast, croppedPreview);
  const std::size_t differUncropped = coverageDifference(rayCast, uncroppedPreview);
  std::cout << "cropped and clipped preview: " << differ << " pixels covered differently from "
            << "the ray-cast frame (" << covered << " covered), " << differUncropped
            << " for the uncropped preview\n";
  if (!(differ * 10 < covered) || !(differ * 4 < differUncropped))
  {
    std::cerr << "  the preview does not show the kept region\n";
    ++failures;
  }
  // The baseline: that preview.
  scene.mapper->SetInteractiveMode(vtkHybridVolumeMapper::INTERACTIVE_ALWAYS_PREVIEW);
  scene.window->Render();
  return failures;
}

/// Our image, VTK's fixed-point and GPU mappers' images of the current settings of `scene`'s
/// mapper (cropping and clipping copied).
struct PeerImages
{
  vtkSmartPointer<vtkImageData> ours;
  vtkSmartPointer<vtkImageData> fixedPoint;
  vtkSmartPointer<vtkImageData> gpu;
};

PeerImages renderPeers(hvtest::Scene& scene)
{
  PeerImages images;
  images.ours = scene.render();
  vtkNew<vtkFixedPointVolumeRayCastMapper> fixedPoint;
  fixedPoint->SetNumberOfThreads(2);
  vtkNew<vtkGPUVolumeRayCastMapper> gpu;
  gpu->SetUseJittering(0);
  for (vtkVolumeMapper* peer :
    { static_cast<vtkVolumeMapper*>(fixedPoint.Get()), static_cast<vtkVolumeMapper*>(gpu.Get()) })
  {
    peer->SetInputData(scene.image);
    peer->SetCropping(scene.mapper->GetCropping());
    peer->SetCroppingRegionPlanes(scene.mapper->GetCroppingRegionPlanes());
    peer->SetCroppingRegionFlags(scene.mapper->GetCroppingRegionFlags());
    peer->SetClippingPlanes(scene.mapper->GetClippingPlanes());
  }
  // The same step as ours (half the smallest spacing, world = data units here), one ray a pixel.
  const double step = 0.5;
  fixedPoint->SetAutoAdjustSampleDistances(0);
  fixedPoint->SetLockSampleDistanceToInputSpacing(0);
  fixedPoint->SetSampleDistance(step);
  fixedPoint->SetImageSampleDistance(1.0);
  gpu->SetAutoAdjustSampleDistances(0);
  gpu->SetLockSampleDistanceToInputSpacing(0);
  gpu->SetSampleDistance(step);
  gpu->SetImageSampleDistance(1.0);
  scene.volume->SetMapper(fixedPoint);
  images.fixedPoint = scene.render();
  scene.volume->SetMapper(gpu);
  images.gpu = scene.render();
  scene.volume->SetMapper(scene.mapper);
  return images;
}

int testPeers(hvtest::Scene& scene)
{
  int failures = 0;
  // VTK's mappers give the property a (constant) gradient opacity function when they ask for it;
  // disabled, it means the same to every mapper.
  scene.property->DisableGradientOpacityOn();
  std::cout << "uncropped\n";
  const PeerImages plain = renderPeers(scene);
  psnr(plain.ours, plain.fixedPoint, "ours vs fixed point");
  psnr(plain.ours, plain.gpu, "ours vs GPU");
  auto check = [&](const std::string& label)
  {
    std::cout << label << "\n";
    const PeerImages cropped = renderPeers(scene);
    vtkSmartPointer<vtkImageData> reference = scene.reference(1.0 / 16.0);
    if (!reference)
    {
      ++failures;
      return;
    }
    const double fixed = psnr(cropped.ours, cropped.fixedPoint, "ours vs fixed point");
    const double gpu = psnr(cropped.ours, cropped.gpu, "ours vs GPU");
    const double referenceFixed = psnr(reference, cropped.fixedPoint, "reference vs fixed point");
    const double referenceGpu = psnr(reference, cropped.gpu, "reference vs GPU");
    psnr(plain.ours, cropped.fixedPoint, "our uncropped image vs fixed point");
    const double gpuUncropped = psnr(plain.ours, cropped.gpu, "our uncropped image vs GPU");
    // Each peer departs from the model in its own ways, and cropping shows more of them: a cut
    // exposes inner surfaces whose gradient faces away from the light, which the optical model
    // shades two-sided and VTK's mappers leave dark (the 3-plane scene's few pixels of up to
    // 140/255 agree within 15/255 unshaded). Ours must agree with each about as well as the
    // model itself does.
    if (fixed < referenceFixed - 1.5 || gpu < referenceGpu - 1.5)
    {
      std::cerr << "  " << label << ": further from VTK's mappers than the reference is\n";
      ++failures;
    }
    // The region: against the closest peer (the GPU mapper, 43 dB without cropping), our
    // cropped image is far closer than our uncropped one.
    if (!(gpu > gpuUncropped + 10.0))
    {
      std::cerr << "  " << label << ": VTK's GPU mapper keeps a different region\n";
      ++failures;
    }
  };
  setCroppingPlanes(scene.mapper, scene.image);
  scene.mapper->CroppingOn();
  for (const Preset& preset : Presets)
  {
    scene.mapper->SetCroppingRegionFlags(preset.flags);
    check(preset.name);
  }
  scene.mapper->CroppingOff();
  for (int count = 1; count <= 3; ++count)
  {
    setClippingPlanes(scene.mapper, scene.image, count);
    check(std::to_string(count) + " clipping planes");
  }
  scene.mapper->RemoveAllClippingPlanes();
  return failures;
}
}

int TestHybridVolumeCropping(int argc, char* argv[])
{
  const std::string which = hvtest::option(argc, argv, "--case", "cropping");
  hvtest::Scene scene;
  if (!load(scene, argc, argv))
  {
    return EXIT_FAILURE;
  }
  int failures = 0;
  if (which == "cropping")
  {
    failures += testCropping(scene);
  }
  else if (which == "clipping")
  {
    failures += testClipping(scene);
  }
  else if (which == "slices")
  {
    failures += testSlices(scene);
  }
  else if (which == "vtk")
  {
    failures += testPeers(scene);
    return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE; // no baseline: the figures are the test
  }
  else
  {
    std::cerr << "unknown --case " << which << "\n";
    return EXIT_FAILURE;
  }
  const int result = vtkRegressionTestImage(scene.window);
  return (failures == 0 && result != vtkTesting::FAILED) ? EXIT_SUCCESS : EXIT_FAILURE;
}
