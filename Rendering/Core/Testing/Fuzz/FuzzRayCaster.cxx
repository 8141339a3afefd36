// A fuzz driver for the plain C++ core: random small volumes of every scalar type (float ones with
// NaN and infinite voxels, and values from 1e-30 to 1e30), random index-to-world matrices and
// cameras (perspective and parallel, inside the volume too), random transfer tables, settings and
// pass-1 bounds, straight into hv::castRays, hv::renderReference and hv::computeBrickRanges: no
// VTK, no OpenGL. Every pixel must be finite, with alpha in [0, 1] and colour in [0, 1] (and no
// more than alpha: the colour is premultiplied); a first-hit distance must lie on its ray; brick
// ranges must hold every finite voxel; a second cast with another thread count, and one without
// bounds where the bounds hold the whole box, must give the same bits; and no call may take more
// than --frame-timeout seconds. Testing/Sanitizers builds it with ASan and UBSan, where any memory
// error or undefined behaviour ends the run with a stack and the case that caused it.
//
// Case I of seed S depends on S and I alone, so that `--seed S --first I --iterations 1`
// reproduces it without running the cases before it (--verbose describes it).
#include "hvCulling.h"
#include "hvIntensity.h"
#include "hvRayCaster.h"
#include "hvRayGeometry.h"
#include "hvReference.h"
#include "hvTransferTable.h"
#include "hvVolume.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#if defined(__SANITIZE_ADDRESS__)
#define HV_FUZZ_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define HV_FUZZ_SANITIZED 1
#endif
#endif
#if defined(HV_FUZZ_SANITIZED)
#include <sanitizer/common_interface_defs.h>
#endif
#include <csignal>

namespace
{
using Clock = std::chrono::steady_clock;
constexpr double Pi = 3.14159265358979323846;

// Nominal samples (pixels times steps along the longest path through the box) one castRays or
// renderReference call may take: frames stay well under a second with sanitizers, so that the
// frame timeout only ever catches unbounded work. Steps below the fuzzed range are exempt.
constexpr double RayCastBudget = 4e5;
constexpr double ReferenceBudget = 4e4;

struct Options
{
  std::uint64_t seed = 1;
  long long first = 0;
  long long iterations = 1000;
  double timeLimit = 0.0; ///< seconds; 0: none
  double frameTimeout = 5.0;
  bool nonFinite = true;  ///< NaN and infinite voxels in float volumes
  bool tinySteps = true;  ///< now and then a step far below 1/64 voxel
  bool tinyTables = true; ///< now and then a table of one entry
  /// Now and then a table range with infinite ends where there are infinite voxels (build()
  /// leaves such a table empty, and castRays draws nothing with it).
  bool infiniteRanges = true;
  /// Now and then a NaN among the table's colours (build() makes them black).
  bool nanColors = true;
  bool verbose = false;
};

//------------------------------------------------------------------------------
// splitmix64: the same stream on every platform and standard library (the distributions of
// <random> are implementation-defined), so that a seed reproduces a case anywhere.
std::uint64_t mix(std::uint64_t z)
{
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

class Random
{
public:
  explicit Random(std::uint64_t seed)
    : State(seed)
  {
  }

  std::uint64_t next() { return mix(this->State += 0x9e3779b97f4a7c15ULL); }
  /// [0, 1)
  double uniform() { return static_cast<double>(this->next() >> 11) * 0x1.0p-53; }
  double uniform(double a, double b) { return a + (b - a) * this->uniform(); }
  double logUniform(double a, double b) { return a * std::pow(b / a, this->uniform()); }
  /// [lo, hi]
  int integer(int lo, int hi)
  {
    return lo + static_cast<int>(this->next() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  bool chance(double p) { return this->uniform() < p; }
  double sign() { return this->chance(0.5) ? 1.0 : -1.0; }
  glm::dvec3 direction()
  {
    const double z = this->uniform(-1.0, 1.0);
    const double phi = this->uniform(0.0, 2.0 * Pi);
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    return { r * std::cos(phi), r * std::sin(phi), z };
  }

private:
  std::uint64_t State;
};

//------------------------------------------------------------------------------
// What the crash handlers print: the case being run, formatted before every call so that a
// sanitizer's death callback (or a signal handler) only has to write a buffer.
char CaseHeader[2048] = "(no case yet)\n";
std::atomic<bool> CaseHeaderWritten{ false };

void writeCaseHeader()
{
  if (CaseHeaderWritten.exchange(true))
  {
    return;
  }
  const char prefix[] = "hvFuzzRayCaster: died in ";
  std::fwrite(prefix, 1, sizeof(prefix) - 1, stderr);
  std::fwrite(CaseHeader, 1, std::strlen(CaseHeader), stderr);
  std::fflush(stderr);
}

extern "C" void onSignal(int signal)
{
  writeCaseHeader();
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

void installCrashHandlers()
{
  // GCC links ASan and UBSan as two runtimes: ASan's death callback does not see UBSan's
  // reports, which abort (see __ubsan_default_options) into the SIGABRT handler instead.
  std::signal(SIGABRT, onSignal);
#if defined(HV_FUZZ_SANITIZED)
  __sanitizer_set_death_callback(writeCaseHeader);
#else
  std::signal(SIGSEGV, onSignal);
  std::signal(SIGFPE, onSignal);
  std::signal(SIGILL, onSignal);
#endif
}
}

// UBSan's defaults for this program (the environment's UBSAN_OPTIONS come on top): a stack for
// every report, and an abort, whose handler names the case.
extern "C" const char* __ubsan_default_options()
{
  return "print_stacktrace=1:abort_on_error=1";
}

namespace
{
//------------------------------------------------------------------------------
// Ends the process when a call runs past the timeout: a hung ray caster cannot be interrupted,
// and the run must report it rather than wait for ctest's timeout.
class Watchdog
{
public:
  explicit Watchdog(double timeout)
    : Timeout(timeout)
    , Thread([this] { this->run(); })
  {
  }

  ~Watchdog()
  {
    {
      std::lock_guard<std::mutex> lock(this->Mutex);
      this->Stop = true;
    }
    this->Wake.notify_all();
    this->Thread.join();
  }

  void begin(const char* what)
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    this->What = what;
    this->Start = Clock::now();
    this->Active = true;
  }

  /// Seconds since begin().
  double end()
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    this->Active = false;
    return std::chrono::duration<double>(Clock::now() - this->Start).count();
  }

private:
  void run()
  {
    std::unique_lock<std::mutex> lock(this->Mutex);
    while (!this->Stop)
    {
      this->Wake.wait_for(lock, std::chrono::milliseconds(50));
      if (this->Active &&
        std::chrono::duration<double>(Clock::now() - this->Start).count() > this->Timeout)
      {
        std::fprintf(stderr, "FAIL: %s took more than %g s (a hang or unbounded work) in %s",
          this->What, this->Timeout, CaseHeader);
        std::fflush(stderr);
        std::_Exit(3);
      }
    }
  }

  double Timeout;
  std::mutex Mutex;
  std::condition_variable Wake;
  bool Stop = false;
  bool Active = false;
  const char* What = "";
  Clock::time_point Start;
  std::thread Thread;
};

//------------------------------------------------------------------------------
const char* typeName(hv::ScalarType type)
{
  switch (type)
  {
    case hv::ScalarType::UInt8:
      return "uint8";
    case hv::ScalarType::Int16:
      return "int16";
    case hv::ScalarType::UInt16:
      return "uint16";
    case hv::ScalarType::Int8:
      return "int8";
    case hv::ScalarType::Int32:
      return "int32";
    case hv::ScalarType::UInt32:
      return "uint32";
    case hv::ScalarType::Int64:
      return "int64";
    case hv::ScalarType::UInt64:
      return "uint64";
    case hv::ScalarType::Float64:
      return "float64";
    case hv::ScalarType::Float32:
    default:
      return "float32";
  }
}

struct Volume
{
  hv::ScalarType type = hv::ScalarType::UInt8;
  glm::ivec3 dims{ 2 };
  /// The stored values, as doubles, for the checks. Each typed buffer has exactly the volume's
  /// size, so that ASan sees any read past its end.
  std::vector<double> values;
  std::vector<std::uint8_t> u8;
  std::vector<std::int16_t> i16;
  std::vector<std::uint16_t> u16;
  std::vector<float> f32;
  std::vector<std::int8_t> i8;
  std::vector<std::int32_t> i32;
  std::vector<std::uint32_t> u32;
  std::vector<std::int64_t> i64;
  std::vector<std::uint64_t> u64;
  std::vector<double> f64;
  double finiteLow = 0.0;
  double finiteHigh = 0.0;
  bool anyFinite = false;
  bool anyInfinite = false;

  hv::VolumeView view() const
  {
    hv::VolumeView v;
    v.type = this->type;
    v.dims = this->dims;
    switch (this->type)
    {
      case hv::ScalarType::UInt8:
        v.data = this->u8.data();
        break;
      case hv::ScalarType::Int16:
        v.data = this->i16.data();
        break;
      case hv::ScalarType::UInt16:
        v.data = this->u16.data();
        break;
      case hv::ScalarType::Float32:
        v.data = this->f32.data();
        break;
      case hv::ScalarType::Int8:
        v.data = this->i8.data();
        break;
      case hv::ScalarType::Int32:
        v.data = this->i32.data();
        break;
      case hv::ScalarType::UInt32:
        v.data = this->u32.data();
        break;
      case hv::ScalarType::Int64:
        v.data = this->i64.data();
        break;
      case hv::ScalarType::UInt64:
        v.data = this->u64.data();
        break;
      case hv::ScalarType::Float64:
        v.data = this->f64.data();
        break;
    }
    return v;
  }

  double at(int i, int j, int k) const
  {
    return this->values[i + this->dims.x * (j + static_cast<std::size_t>(this->dims.y) * k)];
  }
};

/// A random field in [0, 1] over the grid, of one of several shapes: noise, smooth, sharp, flat.
std::vector<double> makePattern(Random& r, const glm::ivec3& dims, std::ostream& log)
{
  const std::size_t count = static_cast<std::size_t>(dims.x) * dims.y * dims.z;
  std::vector<double> n(count);
  const glm::dvec3 extent(dims - 1);
  const glm::dvec3 centre = extent * glm::dvec3(r.uniform(), r.uniform(), r.uniform());
  const glm::dvec3 normal = r.direction();
  const int pattern = r.integer(0, 7);
  const double radius = r.uniform(0.2, 1.0) * glm::length(extent);
  const double thickness = r.logUniform(0.05, 4.0);
  const double frequency = r.logUniform(0.1, 3.0);
  const double constant = r.uniform();
  const char* names[] = { "noise", "sphere", "ramp", "plate", "constant", "spikes", "waves",
    "checker" };
  log << names[pattern];
  std::size_t index = 0;
  for (int k = 0; k < dims.z; ++k)
  {
    for (int j = 0; j < dims.y; ++j)
    {
      for (int i = 0; i < dims.x; ++i, ++index)
      {
        const glm::dvec3 p(i, j, k);
        double v = 0.0;
        switch (pattern)
        {
          case 0:
            v = r.uniform();
            break;
          case 1:
            v = 1.0 - glm::length(p - centre) / radius;
            break;
          case 2:
            v = 0.5 + glm::dot(p - centre, normal) / (2.0 * glm::length(extent));
            break;
          case 3:
            v = std::abs(glm::dot(p - centre, normal)) < thickness ? 1.0 : 0.0;
            break;
          case 4:
            v = constant;
            break;
          case 5:
            v = r.chance(0.03) ? 1.0 : 0.0;
            break;
          case 6:
            v = 0.5 + 0.5 * std::sin(frequency * glm::dot(p, normal) + constant * 2.0 * Pi);
            break;
          default:
            v = ((i + j + k) & 1) ? 1.0 : 0.0;
            break;
        }
        n[index] = std::min(std::max(v, 0.0), 1.0);
      }
    }
  }
  return n;
}

template <typename T>
void storeInteger(Random& r, const std::vector<double>& n, std::vector<T>& out,
  std::vector<double>& values, std::ostream& log)
{
  // The largest doubles that convert to T (2^63 and 2^64, the doubles of the 64-bit types'
  // limits, would overflow).
  const double typeLow = static_cast<double>(std::numeric_limits<T>::lowest());
  const double typeHigh = sizeof(T) < 8
    ? static_cast<double>(std::numeric_limits<T>::max())
    : std::nextafter(static_cast<double>(std::numeric_limits<T>::max()), 0.0);
  double lo = typeLow;
  double hi = typeHigh;
  if (r.chance(0.6))
  {
    lo = std::floor(r.uniform(typeLow, typeHigh));
    hi = std::floor(r.uniform(lo, typeHigh));
  }
  log << " values [" << lo << ", " << hi << "]";
  out.resize(n.size());
  values.resize(n.size());
  for (std::size_t i = 0; i < n.size(); ++i)
  {
    const double v = std::min(std::max(std::round(lo + n[i] * (hi - lo)), typeLow), typeHigh);
    out[i] = static_cast<T>(v);
    values[i] = static_cast<double>(out[i]);
  }
}

void storeFloat(Random& r, Random& special, const Options& options, const std::vector<double>& n,
  Volume& volume, std::ostream& log)
{
  const std::size_t count = n.size();
  volume.f32.resize(count);
  volume.values.resize(count);
  const int mode = r.integer(0, 9);
  const double scale = r.sign() * r.logUniform(1e-30, 1e30);
  const double offset = r.chance(0.5) ? 0.0 : scale * r.uniform(-2.0, 2.0);
  const double largeOffset = r.sign() * r.logUniform(1.0, 1e6);
  for (std::size_t i = 0; i < count; ++i)
  {
    double v = n[i]; // modes 0-2: the unit range, as many data sets have
    if (mode >= 3 && mode < 7)
    {
      v = offset + scale * n[i]; // tiny or huge values
    }
    else if (mode < 9)
    {
      v = largeOffset + 1e-3 * std::abs(largeOffset) * n[i]; // a small range far from zero
    }
    else
    {
      v = (n[i] > 0.5 ? 1.0 : -1.0) * std::pow(10.0, r.uniform(-30.0, 30.0)); // all magnitudes
    }
    volume.f32[i] = static_cast<float>(v);
  }
  const char* modes[] = { "unit", "unit", "unit", "scaled", "scaled", "scaled", "scaled", "offset",
    "offset", "magnitudes" };
  log << " " << modes[mode];
  if (mode >= 3 && mode < 7)
  {
    log << " scale " << scale << " offset " << offset;
  }
  else if (mode >= 7 && mode < 9)
  {
    log << " offset " << largeOffset;
  }
  // From a stream of their own, so that --no-nonfinite gives the same case without them.
  if (special.chance(0.35) && options.nonFinite)
  {
    // A few, many or all voxels NaN, +Inf or -Inf (a broken acquisition, a division by zero).
    const int amount = special.integer(0, 9);
    std::size_t number = 1;
    if (amount >= 4 && amount < 8)
    {
      number = static_cast<std::size_t>(special.integer(2, 8));
    }
    else if (amount == 8)
    {
      number = static_cast<std::size_t>(special.uniform(0.05, 0.5) * count) + 1;
    }
    else if (amount == 9)
    {
      number = count;
    }
    const int kind = special.integer(0, 3); // NaN, +Inf, -Inf, a mix
    const float values[3] = { std::numeric_limits<float>::quiet_NaN(),
      std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity() };
    for (std::size_t s = 0; s < number; ++s)
    {
      const std::size_t at = number == count
        ? s
        : static_cast<std::size_t>(special.next() % static_cast<std::uint64_t>(count));
      volume.f32[at] = values[kind < 3 ? kind : special.integer(0, 2)];
    }
    const char* kinds[] = { "NaN", "+Inf", "-Inf", "NaN/+Inf/-Inf" };
    log << ", " << std::min(number, count) << " " << kinds[kind] << " voxel(s)";
  }
  for (std::size_t i = 0; i < count; ++i)
  {
    volume.values[i] = volume.f32[i];
  }
}

Volume makeVolume(Random& r, Random& special, const Options& options, std::ostream& log)
{
  Volume volume;
  volume.type = static_cast<hv::ScalarType>(r.integer(0, 9));
  volume.dims = glm::ivec3(r.integer(2, 24), r.integer(2, 24), r.integer(2, 24));
  log << typeName(volume.type) << " " << volume.dims.x << "x" << volume.dims.y << "x"
      << volume.dims.z << " ";
  const std::vector<double> n = makePattern(r, volume.dims, log);
  switch (volume.type)
  {
    case hv::ScalarType::UInt8:
      storeInteger(r, n, volume.u8, volume.values, log);
      break;
    case hv::ScalarType::Int16:
      storeInteger(r, n, volume.i16, volume.values, log);
      break;
    case hv::ScalarType::UInt16:
      storeInteger(r, n, volume.u16, volume.values, log);
      break;
    case hv::ScalarType::Float32:
      storeFloat(r, special, options, n, volume, log);
      break;
    case hv::ScalarType::Int8:
      storeInteger(r, n, volume.i8, volume.values, log);
      break;
    case hv::ScalarType::Int32:
      storeInteger(r, n, volume.i32, volume.values, log);
      break;
    case hv::ScalarType::UInt32:
      storeInteger(r, n, volume.u32, volume.values, log);
      break;
    case hv::ScalarType::Int64:
      storeInteger(r, n, volume.i64, volume.values, log);
      break;
    case hv::ScalarType::UInt64:
      storeInteger(r, n, volume.u64, volume.values, log);
      break;
    case hv::ScalarType::Float64:
      // The float cases' values (special ones included), stored as doubles.
      storeFloat(r, special, options, n, volume, log);
      volume.f64.assign(volume.f32.begin(), volume.f32.end());
      volume.f32.clear();
      volume.f32.shrink_to_fit();
      break;
  }
  volume.finiteLow = std::numeric_limits<double>::infinity();
  volume.finiteHigh = -volume.finiteLow;
  for (double v : volume.values)
  {
    if (std::isfinite(v))
    {
      volume.anyFinite = true;
      volume.finiteLow = std::min(volume.finiteLow, v);
      volume.finiteHigh = std::max(volume.finiteHigh, v);
    }
    else if (std::isinf(v))
    {
      volume.anyInfinite = true;
    }
  }
  if (!volume.anyFinite)
  {
    volume.finiteLow = 0.0;
    volume.finiteHigh = 1.0;
  }
  return volume;
}

//------------------------------------------------------------------------------
/// Voxel (i, j, k) to world: a rotation (or none, or a quarter turn), a non-uniform scale (up to
/// 1000:1 between axes), now and then a mirror or a shear, and a translation up to 1e6.
glm::dmat4 makeIndexToWorld(Random& r, std::ostream& log)
{
  glm::dmat4 rotation(1.0);
  const int kind = r.integer(0, 9);
  if (kind < 3)
  {
    log << "axis-aligned";
  }
  else if (kind < 5)
  {
    const glm::dvec3 axes[3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
    rotation = glm::rotate(glm::dmat4(1.0), 0.5 * Pi * r.integer(1, 3), axes[r.integer(0, 2)]);
    log << "quarter turn";
  }
  else
  {
    const glm::dquat q = glm::normalize(glm::dquat(
      r.uniform(-1.0, 1.0), r.uniform(-1.0, 1.0), r.uniform(-1.0, 1.0), r.uniform(-1.0, 1.0)));
    rotation = glm::mat4_cast(q);
    log << "rotated";
  }
  const double overall = r.logUniform(1e-3, 1e3);
  const double anisotropy = r.chance(0.2) ? 1e3 : (r.chance(0.5) ? 10.0 : 1.0);
  glm::dvec3 spacing;
  for (int a = 0; a < 3; ++a)
  {
    spacing[a] = overall * r.logUniform(1.0, anisotropy);
  }
  if (r.chance(0.1))
  {
    spacing[r.integer(0, 2)] *= -1.0; // a mirrored direction matrix
  }
  glm::dmat4 shear(1.0);
  if (r.chance(0.1))
  {
    shear[r.integer(0, 1)][2] = r.uniform(-0.5, 0.5);
    log << ", sheared";
  }
  glm::dvec3 translation(0.0);
  if (r.chance(0.7))
  {
    translation = r.direction() * r.logUniform(1e-3, 1e6);
  }
  log << ", spacing (" << spacing.x << ", " << spacing.y << ", " << spacing.z << "), translation "
      << glm::length(translation);
  return glm::translate(glm::dmat4(1.0), translation) * rotation * shear *
    glm::scale(glm::dmat4(1.0), spacing);
}

struct Box
{
  glm::dvec3 centre{ 0.0 };
  double diagonal = 1.0;   ///< longest world diagonal: an upper bound of any path through it
  double minSpacing = 1.0; ///< smallest world voxel edge
};

Box worldBox(const glm::dmat4& indexToWorld, const glm::ivec3& dims)
{
  Box box;
  const glm::dvec3 extent(dims - 1);
  box.centre = glm::dvec3(indexToWorld * glm::dvec4(0.5 * extent, 1.0));
  box.diagonal = 0.0;
  for (int corner = 0; corner < 4; ++corner)
  {
    const glm::dvec3 a((corner & 1) ? extent.x : 0.0, (corner & 2) ? extent.y : 0.0, 0.0);
    const glm::dvec3 b = glm::dvec3(extent.x - a.x, extent.y - a.y, extent.z);
    box.diagonal = std::max(box.diagonal,
      glm::length(glm::dvec3(indexToWorld * glm::dvec4(b, 1.0)) -
        glm::dvec3(indexToWorld * glm::dvec4(a, 1.0))));
  }
  const glm::dmat3 linear(indexToWorld);
  box.minSpacing =
    std::min({ glm::length(linear[0]), glm::length(linear[1]), glm::length(linear[2]) });
  return box;
}

/// A camera looking at (or from inside) the box: perspective (symmetric or off-axis frusta,
/// near/far ratios up to 1e6) or parallel, with any up vector.
glm::dmat4 makeWorldToNdc(Random& r, const glm::dmat4& indexToWorld, const glm::ivec3& dims,
  const Box& box, double aspect, glm::dmat4& view, std::ostream& log)
{
  const double d = box.diagonal;
  const bool inside = r.chance(0.25);
  glm::dvec3 direction = r.direction();
  glm::dvec3 eye;
  double distance = 0.0;
  if (inside)
  {
    const glm::dvec3 index =
      glm::dvec3(dims - 1) * glm::dvec3(r.uniform(), r.uniform(), r.uniform());
    eye = glm::dvec3(indexToWorld * glm::dvec4(index, 1.0));
  }
  else
  {
    const glm::dvec3 target = box.centre + 0.5 * d * r.uniform() * r.direction();
    distance = d * r.logUniform(0.6, 20.0);
    eye = target - distance * direction;
  }
  glm::dvec3 up = r.direction();
  if (glm::length(glm::cross(up, direction)) < 1e-3)
  {
    up = glm::dvec3(direction.y, direction.z, direction.x) + glm::dvec3(0.1, 0.0, 0.0);
  }
  view = glm::lookAt(eye, eye + direction, up);
  const double ratio = r.logUniform(2.0, 1e6);
  glm::dmat4 projection;
  if (r.chance(0.6))
  {
    const double nearPlane = inside
      ? d * r.logUniform(1e-6, 0.1)
      : std::max(distance - d, distance * 1e-3) * r.uniform(0.01, 1.0);
    const double farPlane = nearPlane * ratio;
    const double fovy = r.uniform(2.0, 120.0) * Pi / 180.0;
    const double top = nearPlane * std::tan(0.5 * fovy);
    const double right = top * aspect;
    const double shiftX = r.chance(0.2) ? r.uniform(-1.0, 1.0) * right : 0.0;
    const double shiftY = r.chance(0.2) ? r.uniform(-1.0, 1.0) * top : 0.0;
    projection = glm::frustum(
      -right + shiftX, right + shiftX, -top + shiftY, top + shiftY, nearPlane, farPlane);
    log << "perspective fovy " << fovy * 180.0 / Pi << " near " << nearPlane << " far " << farPlane;
  }
  else
  {
    const double half = d * r.logUniform(0.05, 2.0);
    const double nearPlane = inside ? -d * r.uniform(0.0, 1.0) : distance - d * r.uniform(0.5, 2.0);
    const double farPlane = nearPlane + d * r.logUniform(0.01, 1e3);
    projection = glm::ortho(-half * aspect, half * aspect, -half, half, nearPlane, farPlane);
    log << "parallel half height " << half << " near " << nearPlane << " far " << farPlane;
  }
  log << (inside ? " (camera inside the volume)" : "");
  return projection * view;
}

//------------------------------------------------------------------------------
/// A piecewise-linear transfer function of random nodes over (and a little beyond) [low, high]:
/// opacities of exactly 0 and 1 among them, steep ramps now and then.
void makeFunctions(Random& r, double low, double high, hv::PiecewiseLinear functions[4])
{
  double lo = low;
  double hi = high;
  if (!(hi > lo) || !std::isfinite(hi - lo))
  {
    lo = std::isfinite(low) ? low - 1.0 : -1.0;
    hi = std::isfinite(low) ? low + 1.0 : 1.0;
  }
  const double span = hi - lo;
  const int nodes = r.integer(2, 8);
  std::vector<double> x(nodes);
  for (double& v : x)
  {
    v = lo + span * r.uniform(-0.2, 1.2);
  }
  std::sort(x.begin(), x.end());
  if (r.chance(0.3))
  {
    const int i = r.integer(1, nodes - 1);
    x[i] = x[i - 1] + span * r.logUniform(1e-6, 1e-2); // a steep ramp
  }
  for (int i = 1; i < nodes; ++i)
  {
    x[i] = std::max(x[i], std::nextafter(x[i - 1], std::numeric_limits<double>::infinity()));
  }
  const int opacityKind = r.integer(0, 19);
  for (int f = 0; f < 4; ++f)
  {
    functions[f].x = x;
    functions[f].y.resize(nodes);
    functions[f].clamp = r.chance(0.8);
    for (double& y : functions[f].y)
    {
      const int kind = r.integer(0, 9);
      y = kind < 3 ? 0.0 : (kind < 5 ? 1.0 : r.uniform());
      if (f == 3 && opacityKind == 0)
      {
        y = 0.0; // all transparent
      }
      else if (f == 3 && opacityKind == 1)
      {
        y = 1.0; // all opaque
      }
    }
  }
}

/// A value of the function at table entry position v, which may not be finite where the range is
/// not (the end values there, as a table over an infinite range can only hold). As
/// PiecewiseLinear's operator() evaluates, which the core does not export.
double evaluateAt(const hv::PiecewiseLinear& f, double v, bool lowerHalf)
{
  if (!std::isfinite(v))
  {
    return lowerHalf ? f.y.front() : f.y.back();
  }
  if (!f.clamp && (v < f.x.front() || v > f.x.back()))
  {
    return 0.0;
  }
  return hv::evaluatePiecewiseLinear(f.x, f.y, v);
}

//------------------------------------------------------------------------------
struct Case
{
  std::uint64_t seed = 0;
  long long iteration = 0;
  std::string description;

  Volume volume;
  double low = 0.0; ///< the table's (and the bins') scalar range
  double high = 1.0;
  hv::PiecewiseLinear functions[4]; ///< red, green, blue, opacity
  std::vector<float> rgbTable;
  std::vector<float> alphaTable;
  int tableSize = 4096;
  double unitDistance = 1.0;
  hv::TransferTable table;
  hv::IntensityTable intensity; ///< the intensity blend modes' table
  double averageRange[2] = { 0.0, 0.0 };
  Box box;

  hv::RayCastFrame frame;
  glm::dmat4 view{ 1.0 }; ///< world to eye (the camera's view matrix)
  std::vector<double> isoValues;
  std::vector<glm::vec3> isoColors;
  std::vector<float> firstHit;
  /// The bounds hold all of every ray inside the box (near to far, or exactly the box): skipping
  /// must be lossless there, the frame bit-identical to one without bounds.
  bool boundsConservative = false;
  std::vector<float> lastHit;
  std::vector<float> sceneDepth;
  bool wantHitDistance = false;
  int otherThreads = 0; ///< > 0: cast again with this many threads and compare

  bool reference = false;
  hv::ReferenceFrame referenceFrame;

  hv::Lighting lighting;               ///< used where useLights
  bool useLights = false;
  hv::SampledFunction gradientOpacity; ///< used where not empty
  hv::PiecewiseLinear gradientOpacityNodes;

  int brickSize = 1;
  int brickThreads = 1;
  int fineBricks = 1; ///< coarse bricks of brickSize * fineBricks cells
  bool leap = false;  ///< cast with empty-space leaping too, and compare
  bool occupancy = false; ///< leaping with the fine bricks' occupancy masks (where they exist)
};

void makeBounds(Random& r, Case& c, std::ostream& log)
{
  const int w = c.frame.width;
  const int h = c.frame.height;
  const std::size_t pixels = static_cast<std::size_t>(w) * h;
  const float infinity = std::numeric_limits<float>::infinity();
  c.firstHit.assign(pixels, infinity); // nothing hit
  c.lastHit.assign(pixels, -infinity);
  // The eye depth plane of the camera (minus row 2 of the view matrix), or now and then any
  // plane, even one the rays do not move away from.
  glm::dvec4 plane(-c.view[0][2], -c.view[1][2], -c.view[2][2], -c.view[3][2]);
  const bool anyPlane = r.chance(0.1);
  if (anyPlane)
  {
    plane = glm::dvec4(r.direction(), c.box.diagonal * r.uniform(-10.0, 10.0));
  }
  const int mode = r.integer(0, 5);
  const char* modes[] = { "none hit", "near to far", "random", "random", "box", "box" };
  log << "bounds " << modes[mode] << (anyPlane ? " (any eye depth plane)" : "");
  const hv::ViewGeometry view(c.frame.worldToNdc, w, h);
  const glm::dmat4 worldToIndex = glm::inverse(c.frame.indexToWorld);
  const glm::dvec3 boxMax(c.volume.dims - 1);
  const double shrink = r.chance(0.5) ? 0.0 : r.uniform(0.0, 0.5);
  c.boundsConservative = !anyPlane && (mode == 1 || (mode >= 4 && shrink == 0.0));
  for (int py = 0; py < h && mode > 0; ++py)
  {
    for (int px = 0; px < w; ++px)
    {
      const std::size_t p = static_cast<std::size_t>(py) * w + px;
      const hv::Ray ray = view.pixelRay(px, py);
      auto depth = [&](double t)
      { return glm::dot(glm::dvec3(plane), ray.origin + t * ray.direction) + plane.w; };
      double first = depth(0.0);
      double last = depth(ray.length);
      if (mode == 2 || mode == 3)
      {
        // Anywhere between the near and the far plane; inconsistent, infinite or at the planes
        // now and then.
        if (r.chance(0.3))
        {
          continue;
        }
        const double u = r.uniform();
        const double v = r.uniform(u, 1.0);
        const double near = first;
        first = near + u * (last - near);
        last = near + v * (last - near);
        if (r.chance(0.05))
        {
          std::swap(first, last);
        }
        if (r.chance(0.05))
        {
          first = r.chance(0.5) ? near : -static_cast<double>(infinity);
        }
        if (r.chance(0.05))
        {
          last = r.chance(0.5) ? depth(ray.length) : static_cast<double>(infinity);
        }
      }
      else if (mode >= 4)
      {
        // Where the box is entered and left, shrunk inwards now and then (lossy, but valid): the
        // depths a pass 1 would give, roughly.
        const glm::dvec3 origin(worldToIndex * glm::dvec4(ray.origin, 1.0));
        const glm::dvec3 direction = glm::dmat3(worldToIndex) * ray.direction;
        double t0 = 0.0;
        double t1 = 0.0;
        if (!hv::clipSegmentToBox(
              origin, direction, glm::dvec3(0.0), boxMax, 0.0, ray.length, t0, t1))
        {
          continue;
        }
        const double inset = shrink * (t1 - t0);
        first = depth(t0 + inset);
        last = depth(t1 - inset);
      }
      c.firstHit[p] = static_cast<float>(first);
      c.lastHit[p] = static_cast<float>(last);
    }
  }
  c.frame.usePassOneBounds = true;
  c.frame.bounds.firstHitEyeDepth = c.firstHit.data();
  c.frame.bounds.lastHitEyeDepth = c.lastHit.data();
  c.frame.bounds.eyeDepthPlane = plane;
  c.frame.bounds.stackAxis = r.integer(-1, 2); // -1: brick faces
  c.frame.bounds.faceMargin = 0.25 * r.integer(0, 4);
  c.frame.bounds.halfSlabThickness = 0.5 * r.integer(1, 8);
  log << " axis " << c.frame.bounds.stackAxis << " half slab " << c.frame.bounds.halfSlabThickness
      << " face margin " << c.frame.bounds.faceMargin;
}

/// The scalar range and the transfer table. The range is the finite range of the data, as the
/// mapper's is; now and then any range, narrower, wider or empty; unless --no-infinite-ranges, with
/// infinite voxels now and then the range VTK's GetRange gives (NaN skipped, infinities kept).
/// The table is sampled from the functions as the mapper samples VTK's.
void makeTable(Random& r, const Options& options, Case& c, std::ostream& log)
{
  c.low = c.volume.finiteLow;
  c.high = c.volume.finiteHigh;
  const double span = c.high - c.low;
  // Every draw is made whatever the options, so that they change nothing else.
  const bool infinite = c.volume.anyInfinite && r.chance(0.3) && options.infiniteRanges;
  const bool random = r.chance(0.08);
  const double shift = r.uniform(-0.5, 0.5);
  const bool empty = r.chance(0.2);
  const double width = r.logUniform(1e-3, 2.0);
  if (infinite)
  {
    for (double v : c.volume.values)
    {
      if (!std::isnan(v))
      {
        c.low = std::min(c.low, v);
        c.high = std::max(c.high, v);
      }
    }
    log << ", range with infinities";
  }
  else if (random)
  {
    const double base = span > 0.0 ? span : std::max(std::abs(c.low), 1.0);
    c.low += base * shift;
    c.high = empty ? c.low : c.low + base * width;
    log << ", random range";
  }
  log << ", range [" << c.low << ", " << c.high << "]";

  makeFunctions(r, c.low, c.high, c.functions);
  const int sizeKind = r.integer(0, 99);
  const int randomSize = r.integer(2, 4096);
  c.tableSize = sizeKind < 50 ? 4096 : (sizeKind < 99 || !options.tinyTables ? randomSize : 1);
  c.rgbTable.resize(3 * static_cast<std::size_t>(c.tableSize));
  c.alphaTable.resize(c.tableSize);
  for (int i = 0; i < c.tableSize; ++i)
  {
    const double t = c.tableSize > 1 ? static_cast<double>(i) / (c.tableSize - 1) : 0.0;
    const double v = c.low + t * (c.high - c.low);
    const bool lowerHalf = 2 * i < c.tableSize;
    for (int channel = 0; channel < 3; ++channel)
    {
      c.rgbTable[3 * i + channel] =
        static_cast<float>(evaluateAt(c.functions[channel], v, lowerHalf));
    }
    c.alphaTable[i] = static_cast<float>(evaluateAt(c.functions[3], v, lowerHalf));
  }
  // Now and then entries of a broken function: outside [0, 1], which build() clamps, or NaN,
  // opacities (transparent, says build()) or colours.
  const int broken = r.integer(0, 99);
  const int entries = r.integer(1, 8);
  for (int e = 0; e < entries && broken < 5; ++e)
  {
    const int i = r.integer(0, c.tableSize - 1);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    if (broken < 3)
    {
      c.alphaTable[i] = static_cast<float>(r.uniform(-1.0, 2.0));
      c.rgbTable[3 * i + r.integer(0, 2)] = static_cast<float>(r.uniform(-1.0, 2.0));
    }
    else if (broken == 3)
    {
      c.alphaTable[i] = nan;
    }
    else if (options.nanColors)
    {
      c.rgbTable[3 * i + r.integer(0, 2)] = nan;
    }
  }
  const char* brokenKinds[] = { "out of [0, 1]", "out of [0, 1]", "out of [0, 1]", "NaN opacity",
    "NaN colour" };
  if (broken < 4 || (broken == 4 && options.nanColors))
  {
    log << ", broken table entries (" << brokenKinds[broken] << ")";
  }
  c.frame.table = &c.table; // built by checkRayCaster, once the case is named
}

/// The step, in voxels of the smallest spacing; now and then one so small that only a bound on
/// the samples per ray keeps the frame finite (a window of at most 2x2 pixels then). Elsewhere
/// fewer pixels (then a longer step) where the nominal work is beyond the budget.
void makeStep(Random& r, const Options& options, int width, int height, Case& c, std::ostream& log)
{
  const bool tinyDrawn = r.chance(0.02);
  const double tinyVoxels = r.logUniform(1e-12, 1e-5);
  const bool tiny = tinyDrawn && options.tinySteps;
  double voxels = r.logUniform(1.0 / 64.0, 4.0);
  if (tiny)
  {
    voxels = tinyVoxels;
    width = std::min(width, 2);
    height = std::min(height, 2);
  }
  else
  {
    const double perRay = c.box.diagonal / (voxels * c.box.minSpacing) + 2.0;
    const double excess = static_cast<double>(width) * height * perRay / RayCastBudget;
    if (excess > 1.0)
    {
      const double shrink = 1.0 / std::sqrt(excess);
      width = std::max(1, static_cast<int>(width * shrink));
      height = std::max(1, static_cast<int>(height * shrink));
      const double left = static_cast<double>(width) * height * perRay / RayCastBudget;
      if (left > 1.0)
      {
        voxels *= left;
      }
    }
  }
  c.frame.width = width;
  c.frame.height = height;
  c.frame.sampleDistance = voxels * c.box.minSpacing;
  log << "\n  window " << width << "x" << height << ", step " << voxels << " voxel ("
      << c.frame.sampleDistance << ")" << (tiny ? " (tiny)" : "");
}

/// Shading, termination, refinement, threads, and the iso-surfaces (a quarter of the cases).
void makeSettings(Random& r, Case& c, std::ostream& log)
{
  c.unitDistance = c.box.minSpacing * r.logUniform(0.05, 20.0);
  log << ", unit distance " << c.unitDistance << ", table of " << c.tableSize << ", "
      << c.functions[3].x.size() << " nodes";
  c.frame.shading.enabled = r.chance(0.5);
  if (c.frame.shading.enabled && r.chance(0.7))
  {
    c.frame.shading.ambient = static_cast<float>(r.uniform());
    c.frame.shading.diffuse = static_cast<float>(r.uniform());
    c.frame.shading.specular = static_cast<float>(r.chance(0.2) ? 0.0 : r.uniform());
    c.frame.shading.specularPower = static_cast<float>(r.logUniform(1.0, 128.0));
  }
  const int termination = r.integer(0, 9);
  c.frame.earlyTerminationOpacity =
    termination < 5 ? 0.95f : (termination < 7 ? 1.0f : static_cast<float>(r.uniform(0.05, 1.0)));
  const int refinement = r.integer(0, 9);
  c.frame.refinementThreshold = refinement < 2
    ? 0.0f
    : (refinement < 6 ? 1.0f / 16.0f : static_cast<float>(r.logUniform(1e-3, 1.0)));
  const int gradient = r.integer(0, 9);
  const double range = c.volume.finiteHigh - c.volume.finiteLow;
  c.frame.minimumGradient =
    gradient < 2 ? 0.0f : (gradient < 6 ? 1e-6f : static_cast<float>(1e-6 * range));
  c.frame.threads = r.integer(1, 4);
  // The renderer's lights (0 to 3 of every kind, any colour, hostile cones and attenuations) in a
  // third of the shaded cases; gradient opacity (a random ramp, sometimes a constant) in a third
  // of all.
  c.useLights = c.frame.shading.enabled && r.chance(0.35);
  if (c.useLights)
  {
    c.lighting.lights.clear();
    const int count = r.integer(0, 3);
    for (int i = 0; i < count; ++i)
    {
      hv::Light light;
      light.kind = static_cast<hv::Light::Kind>(r.integer(0, 2));
      light.toLight = glm::vec3(r.direction());
      light.position = glm::vec3(c.box.diagonal * r.uniform(-2.0, 2.0) * r.direction());
      light.axis = glm::vec3(r.direction());
      light.diffuse = glm::vec3(r.uniform(), r.uniform(), r.uniform()) * float(r.uniform(0.0, 2.0));
      light.specular = r.chance(0.5) ? light.diffuse : glm::vec3(r.uniform());
      light.attenuation = r.chance(0.5)
        ? glm::vec3(1.0f, 0.0f, 0.0f)
        : glm::vec3(r.uniform(), r.uniform() / c.box.diagonal, r.chance(0.5) ? 0.0 : r.uniform());
      light.coneCos = r.chance(0.5) ? -1.0f : static_cast<float>(std::cos(r.uniform(0.0, 1.6)));
      light.exponent = static_cast<float>(r.uniform(0.0, 8.0));
      c.lighting.lights.push_back(light);
    }
  }
  c.gradientOpacity = hv::SampledFunction();
  if (r.chance(0.33))
  {
    const double range = std::max(c.volume.finiteHigh - c.volume.finiteLow, 1e-30);
    const double scale = range / c.box.minSpacing; // |grad f| of the order of the range per voxel
    const float a = static_cast<float>(scale * r.logUniform(1e-3, 1.0));
    const float b = static_cast<float>(a * r.uniform(1.0, 4.0));
    const float lo = static_cast<float>(r.uniform());
    const float hi = static_cast<float>(r.uniform());
    c.gradientOpacity.low = a;
    c.gradientOpacity.high = b;
    c.gradientOpacity.values = { lo, hi };
    c.gradientOpacity.below = lo;
    c.gradientOpacity.above = r.chance(0.8) ? hi : 0.0f;
  }
  log << ", " << (c.useLights ? static_cast<int>(c.lighting.lights.size()) : -1)
      << " lights (-1: headlight), gradient opacity "
      << (c.gradientOpacity.empty() ? "none" : "ramp");
  log << "\n  shading " << (c.frame.shading.enabled ? "on" : "off") << ", termination "
      << c.frame.earlyTerminationOpacity << ", refinement " << c.frame.refinementThreshold
      << ", minimum gradient " << c.frame.minimumGradient << ", threads " << c.frame.threads;
  c.wantHitDistance = r.chance(0.5);
  c.otherThreads = r.chance(0.25) ? r.integer(1, 4) : 0;

  if (r.chance(0.25))
  {
    // An intensity blend mode, with an average range around, inside, beside or across the data
    // (now and then empty or unbounded).
    c.frame.blendMode = static_cast<hv::BlendMode>(r.integer(1, 4));
    const double lo = c.volume.finiteLow;
    const double hi = c.volume.finiteHigh;
    double a = lo + (hi - lo) * r.uniform(-0.2, 1.2);
    double b = lo + (hi - lo) * r.uniform(-0.2, 1.2);
    if (!r.chance(0.1) && a > b)
    {
      std::swap(a, b);
    }
    if (r.chance(0.1))
    {
      a = -std::numeric_limits<double>::max();
      b = std::numeric_limits<double>::max();
    }
    c.averageRange[0] = a;
    c.averageRange[1] = b;
    c.referenceFrame.blendMode = c.frame.blendMode;
    c.referenceFrame.averageRange[0] = a;
    c.referenceFrame.averageRange[1] = b;
    log << ", blend mode " << static_cast<int>(c.frame.blendMode) << ", average range [" << a
        << ", " << b << "]";
    return;
  }
  if (!r.chance(0.25))
  {
    log << ", composite";
    return;
  }
  const int count = r.integer(1, 4);
  for (int i = 0; i < count; ++i)
  {
    const int kind = r.integer(0, 9);
    const std::size_t voxel =
      static_cast<std::size_t>(r.next() % static_cast<std::uint64_t>(c.volume.values.size()));
    const double lo = c.volume.finiteLow;
    const double hi = c.volume.finiteHigh;
    double value = lo + (hi - lo) * r.uniform(-0.1, 1.1);
    if (kind < 3 && std::isfinite(c.volume.values[voxel]))
    {
      value = c.volume.values[voxel]; // exactly a voxel's value
    }
    else if (kind < 5)
    {
      value = r.chance(0.5) ? lo : hi;
    }
    c.isoValues.push_back(value);
    c.isoColors.emplace_back(r.uniform(), r.uniform(), r.uniform());
  }
  c.frame.isoValues = c.isoValues.data();
  c.frame.isoColors = c.isoColors.data();
  c.frame.isoCount = count;
  log << ", iso-surfaces at";
  for (double v : c.isoValues)
  {
    log << " " << v;
  }
}

/// Pass-1 bounds (half the cases) and the depth of opaque geometry (a third).
void makeScene(Random& r, Case& c, std::ostream& log)
{
  log << "\n  ";
  if (r.chance(0.5))
  {
    makeBounds(r, c, log);
  }
  else
  {
    log << "no bounds";
  }
  if (r.chance(0.3))
  {
    const int mode = r.integer(0, 3);
    const float constant = static_cast<float>(r.uniform());
    c.sceneDepth.resize(static_cast<std::size_t>(c.frame.width) * c.frame.height);
    for (float& d : c.sceneDepth)
    {
      d = mode == 0 ? 1.0f
                    : (mode == 1 ? 0.0f : (mode == 2 ? constant : static_cast<float>(r.uniform())));
    }
    c.frame.sceneDepth = c.sceneDepth.data();
    const char* modes[] = { "1 (none)", "0", "constant", "random" };
    log << ", scene depth " << modes[mode];
  }
  // Cropping and clipping planes (three cases in ten): random planes through and around the
  // volume, random region flags, 0 to 3 clipping planes through random points near it.
  if (r.chance(0.3))
  {
    hv::KeptRegion& kept = c.frame.kept;
    kept.cropping = r.chance(0.6);
    if (kept.cropping)
    {
      // Cropping coordinates: index space, or world (the planes then oblique in index space).
      const bool world = r.chance(0.3);
      kept.indexToCropping = world ? c.frame.indexToWorld : glm::dmat4(1.0);
      const glm::dvec3 extent(c.frame.volume.dims - 1);
      for (int a = 0; a < 3; ++a)
      {
        const double scale = world ? c.box.diagonal : extent[a];
        const double centre = world ? c.box.centre[a] : 0.5 * extent[a];
        kept.croppingPlanes[2 * a] = centre + scale * r.uniform(-0.7, 0.5);
        kept.croppingPlanes[2 * a + 1] = centre + scale * r.uniform(-0.5, 0.7); // may be < min
      }
      const std::uint32_t presets[] = { 0x0002000u, 0x2ebfebau, 0x5140145u, 0x0417410u,
        0x7be8befu, 0x7ffffffu, 0u };
      kept.croppingFlags =
        r.chance(0.5) ? presets[r.integer(0, 6)] : static_cast<std::uint32_t>(r.next() & 0x7ffffff);
    }
    const int planes = r.integer(0, 3);
    for (int i = 0; i < planes; ++i)
    {
      const glm::dvec3 normal = r.direction();
      const glm::dvec3 through = c.box.centre + 0.5 * c.box.diagonal * r.uniform() * r.direction();
      kept.clippingPlanes.emplace_back(normal, -glm::dot(normal, through));
    }
    log << ", cropping " << (kept.cropping ? "on" : "off") << " flags 0x" << std::hex
        << kept.croppingFlags << std::dec << ", " << planes << " clipping planes";
  }
}

/// The reference (two cases in five): a smaller window over the same view, its step within its
/// own budget.
void makeReference(Random& r, Case& c, std::ostream& log)
{
  c.reference = r.chance(0.4);
  if (!c.reference)
  {
    return;
  }
  hv::ReferenceFrame& f = c.referenceFrame;
  f.volume = c.frame.volume;
  f.indexToWorld = c.frame.indexToWorld;
  f.worldToNdc = c.frame.worldToNdc;
  f.width = std::min(c.frame.width, r.integer(1, 12));
  f.height = std::min(c.frame.height, r.integer(1, 12));
  f.red = c.functions[0];
  f.green = c.functions[1];
  f.blue = c.functions[2];
  f.opacity = c.functions[3];
  f.unitDistance = c.unitDistance;
  f.shading.enabled = c.frame.shading.enabled;
  f.shading.ambient = c.frame.shading.ambient;
  f.shading.diffuse = c.frame.shading.diffuse;
  f.shading.specular = c.frame.shading.specular;
  f.shading.specularPower = c.frame.shading.specularPower;
  if (c.useLights)
  {
    f.lighting = hv::BasicLighting<double>(c.lighting);
  }
  if (!c.gradientOpacity.empty())
  {
    const hv::SampledFunction& g = c.gradientOpacity;
    f.useGradientOpacity = true;
    f.gradientOpacity.x = { g.low, g.high };
    f.gradientOpacity.y = { g.values.front(), g.values.back() };
    f.gradientOpacity.clamp = g.above == g.values.back();
  }
  f.scalarRange[0] = c.low;
  f.scalarRange[1] = c.high;
  f.background = glm::dvec3(r.uniform(), r.uniform(), r.uniform());
  f.stepFraction = r.logUniform(1.0 / 16.0, 1.0);
  const double perRay = c.box.diagonal / (f.stepFraction * c.box.minSpacing) + 2.0;
  const double excess = static_cast<double>(f.width) * f.height * perRay / ReferenceBudget;
  if (excess > 1.0)
  {
    f.stepFraction *= excess;
  }
  f.threads = r.integer(1, 4);
  f.sceneDepth = nullptr;
  f.kept = c.frame.kept;
  log << "\n  reference " << f.width << "x" << f.height << " step fraction " << f.stepFraction
      << ", background (" << f.background.r << ", " << f.background.g << ", " << f.background.b
      << ")";
}

void makeCase(std::uint64_t seed, long long iteration, const Options& options, Case& c)
{
  // One stream per part of the case, so that an option that leaves a part out (--no-nonfinite,
  // --no-tiny-steps, --no-tiny-tables) leaves the rest of the case as it was.
  const std::uint64_t caseSeed =
    mix(seed) ^ mix(static_cast<std::uint64_t>(iteration) + 0x632be59bd9b4e019ULL);
  auto stream = [caseSeed](std::uint64_t part) { return Random(mix(caseSeed + part)); };
  std::ostringstream log;
  log.precision(4);
  c.seed = seed;
  c.iteration = iteration;
  log << "iteration " << iteration << " of seed " << seed << " (--seed " << seed << " --first "
      << iteration << " --iterations 1):\n  volume ";
  Random volumeRandom = stream(1);
  Random specialRandom = stream(2);
  c.volume = makeVolume(volumeRandom, specialRandom, options, log);
  c.frame.volume = c.volume.view();
  Random tableRandom = stream(3);
  makeTable(tableRandom, options, c, log);

  Random geometryRandom = stream(4);
  c.frame.indexToWorld = makeIndexToWorld(geometryRandom, log << "\n  index to world: ");
  c.box = worldBox(c.frame.indexToWorld, c.volume.dims);
  const int width = geometryRandom.integer(1, 48);
  const int height = geometryRandom.integer(1, 48);
  const double aspect = geometryRandom.chance(0.9) ? static_cast<double>(width) / height
                                                   : geometryRandom.logUniform(0.1, 10.0);
  c.frame.worldToNdc = makeWorldToNdc(geometryRandom, c.frame.indexToWorld, c.volume.dims, c.box,
    aspect, c.view, log << "\n  camera: ");
  Random stepRandom = stream(5);
  makeStep(stepRandom, options, width, height, c, log);
  Random settingsRandom = stream(6);
  makeSettings(settingsRandom, c, log);
  Random sceneRandom = stream(7);
  makeScene(sceneRandom, c, log);
  Random referenceRandom = stream(8);
  makeReference(referenceRandom, c, log);

  Random brickRandom = stream(9);
  c.brickSize = brickRandom.integer(1, 8);
  c.brickThreads = brickRandom.integer(1, 4);
  c.leap = brickRandom.chance(0.8);
  c.fineBricks = brickRandom.integer(1, 4);
  c.occupancy = brickRandom.chance(0.5);
  log << "\n  bricks of " << c.brickSize << " in " << c.brickSize * c.fineBricks
      << (c.leap ? ", leaping" : "") << (c.leap && c.occupancy ? " with occupancy masks" : "");
  if (c.otherThreads > 0)
  {
    log << ", again with " << c.otherThreads << " threads";
  }
  log << "\n";
  c.description = log.str();
}

//------------------------------------------------------------------------------
/// Failures of one case: counted, the first few described.
class Failures
{
public:
  void add(const std::string& message)
  {
    if (this->Messages.size() < 8)
    {
      this->Messages.push_back(message);
    }
    ++this->Count;
  }
  int count() const { return this->Count; }
  const std::vector<std::string>& messages() const { return this->Messages; }

private:
  std::vector<std::string> Messages;
  int Count = 0;
};

std::string pixelName(const char* what, int px, int py, const float* v, int channels)
{
  std::ostringstream s;
  s.precision(9);
  s << what << " pixel (" << px << ", " << py << ") = (";
  for (int c = 0; c < channels; ++c)
  {
    s << (c ? ", " : "") << v[c];
  }
  s << ")";
  return s.str();
}

/// What the run covered, for its summary: a run whose rays all miss tests little.
struct Coverage
{
  long long pixels = 0;
  long long visiblePixels = 0; ///< alpha > 0
  long long raysCast = 0;
  long long samples = 0;
  long long referencePixels = 0;
};
Coverage Covered;

/// Premultiplied RGBA: finite, alpha in [0, 1], colour in [0, alpha] (within rounding).
void checkImage(const hv::RayCastFrame& frame, const std::vector<float>& rgba,
  const std::vector<float>& hitDistance, Failures& failures)
{
  constexpr float tolerance = 1e-4f;
  const hv::ViewGeometry view(frame.worldToNdc, frame.width, frame.height);
  for (int py = 0; py < frame.height; ++py)
  {
    for (int px = 0; px < frame.width; ++px)
    {
      const std::size_t p = static_cast<std::size_t>(py) * frame.width + px;
      const float* v = &rgba[4 * p];
      bool good = std::isfinite(v[3]) && v[3] >= 0.0f && v[3] <= 1.0f;
      for (int c = 0; c < 3; ++c)
      {
        good = good && std::isfinite(v[c]) && v[c] >= 0.0f && v[c] <= 1.0f + tolerance &&
          v[c] <= v[3] + tolerance;
      }
      Covered.visiblePixels += v[3] > 0.0f ? 1 : 0;
      if (!good)
      {
        failures.add(pixelName("castRays", px, py, v, 4) +
          ": not finite, alpha outside [0, 1] or colour outside [0, min(1, alpha)]");
      }
      if (!hitDistance.empty())
      {
        // On the ray: from its start on the near plane to the far plane (within a step).
        const float d = hitDistance[p];
        const double length = view.pixelRay(px, py).length;
        if (!std::isfinite(d) ||
          !(d == -1.0f || (d >= 0.0f && d <= length * (1.0 + 1e-6) + frame.sampleDistance)))
        {
          failures.add(pixelName("castRays firstHitDistance", px, py, &d, 1) +
            ": neither -1 nor a distance along the ray, whose length is " + std::to_string(length));
        }
      }
    }
  }
}

hv::RayCastStatistics cast(const Case& c, int threads, bool bounds, std::vector<float>& rgba,
  std::vector<float>& hitDistance, Watchdog& watchdog, double& seconds, bool leap = true)
{
  hv::RayCastFrame frame = c.frame;
  frame.threads = threads;
  frame.usePassOneBounds = frame.usePassOneBounds && bounds;
  if (!leap)
  {
    frame.bricks = nullptr;
    frame.rangeVisible = nullptr;
    frame.fineOccupancy = nullptr;
  }
  const std::size_t pixels = static_cast<std::size_t>(frame.width) * frame.height;
  // NaN everywhere first: a pixel that castRays forgets to write fails the finite check.
  rgba.assign(4 * pixels, std::numeric_limits<float>::quiet_NaN());
  hitDistance.assign(c.wantHitDistance ? pixels : 0, std::numeric_limits<float>::quiet_NaN());
  frame.firstHitDistance = c.wantHitDistance ? hitDistance.data() : nullptr;
  watchdog.begin("castRays");
  const hv::RayCastStatistics stats = hv::castRays(frame, rgba.data());
  seconds = std::max(seconds, watchdog.end());
  return stats;
}

bool sameBits(const std::vector<float>& a, const std::vector<float>& b)
{
  return a.size() == b.size() &&
    (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0);
}

bool sameStatistics(const hv::RayCastStatistics& a, const hv::RayCastStatistics& b)
{
  return a.raysCast == b.raysCast && a.samples == b.samples && a.cellsVisited == b.cellsVisited &&
    a.oracleSamples == b.oracleSamples;
}

void checkRayCaster(Case& c, Watchdog& watchdog, Failures& failures, double& seconds)
{
  watchdog.begin("TransferTable::build");
  c.table.build(c.rgbTable.data(), c.alphaTable.data(), c.tableSize, c.low, c.high,
    c.frame.sampleDistance, c.unitDistance);
  c.intensity.build(c.rgbTable.data(), c.alphaTable.data(), c.tableSize, c.low, c.high,
    c.unitDistance, c.averageRange[0], c.averageRange[1]);
  c.frame.intensity = &c.intensity;
  seconds = std::max(seconds, watchdog.end());
  c.frame.unitDistance = c.unitDistance;
  c.frame.lighting = c.useLights ? &c.lighting : nullptr;
  c.frame.gradientOpacity = c.gradientOpacity.empty() ? nullptr : &c.gradientOpacity;
  // Empty-space leaping over a brick grid classified by this table, in most cases.
  hv::BrickGrid grid;
  std::vector<std::uint8_t> visible;
  hv::FineOccupancy occupancy;
  if (c.leap)
  {
    watchdog.begin("brickVisibility");
    grid = hv::computeBrickGrid(c.frame.volume, hv::ValueBins(c.volume.finiteLow, c.volume.finiteHigh),
      c.brickSize * c.fineBricks, c.brickSize, c.brickThreads, true);
    visible = c.frame.blendMode == hv::BlendMode::AverageIntensity
      ? hv::averageRangeVisibility(grid.bins, c.intensity)
      : hv::rangeVisibility(grid.bins, c.table);
    if (c.occupancy)
    {
      occupancy = hv::computeFineOccupancy(grid, visible, c.brickThreads);
      c.frame.fineOccupancy = occupancy.empty() ? nullptr : &occupancy;
    }
    seconds = std::max(seconds, watchdog.end());
    c.frame.bricks = &grid;
    c.frame.rangeVisible = visible.data();
  }
  std::vector<float> rgba;
  std::vector<float> hitDistance;
  const hv::RayCastStatistics stats =
    cast(c, c.frame.threads, true, rgba, hitDistance, watchdog, seconds);
  checkImage(c.frame, rgba, hitDistance, failures);
  const long long pixels = static_cast<long long>(c.frame.width) * c.frame.height;
  Covered.pixels += pixels;
  Covered.raysCast += stats.raysCast;
  Covered.samples += stats.samples;
  if (stats.raysCast < 0 || stats.raysCast > pixels || stats.samples < 0 ||
    stats.cellsVisited < 0 || stats.oracleSamples < 0 || stats.oracleSamples > stats.samples)
  {
    std::ostringstream s;
    s << "castRays statistics: " << stats.raysCast << " rays of " << pixels << " pixels, "
      << stats.samples << " samples, " << stats.oracleSamples << " oracle samples, "
      << stats.cellsVisited << " cells";
    failures.add(s.str());
  }
  if (c.otherThreads > 0)
  {
    // Pixels are independent: any thread count must give the same bits (a race would not).
    std::vector<float> again;
    std::vector<float> againHit;
    const hv::RayCastStatistics other =
      cast(c, c.otherThreads, true, again, againHit, watchdog, seconds);
    if (!sameBits(rgba, again) || !sameBits(hitDistance, againHit) || !sameStatistics(stats, other))
    {
      failures.add("castRays with " + std::to_string(c.otherThreads) + " threads differs from " +
        std::to_string(c.frame.threads) + " threads");
    }
  }
  if (c.leap)
  {
    // Leaping lands on the ray's own samples and leaps only over transparent steps: the same
    // bits as without it, for any data, table and bounds.
    std::vector<float> plain;
    std::vector<float> plainHit;
    const hv::RayCastStatistics without =
      cast(c, c.frame.threads, true, plain, plainHit, watchdog, seconds, false);
    if (!sameBits(rgba, plain) || !sameBits(hitDistance, plainHit) ||
      without.oracleSamples != stats.oracleSamples || stats.samples > without.samples)
    {
      std::size_t p = 0;
      while (
        p + 1 < rgba.size() / 4 && std::memcmp(&rgba[4 * p], &plain[4 * p], 4 * sizeof(float)) == 0)
      {
        ++p;
      }
      const int px = static_cast<int>(p % c.frame.width);
      const int py = static_cast<int>(p / c.frame.width);
      failures.add("leaping is not lossless: with it, " +
        pixelName("castRays", px, py, &rgba[4 * p], 4) + ", without " +
        pixelName("castRays", px, py, &plain[4 * p], 4) + " (samples " +
        std::to_string(stats.samples) + " vs " + std::to_string(without.samples) + ")");
    }
  }
  c.frame.bricks = nullptr;
  c.frame.rangeVisible = nullptr;
  c.frame.fineOccupancy = nullptr;
  if (c.frame.usePassOneBounds && c.boundsConservative)
  {
    std::vector<float> whole;
    std::vector<float> wholeHit;
    cast(c, c.frame.threads, false, whole, wholeHit, watchdog, seconds);
    if (!sameBits(rgba, whole) || !sameBits(hitDistance, wholeHit))
    {
      std::size_t p = 0;
      while (
        p + 1 < rgba.size() / 4 && std::memcmp(&rgba[4 * p], &whole[4 * p], 4 * sizeof(float)) == 0)
      {
        ++p;
      }
      const int px = static_cast<int>(p % c.frame.width);
      const int py = static_cast<int>(p / c.frame.width);
      failures.add("skipping is not lossless: with bounds that hold the whole box, " +
        pixelName("castRays", px, py, &rgba[4 * p], 4) + ", without " +
        pixelName("castRays", px, py, &whole[4 * p], 4));
    }
  }
}

void checkReference(const Case& c, Watchdog& watchdog, Failures& failures, double& seconds)
{
  const hv::ReferenceFrame& f = c.referenceFrame;
  std::vector<float> rgb(
    3 * static_cast<std::size_t>(f.width) * f.height, std::numeric_limits<float>::quiet_NaN());
  watchdog.begin("renderReference");
  hv::renderReference(f, rgb.data());
  seconds = std::max(seconds, watchdog.end());
  Covered.referencePixels += static_cast<long long>(f.width) * f.height;
  for (int py = 0; py < f.height; ++py)
  {
    for (int px = 0; px < f.width; ++px)
    {
      const float* v = &rgb[3 * (static_cast<std::size_t>(py) * f.width + px)];
      bool good = true;
      for (int channel = 0; channel < 3; ++channel)
      {
        good =
          good && std::isfinite(v[channel]) && v[channel] >= 0.0f && v[channel] <= 1.0f + 1e-4f;
      }
      if (!good)
      {
        failures.add(pixelName("renderReference", px, py, v, 3) + ": not finite or outside [0, 1]");
      }
    }
  }
}

/// Shape of the brick grid; every finite voxel of a brick's cells within its bins, at both
/// levels.
void checkBricks(const Case& c, Watchdog& watchdog, Failures& failures, double& seconds)
{
  const hv::ValueBins bins(c.volume.finiteLow, c.volume.finiteHigh);
  watchdog.begin("computeBrickGrid");
  const hv::BrickGrid grid = hv::computeBrickGrid(
    c.frame.volume, bins, c.brickSize * c.fineBricks, c.brickSize, c.brickThreads, true);
  seconds = std::max(seconds, watchdog.end());
  const glm::ivec3 dims = c.volume.dims;
  // The cell level: every finite corner of a cell within its decoded bins.
  if (glm::all(glm::greaterThanEqual(dims, glm::ivec3(2))))
  {
    const glm::ivec3 cells = dims - 1;
    if (grid.cells.size() != static_cast<std::size_t>(cells.x) * cells.y * cells.z)
    {
      failures.add("computeBrickGrid: " + std::to_string(grid.cells.size()) + " cell codes for " +
        std::to_string(cells.x) + "x" + std::to_string(cells.y) + "x" + std::to_string(cells.z) +
        " cells");
      return;
    }
    for (int k = 0; k < cells.z; ++k)
      for (int j = 0; j < cells.y; ++j)
        for (int i = 0; i < cells.x; ++i)
        {
          std::uint8_t range[2];
          grid.cellRange(glm::ivec3(i, j, k), range);
          for (int corner = 0; corner < 8; ++corner)
          {
            const double v = c.volume.at(i + (corner & 1), j + (corner >> 1 & 1), k + (corner >> 2));
            if (!std::isfinite(v))
            {
              continue;
            }
            const int bin = bins.bin(static_cast<float>(v));
            if (bin < range[0] || bin > range[1])
            {
              std::ostringstream s;
              s.precision(9);
              s << "computeBrickGrid: corner " << corner << " = " << v << " of cell (" << i << ", "
                << j << ", " << k << ") in bin " << bin << " outside its cell bins ["
                << int(range[0]) << ", " << int(range[1]) << "]";
              failures.add(s.str());
              return;
            }
          }
        }
  }
  for (const hv::BrickLevel* level : { &grid.fine, &grid.coarse })
  {
    const int b = level->size;
    const glm::ivec3 expected = (dims - 1 + b - 1) / b;
    const std::size_t count = static_cast<std::size_t>(expected.x) * expected.y * expected.z;
    if (level->bricks != expected || level->count() != count)
    {
      failures.add("computeBrickGrid: brick grid " + std::to_string(level->bricks.x) + "x" +
        std::to_string(level->bricks.y) + "x" + std::to_string(level->bricks.z) + " of size " +
        std::to_string(b) + " with " + std::to_string(level->count()) + " bricks, expected " +
        std::to_string(expected.x) + "x" + std::to_string(expected.y) + "x" +
        std::to_string(expected.z));
      return;
    }
    for (int bk = 0; bk < expected.z; ++bk)
    {
      for (int bj = 0; bj < expected.y; ++bj)
      {
        for (int bi = 0; bi < expected.x; ++bi)
        {
          const std::uint8_t* range = &level->ranges[2 * level->index({ bi, bj, bk })];
          for (int k = bk * b; k <= std::min((bk + 1) * b, dims.z - 1); ++k)
          {
            for (int j = bj * b; j <= std::min((bj + 1) * b, dims.y - 1); ++j)
            {
              for (int i = bi * b; i <= std::min((bi + 1) * b, dims.x - 1); ++i)
              {
                const double v = c.volume.at(i, j, k);
                if (!std::isfinite(v))
                {
                  continue;
                }
                const int bin = bins.bin(static_cast<float>(v));
                if (bin < range[0] || bin > range[1])
                {
                  std::ostringstream s;
                  s.precision(9);
                  s << "computeBrickGrid: voxel (" << i << ", " << j << ", " << k << ") = " << v
                    << " in bin " << bin << " outside brick (" << bi << ", " << bj << ", " << bk
                    << ") of size " << b << ": bins [" << int(range[0]) << ", " << int(range[1])
                    << "]";
                  failures.add(s.str());
                  return;
                }
              }
            }
          }
        }
      }
    }
  }
}

//------------------------------------------------------------------------------
void usage(const char* program)
{
  std::printf(
    "usage: %s [--seed S] [--iterations N] [--first I] [--time-limit SECONDS]\n"
    "          [--frame-timeout SECONDS] [--no-nonfinite] [--no-tiny-steps] [--no-tiny-tables]\n"
    "          [--no-infinite-ranges] [--no-nan-colours] [--verbose]\n"
    "Fuzzes hv::castRays, hv::renderReference and hv::computeBrickRanges with random cases.\n"
    "  --seed S            seed of the run (default 1)\n"
    "  --iterations N      number of cases (default 1000)\n"
    "  --first I           index of the first case (default 0): case I of seed S is the same\n"
    "                      whatever ran before it\n"
    "  --time-limit T      start no case after T seconds (default 0: no limit)\n"
    "  --frame-timeout T   a call longer than T seconds fails the run (default 5)\n"
    "  --no-nonfinite      no NaN or infinite voxels\n"
    "  --no-tiny-steps     no steps below 1/64 voxel\n"
    "  --no-tiny-tables    no transfer tables of one entry\n"
    "  --no-infinite-ranges  no table ranges with infinite ends (VTK's GetRange of data with\n"
    "                      infinite voxels)\n"
    "  --no-nan-colours    no NaN among the transfer table's colours\n"
    "  --verbose           describe every case\n",
    program);
}

bool parse(int argc, char* argv[], Options& options)
{
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    const bool hasValue = i + 1 < argc;
    char* end = nullptr;
    if (arg == "--seed" && hasValue)
    {
      options.seed = std::strtoull(argv[++i], &end, 10);
    }
    else if (arg == "--iterations" && hasValue)
    {
      options.iterations = std::strtoll(argv[++i], &end, 10);
    }
    else if (arg == "--first" && hasValue)
    {
      options.first = std::strtoll(argv[++i], &end, 10);
    }
    else if (arg == "--time-limit" && hasValue)
    {
      options.timeLimit = std::strtod(argv[++i], &end);
    }
    else if (arg == "--frame-timeout" && hasValue)
    {
      options.frameTimeout = std::strtod(argv[++i], &end);
    }
    else if (arg == "--no-nonfinite")
    {
      options.nonFinite = false;
    }
    else if (arg == "--no-tiny-steps")
    {
      options.tinySteps = false;
    }
    else if (arg == "--no-tiny-tables")
    {
      options.tinyTables = false;
    }
    else if (arg == "--no-infinite-ranges")
    {
      options.infiniteRanges = false;
    }
    else if (arg == "--no-nan-colours")
    {
      options.nanColors = false;
    }
    else if (arg == "--verbose")
    {
      options.verbose = true;
    }
    else
    {
      return false;
    }
    if (end && *end != '\0')
    {
      return false;
    }
  }
  return options.iterations >= 0 && options.first >= 0 && options.frameTimeout > 0.0;
}
}

int main(int argc, char* argv[])
{
  Options options;
  if (argc == 2 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0))
  {
    usage(argv[0]);
    return 0;
  }
  if (!parse(argc, argv, options))
  {
    usage(argv[0]);
    return 2;
  }
  installCrashHandlers();
  Watchdog watchdog(options.frameTimeout);
  const Clock::time_point start = Clock::now();
  long long cases = 0;
  long long failedCases = 0;
  long long failures = 0;
  double slowest = 0.0;
  long long slowestCase = -1;
  for (long long iteration = options.first; iteration < options.first + options.iterations;
       ++iteration)
  {
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    if (options.timeLimit > 0.0 && elapsed >= options.timeLimit)
    {
      break;
    }
    Case c;
    watchdog.begin("making the case");
    makeCase(options.seed, iteration, options, c);
    watchdog.end();
    std::snprintf(CaseHeader, sizeof(CaseHeader), "%s", c.description.c_str());
    if (options.verbose)
    {
      std::printf("%s", c.description.c_str());
      std::fflush(stdout);
    }
    Failures caseFailures;
    double seconds = 0.0;
    checkRayCaster(c, watchdog, caseFailures, seconds);
    if (c.reference)
    {
      checkReference(c, watchdog, caseFailures, seconds);
    }
    checkBricks(c, watchdog, caseFailures, seconds);
    ++cases;
    if (seconds > slowest)
    {
      slowest = seconds;
      slowestCase = iteration;
    }
    if (caseFailures.count() > 0)
    {
      ++failedCases;
      failures += caseFailures.count();
      if (failedCases <= 20)
      {
        std::printf("FAIL: %d failure(s) in %s", caseFailures.count(), c.description.c_str());
        for (const std::string& message : caseFailures.messages())
        {
          std::printf("    %s\n", message.c_str());
        }
        std::fflush(stdout);
      }
    }
  }
  const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  std::printf("hvFuzzRayCaster: %lld pixels cast (%lld rays, %lld samples, %lld pixels not "
              "transparent), %lld reference pixels\n",
    Covered.pixels, Covered.raysCast, Covered.samples, Covered.visiblePixels,
    Covered.referencePixels);
  std::printf("hvFuzzRayCaster: seed %llu, %lld case(s) from %lld in %.1f s (slowest call %.3f s, "
              "case %lld): %lld failure(s) in %lld case(s)\n",
    static_cast<unsigned long long>(options.seed), cases, options.first, elapsed, slowest,
    slowestCase, failures, failedCases);
  return failedCases > 0 ? 1 : 0;
}
