/// @file
/// Sinew: sine and cosine of one joint angle together, the only
/// transcendental functions in the revolute joints' jcalc.
#ifndef RBDL_TPL_SINCOS_H
#define RBDL_TPL_SINCOS_H

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace RigidBodyDynamics {
namespace Internal {

/// sin(x) and cos(x), x in rad. For double and |x| <= 1e5 a reduction to
/// [-pi/4, pi/4] and Taylor polynomials: within 2 units in the last place of
/// std::sin and std::cos (tests/core/test_spatial.cc), in about 40
/// instructions against glibc's 110 for sincos, whose general-purpose
/// reduction and rounding-mode save dominate at joint angles. Larger |x|, NaN
/// and other scalars (AD) take std::sin and std::cos.
template <typename T>
inline void sinCos(const T& x, T& s, T& c) {
  using std::cos;
  using std::sin;
  s = sin(x);
  c = cos(x);
}

/// c[0] + z (c[1] + z (c[2] + ...)), unrolled by the compiler.
template <size_t N>
inline double horner(double z, const double (&c)[N]) {
  double sum = c[N - 1];
  for (size_t k = N - 1; k-- > 0;)
    sum = c[k] + z * sum;
  return sum;
}

inline void sinCos(double x, double& s, double& c) {
  if (!(std::abs(x) <= 1e5)) {
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  // k = round(x 2/pi) by the 1.5 * 2^52 shift (exact for |k| < 2^51, round to
  // nearest in the default rounding mode); its low bits are the quadrant.
  const double shift = 0x1.8p52;
  const double shifted = x * 0x1.45f306dc9c883p-1 + shift;
  const double k = shifted - shift;
  std::uint64_t shifted_bits;
  std::memcpy(&shifted_bits, &shifted, sizeof shifted_bits);
  const std::uint64_t quadrant = shifted_bits & 3;
  // r = x - k pi/2 with pi/2 split in three (Cody and Waite): the first two
  // parts have 33 significant bits, so k times them is exact for |k| < 2^20.
  const double r = ((x - k * 0x1.921fb544p+0) - k * 0x1.0b4611a6p-34) - k * 0x1.3198a2e037073p-69;
  const double z = r * r;
  // Taylor series to r^17 and r^16 (coefficients +-1/n!): the first omitted
  // terms are below 1e-19 on |r| <= pi/4.
  static constexpr double sin_coefficients[] = {
      -0x1.5555555555555p-3,  0x1.1111111111111p-7,  -0x1.a01a01a01a01ap-13, 0x1.71de3a556c734p-19,
      -0x1.ae64567f544e4p-26, 0x1.6124613a86d09p-33, -0x1.ae7f3e733b81fp-41, 0x1.952c77030ad4ap-49};
  static constexpr double cos_coefficients[] = {-0.5,
                                                0x1.5555555555555p-5,
                                                -0x1.6c16c16c16c17p-10,
                                                0x1.a01a01a01a01ap-16,
                                                -0x1.27e4fb7789f5cp-22,
                                                0x1.1eed8eff8d898p-29,
                                                -0x1.93974a8c07c9dp-37,
                                                0x1.ae7f3e733b81fp-45};
  const double sin_r = r + r * z * horner(z, sin_coefficients);
  const double cos_r = 1.0 + z * horner(z, cos_coefficients);
  // Quadrant q: (sin, cos) = (s_r, c_r), (c_r, -s_r), (-s_r, -c_r), (-c_r, s_r).
  const bool odd = (quadrant & 1) != 0;
  double sin_x = odd ? cos_r : sin_r;
  double cos_x = odd ? sin_r : cos_r;
  std::uint64_t sin_bits, cos_bits;
  std::memcpy(&sin_bits, &sin_x, sizeof sin_bits);
  std::memcpy(&cos_bits, &cos_x, sizeof cos_bits);
  sin_bits ^= (quadrant & 2) << 62;
  cos_bits ^= ((quadrant + 1) & 2) << 62;
  std::memcpy(&sin_x, &sin_bits, sizeof sin_bits);
  std::memcpy(&cos_x, &cos_bits, sizeof cos_bits);
  s = sin_x;
  c = cos_x;
}

}  // namespace Internal
}  // namespace RigidBodyDynamics

#endif
