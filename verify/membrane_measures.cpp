#include "verify/membrane_measures.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

namespace vac::verify {

Circle fit_circle(const std::vector<Vec2>& p) {
  // Algebraic (Kasa) fit about the centroid: x^2 + y^2 + D x + E y + F = 0 in least squares.
  Vec2 c0;
  for (Vec2 q : p) c0 += (1.0 / static_cast<double>(p.size())) * q;
  Eigen::MatrixXd A(p.size(), 3);
  Eigen::VectorXd b(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Vec2 q = p[k] - c0;
    A(static_cast<long>(k), 0) = q.x, A(static_cast<long>(k), 1) = q.y, A(static_cast<long>(k), 2) = 1;
    b(static_cast<long>(k)) = -(q.x * q.x + q.y * q.y);
  }
  const Eigen::Vector3d s = A.colPivHouseholderQr().solve(b);
  Vec2 centre{-0.5 * s(0), -0.5 * s(1)};
  double radius = std::sqrt(std::max(0.0, dot(centre, centre) - s(2)));
  // Gauss-Newton on the distances |q - c| - r: the algebraic fit is biased for a short arc.
  for (int it = 0; it < 50; ++it) {
    Eigen::MatrixXd J(p.size(), 3);
    Eigen::VectorXd r(p.size());
    for (std::size_t k = 0; k < p.size(); ++k) {
      const Vec2 d = (p[k] - c0) - centre;
      const double dist = norm(d);
      J(static_cast<long>(k), 0) = -d.x / dist, J(static_cast<long>(k), 1) = -d.y / dist,
                              J(static_cast<long>(k), 2) = -1;
      r(static_cast<long>(k)) = dist - radius;
    }
    const Eigen::Vector3d step = J.colPivHouseholderQr().solve(-r);
    centre += Vec2{step(0), step(1)};
    radius += step(2);
    if (std::fabs(step(2)) <= 1e-15 * radius && std::hypot(step(0), step(1)) <= 1e-15 * radius) break;
  }
  double sum = 0;
  for (Vec2 q : p) {
    const double e = norm(q - c0 - centre) - radius;
    sum += e * e;
  }
  return {centre + c0, radius, std::sqrt(sum / static_cast<double>(p.size()))};
}

double FreeSpan::discrete_radius() const {
  const double x = pressure * segment / (2 * tension);
  return tension / pressure * std::sqrt(1 + x * x);
}

namespace {

// Per bead, the particles it touches (not other beads), and the normal force of each contact.
std::vector<std::vector<std::pair<std::size_t, double>>> bead_contacts(const dem::Snapshot& s, const MembraneView& m) {
  std::vector<std::vector<std::pair<std::size_t, double>>> touching(m.beads.size());
  const std::size_t end = m.first + m.beads.size();
  for (const dem::SnapshotContact& c : s.contacts) {
    const bool bi = c.i >= m.first && c.i < end, bj = c.j >= m.first && c.j < end;
    if (bi == bj) continue;
    if (bj)
      touching[c.j - m.first].push_back({c.i, c.normal_force});
    else
      touching[c.i - m.first].push_back({c.j, c.normal_force});
  }
  return touching;
}

}  // namespace

std::vector<FreeSpan> free_spans(const dem::Snapshot& s, const MembraneView& m, std::size_t min_beads) {
  const auto touching = bead_contacts(s, m);
  const std::size_t n = m.beads.size();
  std::vector<FreeSpan> spans;
  // Start the cyclic walk just after a bead that touches something (none: the whole chain is one span).
  std::size_t start = 0;
  while (start < n && touching[start].empty()) ++start;
  if (start == n) return spans;
  std::vector<std::size_t> run;
  auto close = [&] {
    if (run.size() >= min_beads) {
      FreeSpan f;
      f.beads = run;
      f.pressure = m.pressure;
      double lo = INFINITY, hi = 0;
      std::vector<Vec2> points;
      for (std::size_t k = 0; k < run.size(); ++k) {
        points.push_back(m.beads[run[k]]);
        if (k + 1 < run.size()) {
          const double t = m.tension[run[k]];
          f.tension += t / static_cast<double>(run.size() - 1);
          f.segment += m.length[run[k]] / static_cast<double>(run.size() - 1);
          lo = std::min(lo, t), hi = std::max(hi, t);
        }
      }
      f.spread = f.tension > 0 ? (hi - lo) / f.tension : 0;
      f.fit = fit_circle(points);
      spans.push_back(f);
    }
    run.clear();
  };
  for (std::size_t step = 1; step <= n; ++step) {
    const std::size_t k = (start + step) % n;
    if (touching[k].empty())
      run.push_back(k);
    else
      close();
  }
  close();
  return spans;
}

double WrappedBead::predicted_force(double pressure) const {
  double f = 0;
  for (int k = 0; k < 2; ++k) {
    const double half_sine = chord[k] / (2 * radius);
    f += tension[k] * chord[k] / (2 * radius) +
         0.5 * pressure * chord[k] * std::sqrt(std::max(0.0, 1 - half_sine * half_sine));
  }
  return f;
}

std::vector<WrappedBead> wrapped_beads(const dem::Snapshot& s, const MembraneView& m, double on_circle) {
  const auto touching = bead_contacts(s, m);
  const std::size_t n = m.beads.size();
  std::vector<WrappedBead> out;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t prev = (k + n - 1) % n, next = (k + 1) % n;
    if (touching[k].size() != 1 || touching[prev].size() != 1 || touching[next].size() != 1) continue;
    const std::size_t p = touching[k][0].first;
    if (touching[prev][0].first != p || touching[next][0].first != p) continue;
    WrappedBead w;
    w.bead = k;
    w.particle = p;
    w.contact_force = touching[k][0].second;
    w.radius = norm(m.beads[k] - s.position[p]);
    if (std::fabs(norm(m.beads[prev] - s.position[p]) - w.radius) > on_circle * w.radius ||
        std::fabs(norm(m.beads[next] - s.position[p]) - w.radius) > on_circle * w.radius)
      continue;
    w.chord[0] = m.length[prev], w.chord[1] = m.length[k];
    w.tension[0] = m.tension[prev], w.tension[1] = m.tension[k];
    out.push_back(w);
  }
  return out;
}

}  // namespace vac::verify
