// The composite, intensity and iso-surface rays of castRays (hvRayCaster.cxx), included there
// once per instruction set the kernel is compiled for (RayCastKernel): each inclusion is a
// namespace of its own, so its functions are distinct. Not a header: no include guard, and no
// includes of its own (hvRayCaster.cxx includes what it uses first).

constexpr int TileSize = 16;
/// A refined step is halved at most this often (RayCastFrame::refinementThreshold): 1/16 of it.
constexpr int MaxRefinementDepth = 4;

/**
 * Bisection of a step from point a (sample parameter ma) to b (mb), as the composite rays refine
 * a step across which the opacity changes sharply: a part whose ends are sharp(from, to, width)
 * (width in steps) is halved, down to 1/2^MaxRefinementDepth of the step, the middle's point
 * from classify(m); every other part is integrate(from, to, mFrom, mTo, depth), in order along
 * the ray, while go(). A surface is located in about one sample per halving, and the parts on
 * either side of it, transparent or level, are one sub-step each.
 */
template <typename Point, typename Sharp, typename Classify, typename Integrate, typename Go>
HV_ALWAYS_INLINE inline void bisectStep(const Point& a, double ma, const Point& b, double mb,
  Sharp&& sharp, Classify&& classify, Integrate&& integrate, Go&& go)
{
  struct Part
  {
    Point to;   // the end of the part
    double mTo; // its sample parameter
    int depth;  // halvings from the whole step
  };
  // The parts still to integrate, the next one on top: at most one per depth, and the step.
  Part pending[MaxRefinementDepth + 1];
  int top = 0;
  pending[top++] = Part{ b, mb, 0 };
  Point from = a;
  double mFrom = ma;
  while (top > 0 && go())
  {
    Part& part = pending[top - 1];
    const double width = part.mTo - mFrom;
    if (part.depth < MaxRefinementDepth && sharp(from, part.to, width))
    {
      const double mMiddle = mFrom + 0.5 * width;
      const int depth = ++part.depth; // (the second half's depth)
      pending[top++] = Part{ classify(mMiddle), mMiddle, depth };
      continue;
    }
    integrate(from, part.to, mFrom, part.mTo, part.depth);
    from = part.to;
    mFrom = part.mTo;
    --top;
  }
}

/// The part of one ray that pass 2 traverses, as world distances along the ray.
struct Segment
{
  double entry = 0.0; ///< where the ray enters the volume (anchor of the sample grid)
  double start = 0.0; ///< first distance that must be covered by samples (pass 1's bound)
  double stop = 0.0;  ///< last distance that must be covered by samples
  /// The lattice's phase: sample m lies at entry + (m + 1/2 + shift) step; 0 without jitter (and
  /// then every expression below computes exactly what it computes without the term).
  double shift = 0.0;
  /// The kept pieces of the ray that reach into [start, stop], ascending: each starts where the
  /// kept material starts (possibly before `start`) and ends at min(its end, stop).
  KeptInterval pieces[IndexKeptRegion::MaxIntervals];
  /// Where each piece would end without pass 1's far bound (the tail's strides reach past it).
  double pieceEnds[IndexKeptRegion::MaxIntervals];
  int pieceCount = 0;
  /// One piece of a whole (RayCastFrame::piece): the traversal starts (ends) at a seam, a face
  /// of the piece's own box inside the whole box, which cuts a lattice step of the whole in two.
  /// Both parts are shaded at that lattice step's middle, as the whole ray shades the uncut step
  /// (shading is discontinuous where the gradient vanishes: shading the parts at their own
  /// middles would make seams).
  bool seamStart = false;
  bool seamEnd = false;
  double seamIn = 0.0;  ///< the seam where the traversal starts (seamStart)
  double seamOut = 0.0; ///< the seam where it ends (seamEnd)
  /// Sample parameters of the middles of the whole ray's steps that the seams cut (the lattice
  /// step, itself cut where the whole ray's kept material starts or ends inside it).
  double seamInMiddle = 0.0;
  double seamOutMiddle = 0.0;
  double seamInHalf = 0.0; ///< half those steps' lengths, in sample parameters
  double seamOutHalf = 0.0;
};

/// Where a step is shaded: around sample parameter `middle`, over `half` of its length either side.
struct ShadingSpan
{
  double middle = 0.0;
  double half = 0.0;
  /// The span's length over the step's (above 1 for the part of a step that a seam cuts: it is
  /// shaded at the nodes of the whole step, whose depth it takes as its own times this).
  double scale = 1.0;
};

/**
 * The weighting of a step of optical depth `depth` by its self-attenuation, shaded over `span`
 * (the rule of castRay and castComponentsRay): the StepNodes of the whole step's depth, with which
 * `shift(nodes.mean - 1/2)` shifts the step's colours to the front, then those of the depth the
 * span's length takes (span.scale: the part of a step that a seam cuts); a negligible depth has a
 * transparent step's nodes and no shift.
 */
template <typename Shift>
HV_ALWAYS_INLINE inline StepNodes weighStep(
  const StepQuadrature& quadrature, double depth, const ShadingSpan& span, Shift&& shift)
{
  StepNodes nodes;
  if (depth * span.scale >= StepQuadrature::Negligible)
  {
    nodes = quadrature(depth);
    shift(nodes.mean - 0.5f);
    if (span.scale != 1.0)
    {
      nodes = quadrature(depth * span.scale);
    }
  }
  return nodes;
}

/// Where a step weighed by `nodes` is shaded over `span`: at the rule's two nodes (`two`: p
/// and q, p's weight nodes.frontWeight) or at its mean (p = q). `position` maps a sample parameter
/// to the point.
template <typename Position>
HV_ALWAYS_INLINE inline void shadingPoints(const ShadingSpan& span, const StepNodes& nodes, bool two,
  const Position& position, glm::vec3& p, glm::vec3& q)
{
  const double front = span.middle - span.half;
  const double width = 2.0 * span.half;
  p = position(front + width * (two ? nodes.front : nodes.mean));
  q = two ? position(front + width * nodes.back) : p;
}

/**
 * The lattice steps of one kept piece [kept, stop] of a traversal that starts at `start` (sample
 * m at entry + (m + 1/2 + shift) step; parameters in units of samples): samples [firstSample, endSample)
 * start steps, the last one ending at endParameter (the piece's end). Where the piece starts at or
 * after `start`, or within the step that holds `start`, its start is material's boundary and the
 * partial step from startParameter to firstSample is integrated too (partialStart); where `start`
 * (a lossless bound of pass 1) cuts the piece later, the traversal begins at the sample of the
 * step holding `start`, as it does for an unbounded piece. Computed in double so that no step,
 * however small, overflows an integer; at most `budget` samples (the rest of the ray is dropped).
 */
struct PieceSteps
{
  long firstSample = 0;
  long endSample = 0;
  /// Samples before this one exist in the piece without pass 1's far bound: the tail strides
  /// while its step ends before it, past endSample too, so that a bounded ray takes the steps an
  /// unbounded one takes (those that start past endSample add nothing).
  long strideEnd = 0;
  double startParameter = 0.0;
  double endParameter = 0.0;
  bool partialStart = true;
  bool truncated = false;
  bool seamStart = false; ///< the piece starts at a seam (Segment::seamStart)
  bool seamEnd = false;   ///< it ends at one
  double seamStartMiddle = 0.0; ///< Segment::seamInMiddle
  double seamEndMiddle = 0.0;   ///< Segment::seamOutMiddle
  double seamStartHalf = 0.0;   ///< Segment::seamInHalf
  double seamEndHalf = 0.0;     ///< Segment::seamOutHalf

  /// Where the step from parameter `from` to `to` is shaded: around `middle`, `half` either side
  /// (the step itself), or, for the part of a step of the whole ray that a seam cuts, around the
  /// middle of that step, over its half-length.
  ShadingSpan shadingSpan(double from, double to, double middle, double half) const
  {
    if (this->seamStart && from == this->startParameter)
    {
      return { this->seamStartMiddle, this->seamStartHalf,
        to > from ? 2.0 * this->seamStartHalf / (to - from) : 1.0 };
    }
    if (this->seamEnd && to == this->endParameter)
    {
      return { this->seamEndMiddle, this->seamEndHalf,
        to > from ? 2.0 * this->seamEndHalf / (to - from) : 1.0 };
    }
    return { middle, half };
  }

  bool hasSamples() const { return this->endSample > this->firstSample; }
};

/**
 * The tail of a composite ray (RayCastFrame::tailOpacity): from `first` on, one shading point per
 * step, no refinement, and steps of 2 samples, 4 from `second` on and 8 from `third` on (what is
 * left halved each time). A threshold that is not a number is no tail.
 */
struct TailStrides
{
  float first;
  float second;
  float third;
  explicit TailStrides(float tailOpacity)
    : first(tailOpacity < 1.0f ? tailOpacity : 1.0f)
    , second(1.0f - 0.5f * (1.0f - first))
    , third(1.0f - 0.25f * (1.0f - first))
  {
  }
  /// The samples per step once the ray's opacity is `alpha`.
  long operator()(float alpha) const
  {
    return alpha < this->first ? 1 : alpha < this->second ? 2 : alpha < this->third ? 4 : 8;
  }
};

/// The sample parameter of ray distance t: sample m lies at entry + (m + 1/2 + shift) step.
inline double sampleParameter(double t, double entry, double step, double shift)
{
  return (t - entry) / step - 0.5 - shift;
}

bool pieceSteps(const KeptInterval& piece, double pieceEnd, double entry, double start,
  double step, double shift, long budget, PieceSteps& out)
{
  if (!(step > 0.0) || !(piece.stop > piece.start))
  {
    return false;
  }
  auto parameter = [&](double t) { return sampleParameter(t, entry, step, shift); };
  out.startParameter = parameter(piece.start);
  out.endParameter = parameter(piece.stop);
  constexpr double largest = static_cast<double>(std::numeric_limits<long>::max() / 4);
  double first = std::min(std::ceil(out.startParameter), largest);
  out.partialStart = true;
  if (start > piece.start)
  {
    // The first sample at or past `start` less half a step (with a shifted lattice, the same
    // rule for its own samples).
    const double cut = shift == 0.0
      ? static_cast<double>(firstSampleIndex(start - entry, step))
      : std::min(std::max(0.0, std::floor((start - entry) / step - shift)), largest);
    if (cut > first)
    {
      first = cut;
      out.partialStart = false;
    }
  }
  double end = std::min(std::ceil(out.endParameter), largest);
  if (!(end > first))
  {
    // No sample inside: the piece is one partial step, where it starts at material's boundary.
    out.firstSample = out.endSample = static_cast<long>(std::max(first, 0.0));
    return out.partialStart && out.endParameter > out.startParameter;
  }
  const double limit = static_cast<double>(std::max(budget, 1L));
  out.truncated = end - first > limit;
  end = std::min(end, first + limit);
  out.firstSample = static_cast<long>(first);
  out.endSample = static_cast<long>(end);
  const double strideEnd =
    std::min(std::min(std::ceil(parameter(pieceEnd)), largest), first + limit);
  out.strideEnd = std::max(out.endSample, static_cast<long>(strideEnd));
  return true;
}

/// Index-space gradients to world space, scaled so that the scalar range over the smallest voxel
/// spacing has length 1: shading works on float data whose values are as small as 1e-30 or as
/// large as 1e30 (the squared length of a raw gradient would underflow or overflow a float).
glm::mat3 normalizedGradientToWorld(const glm::dmat4& indexToWorld, const TransferTable& table)
{
  const double spacing = smallestSpacing(indexToWorld);
  const double range = table.high() - table.low();
  const double scale = range > 0.0 && spacing > 0.0 ? spacing / range : 1.0;
  return glm::mat3(glm::transpose(glm::inverse(glm::dmat3(indexToWorld))) * scale);
}

class FrameCaster
{
public:
  explicit FrameCaster(const RayCastFrame& frame)
    : Frame(frame)
    , View(frame.worldToNdc, frame.width, frame.height)
    , WorldToIndex(glm::inverse(frame.indexToWorld))
    , GradientToWorld(normalizedGradientToWorld(frame.indexToWorld, *frame.table))
    , BoxLow(frame.volume.boxLow())
    , BoxMax(frame.volume.boxHigh())
    , Kept(frame.kept, frame.indexToWorld)
    , Shading(frame.shading)
    , Lights(frame.lighting && !frame.lighting->oneWhiteHeadlight() ? frame.lighting : nullptr)
    , IndexToWorld(frame.indexToWorld)
    , GradientOpacity(
        frame.gradientOpacity && !frame.gradientOpacity->empty() ? frame.gradientOpacity : nullptr)
  {
    this->SkipUnhitPixels = this->boundsCloseEveryRay();
#if HV_KERNEL_AVX2
    for (int c = 0; c < 3; ++c)
    {
      for (int half = 0; half < 2; ++half)
      {
        float* lanes = this->GradientToWorldLanes + 8 * c + 4 * half;
        lanes[0] = this->GradientToWorld[c][0];
        lanes[1] = this->GradientToWorld[c][1];
        lanes[2] = this->GradientToWorld[c][2];
        lanes[3] = 0.0f;
      }
    }
#endif
    this->Shading.integerPower = integerSpecularPower(this->Shading.specularPower);
    // |grad f| in scalar units per world unit from the normalised gradient's length.
    const double spacing = smallestSpacing(frame.indexToWorld);
    const double range = frame.table->high() - frame.table->low();
    this->GradientMagnitudeScale =
      static_cast<float>(range > 0.0 && spacing > 0.0 ? range / spacing : 1.0);
    if (frame.bricks && frame.table && !frame.table->empty())
    {
      binCoordinates(frame.bricks->bins, *frame.table, this->BinFrom, this->BinTo);
    }
    const bool extremum = frame.blendMode == BlendMode::MaximumIntensity ||
      frame.blendMode == BlendMode::MinimumIntensity;
    if (extremum && frame.bricks)
    {
      // Per coarse brick, the bin of its most leapable fine brick: the lowest top bin (maximum
      // intensity), the highest bottom bin (minimum); an empty fine brick counts as the most.
      const BrickLevel& coarse = frame.bricks->coarse;
      const BrickLevel& fine = frame.bricks->fine;
      const bool maximum = frame.blendMode == BlendMode::MaximumIntensity;
      const int ratio = std::max(1, coarse.size / fine.size);
      this->CoarseBest.assign(coarse.count(), maximum ? 255 : 0);
      glm::ivec3 c;
      for (c.z = 0; c.z < coarse.bricks.z; ++c.z)
        for (c.y = 0; c.y < coarse.bricks.y; ++c.y)
          for (c.x = 0; c.x < coarse.bricks.x; ++c.x)
          {
            std::uint8_t best = maximum ? 255 : 0;
            const glm::ivec3 first = c * ratio;
            const glm::ivec3 last = glm::min((c + 1) * ratio, fine.bricks);
            glm::ivec3 f;
            for (f.z = first.z; f.z < last.z; ++f.z)
              for (f.y = first.y; f.y < last.y; ++f.y)
                for (f.x = first.x; f.x < last.x; ++f.x)
                {
                  const std::uint8_t* r = &fine.ranges[2 * fine.index(f)];
                  if (r[0] > r[1])
                  {
                    best = maximum ? 0 : 255;
                  }
                  else
                  {
                    best = maximum ? std::min(best, r[1]) : std::max(best, r[0]);
                  }
                }
            this->CoarseBest[coarse.index(c)] = best;
          }
    }
    for (int c = 0; c < std::min(frame.componentCount, 4); ++c)
    {
      this->ComponentShading[c] = frame.componentShading[c];
      this->ComponentShading[c].integerPower =
        integerSpecularPower(this->ComponentShading[c].specularPower);
      this->ComponentGradientToWorld[c] =
        normalizedGradientToWorld(frame.indexToWorld, *frame.componentTables[c]);
      const double componentRange =
        frame.componentTables[c]->high() - frame.componentTables[c]->low();
      this->ComponentGradientScale[c] = static_cast<float>(
        componentRange > 0.0 && spacing > 0.0 ? componentRange / spacing : 1.0);
    }
  }

  /// Decides the traversed segment of pixel (px, py); false when no ray is needed.
  bool segment(int px, int py, const Ray& ray, glm::dvec3& indexOrigin, glm::dvec3& indexDirection,
    Segment& seg) const
  {
    indexOrigin = glm::dvec3(this->WorldToIndex * glm::dvec4(ray.origin, 1.0));
    indexDirection = glm::dmat3(this->WorldToIndex) * ray.direction;
    double tEnter = 0.0;
    double tExit = 0.0;
    if (!clipSegmentToBox(indexOrigin, indexDirection, this->BoxLow, this->BoxMax, 0.0,
          ray.length, tEnter, tExit))
    {
      return false;
    }
    const std::size_t pixel = static_cast<std::size_t>(py) * this->Frame.width + px;
    // The part of the crossing this frame integrates: the volume's, or a piece's own box.
    double anchor = tEnter;
    double ownEnter = tEnter;
    double ownExit = tExit;
    double wholeExit = tExit;
    const RayCastFrame::Piece& piece = this->Frame.piece;
    if (piece.enabled)
    {
      // Only the piece's own part of the ray (its kept pieces end exactly at the box's faces, with
      // partial steps); samples on the lattice of the whole data set's box, shared by all pieces.
      if (!clipSegmentToBox(indexOrigin, indexDirection, piece.ownedLow, piece.ownedHigh, 0.0,
            ray.length, ownEnter, ownExit))
      {
        return false;
      }
      if (!clipSegmentToBox(indexOrigin, indexDirection, piece.wholeLow, piece.wholeHigh, 0.0,
            ray.length, anchor, wholeExit))
      {
        anchor = ownEnter;
        wholeExit = ownExit;
      }
      anchor = std::min(anchor, ownEnter);
      wholeExit = std::max(wholeExit, ownExit);
    }
    // Where opaque geometry already drawn stops the ray (+infinity: nowhere).
    double opaque = std::numeric_limits<double>::infinity();
    if (this->Frame.sceneDepth && this->Frame.sceneDepth[pixel] < 1.0f)
    {
      opaque = this->View.depthToDistance(ray, px, py, this->Frame.sceneDepth[pixel]);
    }
    const double tEnd = std::min(ownExit, opaque);
    seg.entry = anchor;
    seg.start = ownEnter;
    seg.stop = tEnd;
    seg.seamStart = piece.enabled && ownEnter > anchor;
    seg.seamEnd = piece.enabled && tEnd == ownExit && ownExit < wholeExit;
    seg.seamIn = ownEnter;
    seg.seamOut = ownExit;
    if (this->Frame.usePassOneBounds)
    {
      this->applyBounds(pixel, ray, indexOrigin, indexDirection, tEnter, tExit, seg);
    }
    if (!(seg.stop > seg.start))
    {
      return false;
    }
    if (seg.seamStart || seg.seamEnd)
    {
      this->seamMiddles(indexOrigin, indexDirection, anchor, std::min(wholeExit, opaque), seg);
    }
    // The kept pieces of the whole crossing (whatever the bounds, so that a bounded ray has the
    // pieces of an unbounded one), those that reach into the traversal, cut at its stop.
    KeptInterval kept[IndexKeptRegion::MaxIntervals];
    int keptCount = 1;
    kept[0] = { ownEnter, tEnd };
    if (!this->Kept.keepsEverything())
    {
      keptCount = this->Kept.intervals(indexOrigin, indexDirection, ownEnter, tEnd, kept);
    }
    seg.pieceCount = 0;
    for (int i = 0; i < keptCount; ++i)
    {
      const double stop = std::min(kept[i].stop, seg.stop);
      if (stop > seg.start && stop > kept[i].start)
      {
        seg.pieceEnds[seg.pieceCount] = kept[i].stop;
        seg.pieces[seg.pieceCount++] = { kept[i].start, stop };
      }
    }
    return seg.pieceCount > 0;
  }

  /**
   * The middles of the whole ray's steps that the piece's seams cut (Segment::seamInMiddle,
   * seamOutMiddle): the lattice step holding the seam, cut by the whole ray's ends (its entry
   * into the whole box at `anchor`, and `stop`: its exit or the opaque depth) and by the kept
   * material around the seam (cropping, clipping planes), as the one-piece ray cuts it.
   */
  void seamMiddles(const glm::dvec3& origin, const glm::dvec3& direction, double anchor,
    double stop, Segment& seg) const
  {
    KeptInterval kept[IndexKeptRegion::MaxIntervals];
    int keptCount = 1;
    kept[0] = { anchor, stop };
    if (!this->Kept.keepsEverything())
    {
      keptCount = this->Kept.intervals(origin, direction, anchor, stop, kept);
    }
    const double step = this->Frame.sampleDistance;
    auto parameter = [&](double t) { return sampleParameter(t, anchor, step, seg.shift); };
    // The middle of the whole ray's step from lattice sample `low` on, cut to the kept interval
    // that holds distance t (the seam's own middle where none does: nothing is there to shade).
    // (And half its length.)
    auto middle = [&](double t, double low, double& half)
    {
      for (int i = 0; i < keptCount; ++i)
      {
        if (kept[i].start <= t && t <= kept[i].stop)
        {
          const double from = std::max(low, parameter(kept[i].start));
          const double to = std::min(low + 1.0, parameter(kept[i].stop));
          half = 0.5 * (to - from);
          return from + 0.5 * (to - from);
        }
      }
      half = 0.0;
      return parameter(t);
    };
    if (seg.seamStart)
    {
      seg.seamInMiddle = middle(seg.seamIn, std::floor(parameter(seg.seamIn)), seg.seamInHalf);
    }
    if (seg.seamEnd)
    {
      seg.seamOutMiddle =
        middle(seg.seamOut, std::ceil(parameter(seg.seamOut)) - 1.0, seg.seamOutHalf);
    }
  }

  /// Whether applyBounds closes both ends of every ray (SkipUnhitPixels): brick-face bounds, and
  /// every corner of the volume's box grown by the faces' margin strictly between the near and
  /// far planes in eye depth (rays run from the near plane to the far one).
  bool boundsCloseEveryRay() const
  {
    const PassOneBounds& b = this->Frame.bounds;
    if (!this->Frame.usePassOneBounds || b.stackAxis >= 0 || !b.firstHitEyeDepth ||
      !b.lastHitEyeDepth || this->Frame.width <= 0 || this->Frame.height <= 0)
    {
      return false;
    }
    auto eyeDepth = [&](const glm::dvec3& x)
    { return glm::dot(glm::dvec3(b.eyeDepthPlane), x) + b.eyeDepthPlane.w; };
    const int cx = this->Frame.width / 2;
    const int cy = this->Frame.height / 2;
    const double nearDepth = eyeDepth(this->View.unproject(cx, cy, 0.0));
    const double farDepth = eyeDepth(this->View.unproject(cx, cy, 1.0));
    if (!(farDepth > nearDepth) || !std::isfinite(nearDepth) || !std::isfinite(farDepth))
    {
      return false;
    }
    // A margin of a millionth of the depth range for the rounding of the rays' clipping.
    const double margin = 1e-6 * (farDepth - nearDepth);
    const glm::dvec3 grow(b.faceMargin);
    const glm::dvec3 low = this->BoxLow - grow;
    const glm::dvec3 high = this->BoxMax + grow;
    for (int corner = 0; corner < 8; ++corner)
    {
      const glm::dvec3 index(corner & 1 ? high.x : low.x, corner & 2 ? high.y : low.y,
        corner & 4 ? high.z : low.z);
      const double depth = eyeDepth(glm::dvec3(this->IndexToWorld * glm::dvec4(index, 1.0)));
      if (!(depth > nearDepth + margin && depth < farDepth - margin))
      {
        return false;
      }
    }
    return true;
  }

  void applyBounds(std::size_t pixel, const Ray& ray, const glm::dvec3& origin,
    const glm::dvec3& indexDirection, double tEnter, double tExit, Segment& seg) const
  {
    const PassOneBounds& b = this->Frame.bounds;
    const int axis = b.stackAxis;
    double slabMargin = 0.0; // world distance: half a slab along the ray (slices only)
    bool nearOpen = tEnter <= 0.0;
    bool farOpen = tExit >= ray.length;
    if (axis >= 0)
    {
      const double along = std::abs(indexDirection[axis]);
      const double across = std::max(
        std::abs(indexDirection[(axis + 1) % 3]), std::abs(indexDirection[(axis + 2) % 3]));
      if (!(along > 0.0) || across > 2.0 * along)
      {
        return; // too oblique for the slab argument: cast the whole ray
      }
      slabMargin = b.halfSlabThickness / along * 1.0001;
    }
    else
    {
      // The brick faces reach faceMargin beyond the volume: a ray that starts (ends) within that
      // of the volume may start (end) inside a visible brick, whose clipped faces say nothing.
      double grownEnter = 0.0;
      double grownExit = 0.0;
      const glm::dvec3 grow(b.faceMargin);
      if (clipSegmentToBox(origin, indexDirection, this->BoxLow - grow, this->BoxMax + grow, 0.0,
            ray.length, grownEnter, grownExit))
      {
        nearOpen = nearOpen || grownEnter <= 0.0;
        farOpen = farOpen || grownExit >= ray.length;
      }
    }
    // A ray that starts (ends) inside the volume may meet material that the near (far) plane
    // clipped from pass 1: there pass 1 says nothing and that end stays open.
    const float first = b.firstHitEyeDepth[pixel];
    const float last = b.lastHitEyeDepth[pixel];
    const bool hit = first <= last;
    if (!hit)
    {
      if (!nearOpen && !farOpen)
      {
        seg.stop = seg.start; // pass 1 saw no material on this ray
      }
      return;
    }
    // Eye depth is affine along the ray: depth(t) = depthAtOrigin + t * depthPerDistance.
    const glm::dvec3 plane(b.eyeDepthPlane);
    const double depthAtOrigin = glm::dot(plane, ray.origin) + b.eyeDepthPlane.w;
    const double depthPerDistance = glm::dot(plane, ray.direction);
    if (!(depthPerDistance > 0.0))
    {
      return; // a ray that does not move away from the camera: cast it whole
    }
    auto distance = [&](double depth) { return (depth - depthAtOrigin) / depthPerDistance; };
    // Half a slab along the ray, plus the float precision of the stored depths (2^-20 of them).
    const double precision =
      std::ldexp(std::max(std::abs(double(first)), std::abs(double(last))), -20) /
      depthPerDistance;
    const double margin = slabMargin + precision;
    // One step more at each end: the segment that straddles a bound is integrated as the
    // unbounded ray integrates it.
    const double slack = margin + this->Frame.sampleDistance;
    if (!nearOpen)
    {
      seg.start = std::max(seg.start, distance(first) - slack);
    }
    if (!farOpen)
    {
      seg.stop = std::min(seg.stop, distance(last) + slack);
    }
  }

  template <typename T>
  void castTile(const Field<T>& field, int tile, float* rgba, RayCastStatistics& stats) const
  {
    const int tilesX = (this->Frame.width + TileSize - 1) / TileSize;
    const int x0 = (tile % tilesX) * TileSize;
    const int y0 = (tile / tilesX) * TileSize;
    const int x1 = std::min(x0 + TileSize, this->Frame.width);
    const int y1 = std::min(y0 + TileSize, this->Frame.height);
    for (int py = y0; py < y1; ++py)
    {
      for (int px = x0; px < x1; ++px)
      {
        float* out = rgba + 4 * (static_cast<std::size_t>(py) * this->Frame.width + px);
        out[0] = out[1] = out[2] = out[3] = 0.0f;
        float* hitDistance = this->Frame.firstHitDistance
          ? this->Frame.firstHitDistance + static_cast<std::size_t>(py) * this->Frame.width + px
          : nullptr;
        if (hitDistance)
        {
          *hitDistance = -1.0f;
        }
        if (this->SkipUnhitPixels)
        {
          const std::size_t pixel = static_cast<std::size_t>(py) * this->Frame.width + px;
          if (!(this->Frame.bounds.firstHitEyeDepth[pixel] <=
                this->Frame.bounds.lastHitEyeDepth[pixel]))
          {
            continue; // pass 1 saw nothing here and no end of the ray is open: no ray
          }
        }
        const Ray ray = this->View.pixelRay(px, py);
        glm::dvec3 origin;
        glm::dvec3 direction;
        Segment seg;
        seg.shift = this->Frame.jitter ? jitterOffset(px, py) - 0.5 : 0.0;
        if (!this->segment(px, py, ray, origin, direction, seg))
        {
          continue;
        }
        if (this->Frame.blendMode != BlendMode::Composite && this->Frame.componentCount > 1)
        {
          this->castIntensityComponentsRay<T>(origin, direction, seg, out, hitDistance, stats);
        }
        else if (this->Frame.blendMode != BlendMode::Composite)
        {
          this->castIntensityRay(field, origin, direction, seg, out, hitDistance, stats);
        }
        else if (this->Frame.isoCount > 0)
        {
          this->castIsoRay(field, ray, origin, direction, seg, out, hitDistance, stats);
        }
        else if (this->Frame.componentCount > 1)
        {
          this->castComponentsRay<T>(ray, origin, direction, seg, out, hitDistance, stats);
        }
        else
        {
          this->castRay(field, ray, origin, direction, seg, out, hitDistance, stats);
        }
      }
    }
  }

  /// The world-space gradient at index-space p, normalised: the scalar range per smallest voxel
  /// spacing has length 1 (see normalizedGradientToWorld).
  /// (Inlined, with the product written out: GCC otherwise calls glm's out of line from the
  /// large loop, once or twice per visible step.)
  template <typename T>
  HV_ALWAYS_INLINE glm::vec3 normalizedGradient(const Field<T>& field, const glm::vec3& p) const
  {
    return this->toNormalizedWorld(field.gradient(p));
  }

  /// normalizedGradient(field, p) through a cache of the last cell's differences (bit for bit).
  template <typename T>
  HV_ALWAYS_INLINE glm::vec3 normalizedGradient(
    const Field<T>& field, const glm::vec3& p, typename Field<T>::GradientCache& cache) const
  {
    return this->toNormalizedWorld(field.gradient(p, cache));
  }

  /// The gradient opacity at gradient g: |g| times `scale` through the function, clamped to
  /// [0, 1] (a gradient that is not finite counts as zero).
  static float gradientOpacityFactor(
    const SampledFunction& gradientOpacity, const glm::vec3& g, float scale)
  {
    const float magnitude = lengthOf(g);
    return std::min(
      std::max(gradientOpacity(std::isfinite(magnitude) ? magnitude * scale : 0.0f), 0.0f), 1.0f);
  }

  /// normalizedGradient at p into g and, where `two`, at q into h (the two shading points of a
  /// step), else h = g; through `cache`, so that points of one cell share the voxel reads.
  template <typename T>
  HV_ALWAYS_INLINE void normalizedGradients(const Field<T>& field, const glm::vec3& p,
    const glm::vec3& q, bool two, glm::vec3& g, glm::vec3& h,
    typename Field<T>::GradientCache& cache) const
  {
    g = this->normalizedGradient(field, p, cache);
    h = two ? this->normalizedGradient(field, q, cache) : g;
  }

  /// An index-space gradient as normalizedGradient gives it.
  HV_ALWAYS_INLINE glm::vec3 toNormalizedWorld(const glm::vec3& g) const
  {
    const glm::mat3& m = this->GradientToWorld;
    return glm::vec3(m[0][0] * g.x + m[1][0] * g.y + m[2][0] * g.z,
      m[0][1] * g.x + m[1][1] * g.y + m[2][1] * g.z, m[0][2] * g.x + m[1][2] * g.y + m[2][2] * g.z);
  }

  /// World position of index-space p, where a positional light needs it.
  glm::vec3 worldPosition(const glm::vec3& p) const
  {
    return this->Lights && this->Lights->needsPosition()
      ? glm::vec3(this->IndexToWorld * glm::dvec4(glm::dvec3(p), 1.0))
      : glm::vec3(0.0f);
  }

  /// Colour of a classified sample at p, shaded when shading is on (with `gradient`, the
  /// normalised gradient at p, where the caller has it already).
  template <typename T>
  HV_ALWAYS_INLINE glm::vec3 sampleColor(const Field<T>& field, const glm::vec3& p,
    const glm::vec4& classified,
    const glm::vec3& worldDirection, const glm::vec3* gradient = nullptr) const
  {
    const glm::vec3 color =
      this->Frame.colorComponents > 0 ? this->dependentColor<T>(p) : glm::vec3(classified);
    const ShadingParameters& shading = this->Shading;
    if (!shading.enabled)
    {
      return color;
    }
    return this->shade(
      color, gradient ? *gradient : this->normalizedGradient(field, p), p, worldDirection, shading);
  }

  /// The mean of sampleColor at p and at q (gradients g and h) weighted by w and 1 - w; under
  /// the headlight the two shadings share one loop.
  template <typename T>
  HV_ALWAYS_INLINE glm::vec3 meanSampleColor(const Field<T>& field, const glm::vec3& p,
    const glm::vec3& q, const glm::vec4& classified, const glm::vec3& worldDirection,
    const glm::vec3& g, const glm::vec3& h, float w) const
  {
    const ShadingParameters& shading = this->Shading;
    glm::vec3 color;
    if (shading.enabled && !this->Lights && this->Frame.colorComponents == 0 &&
      this->headlightMean(classified, lengthOf(g), lengthOf(h), dotOf(g, worldDirection),
        dotOf(h, worldDirection), w, color))
    {
      return color;
    }
    return w * this->sampleColor(field, p, classified, worldDirection, &g) +
      (1.0f - w) * this->sampleColor(field, q, classified, worldDirection, &h);
  }

  /// The headlight's mean shading of two points (meanSampleColor) from their gradients' lengths
  /// mg, mh and dot products with the view direction; false where a gradient is too small or
  /// not finite (each point is then shaded as shade() does).
  HV_ALWAYS_INLINE bool headlightMean(const glm::vec4& classified, float mg, float mh,
    float dotG, float dotH, float w, glm::vec3& color) const
  {
    const float minimum = this->Frame.minimumGradient;
    if (!(std::isfinite(mg) && mg > minimum && std::isfinite(mh) && mh > minimum))
    {
      return false;
    }
    color = shadeHeadlightMean(
      glm::vec3(classified), std::abs(dotG) / mg, std::abs(dotH) / mh, w, this->Shading);
    return true;
  }

#if HV_KERNEL_AVX2
  /// normalizedGradient at p (lanes 0-2) and at q (lanes 4-6), lanes 3 and 7 zero: both points'
  /// index-space gradients (Field::gradientPairAvx2) and their world transforms in AVX2 lanes,
  /// the products summed by explicit FMAs (the same operations for every field type).
  template <typename T>
  HV_ALWAYS_INLINE __m256 normalizedGradientPairAvx2(const Field<T>& field, const glm::vec3& p,
    const glm::vec3& q, typename Field<T>::GradientCache& cache) const
  {
    const __m256 g = field.gradientPairAvx2(p, q, cache);
    const float* m = this->GradientToWorldLanes;
    const __m256 x = _mm256_permute_ps(g, _MM_SHUFFLE(0, 0, 0, 0));
    const __m256 y = _mm256_permute_ps(g, _MM_SHUFFLE(1, 1, 1, 1));
    const __m256 z = _mm256_permute_ps(g, _MM_SHUFFLE(2, 2, 2, 2));
    return _mm256_fmadd_ps(_mm256_loadu_ps(m + 16), z,
      _mm256_fmadd_ps(_mm256_loadu_ps(m + 8), y, _mm256_mul_ps(_mm256_loadu_ps(m), x)));
  }

  /// meanSampleColor under the headlight (no lights, no colour components) from the gradient
  /// pair r of normalizedGradientPairAvx2: the lengths and the dot products with the view
  /// direction in its lanes.
  template <typename T>
  HV_ALWAYS_INLINE glm::vec3 meanHeadlightColorAvx2(const Field<T>& field, const glm::vec3& p,
    const glm::vec3& q, const glm::vec4& classified, const glm::vec3& worldDirection, __m256 r,
    float w) const
  {
    const __m128 d = _mm_set_ps(0.0f, worldDirection.z, worldDirection.y, worldDirection.x);
    const __m256 squares = _mm256_mul_ps(r, r);
    const __m256 products = _mm256_mul_ps(r, _mm256_set_m128(d, d));
    // Per half: (xx + yy, zz + 0, xd + yd, zd + 0), then (|g|^2, g.d, ...).
    const __m256 pairs = _mm256_hadd_ps(squares, products);
    const __m256 sums = _mm256_hadd_ps(pairs, pairs);
    float s[8];
    _mm256_storeu_ps(s, sums);
    glm::vec3 color;
    if (this->headlightMean(
          classified, std::sqrt(s[0]), std::sqrt(s[4]), s[1], s[5], w, color))
    {
      return color;
    }
    float lanes[8];
    _mm256_storeu_ps(lanes, r);
    const glm::vec3 g(lanes[0], lanes[1], lanes[2]);
    const glm::vec3 h(lanes[4], lanes[5], lanes[6]);
    return w * this->sampleColor(field, p, classified, worldDirection, &g) +
      (1.0f - w) * this->sampleColor(field, q, classified, worldDirection, &h);
  }
#endif

  /// `color` shaded with the normalised gradient g at index-space p under the frame's lights.
  HV_ALWAYS_INLINE glm::vec3 shade(const glm::vec3& color, const glm::vec3& g, const glm::vec3& p,
    const glm::vec3& worldDirection, const ShadingParameters& shading) const
  {
    const float magnitude = lengthOf(g);
    // A gradient that is not finite (next to a non-finite voxel) counts as zero (optical model).
    const bool shaded = std::isfinite(magnitude) && magnitude > this->Frame.minimumGradient;
    if (!this->Lights)
    {
      return shaded
        ? shadeHeadlight(color, std::abs(dotOf(g, worldDirection)) / magnitude, shading)
        : shadeFlat(color, shading);
    }
    return shaded ? shadeLights(color, g / magnitude, -worldDirection, this->worldPosition(p),
                      shading, *this->Lights)
                  : shadeFlatLights(color, this->worldPosition(p), shading, *this->Lights);
  }

  /// The colour of dependent components at p (RayCastFrame::colorComponents).
  template <typename T>
  glm::vec3 dependentColor(const glm::vec3& p) const
  {
    if (this->Frame.colorComponents == 1)
    {
      const float v = Field<T>(this->Frame.colorVolumes[0]).sample(p);
      return glm::vec3(this->Frame.colorTable->lookup(v));
    }
    glm::vec3 rgb;
    for (int c = 0; c < 3; ++c)
    {
      rgb[c] = Field<T>(this->Frame.colorVolumes[c]).sample(p) * this->Frame.colorScale;
    }
    return glm::clamp(rgb, 0.0f, 1.0f);
  }

  /// Iso-surface mode: cell traversal from the segment's start to the nearest crossing of an iso
  /// value whose opacity is not zero, shaded, with that opacity (optical model, "Blend modes").
  template <typename T>
  void castIsoRay(const Field<T>& field, const Ray& ray, const glm::dvec3& origin,
    const glm::dvec3& direction, const Segment& seg, float* out, float* hitDistance,
    RayCastStatistics& stats) const
  {
    if (seg.pieceCount == 0)
    {
      return;
    }
    ++stats.raysCast;
    // The nearest crossing inside the kept region: the pieces in order, the first that holds one.
    // The cells' walk stays within the samples' box: where the box reaches beyond it (cell
    // data), the clamped rim holds no surface. A crossing of a value of opacity 0 is no surface:
    // the walk goes on a millionth of a voxel past it (at most MaxIsoCrossings such crossings).
    constexpr int MaxIsoCrossings = 256;
    const double past = 1.0e-6 / std::max(glm::length(direction), 1e-300);
    IsoHit hit;
    float opacity = 0.0f;
    int crossings = 0;
    for (int i = 0; i < seg.pieceCount && !hit.found && crossings < MaxIsoCrossings; ++i)
    {
      double start = std::max(seg.pieces[i].start, seg.start);
      double stop = seg.pieces[i].stop;
      if (this->Frame.volume.boxMargin > 0.0 &&
        !clipSegmentToBox(origin, direction, glm::dvec3(0.0), glm::dvec3(field.dims() - 1), start,
          stop, start, stop))
      {
        continue;
      }
      while (crossings < MaxIsoCrossings && start < stop)
      {
        hit = firstIsoCrossing(
          field, origin, direction, start, stop, this->Frame.isoValues, this->Frame.isoCount);
        stats.cellsVisited += hit.cells;
        if (!hit.found)
        {
          break;
        }
        ++crossings;
        opacity = this->Frame.isoOpacities ? this->Frame.isoOpacities[hit.isoIndex] : 1.0f;
        if (opacity > 0.0f)
        {
          break;
        }
        hit.found = false;
        start = hit.t + past;
      }
    }
    if (!hit.found)
    {
      return;
    }
    ++stats.samples;
    ++stats.oracleSamples;
    const glm::vec3 p(origin + hit.t * direction);
    const glm::vec4 classified(this->Frame.isoColors[hit.isoIndex], opacity);
    const glm::vec3 color = this->sampleColor(field, p, classified, glm::vec3(ray.direction));
    // Premultiplied, as the composite rays' pixels (for opacity 1 the colour itself).
    out[0] = opacity * color.r;
    out[1] = opacity * color.g;
    out[2] = opacity * color.b;
    out[3] = opacity;
    if (hitDistance)
    {
      *hitDistance = static_cast<float>(hit.t);
    }
  }

  /// One ray's walk over the brick grid: sample m lies at distance entry + (m + 1/2) step along
  /// origin + t direction (index space).
  struct BrickWalk
  {
    const BrickGrid* grid = nullptr;
    const std::uint8_t* rangeVisible = nullptr;
    /// Per axis, the ray's parameter at index-space plane x is x faceScale - faceOffset (an axis
    /// along which the ray does not move: 0 and -infinity, so never reached).
    glm::dvec3 faceScale{ 0.0 };
    glm::dvec3 faceOffset{ 0.0 };
    glm::ivec3 faceAhead{ 0 }; ///< per axis, 1 where the ray leaves a brick by its upper face
    double inverseStep = 1.0;
    /// The index of the last sample at parameter t is floor(t inverseStep - lastOffset).
    double lastOffset = 0.0;
    bool cells = false; ///< whether to look at the cells inside visible fine bricks
    /// With `cells`: samples before fineEnd lie in a visible fine brick (looked at once).
    mutable long fineEnd = std::numeric_limits<long>::min();
    /// Optional: the fine bricks' occupancy per coarse brick (FineOccupancy). With it, the
    /// visible coarse brick last looked at: its mask, its first fine brick, and maskLast, the
    /// ray's last sample in it (at most the piece's last), with that sample's fine brick (found
    /// when first needed: maskLastKnown).
    const FineOccupancy* occupancy = nullptr;
    mutable std::uint64_t mask = 0;
    mutable glm::ivec3 maskFirstFine{ 0 };
    mutable glm::ivec3 maskLastFine{ 0 };
    mutable long maskLast = std::numeric_limits<long>::min();
    mutable bool maskLastKnown = false;

    /// The ray origin + t direction (index space) whose sample m lies at t = entry + (m + 1/2 +
    /// shift) step.
    void setRay(const glm::dvec3& origin, const glm::dvec3& direction, double entry, double step,
      double shift)
    {
      for (int axis = 0; axis < 3; ++axis)
      {
        const double w = 1.0 / direction[axis];
        const bool moves = w != 0.0 && std::isfinite(w);
        this->faceScale[axis] = moves ? w : 0.0;
        this->faceOffset[axis] =
          moves ? origin[axis] * w : -std::numeric_limits<double>::infinity();
        this->faceAhead[axis] = moves && w > 0.0 ? 1 : 0;
      }
      this->inverseStep = 1.0 / step;
      // A margin of 1e-6 sample: the rounding of these products (relative 1e-16 of parameters
      // of at most some 1e4 samples) may then only make a brick's last sample one earlier (a
      // sample more taken in it, never one outside it counted in).
      this->lastOffset = entry * this->inverseStep + 0.5 + shift + 1.0e-6;
    }

    /// log2 of a size (>= 1) that is a power of two, else -1 (brick sizes are, by default: a
    /// shift then locates a brick, cells being >= 0, instead of a division).
    static int powerOfTwo(int size)
    {
      return (size & (size - 1)) == 0 ? __builtin_ctz(static_cast<unsigned>(size)) : -1;
    }

    bool visibleRange(const std::uint8_t* range) const
    {
      return range[0] <= range[1] &&
        this->rangeVisible[static_cast<std::size_t>(range[1]) * ValueBins::Count + range[0]];
    }

    /// The cell along one axis (of `dim` voxels) holding index-space coordinate x, as
    /// Field::sample locates it (clamped to the volume).
    static int cellAlong(float x, int dim)
    {
      const float clamped = std::min(std::max(x, 0.0f), static_cast<float>(dim - 1));
      return std::min(static_cast<int>(clamped), dim - 2);
    }

    /// The brick (of `size` cells, log2 sizeShift where a power of two, `count` in all) of a cell.
    static int brickAlong(int cell, int size, int sizeShift, int count)
    {
      return std::min(sizeShift >= 0 ? cell >> sizeShift : cell / size, count - 1);
    }

    /// The fine brick holding the cell of p, as locate() finds it.
    glm::ivec3 fineBrickOf(const glm::vec3& p) const
    {
      const BrickLevel& fine = this->grid->fine;
      const int sizeShift = powerOfTwo(fine.size);
      glm::ivec3 brick;
      for (int axis = 0; axis < 3; ++axis)
      {
        brick[axis] = brickAlong(
          cellAlong(p[axis], this->grid->dims[axis]), fine.size, sizeShift, fine.bricks[axis]);
      }
      return brick;
    }

    /**
     * The brick of `size` cells (`count` per axis) holding the cell of index-space sample
     * position p (as Field::sample locates it), and the index of the ray's last sample inside it.
     */
    long locate(int size, const glm::ivec3& count, const glm::vec3& p, glm::ivec3& brick) const
    {
      const glm::ivec3& dims = this->grid->dims;
      double exit = std::numeric_limits<double>::infinity();
      const int sizeShift = powerOfTwo(size);
      for (int axis = 0; axis < 3; ++axis)
      {
        brick[axis] = brickAlong(cellAlong(p[axis], dims[axis]), size, sizeShift, count[axis]);
        // The face the ray leaves through along this axis.
        const int face = std::min((brick[axis] + this->faceAhead[axis]) * size, dims[axis] - 1);
        exit = std::min(exit, face * this->faceScale[axis] - this->faceOffset[axis]);
      }
      const double last = exit * this->inverseStep - this->lastOffset;
      // Far beyond any ray's samples (a ray along a face): saturate rather than overflow.
      if (!(last < 9.0e18))
      {
        return std::numeric_limits<long>::max() - 1;
      }
      if (!(last >= -1.0))
      {
        return -1;
      }
      const long whole = static_cast<long>(last); // floor: truncation, less one below zero
      return whole - (static_cast<double>(whole) > last ? 1 : 0);
    }

    /**
     * The brick of `level` holding the cell of p: whether it is visible, its bins (`range`), and
     * the index of the ray's last sample inside it.
     */
    HV_ALWAYS_INLINE long examine(const BrickLevel& level, const glm::vec3& p, bool& visible,
      std::uint8_t range[2]) const
    {
      glm::ivec3 brick;
      return this->examine(level, p, visible, range, brick);
    }
    HV_ALWAYS_INLINE long examine(const BrickLevel& level, const glm::vec3& p, bool& visible,
      std::uint8_t range[2], glm::ivec3& brick) const
    {
      const long last = this->locate(level.size, level.bricks, p, brick);
      const std::uint8_t* r = &level.ranges[2 * level.index(brick)];
      range[0] = r[0];
      range[1] = r[1];
      visible = this->visibleRange(range);
      return last;
    }

    /// Likewise for the cell of p (the grid's cell level).
    long examineCell(const glm::vec3& p, bool& visible, std::uint8_t range[2]) const
    {
      glm::ivec3 cell;
      const long last = this->locate(1, this->grid->dims - 1, p, cell);
      this->grid->cellRange(cell, range);
      visible = this->visibleRange(range);
      return last;
    }

    /// Whether the cell of p is visible (its bins in `range`), without the ray's exit from it.
    bool cellVisible(const glm::vec3& p, std::uint8_t range[2]) const
    {
      const glm::ivec3& dims = this->grid->dims;
      glm::ivec3 cell;
      for (int axis = 0; axis < 3; ++axis)
      {
        cell[axis] = cellAlong(p[axis], dims[axis]);
      }
      const int size = this->grid->fine.size;
      const int sizeShift = powerOfTwo(size);
      const glm::ivec3 fine = sizeShift >= 0 ? cell >> sizeShift : cell / size;
      BrickGrid::decodeCellRange(this->grid->cells[this->grid->cellIndex(cell)],
        &this->grid->fine.ranges[2 * this->grid->fine.index(fine)], range);
      return this->visibleRange(range);
    }

    /// The bins of an invisible brick (coarse, fine or cell) that holds the cell of index-space
    /// position p, in `range`; false where all are visible.
    bool invisibleRange(const glm::vec3& p, std::uint8_t range[2]) const
    {
      bool visible = true;
      this->examine(this->grid->coarse, p, visible, range);
      if (visible)
      {
        this->examine(this->grid->fine, p, visible, range);
      }
      if (visible && this->cells)
      {
        this->examineCell(p, visible, range);
      }
      return !visible;
    }

    /**
     * With the occupancy masks, inside the visible coarse brick of maskLast: whether no fine
     * brick is visible in the box between `fine` (that of a sample of the ray in this coarse
     * brick) and that of maskLast. Then every sample between the two lies in an invisible fine
     * brick (sample positions are monotonic along each axis), and the fine walk would leap them
     * all, brick by brick, to maskLast.
     */
    template <typename Position>
    bool fineBoxEmpty(const glm::ivec3& fine, const Position& position) const
    {
      if (!this->maskLastKnown)
      {
        this->maskLastFine = this->fineBrickOf(position(static_cast<double>(this->maskLast)));
        this->maskLastKnown = true;
      }
      const glm::ivec3 lo = glm::min(fine, this->maskLastFine) - this->maskFirstFine;
      const glm::ivec3 hi = glm::max(fine, this->maskLastFine) - this->maskFirstFine;
      const int ratio = this->occupancy->ratio;
      return lo.x >= 0 && lo.y >= 0 && lo.z >= 0 && hi.x < ratio && hi.y < ratio &&
        hi.z < ratio && (this->mask & this->occupancy->box(lo, hi)) == 0;
    }

    /**
     * The last sample of the run of invisible bricks (coarse, then fine inside a visible coarse
     * one, then cells inside a visible fine one where `cells`) that holds sample m, or m itself
     * where its brick is visible: every step between two samples of the run is transparent, and
     * so is one into a touching invisible brick (`bricksTouch`: no step reaches beyond a
     * touching brick). `position(m)` gives sample m; samples before coarseEnd lie in a visible
     * coarse brick, nextCheck is where to look again; `leapt` counts the bricks leapt over.
     * Where sample m lies in an invisible brick, `run` says so and gives the bins of the run's
     * first brick (holding m) and last brick (holding the sample returned).
     */
    struct Run
    {
      bool invisible = false;
      std::uint8_t first[2] = { 0, 0 };
      std::uint8_t last[2] = { 0, 0 };
    };
    template <typename Position>
    HV_ALWAYS_INLINE long leap(long m, long endSample, bool bricksTouch, const Position& position,
      long& coarseEnd, long& nextCheck, long long& leapt, Run& run, bool lookAtCells = true) const
    {
      const bool cellsNow = this->cells && lookAtCells;
      long target = m; // the sample being examined
      long land = m;   // the last sample of the run of invisible bricks so far
      run.invisible = false;
      for (;;)
      {
        const glm::vec3 p = position(static_cast<double>(target));
        bool visible = true;
        long lastInside = 0;
        std::uint8_t range[2] = { 0, 0 };
        const std::uint8_t* lastRange = range; // the bins of the brick of the last sample leapt
        if (target >= coarseEnd)
        {
          glm::ivec3 coarse;
          lastInside = this->examine(this->grid->coarse, p, visible, range, coarse);
          coarseEnd = visible ? lastInside + 1 : target;
          if (visible && this->occupancy)
          {
            this->mask = this->occupancy->masks[this->grid->coarse.index(coarse)];
            this->maskFirstFine = coarse * this->occupancy->ratio;
            this->maskLast = std::min(lastInside, endSample - 1);
            this->maskLastKnown = false;
          }
        }
        if (visible && this->cells && target < this->fineEnd)
        {
          lastInside = this->fineEnd - 1; // still in the visible fine brick looked at before
        }
        else if (visible)
        {
          glm::ivec3 fine;
          lastInside = this->examine(this->grid->fine, p, visible, range, fine);
          this->fineEnd = visible && this->cells ? lastInside + 1 : target;
          if (!visible && this->occupancy && bricksTouch && lastInside >= target &&
            lastInside < this->maskLast && this->fineBoxEmpty(fine, position))
          {
            // Every sample up to maskLast lies in an invisible fine brick: leap on to it.
            lastInside = this->maskLast;
            lastRange = &this->grid->fine.ranges[2 * this->grid->fine.index(this->maskLastFine)];
          }
        }
        if (visible && cellsNow && lastInside >= target)
        {
          // A visible cell: look again at the next sample (cheaper than the ray's exit from the
          // cell); an invisible one: its last sample.
          if (this->cellVisible(p, range))
          {
            nextCheck = target + 1;
            return target > m ? target - 1 : m;
          }
          lastInside = this->examineCell(p, visible, range);
        }
        if (visible || lastInside < target)
        {
          // Material (or a sample the brick's box disowns): sample from here on.
          nextCheck = std::max(lastInside, target) + 1;
          return target > m ? target - 1 : m;
        }
        ++leapt;
        if (!run.invisible)
        {
          run.first[0] = range[0];
          run.first[1] = range[1];
        }
        run.last[0] = lastRange[0];
        run.last[1] = lastRange[1];
        run.invisible = true;
        land = std::min(lastInside, endSample - 1);
        nextCheck = land + 1;
        if (!bricksTouch || lastInside + 1 >= endSample)
        {
          return land; // the next sample may lie in a brick that does not touch this one
        }
        target = lastInside + 1;
      }
    }
  };

  /**
   * Whether every step between table coordinate x (< 0: not finite) and a sample of a brick
   * whose bins are range[0..1] adds nothing: x is not finite (the step keeps the half next to
   * the brick's sample, which is transparent), or no table entry between x and the brick's
   * coordinates has any extinction.
   */
  bool transparentWithBins(float x, const std::uint8_t* range) const
  {
    if (x < 0.0f)
    {
      return true;
    }
    const float from = this->BinFrom[range[0]];
    const float to = this->BinTo[range[1]];
    return this->Frame.table->transparentBetween(std::min(x, from), std::max(x, to));
  }

  /// Whether every step between a sample of a brick whose bins are a[0..1] and one of a brick
  /// whose bins are b[0..1] adds nothing (no extinction between their coordinates).
  bool transparentBins(const std::uint8_t* a, const std::uint8_t* b) const
  {
    const float from = std::min(this->BinFrom[a[0]], this->BinFrom[b[0]]);
    const float to = std::max(this->BinTo[a[1]], this->BinTo[b[1]]);
    return this->Frame.table->transparentBetween(from, to);
  }

  template <typename T>
  void castRay(const Field<T>& field, const Ray& ray, const glm::dvec3& origin,
    const glm::dvec3& direction, const Segment& seg, float* out, float* hitDistance,
    RayCastStatistics& stats) const
  {
    const double step = this->Frame.sampleDistance;
    // Sample m lies at entry + (m + 1/2) step. Positions are computed from m, never accumulated,
    // so that a ray that skips (or is cropped) takes bit-identical samples to one that does not.
    // The steps of each kept piece; a piece shorter than half a step (near a silhouette edge or a
    // cropping plane) may hold no sample of the lattice, yet it holds material: one partial step.
    PieceSteps steps[IndexKeptRegion::MaxIntervals];
    const int stepped = this->keptSteps(seg, steps, stats);
    if (stepped == 0)
    {
      return;
    }
    ++stats.raysCast;
    const TransferTable& table = *this->Frame.table;
    const glm::vec3 worldDirection(ray.direction);
    const glm::dvec3 entryPoint(origin + seg.entry * direction);
    const glm::dvec3 delta(step * direction);
    const float termination = this->Frame.earlyTerminationOpacity;
    const float refinement = this->Frame.refinementThreshold;
    const double shift = seg.shift;
    // By value: the hot loop keeps the lattice in registers.
    const RayPoints points(entryPoint, delta);
    auto position = [points, shift](double m) { return points.at((m + 0.5) + shift); };

    // A classified point of the ray: its table coordinate (-1 where the scalar is not finite)
    // and the extinction integral up to it.
    // Also the run of extinction-free table cells that holds it (TransferTable::transparentRun;
    // -1: none, or not finite): two points of one run make an empty step at once.
    struct Point
    {
      float x = -1.0f;
      int run = -1;
      double e = 0.0;
    };
    long long samples = 0;
    // The values of lattice samples [bufferStart, bufferStart + 4), sampled four at a time: the
    // loop walks the lattice, and sampleLattice4 gives each sample's bits (a leap or a piece's
    // start refills it at its sample; the few samples past a ray's end cost a little work).
    // (Samples lie in [-1, max / 4]: far from this start, no difference overflows.)
    long bufferStart = std::numeric_limits<long>::min() / 2;
    float buffer[4];
    // Point at sample parameter m: a lattice sample (m a whole number of type long) or any
    // other (double: a piece's end, a sub-step); field.sample(position(m)) either way, bit for bit.
    auto classify = [&](auto m) HV_ALWAYS_INLINE
    {
      ++samples;
      float value;
      if constexpr (std::is_integral<decltype(m)>::value)
      {
        if (static_cast<unsigned long>(m - bufferStart) >= 4)
        {
          bufferStart = m;
          field.sampleLattice4(points, static_cast<double>(m), shift, buffer);
        }
        value = buffer[m - bufferStart];
      }
      else
      {
        value = field.sampleAlong(points, (m + 0.5) + shift);
      }
      Point q;
      q.x = table.coordinate(value);
      if (q.x >= 0.0f)
      {
        q.run = table.transparentRun(q.x);
        q.e = table.extinctionIntegral(q.x, q.run);
      }
      return q;
    };

    // The ray is a chain of steps [sample m, sample m + 1], each integrated for a scalar that
    // varies linearly along it (pre-integration: a transfer-function feature between two
    // samples is not lost) and shaded at its middle. A step across which the opacity changes
    // sharply (a steep transfer function crossing the ray: a surface) is split into sub-steps of
    // the true field. Where the scalar is not finite the ray holds nothing: a step with one such
    // end keeps the half next to its finite end.
    // True where no value between the two points' has any extinction (the running integral does
    // not grow between two different values, or the one value is transparent).
    auto transparent = [&](const Point& a, const Point& b)
    { return a.e == b.e && (a.x != b.x || table.opacity(a.x) <= 0.0f); };
    Accumulator acc;
    long long firstVisible = -1;
    // The first sample of the last step that added something (LONG_MIN: none yet).
    long lastAdded = std::numeric_limits<long>::min();
    // Samples taken when the current step began (its end point included), and whether the step
    // added anything: the oracle counts the samples of the steps that did.
    long long stepStart = 0;
    bool stepVisible = false;
    long long oracle = 0;
    // Two shading points per step (add); the sub-steps of a refined step have one: they are
    // short, and two points there measured no closer to the optical model.
    const bool twoPoints = this->Frame.shadingPoints == 2 &&
      (this->Shading.enabled || this->GradientOpacity || this->Frame.colorComponents > 0);
    // The tail (TailStrides): from tail2 on, one shading point per step, no refinement, and
    // longer steps.
    const TailStrides strideOf(this->Frame.tailOpacity);
    const float tail2 = strideOf.first;
    // The last interior cell whose differences the ray's gradients read (most shading points,
    // and the sub-steps of a refined step, lie in the cell of the one before).
    typename Field<T>::GradientCache gradientCache;
    auto gradientFactor = [&](const glm::vec3& g)
    { return gradientOpacityFactor(*this->GradientOpacity, g, this->GradientMagnitudeScale); };
    // A step that adds something, pre-integrated between two points (at least one finite) that
    // are not transparent() together, shaded over `span`: its colour corrected for its
    // self-attenuation (StepNodes: a colour that changes along an opaque step counts more at its
    // front; taken as linear along the step), shaded at the attenuation-weighted mean of the
    // span, or, with `pair` (two-point shading), at the two nodes of its Gauss rule with their
    // weights. The part of a step that a seam cuts is shaded at the whole step's nodes, from
    // the depth the whole step would have at the part's extinction: for a constant extinction
    // and a linear colour the parts then composite to the whole step's pixel. A step with a non-finite
    // end has a transparent step's nodes (the middle, or Gauss-Legendre's two points) and no
    // correction.
    const StepQuadrature& quadrature = StepQuadrature::instance();
    auto add = [&](const Point& a, const Point& b, double length, const ShadingSpan& span,
                 bool pair, long m) HV_ALWAYS_INLINE
    {
      glm::vec4 classified;
      StepNodes nodes;
      if (a.x >= 0.0f && b.x >= 0.0f)
      {
        // integrate() in two parts: a step whose opacity rounds to 0 adds nothing, and its
        // colour is not computed.
        double depth;
        float alpha;
        if (!table.integrateOpacity(a.x, b.x, a.e, b.e, length, alpha, depth) || !(alpha > 0.0f))
        {
          return;
        }
#if HV_KERNEL_AVX2
        const glm::vec3 mean = table.meanColorAvx2(a.x, b.x, a.e, b.e);
#else
        const glm::vec3 mean = table.meanColor(a.x, b.x, a.e, b.e);
#endif
        classified = glm::vec4(mean, alpha);
        nodes = weighStep(quadrature, depth, span, [&](float shift) HV_ALWAYS_INLINE
          { classified = glm::vec4(table.shiftedColor(a.x, b.x, mean, shift), alpha); });
      }
      else
      {
        const Point& finite = a.x >= 0.0f ? a : b;
        length *= 0.5;
        classified = table.integrate(finite.x, finite.x, finite.e, finite.e, length);
      }
      if (!(classified.a > 0.0f))
      {
        return;
      }
      const bool two = twoPoints && pair && acc.alpha < tail2;
      glm::vec3 p;
      glm::vec3 q;
      shadingPoints(span, nodes, two, position, p, q);
      const float w = nodes.frontWeight;
      if (this->GradientOpacity)
      {
        // The material's opacity times the gradient opacity at |grad f| (the mean over the
        // shading points); it only lowers opacities, so every skip stays lossless.
        glm::vec3 g;
        glm::vec3 h;
        this->normalizedGradients(field, p, q, two, g, h, gradientCache);
        const float factor =
          two ? w * gradientFactor(g) + (1.0f - w) * gradientFactor(h) : gradientFactor(g);
        classified.a = scaleStepOpacity(classified.a, factor, length, this->Frame.unitDistance);
        if (!(classified.a > 0.0f))
        {
          return;
        }
        acc.add(two ? this->meanSampleColor(field, p, q, classified, worldDirection, g, h, w)
                    : this->sampleColor(field, p, classified, worldDirection, &g),
          classified.a);
      }
      else if (two && this->Shading.enabled)
      {
#if HV_KERNEL_AVX2
        if (!this->Lights && this->Frame.colorComponents == 0)
        {
          // Under the headlight: both points' gradients and shading terms in AVX2 lanes.
          acc.add(this->meanHeadlightColorAvx2(field, p, q, classified, worldDirection,
                    this->normalizedGradientPairAvx2(field, p, q, gradientCache), w),
            classified.a);
        }
        else
#endif
        {
          glm::vec3 g;
          glm::vec3 h;
          this->normalizedGradients(field, p, q, true, g, h, gradientCache);
          acc.add(this->meanSampleColor(field, p, q, classified, worldDirection, g, h, w),
            classified.a);
        }
      }
      else if (this->Shading.enabled)
      {
        // One shading point (two, shaded, is the branch above).
        const glm::vec3 g = this->normalizedGradient(field, p, gradientCache);
        acc.add(this->sampleColor(field, p, classified, worldDirection, &g), classified.a);
      }
      else
      {
        const glm::vec3 color = this->sampleColor(field, p, classified, worldDirection);
        acc.add(two
            ? w * color + (1.0f - w) * this->sampleColor(field, q, classified, worldDirection)
            : color,
          classified.a);
      }
      firstVisible = firstVisible < 0 ? m : firstVisible;
      lastAdded = m;
      stepVisible = true;
    };
    // Whether the step between two points adds nothing, however it is integrated: both ends
    // non-finite, or both finite and transparent() together.
    auto empty = [&](const Point& a, const Point& b)
    {
      if (a.run == b.run && a.run >= 0)
      {
        return true; // (what the test below says, without its reads)
      }
      return a.x >= 0.0f ? b.x >= 0.0f && transparent(a, b) : !(b.x >= 0.0f);
    };

    // The kept piece being traversed: where a seam cuts its first or last step, that step is
    // shaded at the whole ray's step (PieceSteps::shadingSpan).
    const PieceSteps* pieceNow = nullptr;
    // One step from point a (at sample parameter ma) to point b (at mb) that is not empty():
    // pre-integrated whole, or in sub-steps of the true field where the opacity changes sharply
    // across it. Out of line: most steps are empty, and the loop over them stays small.
    auto integrateVisible = [&](const Point a, double ma, const Point b, double mb,
                              long m) HV_NOINLINE
    {
      stepStart = samples - 1;
      stepVisible = false;
      const double span = mb - ma;
      const bool finite = a.x >= 0.0f && b.x >= 0.0f;
      // Split where the opacity changes sharply (a surface inside the step: the extinction is
      // far from constant over it, and the scalar far from linear). A colour that changes along
      // an opaque step needs no split: add weighs it by the step's self-attenuation. Not in the
      // tail: what a split would correct there counts at most 1 - tail2 (on the benchmark's
      // smooth close-ups its sub-steps were 4-9 % of the samples, for no measurable accuracy).
      const float change =
        finite ? std::abs(table.opacity(b.x) - table.opacity(a.x)) * float(span) : 0.0f;
      if (refinement > 0.0f && change > refinement && acc.alpha < tail2)
      {
        // Bisection (bisectStep): a part whose ends' opacities differ by more than the
        // threshold (times its length, as for the step) is halved; a part whose ends differ
        // less is one sub-step, shaded at two points where it is half the step or more (as a
        // whole step is), at one where it is shorter.
        bisectStep(
          a, ma, b, mb,
          [&](const Point& from, const Point& to, double width)
          {
            return from.x >= 0.0f && to.x >= 0.0f &&
              std::abs(table.opacity(to.x) - table.opacity(from.x)) * float(width) > refinement;
          },
          classify,
          [&](const Point& from, const Point& to, double mFrom, double mTo, int depth)
          {
            if (!empty(from, to))
            {
              const double width = mTo - mFrom;
              add(from, to, step * width, ShadingSpan{ mFrom + 0.5 * width, 0.5 * width },
                depth <= 1, m);
            }
          },
          [&] { return acc.alpha < termination; });
      }
      else
      {
        const ShadingSpan shading = pieceNow->shadingSpan(ma, mb, ma + 0.5 * span, 0.5 * span);
        add(a, b, step * span, shading, true, m);
      }
      oracle += stepVisible ? samples - stepStart : 0;
    };
    // Any step: an empty one adds nothing and is not visible to the oracle.
    auto integrateStep = [&](const Point& a, double ma, const Point& b, double mb, long m)
    {
      if (!empty(a, b))
      {
        integrateVisible(a, ma, b, mb, m);
      }
    };

    // Empty-space leaping: where sample m lies in an invisible brick, every step to another
    // sample in it is transparent; so is a step to a sample in a touching invisible brick (their
    // ranges overlap), which a step of at most a fine brick along each axis always reaches. The
    // ray leaps over a run of invisible bricks and lands on its last sample there: the step out
    // of the run is integrated. Positions come from the sample index, so the samples it takes
    // are those it would take without leaping.
    const bool leap = this->Frame.bricks && this->Frame.rangeVisible && this->Frame.isoCount == 0;
    const glm::dvec3 indexStep = glm::abs(delta);
    // Whether no step of `stride` samples reaches beyond a touching brick.
    const double reach = std::max({ indexStep.x, indexStep.y, indexStep.z });
    const double touching = 0.99 * (leap ? this->Frame.bricks->fine.size : 1);
    auto strideTouches = [reach, touching](long stride) { return reach * stride < touching; };
    const bool bricksTouch = strideTouches(1);
    BrickWalk walk;
    if (leap)
    {
      walk.grid = this->Frame.bricks;
      walk.rangeVisible = this->Frame.rangeVisible;
      walk.setRay(origin, direction, seg.entry, step, shift);
      walk.occupancy = this->Frame.fineOccupancy && !this->Frame.fineOccupancy->empty()
        ? this->Frame.fineOccupancy
        : nullptr;
      // Cells touch as bricks do where no step reaches a whole cell along any axis.
      walk.cells = this->Frame.bricks->hasCells() &&
        std::max({ indexStep.x, indexStep.y, indexStep.z }) < 0.99;
    }
    for (int piece = 0; piece < stepped && acc.alpha < termination; ++piece)
    {
      const long firstSample = steps[piece].firstSample;
      const long endSample = steps[piece].endSample;
      // A piece's ends are points of their own: its start (the entry into the volume or a
      // cropping or clipping plane; sample parameter -1/2 at the entry), where the traversal
      // starts there, and its end (the exit, a plane, the opaque depth or the bound), so that
      // material right at a face is integrated up to the face.
      const double startParameter = steps[piece].startParameter;
      const double endParameter = steps[piece].endParameter;
      pieceNow = &steps[piece];
      if (!steps[piece].hasSamples())
      {
        integrateStep(classify(startParameter), startParameter, classify(endParameter),
          endParameter, firstSample);
        continue;
      }
      // Sample m is taken only where a step needs it: where it lies in an invisible brick
      // (haveCurrent false), every value it may hold is within that brick's bins (`pending`), and
      // a step from it to a point whose value is transparent together with those bins adds
      // nothing; likewise a step into an invisible brick from a point transparent with its bins.
      Point current;
      bool haveCurrent = false;
      std::uint8_t pending[2] = { 0, 0 };
      if (steps[piece].partialStart && static_cast<double>(firstSample) > startParameter)
      {
        current = classify(firstSample);
        haveCurrent = true;
        integrateStep(classify(startParameter), startParameter, current,
          static_cast<double>(firstSample), firstSample);
      }
      long nextCheck = firstSample;
      long coarseEnd = firstSample; // samples before it lie in a visible coarse brick
      long m = firstSample;
      // (In the tail a piece starts at its first sample: its lattice of strides starts there.)
      if (leap && !haveCurrent && strideOf(acc.alpha) == 1)
      {
        BrickWalk::Run run;
        const long land = walk.leap(
          m, endSample, bricksTouch, position, coarseEnd, nextCheck, stats.bricksLeapt, run);
        if (run.invisible)
        {
          m = land;
          pending[0] = run.last[0];
          pending[1] = run.last[1];
        }
        haveCurrent = !run.invisible;
        if (haveCurrent)
        {
          current = classify(m);
        }
      }
      else if (!haveCurrent)
      {
        current = classify(m);
        haveCurrent = true;
      }
      const long strideEnd = steps[piece].strideEnd;
      for (; m < endSample && acc.alpha < termination; ++m)
      {
        const double sm = static_cast<double>(m);
        // (The tail's test first, one comparison, for the steps before it.)
        const float alphaAtStep = acc.alpha;
        if (alphaAtStep >= tail2 && m + strideOf(alphaAtStep) < strideEnd)
        {
          const long stride = strideOf(alphaAtStep);
          // A step of the tail, from sample m to m + stride (the piece's last samples are
          // stepped one by one below; its end may lie past a bound of pass 1). A tail is
          // entered at the end of a step that was integrated, a piece in its tail starts with
          // its first sample, and the tail's leaps land on a sample they take: sample m is at
          // hand (haveCurrent).
          const long to = m + stride;
          BrickWalk::Run run;
          long land = to;
          if (leap && to >= nextCheck && to < endSample && lastAdded != m - stride)
          {
            // (No cells: a stride reaches beyond a touching cell.)
            land = walk.leap(to, endSample, strideTouches(stride), position,
              coarseEnd, nextCheck, stats.bricksLeapt, run, false);
          }
          const bool into = run.invisible && this->transparentWithBins(current.x, run.first);
          if (!into)
          {
            const Point next = classify(to);
            integrateStep(current, sm, next, static_cast<double>(to), m);
            current = next;
          }
          m = to;
          // Every step of the stride between two samples of the run adds nothing: leap to the
          // stride's last sample in it, unless this step changed the stride (the lattice of
          // strides then starts at its end).
          if (run.invisible && strideOf(acc.alpha) == stride)
          {
            const long landing = to + stride * ((land - to) / stride);
            if (into || landing != to)
            {
              current = classify(landing);
            }
            m = landing;
          }
          --m; // (the loop's ++m)
          continue;
        }
        const bool last = m + 1 >= endSample;
        const double mNext = last ? std::min(endParameter, sm + 1.0) : sm + 1.0;
        if (!(mNext > sm))
        {
          break;
        }
        // The brick of the step's end, where it is due for a look; the piece's end point, where
        // the last sample lies in an invisible brick or the end point may.
        BrickWalk::Run run;
        long land = m + 1;
        std::uint8_t endRange[2] = { 0, 0 };
        bool endInvisible = false;
        // The next brick is looked at in transparent stretches only: right after a step that
        // added something it is most likely visible, and looking (locate) costs more than the
        // sample it may save; the look waits for a step that adds nothing. (Not looking is
        // never lossy: the ray then takes every sample.)
        if (leap && !last && m + 1 >= nextCheck && lastAdded != m - 1)
        {
          // The cells, only while the last step integrated added nothing (stepVisible): next
          // to material they are most likely visible too, and looking costs more than the
          // samples it would save.
          land = walk.leap(m + 1, endSample, bricksTouch, position, coarseEnd, nextCheck,
            stats.bricksLeapt, run, !stepVisible);
        }
        else if (leap && last && (!haveCurrent || m + 1 >= nextCheck))
        {
          endInvisible = walk.invisibleRange(position(mNext), endRange);
        }
        if (run.invisible && haveCurrent && this->transparentWithBins(current.x, run.first))
        {
          // The step into the invisible run adds nothing, whatever its end holds.
          haveCurrent = false;
        }
        else if (endInvisible &&
          (haveCurrent ? this->transparentWithBins(current.x, endRange)
                       : this->transparentBins(pending, endRange)))
        {
          // The last step, to the piece's end in an invisible brick, adds nothing.
          haveCurrent = false;
        }
        else
        {
          const Point next = mNext == sm + 1.0 ? classify(m + 1) : classify(mNext);
          // Where sample m was not taken, the step needs it unless it adds nothing anyway.
          const bool needed = haveCurrent || !this->transparentWithBins(next.x, pending);
          if (!haveCurrent && needed)
          {
            current = classify(m);
          }
          if (needed)
          {
            integrateStep(current, sm, next, mNext, m);
          }
          current = next;
          haveCurrent = true;
        }
        if (run.invisible && strideOf(acc.alpha) != strideOf(alphaAtStep))
        {
          // The step (integrated: it added) entered the tail or a longer stride of it: its
          // strides start at its end, m + 1, which is at hand.
          run.invisible = false;
        }
        if (run.invisible)
        {
          // Leap to the run's last sample; it is taken where the step out of the run needs it.
          haveCurrent = haveCurrent && land == m + 1;
          pending[0] = run.last[0];
          pending[1] = run.last[1];
          m = land - 1;
        }
      }
    }
    stats.samples += samples;
    stats.oracleSamples += oracle;
    if (hitDistance && firstVisible >= 0)
    {
      *hitDistance = static_cast<float>(seg.entry + ((firstVisible + 0.5) + shift) * step);
    }
    out[0] = acc.color.r;
    out[1] = acc.color.g;
    out[2] = acc.color.b;
    out[3] = acc.alpha;
  }

  /**
   * Maximum / minimum intensity: whether no fine brick of the coarse brick at ray distance t0 can
   * be leapt over with extremum `best` (then `exit` is where the ray leaves that coarse brick),
   * so that the ray need not look again before it.
   */
  bool coarseHopeless(const BrickGrid& grid, const glm::dvec3& origin, const glm::dvec3& direction,
    double t0, float sign, float best, double margin, double& exit) const
  {
    const BrickLevel& level = grid.coarse;
    const glm::dvec3 p = origin + t0 * direction;
    glm::ivec3 b;
    exit = std::numeric_limits<double>::infinity();
    for (int axis = 0; axis < 3; ++axis)
    {
      const double x = std::min(std::max(p[axis], 0.0), static_cast<double>(grid.dims[axis] - 1));
      const int cell = std::min(static_cast<int>(x), grid.dims[axis] - 2);
      b[axis] = std::min(cell / level.size, level.bricks[axis] - 1);
      const double d = direction[axis];
      if (d > 0.0)
      {
        const int face = std::min((b[axis] + 1) * level.size, grid.dims[axis] - 1);
        exit = std::min(exit, (face - origin[axis]) / d);
      }
      else if (d < 0.0)
      {
        exit = std::min(exit, (b[axis] * level.size - origin[axis]) / d);
      }
    }
    const std::uint8_t bin = this->CoarseBest[level.index(b)];
    const double infinity = std::numeric_limits<double>::infinity();
    const double bound = sign > 0.0f ? (bin == ValueBins::Count - 1 ? infinity : grid.bins.binHigh(bin))
                                     : (bin == 0 ? infinity : -grid.bins.binLow(bin));
    return bound + margin > static_cast<double>(best);
  }

  /**
   * Maximum / minimum intensity leaping: from ray distance t0 on, the bricks of `level` that the
   * ray passes through, in order (a 3D DDA over the brick grid: every brick whose closed box the
   * segment meets), as long as none can hold a value that would raise `best` (a signed value,
   * sign * f, with `margin` for the float rounding of samples); returns the distance up to which
   * they reach (t0 where the brick at t0 may raise it, +infinity where the ray leaves the grid).
   * `exit`: where the ray leaves the brick at t0.
   */
  double extremumRunEnd(const BrickGrid& grid, const BrickLevel& level, const glm::dvec3& origin,
    const glm::dvec3& direction, double t0, float sign, float best, double margin, double& exit,
    long long& leapt) const
  {
    const glm::ivec3& dims = grid.dims;
    const glm::dvec3 p = origin + t0 * direction;
    glm::ivec3 b;
    glm::ivec3 stepDirection;
    glm::dvec3 tMax;
    glm::dvec3 tDelta;
    const double infinity = std::numeric_limits<double>::infinity();
    for (int axis = 0; axis < 3; ++axis)
    {
      const double x = std::min(std::max(p[axis], 0.0), static_cast<double>(dims[axis] - 1));
      const int cell = std::min(static_cast<int>(x), dims[axis] - 2);
      b[axis] = std::min(cell / level.size, level.bricks[axis] - 1);
      const double d = direction[axis];
      if (d > 0.0)
      {
        const int face = std::min((b[axis] + 1) * level.size, dims[axis] - 1);
        tMax[axis] = (face - origin[axis]) / d;
        tDelta[axis] = level.size / d;
        stepDirection[axis] = 1;
      }
      else if (d < 0.0)
      {
        tMax[axis] = (b[axis] * level.size - origin[axis]) / d;
        tDelta[axis] = -level.size / d;
        stepDirection[axis] = -1;
      }
      else
      {
        tMax[axis] = infinity;
        tDelta[axis] = infinity;
        stepDirection[axis] = 0;
      }
    }
    const ValueBins& bins = grid.bins;
    auto skippable = [&](const glm::ivec3& brick)
    {
      const std::uint8_t* range = &level.ranges[2 * level.index(brick)];
      if (range[0] > range[1])
      {
        return true; // no finite value: nothing to take the extremum of
      }
      // The end bins hold every value beyond the bins' range.
      const double bound = sign > 0.0f
        ? (range[1] == ValueBins::Count - 1 ? infinity : bins.binHigh(range[1]))
        : (range[0] == 0 ? infinity : -bins.binLow(range[0]));
      return bound + margin <= static_cast<double>(best);
    };
    exit = std::min({ tMax.x, tMax.y, tMax.z });
    double reached = t0;
    const int limit = level.bricks.x + level.bricks.y + level.bricks.z + 3;
    for (int visited = 0; visited < limit; ++visited)
    {
      if (!skippable(b))
      {
        return reached;
      }
      ++leapt;
      const int axis = tMax.x <= tMax.y ? (tMax.x <= tMax.z ? 0 : 2) : (tMax.y <= tMax.z ? 1 : 2);
      reached = tMax[axis];
      if (!(reached < infinity))
      {
        return infinity;
      }
      b[axis] += stepDirection[axis];
      if (b[axis] < 0 || b[axis] >= level.bricks[axis])
      {
        return infinity; // the ray has left the grid: nothing more to sample
      }
      tMax[axis] += tDelta[axis];
    }
    return reached;
  }

  /// The lattice steps of each kept piece of the segment (pieceSteps), within the frame's budget
  /// of samples per ray; how many pieces have steps. A truncated ray is counted.
  int keptSteps(const Segment& seg, PieceSteps* steps, RayCastStatistics& stats) const
  {
    int stepped = 0;
    long budget = this->Frame.maxSamplesPerRay;
    bool truncated = false;
    for (int i = 0; i < seg.pieceCount && budget > 0; ++i)
    {
      if (pieceSteps(seg.pieces[i], seg.pieceEnds[i], seg.entry, seg.start,
            this->Frame.sampleDistance, seg.shift, budget, steps[stepped]))
      {
        steps[stepped].seamStart = seg.seamStart && seg.pieces[i].start == seg.seamIn;
        steps[stepped].seamEnd = seg.seamEnd && seg.pieces[i].stop == seg.seamOut;
        steps[stepped].seamStartMiddle = seg.seamInMiddle;
        steps[stepped].seamEndMiddle = seg.seamOutMiddle;
        steps[stepped].seamStartHalf = seg.seamInHalf;
        steps[stepped].seamEndHalf = seg.seamOutHalf;
        truncated = truncated || steps[stepped].truncated;
        budget -= steps[stepped].endSample - steps[stepped].firstSample;
        ++stepped;
      }
    }
    stats.truncatedRays += truncated ? 1 : 0;
    return stepped;
  }

  /**
   * Intensity modes (maximum, minimum and average intensity, additive; optical model, "Blend
   * modes"). The ray is the chain of points of the composite ray, kept piece by kept piece
   * (cropping, clipping planes): a piece's start where the traversal starts at it, samples m at
   * entry + (m + 1/2 + shift) step, and the piece's end. Each link is a step along which the scalar is taken to vary linearly (average,
   * additive: integrated exactly through the table's running integral of f' a) or, for the
   * extremum, searched between its samples where it holds a peak (a golden-section search of the
   * true field: the maximum of a trilinear field along a segment can lie between samples).
   * Positions come from the chain index, never accumulated, so that leaping takes the same
   * samples. Non-finite samples add nothing.
   */
  template <typename T>
  void castIntensityRay(const Field<T>& field, const glm::dvec3& origin,
    const glm::dvec3& direction, const Segment& seg, float* out, float* hitDistance,
    RayCastStatistics& stats, const IntensityTable* componentTable = nullptr) const
  {
    // (A component of independent ones: its own table, maximum / minimum only, no leaping.)
    const IntensityTable* table = componentTable ? componentTable : this->Frame.intensity;
    const double step = this->Frame.sampleDistance;
    if (!table || table->empty())
    {
      return;
    }
    PieceSteps steps[IndexKeptRegion::MaxIntervals];
    const int stepped = this->keptSteps(seg, steps, stats);
    if (stepped == 0)
    {
      return;
    }
    ++stats.raysCast;
    // The chain of one kept piece at a time. Chain index j: firstSample - 1 the piece's start
    // where the traversal starts at it (partial), firstSample .. endSample - 1 the samples,
    // endSample the piece's end.
    long firstSample = 0;
    long endSample = 0;
    long begin = 0;
    long last = 0;
    bool partial = false;
    double startPoint = 0.0;
    double endPoint = 0.0;
    const double shift = seg.shift;
    auto parameter = [&](long j)
    {
      return partial && j == firstSample - 1 ? startPoint
                                             : (j == last ? endPoint : static_cast<double>(j));
    };
    const glm::dvec3 entryPoint(origin + seg.entry * direction);
    const glm::dvec3 delta(step * direction);
    auto position = [&](double m) { return glm::vec3(entryPoint + ((m + 0.5) + shift) * delta); };
    long long samples = 0;
    long long oracle = 0;
    // The last four chain points' values (a step reads its neighbours too).
    struct Slot
    {
      long j = std::numeric_limits<long>::min();
      float v = 0.0f;
    };
    Slot cache[4];
    auto value = [&](long j)
    {
      Slot& slot = cache[static_cast<unsigned long>(j) & 3u];
      if (slot.j != j)
      {
        slot.j = j;
        slot.v = field.sample(position(parameter(j)));
        ++samples;
      }
      return slot.v;
    };
    auto startPiece = [&](const PieceSteps& piece)
    {
      firstSample = piece.firstSample;
      endSample = piece.endSample;
      startPoint = piece.startParameter;
      partial = piece.partialStart && static_cast<double>(firstSample) > piece.startParameter;
      begin = partial ? firstSample - 1 : firstSample;
      last = endSample;
      endPoint = std::min(piece.endParameter, static_cast<double>(endSample));
      for (Slot& slot : cache)
      {
        slot.j = std::numeric_limits<long>::min();
      }
    };
    const BlendMode mode = this->Frame.blendMode;
    const float infinity = std::numeric_limits<float>::infinity();

    if (mode == BlendMode::MaximumIntensity || mode == BlendMode::MinimumIntensity)
    {
      // In signed values s = sign * f the extremum is a maximum; non-finite values are -inf.
      const float sign = mode == BlendMode::MaximumIntensity ? 1.0f : -1.0f;
      long long searchSamples = 0; // the current step's search
      auto signedAt = [&](double m)
      {
        const float v = field.sample(position(m));
        ++samples;
        ++searchSamples;
        return std::isfinite(v) ? sign * v : -infinity;
      };
      auto signedValue = [&](long j)
      {
        const float v = value(j);
        return std::isfinite(v) ? sign * v : -infinity;
      };
      const BrickGrid* grid = componentTable ? nullptr : this->Frame.bricks;
      // Leaping: a brick is passed over where its range (plus the rounding of float samples,
      // far below this margin) cannot exceed the extremum so far; the extremum, and so the image,
      // is the one the ray would find without leaping (every skipped step's candidate is at most
      // the extremum at that point, by the same margin).
      const double margin = grid
        ? 1e-3 * (grid->bins.binHigh(ValueBins::Count - 1) - grid->bins.binLow(0)) +
          1e-5 *
            std::max(std::abs(grid->bins.binLow(0)),
              std::abs(grid->bins.binHigh(ValueBins::Count - 1)))
        : 0.0;
      float best = -infinity;
      double bestParameter = 0.0;
      for (int piece = 0; piece < stepped; ++piece)
      {
      startPiece(steps[piece]);
      long nextCheck = begin;
      for (long j = begin; j < last; ++j)
      {
        if (grid && j >= nextCheck && best > -infinity)
        {
          const double t0 = seg.entry + ((parameter(j) + 0.5) + shift) * step;
          double brickExit = t0;
          // Where no fine brick of this coarse brick can be leapt, look again after it.
          const double until = this->coarseHopeless(*grid, origin, direction, t0, sign, best,
                                 margin, brickExit)
            ? t0
            : this->extremumRunEnd(*grid, grid->fine, origin, direction, t0, sign, best, margin,
                brickExit, stats.bricksLeapt);
          if (until > t0)
          {
            // Every step up to the last chain point at or before `until` lies in those bricks.
            const double reach = sampleParameter(until, seg.entry, step, shift);
            const long land = endPoint <= reach
              ? last
              : std::min(last - 1, static_cast<long>(std::floor(std::max(reach, -1.0))));
            if (land >= last)
            {
              break;
            }
            j = std::max(j, land);
            nextCheck = j + 1;
          }
          else
          {
            const double after = sampleParameter(brickExit, seg.entry, step, shift);
            nextCheck = after < static_cast<double>(last)
              ? std::max(j + 1, static_cast<long>(std::floor(std::max(after, -1.0))) + 1)
              : last;
          }
        }
        searchSamples = 0;
        const float a = signedValue(j);
        const float b = signedValue(j + 1);
        float candidate = std::max(a, b);
        double where = a >= b ? parameter(j) : parameter(j + 1);
        if (a > -infinity && b > -infinity)
        {
          const float before = j - 1 >= begin ? signedValue(j - 1) : -infinity;
          const float after = j + 2 <= last ? signedValue(j + 2) : -infinity;
          // A peak inside the step: rising into it and falling out of it. How far it can rise
          // above the step's ends is of the order of the neighbouring differences (for a
          // parabola, at most them): search only where that could beat the extremum so far.
          if (before <= a && after <= b)
          {
            float slack = std::abs(b - a);
            slack = before > -infinity ? std::max(slack, a - before) : slack;
            slack = after > -infinity ? std::max(slack, b - after) : slack;
            if (candidate + slack > best)
            {
              constexpr double ratio = 0.6180339887498949;
              double lo = parameter(j);
              double hi = parameter(j + 1);
              double x1 = hi - ratio * (hi - lo);
              double x2 = lo + ratio * (hi - lo);
              float f1 = signedAt(x1);
              float f2 = signedAt(x2);
              auto keep = [&](float f, double x)
              {
                if (f > candidate)
                {
                  candidate = f;
                  where = x;
                }
              };
              keep(f1, x1);
              keep(f2, x2);
              for (int iteration = 0; iteration < 6; ++iteration)
              {
                if (f1 >= f2)
                {
                  hi = x2;
                  x2 = x1;
                  f2 = f1;
                  x1 = hi - ratio * (hi - lo);
                  f1 = signedAt(x1);
                  keep(f1, x1);
                }
                else
                {
                  lo = x1;
                  x1 = x2;
                  f1 = f2;
                  x2 = lo + ratio * (hi - lo);
                  f2 = signedAt(x2);
                  keep(f2, x2);
                }
              }
            }
          }
        }
        if (candidate > best)
        {
          // The oracle: the step's end and its search (the same with and without leaping).
          best = candidate;
          bestParameter = where;
          oracle += 1 + searchSamples;
        }
      }
      }
      stats.samples += samples;
      stats.oracleSamples += oracle;
      if (!(best > -infinity))
      {
        return;
      }
      const glm::vec4 e = table->entry(table->coordinate(sign * best));
      const double bestDistance = seg.entry + ((bestParameter + 0.5) + shift) * step;
      glm::vec3 rgb(e);
      if (this->Frame.colorComponents > 0)
      {
        // Dependent components (`field` is the opacity component): the colour at the point of
        // the extremum, as vtkFixedPointVolumeRayCastMapper takes it.
        rgb = this->dependentColor<T>(glm::vec3(origin + bestDistance * direction));
      }
      out[0] = rgb.r * e.a;
      out[1] = rgb.g * e.a;
      out[2] = rgb.b * e.a;
      out[3] = e.a;
      if (hitDistance && e.a > 0.0f)
      {
        *hitDistance = static_cast<float>(bestDistance);
      }
      return;
    }

    // Average intensity and additive: integrals along the ray of the weight f' a(f) (and, for the
    // average, of the length where f lies in the average range). Leaping as in composite mode:
    // a step between two samples in invisible touching bricks adds exactly zero.
    const bool average = mode == BlendMode::AverageIntensity;
    const double saturation = table->unitDistance(); // additive: g = 1 from here on
    const bool leap = this->Frame.bricks && this->Frame.rangeVisible;
    const glm::dvec3 indexStep = glm::abs(delta);
    const bool bricksTouch = std::max({ indexStep.x, indexStep.y, indexStep.z }) <
      0.99 * (leap ? this->Frame.bricks->fine.size : 1);
    BrickWalk walk;
    if (leap)
    {
      walk.grid = this->Frame.bricks;
      walk.rangeVisible = this->Frame.rangeVisible;
      walk.setRay(origin, direction, seg.entry, step, shift);
    }
    double sumWeight = 0.0;
    double sumLength = 0.0;
    bool saturated = false;
    for (int piece = 0; piece < stepped && !saturated; ++piece)
    {
    startPiece(steps[piece]);
    long nextCheck = firstSample;
    long coarseEnd = firstSample;
    for (long j = begin; j < last; ++j)
    {
      if (leap && j >= firstSample && j >= nextCheck && j < endSample)
      {
        BrickWalk::Run run;
        const long land = walk.leap(
          j, endSample, bricksTouch, position, coarseEnd, nextCheck, stats.bricksLeapt, run);
        j = std::max(j, land);
      }
      const float xa = table->coordinate(value(j));
      const float xb = table->coordinate(value(j + 1));
      const double length = step * (parameter(j + 1) - parameter(j));
      double weight = 0.0;
      double inRange = 0.0;
      if (xa >= 0.0f && xb >= 0.0f)
      {
        table->integrate(xa, xb, length, average, weight, inRange);
      }
      else if (xa >= 0.0f || xb >= 0.0f)
      {
        // One end not finite: the half next to the finite end, as composite mode keeps it.
        const float x = xa >= 0.0f ? xa : xb;
        table->integrate(x, x, 0.5 * length, average, weight, inRange);
      }
      if (weight != 0.0 || (average && inRange != 0.0))
      {
        sumWeight += weight;
        sumLength += inRange;
        ++oracle; // the step's end

      }
      if (!average && sumWeight >= saturation)
      {
        saturated = true; // g = min(1, ...) cannot change any more (the weight is never negative)
        break;
      }
    }
    }
    stats.samples += samples;
    stats.oracleSamples += oracle;
    float g = 0.0f;
    if (average)
    {
      if (!(sumLength > 0.0))
      {
        return;
      }
      g = static_cast<float>(std::min(std::max(sumWeight / sumLength, 0.0), 1.0));
    }
    else
    {
      g = static_cast<float>(std::min(sumWeight / saturation, 1.0));
    }
    out[0] = out[1] = out[2] = out[3] = g;
  }

  /**
   * Maximum / minimum intensity of independent components (RayCastFrame::componentIntensity):
   * each component's extremum along the ray (castIntensityRay on its own volume and table, within
   * pass 1's bounds), the pixel the weighted sum of their premultiplied colours and opacities,
   * clamped.
   */
  template <typename T>
  void castIntensityComponentsRay(const glm::dvec3& origin, const glm::dvec3& direction,
    const Segment& seg, float* out, float* hitDistance, RayCastStatistics& stats) const
  {
    const bool extremum = this->Frame.blendMode == BlendMode::MaximumIntensity ||
      this->Frame.blendMode == BlendMode::MinimumIntensity;
    if (!extremum)
    {
      return; // (the mapper refuses the other intensity modes for components)
    }
    const int count = std::min(this->Frame.componentCount, 4);
    float sum[4] = { 0.0f, 0.0f, 0.0f, 0.0f };
    float nearest = std::numeric_limits<float>::infinity();
    long long rays = stats.raysCast;
    for (int c = 0; c < count; ++c)
    {
      const IntensityTable* table = this->Frame.componentIntensity[c];
      const float weight = this->Frame.componentWeights[c];
      if (!table || !(weight > 0.0f))
      {
        continue;
      }
      float pixel[4] = { 0.0f, 0.0f, 0.0f, 0.0f };
      float depth = std::numeric_limits<float>::infinity();
      // (No leaping inside pass 1's bounds: its per-brick extrema are component 0's.)
      this->castIntensityRay(Field<T>(this->Frame.componentVolumes[c]), origin, direction, seg,
        pixel, &depth, stats, table);
      for (int i = 0; i < 4; ++i)
      {
        sum[i] += weight * pixel[i];
      }
      nearest = pixel[3] > 0.0f ? std::min(nearest, depth) : nearest;
    }
    // One ray, however many components it searched.
    stats.raysCast = std::min(stats.raysCast, rays + 1);
    for (int i = 0; i < 4; ++i)
    {
      out[i] = std::min(sum[i], 1.0f);
    }
    if (hitDistance && out[3] > 0.0f)
    {
      *hitDistance = nearest;
    }
  }

  /**
   * Independent components: steps between samples as castRay takes them, each pre-integrated
   * per component and shaded with that component's gradient and shading; the step's extinction
   * is the weighted sum of the components' (-ln(1 - alpha)), its colour the extinction-weighted
   * mean of theirs. A step across which any component's opacity changes sharply is bisected as
   * castRay bisects one (refinementThreshold, each component's own table); the tail strides as
   * castRay's (TailStrides).
   */
  template <typename T>
  void castComponentsRay(const Ray& ray, const glm::dvec3& origin, const glm::dvec3& direction,
    const Segment& seg, float* out, float* hitDistance, RayCastStatistics& stats) const
  {
    const double step = this->Frame.sampleDistance;
    PieceSteps steps[IndexKeptRegion::MaxIntervals];
    const int stepped = this->keptSteps(seg, steps, stats);
    if (stepped == 0)
    {
      return;
    }
    ++stats.raysCast;
    const int count = std::min(this->Frame.componentCount, 4);
    const Field<T> fields[4] = { Field<T>(this->Frame.componentVolumes[0]),
      Field<T>(this->Frame.componentVolumes[count > 1 ? 1 : 0]),
      Field<T>(this->Frame.componentVolumes[count > 2 ? 2 : 0]),
      Field<T>(this->Frame.componentVolumes[count > 3 ? 3 : 0]) };
    const glm::vec3 worldDirection(ray.direction);
    const glm::dvec3 entryPoint(origin + seg.entry * direction);
    const glm::dvec3 delta(step * direction);
    const double shift = seg.shift;
    auto position = [&](double m) { return glm::vec3(entryPoint + ((m + 0.5) + shift) * delta); };
    struct Point
    {
      float x[4] = { -1.0f, -1.0f, -1.0f, -1.0f };
      double e[4] = { 0.0, 0.0, 0.0, 0.0 };
      float opacity[4] = { 0.0f, 0.0f, 0.0f, 0.0f }; ///< the table's (refinement's test)
    };
    long long samples = 0;
    auto classify = [&](double m)
    {
      ++samples;
      Point q;
      const glm::vec3 p = position(m);
      for (int c = 0; c < count; ++c)
      {
        const TransferTable& table = *this->Frame.componentTables[c];
        q.x[c] = table.coordinate(fields[c].sample(p));
        if (q.x[c] >= 0.0f)
        {
          q.e[c] = table.extinctionIntegral(q.x[c]);
          q.opacity[c] = table.opacity(q.x[c]);
        }
      }
      return q;
    };
    Accumulator acc;
    long long firstVisible = -1;
    const PieceSteps* piecesSteps = nullptr;
    // The tail, as castRay's (TailStrides): one shading point, no refinement, longer steps.
    const TailStrides strideOf(this->Frame.tailOpacity);
    const float tail2 = strideOf.first;
    const StepQuadrature& quadrature = StepQuadrature::instance();
    // One step or sub-step from point a (at sample parameter ma) to b (at mb). A whole step is
    // shaded over its span (PieceSteps::shadingSpan), a sub-step of a refined one (`part`) over
    // itself, at two points only where `pair` (as castRay's sub-steps).
    auto integratePart = [&](const Point& a, const Point& b, double ma, double mb, long m,
                           bool part, bool pair)
    {
      const double length = step * (mb - ma);
      // Each component pre-integrated first: its opacity, optical depth and mean colour.
      glm::vec4 classifiedOf[4];
      double stepLengthOf[4];
      bool visibleOf[4] = { false, false, false, false };
      // The step's optical depth (the components' weighted depths, those with both ends finite).
      double depth = 0.0;
      bool anyVisible = false;
      for (int c = 0; c < count; ++c)
      {
        const TransferTable& table = *this->Frame.componentTables[c];
        glm::vec4 classified(0.0f);
        double stepLength = length;
        if (a.x[c] >= 0.0f && b.x[c] >= 0.0f)
        {
          if (a.e[c] == b.e[c] && (a.x[c] != b.x[c] || table.entry(a.x[c]).a <= 0.0f))
          {
            continue; // transparent between the two values
          }
          float alpha = 0.0f;
          double componentDepth = 0.0;
          if (!table.integrateOpacity(a.x[c], b.x[c], a.e[c], b.e[c], length, alpha,
                componentDepth) ||
            !(alpha > 0.0f))
          {
            continue;
          }
          classified = glm::vec4(table.meanColor(a.x[c], b.x[c], a.e[c], b.e[c]), alpha);
          depth += this->Frame.componentWeights[c] * componentDepth;
        }
        else if (a.x[c] >= 0.0f || b.x[c] >= 0.0f)
        {
          // One end not finite: the half next to the finite end.
          const float x = a.x[c] >= 0.0f ? a.x[c] : b.x[c];
          const double e = a.x[c] >= 0.0f ? a.e[c] : b.e[c];
          stepLength = 0.5 * length;
          classified = table.integrate(x, x, e, e, stepLength);
        }
        if (!(classified.a > 0.0f))
        {
          continue;
        }
        classifiedOf[c] = classified;
        stepLengthOf[c] = stepLength;
        visibleOf[c] = true;
        anyVisible = true;
      }
      if (!anyVisible)
      {
        return;
      }
      // Weighed by the step's self-attenuation as castRay weighs it (StepNodes of the step's
      // whole depth, every component's light seen through all of them): each component's colour
      // shifted towards its front value, and the step shaded at the rule's nodes (its middle, or
      // its two points with their weights; the whole ray's step where a seam cuts it).
      const ShadingSpan span = part
        ? ShadingSpan{ 0.5 * (ma + mb), 0.5 * (mb - ma) }
        : piecesSteps->shadingSpan(ma, mb, 0.5 * (ma + mb), 0.5 * (mb - ma));
      const StepNodes nodes = weighStep(quadrature, depth, span,
        [&](float shift)
        {
          for (int c = 0; c < count; ++c)
          {
            if (visibleOf[c] && a.x[c] >= 0.0f && b.x[c] >= 0.0f)
            {
              classifiedOf[c] = glm::vec4(this->Frame.componentTables[c]->shiftedColor(
                                            a.x[c], b.x[c], glm::vec3(classifiedOf[c]), shift),
                classifiedOf[c].a);
            }
          }
        });
      const bool two =
        this->Frame.shadingPoints == 2 && pair && span.half > 0.0 && acc.alpha < tail2;
      glm::vec3 p;
      glm::vec3 q;
      shadingPoints(span, nodes, two, position, p, q);
      const float w = nodes.frontWeight;
      double extinction = 0.0;
      glm::dvec3 emission(0.0);
      for (int c = 0; c < count; ++c)
      {
        if (!visibleOf[c])
        {
          continue;
        }
        glm::vec4 classified = classifiedOf[c];
        const double stepLength = stepLengthOf[c];
        const SampledFunction* gradientOpacity = this->Frame.componentGradientOpacity[c];
        const ShadingParameters& shading = this->ComponentShading[c];
        glm::vec3 g(0.0f);
        glm::vec3 h(0.0f);
        if (shading.enabled || gradientOpacity)
        {
          const glm::mat3& toWorld = this->ComponentGradientToWorld[c];
          if (two)
          {
            fields[c].gradientPair(p, q, g, h);
            g = toWorld * g;
            h = toWorld * h;
          }
          else
          {
            g = h = toWorld * fields[c].gradient(p);
          }
        }
        if (gradientOpacity)
        {
          // As castRay's gradient opacity, over this component's own gradient.
          const float scale = this->ComponentGradientScale[c];
          const float factor = two
            ? w * gradientOpacityFactor(*gradientOpacity, g, scale) +
              (1.0f - w) * gradientOpacityFactor(*gradientOpacity, h, scale)
            : gradientOpacityFactor(*gradientOpacity, g, scale);
          classified.a = scaleStepOpacity(
            classified.a, factor, stepLength, this->Frame.componentUnitDistance[c]);
          if (!(classified.a > 0.0f))
          {
            continue;
          }
        }
        glm::vec3 color(classified);
        if (shading.enabled)
        {
          color = two ? w * this->shade(color, g, p, worldDirection, shading) +
              (1.0f - w) * this->shade(color, h, q, worldDirection, shading)
                      : this->shade(color, g, p, worldDirection, shading);
        }
        const double tau = this->Frame.componentWeights[c] *
          -std::log1p(-std::min(static_cast<double>(classified.a), 1.0 - 1e-7));
        extinction += tau;
        emission += tau * glm::dvec3(color);
      }
      if (!(extinction > 0.0))
      {
        return;
      }
      const float alpha = static_cast<float>(-std::expm1(-extinction));
      acc.add(glm::vec3(emission / extinction), alpha);
      firstVisible = firstVisible < 0 ? m : firstVisible;
    };
    const float termination = this->Frame.earlyTerminationOpacity;
    const float refinement = this->Frame.refinementThreshold;
    // Whether some component's opacity differs between a and b (both finite for it) by more than
    // the refinement threshold times `width` (in steps).
    auto sharp = [&](const Point& a, const Point& b, double width)
    {
      for (int c = 0; c < count; ++c)
      {
        if (a.x[c] >= 0.0f && b.x[c] >= 0.0f &&
          std::abs(b.opacity[c] - a.opacity[c]) * float(width) > refinement)
        {
          return true;
        }
      }
      return false;
    };
    // A step between samples: whole, or bisected where sharp() (castRay's integrateVisible:
    // halved, each half again while its ends stay sharp, down to 1/16 of the step; parts of half
    // the step or more shaded at two points, shorter ones at one), not in the tail.
    auto integrateStep = [&](const Point& a, const Point& b, double ma, double mb, long m)
    {
      if (!(refinement > 0.0f) || !(acc.alpha < tail2) || !sharp(a, b, mb - ma))
      {
        integratePart(a, b, ma, mb, m, false, true);
        return;
      }
      bisectStep(
        a, ma, b, mb, sharp, classify,
        [&](const Point& from, const Point& to, double mFrom, double mTo, int depth)
        { integratePart(from, to, mFrom, mTo, m, true, depth <= 1); },
        [&] { return acc.alpha < termination; });
    };
    // Empty-space leaping: where sample m lies in a brick that is invisible for every
    // component, every step between two of the brick's samples is transparent for each (their
    // values lie in its ranges): the ray lands on the brick's last sample. Positions come from
    // the sample index, so the samples taken are those taken without leaping.
    const bool leap = this->Frame.componentBricks[0] != nullptr;
    BrickWalk walk;
    walk.setRay(origin, direction, seg.entry, step, shift);
    long endSample = 0; // of the current piece
    // The landing sample (m itself where some component is visible there), and the first
    // sample after the visible brick examined, where to look again.
    auto leapFrom = [&](long m, long& nextCheck)
    {
      const glm::vec3 p = position(static_cast<double>(m));
      for (int level = 0; level < 2; ++level)
      {
        bool anyVisible = false;
        long last = std::numeric_limits<long>::max();
        for (int c = 0; c < count; ++c)
        {
          walk.grid = this->Frame.componentBricks[c];
          walk.rangeVisible = this->Frame.componentRangeVisible[c];
          bool visible = true;
          std::uint8_t range[2];
          last = std::min(last,
            walk.examine(level == 0 ? walk.grid->coarse : walk.grid->fine, p, visible, range));
          anyVisible = anyVisible || visible;
        }
        if (last < m)
        {
          nextCheck = m + 1; // a sample the brick's box disowns
          return m;
        }
        if (!anyVisible)
        {
          ++stats.bricksLeapt;
          nextCheck = last + 1;
          return std::min(last, endSample - 1);
        }
        if (level == 1)
        {
          nextCheck = last + 1;
        }
      }
      return m;
    };
    for (int piece = 0; piece < stepped && acc.alpha < termination; ++piece)
    {
    // A piece's ends are points of their own, as in castRay.
    piecesSteps = &steps[piece];
    const long firstSample = steps[piece].firstSample;
    endSample = steps[piece].endSample;
    const double startParameter = steps[piece].startParameter;
    const double endParameter = steps[piece].endParameter;
    if (!steps[piece].hasSamples())
    {
      integrateStep(classify(startParameter), classify(endParameter), startParameter,
        endParameter, firstSample);
      continue;
    }
    Point current = classify(static_cast<double>(firstSample));
    if (steps[piece].partialStart && static_cast<double>(firstSample) > startParameter)
    {
      integrateStep(classify(startParameter), current, startParameter,
        static_cast<double>(firstSample), firstSample);
    }
    long nextCheck = firstSample;
    const long strideEnd = steps[piece].strideEnd;
    for (long m = firstSample; m < endSample && acc.alpha < termination;)
    {
      // In the tail, steps of `stride` samples while the step ends before strideEnd, so that a
      // ray bounded by pass 1 takes the steps an unbounded one takes (castRay's rule; the
      // piece's last samples are stepped one by one).
      const long stride = strideOf(acc.alpha);
      if (leap && m >= nextCheck)
      {
        // To the brick's last sample, in the tail to the last one of the stride's lattice that
        // starts at m: the samples a ray that does not leap takes.
        const long land = leapFrom(m, nextCheck);
        const long landing = m + stride * ((land - m) / stride);
        if (landing > m)
        {
          m = landing;
          current = classify(static_cast<double>(m));
        }
      }
      const double sm = static_cast<double>(m);
      const bool strided = stride > 1 && m + stride < strideEnd;
      const double mNext = strided   ? static_cast<double>(m + stride)
        : m + 1 >= endSample ? std::min(endParameter, sm + 1.0)
                             : sm + 1.0;
      if (!(mNext > sm))
      {
        break;
      }
      const Point next = classify(mNext);
      integrateStep(current, next, sm, mNext, m);
      current = next;
      m += strided ? stride : 1;
    }
    }
    stats.samples += samples;
    if (hitDistance && firstVisible >= 0)
    {
      *hitDistance = static_cast<float>(seg.entry + ((firstVisible + 0.5) + shift) * step);
    }
    out[0] = acc.color.r;
    out[1] = acc.color.g;
    out[2] = acc.color.b;
    out[3] = acc.alpha;
  }

private:
  const RayCastFrame& Frame;
  ViewGeometry View;
  glm::dmat4 WorldToIndex;
  glm::mat3 GradientToWorld;
#if HV_KERNEL_AVX2
  /// GradientToWorld's columns 0, 1, 2 as (m0, m1, m2, 0) twice each (normalizedGradientPairAvx2).
  float GradientToWorldLanes[24];
#endif
  glm::dvec3 BoxLow; ///< the volume's box in index space (VolumeView::boxLow, boxHigh)
  glm::dvec3 BoxMax;
  IndexKeptRegion Kept; ///< frame.kept in index space
  ShadingParameters Shading; ///< the frame's, with the specular power as a whole number
  const Lighting* Lights;    ///< nullptr: one white headlight (shadeHeadlight)
  glm::dmat4 IndexToWorld;
  const SampledFunction* GradientOpacity; ///< nullptr: none
  float GradientMagnitudeScale = 1.0f;    ///< normalised gradient length to scalar per world unit
  /// Brick-face bounds with the volume's grown box wholly between the near and far planes: no
  /// ray starts or ends inside it, so a pixel where pass 1 saw nothing casts no ray whatever
  /// its segment (applyBounds), and the segment need not be computed.
  bool SkipUnhitPixels = false;
  /// Maximum / minimum intensity with bricks: per coarse brick, its most leapable fine brick's
  /// top (bottom) bin.
  std::vector<std::uint8_t> CoarseBest;
  /// Per value bin of the brick grid, the table coordinates its samples may take (binCoordinates).
  float BinFrom[ValueBins::Count] = {};
  float BinTo[ValueBins::Count] = {};
  ShadingParameters ComponentShading[4];   ///< independent components: theirs, likewise
  glm::mat3 ComponentGradientToWorld[4];   ///< independent components: each by its own range
  float ComponentGradientScale[4] = { 1.0f, 1.0f, 1.0f, 1.0f }; ///< as GradientMagnitudeScale
};

/// castRays' work once the frame has a table: the caster of the frame, its tiles over the
/// threads, and the threads' statistics summed.
RayCastStatistics castFrame(const RayCastFrame& frame, float* rgba)
{
  const FrameCaster caster(frame);
  const int tilesX = (frame.width + TileSize - 1) / TileSize;
  const int tilesY = (frame.height + TileSize - 1) / TileSize;
  const int threads = frame.threads > 0 ? frame.threads : hardwareThreads();
  // One cache line (or more) per thread: the counters are written all along a tile.
  struct alignas(64) ThreadStatistics
  {
    RayCastStatistics s;
  };
  std::vector<ThreadStatistics> perThread(threads);
  dispatchField(frame.volume,
    [&](const auto& field)
    {
      parallelFor(tilesX * tilesY, threads,
        [&](int tile, int thread) { caster.castTile(field, tile, rgba, perThread[thread].s); });
    });
  RayCastStatistics total;
  for (const ThreadStatistics& t : perThread)
  {
    const RayCastStatistics& s = t.s;
    total.raysCast += s.raysCast;
    total.samples += s.samples;
    total.oracleSamples += s.oracleSamples;
    total.cellsVisited += s.cellsVisited;
    total.truncatedRays += s.truncatedRays;
    total.bricksLeapt += s.bricksLeapt;
  }
  return total;
}
