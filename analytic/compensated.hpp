#pragma once
// Error-free transformations for sums whose terms nearly cancel.
//
// The law-of-cosines factors in triangle_angle.hpp are sums like d - R_i + R_j or 2 R_s + R_i + R_j - d,
// which lose every digit in plain floating point when the particles touch (d = R_i + R_j) and R_s is
// tiny. Cascaded two_sum (Ogita, Rump and Oishi's Sum2) gives such a sum with error at most
// u |s| + n^2 u^2 sum|x|, i.e. correctly rounded up to a term far below one ulp of the inputs.
// Requires IEEE round-to-nearest and no FMA contraction (the build sets -ffp-contract=off).

namespace vac {

struct SumWithError {
  double sum;
  double error;  // exact: a + b == sum + error
};

// Knuth's TwoSum: no precondition on the magnitudes of a and b.
constexpr SumWithError two_sum(double a, double b) {
  const double s = a + b;
  const double b_virtual = s - a;
  const double a_virtual = s - b_virtual;
  return {s, (a - a_virtual) + (b - b_virtual)};
}

constexpr double accurate_sum(double a, double b, double c) {
  const SumWithError ab = two_sum(a, b);
  const SumWithError abc = two_sum(ab.sum, c);
  return abc.sum + (ab.error + abc.error);
}

constexpr double accurate_sum(double a, double b, double c, double d) {
  const SumWithError ab = two_sum(a, b);
  const SumWithError abc = two_sum(ab.sum, c);
  const SumWithError abcd = two_sum(abc.sum, d);
  return abcd.sum + ((ab.error + abc.error) + abcd.error);
}

}  // namespace vac

namespace vac {

// Dekker's exact product without FMA (x86-64 baseline has none): a * b == product + error.
// Valid while |a|, |b| < 1e300 or so (the splitting constant must not overflow).
constexpr SumWithError two_product(double a, double b) {
  constexpr double splitter = 134217729.0;  // 2^27 + 1
  const double p = a * b;
  const double ta = splitter * a, tb = splitter * b;
  const double a_hi = ta - (ta - a), a_lo = a - a_hi;
  const double b_hi = tb - (tb - b), b_lo = b - b_hi;
  const double e = ((a_hi * b_hi - p) + a_hi * b_lo + a_lo * b_hi) + a_lo * b_lo;
  return {p, e};
}

}  // namespace vac
