// Renders an analytic ball with the installed vtkHybridVolumeMapper and checks that it drew.
#include "vtkHybridVolumeMapper.h"
#include "vtkHybridVolumePresets.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <iostream>

int main()
{
  const int n = 32;
  vtkNew<vtkImageData> image;
  image->SetDimensions(n, n, n);
  vtkNew<vtkUnsignedCharArray> scalars;
  scalars->SetNumberOfTuples(n * n * n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        const double r2 =
          (i - 15.5) * (i - 15.5) + (j - 15.5) * (j - 15.5) + (k - 15.5) * (k - 15.5);
        scalars->SetValue(i + n * (j + n * k), r2 < 144.0 ? 255 : 0);
      }
  image->GetPointData()->SetScalars(scalars);

  vtkNew<vtkHybridVolumeMapper> mapper;
  mapper->SetInputData(image);
  vtkNew<vtkVolumeProperty> property;
  vtkHybridVolumePresets::ApplyTransferFunction(property, "ball", 0, 255, "steep");
  vtkHybridVolumePresets::ApplyShading(property);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(64, 64);
  window->AddRenderer(renderer);
  renderer->ResetCamera();
  window->Render();

  vtkNew<vtkUnsignedCharArray> pixels;
  window->GetPixelData(0, 0, 63, 63, 0, pixels);
  const unsigned char* centre = pixels->GetPointer(3 * (32 * 64 + 32));
  std::cout << "rays cast " << mapper->GetLastRaysCast() << ", centre pixel " << int(centre[0])
            << " " << int(centre[1]) << " " << int(centre[2]) << "\n";
  return (mapper->GetLastRaysCast() > 0 && centre[0] > 50) ? 0 : 1;
}
