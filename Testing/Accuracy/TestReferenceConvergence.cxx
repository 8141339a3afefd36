// Halving the reference's step changes its image by less than 0.1/255 RMSE on a real case: the
// aneurism with the smooth transfer function, shaded, 128x128, perspective (one of the cases the
// optical model measured; strongly shaded ones converge only linearly, see optical-model.md).
#include "hvTestScenes.h"

#include <cstdio>

using namespace hvtest;

int TestReferenceConvergence(int argc, char* argv[])
{
  Scene scene;
  if (!scene.load(argc, argv, "aneurism", 128))
  {
    return 1;
  }
  scene.set("aneurism", "smooth", false);
  scene.window->Render(); // the camera and window as the renderer has them
  vtkSmartPointer<vtkImageData> coarse = scene.reference(1.0 / 16.0);
  vtkSmartPointer<vtkImageData> fine = scene.reference(1.0 / 32.0);
  if (!coarse || !fine)
  {
    return 1;
  }
  vtkNew<vtkHybridVolumeImageCompare> filter;
  compare(coarse, fine, filter);
  std::printf("aneurism smooth 128x128: reference 1/16 against 1/32: RMSE %.3f/255, max %.2f/255\n",
    255.0 * filter->GetRMSE(), filter->GetMaximumDifference());
  return 255.0 * filter->GetRMSE() < 0.1 ? 0 : 1;
}
