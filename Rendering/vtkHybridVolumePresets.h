/**
 * @class   vtkHybridVolumePresets
 * @brief   Transfer functions, shading and the oblique view of the project's scenes.
 *
 * The examples, the tests and the benchmark render the same scenes; this class holds their
 * transfer functions, their shading and their oblique view in one place, so that a C++ test and
 * the Python benchmark set a scene up the same way. A steep function rises from 0 to full opacity
 * over 2% of the scalar range at the data set's threshold (an MC-like surface, the paper's first
 * image column); a smooth one rises slowly from the threshold to 0.6 at the top of the range
 * (semi-transparent material, the second column). Thresholds are known for the data sets in
 * ../shared/data (aneurism, engine, cthead8, mrhead, cranium, stent, teapot, walnut, bunny, ...);
 * other names get 30% of the scalar range.
 *
 * @sa vtkHybridVolumeMapper
 */
#ifndef vtkHybridVolumePresets_h
#define vtkHybridVolumePresets_h

#include "hvRenderingModule.h" // For export macro
#include "vtkObject.h"

class vtkRenderer;
class vtkVolumeProperty;

class HVRENDERING_EXPORT vtkHybridVolumePresets : public vtkObject
{
public:
  static vtkHybridVolumePresets* New();
  vtkTypeMacro(vtkHybridVolumePresets, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The scalar value where material starts for the data set whose file name (or base name)
   * contains `dataSetName`, given its scalar range.
   */
  static double GetThreshold(const char* dataSetName, double rangeLow, double rangeHigh);

  /**
   * Sets a colour and scalar-opacity function on `property` for the data set: `kind` is "steep"
   * or "smooth". Returns false (and changes nothing) for another kind or a null property.
   */
  static bool ApplyTransferFunction(vtkVolumeProperty* property, const char* dataSetName,
    double rangeLow, double rangeHigh, const char* kind);

  /**
   * Sets the shading the project's scenes use: shading on, ambient 0.2, diffuse 0.7,
   * specular 0.3, specular power 20, linear interpolation.
   */
  static void ApplyShading(vtkVolumeProperty* property);

  /**
   * Puts `renderer`'s active camera in the oblique view of the tests and the benchmark, the same
   * whatever the camera did before: looking down -z with y up, reset to the visible props,
   * turned 35 degrees about up (azimuth) and 25 about right (elevation), clipping range reset.
   * `parallel` selects parallel projection, else perspective. Does nothing for a null renderer.
   */
  static void ApplyObliqueView(vtkRenderer* renderer, bool parallel);

protected:
  vtkHybridVolumePresets() = default;
  ~vtkHybridVolumePresets() override = default;

private:
  vtkHybridVolumePresets(const vtkHybridVolumePresets&) = delete;
  void operator=(const vtkHybridVolumePresets&) = delete;
};

#endif
