// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

// The D435 model as it was first written, one pixel at a time with one random stream per model: the reference the
// vectorised, windowed model is held to (the same output without noise, the same statistics with it).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <p2pvs/sim/D435.h>

namespace p2pvs::test
{

class ReferenceD435
{
public:
  ReferenceD435(const CameraModel &camera, const D435Settings &settings) : m_camera(camera), m_s(settings)
  {
    std::uint64_t x = settings.seed;
    for (std::uint64_t &s : m_state)
      s = splitmix(x);
  }

  DepthImage apply(const IdealFrame &ideal)
  {
    const unsigned int W = ideal.width, H = ideal.height;
    DepthImage out;
    out.width = W;
    out.height = H;
    out.mm.assign(ideal.depth.size(), 0);
    // The stereo shadow and the left band first, from the ideal depth: 1 shadowed, 2 in the band.
    const double fxB = m_camera.intrinsics.get_px() * m_s.baseline;
    std::vector<std::uint8_t> unmatched(ideal.depth.size(), 0);
    for (unsigned int v = 0; v < H; ++v) {
      double minRight = std::numeric_limits<double>::infinity();
      for (int u = static_cast<int>(W) - 1; u >= 0; --u) {
        const size_t i = static_cast<size_t>(v) * W + u;
        const double idealZ = ideal.depth[i];
        if (idealZ <= 0)
          continue;
        const double uRight = u - fxB / idealZ;
        const bool shadowed = uRight >= minRight;
        minRight = std::min(minRight, uRight);
        unmatched[i] =
            static_cast<std::uint8_t>((m_s.stereoShadow && shadowed ? 1 : 0) | (m_s.leftBand && uRight < -0.5 ? 2 : 0));
      }
    }
    // Smearing fattens the foreground into the shadow too; a pixel without a match of its own fattens nothing.
    std::vector<float> smeared;
    const std::vector<float> *depth = &ideal.depth;
    if (m_s.edgeSmearing) {
      smear(ideal.depth, unmatched, smeared, W, H, m_s.smearRadius, static_cast<float>(m_s.smearJump));
      depth = &smeared;
    }
    const double noiseGain = m_s.noise ? m_s.subpixel / fxB : 0.0;
    for (unsigned int v = 0; v < H; ++v)
      for (unsigned int u = 0; u < W; ++u) {
        const size_t i = static_cast<size_t>(v) * W + u;
        const double z = (*depth)[i], idealZ = ideal.depth[i];
        if (idealZ <= 0 || z <= 0 || (!m_s.edgeSmearing && unmatched[i] != 0))
          continue;
        double measured = z;
        if (m_s.noise)
          measured += noiseGain * z * z * gaussian();
        if (measured < m_s.minRange || measured > m_s.maxRange)
          continue;
        out.mm[i] = static_cast<std::uint16_t>(measured * 1000.0 + 0.5);
      }
    return out;
  }

private:
  CameraModel m_camera;
  D435Settings m_s;
  std::uint64_t m_state[4];

  static std::uint64_t splitmix(std::uint64_t &x)
  {
    std::uint64_t z = (x += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t next() // xoshiro256**
  {
    const std::uint64_t result = rotl(m_state[1] * 5, 7) * 9, t = m_state[1] << 17;
    m_state[2] ^= m_state[0];
    m_state[3] ^= m_state[1];
    m_state[1] ^= m_state[2];
    m_state[0] ^= m_state[3];
    m_state[2] ^= t;
    m_state[3] = rotl(m_state[3], 45);
    return result;
  }
  //! A standard normal by Box-Muller: not the model's table, a Gaussian of its own.
  double gaussian()
  {
    const double u1 = ((next() >> 11) + 0.5) * 0x1.0p-53, u2 = (next() >> 11) * 0x1.0p-53;
    return std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
  }

  static void smear(const std::vector<float> &in, const std::vector<std::uint8_t> &unmatched, std::vector<float> &out,
                    unsigned int W, unsigned int H, int radius, float jump)
  {
    out = in;
    for (unsigned int v = 0; v < H; ++v)
      for (unsigned int u = 0; u < W; ++u) {
        const size_t i = static_cast<size_t>(v) * W + u;
        const float z = in[i];
        float nearest = std::numeric_limits<float>::infinity();
        for (int dv = -radius; dv <= radius; ++dv)
          for (int du = -radius; du <= radius; ++du) {
            const int uu = static_cast<int>(u) + du, vv = static_cast<int>(v) + dv;
            if (uu < 0 || vv < 0 || uu >= static_cast<int>(W) || vv >= static_cast<int>(H))
              continue;
            const size_t j = static_cast<size_t>(vv) * W + uu;
            if (in[j] > 0 && unmatched[j] == 0)
              nearest = std::min(nearest, in[j]);
          }
        if (unmatched[i] & 2)
          out[i] = 0;
        else if (unmatched[i] & 1)
          out[i] = std::isfinite(nearest) && nearest < z - jump ? nearest : 0.0f;
        else if (std::isfinite(nearest) && (z == 0 || nearest < z - jump))
          out[i] = nearest;
      }
  }
};

} // namespace p2pvs::test
