/**
 * @class   vtkHybridVolumeMapper
 * @brief   Hybrid volume ray caster: an OpenGL pass finds where material is, the CPU casts rays.
 *
 * vtkHybridVolumeMapper implements Westermann and Sevenich, "Accelerated Volume Ray-Casting using
 * Texture Mapping" (IEEE Visualization 2001). Each frame has three parts:
 *
 * 1. Pass 1, in the render window's OpenGL context, into a framebuffer of the mapper's own. The
 *    volume is split into bricks of BrickSize^3 cells, each with the range of its voxel values
 *    (and a rim of one voxel); a brick is visible where the transfer function gives some value of
 *    that range a non-zero opacity (above AlphaTestThreshold, through the CullingFunction if one
 *    is set). Pass 1 draws the faces that bound the visible bricks (proxy geometry for the paper's
 *    classified slices) and min/max blending keeps, per pixel, the depth of the first and last
 *    visible material (section 3.1, in a single pass). The depths are read back once per frame.
 *    A ray started at the first face and stopped at the last misses no material: the skipping is
 *    lossless. PassOneMode SCALAR_SLICES draws the paper's own slices instead.
 * 2. Pass 2, on the CPU on all cores: per pixel (of the ray image: ImageSampleDistance) a ray
 *    through the pixel centre, traversed only between those depths (and the depth of opaque
 *    geometry already drawn), leaping over the invisible bricks between them
 *    (UseEmptySpaceLeaping), with trilinear
 *    interpolation, post-classification, opacity correction for the step, on-the-fly
 *    central-difference gradients, Phong shading, opacity-weighted front-to-back compositing
 *    and early ray termination (section 3.2). Shading uses every switched-on light of the
 *    renderer (headlights, camera and scene lights, directional or positional with cone and
 *    attenuation, their colours and intensities: a vtkLightKit is its lights), two-sided, with
 *    the ambient term once; with the one white headlight VTK creates by default, a faster
 *    two-vector form of the same formula. The property's gradient opacity (where set and not
 *    disabled) multiplies the opacity by its value at |grad f| (scalar units per world unit):
 *    a constant function (the identity included) only scales the opacity table and costs
 *    nothing; any other makes pass 2 take the gradient of every visible step. It can only lower
 *    opacities, so the skipping stays lossless. The interaction preview ignores it; the
 *    intensity and iso-surface modes take a constant one only (any other is an error).
 * 3. Hand-back: the premultiplied image is drawn over the viewport with (ONE, ONE_MINUS_SRC_ALPHA)
 *    blending, one texel per pixel (stretched with bilinear filtering where ImageSampleDistance
 *    is not 1), so it mixes with the opaque props drawn before it.
 *
 * Input: vtkImageData with one-component point or cell scalars of any numeric type (signed char,
 * char, unsigned char, short, unsigned short, int, unsigned int, long, unsigned long, long
 * long, unsigned long long, vtkIdType, float, double), read in place, values used as they are (no
 * rescaling). Pass 2 samples every type in float: exact for the 8- and 16-bit types and for
 * integers up to 2^24; larger integers and doubles keep float's 24 significant bits (a relative
 * rounding of at most 6e-8 of the value, so data whose range is tiny against its magnitude, such
 * as 1e9 + [0, 10], loses its detail); doubles beyond float's range (|v| > 3.4e38) are refused
 * with an error. The reference (vtkHybridVolumeReference) reads every type in double. Pass 1's
 * scalar slices and the interaction preview upload 8-bit data as it is, 16-bit data normalized
 * and every other type as a float copy. NaN and infinite float and double voxels add nothing
 * (they are counted, and a warning says how many, once per input). The scalars are those
 * vtkVolumeMapper's ScalarMode and SelectScalarArray (by name or id) pick: point data, or cell
 * data (at least 2 cells per axis), which is defined as VTK's GPU mapper renders it: each cell's
 * value is a sample at the cell centre, the field is their trilinear interpolation and, in the
 * outer half cells between the outermost centres and the image's point bounds, that of the
 * nearest point of the centres' box (clamped); the volume spans the point bounds. (Iso-surfaces
 * of cell data end at the outermost centres; the preview's slices span them along the stack
 * axis.) Components: one, or dependent components (IndependentComponentsOff) as VTK defines
 * them: 2 components, the colour from component 0 through the colour function, the opacity and
 * the shading's gradient from component 1 through the scalar opacity; 4 components (unsigned
 * char), RGB from components 0-2 (divided by 255), the opacity and gradient from component 3.
 * Each component is copied into a contiguous volume of its own; pass 2 pre-integrates the opacity
 * component's opacity and takes the colour where each step is shaded (ShadingPointsPerStep);
 * pass 1 and the skipping work on the opacity component (lossless, as the opacity depends on it
 * alone). The preview colours by the opacity component. Independent components
 * (IndependentComponentsOn, 2 to 4):
 * each component has its own colour, scalar opacity, gradient opacity (over its own gradient),
 * unit distance, shading (Shade, Ambient, Diffuse, Specular, SpecularPower of its index) and
 * GetComponentWeight; per step each is
 * pre-integrated, and their extinctions and emissions add, weighted (the optical model; VTK's
 * own mappers combine overlapping components by their own rule, and agree where components do
 * not overlap). For independent components pass 1's brick faces bound the bricks where any
 * component is visible (lossless; the CullingFunction and AlphaTestThreshold apply to
 * one-component data only: set with independent components, each is a warning); pass 2 leaps
 * over the bricks where every component is invisible (lossless too), bisects a step where any
 * component's opacity changes sharply across it (RefinementThreshold), weighs each step by its
 * self-attenuation as for one component (ShadingPointsPerStep) and strides in the ray's tail
 * (TailOpacity) as one component's ray does;
 * SCALAR_SLICES bounds are not used (they know component 0 only) and the preview shows
 * component 0.
 *
 * Blend modes: composite, iso-surface (vtkVolumeMapper::ISOSURFACE_BLEND with
 * the property's iso values: from the first hit, cells are walked until one whose corners span an
 * iso value; the exact intersection of the ray with the trilinear surface there is shaded with the
 * colour at the iso value, with the scalar opacity at the iso value (opaque at 1, as the paper's
 * surfaces; a value of opacity 0 is no surface), and ends the ray, as in the paper's section 4
 * after Parker et al.; several values: the nearest crossing; VTK's GPU mapper composites every
 * crossing along the ray instead), and the intensity modes, as the project's optical model
 * defines them (f the trilinear scalar over the ray inside the volume, u the property's
 * ScalarOpacityUnitDistance, c and a its colour and scalar opacity, a as given, without step
 * correction):
 * - MAXIMUM_INTENSITY_BLEND / MINIMUM_INTENSITY_BLEND: v = max f (min f); the pixel is c(v) a(v)
 *   (premultiplied) with opacity a(v). The extremum is searched between the samples where they
 *   show a peak (a golden-section search of the true field), not just taken over the samples;
 *   components, as vtkFixedPointVolumeRayCastMapper renders them: dependent ones f the opacity
 *   component, c the components' colour at the extremum's point; independent ones each
 *   component's extremum v_c, the pixel the sum of weight c_c(v_c) a_c(v_c) and its opacity that
 *   of weight a_c(v_c), each clamped to 1 (pass 1 bounds the bricks that may hold any
 *   component's extremum; no leaping inside them); components are an error in the two modes
 *   below;
 * - ADDITIVE_BLEND: g = min(1, (1/u) integral of f' a(f) dt), f' the scalar normalised by the
 *   data's range to [0, 1]; grey g with opacity g (over a black background, VTK's GPU mapper's
 *   image with its step equal to u);
 * - AVERAGE_INTENSITY_BLEND: the integral of f' a(f) over the part of the ray where f lies in
 *   AverageIPScalarRange, divided by that part's length; grey, opacity likewise; a ray with no
 *   such part stays empty.
 * The integrals are pre-integrated step by step (the scalar linear between samples). The
 * intensity modes are not shaded (Shade is ignored, as VTK's mappers ignore it there), do not use
 * early ray termination (additive mode stops where g saturates, which is exact) and always cast
 * rays (no preview frames: the preview draws composite slices). Their skipping stays exact:
 * pass 1 keeps, for maximum (minimum) intensity, the bricks that may hold a value at or above
 * (below) the lowest (highest) value with non-zero opacity, which any visible extremum exceeds;
 * for average intensity the bricks that meet AverageIPScalarRange; for additive, those with
 * opacity (as composite). In the rays, maximum / minimum intensity leap over the bricks whose
 * range cannot raise (lower) the extremum found so far; average and additive over the bricks that
 * add nothing. CullingFunction and AlphaTestThreshold (lossy by request) apply to composite and
 * additive modes only; in PassOneMode SCALAR_SLICES, whose slices classify by opacity, maximum,
 * minimum and average intensity rays run from entry to exit. SLICE_BLEND is not supported
 * (reported as an error, and nothing is drawn).
 *
 * Cropping and clipping planes (vtkVolumeMapper::SetCropping, SetCroppingRegionPlanes,
 * SetCroppingRegionFlags and its presets, AddClippingPlane / SetClippingPlanes, any number): the
 * volume exists only inside the kept region, elsewhere it is empty, and each ray is integrated
 * over its kept pieces exactly, from the boundary where it enters to the one where it leaves
 * (the partial steps at both ends included; the samples stay on the lattice anchored at the
 * volume's entry, so cropping moves none). The cropping planes are in the image's data
 * coordinates (origin, spacing and direction matrix applied, before the vtkVolume's matrix:
 * they move with the volume) and split space into 27 regions, kept where their bit of
 * CroppingRegionFlags is set (region x + 3 y + 9 z, as vtkVolumeMapper numbers them; along an
 * axis a value below the min plane is region 0, from min up to the max plane region 1, from the
 * max plane on region 2). Clipping planes are in world coordinates and keep the side their
 * normal points to, as VTK's ray casters do (a vtkPlane's own Transform is not applied, as in
 * VTK's mappers). Pass 1 leaves out the bricks that hold no kept point, so the rays skip what is
 * cropped; PassOneMode SCALAR_SLICES keeps a slice fragment where a kept point lies within its
 * slab, and the interaction preview shows the kept region only (the first 16 clipping planes;
 * further ones are left out of the slices). Iso-surface mode finds the nearest crossing inside
 * the kept region. The vtkPlane objects may be edited between frames: the frame is cast again.
 *
 * The common interface of VTK's ray casters (vtkFixedPointVolumeRayCastMapper,
 * vtkGPUVolumeRayCastMapper, vtkSmartVolumeMapper), so that programs written for them run with
 * this mapper swapped in:
 * - ImageSampleDistance (one ray per that many pixels each way; pass 1 and the scene's depth at
 *   the rays' resolution, the image stretched over the viewport with bilinear filtering; each
 *   ray stops at the nearest opaque geometry of the pixels its texel reaches, so that no pixel of
 *   geometry in front of the volume shows the volume behind it), Minimum/MaximumImageSampleDistance.
 * - AutoAdjustSampleDistances (default on, as in VTK): the image sample distance fitted to the
 *   volume's allocated render time as vtkFixedPointVolumeRayCastMapper fits it, and
 *   InteractiveSampleDistance along the rays of interactive frames; still frames (the window's
 *   StillUpdateRate) are cast at full resolution and the still sample distance.
 *   InteractiveAdjustSampleDistances (vtkSmartVolumeMapper's): adjust exactly in interactive
 *   frames. InteractiveUpdateRate says which frames are interactive, for the preview and for
 *   the adjustment alike (vtkSmartVolumeMapper's setting of that name means the same).
 * - LockSampleDistanceToInputSpacing (vtkVolumeMapper's spacing-adjusted distance), UseJittering
 *   (a hashed per-pixel phase of each ray's sample lattice: deterministic, lossless skipping),
 *   IntermixIntersectingGeometry, FinalColorWindow / FinalColorLevel (on the hand-back),
 *   IsRenderSupported, GetLastUsedRenderMode and TimeToDraw (the frame's time, which vtkVolume
 *   takes as its estimated render time), and vtkSmartVolumeMapper's VectorMode and
 *   VectorComponent (the magnitude or one component of an array of several).
 * - Accepted without effect, each warning once when set away from its default:
 *   SetRequestedRenderMode (one method here), MaxMemoryInBytes, MaxMemoryFraction, UseDepthPass
 *   (pass 1 already bounds every ray), GlobalIlluminationReach, VolumetricScatteringBlending (no
 *   scattering), InterpolationMode and LowResMode (no resampling), Partitions.
 * - A vtkShaderProperty on the volume with user shader code or replacements is not used; a
 *   warning says so once per shader property.
 * Not provided: vtkGPUVolumeRayCastMapper's RenderToImage (GetColorImage, GetDepthImage), masks
 * (SetMaskInput), 2D transfer functions and its per-function range types.
 *
 * Floating-point settings refuse a value that is not a number (and FinalColorWindow / Level one
 * that is not finite) with an error, keeping their value (vtkHybridVolumeSetMacros.h); within
 * that, the bounded ones clamp as vtkSetClampMacro does, infinities to their bounds.
 *
 * The statistics of the last frame (the paper's Table 1 columns) are available through the
 * GetLast...() methods.
 *
 * Parallel rendering (ParaView's pvbatch / pvserver under MPI, through the HybridVolume plugin's
 * "Hybrid Volume" representation): each process draws its piece of the data set and IceT
 * composites the premultiplied images in visibility order. With PieceExtent (the piece's own
 * part of the input, which carries a ghost layer around it) and WholeExtent (the whole data set)
 * set, rays integrate exactly from their entry into the piece's box to its exit, on the sample
 * lattice of the whole data set's box, so that the composited pieces give the one-process image
 * up to rounding (measured: 2 and 3 processes within 2/255 of one).
 *
 * @sa vtkVolumeMapper vtkFixedPointVolumeRayCastMapper vtkGPUVolumeRayCastMapper
 */
#ifndef vtkHybridVolumeMapper_h
#define vtkHybridVolumeMapper_h

#include "hvRenderingModule.h" // For export macro
#include "vtkHybridVolumeSetMacros.h" // For hvSetClampNumberMacro
#include "vtkVolumeMapper.h"

#include <memory> // For std::unique_ptr

class vtkContourValues;
class vtkDataArray;
class vtkFloatArray;
class vtkImageData;
class vtkOpenGLRenderWindow;
class vtkPiecewiseFunction;
class vtkRenderWindow;
class vtkShaderProperty;
class vtkVolumeProperty;

class HVRENDERING_EXPORT vtkHybridVolumeMapper : public vtkVolumeMapper
{
public:
  static vtkHybridVolumeMapper* New();
  vtkTypeMacro(vtkHybridVolumeMapper, vtkVolumeMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Distance between samples along a ray, in world units. 0 (the default) picks half the
   * smallest voxel spacing in world space, as in the paper.
   */
  hvSetClampNumberMacro(SampleDistance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SampleDistance, double);
  ///@}

  /// The sample distance used by the last frame (world units).
  vtkGetMacro(LastSampleDistance, double);

  ///@{
  /**
   * The sample distance of interactive frames (world units), used where the frame adjusts its
   * sample distances (AutoAdjustSampleDistances, InteractiveAdjustSampleDistances) and is
   * interactive (see InteractiveUpdateRate), as vtkFixedPointVolumeRayCastMapper does. 0 (the
   * default) is twice the still frame's distance (vtkFixedPointVolumeRayCastMapper's default is
   * 2, twice its default SampleDistance of 1).
   */
  hvSetClampNumberMacro(InteractiveSampleDistance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(InteractiveSampleDistance, double);
  ///@}

  ///@{
  /**
   * The still frames' sample distance follows the input's spacing as vtkVolumeMapper's
   * SpacingAdjustedSampleDistance defines it (half the average voxel edge, less for volumes of
   * fewer than 100 cells along an average edge: 1/200 of the edge for 2 cells), from the voxel
   * edges in world space (the volume's matrix included), instead of SampleDistance; interactive
   * frames that adjust take twice that (vtkFixedPointVolumeRayCastMapper's rule). Default off.
   * vtkGPUVolumeRayCastMapper applies it only while AutoAdjustSampleDistances is off; here it
   * applies to every frame.
   */
  vtkSetMacro(LockSampleDistanceToInputSpacing, vtkTypeBool);
  vtkGetMacro(LockSampleDistanceToInputSpacing, vtkTypeBool);
  vtkBooleanMacro(LockSampleDistanceToInputSpacing, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Rays are cast on a grid of one ray per ImageSampleDistance pixels along each axis of the
   * viewport (through the centres of the cells of a floor(width / ImageSampleDistance) x
   * floor(height / ImageSampleDistance) grid over the same viewport) and the image is drawn
   * stretched over the viewport with bilinear filtering; pass 1 and the opaque scene's depth
   * work at that resolution too. 1 (the default): one ray per pixel, the image drawn texel for
   * pixel; 2: a quarter of the rays; 0.5: four rays per pixel, averaged. In [0.1, 100].
   */
  hvSetClampNumberMacro(ImageSampleDistance, double, 0.1, 100.0);
  vtkGetMacro(ImageSampleDistance, double);
  ///@}

  ///@{
  /**
   * The range of the image sample distance of frames that adjust it (AutoAdjustSampleDistances),
   * default [1, 10] as in VTK's ray casters; each in [0.1, 100]. Where the minimum exceeds the
   * maximum, the maximum wins.
   */
  hvSetClampNumberMacro(MinimumImageSampleDistance, double, 0.1, 100.0);
  vtkGetMacro(MinimumImageSampleDistance, double);
  hvSetClampNumberMacro(MaximumImageSampleDistance, double, 0.1, 100.0);
  vtkGetMacro(MaximumImageSampleDistance, double);
  ///@}

  ///@{
  /**
   * Whether frames adjust their image sample distance to the render time the vtkVolume was
   * allocated (VTK divides 1 / the window's DesiredUpdateRate among the props), as
   * vtkFixedPointVolumeRayCastMapper does: the frame's image sample distance is
   * sqrt(full-resolution time / allocated time), where the full-resolution time is that of the
   * last ray-cast frame of the same kind (interactive or still) times the square of its image
   * sample distance, and at least ImageSampleDistance, within [MinimumImageSampleDistance,
   * MaximumImageSampleDistance]; interactive frames (see InteractiveUpdateRate) also take
   * InteractiveSampleDistance along the rays. Default on, as in VTK. A still frame (the window's
   * StillUpdateRate, 0.0001 frames per second: 10000 s) is cast at ImageSampleDistance and the
   * still sample distance: today's image. Before any ray-cast frame has been timed, frames use
   * ImageSampleDistance (within the range). vtkFixedPointVolumeRayCastMapper overwrites
   * ImageSampleDistance with the adjusted value; this mapper keeps the setting and reports the
   * adjusted one as LastImageSampleDistance. One timing is kept per mapper, whichever renderer
   * or volume it draws.
   */
  vtkSetMacro(AutoAdjustSampleDistances, vtkTypeBool);
  vtkGetMacro(AutoAdjustSampleDistances, vtkTypeBool);
  vtkBooleanMacro(AutoAdjustSampleDistances, vtkTypeBool);
  ///@}

  ///@{
  /**
   * vtkSmartVolumeMapper's switch: on, frames adjust their sample distances exactly when they
   * are interactive (the window's DesiredUpdateRate at or above InteractiveUpdateRate, or the
   * volume's allocated time below its inverse), whatever AutoAdjustSampleDistances says; off
   * (the default here; vtkSmartVolumeMapper's default is on), AutoAdjustSampleDistances decides.
   */
  vtkSetMacro(InteractiveAdjustSampleDistances, vtkTypeBool);
  vtkGetMacro(InteractiveAdjustSampleDistances, vtkTypeBool);
  vtkBooleanMacro(InteractiveAdjustSampleDistances, vtkTypeBool);
  ///@}

  ///@{
  /// The image sample distance of the last ray-cast frame, and the size of its ray image.
  vtkGetMacro(LastImageSampleDistance, double);
  vtkGetVector2Macro(LastImageSize, int);
  ///@}

  ///@{
  /**
   * As vtkGPUVolumeRayCastMapper's: each ray's samples are offset by a fraction of the step
   * that varies from ray to ray, so that the sample lattices of neighbouring rays do not line up
   * and wood-grain artefacts turn into fine noise. Here sample m of a ray lies at entry + (m + o)
   * step from its entry into the volume, with o in (0, 1] from a hash of the ray's pixel
   * (0.5 without jittering): deterministic, the same in every frame. Every skip (pass 1's
   * bounds, empty-space leaping) lands on the ray's own jittered lattice, so the skipping stays
   * lossless. Iso-surface mode finds exact crossings and is unaffected. Default off.
   */
  vtkSetMacro(UseJittering, vtkTypeBool);
  vtkGetMacro(UseJittering, vtkTypeBool);
  vtkBooleanMacro(UseJittering, vtkTypeBool);
  ///@}

  ///@{
  /**
   * As vtkFixedPointVolumeRayCastMapper's: on (the default), rays end at the depth of the opaque
   * geometry already drawn; off, the depth buffer is not read and the volume is drawn whole over
   * that geometry.
   */
  vtkSetMacro(IntermixIntersectingGeometry, vtkTypeBool);
  vtkGetMacro(IntermixIntersectingGeometry, vtkTypeBool);
  vtkBooleanMacro(IntermixIntersectingGeometry, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Window / level of the final colour, as VTK's mappers define it: with scale = 1 / window and
   * bias = 0.5 - level / window, a premultiplied pixel (R, G, B, A) is drawn as (R scale + bias A,
   * G scale + bias A, B scale + bias A, A). Defaults 1 and 0.5 change nothing. Applied when the
   * ray-cast image is handed to the window (GetLastImage is before it); a window of magnitude
   * below 1e-5 counts as +-1e-5. The interactive preview (pass 1's slices) is drawn unadjusted.
   */
  hvSetFiniteMacro(FinalColorWindow, float);
  vtkGetMacro(FinalColorWindow, float);
  hvSetFiniteMacro(FinalColorLevel, float);
  vtkGetMacro(FinalColorLevel, float);
  ///@}

  /// vtkSmartVolumeMapper's render modes, for GetLastUsedRenderMode and SetRequestedRenderMode.
  enum RenderModes
  {
    DefaultRenderMode = 0,
    RayCastRenderMode = 1,
    GPURenderMode = 2,
    OSPRayRenderMode = 3,
    UndefinedRenderMode = 4,
    InvalidRenderMode = 5
  };

  ///@{
  /**
   * vtkSmartVolumeMapper's choice of method: accepted for the programs written for it, with no
   * effect (this mapper has one method: pass 1 in OpenGL, rays on the CPU); a mode other than
   * DefaultRenderMode warns once that it is not used.
   */
  void SetRequestedRenderMode(int mode);
  vtkGetMacro(RequestedRenderMode, int);
  void SetRequestedRenderModeToDefault() { this->SetRequestedRenderMode(DefaultRenderMode); }
  void SetRequestedRenderModeToRayCast() { this->SetRequestedRenderMode(RayCastRenderMode); }
  void SetRequestedRenderModeToGPU() { this->SetRequestedRenderMode(GPURenderMode); }
  void SetRequestedRenderModeToOSPRay() { this->SetRequestedRenderMode(OSPRayRenderMode); }
  ///@}

  /// vtkSmartVolumeMapper's vector modes (the same values), for SetVectorMode.
  enum VectorModeType
  {
    DISABLED = -1,
    MAGNITUDE = 0,
    COMPONENT = 1
  };

  ///@{
  /**
   * vtkSmartVolumeMapper's rendering of scalars with several components (ParaView's "Volume"
   * uses it: the colour map's vector mode): DISABLED (the default) renders them as components
   * (dependent or independent, the property says); MAGNITUDE renders their magnitude, the
   * Euclidean norm over the components per voxel, as one-component data (the property's
   * functions of component 0 over the magnitude's range); COMPONENT renders component
   * VectorComponent alone, with the property's functions of component 0, where the property's
   * components are independent (as vtkSmartVolumeMapper's, whose other components then weigh
   * nothing), and dependent components as they are. One-component scalars are rendered as they
   * are in every mode. The one-component copy is made once per change of the scalars or the mode
   * (memory: one float, or double for double data, per voxel). Clamped as vtkSmartVolumeMapper
   * clamps them: the mode to [DISABLED, COMPONENT], the component to [0, 3] (and to the
   * scalars' last component when rendering).
   */
  vtkSetClampMacro(VectorMode, int, DISABLED, COMPONENT);
  vtkGetMacro(VectorMode, int);
  vtkSetClampMacro(VectorComponent, int, 0, 3);
  vtkGetMacro(VectorComponent, int);
  ///@}

  /**
   * What the last frame drew, in vtkSmartVolumeMapper's terms: RayCastRenderMode where rays were
   * cast (or their image reused), GPURenderMode for a preview (pass 1's slices, no rays),
   * UndefinedRenderMode before the first frame or after a frame that drew nothing.
   */
  vtkGetMacro(LastUsedRenderMode, int);

  /**
   * As vtkGPUVolumeRayCastMapper's: whether `window` can run this mapper (a vtkOpenGLRenderWindow
   * with OpenGL 3.2 or later; one whose context is not made yet is probed with SupportsOpenGL). The input
   * and the property are checked when rendering, where an error names any problem.
   */
  virtual int IsRenderSupported(vtkRenderWindow* window, vtkVolumeProperty* property);

  ///@{
  /**
   * Settings of VTK's other mappers that do not apply here, accepted (and printed) so that the
   * programs written for those mappers run; setting one to a value other than its default warns
   * once per mapper that it has no effect, and why:
   * - MaxMemoryInBytes, MaxMemoryFraction (vtkGPUVolumeRayCastMapper, vtkSmartVolumeMapper): the
   *   volume stays in main memory; rays read it there.
   * - UseDepthPass and GetDepthPassContourValues (vtkGPUVolumeRayCastMapper): pass 1 always
   *   bounds the rays, losslessly, whatever the contour values.
   * - GlobalIlluminationReach, VolumetricScatteringBlending (vtkGPUVolumeRayCastMapper,
   *   vtkSmartVolumeMapper): no volumetric scattering; the optical model is emission-absorption.
   * - InterpolationMode and LowResMode (vtkSmartVolumeMapper's resampling of large volumes for
   *   the GPU): the volume is never resampled.
   * - Partitions (vtkOpenGLGPUVolumeRayCastMapper's split of large volumes into textures).
   */
  void SetMaxMemoryInBytes(vtkIdType bytes);
  vtkGetMacro(MaxMemoryInBytes, vtkIdType);
  void SetMaxMemoryFraction(float fraction);
  vtkGetMacro(MaxMemoryFraction, float);
  void SetUseDepthPass(vtkTypeBool use);
  vtkGetMacro(UseDepthPass, vtkTypeBool);
  void UseDepthPassOn() { this->SetUseDepthPass(1); }
  void UseDepthPassOff() { this->SetUseDepthPass(0); }
  vtkContourValues* GetDepthPassContourValues();
  void SetGlobalIlluminationReach(float reach);
  vtkGetMacro(GlobalIlluminationReach, float);
  void SetVolumetricScatteringBlending(float blending);
  vtkGetMacro(VolumetricScatteringBlending, float);
  void SetInterpolationMode(int mode);
  vtkGetMacro(InterpolationMode, int);
  void SetInterpolationModeToNearestNeighbor() { this->SetInterpolationMode(0); }
  void SetInterpolationModeToLinear() { this->SetInterpolationMode(1); }
  void SetInterpolationModeToCubic() { this->SetInterpolationMode(2); }
  void SetLowResMode(int mode);
  vtkGetMacro(LowResMode, int);
  void SetPartitions(unsigned short x, unsigned short y, unsigned short z);
  ///@}

  ///@{
  /**
   * Distance between the slices of pass 1 in PassOneMode SCALAR_SLICES, in voxels (an integer:
   * 1 to 64, default 1); it sets how closely those slices bound the rays, independently of
   * SampleDistance (section 3.2, last paragraph).
   */
  vtkSetClampMacro(SliceDistance, int, 1, 64);
  vtkGetMacro(SliceDistance, int);
  ///@}

  ///@{
  /**
   * Edge of the bricks of empty-space skipping, in cells (2 to 64, default 8): pass 1 draws the
   * faces that bound the visible ones, pass 2 leaps over the invisible ones. Smaller bricks bound
   * the rays more closely and cost more faces and more leaps.
   */
  vtkSetClampMacro(BrickSize, int, 2, 64);
  vtkGetMacro(BrickSize, int);
  ///@}

  ///@{
  /**
   * Pass 2 leaps over the invisible bricks between a ray's first and last hit (a 3D DDA over the
   * brick grid, landing on the ray's own sample lattice: the image does not change). Default on;
   * composite and the intensity modes (each with its own exact rule: see the class description).
   * Composite rays leap over the BrickSize bricks and bricks of two cells inside them (and the
   * cells themselves with UseCellLeaping); a ray takes the samples next to a leapt run only where
   * the step across its border could add something. Where a coarse brick holds 2 to 4 fine
   * bricks along each axis (BrickSize 4, 6 or 8), a mask of its visible fine bricks (recomputed
   * with the transfer function) lets a ray cross the empty part of a visible coarse brick in one
   * leap.
   */
  vtkSetMacro(UseEmptySpaceLeaping, vtkTypeBool);
  vtkGetMacro(UseEmptySpaceLeaping, vtkTypeBool);
  vtkBooleanMacro(UseEmptySpaceLeaping, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Composite rays also leap over single invisible cells inside visible two-cell bricks, where
   * the step is under a voxel (with UseEmptySpaceLeaping): lossless, and fewer samples (about a
   * third fewer on thin or steep material), for one byte per cell (each cell's value bins within
   * its two-cell brick's, built with the bricks: about as long again as they take) and a look at
   * the cell per sample in transparent stretches, which costs about what the samples it saves
   * cost here. Default off.
   */
  vtkSetMacro(UseCellLeaping, vtkTypeBool);
  vtkGetMacro(UseCellLeaping, vtkTypeBool);
  vtkBooleanMacro(UseCellLeaping, vtkTypeBool);
  ///@}

  /// What pass 1 draws.
  enum PassOneModes
  {
    /// The faces that bound the visible bricks: conservative, lossless, for any view (the
    /// default).
    BRICK_FACES = 0,
    /// The former name of BRICK_FACES.
    BRICK_RANGES = BRICK_FACES,
    /// The paper's slices: the trilinearly interpolated scalar at the slice, through the culling
    /// function. Thin material between slices can be missed; rays start one slice spacing before
    /// the first hit.
    SCALAR_SLICES = 1
  };

  ///@{
  /// Pass 1's geometry (PassOneModes), default BRICK_FACES.
  vtkSetClampMacro(PassOneMode, int, BRICK_FACES, SCALAR_SLICES);
  vtkGetMacro(PassOneMode, int);
  void SetPassOneModeToBrickFaces() { this->SetPassOneMode(BRICK_FACES); }
  void SetPassOneModeToBrickRanges() { this->SetPassOneMode(BRICK_FACES); }
  void SetPassOneModeToScalarSlices() { this->SetPassOneMode(SCALAR_SLICES); }
  ///@}

  /**
   * The instruction set of the ray caster's kernel on this machine: "x86-64-v3" (AVX2 and FMA)
   * where the build compiled it (GCC on x86-64) and the CPU has it, "baseline" (x86-64's SSE2)
   * otherwise or where the environment variable HYBRIDVOLUME_RAY_CAST_KERNEL is "baseline".
   * Both are the same source; their images differ in the last bits of a float (FMA rounds
   * a * b + c once).
   */
  const char* GetRayCastKernel();

  ///@{
  /// The last frame's invisible bricks crossed by a leap, and pass 1's brick-face triangles.
  vtkGetMacro(LastBricksLeapt, vtkIdType);
  vtkGetMacro(LastPassOneTriangles, vtkIdType);
  ///@}

  ///@{
  /**
   * View-independent sampling of the scalar slices of pass 1 (paper section 2.1, Figure 2), in
   * PassOneMode SCALAR_SLICES (the preview always draws the plain stack): slices are inserted
   * between the voxel planes so that the distance between slices along the view direction is at
   * most PassOneSampleBound voxels (under parallel projection for every ray; under perspective for
   * the central ray, and at most that bound divided by the cosine of the angle to it for the
   * others). Off: one slice per voxel plane (the plain stack), spaced 1 / cos(angle to the stack
   * axis) along the rays. Default on, 0.5.
   */
  vtkSetMacro(ViewIndependentSampling, vtkTypeBool);
  vtkGetMacro(ViewIndependentSampling, vtkTypeBool);
  vtkBooleanMacro(ViewIndependentSampling, vtkTypeBool);
  hvSetClampNumberMacro(PassOneSampleBound, double, 0.05, 8.0);
  vtkGetMacro(PassOneSampleBound, double);
  ///@}

  /// When the window shows pass 1's own image instead of casting rays.
  enum InteractiveModes
  {
    /// Preview while the render window's DesiredUpdateRate is at least InteractiveUpdateRate
    /// (VTK's interactors raise it while the user interacts) or the vtkVolume's
    /// AllocatedRenderTime is below 1 / InteractiveUpdateRate; ray cast otherwise, and also while
    /// interacting where the last preview took longer than the last ray-cast frame (pass 1 on a
    /// CPU-only OpenGL, such as Mesa's llvmpipe, can be slower than the rays). With
    /// PreviewAfterTransferFunctionEdit on, an edited frame previews in any case.
    INTERACTIVE_AUTO = 0,
    INTERACTIVE_ALWAYS_PREVIEW = 1,
    INTERACTIVE_NEVER_PREVIEW = 2
  };

  ///@{
  /**
   * The interaction behaviour of section 4 (Figure 6): during interaction the window shows pass
   * 1's composited slice image (texture-based volume rendering with the property's transfer
   * functions, unshaded) and pass 2 is skipped; the next still frame casts rays. Default
   * INTERACTIVE_AUTO with InteractiveUpdateRate 1 (frames per second). InteractiveUpdateRate
   * also decides which ray-cast frames are interactive for AutoAdjustSampleDistances and
   * InteractiveAdjustSampleDistances (the window's DesiredUpdateRate at or above it, or the
   * volume's allocated render time below its inverse), as vtkSmartVolumeMapper's does.
   */
  vtkSetClampMacro(InteractiveMode, int, INTERACTIVE_AUTO, INTERACTIVE_NEVER_PREVIEW);
  vtkGetMacro(InteractiveMode, int);
  hvSetClampNumberMacro(InteractiveUpdateRate, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(InteractiveUpdateRate, double);
  ///@}

  ///@{
  /**
   * Whether a frame whose transfer functions changed since the last frame shows the preview too
   * (the paper: "whenever the texture color table is modified"), default off.
   */
  vtkSetMacro(PreviewAfterTransferFunctionEdit, vtkTypeBool);
  vtkGetMacro(PreviewAfterTransferFunctionEdit, vtkTypeBool);
  vtkBooleanMacro(PreviewAfterTransferFunctionEdit, vtkTypeBool);
  ///@}

  /// Whether the last frame was a preview (no rays cast).
  vtkGetMacro(LastFrameWasPreview, vtkTypeBool);

  /**
   * The eye depths of pass 1's first and last hits per pixel of the last ray-cast frame,
   * bottom-up: world distance from the camera's plane along its direction of projection (minus
   * row 2 of the view matrix applied to the point), which keeps its precision whatever the
   * clipping range; first is +infinity and last -infinity where pass 1 found nothing. Both
   * arrays are emptied where pass 1 did not run (UsePassOneBounds off, a preview frame, or a view
   * too magnified for pass 1's float geometry, where rays run from entry to exit).
   */
  void GetLastHitDepths(vtkFloatArray* first, vtkFloatArray* last);

  /**
   * The premultiplied RGBA image (4 floats per pixel, bottom-up) that the last ray-cast frame
   * composited and handed to the window, before 8-bit quantisation: a test can check it for NaN
   * or compare it with the reference. Emptied where no ray-cast frame was drawn.
   */
  void GetLastImage(vtkFloatArray* rgba);

  ///@{
  /**
   * At most this many samples per ray (default 65536, at least 16): where SampleDistance would
   * take more along the volume's diagonal, the frame uses the diagonal / MaximumSamplesPerRay
   * instead (LastSampleDistance) and warns, so that no setting makes a frame's work unbounded.
   * The refinement of sharp steps adds at most 16 sub-samples to a step.
   */
  vtkSetClampMacro(MaximumSamplesPerRay, int, 16, 1 << 24);
  vtkGetMacro(MaximumSamplesPerRay, int);
  ///@}

  ///@{
  /**
   * Pass 1 treats as empty a brick (in PassOneMode SCALAR_SLICES, a fragment) whose largest
   * opacity is at or below this value (the alpha test), in [0, 1]. Default 0: only material of
   * zero opacity is skipped, and the skipping is lossless; above 0 it is lossy by request.
   * Composite and additive modes only (see the class description).
   */
  hvSetClampNumberMacro(AlphaTestThreshold, double, 0.0, 1.0);
  vtkGetMacro(AlphaTestThreshold, double);
  ///@}

  ///@{
  /**
   * The transfer function pass 1 classifies with (the paper's section 4: one function culls,
   * the property's functions shade). Null (the default): the property's scalar opacity. Pass 2
   * always uses the property's functions on the original values, so material this function
   * makes transparent is skipped, whatever the property says. Ignored in iso-surface mode, where
   * pass 1 keeps the cells that hold an iso value, and in maximum, minimum and average intensity
   * modes, where pass 1 keeps what their exact rules keep (see the class description).
   */
  virtual void SetCullingFunction(vtkPiecewiseFunction* function);
  vtkGetObjectMacro(CullingFunction, vtkPiecewiseFunction);
  ///@}

  ///@{
  /**
   * A ray stops once its accumulated opacity reaches this value, in [0, 1]. Default
   * 1 - 0.5 / 255 (0.998): what the rest of the ray could still add is then below half an 8-bit
   * step of any pixel, an error budget that does not depend on the step (the paper's 0.95 leaves
   * up to 5% of the light out, and more of it the finer the step, so that the error grew as the
   * step shrank). 1 turns early ray termination off.
   */
  hvSetClampNumberMacro(EarlyRayTerminationOpacity, double, 0.0, 1.0);
  vtkGetMacro(EarlyRayTerminationOpacity, double);
  ///@}

  ///@{
  /**
   * A segment between two consecutive samples whose (step-corrected) opacities differ by more
   * than this (times the segment's length in steps) is integrated in sub-steps found by
   * bisection: it is halved, and each half again while the opacities at its ends still differ
   * by more than this times its length, down to 1/16 of the step. A steep transfer function
   * crossing the ray is located to a fraction of the step in about one sample per halving; the
   * transparent or level parts either side of it are one sub-step each. Not in the tail (see
   * TailOpacity). Independent components: a step is bisected while any component's opacity
   * (its own table) changes so across it. In [0, 1], default 1/16; 0 turns refinement off (one
   * sample per step, as in the paper).
   */
  hvSetClampNumberMacro(RefinementThreshold, double, 0.0, 1.0);
  vtkGetMacro(RefinementThreshold, double);
  ///@}

  ///@{
  /**
   * Where each step is shaded: 1 at one point (the paper's one gradient per sample; the error
   * of the shading is then of second order in the step, and it is most of the error left at
   * the default step), 2 (default) at two points, a weighted mean of both: fourth order, 4-5 dB
   * closer to the optical model's image on the benchmark's shaded cases at the same step, for
   * one more gradient and shading per visible step. The points and weights are those of the
   * step's self-attenuation (its light comes more from its front the more opaque it is): the
   * middle and the two Gauss-Legendre points for a transparent step, moving to the front as its
   * opacity grows; a colour that changes along the step is weighted the same way. It also
   * applies to the gradient opacity and to dependent colour components; independent components
   * are shaded likewise (each over its own gradient) at the points of the step's whole optical
   * depth, every component's light being seen through all of them. The sub-steps of a refined
   * step (see RefinementThreshold) shorter than half the step are shaded at one point.
   */
  vtkSetClampMacro(ShadingPointsPerStep, int, 1, 2);
  vtkGetMacro(ShadingPointsPerStep, int);
  ///@}

  ///@{
  /**
   * The tail of a ray: once its accumulated opacity has reached this value, what is left of the
   * ray can add at most 1 - TailOpacity to the pixel, and an error made there counts that much
   * less. The composite mode then shades each step at one point (its middle, whatever
   * ShadingPointsPerStep says), does not split it into sub-steps (RefinementThreshold) and steps
   * 2 samples at a time, 4 once what is left is below half of 1 - TailOpacity, 8 below a
   * quarter; the samples it takes are the ray's own (a leap in the tail lands on its stride's
   * samples, so skipping stays lossless). In [0, 1], default 0.95 (the paper's termination
   * opacity): on the benchmark's shaded close-ups at 256x256 0.0-0.5 dB from the image without a
   * tail, for up to 40 % fewer samples where rays go far into semi-transparent material. 1: no
   * tail (a value that is not a number is refused). Applies to composite rendering (one
   * component, dependent and independent components).
   */
  hvSetClampNumberMacro(TailOpacity, double, 0.0, 1.0);
  vtkGetMacro(TailOpacity, double);
  ///@}

  ///@{
  /**
   * Number of CPU threads of pass 2. 0 (the default) uses every hardware thread.
   */
  vtkSetClampMacro(NumberOfThreads, int, 0, 1024);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /**
   * Whether rays are bounded by pass 1 (default on). Off, pass 1 is skipped and every ray runs
   * from its entry into the volume to its exit: the same ray caster without skipping.
   */
  vtkSetMacro(UsePassOneBounds, vtkTypeBool);
  vtkGetMacro(UsePassOneBounds, vtkTypeBool);
  vtkBooleanMacro(UsePassOneBounds, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Whether a frame whose inputs are all unchanged since the last one (data, property, volume
   * matrix, camera, viewport, the mapper's settings and the depth of the opaque geometry drawn
   * before it) shows the last image again instead of casting rays (default on). A benchmark that
   * times repeated frames of one view turns it off.
   */
  vtkSetMacro(ReuseUnchangedFrames, vtkTypeBool);
  vtkGetMacro(ReuseUnchangedFrames, vtkTypeBool);
  vtkBooleanMacro(ReuseUnchangedFrames, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Rendering one piece of a larger image data set apart from the others (ParaView's parallel
   * rendering, each process its piece, the images composited in visibility order):
   * PieceExtent is the part of the input this mapper integrates (a point extent inside the
   * input's; the input's points around it are the ghost layer that gradients and interpolation
   * read, two layers where a neighbour piece follows), WholeExtent the extent of the whole
   * data set, with the input's origin, spacing and direction. Rays integrate exactly from
   * their entry into PieceExtent's box to their exit (partial steps at both; a step of the whole
   * ray that a seam cuts is shaded at the middle of the whole step, as one piece would shade it),
   * and their samples lie on the lattice anchored at their entry into WholeExtent's box, shared by all pieces, so
   * that the composited pieces make the image of the whole up to rounding; the classification
   * tables span the transfer functions' range (the same for every piece) instead of the piece's
   * scalar range. An empty extent (min > max on an axis, the default) or one equal to the input's:
   * the input is the whole.
   */
  vtkSetVector6Macro(PieceExtent, int);
  vtkGetVector6Macro(PieceExtent, int);
  vtkSetVector6Macro(WholeExtent, int);
  vtkGetVector6Macro(WholeExtent, int);
  ///@}

  /// Whether the last frame reused the image before it (no pass 1, no rays).
  vtkGetMacro(LastFrameReused, vtkTypeBool);

  ///@{
  /**
   * Statistics of the last frame. Times in seconds: pass 1 rendering (the paper's TexRnd), read
   * back of the depths (ZbOps, which includes reading the scene's depth), ray casting (RayCast),
   * drawing the image into the window (Display) and the whole Render call (Total). Display is the
   * time of the OpenGL calls that hand the image back (texture upload, one quad); the OpenGL
   * implementation may draw the quad after Render returns: with Mesa's llvmpipe at 512x512 the
   * draw completes 2-3 ms later, inside the window's frame but not in Display or Total (a
   * glFinish after the draw measured 2.5-3.0 ms for Display). Pass 1 ends with its read-back, so
   * TexRnd and ZbOps include all of its drawing.
   */
  vtkGetMacro(LastPassOneTime, double);
  vtkGetMacro(LastReadBackTime, double);
  vtkGetMacro(LastRayCastTime, double);
  vtkGetMacro(LastDisplayTime, double);
  vtkGetMacro(LastTotalTime, double);
  ///@}

  ///@{
  /**
   * Counts of the last frame: rays cast (pixels whose ray has a stretch to traverse between its
   * bounds; one that leaps over all of it counts too, with no sample), samples taken, and their
   * ratio.
   */
  vtkGetMacro(LastRaysCast, vtkIdType);
  vtkGetMacro(LastSamples, vtkIdType);
  double GetLastSamplesPerRay();
  ///@}

  ///@{
  /**
   * The samples an ideal skipper would still have taken in the last frame: those of the steps
   * that add something (non-zero opacity) before termination, sub-steps of refined steps
   * included, summed over the rays; and per ray cast.
   */
  vtkGetMacro(LastOracleSamples, vtkIdType);
  double GetLastOracleSamplesPerRay();
  ///@}

  /**
   * The input's bounds; where they are not finite (a NaN or infinite spacing or origin), those
   * of its extent instead, so that the volume is not culled silently and Render reports the
   * problem.
   */
  double* GetBounds() VTK_SIZEHINT(6) override;
  using vtkVolumeMapper::GetBounds;

  /**
   * The largest viewport a frame renders, in pixels (8192 x 8192): the per-pixel float buffers
   * of pass 1, the ray-cast image and the scene's depth take about 44 bytes a pixel between CPU
   * and OpenGL (3 GiB there). A larger viewport is an error that says so; vtkRenderLargeImage
   * renders larger images in tiles.
   */
  static constexpr double MaximumViewportPixels = 8192.0 * 8192.0;

  /// Renders the volume into the renderer's viewport. Called by vtkVolume.
  void Render(vtkRenderer* ren, vtkVolume* vol) override;

  /// Frees every OpenGL object of the mapper.
  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  vtkHybridVolumeMapper();
  ~vtkHybridVolumeMapper() override;

  double SampleDistance = 0.0;
  int SliceDistance = 1;
  int BrickSize = 8;
  vtkTypeBool UseEmptySpaceLeaping = 1;
  vtkTypeBool UseCellLeaping = 0;
  vtkPiecewiseFunction* CullingFunction = nullptr;
  int PassOneMode = BRICK_FACES;
  vtkTypeBool ViewIndependentSampling = 1;
  double PassOneSampleBound = 0.5;
  int InteractiveMode = INTERACTIVE_AUTO;
  double InteractiveUpdateRate = 1.0;
  vtkTypeBool PreviewAfterTransferFunctionEdit = 0;
  vtkTypeBool LastFrameWasPreview = 0;
  double AlphaTestThreshold = 0.0;
  double EarlyRayTerminationOpacity = 1.0 - 0.5 / 255.0;
  double RefinementThreshold = 1.0 / 16.0;
  int ShadingPointsPerStep = 2;
  double TailOpacity = 0.95;
  int NumberOfThreads = 0;
  int MaximumSamplesPerRay = 1 << 16;
  vtkTypeBool UsePassOneBounds = 1;
  vtkTypeBool ReuseUnchangedFrames = 1;
  vtkTypeBool LastFrameReused = 0;
  int PieceExtent[6] = { 0, -1, 0, -1, 0, -1 };
  int WholeExtent[6] = { 0, -1, 0, -1, 0, -1 };

  double InteractiveSampleDistance = 0.0;
  vtkTypeBool LockSampleDistanceToInputSpacing = 0;
  double ImageSampleDistance = 1.0;
  double MinimumImageSampleDistance = 1.0;
  double MaximumImageSampleDistance = 10.0;
  vtkTypeBool AutoAdjustSampleDistances = 1;
  vtkTypeBool InteractiveAdjustSampleDistances = 0;
  vtkTypeBool UseJittering = 0;
  vtkTypeBool IntermixIntersectingGeometry = 1;
  float FinalColorWindow = 1.0f;
  float FinalColorLevel = 0.5f;
  int RequestedRenderMode = DefaultRenderMode;
  int VectorMode = DISABLED;
  int VectorComponent = 0;
  int LastUsedRenderMode = UndefinedRenderMode;
  vtkIdType MaxMemoryInBytes = 0;
  float MaxMemoryFraction = 0.75f;
  vtkTypeBool UseDepthPass = 0;
  float GlobalIlluminationReach = 0.0f;
  float VolumetricScatteringBlending = 0.0f;
  int InterpolationMode = 2; // VTK_RESLICE_CUBIC, vtkSmartVolumeMapper's default
  int LowResMode = 0;
  unsigned short Partitions[3] = { 1, 1, 1 };

  double LastImageSampleDistance = 1.0;
  int LastImageSize[2] = { 0, 0 };
  double LastSampleDistance = 0.0;
  double LastPassOneTime = 0.0;
  double LastReadBackTime = 0.0;
  double LastRayCastTime = 0.0;
  double LastDisplayTime = 0.0;
  double LastTotalTime = 0.0;
  vtkIdType LastRaysCast = 0;
  vtkIdType LastSamples = 0;
  vtkIdType LastOracleSamples = 0;
  vtkIdType LastBricksLeapt = 0;
  vtkIdType LastPassOneTriangles = 0;

private:
  vtkHybridVolumeMapper(const vtkHybridVolumeMapper&) = delete;
  void operator=(const vtkHybridVolumeMapper&) = delete;

  void UpdateVolume(vtkImageData* image, vtkDataArray* scalars, int mainComponent);
  bool UpdateTables(vtkVolumeProperty* property, vtkVolume* vol, bool interactiveStep);
  bool IsInteractiveFrame(vtkRenderer* ren, vtkVolume* vol);
  bool IsPieceOfWhole(); // PieceExtent or WholeExtent set: the input is one piece of a whole
  double ChooseImageSampleDistance(vtkVolume* vol, bool adjust, bool interactive);
  void WarnNoEffect(const char* setting, const char* why);
  void CheckShaderProperty(vtkVolume* vol);
  bool RenderPreview(vtkOpenGLRenderWindow* renWin, vtkRenderer* ren, vtkVolume* vol);
  void UpdateBrickVisibility(vtkVolume* vol);
  bool IsPreviewFrame(vtkRenderer* ren, vtkVolume* vol, bool transferFunctionEdited);
  void ReadSceneDepth(
    vtkOpenGLRenderWindow* renWin, int x, int y, int width, int height, float* depth);
  bool RenderPassOne(
    vtkOpenGLRenderWindow* renWin, vtkRenderer* ren, vtkVolume* vol, int width, int height);

  int LastStackAxis = 2;
  double LastPreviewSeconds = 0.0; // total time of the last preview frame
  double LastRayCastSeconds = 0.0; // total time of the last ray-cast frame
  // The full-resolution time of the last ray-cast frame of each kind (0 still, 1 interactive):
  // its total time times the square of its image sample distance; 0 before one was timed.
  double FullResolutionSeconds[2] = { 0.0, 0.0 };
  double WarnedSampleDistance = 0.0; // the requested distance last warned about (capped)

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
