// The 3D pair loop eight pairs a time, for processors with AVX-512 (dem/models/sphere_pair_loop.hpp):
// this file alone is compiled with -mavx512f -mavx512vl (dem/CMakeLists.txt) and the contact Model calls it
// only where the processor has AVX-512F and VL. Each lane runs the scalar path's operations in its order, each
// correctly rounded (no fused multiply-add: -ffp-contract=off), so the bits are the scalar path's.
//
// The one function here is flattened: everything it calls is inlined into it, so this translation unit
// emits no out-of-line copy of an inline function (a Vec3 operator, std::max) that the linker could
// pick for the code of other units, which must run without AVX-512.
#include <immintrin.h>

namespace vac::dem::lanes {

using v8d = double __attribute__((vector_size(64)));
// The intrinsics' masked forms with a zero source: their unmasked ones pass an undefined source, which
// GCC 12 reports as maybe-uninitialized.
inline v8d sqrt_of(v8d x) { return _mm512_mask_sqrt_pd(_mm512_setzero_pd(), 0xFF, x); }
template <class Mask>
inline v8d select(Mask c, v8d yes, v8d no) {
  return c ? yes : no;
}

}  // namespace vac::dem::lanes

#include "dem/models/sphere_pair_loop.hpp"

namespace vac::dem {
namespace lanes {
template <>
inline v8d splat<v8d>(double x) {
  return v8d{x, x, x, x, x, x, x, x};
}
}  // namespace lanes

namespace sphere_pairs {

template <>
struct Lanes<lanes::v8d> {
  static constexpr int width = 8;
  static lanes::v8d gather(const double* a, const std::uint32_t* index, int stride, int k) {
    const __m256i i = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(index));
    const __m256i at = _mm256_add_epi32(_mm256_mullo_epi32(i, _mm256_set1_epi32(stride)), _mm256_set1_epi32(k));
    return _mm512_mask_i32gather_pd(_mm512_setzero_pd(), 0xFF, at, a, 8);
  }
  // Eight 3-vectors a[index[q]]: one masked 256-bit load each (x, y, z; the fourth double not read, so
  // the array's last element is safe), transposed by inserts, unpacks and permutes: fewer uops than
  // three gathers.
  static Vec3Lanes<lanes::v8d> gather3(const Vec3* a, const std::uint32_t* index) {
    const auto row = [&](int q) { return _mm256_maskz_loadu_pd(0x7, &a[index[q]].x); };
    const auto two = [&](int q, int r) {
      const __m256d low = row(q), high = row(r);
      return __m512d(__builtin_shufflevector(low, high, 0, 1, 2, 3, 4, 5, 6, 7));
    };
    const __m512d r04 = two(0, 4), r15 = two(1, 5), r26 = two(2, 6), r37 = two(3, 7);
    // [x0 x1 z0 z1 x4 x5 z4 z5], [y0 y1 . . y4 y5 . .], and the same of 2, 3, 6, 7.
    const __m512d xz01 = _mm512_maskz_unpacklo_pd(0xFF, r04, r15), y01 = _mm512_maskz_unpackhi_pd(0xFF, r04, r15);
    const __m512d xz23 = _mm512_maskz_unpacklo_pd(0xFF, r26, r37), y23 = _mm512_maskz_unpackhi_pd(0xFF, r26, r37);
    const __m512i low = _mm512_setr_epi64(0, 1, 8, 9, 4, 5, 12, 13),
                  high = _mm512_setr_epi64(2, 3, 10, 11, 6, 7, 14, 15);
    // Lanes 0 1 | 4 5 of the first and 2 3 | 6 7 of the second, in the order 0 1 2 3 4 5 6 7.
    return {_mm512_permutex2var_pd(xz01, low, xz23), _mm512_permutex2var_pd(y01, low, y23),
            _mm512_permutex2var_pd(xz01, high, xz23)};
  }
  static lanes::v8d load(const double* a, int stride, int k) {
    if (stride == 1) return _mm512_loadu_pd(a + k);
    const __m256i at = _mm256_add_epi32(
        _mm256_mullo_epi32(_mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7), _mm256_set1_epi32(stride)), _mm256_set1_epi32(k));
    return _mm512_mask_i32gather_pd(_mm512_setzero_pd(), 0xFF, at, a, 8);
  }
  static double get(lanes::v8d x, int q) { return x[q]; }
  static void store(double* to, lanes::v8d x) { _mm512_storeu_pd(to, x); }
  // Eight consecutive Vec3 (24 doubles) as x, y and z lanes, by two permutes a component; and back.
  static Vec3Lanes<lanes::v8d> load3(const Vec3* p) {
    const double* d = &p->x;
    const __m512d a = _mm512_loadu_pd(d), b = _mm512_loadu_pd(d + 8), c = _mm512_loadu_pd(d + 16);
    const auto pick = [&](__m512i from_ab, __m512i with_c) {
      return _mm512_permutex2var_pd(_mm512_permutex2var_pd(a, from_ab, b), with_c, c);
    };
    return {pick(_mm512_setr_epi64(0, 3, 6, 9, 12, 15, 0, 0), _mm512_setr_epi64(0, 1, 2, 3, 4, 5, 10, 13)),
            pick(_mm512_setr_epi64(1, 4, 7, 10, 13, 0, 0, 0), _mm512_setr_epi64(0, 1, 2, 3, 4, 8, 11, 14)),
            pick(_mm512_setr_epi64(2, 5, 8, 11, 14, 0, 0, 0), _mm512_setr_epi64(0, 1, 2, 3, 4, 9, 12, 15))};
  }
  static void store3(Vec3* p, const Vec3Lanes<lanes::v8d>& v) {
    double* d = &p->x;
    const auto put = [&](__m512i from_xy, __m512i with_z) {
      return _mm512_permutex2var_pd(_mm512_permutex2var_pd(v.x, from_xy, v.y), with_z, v.z);
    };
    _mm512_storeu_pd(d, put(_mm512_setr_epi64(0, 8, 0, 1, 9, 0, 2, 10), _mm512_setr_epi64(0, 1, 8, 3, 4, 9, 6, 7)));
    _mm512_storeu_pd(d + 8,
                     put(_mm512_setr_epi64(0, 3, 11, 0, 4, 12, 0, 5), _mm512_setr_epi64(10, 1, 2, 11, 4, 5, 12, 7)));
    _mm512_storeu_pd(d + 16,
                     put(_mm512_setr_epi64(13, 0, 6, 14, 0, 7, 15, 0), _mm512_setr_epi64(0, 13, 2, 3, 14, 5, 6, 15)));
  }
};

__attribute__((flatten)) void sum_block_avx512(const Arrays& a, std::size_t begin, std::size_t end, std::uint32_t last,
                                               Vec3* force, Vec3* torque, Effect* block_cross,
                                               ContactList3D::NormalForceSum& normal_sum, bool sum_normal,
                                               double& stiffest, double& deepest) {
  sum_block<lanes::v8d>(a, begin, end, last, force, torque, block_cross, normal_sum, sum_normal, stiffest, deepest);
}

}  // namespace sphere_pairs
}  // namespace vac::dem
