// One data set rendered as pieces (RayCastFrame::piece, ParaView's parallel rendering: each rank
// its piece with a ghost layer, the images composited in visibility order) must give the image of
// the whole up to rounding (no 8-bit channel more than one step apart). The field has plateaus (saturated values: the gradient vanishes there, and shading is
// discontinuous where it does: flat inside, lit next to it) and material cut by the volume's
// faces, the cases where a step of the whole ray that a seam cuts must be shaded as the whole ray
// shades it. Shaded and unshaded, with leaping and without, pieces along each axis, perspective
// and parallel views.
#include "hvTestCheck.h"
#include "hvTestFields.h"

#include "hvCulling.h"
#include "hvRayCaster.h"
#include "hvTransferTable.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <vector>

namespace
{
constexpr int N = 28;     // points per axis
constexpr int Size = 64;  // pixels per image side
constexpr int Ghost = 2;  // ghost layers (the plugin's default)

std::vector<std::uint8_t> makeField()
{
  // Saturated at 230: flat plateaus inside the blobs (zero gradient), steep sides around them;
  // the last blob is cut by the face x = N - 1: rays enter its plateau there.
  return hvtest::blobField<std::uint8_t>(
    N, { { 8, 9, 20 }, { 19, 17, 8 }, { 14, 22, 15 }, { 26, 12, 15 } }, 400.0, 30.0, 230.0);
}

void buildTable(double step, hv::TransferTable& table)
{
  const int n = 1024;
  std::vector<float> rgb(3 * n);
  std::vector<float> alpha(n);
  for (int i = 0; i < n; ++i)
  {
    const double v = 255.0 * i / (n - 1);
    rgb[3 * i] = static_cast<float>(0.3 + 0.7 * v / 255.0);
    rgb[3 * i + 1] = static_cast<float>(0.9 - 0.6 * v / 255.0);
    rgb[3 * i + 2] = 0.5f;
    alpha[i] = static_cast<float>(v < 60.0 ? 0.0 : std::min(0.9, 0.9 * (v - 60.0) / 170.0));
  }
  table.build(rgb.data(), alpha.data(), n, 0.0, 255.0, step, 2.0);
}

struct Scene
{
  glm::dmat4 worldToNdc{ 1.0 };
  glm::dvec3 eye{ 0.0 };
  bool parallel = false;
  bool shade = true;
  bool leap = true;
  const hv::Lighting* lights = nullptr; ///< nullptr: one white headlight
  /// RayCastFrame::tailOpacity. 1 (no tail) for the seams: a piece's tail starts where the
  /// opacity it has accumulated itself reaches the threshold, later than the whole ray's.
  float tail = 1.0f;
};

/// The frame's settings shared by the whole and its pieces.
hv::RayCastFrame baseFrame(const Scene& scene, const hv::TransferTable& table, double step)
{
  hv::RayCastFrame frame;
  frame.worldToNdc = scene.worldToNdc;
  frame.width = frame.height = Size;
  frame.table = &table;
  frame.sampleDistance = step;
  frame.unitDistance = 2.0;
  frame.shading.enabled = scene.shade;
  frame.shading.ambient = scene.lights ? 0.0f : 0.1f;
  frame.shading.diffuse = scene.lights ? 1.0f : 0.8f;
  frame.shading.specular = scene.lights ? 0.0f : 0.3f;
  frame.shading.specularPower = 12.0f;
  frame.lighting = scene.lights;
  frame.threads = 2;
  frame.tailOpacity = scene.tail;
  return frame;
}

/// Renders `values` (dims N^3) whole, or the piece [low, high] (point indices, inclusive) along
/// `axis` with its ghost layers.
std::vector<float> render(const std::vector<std::uint8_t>& values, const Scene& scene,
  const hv::TransferTable& table, double step, int axis, int low, int high, bool whole)
{
  const int from = whole ? 0 : std::max(low - Ghost, 0);
  const int to = whole ? N - 1 : std::min(high + Ghost, N - 1);
  glm::ivec3 dims(N);
  dims[axis] = to - from + 1;
  std::vector<std::uint8_t> piece(static_cast<std::size_t>(dims.x) * dims.y * dims.z);
  for (int k = 0; k < dims.z; ++k)
    for (int j = 0; j < dims.y; ++j)
      for (int i = 0; i < dims.x; ++i)
      {
        glm::ivec3 source(i, j, k);
        source[axis] += from;
        piece[i + dims.x * (j + dims.y * k)] =
          values[source.x + N * (source.y + N * source.z)];
      }
  hv::RayCastFrame frame = baseFrame(scene, table, step);
  frame.volume = hv::VolumeView{ piece.data(), hv::ScalarType::UInt8, dims };
  glm::dvec3 offset(0.0);
  offset[axis] = from;
  frame.indexToWorld = glm::translate(glm::dmat4(1.0), offset);
  if (!whole)
  {
    frame.piece.enabled = true;
    frame.piece.ownedLow = glm::dvec3(0.0);
    frame.piece.ownedHigh = glm::dvec3(N - 1);
    frame.piece.ownedLow[axis] = low - from;
    frame.piece.ownedHigh[axis] = high - from;
    frame.piece.wholeLow = -offset;
    frame.piece.wholeHigh = glm::dvec3(N - 1) - offset;
  }
  hv::BrickGrid grid;
  std::vector<std::uint8_t> visible;
  if (scene.leap)
  {
    grid = hv::computeBrickGrid(frame.volume, hv::ValueBins(0.0, 255.0), 8, 2, 2);
    visible = hv::rangeVisibility(grid.bins, table);
    frame.bricks = &grid;
    frame.rangeVisible = visible.data();
  }
  std::vector<float> rgba(4 * Size * Size);
  hv::castRays(frame, rgba.data());
  return rgba;
}

/// The pieces' images composited front to back ("over", premultiplied) in visibility order.
std::vector<float> composite(const std::vector<std::uint8_t>& values, const Scene& scene,
  const hv::TransferTable& table, double step, int axis, const std::vector<int>& seams)
{
  struct Part
  {
    int low;
    int high;
    double distance;
  };
  std::vector<Part> parts;
  for (std::size_t p = 0; p + 1 < seams.size(); ++p)
  {
    glm::dvec3 centre(0.5 * (N - 1));
    centre[axis] = 0.5 * (seams[p] + seams[p + 1]);
    // Visibility order along the axis: the side nearer the eye first (parallel views: the eye
    // far back along the view direction, which the scene gives).
    parts.push_back({ seams[p], seams[p + 1], std::abs(centre[axis] - scene.eye[axis]) });
  }
  std::sort(parts.begin(), parts.end(),
    [](const Part& a, const Part& b) { return a.distance < b.distance; });
  std::vector<float> out(4 * Size * Size, 0.0f);
  for (const Part& part : parts)
  {
    const std::vector<float> image =
      render(values, scene, table, step, axis, part.low, part.high, false);
    for (int p = 0; p < Size * Size; ++p)
    {
      const float left = 1.0f - out[4 * p + 3];
      for (int c = 0; c < 4; ++c)
      {
        out[4 * p + c] += left * image[4 * p + c];
      }
    }
  }
  return out;
}
}

int TestPieces(int, char*[])
{
  int failures = 0;
  const std::vector<std::uint8_t> values = makeField();
  const double step = 0.5;
  hv::TransferTable table;
  buildTable(step, table);
  const glm::dvec3 centre(0.5 * (N - 1));
  const glm::dvec3 eye = centre + glm::dvec3(41.0, -23.0, 30.0);
  Scene perspective;
  perspective.eye = eye;
  perspective.worldToNdc = glm::perspective(glm::radians(40.0), 1.0, 5.0, 200.0) *
    glm::lookAt(eye, centre, glm::dvec3(0, 0, 1));
  Scene parallel = perspective;
  parallel.parallel = true;
  parallel.eye = centre + 1000.0 * glm::normalize(glm::dvec3(-25.0, 33.0, -28.0));
  parallel.worldToNdc = glm::ortho(-22.0, 22.0, -22.0, 22.0, 1.0, 2000.0) *
    glm::lookAt(parallel.eye, centre, glm::dvec3(0, 1, 0));

  struct Case
  {
    const char* name;
    Scene scene;
    int axis;
    std::vector<int> seams; // point indices: piece p owns [seams[p], seams[p + 1]]
  };
  // ParaView's default: its light kit (a headlight and key, fill and back lights, intensities
  // adding up to 1.68), ambient 0, diffuse 1, no specular: where the gradient vanishes the
  // sample is unshaded, c times the sum of the lights, far from its lit neighbours.
  hv::Lighting kit;
  kit.lights.clear();
  const std::pair<glm::vec3, float> lights[] = { { { 0.0f, 0.0f, 0.0f }, 0.25f },
    { { 0.11f, 0.77f, 0.63f }, 0.75f }, { { -0.04f, -0.97f, 0.25f }, 0.25f },
    { { 0.94f, 0.0f, -0.34f }, 0.214f }, { { -0.94f, 0.0f, -0.34f }, 0.214f } };
  for (const auto& l : lights)
  {
    hv::Light light;
    if (glm::length(l.first) > 0.0f)
    {
      light.kind = hv::Light::Kind::Directional;
      light.toLight = glm::normalize(l.first);
    }
    light.diffuse = light.specular = glm::vec3(l.second);
    kit.lights.push_back(light);
  }
  Scene withKit = perspective;
  withKit.lights = &kit;
  Scene kitParallel = parallel;
  kitParallel.lights = &kit;
  Scene unshaded = perspective;
  unshaded.shade = false;
  Scene noLeap = perspective;
  noLeap.leap = false;
  Scene withTail = perspective;
  withTail.tail = hv::RayCastFrame().tailOpacity;
  Scene kitWithTail = withKit;
  kitWithTail.tail = withTail.tail;
  const Case cases[] = {
    { "3 pieces along z, perspective, shaded", perspective, 2, { 0, 9, 18, N - 1 } },
    { "3 pieces along x, perspective, shaded", perspective, 0, { 0, 8, 19, N - 1 } },
    { "2 pieces along y, parallel, shaded", parallel, 1, { 0, 13, N - 1 } },
    { "4 pieces along z, parallel, shaded", parallel, 2, { 0, 5, 12, 20, N - 1 } },
    { "3 pieces along z, no leaping", noLeap, 2, { 0, 9, 18, N - 1 } },
    { "3 pieces along z, light kit", withKit, 2, { 0, 9, 18, N - 1 } },
    { "3 pieces along x, light kit, parallel", kitParallel, 0, { 0, 10, 17, N - 1 } },
    { "3 pieces along z, unshaded", unshaded, 2, { 0, 9, 18, N - 1 } },
    { "3 pieces along z, default tail", withTail, 2, { 0, 9, 18, N - 1 } },
    { "3 pieces along z, light kit, default tail", kitWithTail, 2, { 0, 9, 18, N - 1 } },
  };
  for (const Case& c : cases)
  {
    const std::vector<float> whole = render(values, c.scene, table, step, c.axis, 0, N - 1, true);
    const std::vector<float> pieces = composite(values, c.scene, table, step, c.axis, c.seams);
    double squares = 0.0;
    float largest = 0.0f;
    float brightest = 0.0f;
    double sum = 0.0;
    int count = 0;
    for (int p = 0; p < Size * Size; ++p)
    {
      for (int ch = 0; ch < 3; ++ch)
      {
        // 8-bit pixels, as the window holds them.
        const float a = std::round(std::min(std::max(whole[4 * p + ch], 0.0f), 1.0f) * 255.0f);
        const float b = std::round(std::min(std::max(pieces[4 * p + ch], 0.0f), 1.0f) * 255.0f);
        squares += double(a - b) * (a - b);
        largest = std::max(largest, std::abs(a - b));
        brightest = std::max(brightest, a);
        sum += a;
        ++count;
      }
    }
    const double rmse = std::sqrt(squares / count) / 255.0;
    const double db = rmse > 0.0 ? -20.0 * std::log10(rmse) : 999.0;
    std::cout << c.name << ": " << db << " dB, max " << largest << "/255 against the whole (brightest "
              << brightest << ", sum " << sum << ")\n";
    HV_CHECK(brightest > 100.0f); // the view sees the blobs
    // Rounding only: no channel a whole 8-bit step apart beyond the quantisation of values that
    // lie near a half step (the bound for ParaView, 50 dB and 4/255, is far looser). A
    // lattice anchored at the piece's own entry gives 3/255 here, shading the parts of a cut
    // step at their own middles 2/255.
    if (c.scene.tail < 1.0f)
    {
      // With a tail, the back pieces shade and step what the whole ray's tail shades at one
      // point and strides over: the plugin's bound for pieces (50 dB, 4/255).
      HV_CHECK(db >= 50.0);
      HV_CHECK(largest <= 4.0f);
    }
    else
    {
      HV_CHECK(db >= 60.0);
      HV_CHECK(largest <= 1.0f);
    }
  }
  return failures;
}
