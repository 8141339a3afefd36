/**
 * @class   vtkHybridVolumeReference
 * @brief   The reference image of a volume scene: the optical model, integrated very finely.
 *
 * vtkHybridVolumeReference computes, for the scene a vtkRenderer holds (its active camera, its
 * viewport size and background, one vtkVolume with its property and its mapper's vtkImageData
 * input), the image that every renderer should converge to, as defined in the project's
 * optical model (Documentation/optical-model.md): emission-absorption along one ray per pixel
 * centre, post-classified with the property's exact piecewise-linear transfer functions (the
 * gradient opacity, where one applies, multiplying the opacity at |grad f|), shaded under the
 * renderer's switched-on lights (two-sided Blinn-Phong with central-difference gradients), step
 * StepFraction times the smallest world spacing, double precision, no early termination, no
 * skipping. The mapper's cropping and clipping planes are honoured as vtkHybridVolumeMapper
 * defines them: nothing outside the kept region is sampled, and the steps are cut at its
 * boundary. The mapper's blend mode is honoured: composite, maximum / minimum intensity (the
 * extremum v over the ray, c(v) a(v) with opacity a(v)), average intensity (with its
 * AverageIPScalarRange) and additive, as the optical model defines them, unshaded. It works
 * with any vtkVolumeMapper whose input is a vtkImageData (VTK's mappers
 * included), so that every renderer's error is measured against the same image.
 *
 * It is slow by design (minutes for 512x512 on 256^3 data, on all cores); cache its output.
 * Transfer functions must be RGB (or gray) with default midpoints and sharpness (anything else is
 * reported as an error, not approximated).
 *
 * @sa vtkHybridVolumeMapper vtkHybridVolumeImageCompare
 */
#ifndef vtkHybridVolumeReference_h
#define vtkHybridVolumeReference_h

#include "hvRenderingModule.h" // For export macro
#include "vtkHybridVolumeSetMacros.h" // For hvSetClampNumberMacro
#include "vtkObject.h"
#include "vtkSmartPointer.h" // For the output

class vtkImageData;
class vtkRenderer;
class vtkVolume;

class HVRENDERING_EXPORT vtkHybridVolumeReference : public vtkObject
{
public:
  static vtkHybridVolumeReference* New();
  vtkTypeMacro(vtkHybridVolumeReference, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The step as a fraction of the smallest voxel spacing in world space (default 1/16, the
   * optical model's; 1/64 where a figure needs the extra digit).
   */
  hvSetClampNumberMacro(StepFraction, double, 1e-4, 1.0);
  vtkGetMacro(StepFraction, double);
  ///@}

  ///@{
  /// Number of threads (0, the default: all hardware threads).
  vtkSetClampMacro(NumberOfThreads, int, 0, 1024);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  /**
   * Computes the reference image of `volume` as `renderer` would show it (the renderer must be in
   * a render window, which gives its size). Returns false, with an error, where the scene is not
   * supported.
   */
  bool Compute(vtkRenderer* renderer, vtkVolume* volume);

  /**
   * The last reference image: the renderer's viewport size, one point-data array "reference" of
   * three floats per pixel (linear RGB in [0, 1]), rows bottom-up as glReadPixels gives them.
   */
  vtkImageData* GetOutput();

  ///@{
  /// Seconds the last Compute took, and the step it used (world units).
  vtkGetMacro(LastComputeTime, double);
  vtkGetMacro(LastStep, double);
  ///@}

protected:
  vtkHybridVolumeReference();
  ~vtkHybridVolumeReference() override;

  double StepFraction = 1.0 / 16.0;
  int NumberOfThreads = 0;
  double LastComputeTime = 0.0;
  double LastStep = 0.0;
  vtkSmartPointer<vtkImageData> Output;

private:
  vtkHybridVolumeReference(const vtkHybridVolumeReference&) = delete;
  void operator=(const vtkHybridVolumeReference&) = delete;
};

#endif
