#include "dem/models/contact_model.hpp"

#include <immintrin.h>
#include <omp.h>

#include <algorithm>

#include "dem/figure_keys.hpp"
#include "dem/models/contact_model_3d.hpp"
#include "dem/scene_spec.hpp"
#include "dem/simulation_error.hpp"

namespace vac::dem {

ContactLawParameters contact_law_of(const MaterialSpec& m, NormalLaw law, double linear_stiffness_MPa) {
  ContactLawParameters p;
  p.law = law;
  p.linear_stiffness_MPa = linear_stiffness_MPa;
  p.hertz = m.hertz_law();
  p.damping_ratio = damping_ratio_from_restitution(m.restitution);
  p.friction = m.friction;
  p.tangential_stiffness_ratio = m.tangential_stiffness_ratio;
  return p;
}

std::optional<ContactLawParameters> ContactModelSpec::contact_law(const SceneSpec& scene) const {
  return contact_law_of(scene.material, law, scene.dimension == 3 ? linear_stiffness_N_per_mm : linear_stiffness_MPa);
}

std::unique_ptr<Model> ContactModelSpec::create(const SceneSpec& scene) const {
  return std::make_unique<ContactModel>(contact_law_of(scene.material, law, linear_stiffness_MPa));
}

std::unique_ptr<Model3D> ContactModelSpec::create_3d(const SceneSpec& scene) const {
  return std::make_unique<ContactModel3D>(contact_law_of(scene.material, law, linear_stiffness_MPa),
                                          linear_stiffness_N_per_mm);
}

void ContactModelSpec::describe(SpecWriter& out) const {
  out.value("law", law == NormalLaw::hertz ? "hertz" : "linear");
  out.value("normal_stiffness_MPa", linear_stiffness_MPa);
  if (linear_stiffness_N_per_mm > 0) out.value("normal_stiffness_N_per_mm", linear_stiffness_N_per_mm);
}

std::shared_ptr<const ModelSpec> read_contact_model(const io::TomlTable& t, const SceneSpec& scene) {
  auto spec = std::make_shared<ContactModelSpec>();
  if (scene.dimension == 3) {
    t.only_keys({"type", "law", "normal_stiffness_N_per_mm"});
    spec->law = t.choice("law", "hertz", {"hertz", "linear"}) == "hertz" ? NormalLaw::hertz : NormalLaw::linear;
    if (spec->law == NormalLaw::hertz && t.has("normal_stiffness_N_per_mm"))
      t.fail("normal_stiffness_N_per_mm",
             "belongs to law = \"linear\"; the Hertz law takes its stiffness from [material]");
    spec->linear_stiffness_N_per_mm = t.positive("normal_stiffness_N_per_mm", 1e4);
    return spec;
  }
  t.only_keys({"type", "law", "normal_stiffness_MPa"});
  spec->law = t.choice("law", "hertz", {"hertz", "linear"}) == "hertz" ? NormalLaw::hertz : NormalLaw::linear;
  if (spec->law == NormalLaw::hertz && t.has("normal_stiffness_MPa"))
    t.fail("normal_stiffness_MPa", "belongs to law = \"linear\"; the Hertz law takes its stiffness from [material]");
  spec->linear_stiffness_MPa = t.positive("normal_stiffness_MPa", 1e4);
  return spec;
}

void ContactModel::add_forces(World& w) {
  w.contacts.update(w.particles, w.chain, w.threads);
  if (w.contacts.generation() != generation_) refresh_coefficients(w);
  const LawVariant v = variant_of(parameters_, w.chain.count > 0 ? w.chain.friction : 0.0);
  const int key = (v.hertz ? 4 : 0) | (v.damped ? 2 : 0) | (v.friction ? 1 : 0);
  switch (key) {
    case 0:
      sum_pairs<false, false, false>(w);
      break;
    case 1:
      sum_pairs<false, false, true>(w);
      break;
    case 2:
      sum_pairs<false, true, false>(w);
      break;
    case 3:
      sum_pairs<false, true, true>(w);
      break;
    case 4:
      sum_pairs<true, false, false>(w);
      break;
    case 5:
      sum_pairs<true, false, true>(w);
      break;
    case 6:
      sum_pairs<true, true, false>(w);
      break;
    default:
      sum_pairs<true, true, true>(w);
      break;
  }
  w.contacts.forces_changed(w.record_pair_forces, w.sum_normal_forces);
}

namespace {

// The pair loop's view of the arrays and the law. Each parallel loop works on its own copy, whose
// pointers the compiler can keep in registers (a shared one would be reloaded after every store).
template <bool Hertz, bool Damped, bool Friction>
struct PairKernel {
  const std::uint32_t* __restrict first;
  const std::uint32_t* __restrict second;
  double* __restrict spring;
  double* __restrict normal_force;
  double* __restrict tangential_force;
  const double* __restrict coefficient;
  const double* __restrict inverse_radius;
  const Vec2* __restrict position;
  const Vec2* __restrict velocity;
  const double* __restrict omega;
  const double* __restrict radius;
  const double* __restrict mass;
  ContactLawParameters law;
  double friction, bead_friction;  // mu of the scene's contacts and of a bead's
  std::size_t first_bead;          // SIZE_MAX without a bead chain
  double elapsed;                  // s, World::elapsed
  bool record;                     // World::record_pair_forces
  bool sum_normal;                 // World::sum_normal_forces

  // Evaluates pair c, advances its spring and records its forces; a candidate not in contact gets zero
  // forces, and adding them leaves every sum as it was (the sums start at +0, so x + 0 = x exactly).
  // Returns the pair's normal force (N/mm, 0 out of contact).
  template <class Effect>
  __attribute__((always_inline)) inline double evaluate(std::size_t c, Effect& e, double& stiffest,
                                                        double& deepest) const {
    const std::uint32_t i = first[c], j = second[c];
    const Vec2 d = position[j] - position[i];
    const double distance = norm(d);
    const double overlap = radius[i] + radius[j] - distance;
    const Vec2 n = (1.0 / distance) * d;
    double reduced_mass = 0;
    if constexpr (Damped) reduced_mass = mass[i] * mass[j] / (mass[i] + mass[j]);
    const PairInput in{
        n,        overlap,  radius[i], radius[j], reduced_mass, coefficient[c], velocity[j] - velocity[i],
        omega[i], omega[j], elapsed};
    // A bead's contact takes the chain's friction (the beads are the last bodies, so j is the bead).
    const double mu = j >= first_bead ? bead_friction : friction;
    const PairOutput out = contact_force<Hertz, Damped, Friction>(law, mu, in, spring[c]);
    if (record) normal_force[c] = out.normal_force, tangential_force[c] = out.tangential_force;
    e.on_j = out.normal_force * n + out.tangential_force * Vec2{-n.y, n.x};
    const PairTorques t = pair_torques(radius[i], radius[j], overlap, out.tangential_force);
    e.torque_i = t.on_i;
    e.torque_j = t.on_j;
    stiffest = std::max(stiffest, out.stiffness);
    deepest = std::max(deepest, overlap * std::max(inverse_radius[i], inverse_radius[j]));
    return out.normal_force;
  }
};

// A block's positive normal forces, added in pair order (the same order in every path and on any
// thread count); a pair out of contact has +0, which a sum and the count skip alike.
// (Without a branch: on a summing step a third of the pairs is out of contact, at random.)
__attribute__((always_inline)) inline void add_normal(ContactList::NormalForceSum& s, double normal_force) {
  const bool positive = normal_force > 0;
  s.sum += positive ? normal_force : 0.0;
  s.count += positive;
}

// A block's running sums: the pairs of one i are consecutive, so i's force and torque are carried in
// registers from its first pair to its last (the same additions, in the same order, as through memory).
struct BlockSums {
  Vec2* force;
  double* torque;
  std::uint32_t current;
  Vec2 force_i;
  double torque_i;
  BlockSums(Vec2* f, double* t, std::uint32_t first)
      : force(f), torque(t), current(first), force_i(f[first]), torque_i(t[first]) {}
  void at(std::uint32_t i) {
    if (i == current) return;
    finish();
    current = i;
    force_i = force[i];
    torque_i = torque[i];
  }
  // The pair (current, j): j gets on_j, current the opposite.
  void add(std::uint32_t j, Vec2 on_j, double moment_i, double moment_j) {
    force_i -= on_j;
    torque_i += moment_i;
    force[j] += on_j;
    torque[j] += moment_j;
  }
  void finish() {
    force[current] = force_i;
    torque[current] = torque_i;
  }
};

// One block's interior pairs, four at a time in AVX2 (Hertz with friction, the law of every dense
// packing that is slow to run). Every lane runs the scalar kernel's operations in its order, each
// correctly rounded (no fused multiply-add: the build has -ffp-contract=off and this target no FMA),
// so the results are bit-identical to the scalar loop's (tested). The additions stay in order.
using v4d = double __attribute__((vector_size(32)));
using v4l = long long __attribute__((vector_size(32)));

// x and y of four Vec2s: each is one 16-byte load, two halves joined by vinsertf128 (a load and an
// arithmetic-port uop) and two unpacks (x0 x1 | x2 x3 from x0 y0 | x2 y2 and x1 y1 | x3 y3). Four
// scalars inserted one by one took three shuffles on port 5 a vector, which the pair loop was bound by.
__attribute__((target("avx2"), always_inline)) inline void gather_xy(const Vec2* a, const std::uint32_t* index, v4d& x,
                                                                     v4d& y) {
  const __m256d even =
      _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(&a[index[0]].x)), _mm_loadu_pd(&a[index[2]].x), 1);
  const __m256d odd =
      _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(&a[index[1]].x)), _mm_loadu_pd(&a[index[3]].x), 1);
  x = _mm256_unpacklo_pd(even, odd);
  y = _mm256_unpackhi_pd(even, odd);
}

// Lanes whose index is at least `bound`, as 64-bit masks, from one load of the four 32-bit indices
// (unsigned: a >= b where max(a, b) == a).
__attribute__((target("avx2"), always_inline)) inline v4l at_least(const std::uint32_t* index, std::uint32_t bound) {
  const __m128i i4 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(index));
  const __m128i at_least = _mm_cmpeq_epi32(_mm_max_epu32(i4, _mm_set1_epi32(static_cast<int>(bound))), i4);
  return reinterpret_cast<v4l>(_mm256_cvtepi32_epi64(at_least));
}

// A group's geometry: the first half of the four lanes' dependency chain (the distance's root, the
// overlap, the overlap's root), and the relative velocity its friction reads. The loop below takes the
// next group's geometry one iteration early, so that its roots run beside this group's friction: the
// loop is bound by that chain's latency, not by its instruction count (docs/performance.md). It reads
// only positions, radii and coefficients, which the loop does not write, so the bits are the same.
struct GroupGeometry {
  v4d ri, rj, nx, ny, overlap, ov, root, K, rvx, rvy;
};
template <bool Damped>
__attribute__((target("avx2"), always_inline)) inline GroupGeometry group_geometry(
    const PairKernel<true, Damped, true>& k, std::size_t c) {
  const std::uint32_t* I = k.first + c;
  const std::uint32_t* J = k.second + c;
  const v4d zero{0, 0, 0, 0};
  v4d xi, yi, xj, yj;
  gather_xy(k.position, I, xi, yi);
  gather_xy(k.position, J, xj, yj);
  const v4d dx = xj - xi, dy = yj - yi;
  GroupGeometry g;
  g.ri = v4d{k.radius[I[0]], k.radius[I[1]], k.radius[I[2]], k.radius[I[3]]};
  g.rj = v4d{k.radius[J[0]], k.radius[J[1]], k.radius[J[2]], k.radius[J[3]]};
  const v4d distance = _mm256_sqrt_pd(dx * dx + dy * dy);
  g.overlap = g.ri + g.rj - distance;
  const v4d inverse = 1.0 / distance;
  g.nx = inverse * dx, g.ny = inverse * dy;
  const v4l touching = g.overlap > zero;
  g.ov = touching ? g.overlap : zero;
  g.K = v4d{k.coefficient[c], k.coefficient[c + 1], k.coefficient[c + 2], k.coefficient[c + 3]};
  g.root = _mm256_sqrt_pd(g.ov);
  v4d vxi, vyi, vxj, vyj;
  gather_xy(k.velocity, I, vxi, vyi);
  gather_xy(k.velocity, J, vxj, vyj);
  g.rvx = vxj - vxi, g.rvy = vyj - vyi;
  return g;
}

// `cross_effects`: where this block's cross pairs' effects go, in the order of their pair index (the
// cross pass adds them to both particles later); the lanes compute them anyway.
template <bool Damped, class Effect>
__attribute__((target("avx2"), always_inline)) inline void sum_block_four_wide(
    const PairKernel<true, Damped, true>& k, std::size_t begin, std::size_t end, std::uint32_t last, Vec2* force,
    double* torque, Effect* cross_effects, double& stiffest, double& deepest,
    ContactList::NormalForceSum& block_normal_sum) {
  BlockSums sums(force, torque, k.first[begin]);
  // In registers (a reference's double may alias the forces the loop stores); written back at the end.
  ContactList::NormalForceSum normal_sum = block_normal_sum;
  const v4d zero{0, 0, 0, 0}, sign{-0.0, -0.0, -0.0, -0.0};
  v4d stiffest4{stiffest, stiffest, stiffest, stiffest}, deepest4{deepest, deepest, deepest, deepest};
  const v4d friction4{k.friction, k.friction, k.friction, k.friction};
  const v4d bead_friction4{k.bead_friction, k.bead_friction, k.bead_friction, k.bead_friction};
  // The law's numbers on locals: members of k are doubles a store to a spring or a force may alias, so
  // read through k they were loaded again after every store.
  const double elapsed = k.elapsed, tangential_ratio = k.law.tangential_stiffness_ratio,
               damping_ratio = k.law.damping_ratio;
  // Bead indices fit 32 bits, as every body's does; without a chain no lane is a bead's.
  const bool has_beads = k.first_bead <= UINT32_MAX;
  const std::uint32_t first_bead = has_beads ? static_cast<std::uint32_t>(k.first_bead) : 0;
  std::size_t c = begin;
  GroupGeometry next{};
  if (c + 4 <= end) next = group_geometry(k, c);
  for (; c + 4 <= end; c += 4) {
    const std::uint32_t* I = k.first + c;
    const std::uint32_t* J = k.second + c;
#define gather(a, idx) (v4d{(a)[(idx)[0]], (a)[(idx)[1]], (a)[(idx)[2]], (a)[(idx)[3]]})
#define load(a) (v4d{(a)[c], (a)[c + 1], (a)[c + 2], (a)[c + 3]})
    const GroupGeometry g = next;
    if (c + 8 <= end) next = group_geometry(k, c + 4);
    const v4d ri = g.ri, rj = g.rj, overlap = g.overlap, nx = g.nx, ny = g.ny, ov = g.ov, K = g.K, root = g.root;
    const v4l touching = overlap > zero;
    const v4d elastic = K * ov * root;
    const v4d stiffness = 1.5 * K * root;
    const v4d rvx = g.rvx, rvy = g.rvy;
    v4d fn = elastic;
    if constexpr (Damped) {
      const v4d mi = gather(k.mass, I), mj = gather(k.mass, J);
      const v4d reduced_mass = mi * mj / (mi + mj);
      fn -= 2.0 * damping_ratio * _mm256_sqrt_pd(reduced_mass * stiffness) * (rvx * nx + rvy * ny);
    }
    fn = fn > zero ? fn : zero;
    const v4d tx = -ny, ty = nx;
    const v4d wi = gather(k.omega, I), wj = gather(k.omega, J);
    const v4d v_t = (rvx * tx + rvy * ty) - (wi * ri + wj * rj);
    const v4d old_spring = load(k.spring);
    v4d spring = touching ? old_spring + v_t * elapsed : zero;
    const v4d kt = tangential_ratio * stiffness;
    v4d ft = -kt * spring;
    const v4l bead = has_beads ? at_least(J, first_bead) : v4l{0, 0, 0, 0};
    const v4d mu = bead ? bead_friction4 : friction4;
    const v4d cap = mu * fn;
    const v4l slides = _mm256_andnot_pd(sign, ft) > cap;
    ft = slides ? (ft > zero ? cap : -cap) : ft;
    const v4d slid = kt > zero ? -ft / kt : zero;
    spring = slides ? slid : spring;
    for (int q = 0; q < 4; ++q) k.spring[c + q] = spring[q];
    if (k.record)
      for (int q = 0; q < 4; ++q) k.normal_force[c + q] = fn[q], k.tangential_force[c + q] = ft[q];
    if (k.sum_normal)
      for (int q = 0; q < 4; ++q) add_normal(normal_sum, fn[q]);
    const v4d on_x = fn * nx + ft * tx, on_y = fn * ny + ft * ty;
    const v4d moment_i = -(ri - 0.5 * overlap) * ft, moment_j = -(rj - 0.5 * overlap) * ft;
    stiffest4 = stiffest4 < stiffness ? stiffness : stiffest4;
    // max(1/r_i, 1/r_j) is 1/min(r_i, r_j) to the bit (rounding is monotone): one division for four
    // pairs instead of two gathers of the inverse radii (gathers, not the divider, bound this loop).
    const v4d depth = overlap * (1.0 / (ri < rj ? ri : rj));
    deepest4 = deepest4 < depth ? depth : deepest4;
    for (int q = 0; q < 4; ++q) {
      sums.at(I[q]);
      if (J[q] < last)
        sums.add(J[q], {on_x[q], on_y[q]}, moment_i[q], moment_j[q]);
      else  // a cross pair: its effect for the cross pass
        *cross_effects++ = {{on_x[q], on_y[q]}, moment_i[q], moment_j[q]};
    }
#undef gather
#undef load
  }
  for (int q = 0; q < 4; ++q) stiffest = std::max(stiffest, stiffest4[q]), deepest = std::max(deepest, deepest4[q]);
  Effect e;
  for (; c < end; ++c) {
    sums.at(k.first[c]);
    if (k.second[c] >= last) {
      const double fn = k.evaluate(c, *cross_effects++, stiffest, deepest);
      if (k.sum_normal) add_normal(normal_sum, fn);
      continue;
    }
    const double fn = k.evaluate(c, e, stiffest, deepest);
    if (k.sum_normal) add_normal(normal_sum, fn);
    sums.add(k.second[c], e.on_j, e.torque_i, e.torque_j);
  }
  sums.finish();
  block_normal_sum = normal_sum;
}

template <bool Damped, class Effect>
__attribute__((target("avx2"))) void sum_block_avx2(const PairKernel<true, Damped, true>& k, std::size_t begin,
                                                    std::size_t end, std::uint32_t last, Vec2* force, double* torque,
                                                    Effect* cross_effects, double& stiffest, double& deepest,
                                                    ContactList::NormalForceSum& normal_sum) {
  sum_block_four_wide<Damped>(k, begin, end, last, force, torque, cross_effects, stiffest, deepest, normal_sum);
}

// The same instructions' four lanes with AVX-512's 32 vector registers (and its encodings): the
// four-wide loop kept about twenty values on the stack with 16.
template <bool Damped, class Effect>
__attribute__((target("avx2,avx512f,avx512vl"))) void sum_block_avx512(
    const PairKernel<true, Damped, true>& k, std::size_t begin, std::size_t end, std::uint32_t last, Vec2* force,
    double* torque, Effect* cross_effects, double& stiffest, double& deepest, ContactList::NormalForceSum& normal_sum) {
  sum_block_four_wide<Damped>(k, begin, end, last, force, torque, cross_effects, stiffest, deepest, normal_sum);
}

}  // namespace

template <bool Hertz, bool Damped, bool Friction>
void ContactModel::sum_pairs(World& w) {
  ParticleState& s = w.particles;
  ContactList& list = w.contacts;
  const PairKernel<Hertz, Damped, Friction> kernel{list.first().data(),
                                                   list.second().data(),
                                                   list.spring().data(),
                                                   list.normal_force().data(),
                                                   list.tangential_force().data(),
                                                   list.pair_cache().data(),
                                                   inverse_radius_.data(),
                                                   s.position.data(),
                                                   s.velocity.data(),
                                                   s.angular_velocity.data(),
                                                   s.radius.data(),
                                                   s.mass.data(),
                                                   parameters_,
                                                   parameters_.friction,
                                                   w.chain.friction,
                                                   w.chain.count > 0 ? w.chain.first : SIZE_MAX,
                                                   w.elapsed,
                                                   w.record_pair_forces,
                                                   w.sum_normal_forces};
  const std::uint32_t* first = kernel.first;
  const std::uint32_t* second = kernel.second;
  Vec2* force = s.force.data();
  double* torque = s.torque.data();

  // Interior pairs: each block's own particles, by one thread, in (i, j) order. The pairs of one i are
  // consecutive, so i's sum is carried in registers from its first pair to its last (the same order of
  // additions as through memory).
  const auto& block_start = list.block_start();
  const std::size_t block = list.block_size();
  const long blocks = static_cast<long>(block_start.size()) - 1;
  double stiffest = 0, deepest = 0;
  const bool avx2 = use_avx2_, avx512 = use_avx2_ && use_avx512_;
  // The cross pairs (between blocks) are evaluated with their block's, where the four-wide lanes compute
  // them anyway, into effects indexed as in cross() (ascending pair index, so a block's are consecutive);
  // they are added to each particle after its interior ones, below. An evaluation reads nothing the
  // force pass writes, so where a pair is evaluated does not change its result.
  const auto& cross = list.cross();
  cross_effects_.resize(cross.size());
  PairEffect* effects = cross_effects_.data();
  // Each thread takes a contiguous run of blocks holding an equal share of the pairs. The particles its
  // blocks touch are then about those its share of the integrator's static loop moves, and they stay in
  // its core's cache from step to step (blocks handed to whichever thread came free would move them
  // between the caches every step). The sums do not depend on which thread does a block.
  const std::size_t pairs = blocks > 0 ? block_start.back() : 0;
  std::vector<ContactList::NormalForceSum>& normal_sums = list.block_normal_sums();
  if (w.sum_normal_forces) normal_sums.assign(static_cast<std::size_t>(std::max(blocks, 0L)), {});
#pragma omp parallel num_threads(w.threads) if (w.threads > 1 && blocks > 0) reduction(max : stiffest, deepest)
  {
    const std::size_t threads = static_cast<std::size_t>(omp_get_num_threads()),
                      thread = static_cast<std::size_t>(omp_get_thread_num());
    const auto first_block_of = [&](std::size_t share) {
      if (share >= threads || blocks <= 0) return std::max(blocks, 0L);
      return static_cast<long>(std::lower_bound(block_start.begin(), block_start.end() - 1, pairs * share / threads) -
                               block_start.begin());
    };
    const long last_block = first_block_of(thread + 1);
    for (long b = first_block_of(thread); b < last_block; ++b) {
      const auto k = kernel;
      const std::size_t begin = block_start[static_cast<std::size_t>(b)],
                        end = block_start[static_cast<std::size_t>(b) + 1];
      if (begin == end) continue;
      ContactList::NormalForceSum normal_sum;
      const std::uint32_t last = static_cast<std::uint32_t>((static_cast<std::size_t>(b) + 1) * block);
      PairEffect* block_cross =
          effects + (std::lower_bound(cross.begin(), cross.end(), static_cast<std::uint32_t>(begin)) - cross.begin());
      if constexpr (Hertz && Friction) {
        if (avx2) {
          if (avx512)
            sum_block_avx512<Damped>(k, begin, end, last, force, torque, block_cross, stiffest, deepest, normal_sum);
          else
            sum_block_avx2<Damped>(k, begin, end, last, force, torque, block_cross, stiffest, deepest, normal_sum);
          if (k.sum_normal) normal_sums[static_cast<std::size_t>(b)] = normal_sum;
          continue;
        }
      }
      BlockSums sums(force, torque, first[begin]);
      PairEffect e;
      for (std::size_t c = begin; c < end; ++c) {
        sums.at(first[c]);
        if (second[c] >= last) {  // a cross pair
          const double fn = k.evaluate(c, *block_cross++, stiffest, deepest);
          if (k.sum_normal) add_normal(normal_sum, fn);
          continue;
        }
        const double fn = k.evaluate(c, e, stiffest, deepest);
        if (k.sum_normal) add_normal(normal_sum, fn);
        sums.add(second[c], e.on_j, e.torque_i, e.torque_j);
      }
      sums.finish();
      if (k.sum_normal) normal_sums[static_cast<std::size_t>(b)] = normal_sum;
    }
  }
  const auto& owners = list.cross_particles();
  const auto& start = list.cross_incident_start();
  const auto& incident = list.cross_incident();
  const long owner_count = static_cast<long>(owners.size());
#pragma omp parallel for schedule(static) num_threads(w.threads) if (w.threads > 1)
  for (long q = 0; q < owner_count; ++q) {
    const std::uint32_t p = owners[static_cast<std::size_t>(q)];
    for (std::uint32_t k = start[static_cast<std::size_t>(q)]; k < start[static_cast<std::size_t>(q) + 1]; ++k) {
      const PairEffect& e = effects[incident[k]];
      if (second[cross[incident[k]]] == p)
        force[p] += e.on_j, torque[p] += e.torque_j;
      else
        force[p] -= e.on_j, torque[p] += e.torque_i;
    }
  }
  stiffest_ = stiffest;
  deepest_ = deepest;
}

void ContactModel::refresh_coefficients(World& w) {
  ContactList& list = w.contacts;
  const ParticleState& s = w.particles;
  // Only the new pairs' (NaN: the list carries a persisting pair's value across a rebuild). In
  // parallel: serial and for every pair, it was a step's worth of one thread's time at each rebuild of
  // a 1e4-disk packing, while the other waited.
  const long pairs = static_cast<long>(list.candidate_count()), n = static_cast<long>(s.size());
  const std::uint32_t *first = list.first().data(), *second = list.second().data();
  const double* radius = s.radius.data();
  double* coefficient = list.pair_cache().data();
  const HertzContactLaw hertz = parameters_.hertz;
#pragma omp parallel for schedule(static) num_threads(w.threads) if (w.threads > 1)
  for (long c = 0; c < pairs; ++c)
    if (std::isnan(coefficient[c])) coefficient[c] = hertz_coefficient(hertz, radius[first[c]], radius[second[c]]);
  if (inverse_radius_.size() != s.size()) {
    inverse_radius_.resize(s.size());
    double* inverse = inverse_radius_.data();
#pragma omp parallel for schedule(static) num_threads(w.threads) if (w.threads > 1)
    for (long i = 0; i < n; ++i) inverse[i] = 1.0 / radius[i];
  }
  generation_ = list.generation();
}

void ContactModel::initialise(World& w) {
  for (double m : w.particles.mass) min_mass_ = std::min(min_mass_, m);
  if (w.chain.count > 0 && w.chain.friction > 0)
    mode_factor_ = std::max(1.0, 3.0 * parameters_.tangential_stiffness_ratio);
}

double ContactModel::critical_time_step(const World& w, double load_scale) const {
  double k = 0;
  if (parameters_.law == NormalLaw::linear) {
    k = parameters_.linear_stiffness_MPa;
  } else {
    double r_max = 0;
    for (double r : w.particles.radius) r_max = std::max(r_max, r);
    const double K = hertz_coefficient(parameters_.hertz, r_max, r_max);
    k = hertz_tangent_stiffness(K, hertz_overlap_for_force(K, 10 * std::max(load_scale, 1e-12)));
  }
  return k > 0 ? critical_for_stiffness(k) : INFINITY;
}

double ContactModel::current_critical_time_step(const World&) const {
  return stiffest_ > 0 ? critical_for_stiffness(stiffest_) : INFINITY;
}

void ContactModel::check_health(const World& w, const RunControls& controls) const {
  check_runaway_overlap(deepest_, w.step, controls.runaway_overlap_fraction);
}

void ContactModel::report(ModelFigures& f, const World&) const {
  f.scalars.push_back({figure::stiffest_contact_N_per_mm_per_mm, stiffest_});
  f.scalars.push_back({figure::largest_overlap_fraction, deepest_});
}

}  // namespace vac::dem
