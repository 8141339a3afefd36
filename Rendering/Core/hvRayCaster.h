// Pass 2 of the hybrid method: software ray casting between the depths found by pass 1.
#ifndef hvRayCaster_h
#define hvRayCaster_h

#include "hvCulling.h"
#include "hvIntensity.h"
#include "hvKeptRegion.h"
#include "hvLighting.h"
#include "hvRenderingCoreModule.h"
#include "hvTransferTable.h"
#include "hvVolume.h"

#include <glm/glm.hpp>

namespace hv
{
/**
 * Per-pixel bounds from pass 1 (section 3.1): the eye depths of the first and last visible
 * material pass 1 found. Eye depth is linear in world space (eyeDepthPlane), so that it keeps its
 * precision whatever the near and far planes (a window depth in [0, 1] does not: with near 1e-6
 * and far 1e9 every depth of a scene rounds to 1).
 *
 * Two kinds of pass 1 give them:
 * - stackAxis < 0: the faces of the visible bricks (BrickGrid), grown by faceMargin index units.
 *   The nearest and farthest face a ray meets bound its visible material whatever its direction.
 * - stackAxis 0, 1 or 2: slices perpendicular to that axis at slab centres, each slab at most
 *   2 * halfSlabThickness thick (index units): the traversal starts half a slab before the first
 *   hit and ends half a slab after the last, for rays whose slope against the axis is at most 2
 *   (steeper rays are cast whole).
 */
struct PassOneBounds
{
  const float* firstHitEyeDepth = nullptr; ///< per pixel; +infinity where nothing was hit
  const float* lastHitEyeDepth = nullptr;  ///< per pixel; -infinity where nothing was hit
  /// Eye depth of world point p: dot(eyeDepthPlane, (p, 1)) (minus row 2 of the view matrix).
  glm::dvec4 eyeDepthPlane{ 0.0, 0.0, -1.0, 0.0 };
  int stackAxis = -1;             ///< index-space axis of the slices; < 0: brick faces
  double halfSlabThickness = 0.5; ///< index units (slices)
  double faceMargin = 0.25;       ///< index units the brick faces were grown by (brick faces)
};

/// Everything one frame of pass 2 reads. Pixels are bottom-up, x fastest (OpenGL's order).
/**
 * The instruction set of the kernel castRays runs: the same source (hvRayCasterKernel.inl),
 * compiled for x86-64's baseline (SSE2) and, where GCC builds for x86-64, for x86-64-v3 (AVX2
 * and FMA: a * b + c rounded once, so its images differ from the baseline's in the last bits of
 * a float). Automatic: x86-64-v3 where it is compiled and the CPU has it, unless the environment
 * variable HYBRIDVOLUME_RAY_CAST_KERNEL is "baseline".
 */
enum class RayCastKernel
{
  Automatic,
  Baseline,
  X86_64_V3
};

struct RayCastFrame
{
  VolumeView volume;
  glm::dmat4 indexToWorld{ 1.0 }; ///< voxel (i,j,k) to world (volume matrix included)
  glm::dmat4 worldToNdc{ 1.0 };   ///< camera composite projection (aspect, -1, 1)
  int width = 0;
  int height = 0;
  const TransferTable* table = nullptr; ///< built for sampleDistance
  ShadingParameters shading;
  /// The lights shading uses (world space); nullptr: one white headlight of intensity 1.
  const Lighting* lighting = nullptr;
  /// Gradient opacity: a function of |grad f| (scalar units per world unit) in [0, 1] that
  /// multiplies the material's opacity per unitDistance; nullptr or empty: none. Composite mode.
  const SampledFunction* gradientOpacity = nullptr;
  double unitDistance = 1.0; ///< the property's ScalarOpacityUnitDistance (world units)
  double sampleDistance = 0.5; ///< world units
  float earlyTerminationOpacity = 1.0f - 0.5f / 255.0f; ///< what is left: < half an 8-bit step
  /// A segment between two samples whose opacities differ by more than this (times its length
  /// in steps) is integrated in sub-steps found by bisection: halved, and each half again while
  /// its ends still differ by more than this times its length, down to 1/16 of the step (not in
  /// the tail: see tailOpacity); 0 turns refinement off.
  float refinementThreshold = 1.0f / 16.0f;
  /// Where a visible step of the composite mode is shaded (and its gradient opacity taken): 1 at
  /// one point, 2 at two, weighted (fourth order: the shading that varies inside a voxel is
  /// integrated, not point-sampled). The points are those of the step's self-attenuation
  /// (StepNodes: its middle, or middle -+ half / sqrt(3) with equal weights, for a transparent
  /// step, nearer its front the more opaque it is); independent components: the transparent
  /// step's points, each over its own gradient. The sub-steps of a refined step: 1.
  int shadingPoints = 2;
  /// The tail of a ray: where the accumulated opacity has reached this, what is left of the ray
  /// holds at most 1 - tailOpacity of the pixel, and an error there counts that much less: the
  /// composite mode shades each step there at one point, does not refine it, and steps 2 lattice
  /// samples at a time, 4 once what is left is below half of 1 - tailOpacity and 8 below a
  /// quarter (the samples are the lattice's, whatever is skipped: leaps land on the stride's
  /// lattice). >= 1: no tail.
  float tailOpacity = 0.95f;
  /// |grad f| below which a sample is shaded flat, in units of the scalar range per smallest
  /// voxel spacing (world space): the optical model's threshold, independent of the data's scale.
  float minimumGradient = 1e-6f;
  /// At most this many samples per ray (steps of sampleDistance); a longer ray is cut there and
  /// counted in RayCastStatistics::truncatedRays. The caller chooses a step that keeps rays
  /// within it; this bound only guarantees that no frame does unbounded work.
  long maxSamplesPerRay = 1L << 16;
  int threads = 0;                   ///< <= 0: all hardware threads
  /// The kernel to run; one that is not available (rayCastKernelAvailable) runs the baseline.
  RayCastKernel kernel = RayCastKernel::Automatic;
  /// Jittering: sample m of the ray of pixel (px, py) lies at e + (m + o) s d with o in (0, 1] a
  /// hash of the pixel (jitterOffset), instead of o = 1/2: the same lattice in every frame, and
  /// every skip lands on it. Iso-surface mode (exact crossings) is unaffected.
  bool jitter = false;
  const float* sceneDepth = nullptr; ///< window depth of opaque geometry per pixel (nullptr: none)
  bool usePassOneBounds = false;
  PassOneBounds bounds;

  /// Cropping and clipping planes: the field exists only inside the kept region, and a ray is
  /// integrated over its kept pieces only (each starting and ending exactly at the region's
  /// boundary). Pass 1's bounds must have been found for the same region (or a larger one).
  KeptRegion kept;

  /// Empty-space leaping between the bounds (composite mode): the brick grid of the volume and
  /// the visibility of each range of its value bins for this frame's table (rangeVisibility). A
  /// ray that reaches an invisible brick (coarse, or fine inside a visible coarse one, or, where
  /// the grid has its cell level and no step reaches a whole cell, a cell inside a visible fine
  /// one) moves on to its last sample inside it: the steps it leaps over are transparent, so the
  /// image is the same as without leaping. A sample at either end of a run of invisible bricks
  /// is taken only where the step across the run's border needs it: not where the value on the
  /// other side and the brick's bins have no extinction between them. nullptr: no leaping.
  const BrickGrid* bricks = nullptr;
  const std::uint8_t* rangeVisible = nullptr;
  /// Optional, composite mode: the fine-brick occupancy of `bricks` for rangeVisible
  /// (computeFineOccupancy). Inside a visible coarse brick a ray then leaps at once to its last
  /// sample there where no fine brick in the box between its sample and that one is visible,
  /// instead of fine brick by fine brick: the same samples are taken, fewer bricks looked at.
  const FineOccupancy* fineOccupancy = nullptr;

  /// Iso-surface mode (section 4; optical model, "Blend modes"): the nearest crossing of any iso
  /// value, shaded with its colour, with its opacity (isoOpacities: the scalar opacity at the
  /// value; nullptr: 1), ends the ray; a value of opacity 0 is no surface. isoCount = 0:
  /// composite mode.
  const double* isoValues = nullptr;
  const glm::vec3* isoColors = nullptr;
  const float* isoOpacities = nullptr;
  int isoCount = 0;

  /**
   * One piece of a larger data set, rendered apart (ParaView's parallel rendering: each rank its
   * piece, composited in visibility order). Where `enabled`, rays integrate only inside the
   * piece's own box [ownedLow, ownedHigh] (voxel index space of `volume`, whose data extends
   * beyond it by the ghost layer that gradients and interpolation read), from its entry, with a
   * partial step, exactly to its exit; and the sample lattice is anchored at the ray's entry into
   * the whole data set's box [wholeLow, wholeHigh] (same index space) instead of the piece's:
   * every piece samples a ray at the same points, so the pieces' images composite into the
   * image of the whole. Disabled: the piece is the volume.
   */
  struct Piece
  {
    bool enabled = false;
    glm::dvec3 ownedLow{ 0.0 };
    glm::dvec3 ownedHigh{ 0.0 };
    glm::dvec3 wholeLow{ 0.0 };
    glm::dvec3 wholeHigh{ 0.0 };
  } piece;

  /// Blend mode. The intensity modes (maximum, minimum, average intensity, additive) classify
  /// with `intensity` (required for them; `table` still gives the scalar range), apply no
  /// shading and ignore isoCount, refinementThreshold and earlyTerminationOpacity (additive mode
  /// ends a ray once it saturates, which is exact). Their empty-space leaping, where `bricks` is
  /// set: maximum / minimum intensity leap over the bricks (fine level) whose range cannot raise
  /// (lower) the ray's current extremum, from the bricks' own ranges; average and additive leap
  /// over the bricks that rangeVisible marks invisible (averageRangeVisibility; for additive
  /// the composite rangeVisibility: a(v) = 0 over the range), as composite mode does.
  BlendMode blendMode = BlendMode::Composite;
  const IntensityTable* intensity = nullptr;
  /// Independent components in maximum / minimum intensity (componentCount > 1): each
  /// component's intensity table (over that component's range); each component's extremum
  /// is found on its own (within pass 1's bounds, no leaping), and the pixel is the sum over the
  /// components of weight a_c(v_c) c_c(v_c) (premultiplied), its opacity the sum of
  /// weight a_c(v_c), each clamped to 1 (vtkFixedPointVolumeRayCastMapper's rule).
  const IntensityTable* componentIntensity[4] = { nullptr, nullptr, nullptr, nullptr };

  /// Dependent components (VTK's definition): the colour comes not from `table` (which gives
  /// the opacity of `volume`, the opacity component) but from other components of the same
  /// type and dims, sampled at the middle of each step. 0: from `table`; 1: colorTable at
  /// colorVolumes[0] (2 components); 3: RGB = colorVolumes[0..2] times colorScale, clamped to
  /// [0, 1] (4 components).
  int colorComponents = 0;
  VolumeView colorVolumes[3];
  const TransferTable* colorTable = nullptr;
  float colorScale = 1.0f / 255.0f;

  /// Independent components (2 to 4; 0: one component): component i's volume (same type and
  /// dims as `volume`, which is component 0), its table (built for sampleDistance), weight and
  /// shading. Each step is pre-integrated per component; the extinctions and emissions add,
  /// weighted (optical model, "Components"); `bricks` is ignored (see componentBricks).
  int componentCount = 0;
  VolumeView componentVolumes[4];
  const TransferTable* componentTables[4] = { nullptr, nullptr, nullptr, nullptr };
  float componentWeights[4] = { 1.0f, 1.0f, 1.0f, 1.0f };
  ShadingParameters componentShading[4];
  /// Independent components' gradient opacity (as gradientOpacity, each over its own component's
  /// gradient; nullptr: none) and unit distances.
  const SampledFunction* componentGradientOpacity[4] = { nullptr, nullptr, nullptr, nullptr };
  double componentUnitDistance[4] = { 1.0, 1.0, 1.0, 1.0 };
  /// Independent components' empty-space leaping: each component's brick grid (same dims and
  /// brick sizes) and range visibility for its table; a ray leaps over a brick where every
  /// component's is invisible. nullptr (componentBricks[0]): no leaping.
  const BrickGrid* componentBricks[4] = { nullptr, nullptr, nullptr, nullptr };
  const std::uint8_t* componentRangeVisible[4] = { nullptr, nullptr, nullptr, nullptr };

  /// Optional output, one float per pixel: the world distance along the pixel's ray (from the
  /// near plane) of the first sample with non-zero opacity, or of the iso-surface crossing, or
  /// (maximum / minimum intensity) of the extremum where its opacity is not zero; -1 where there
  /// is none (and in average and additive modes).
  float* firstHitDistance = nullptr;
};

struct RayCastStatistics
{
  long long raysCast = 0; ///< rays with at least one step inside their bounds (taken or leapt)
  /// Samples taken: trilinear interpolations in composite and the intensity modes; shaded
  /// intersections (one per ray that hits) in iso-surface mode, as the paper's Table 1 counts them.
  long long samples = 0;
  long long cellsVisited = 0; ///< iso-surface mode: cells whose corners were examined
  /// Samples an ideal skipper would still take: those of the steps that add something (non-zero
  /// opacity) before termination, the sub-steps of refined steps included (an ideal skipper
  /// integrates visible material as this ray caster does, and takes nothing else). Intensity
  /// modes: the samples of the steps that raised (lowered) the extremum, or that added to the
  /// integrals.
  long long oracleSamples = 0;
  long long truncatedRays = 0; ///< rays cut at maxSamplesPerRay
  long long bricksLeapt = 0;   ///< invisible bricks crossed without sampling
  RayCastKernel kernel = RayCastKernel::Baseline; ///< the kernel that ran (never Automatic)
};

/// Whether castRays can run `kernel` here (compiled, and the CPU has its instructions).
HVRENDERINGCORE_EXPORT bool rayCastKernelAvailable(RayCastKernel kernel);
/// The kernel castRays runs for frame.kernel = `kernel` (Baseline or X86_64_V3).
HVRENDERINGCORE_EXPORT RayCastKernel resolveRayCastKernel(RayCastKernel kernel);
/// "automatic", "baseline" or "x86-64-v3".
HVRENDERINGCORE_EXPORT const char* rayCastKernelName(RayCastKernel kernel);

/// The jittered lattice offset o in (0, 1] of pixel (px, py): a deterministic integer hash.
HVRENDERINGCORE_EXPORT double jitterOffset(int px, int py);

/**
 * Casts one ray per pixel and writes premultiplied RGBA (4 floats per pixel) to `rgba`. Samples
 * lie at e + (m + 1/2) s d from the ray's entry e into the volume (see firstSampleIndex; with
 * jitter, e + (m + jitterOffset) s d); the ray
 * ends at the volume's exit, the opaque depth or the last hit, whichever is first, or when its
 * opacity reaches earlyTerminationOpacity. Only the kept pieces of the ray (frame.kept) are
 * integrated: the partial steps from a piece's start to its first sample and from its last sample
 * to its end included, so that cropping moves no sample. Each step between two samples is
 * pre-integrated for a scalar varying linearly along it (TransferTable::integrate), its colour
 * weighted by its self-attenuation and shaded where that weight puts it (StepNodes); steps
 * across which the opacity changes sharply are split into sub-steps (refinementThreshold).
 * Non-finite scalars add nothing.
 */
HVRENDERINGCORE_EXPORT RayCastStatistics castRays(const RayCastFrame& frame, float* rgba);
}

#endif
