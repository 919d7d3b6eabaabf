// Four gaps' ends at once: the operations of skin_contact_turns (analytic/edge_particle.cpp) and of the
// gap's direction in skin/evaluate.cpp, lane by lane in the same order. The build has no -march and
// contracts nothing (-ffp-contract=off), so each lane rounds as the scalar code does;
// tests/skin/skin_gap_turns_test.cpp compares them bit for bit.
#include "skin/gap_turns.hpp"

#include <immintrin.h>

namespace vac::detail {
namespace {

using v4d = double __attribute__((vector_size(32)));
using v4l = long long __attribute__((vector_size(32)));

struct Sum4 {
  v4d sum, error;
};

// compensated.hpp's two_sum and accurate_sum, per lane.
__attribute__((target("avx2"), always_inline)) inline Sum4 two_sum4(v4d a, v4d b) {
  const v4d s = a + b;
  const v4d b_virtual = s - a;
  const v4d a_virtual = s - b_virtual;
  return {s, (a - a_virtual) + (b - b_virtual)};
}
__attribute__((target("avx2"), always_inline)) inline v4d accurate_sum4(v4d a, v4d b, v4d c) {
  const Sum4 ab = two_sum4(a, b);
  const Sum4 abc = two_sum4(ab.sum, c);
  return abc.sum + (ab.error + abc.error);
}
__attribute__((target("avx2"), always_inline)) inline v4d accurate_sum4(v4d a, v4d b, v4d c, v4d d) {
  const Sum4 ab = two_sum4(a, b);
  const Sum4 abc = two_sum4(ab.sum, c);
  const Sum4 abcd = two_sum4(abc.sum, d);
  return abcd.sum + ((ab.error + abc.error) + abcd.error);
}

// edge_particle.cpp's turn_from_legs: (cos beta, sin beta) from tan(beta/2) = opposite / adjacent.
__attribute__((target("avx2"), always_inline)) inline void turn4(v4d opposite, v4d adjacent, v4d& cosine, v4d& sine) {
  const v4l obtuse = opposite > adjacent;
  const v4d t = (obtuse ? adjacent : opposite) / (obtuse ? opposite : adjacent);
  const v4d q = 1.0 / (1.0 + t * t);
  const v4d c = (1.0 - t) * (1.0 + t) * q;
  cosine = obtuse ? -c : c;
  sine = 2.0 * t * q;
}

// root_of_product's one square root, where the product lies in [2^-1000, 2^1000] (else: the scalar path).
__attribute__((target("avx2"), always_inline)) inline v4l outside_root_range(v4d product) {
  const v4d low{0x1p-1000, 0x1p-1000, 0x1p-1000, 0x1p-1000}, high{0x1p1000, 0x1p1000, 0x1p1000, 0x1p1000};
  return ~((product >= low) & (product <= high));
}

__attribute__((target("avx2"))) bool four_gap_turns_avx2(const double* x, const double* y, const double* r,
                                                         const double* rs, GapTurns* out) {
  const v4d vx = _mm256_loadu_pd(x + 1) - _mm256_loadu_pd(x), vy = _mm256_loadu_pd(y + 1) - _mm256_loadu_pd(y);
  const v4d R_i = _mm256_loadu_pd(r), R_j = _mm256_loadu_pd(r + 1), R_s = _mm256_loadu_pd(rs);
  const v4d d = _mm256_sqrt_pd(vx * vx + vy * vy);
  // The law of cosines' factors at i (edge_particle.cpp's skin_contact_factors); at j the first and
  // third trade places.
  const v4d c_minus_a_plus_b = accurate_sum4(d, -R_i, R_j);
  const v4d c_plus_a_minus_b = accurate_sum4(2.0 * R_s, R_i, R_j, -d);
  const v4d a_plus_b_minus_c = accurate_sum4(d, R_i, -R_j);
  const v4d a_plus_b_plus_c = ((d + R_i) + R_j) + 2.0 * R_s;
  const v4d opposite_i = c_minus_a_plus_b * c_plus_a_minus_b, adjacent_i = a_plus_b_minus_c * a_plus_b_plus_c;
  const v4d opposite_j = a_plus_b_minus_c * c_plus_a_minus_b, adjacent_j = c_minus_a_plus_b * a_plus_b_plus_c;
  // (A triangle below 2^-400, which the scalar path scales by a power of two, needs no test of its own:
  // the scaling is exact and cancels from the ratios, so it changes no bit unless a product underflows,
  // and a product below 2^-1000 goes to the scalar path.)
  const v4d zero{0, 0, 0, 0};
  const v4l scalar_path = (c_plus_a_minus_b < zero) | (c_minus_a_plus_b < zero) | (a_plus_b_minus_c < zero) |
                          outside_root_range(opposite_i) | outside_root_range(adjacent_i) |
                          outside_root_range(opposite_j) | outside_root_range(adjacent_j);
  if (_mm256_movemask_pd(reinterpret_cast<__m256d>(scalar_path)) != 0) return false;
  v4d from_cos, from_sin, to_cos, to_sin;
  turn4(_mm256_sqrt_pd(opposite_i), _mm256_sqrt_pd(adjacent_i), from_cos, from_sin);
  turn4(_mm256_sqrt_pd(opposite_j), _mm256_sqrt_pd(adjacent_j), to_cos, to_sin);
  const v4d along_x = vx / d, along_y = vy / d;
  for (int q = 0; q < 4; ++q) out[q] = {{along_x[q], along_y[q]}, {from_cos[q], from_sin[q]}, {to_cos[q], to_sin[q]}};
  return true;
}

}  // namespace

bool four_gap_turns(const double* x, const double* y, const double* r, const double* rs, GapTurns* out) {
  return four_gap_turns_avx2(x, y, r, rs, out);
}

bool four_gap_turns_available() { return __builtin_cpu_supports("avx2"); }

}  // namespace vac::detail
