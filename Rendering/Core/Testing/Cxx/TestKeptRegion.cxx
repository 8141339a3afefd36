// The kept region of cropping and clipping planes (hvKeptRegion): the pieces of a ray are exactly
// where its points are kept (checked against the point test along random rays), they start and
// end on the planes, a fence or cross is entered and left several times, boxes are culled
// conservatively; and a ray caster frame with a kept region integrates only inside it.
#include "hvKeptRegion.h"
#include "hvRayCaster.h"
#include "hvTestCheck.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cstdint>
#include <random>
#include <vector>

namespace
{
constexpr std::uint32_t SubVolume = 0x0002000;
constexpr std::uint32_t Fence = 0x2ebfeba;
constexpr std::uint32_t InvertedFence = 0x5140145;
constexpr std::uint32_t Cross = 0x0417410;
constexpr std::uint32_t InvertedCross = 0x7be8bef;

hv::KeptRegion cropping(std::uint32_t flags)
{
  hv::KeptRegion region;
  region.cropping = true;
  // Data coordinates: origin (1, 2, 3), spacing (0.5, 1, 2), as an image would have them.
  region.indexToCropping = glm::translate(glm::dmat4(1.0), glm::dvec3(1.0, 2.0, 3.0)) *
    glm::scale(glm::dmat4(1.0), glm::dvec3(0.5, 1.0, 2.0));
  const double planes[6] = { 3.0, 6.0, 6.0, 12.0, 9.0, 21.0 }; // index 4..10, 4..10, 3..9
  std::copy(planes, planes + 6, region.croppingPlanes);
  region.croppingFlags = flags;
  return region;
}

/// Whether the pieces cover exactly the kept points of the segment (at many points, away from
/// the planes by more than the rounding).
int checkAgainstPoints(const hv::IndexKeptRegion& region, const glm::dvec3& origin,
  const glm::dvec3& direction, double t0, double t1)
{
  int failures = 0;
  hv::KeptInterval pieces[hv::IndexKeptRegion::MaxIntervals];
  const int count = region.intervals(origin, direction, t0, t1, pieces);
  HV_CHECK(count >= 0 && count <= hv::IndexKeptRegion::MaxIntervals);
  for (int i = 0; i < count; ++i)
  {
    HV_CHECK(pieces[i].start < pieces[i].stop);
    HV_CHECK(pieces[i].start >= t0 && pieces[i].stop <= t1);
    HV_CHECK(i == 0 || pieces[i].start > pieces[i - 1].stop); // disjoint, merged
  }
  const int checks = 997;
  for (int s = 0; s < checks; ++s)
  {
    const double t = t0 + (t1 - t0) * (s + 0.5) / checks;
    bool inPiece = false;
    bool nearEnd = false;
    for (int i = 0; i < count; ++i)
    {
      inPiece = inPiece || (t >= pieces[i].start && t <= pieces[i].stop);
      nearEnd =
        nearEnd || std::abs(t - pieces[i].start) < 1e-9 || std::abs(t - pieces[i].stop) < 1e-9;
    }
    if (!nearEnd && inPiece != region.contains(origin + t * direction))
    {
      std::cerr << "t = " << t << ": in a piece " << inPiece << ", kept "
                << region.contains(origin + t * direction) << "\n";
      ++failures;
      break;
    }
  }
  return failures;
}
}

int TestKeptRegion(int, char*[])
{
  int failures = 0;
  const glm::dmat4 identity(1.0);

  // Nothing cropped or clipped: the whole segment, one piece.
  {
    const hv::IndexKeptRegion region(hv::KeptRegion(), identity);
    hv::KeptInterval pieces[7];
    HV_CHECK(region.keepsEverything());
    HV_CHECK(region.intervals(glm::dvec3(0.0), glm::dvec3(1, 0, 0), 2.0, 5.0, pieces) == 1);
    HV_CHECK(pieces[0].start == 2.0 && pieces[0].stop == 5.0);
  }

  // The sub-volume along the x axis through the middle: one piece, from plane to plane.
  {
    const hv::IndexKeptRegion region(cropping(SubVolume), identity);
    hv::KeptInterval pieces[7];
    const int count =
      region.intervals(glm::dvec3(-1.0, 7.0, 6.0), glm::dvec3(1, 0, 0), 0.0, 20.0, pieces);
    HV_CHECK(count == 1);
    HV_CHECK_NEAR(pieces[0].start, 5.0, 1e-12); // x index 4
    HV_CHECK_NEAR(pieces[0].stop, 11.0, 1e-12); // x index 10
  }

  // The fence along x at y, z inside the middle band: all three x regions are kept (one piece);
  // the cross at y, z in the middle: likewise; the inverted cross: nothing there.
  {
    hv::KeptInterval pieces[7];
    const glm::dvec3 origin(-1.0, 7.0, 6.0);
    const glm::dvec3 along(1, 0, 0);
    HV_CHECK(
      hv::IndexKeptRegion(cropping(Fence), identity).intervals(origin, along, 0.0, 20.0, pieces) ==
      1);
    HV_CHECK(
      hv::IndexKeptRegion(cropping(Cross), identity).intervals(origin, along, 0.0, 20.0, pieces) ==
      1);
    HV_CHECK(hv::IndexKeptRegion(cropping(InvertedCross), identity)
               .intervals(origin, along, 0.0, 20.0, pieces) == 0);
    // The inverted fence (the eight corner regions) at y and z below: the two x corners, two
    // pieces; at y in the middle: none.
    HV_CHECK(hv::IndexKeptRegion(cropping(InvertedFence), identity)
               .intervals(glm::dvec3(-1.0, 1.0, 1.0), along, 0.0, 20.0, pieces) == 2);
    HV_CHECK_NEAR(pieces[0].stop, 5.0, 1e-12);
    HV_CHECK_NEAR(pieces[1].start, 11.0, 1e-12);
    HV_CHECK(hv::IndexKeptRegion(cropping(InvertedFence), identity)
               .intervals(glm::dvec3(-1.0, 7.0, 1.0), along, 0.0, 20.0, pieces) == 0);
    // The fence at y and z below: everything but the corners: the x middle only.
    HV_CHECK(hv::IndexKeptRegion(cropping(Fence), identity)
               .intervals(glm::dvec3(-1.0, 1.0, 1.0), along, 0.0, 20.0, pieces) == 1);
    // The cross along x at z below the middle, y in the middle: only the middle x region.
    HV_CHECK(hv::IndexKeptRegion(cropping(Cross), identity)
               .intervals(glm::dvec3(-1.0, 7.0, 1.0), along, 0.0, 20.0, pieces) == 1);
    HV_CHECK_NEAR(pieces[0].start, 5.0, 1e-12);
    // The inverted cross along x at z below, y in the middle: both outer regions, two pieces.
    HV_CHECK(hv::IndexKeptRegion(cropping(InvertedCross), identity)
               .intervals(glm::dvec3(-1.0, 7.0, 1.0), along, 0.0, 20.0, pieces) == 2);
  }

  // Clipping planes in world coordinates, kept on the side of the normal, under a scaling and
  // shifting index-to-world matrix.
  {
    hv::KeptRegion kept;
    kept.clippingPlanes.emplace_back(1.0, 0.0, 0.0, -3.0); // x >= 3
    kept.clippingPlanes.emplace_back(-1.0, 0.0, 0.0, 7.0); // x <= 7
    const glm::dmat4 indexToWorld = glm::translate(glm::dmat4(1.0), glm::dvec3(1.0, 0.0, 0.0)) *
      glm::scale(glm::dmat4(1.0), glm::dvec3(2.0, 1.0, 1.0)); // world x = 1 + 2 i
    const hv::IndexKeptRegion region(kept, indexToWorld);
    hv::KeptInterval pieces[7];
    // Index ray along i from i = 0, t in index units: world x = 1 + 2 t.
    HV_CHECK(region.intervals(glm::dvec3(0.0), glm::dvec3(1, 0, 0), 0.0, 10.0, pieces) == 1);
    HV_CHECK_NEAR(pieces[0].start, 1.0, 1e-12);
    HV_CHECK_NEAR(pieces[0].stop, 3.0, 1e-12);
    // A ray parallel to the planes, outside: nothing; inside: everything.
    HV_CHECK(region.intervals(glm::dvec3(0.0), glm::dvec3(0, 1, 0), 0.0, 10.0, pieces) == 0);
    HV_CHECK(region.intervals(glm::dvec3(2.0, 0, 0), glm::dvec3(0, 1, 0), 0.0, 10.0, pieces) == 1);
    // Two planes that keep nothing together.
    kept.clippingPlanes.emplace_back(-1.0, 0.0, 0.0, 2.0); // x <= 2
    const hv::IndexKeptRegion none(kept, indexToWorld);
    HV_CHECK(none.intervals(glm::dvec3(0.0), glm::dvec3(1, 0, 0), 0.0, 10.0, pieces) == 0);
    HV_CHECK(region.mayKeep(glm::dvec3(0.0), glm::dvec3(1.0)));  // world x 1..3
    HV_CHECK(!region.mayKeep(glm::dvec3(0.0), glm::dvec3(0.9))); // world x 1..2.8
  }

  // Random rays through every preset with two oblique clipping planes: the pieces are exactly
  // the kept points; every box holding a kept point may be kept.
  {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> coordinate(-2.0, 16.0);
    const std::uint32_t presets[] = { SubVolume, Fence, InvertedFence, Cross, InvertedCross,
      0x7ffffffu, 0x1u, 0x4000001u };
    for (const std::uint32_t flags : presets)
    {
      hv::KeptRegion kept = cropping(flags);
      kept.clippingPlanes.emplace_back(glm::normalize(glm::dvec3(1.0, 0.3, -0.2)), -2.0);
      kept.clippingPlanes.emplace_back(glm::normalize(glm::dvec3(-0.2, -1.0, 0.1)), 14.0);
      const glm::dmat4 indexToWorld = glm::rotate(glm::dmat4(1.0), 0.4, glm::dvec3(0, 0, 1)) *
        glm::scale(glm::dmat4(1.0), glm::dvec3(1.0, 0.7, 1.3));
      const hv::IndexKeptRegion region(kept, indexToWorld);
      int mostPieces = 0;
      int rayFailures = 0;
      for (int ray = 0; ray < 300 && rayFailures == 0; ++ray)
      {
        const glm::dvec3 a(coordinate(random), coordinate(random), coordinate(random));
        const glm::dvec3 b(coordinate(random), coordinate(random), coordinate(random));
        const double length = glm::length(b - a);
        rayFailures += checkAgainstPoints(region, a, (b - a) / length, 0.0, length);
        hv::KeptInterval pieces[7];
        mostPieces =
          std::max(mostPieces, region.intervals(a, (b - a) / length, 0.0, length, pieces));
        const glm::dvec3 lo = glm::min(a, b);
        const glm::dvec3 hi = lo + 0.5;
        for (int s = 0; s < 20; ++s)
        {
          const glm::dvec3 p = lo + (hi - lo) * glm::dvec3(s / 19.0, (s % 5) / 4.0, (s % 3) / 2.0);
          if (region.contains(p) && !region.mayKeep(lo, hi))
          {
            std::cerr << "a box holding a kept point was culled\n";
            ++rayFailures;
            break;
          }
        }
      }
      failures += rayFailures;
      std::cout << "flags 0x" << std::hex << flags << std::dec << ": at most " << mostPieces
                << " pieces per ray\n";
      if (flags == InvertedCross)
      {
        HV_CHECK(mostPieces >= 2); // a ray can enter and leave the region several times
      }
    }
  }

  // A ray caster frame whose kept region keeps nothing draws nothing; one that keeps everything
  // (cropping with all 27 flags) draws bit-identically to one without cropping.
  {
    const glm::ivec3 dims(8, 8, 8);
    std::vector<float> voxels(static_cast<std::size_t>(dims.x) * dims.y * dims.z, 1.0f);
    hv::TransferTable table;
    const float rgb[6] = { 1.0f, 0.5f, 0.25f, 1.0f, 0.5f, 0.25f };
    const float alpha[2] = { 0.2f, 0.2f };
    table.build(rgb, alpha, 2, 0.0, 2.0, 0.25, 1.0);
    hv::RayCastFrame frame;
    frame.volume.data = voxels.data();
    frame.volume.type = hv::ScalarType::Float32;
    frame.volume.dims = dims;
    frame.width = frame.height = 16;
    frame.table = &table;
    frame.sampleDistance = 0.25;
    frame.threads = 1;
    frame.worldToNdc = glm::ortho(-1.0, 8.0, -1.0, 8.0, -20.0, 20.0) *
      glm::lookAt(glm::dvec3(0.0, 0.0, 10.0), glm::dvec3(0.0), glm::dvec3(0, 1, 0));
    std::vector<float> plain(4 * 16 * 16);
    std::vector<float> all(4 * 16 * 16);
    std::vector<float> clipped(4 * 16 * 16);
    hv::castRays(frame, plain.data());
    frame.kept.cropping = true;
    frame.kept.croppingFlags = 0x7ffffff;
    const double planes[6] = { 2.0, 5.0, 2.0, 5.0, 2.0, 5.0 };
    std::copy(planes, planes + 6, frame.kept.croppingPlanes);
    hv::castRays(frame, all.data());
    HV_CHECK(all == plain);
    float sum = 0.0f;
    for (const float v : plain)
    {
      sum += v;
    }
    HV_CHECK(sum > 0.0f);
    frame.kept.cropping = false;
    frame.kept.clippingPlanes = { glm::dvec4(0.0, 0.0, 1.0, -100.0) }; // z >= 100: nothing
    const hv::RayCastStatistics stats = hv::castRays(frame, clipped.data());
    HV_CHECK(stats.raysCast == 0);
    HV_CHECK(std::all_of(clipped.begin(), clipped.end(), [](float v) { return v == 0.0f; }));
    // Half the depth clipped (z >= 3.5, the ray looking down -z): the slab of homogeneous
    // material is 3.5 deep instead of 7, so the opacity is exactly that of 3.5 units.
    frame.kept.clippingPlanes = { glm::dvec4(0.0, 0.0, 1.0, -3.5) };
    hv::castRays(frame, clipped.data());
    const std::size_t centre = 4 * (8 * 16 + 8);
    const double expected = 1.0 - std::pow(1.0 - 0.2, 3.5);
    HV_CHECK_NEAR(clipped[centre + 3], expected, 1e-4);
    HV_CHECK_NEAR(plain[centre + 3], 1.0 - std::pow(1.0 - 0.2, 7.0), 1e-4);
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
