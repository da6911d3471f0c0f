// SPDX-License-Identifier: GPL-2.0-or-later
#include <p2pvs/sim/D435.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "ClearOutside.h"
#include "VectorClones.h"

namespace p2pvs
{

namespace
{
CameraModel cameraOf(const d435::Intrinsics &k)
{
  return {k.width, k.height, vpCameraParameters(k.fx, k.fy, k.cx, k.cy)};
}
} // namespace

CameraModel d435Camera(D435Mode mode)
{
  switch (mode) {
  case D435Mode::Depth848x480:
    return cameraOf(d435::kDepth848x480);
  case D435Mode::Depth640x480:
    return cameraOf(d435::kDepth640x480);
  case D435Mode::Depth1280x720:
    return cameraOf(d435::kDepth1280x720);
  }
  return cameraOf(d435::kDepth848x480);
}

namespace
{

// A table of standard normal quantiles indexed by 16 random bits: a per-pixel Gaussian in a nanosecond, the same
// on every platform (std::normal_distribution is not), and a load where a generator would be a chain of branches. Tails
// are cut at about 4.3 sigma, variance 0.9998.
struct NormalTable {
  static constexpr unsigned int size = 1u << 16;
  float values[size];
  NormalTable()
  {
    for (unsigned int i = 0; i < size; ++i)
      values[i] = static_cast<float>(inverseNormal((i + 0.5) / size));
  }
  // Acklam's rational approximation, relative error below 1.2e-9.
  static double inverseNormal(double p)
  {
    static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,  -2.759285104469687e+02,
                               1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
    static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                               6.680131188771972e+01, -1.328068155288572e+01};
    static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                               -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
    static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                               3.754408661907416e+00};
    const double lo = 0.02425;
    if (p < lo) {
      const double q = std::sqrt(-2 * std::log(p));
      return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
             ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
    }
    if (p > 1 - lo)
      return -inverseNormal(1 - p);
    const double q = p - 0.5, r = q * q;
    return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
           (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
  }
};

const NormalTable &normalTable()
{
  static const NormalTable table;
  return table;
}

std::uint64_t splitmix(std::uint64_t &x)
{
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

//! What one frame's noise is drawn with: pixel i's Gaussian is table[hash(i mul ^ xor) >> 16].
struct FrameKey {
  std::uint32_t mul = 1, xr = 0;
};

FrameKey frameKey(std::uint64_t seedKey, std::uint64_t frame)
{
  std::uint64_t x = seedKey ^ (frame * 0xd1342543de82ef95ull);
  const std::uint64_t h = splitmix(x);
  return {static_cast<std::uint32_t>(h >> 32) | 1u, static_cast<std::uint32_t>(h)};
}

// A bijective 32-bit mix with full avalanche (Wellons' "lowbias32"): 32-bit lanes, so it vectorises.
inline std::uint32_t mix32(std::uint32_t x)
{
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}

//! Everything a row of the model needs, fixed for a frame.
struct RowModel {
  const float *ideal = nullptr; //!< the ideal depth, whole image
  unsigned int width = 0;       //!< of the image
  double fxB = 0;               //!< px m: disparity times depth
  double gain = 0;              //!< sigma_z / z^2 per unit Gaussian; 0 without noise
  double minRange = 0, maxRange = 0;
  double disparityStep = 0, perStep = 0; //!< px and its inverse; 0: no disparity rounding
  double perUnit = 1000.0;               //!< output units per metre
  bool leftBand = false, stereoShadow = false;
  FrameKey key;
  const float *normal = nullptr; //!< the Gaussian table
};

// The row passes below select between values instead of branching (bitwise & and |, a division on a safe
// operand), so that the compiler turns them into vector code, here for AVX2 and for the baseline SSE2.

//! Where the right imager sees pixels u0 .. u0 + n - 1 of a row: at column u - fx B / z; +inf where no surface.
P2PVS_VECTOR_CLONES void rightColumns(const float *ideal, unsigned int u0, unsigned int n, double fxB, double *uRight)
{
  const double inf = std::numeric_limits<double>::infinity();
  for (unsigned int k = 0; k < n; ++k) {
    const double zi = ideal[u0 + k];
    const double r = static_cast<int>(u0 + k) - fxB / (zi > 0 ? zi : 1.0);
    uRight[k] = zi > 0 ? r : inf;
  }
}

/*!
  The stereo shadow of four rows at once, right to left, each keeping the smallest right-image column seen so far:
  a pixel whose own right-image column is not left of it is hidden from the right imager by a nearer surface to
  its right. The running minimum makes a row serial; four rows side by side fill a vector, and the chain is one
  vector minimum a pixel of four rows.
*/
P2PVS_VECTOR_CLONES void shadowScan(const double *const uRight[4], unsigned int n, std::uint8_t *const shadowed[4])
{
  typedef double v4d __attribute__((vector_size(32)));
  const double inf = std::numeric_limits<double>::infinity();
  v4d minRight = {inf, inf, inf, inf};
  for (unsigned int k = n; k-- > 0;) {
    const v4d r = {uRight[0][k], uRight[1][k], uRight[2][k], uRight[3][k]};
    const auto hidden = r >= minRight;
    minRight = r < minRight ? r : minRight;
    for (int i = 0; i < 4; ++i)
      shadowed[i][k] = static_cast<std::uint8_t>(hidden[i] & 1);
  }
}

/*!
  What the sensor reports on columns [u0, u1) of row v: z is the depth it reads there (the ideal one, or the
  smeared one), uRight and shadowed the row's geometry, all three indexed from u0. kStepped rounds the disparity to
  m.disparityStep; it is a template argument so that the loop without it has no division more.
*/
template <bool kStepped, bool kExtra = false>
inline __attribute__((always_inline)) void
measureRowOf(const RowModel &m, unsigned int v, unsigned int u0, unsigned int u1, const float *z, const double *uRight,
             const std::uint8_t *shadowed, std::uint16_t *out, const float *extra = nullptr)
{
  const float *ideal = m.ideal + static_cast<size_t>(v) * m.width;
  std::uint16_t *o = out + static_cast<size_t>(v) * m.width + u0;
  const std::uint32_t first = v * m.width + u0;
  const double perUnit = m.perUnit;
  for (unsigned int k = 0; k < u1 - u0; ++k) {
    const double zs = z[k];
    const double gauss = m.normal[mix32((first + k) * m.key.mul ^ m.key.xr) >> 16];
    double measured = zs + m.gain * zs * zs * gauss;
    if constexpr (kExtra) // the angle term of the axial noise, in metres
      measured += extra[k] * gauss;
    if constexpr (kStepped) // the disparity fx B / z to a multiple of the subpixel step
      measured = m.fxB / (std::floor(m.fxB / measured * m.perStep + 0.5) * m.disparityStep);
    const bool hidden = (m.leftBand & (uRight[k] < -0.5)) | (m.stereoShadow & (shadowed[k] != 0));
    const bool seen = (ideal[u0 + k] > 0) & (zs > 0) & !hidden;
    const bool inRange = (measured >= m.minRange) & (measured <= m.maxRange); // false for a NaN
    const double mm = (seen & inRange) ? measured * perUnit + 0.5 : 0.0;      // measured > 0: rounds to nearest
    o[k] = static_cast<std::uint16_t>(static_cast<std::int32_t>(mm));
  }
}

P2PVS_VECTOR_CLONES void measureRow(const RowModel &m, unsigned int v, unsigned int u0, unsigned int u1, const float *z,
                                    const double *uRight, const std::uint8_t *shadowed, std::uint16_t *out)
{
  measureRowOf<false>(m, v, u0, u1, z, uRight, shadowed, out);
}

P2PVS_VECTOR_CLONES void measureRowStepped(const RowModel &m, unsigned int v, unsigned int u0, unsigned int u1,
                                           const float *z, const double *uRight, const std::uint8_t *shadowed,
                                           std::uint16_t *out)
{
  measureRowOf<true>(m, v, u0, u1, z, uRight, shadowed, out);
}

P2PVS_VECTOR_CLONES void measureRowSurface(const RowModel &m, unsigned int v, unsigned int u0, unsigned int u1,
                                           const float *z, const double *uRight, const std::uint8_t *shadowed,
                                           std::uint16_t *out, const float *extra)
{
  measureRowOf<false, true>(m, v, u0, u1, z, uRight, shadowed, out, extra);
}

P2PVS_VECTOR_CLONES void measureRowSurfaceStepped(const RowModel &m, unsigned int v, unsigned int u0, unsigned int u1,
                                                  const float *z, const double *uRight, const std::uint8_t *shadowed,
                                                  std::uint16_t *out, const float *extra)
{
  measureRowOf<true, true>(m, v, u0, u1, z, uRight, shadowed, out, extra);
}

//! The angle term of the axial RMS noise (m) at depth z (m) and incidence theta (rad), held beyond the laws' fitted
//! range at its value at kAngleLawMaxIncidence (docs/d435.md#noise-and-incidence-angle).
double angleTerm(AngleNoise law, double z, double theta)
{
  const double t = std::min(std::abs(theta), kAngleLawMaxIncidence), rest = 0.5 * M_PI - t;
  switch (law) {
  case AngleNoise::None:
    return 0.0;
  case AngleNoise::Nguyen:
    return 0.0001 / std::sqrt(z) * t * t / (rest * rest);
  case AngleNoise::Ahn:
    return 0.022 * z * std::sqrt(z) * t / (rest * rest);
  }
  return 0.0;
}

/*!
  The surface layers' per-angle quantities are tabulated over s = sqrt(1 - cos theta) in [0, 1] (theta = 2 asin(s /
  sqrt 2), nearly linear in s: bins of 0.02 deg), so that a pixel costs a square root where an arc cosine was.
  For each material: the dropout probability and dropout + wrong; for the angle law: the term's angle factor.
*/
constexpr int kTableSize = 4097;

double tableTheta(int k)
{
  return 2 * std::asin(k / double(kTableSize - 1) / std::sqrt(2.0));
}

inline int tableIndex(double c)
{
  return static_cast<int>(std::sqrt(std::max(0.0, 1.0 - c)) * (kTableSize - 1) + 0.5);
}

template <typename Tables>
void tablesForMaterials(Tables &t, const std::shared_ptr<const std::vector<Material>> &materials)
{
  if (materials == t.materialsFor)
    return;
  t.materialsFor = materials;
  const size_t n = materials ? materials->size() : 0;
  t.drop.assign(n * kTableSize, 0.0f);
  t.dropOrWrong.assign(n * kTableSize, 0.0f);
  t.active.assign(n, 0);
  for (size_t id = 0; id < n; ++id) {
    const Material &m = (*materials)[id];
    t.active[id] = m.active();
    if (!t.active[id])
      continue;
    for (int k = 0; k < kTableSize; ++k) {
      const MaterialPoint p = m.at(tableTheta(k));
      t.drop[id * kTableSize + k] = static_cast<float>(p.dropout);
      t.dropOrWrong[id * kTableSize + k] = static_cast<float>(p.dropout + p.wrong);
    }
  }
}

/*!
  The surface layers' effects on the window w (docs/d435.md#materials): out (the window, row by row) starts as
  the depth the sensor reads (z, zStride a row) and each pixel with a surface of an active material is dropped
  (0) or read too deep with its material's probabilities at the angle between its normal and the bisector of the
  directions to the left imager and the projector; extra (the window) gets the angle term of the axial noise at
  the incidence between the normal and the line of sight, when a law is set. The draws are a function of the
  frame's key and the pixel alone, another stream than the noise's and the flying pixels'.
*/
template <typename Tables>
void surfaceEffects(const IdealFrame &ideal, const CameraModel &cam, const D435Settings &s, const Tables &tables,
                    const ImageWindow &w, const float *z, std::size_t zStride, const FrameKey &key,
                    std::vector<float> &out, std::vector<float> &extra)
{
  const unsigned int W = ideal.width;
  out.resize(static_cast<size_t>(w.width) * w.height);
  const bool angle = s.angleNoise != AngleNoise::None;
  if (angle)
    extra.assign(out.size(), 0.0f);
  // A pixel seen beyond the grazing limit that reads its own surface has no depth; one that reads another (fattened,
  // flying) took that surface's match and keeps it.
  const double cosGrazing = angle && s.grazingLimit < 0.5 * M_PI ? std::cos(s.grazingLimit) : -1.0;
  const bool materials = s.materialLayer && ideal.materials;
  const size_t nMaterials = materials ? ideal.materials->size() : 0;
  const double fx = cam.intrinsics.get_px(), fy = cam.intrinsics.get_py(), cx = cam.intrinsics.get_u0(),
               cy = cam.intrinsics.get_v0();
  for (unsigned int v = w.v0; v < w.v1(); ++v) {
    const float *zr = z + static_cast<size_t>(v - w.v0) * zStride;
    float *o = out.data() + static_cast<size_t>(v - w.v0) * w.width;
    for (unsigned int u = w.u0; u < w.u1(); ++u) {
      const std::size_t i = static_cast<size_t>(v) * W + u;
      const double own = ideal.depth[i];
      float z1 = zr[u - w.u0];
      const std::uint8_t id = materials ? ideal.material[i] : kNoMaterial;
      const bool active = id < nMaterials && tables.active[id];
      if (own > 0 && (angle || active)) {
        const double n[3] = {ideal.normal[3 * i], ideal.normal[3 * i + 1], ideal.normal[3 * i + 2]};
        const double P[3] = {own * (u - cx) / fx, own * (v - cy) / fy, own};
        const double perRange = 1 / std::sqrt(P[0] * P[0] + P[1] * P[1] + P[2] * P[2]);
        const double e[3] = {-P[0] * perRange, -P[1] * perRange, -P[2] * perRange}; // toward the left imager
        bool grazing = false;
        if (angle) {
          const double c = std::abs(n[0] * e[0] + n[1] * e[1] + n[2] * e[2]);
          const double f = s.angleNoise == AngleNoise::Nguyen ? 0.0001 / std::sqrt(own) : 0.022 * own * std::sqrt(own);
          extra[static_cast<size_t>(v - w.v0) * w.width + (u - w.u0)] =
              static_cast<float>(f * tables.angleFactor[tableIndex(c)]);
          grazing = c < cosGrazing && z1 == ideal.depth[i];
          if (grazing)
            z1 = 0.0f;
        }
        if (active && !grazing && z1 > 0) {
          const Material &mat = (*ideal.materials)[id];
          const double q[3] = {s.projectorOffset - P[0], -P[1], -P[2]};
          const double perQ = 1 / std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
          const double b[3] = {e[0] + q[0] * perQ, e[1] + q[1] * perQ, e[2] + q[2] * perQ};
          const double c =
              std::abs(n[0] * b[0] + n[1] * b[1] + n[2] * b[2]) / std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
          const size_t k = id * kTableSize + tableIndex(c);
          const std::uint32_t h = mix32((static_cast<std::uint32_t>(i) * key.mul ^ key.xr) ^ 0x27d4eb2fu);
          const float t = static_cast<float>(((h >> 8) + 0.5) / 16777216.0);
          if (t < tables.drop[k])
            z1 = 0.0f;
          else if (t < tables.dropOrWrong[k]) {
            const double t2 = ((mix32(h) >> 8) + 0.5) / 16777216.0;
            z1 = static_cast<float>(z1 + mat.wrongDepthMin + t2 * (mat.wrongDepthMax - mat.wrongDepthMin));
          }
        }
      }
      o[u - w.u0] = z1;
    }
  }
}

//! The unmatched mask's flags (D435Model::apply with smearing): the right imager's view of the pixel is blocked by a
//! nearer surface, or it is in the left band.
constexpr std::uint8_t kShadowed = 1, kInBand = 2;

/*!
  Foreground fattening on the window's rows [v0, v1) and columns [u0, u1): a pixel next to a clearly nearer
  surface (or to no surface) takes that surface's depth. The nearest valid neighbour in the (2r+1)^2 square is a
  minimum, separable into one along the rows then one across them. out holds the window, row by row; rowMin
  the row minima of rows v0 - r .. v1 + r (clipped to the image).

  With unmatched (rows from maskTop, columns from maskU0, maskStride a row; covering the window grown by r, clipped),
  the stereo shadow and the left band come first, as a matcher has them: their pixels have no match of their own,
  so they fatten nothing; a shadowed pixel takes a clearly nearer surface within r (the foreground's texture fills
  the matching window there too) and has no depth (0) otherwise; a pixel of the band has none.
*/
void smear(const float *in, unsigned int W, unsigned int H, const ImageWindow &w, int radius, float jump,
           const std::uint8_t *unmatched, const float *sources, unsigned int maskU0, unsigned int maskTop,
           std::size_t maskStride, std::vector<float> &rowMin, std::vector<float> &out)
{
  const float inf = std::numeric_limits<float>::infinity();
  const unsigned int r = static_cast<unsigned int>(radius);
  const unsigned int top = w.v0 > r ? w.v0 - r : 0, bottom = std::min(H, w.v1() + r);
  rowMin.resize(static_cast<size_t>(bottom - top) * w.width);
  out.resize(static_cast<size_t>(w.width) * w.height);
  for (unsigned int v = top; v < bottom; ++v) {
    // With a mask, the nearest surfaces come from sources (the ideal depth, 0 where there is no match).
    const float *row = unmatched ? sources + (v - maskTop) * maskStride : in + static_cast<size_t>(v) * W;
    const unsigned int off = unmatched ? maskU0 : 0;
    float *m = rowMin.data() + static_cast<size_t>(v - top) * w.width;
    for (unsigned int u = w.u0; u < w.u1(); ++u) {
      const unsigned int a = u > r ? u - r : 0, b = std::min(W, u + r + 1);
      float nearest = inf;
      for (unsigned int uu = a - off; uu < b - off; ++uu)
        nearest = std::min(nearest, row[uu] > 0 ? row[uu] : inf);
      m[u - w.u0] = nearest;
    }
  }
  for (unsigned int v = w.v0; v < w.v1(); ++v) {
    const unsigned int a = v > r ? v - r : 0, b = std::min(H, v + r + 1);
    const float *row = in + static_cast<size_t>(v) * W + w.u0;
    const std::uint8_t *f = unmatched ? unmatched + (v - maskTop) * maskStride + (w.u0 - maskU0) : nullptr;
    float *o = out.data() + static_cast<size_t>(v - w.v0) * w.width;
    for (unsigned int k = 0; k < w.width; ++k) {
      float nearest = inf;
      for (unsigned int vv = a; vv < b; ++vv)
        nearest = std::min(nearest, rowMin[static_cast<size_t>(vv - top) * w.width + k]);
      const float z = row[k];
      const std::uint8_t flag = f ? f[k] : std::uint8_t{0};
      if (flag & kInBand)
        o[k] = 0.0f;
      else if (flag & kShadowed)
        o[k] = nearest < inf && nearest < z - jump ? nearest : 0.0f;
      else
        o[k] = nearest < inf && (z == 0 || nearest < z - jump) ? nearest : z;
    }
  }
}

/*!
  Flying pixels on the window w: out (the window, row by row) starts as the depth the sensor reads there (z, the
  window's rows of the ideal or the smeared depth) and a pixel of the ideal depth whose 4-neighbour differs from it
  by more than jump (both with a surface) is, with probability fraction, given a depth drawn uniformly between its
  own and that neighbour's (the one that differs most). The draw is a function of the frame's key and the pixel
  alone, another stream than the noise's, so a window reads what the whole frame reads there.
*/
void flyingPixels(const float *ideal, unsigned int W, unsigned int H, const ImageWindow &w, const float *z,
                  std::size_t zStride, double fraction, float jump, const FrameKey &key, std::vector<float> &out)
{
  out.resize(static_cast<size_t>(w.width) * w.height);
  const std::uint32_t threshold = static_cast<std::uint32_t>(std::min(1.0, fraction) * 16777216.0);
  for (unsigned int v = w.v0; v < w.v1(); ++v) {
    const float *zr = z + static_cast<size_t>(v - w.v0) * zStride;
    float *o = out.data() + static_cast<size_t>(v - w.v0) * w.width;
    for (unsigned int u = w.u0; u < w.u1(); ++u) {
      const std::size_t i = static_cast<size_t>(v) * W + u;
      const float own = ideal[i];
      float z1 = zr[u - w.u0];
      if (own > 0 && z1 > 0) { // a pixel without a match (no depth after smearing) has none to fly
        float other = own, gap = jump;
        const auto offer = [&](std::size_t j) {
          const float n = ideal[j];
          if (n > 0 && std::abs(n - own) > gap) {
            gap = std::abs(n - own);
            other = n;
          }
        };
        if (u > 0)
          offer(i - 1);
        if (u + 1 < W)
          offer(i + 1);
        if (v > 0)
          offer(i - W);
        if (v + 1 < H)
          offer(i + W);
        if (other != own) {
          const std::uint32_t h = mix32((static_cast<std::uint32_t>(i) * key.mul ^ key.xr) ^ 0x5bd1e995u);
          if ((h >> 8) < threshold) {
            const float t = static_cast<float>((mix32(h) >> 8) + 0.5) / 16777216.0f;
            z1 = own + t * (other - own);
          }
        }
      }
      o[u - w.u0] = z1;
    }
  }
}

} // namespace

D435Model::D435Model(const CameraModel &camera, const D435Settings &settings) : m_camera(camera), m_settings(settings)
{
  if (!(settings.minRange >= 0 && settings.maxRange > settings.minRange && settings.maxRange < 65.535))
    throw std::invalid_argument("D435: need 0 <= minRange < maxRange < 65.535 m");
  if (!(settings.baseline > 0 && settings.subpixel >= 0 && settings.smearRadius >= 0))
    throw std::invalid_argument("D435: need baseline > 0, subpixel >= 0, smearRadius >= 0");
  if (!(settings.flyingFraction >= 0 && settings.flyingFraction <= 1 && settings.flyingJump > 0))
    throw std::invalid_argument("D435: need 0 <= flyingFraction <= 1 and flyingJump > 0");
  if (!(settings.disparityStep >= 0 && settings.disparityStep < 1 && settings.depthUnit > 0 &&
        settings.maxRange / settings.depthUnit < 65535.5))
    throw std::invalid_argument("D435: need 0 <= disparityStep < 1 px, depthUnit > 0 and maxRange within 65535 units");
  if (!(std::abs(settings.projectorOffset) < 1.0))
    throw std::invalid_argument("D435: need |projectorOffset| < 1 m");
  if (camera.width == 0 || camera.height == 0 || camera.width > 65535 || camera.height > 65535)
    throw std::invalid_argument("D435: image size must be 1 to 65535 pixels a side");
  reseed(settings.seed);
  normalTable();
  if (settings.angleNoise != AngleNoise::None) {
    m_tables.angleFactor.resize(kTableSize);
    // The term is f(z) g(theta); g alone, from the law at z = 1 (where f is 0.0001 or 0.022).
    const double f1 = settings.angleNoise == AngleNoise::Nguyen ? 0.0001 : 0.022;
    for (int k = 0; k < kTableSize; ++k)
      m_tables.angleFactor[k] = static_cast<float>(angleTerm(settings.angleNoise, 1.0, tableTheta(k)) / f1);
  }
}

void D435Model::reseed(std::uint64_t seed)
{
  std::uint64_t x = seed;
  m_seedKey = splitmix(x);
  m_frames = 0;
}

double D435Model::sigma(double z) const
{
  return d435::axialNoise(z, m_camera.intrinsics.get_px(), m_settings.subpixel, m_settings.baseline);
}

double D435Model::sigma(double z, double theta) const
{
  return sigma(z) + angleTerm(m_settings.angleNoise, z, theta);
}

ImageMargins D435Model::margins() const
{
  const D435Settings &s = m_settings;
  // A flying pixel looks at its 4-neighbours' ideal depth.
  const unsigned int smear =
      std::max(s.edgeSmearing ? static_cast<unsigned int>(s.smearRadius) : 0u, s.flyingFraction > 0 ? 1u : 0u);
  // The nearest surface the sensor measures, minRange, has the largest disparity fx B / minRange (with minRange
  // 0, any disparity: the whole row).
  const double disparity = m_camera.intrinsics.get_px() * s.baseline / s.minRange;
  const unsigned int shadow = !s.stereoShadow              ? 0
                              : disparity < m_camera.width ? static_cast<unsigned int>(std::ceil(disparity))
                                                           : m_camera.width;
  // With smearing the shadow comes first, on the window grown by the radius (smear()).
  const unsigned int smearShadow = s.edgeSmearing && s.stereoShadow ? static_cast<unsigned int>(s.smearRadius) : 0u;
  return {smear, std::min(m_camera.width, std::max(smear, shadow + smearShadow)), smear, smear};
}

ImageWindow D435Model::requiredRegion(const ImageWindow &window) const
{
  const ImageMargins m = margins();
  return window.grown(m.left, m.right, m.top, m.bottom, m_camera.width, m_camera.height);
}

DepthImage D435Model::apply(const IdealFrame &ideal)
{
  DepthImage out;
  apply(ideal, out);
  return out;
}

void D435Model::apply(const IdealFrame &ideal, DepthImage &out)
{
  apply(ideal, ImageWindow::all(m_camera.width, m_camera.height), out, NoiseFrame::Next);
}

void D435Model::apply(const IdealFrame &ideal, const ImageWindow &asked, DepthImage &out, NoiseFrame frame)
{
  const unsigned int W = ideal.width, H = ideal.height;
  if (W != m_camera.width || H != m_camera.height || ideal.depth.size() != static_cast<size_t>(W) * H)
    throw std::invalid_argument("D435: frame size does not match the camera model");
  const ImageWindow w = asked.grown(0, 0, 0, 0, W, H);
  if (!ideal.rendered().contains(requiredRegion(w)))
    throw std::invalid_argument("D435: the ideal frame was not rendered on the window and its margins");
  if (frame == NoiseFrame::Same && m_frames == 0)
    throw std::logic_error("D435: no frame to repeat");
  const bool surface = m_settings.needsSurfaceLayers();
  if (surface && (ideal.normal.size() != 3 * ideal.depth.size() ||
                  (m_settings.materialLayer && (ideal.material.size() != ideal.depth.size() || !ideal.materials))))
    throw std::invalid_argument("D435: the angle noise and the material layer need the frame's surface layers");
  const std::uint64_t k = frame == NoiseFrame::Next ? m_frames++ : m_frames - 1;

  clearOutside(out.mm, 1, out.width == W && out.height == H, out.window, W, H, w);
  out.width = W;
  out.height = H;
  out.window = w == ImageWindow::all(W, H) ? std::nullopt : std::optional<ImageWindow>(w);
  if (w.empty())
    return;

  const D435Settings &s = m_settings;
  RowModel m;
  m.ideal = ideal.depth.data();
  m.width = W;
  m.fxB = m_camera.intrinsics.get_px() * s.baseline;
  m.gain = s.noise ? s.subpixel / m.fxB : 0.0;
  m.minRange = s.minRange;
  m.disparityStep = s.disparityStep;
  m.perStep = s.disparityStep > 0 ? 1 / s.disparityStep : 0.0;
  m.perUnit = 1 / s.depthUnit;
  m.maxRange = s.maxRange;
  m.leftBand = s.leftBand;
  m.stereoShadow = s.stereoShadow;
  m.key = frameKey(m_seedKey, k);
  m.normal = normalTable().values;

  // The shadow scan starts right of the window by the margin, where nothing can shadow it any more. Rows go by
  // four (a short last block repeats its last row).
  const ImageMargins margin = margins();
  const unsigned int scanEnd = std::min(W, w.u1() + margin.right), n = scanEnd - w.u0;
  m_uRight.resize(4 * static_cast<size_t>(n));
  m_shadowed.resize(4 * static_cast<size_t>(n));
  // With smearing, the shadow and the band are found first on the window grown by the radius: smear() fattens the
  // foreground into them, and the rows below need not look again.
  const bool unmatchedFirst = s.edgeSmearing && (s.stereoShadow || s.leftBand);
  if (s.edgeSmearing) {
    const unsigned int r = static_cast<unsigned int>(s.smearRadius);
    const unsigned int top = w.v0 > r ? w.v0 - r : 0, bottom = std::min(H, w.v1() + r);
    const unsigned int a0 = w.u0 > r ? w.u0 - r : 0, a1 = std::min(W, w.u1() + r), stride = a1 - a0;
    if (unmatchedFirst) {
      const unsigned int n2 = std::min(W, w.u0 + margin.right + w.width) - a0; // the scan starts where scanEnd does
      if (m_uRight.size() < 4 * static_cast<size_t>(n2)) {
        m_uRight.resize(4 * static_cast<size_t>(n2));
        m_shadowed.resize(4 * static_cast<size_t>(n2));
      }
      m_unmatched.resize(static_cast<size_t>(bottom - top) * stride);
      // The smear's sources: m_surface's storage, which the surface layers fill only after smear() is done.
      std::vector<float> &sources = m_surface;
      sources.resize(m_unmatched.size());
      for (unsigned int v0 = top; v0 < bottom; v0 += 4) {
        const double *uRight[4];
        std::uint8_t *shadowed[4];
        for (unsigned int i = 0; i < 4; ++i) {
          const unsigned int v = std::min(v0 + i, bottom - 1);
          rightColumns(ideal.depth.data() + static_cast<size_t>(v) * W, a0, n2, m.fxB, m_uRight.data() + i * n2);
          uRight[i] = m_uRight.data() + i * n2;
          shadowed[i] = m_shadowed.data() + i * n2;
        }
        shadowScan(uRight, n2, shadowed);
        for (unsigned int i = 0; i < 4 && v0 + i < bottom; ++i) {
          std::uint8_t *f = m_unmatched.data() + static_cast<size_t>(v0 + i - top) * stride;
          float *src = sources.data() + static_cast<size_t>(v0 + i - top) * stride;
          const float *z = ideal.depth.data() + static_cast<size_t>(v0 + i) * W + a0;
          for (unsigned int j = 0; j < stride; ++j) {
            f[j] = static_cast<std::uint8_t>((s.stereoShadow && shadowed[i][j] ? kShadowed : 0) |
                                             (s.leftBand && uRight[i][j] < -0.5 ? kInBand : 0));
            src[j] = f[j] == 0 ? z[j] : 0.0f;
          }
        }
      }
      m.leftBand = m.stereoShadow = false; // applied by smear()
    }
    smear(ideal.depth.data(), W, H, w, s.smearRadius, static_cast<float>(s.smearJump),
          unmatchedFirst ? m_unmatched.data() : nullptr, m_surface.data(), a0, top, stride, m_rowMin, m_smeared);
  }
  const bool flying = s.flyingFraction > 0;
  if (flying) {
    const float *z = s.edgeSmearing ? m_smeared.data() : ideal.depth.data() + static_cast<size_t>(w.v0) * W + w.u0;
    flyingPixels(ideal.depth.data(), W, H, w, z, s.edgeSmearing ? w.width : W, s.flyingFraction,
                 static_cast<float>(s.flyingJump), m.key, m_flying);
  }
  if (surface) {
    const float *z = flying           ? m_flying.data()
                     : s.edgeSmearing ? m_smeared.data()
                                      : ideal.depth.data() + static_cast<size_t>(w.v0) * W + w.u0;
    tablesForMaterials(m_tables, s.materialLayer ? ideal.materials : nullptr);
    surfaceEffects(ideal, m_camera, s, m_tables, w, z, flying || s.edgeSmearing ? w.width : W, m.key, m_surface,
                   m_extraSigma);
  }
  const bool extra = s.angleNoise != AngleNoise::None && s.noise;
  for (unsigned int v0 = w.v0; v0 < w.v1(); v0 += 4) {
    const double *uRight[4];
    std::uint8_t *shadowed[4];
    for (unsigned int i = 0; i < 4; ++i) {
      const unsigned int v = std::min(v0 + i, w.v1() - 1);
      if (!unmatchedFirst)
        rightColumns(ideal.depth.data() + static_cast<size_t>(v) * W, w.u0, n, m.fxB, m_uRight.data() + i * n);
      uRight[i] = m_uRight.data() + i * n;
      shadowed[i] = m_shadowed.data() + i * n;
    }
    if (!unmatchedFirst)
      shadowScan(uRight, n, shadowed);
    for (unsigned int i = 0; i < 4 && v0 + i < w.v1(); ++i) {
      const unsigned int v = v0 + i;
      const size_t row = static_cast<size_t>(v - w.v0) * w.width;
      const float *z = surface          ? m_surface.data() + row
                       : flying         ? m_flying.data() + row
                       : s.edgeSmearing ? m_smeared.data() + row
                                        : ideal.depth.data() + static_cast<size_t>(v) * W + w.u0;
      if (extra)
        (s.disparityStep > 0 ? measureRowSurfaceStepped : measureRowSurface)(
            m, v, w.u0, w.u1(), z, uRight[i], shadowed[i], out.mm.data(), m_extraSigma.data() + row);
      else
        (s.disparityStep > 0 ? measureRowStepped : measureRow)(m, v, w.u0, w.u1(), z, uRight[i], shadowed[i],
                                                               out.mm.data());
    }
  }
}

} // namespace p2pvs
