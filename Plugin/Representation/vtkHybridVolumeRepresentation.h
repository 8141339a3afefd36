/**
 * @class   vtkHybridVolumeRepresentation
 * @brief   ParaView's image volume representation, drawn by vtkHybridVolumeMapper.
 *
 * The representation behind the "Hybrid Volume" type of ParaView's UniformGridRepresentation
 * (plugin HybridVolume). It is vtkImageVolumeRepresentation with the mapper replaced: the colour
 * and opacity transfer functions, ScalarOpacityUnitDistance, shading (Ambient, Diffuse, Specular,
 * SpecularPower, Shade), the blend mode, cropping and the selected array reach
 * vtkHybridVolumeMapper through the vtkVolumeProperty and the mapper as they do for "Volume",
 * and the renderer's lights (ParaView's light kit and additional lights) are the lights the
 * mapper shades with. The mapper's own settings are forwarded by the SetHybridVolume...()
 * methods; the statistics of the last frame are read with GetHybridVolumeLast...() (the
 * information properties of the same names) or on the mapper itself, GetHybridVolumeMapper().
 *
 * @sa vtkHybridVolumeMapper vtkImageVolumeRepresentation
 */
#ifndef vtkHybridVolumeRepresentation_h
#define vtkHybridVolumeRepresentation_h

#include "hvParaViewRepresentationModule.h" // For export macro
#include "vtkImageVolumeRepresentation.h"

class vtkHybridVolumeMapper;
class vtkRenderer;

class HVPARAVIEWREPRESENTATION_EXPORT vtkHybridVolumeRepresentation
  : public vtkImageVolumeRepresentation
{
public:
  static vtkHybridVolumeRepresentation* New();
  vtkTypeMacro(vtkHybridVolumeRepresentation, vtkImageVolumeRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The mapper that draws the volume (for its statistics and settings).
  vtkHybridVolumeMapper* GetHybridVolumeMapper();

  /**
   * The ghost layers asked for around each piece in parallel rendering (default 2): a step of
   * the whole ray that a seam between pieces cuts is shaded at its middle, up to half a step
   * past the seam, and the gradient there reads one layer more (two for sample distances up to
   * 2 voxels; cell scalars, sampled at the cell centres, need the two as well).
   */
  vtkSetClampMacro(GhostLevels, int, 0, 4);
  vtkGetMacro(GhostLevels, int);

  ///@{
  /// Forwarded to vtkHybridVolumeMapper (see its documentation for each).
  void SetHybridVolumeSampleDistance(double distance);
  void SetHybridVolumePassOneMode(int mode);
  void SetHybridVolumeUsePassOneBounds(int use);
  void SetHybridVolumeEarlyRayTerminationOpacity(double opacity);
  void SetHybridVolumeRefinementThreshold(double threshold);
  void SetHybridVolumeShadingPointsPerStep(int points);
  void SetHybridVolumeTailOpacity(double opacity);
  void SetHybridVolumeInteractiveMode(int mode);
  void SetHybridVolumeInteractiveUpdateRate(double rate);
  void SetHybridVolumeNumberOfThreads(int threads);
  void SetHybridVolumeBrickSize(int size);
  void SetHybridVolumeUseEmptySpaceLeaping(int use);
  void SetHybridVolumeUseCellLeaping(int use);
  ///@}

  ///@{
  /**
   * The statistics of the last frame that drew the volume (vtkHybridVolumeMapper::GetLast...()),
   * times in seconds. ParaView renders a view several times for one picture (a still render, a
   * screenshot), and the mapper shows an unchanged frame again without casting rays (its
   * LastFrameReused, reported by GetHybridVolumeLastFrameReused); these figures are those of the
   * last frame that did the work, kept when the renderer finishes each frame.
   */
  double GetHybridVolumeLastPassOneTime();
  double GetHybridVolumeLastReadBackTime();
  double GetHybridVolumeLastRayCastTime();
  double GetHybridVolumeLastDisplayTime();
  double GetHybridVolumeLastTotalTime();
  double GetHybridVolumeLastSampleDistance();
  double GetHybridVolumeLastRaysCast();
  double GetHybridVolumeLastSamples();
  double GetHybridVolumeLastSamplesPerRay();
  double GetHybridVolumeLastBricksLeapt();
  int GetHybridVolumeLastFrameWasPreview();
  int GetHybridVolumeLastFrameReused();
  ///@}

protected:
  vtkHybridVolumeRepresentation();
  ~vtkHybridVolumeRepresentation() override;

  void UpdateMapperParameters() override;

  /**
   * Parallel rendering: asks for GhostLevels ghost layers around each process's piece (ParaView
   * asks for none), which the gradients and the interpolation at the piece's faces read.
   */
  int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  /**
   * The superclass's, which crops the ghost layer away (its bounds, the piece's own, are those
   * ParaView orders the pieces by); the mapper gets the piece with its ghost layer instead, and
   * the extents of the piece's own part and of the whole data set (vtkHybridVolumeMapper's
   * PieceExtent and WholeExtent).
   */
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  /// Whether this process holds volume data to draw (an empty piece draws nothing).
  bool HasPiece = false;

  bool AddToView(vtkView* view) override;
  bool RemoveFromView(vtkView* view) override;

  /// Copies the mapper's statistics after a frame that rendered (not reused).
  void KeepStatistics();

  struct Statistics
  {
    double PassOneTime = 0.0;
    double ReadBackTime = 0.0;
    double RayCastTime = 0.0;
    double DisplayTime = 0.0;
    double TotalTime = 0.0;
    double SampleDistance = 0.0;
    double RaysCast = 0.0;
    double Samples = 0.0;
    double SamplesPerRay = 0.0;
    double BricksLeapt = 0.0;
    int FrameWasPreview = 0;
  };
  Statistics Kept;
  int GhostLevels = 2;
  unsigned long RendererObserver = 0;
  vtkRenderer* ObservedRenderer = nullptr;

private:
  vtkHybridVolumeRepresentation(const vtkHybridVolumeRepresentation&) = delete;
  void operator=(const vtkHybridVolumeRepresentation&) = delete;
};

#endif
