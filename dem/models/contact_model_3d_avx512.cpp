// The 3D pair loop eight pairs a time, for processors with AVX-512 (dem/models/sphere_pair_loop.hpp):
// this file alone is compiled with -mavx512f (dem/CMakeLists.txt) and the contact Model calls it only
// where the processor has AVX-512F. Each lane runs the scalar path's operations in its order, each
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
  static lanes::v8d load(const double* a, int stride, int k) {
    if (stride == 1) return _mm512_loadu_pd(a + k);
    const __m256i at = _mm256_add_epi32(
        _mm256_mullo_epi32(_mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7), _mm256_set1_epi32(stride)), _mm256_set1_epi32(k));
    return _mm512_mask_i32gather_pd(_mm512_setzero_pd(), 0xFF, at, a, 8);
  }
  static double get(lanes::v8d x, int q) { return x[q]; }
};

__attribute__((flatten)) void sum_block_avx512(const Arrays& a, std::size_t begin, std::size_t end, std::uint32_t last,
                                               Vec3* force, Vec3* torque, Effect* block_cross,
                                               ContactList3D::NormalForceSum& normal_sum, bool sum_normal,
                                               double& stiffest, double& deepest) {
  sum_block<lanes::v8d>(a, begin, end, last, force, torque, block_cross, normal_sum, sum_normal, stiffest, deepest);
}

}  // namespace sphere_pairs
}  // namespace vac::dem
