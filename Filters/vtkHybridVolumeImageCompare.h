/**
 * @class   vtkHybridVolumeImageCompare
 * @brief   Error of an image against a reference: RMSE, PSNR, max and bad pixels.
 *
 * Input 0 is the image to judge, input 1 the reference (vtkHybridVolumeReference's output, or any
 * image of the same dimensions). Both are vtkImageData with point scalars of 3 or 4 components
 * (the first three, RGB, are compared): unsigned char scalars are read as value / 255, float and
 * double scalars as they are (0..1). The measures are those of the project's optical model:
 *
 * - RMSE: root mean square over all pixels and the three colour channels, in units of 0..1;
 * - PSNR = 20 log10(1 / RMSE) dB (infinite for identical images);
 * - maximum: the largest absolute channel difference, in 1/255 steps;
 * - bad: the fraction of pixels whose largest channel difference exceeds 2/255.
 *
 * The output is the difference image: three floats per pixel, |input 0 - input 1| per channel.
 * Inputs of different dimensions, too few components or another scalar type are reported as
 * errors and give no output.
 *
 * @sa vtkHybridVolumeReference
 */
#ifndef vtkHybridVolumeImageCompare_h
#define vtkHybridVolumeImageCompare_h

#include "hvFiltersModule.h" // For export macro
#include "vtkImageAlgorithm.h"

class HVFILTERS_EXPORT vtkHybridVolumeImageCompare : public vtkImageAlgorithm
{
public:
  static vtkHybridVolumeImageCompare* New();
  vtkTypeMacro(vtkHybridVolumeImageCompare, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The measures of the last update (see the class description).
  vtkGetMacro(RMSE, double);
  vtkGetMacro(PSNR, double);
  vtkGetMacro(MaximumDifference, double);
  vtkGetMacro(BadPixelFraction, double);
  ///@}

  ///@{
  /// Threshold of a bad pixel, in 1/255 steps (default 2, the optical model's), clamped to
  /// [0, 255] as vtkSetClampMacro does (infinities included). A value that is not a number is an
  /// error and the threshold keeps its value (vtkSetClampMacro would store NaN, and no pixel would
  /// then count as bad).
  virtual void SetBadPixelThreshold(double threshold);
  double GetBadPixelThresholdMinValue() { return 0.0; }
  double GetBadPixelThresholdMaxValue() { return 255.0; }
  vtkGetMacro(BadPixelThreshold, double);
  ///@}

protected:
  vtkHybridVolumeImageCompare();
  ~vtkHybridVolumeImageCompare() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  double RMSE = 0.0;
  double PSNR = 0.0;
  double MaximumDifference = 0.0;
  double BadPixelFraction = 0.0;
  double BadPixelThreshold = 2.0;

private:
  vtkHybridVolumeImageCompare(const vtkHybridVolumeImageCompare&) = delete;
  void operator=(const vtkHybridVolumeImageCompare&) = delete;
};

#endif
