#include "dem/restart.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "analytic/input_error.hpp"
#include "dem/pressure_model.hpp"
#include "io/atomic_file.hpp"

namespace vac::dem {
namespace {

std::string hex(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%a", v);
  return b;
}

PressureModel* pressure_model_of(const Simulation& sim) {
  for (const auto& m : sim.models())
    if (auto* p = dynamic_cast<PressureModel*>(m.get())) return p;
  return nullptr;
}

class Reader {
public:
  Reader(const std::filesystem::path& f) : file_(f), in_(f) {
    if (!in_) throw InputError(f.string() + ": cannot open the restart file");
  }
  std::istringstream line(const char* expected) {
    std::string l;
    if (!std::getline(in_, l)) fail(std::string("ended early, expected ") + expected);
    ++number_;
    std::istringstream s(l);
    std::string word;
    s >> word;
    if (word != expected) fail("expected '" + std::string(expected) + "', found '" + word + "'");
    return s;
  }
  std::istringstream data() {
    std::string l;
    if (!std::getline(in_, l)) fail("ended early");
    ++number_;
    return std::istringstream(l);
  }
  double value(std::istringstream& s) {
    std::string w;
    if (!(s >> w)) fail("a value is missing");
    char* end = nullptr;
    const double v = std::strtod(w.c_str(), &end);
    if (end != w.c_str() + w.size()) fail("'" + w + "' is not a number");
    return v;
  }
  [[noreturn]] void fail(const std::string& what) {
    throw InputError(file_.string() + ":" + std::to_string(number_) + ": " + what);
  }

private:
  std::filesystem::path file_;
  std::ifstream in_;
  int number_ = 0;
};

}  // namespace

void write_restart(const std::filesystem::path& file, const Simulation& sim) {
  const World& w = sim.world();
  const ParticleState& s = w.particles;
  const PressureModel* pm = pressure_model_of(sim);
  io::write_file_atomically(file, [&](std::ostream& out) {
    out << "vacuumatics-restart 1\n";
    out << "clock " << w.step << ' ' << hex(w.time) << ' ' << hex(w.time_step) << ' ' << hex(sim.initial_time_step()) << '\n';
    out << "fire " << hex(sim.fire().time_step) << ' ' << hex(sim.fire().alpha) << ' ' << sim.fire().positive_steps << '\n';
    out << "skin " << hex(pm ? pm->current_radius() : 0) << ' ' << hex(pm ? pm->target_length() : 0) << ' '
        << hex(w.skin_radius) << ' ' << hex(w.skin_length) << '\n';
    out << "health " << hex(w.stiffest_contact) << ' ' << hex(w.largest_overlap_fraction) << '\n';
    out << "residual " << hex(sim.residual().max_relative) << ' ' << hex(sim.residual().mean_relative) << ' '
        << hex(sim.residual().mean_contact_force) << '\n';
    out << "particles " << s.size() << '\n';
    for (std::size_t i = 0; i < s.size(); ++i) {
      const Vec2 p = i < w.prestress.size() ? w.prestress[i] : Vec2{};
      const double pt = i < w.prestress_torque.size() ? w.prestress_torque[i] : 0.0;
      const Vec2 r = i < w.reaction.size() ? w.reaction[i] : Vec2{};
      out << hex(s.position[i].x) << ' ' << hex(s.position[i].y) << ' ' << hex(s.velocity[i].x) << ' ' << hex(s.velocity[i].y)
          << ' ' << hex(s.angle[i]) << ' ' << hex(s.angular_velocity[i]) << ' ' << hex(s.force[i].x) << ' '
          << hex(s.force[i].y) << ' ' << hex(s.torque[i]) << ' ' << hex(p.x) << ' ' << hex(p.y) << ' ' << hex(pt) << ' '
          << hex(r.x) << ' ' << hex(r.y) << '\n';
    }
    out << "contacts " << w.contacts.pairs().size() << '\n';
    for (const ContactPair& c : w.contacts.pairs())
      out << c.i << ' ' << c.j << ' ' << hex(c.tangential_spring.x) << ' ' << hex(c.tangential_spring.y) << ' '
          << hex(c.normal.x) << ' ' << hex(c.normal.y) << ' ' << hex(c.overlap) << ' ' << hex(c.normal_force) << ' '
          << hex(c.force_on_j.x) << ' ' << hex(c.force_on_j.y) << ' ' << hex(c.torque_on_i) << ' ' << hex(c.torque_on_j)
          << '\n';
  });
}

void read_restart(const std::filesystem::path& file, Simulation& sim) {
  Reader r(file);
  {
    auto s = r.line("vacuumatics-restart");
    int version = 0;
    s >> version;
    if (version != 1) r.fail("unknown restart version");
  }
  World& w = sim.world();
  auto clock = r.line("clock");
  if (!(clock >> w.step)) r.fail("the step count is missing");
  w.time = r.value(clock);
  w.time_step = r.value(clock);
  const double initial = r.value(clock);
  auto fire = r.line("fire");
  FireState f;
  f.time_step = r.value(fire);
  f.alpha = r.value(fire);
  if (!(fire >> f.positive_steps)) r.fail("FIRE's step count is missing");
  auto skin = r.line("skin");
  const double radius = r.value(skin), target = r.value(skin);
  w.skin_radius = r.value(skin);
  w.skin_length = r.value(skin);
  auto health = r.line("health");
  w.stiffest_contact = r.value(health);
  w.largest_overlap_fraction = r.value(health);
  auto res = r.line("residual");
  Residual residual;
  residual.max_relative = r.value(res);
  residual.mean_relative = r.value(res);
  residual.mean_contact_force = r.value(res);
  auto head = r.line("particles");
  std::size_t n = 0;
  head >> n;
  ParticleState& s = w.particles;
  if (n != s.size()) r.fail("it holds " + std::to_string(n) + " particles, the scene " + std::to_string(s.size()));
  w.prestress.assign(n, {});
  w.prestress_torque.assign(n, 0);
  w.reaction.assign(n, {});
  for (std::size_t i = 0; i < n; ++i) {
    auto d = r.data();
    s.position[i] = {r.value(d), r.value(d)};
    s.velocity[i] = {r.value(d), r.value(d)};
    s.angle[i] = r.value(d);
    s.angular_velocity[i] = r.value(d);
    s.force[i] = {r.value(d), r.value(d)};
    s.torque[i] = r.value(d);
    w.prestress[i] = {r.value(d), r.value(d)};
    w.prestress_torque[i] = r.value(d);
    w.reaction[i] = {r.value(d), r.value(d)};
  }
  auto ch = r.line("contacts");
  std::size_t m = 0;
  ch >> m;
  std::vector<ContactPair> pairs(m);
  for (ContactPair& c : pairs) {
    auto d = r.data();
    if (!(d >> c.i >> c.j) || c.i >= n || c.j >= n) r.fail("a contact's particle indices are missing or out of range");
    c.tangential_spring = {r.value(d), r.value(d)};
    c.normal = {r.value(d), r.value(d)};
    c.overlap = r.value(d);
    c.normal_force = r.value(d);
    c.force_on_j = {r.value(d), r.value(d)};
    c.torque_on_i = r.value(d);
    c.torque_on_j = r.value(d);
  }
  w.contacts.restore(std::move(pairs), n);
  if (PressureModel* pm = pressure_model_of(sim)) pm->restore(radius, target);
  sim.restore_clock(f, initial, residual);
}

}  // namespace vac::dem
