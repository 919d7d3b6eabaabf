#include "dem/run_output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "dem/restart.hpp"
#include "io/atomic_file.hpp"
#include "io/json_writer.hpp"
#include "io/svg_writer.hpp"

namespace vac::dem {
namespace {

std::string padded(std::uint64_t step) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%09llu", static_cast<unsigned long long>(step));
  return buffer;
}

Vec2 prestress_of(const World& w, std::size_t i) { return i < w.prestress.size() ? w.prestress[i] : Vec2{}; }

}  // namespace

RunOutput::RunOutput(std::filesystem::path directory, OutputOptions options) : dir_(std::move(directory)), options_(options) {
  std::filesystem::create_directories(dir_);
}

void RunOutput::on_step(const Simulation& sim) {
  if (options_.frame_interval > 0 && sim.world().step % options_.frame_interval == 0) write_frame(sim);
}

void RunOutput::write_frame(const Simulation& sim) {
  const World& w = sim.world();
  const ParticleState& s = w.particles;
  const std::string tag = padded(w.step);
  char line[256];
  if (options_.csv) {
    io::write_file_atomically(dir_ / ("particles_" + tag + ".csv"), [&](std::ostream& out) {
      out << "# step " << w.step << ", time " << w.time << " s\ni,x_mm,y_mm,r_mm,vx_mm_s,vy_mm_s,angle_rad,fx_prestress_N_per_mm,"
             "fy_prestress_N_per_mm\n";
      for (std::size_t i = 0; i < s.size(); ++i) {
        const Vec2 p = prestress_of(w, i);
        std::snprintf(line, sizeof line, "%zu,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", i, s.position[i].x,
                      s.position[i].y, s.radius[i], s.velocity[i].x, s.velocity[i].y, s.angle[i], p.x, p.y);
        out << line;
      }
    });
    io::write_file_atomically(dir_ / ("contacts_" + tag + ".csv"), [&](std::ostream& out) {
      out << "# step " << w.step << "\ni,j,F_n_N_per_mm,overlap_mm,fx_on_j_N_per_mm,fy_on_j_N_per_mm\n";
      for (const ContactPair& c : w.contacts.pairs()) {
        std::snprintf(line, sizeof line, "%u,%u,%.17g,%.17g,%.17g,%.17g\n", c.i, c.j, c.normal_force, c.overlap,
                      c.force_on_j.x, c.force_on_j.y);
        out << line;
      }
    });
  }
  if (options_.vtk) {
    const std::string name = "frame_" + tag + ".vtp";
    io::write_file_atomically(dir_ / name, [&](std::ostream& out) {
      out.precision(17);
      const auto& pairs = w.contacts.pairs();
      out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n<PolyData>\n"
          << "<Piece NumberOfPoints=\"" << s.size() << "\" NumberOfVerts=\"" << s.size() << "\" NumberOfLines=\""
          << pairs.size() << "\">\n<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
      for (std::size_t i = 0; i < s.size(); ++i) out << s.position[i].x << ' ' << s.position[i].y << " 0\n";
      out << "</DataArray></Points>\n<PointData Scalars=\"radius_mm\" Vectors=\"prestress_N_per_mm\">\n"
          << "<DataArray type=\"Float64\" Name=\"radius_mm\" format=\"ascii\">\n";
      for (double r : s.radius) out << r << '\n';
      out << "</DataArray>\n<DataArray type=\"Float64\" Name=\"prestress_N_per_mm\" NumberOfComponents=\"3\" format=\"ascii\">\n";
      for (std::size_t i = 0; i < s.size(); ++i) out << prestress_of(w, i).x << ' ' << prestress_of(w, i).y << " 0\n";
      out << "</DataArray>\n<DataArray type=\"Float64\" Name=\"velocity_mm_s\" NumberOfComponents=\"3\" format=\"ascii\">\n";
      for (const Vec2& v : s.velocity) out << v.x << ' ' << v.y << " 0\n";
      out << "</DataArray>\n</PointData>\n<CellData Scalars=\"F_n_N_per_mm\">\n"
          << "<DataArray type=\"Float64\" Name=\"F_n_N_per_mm\" format=\"ascii\">\n";
      for (std::size_t i = 0; i < s.size(); ++i) out << "0\n";  // the vertex cells carry no contact force
      for (const ContactPair& c : pairs) out << c.normal_force << '\n';
      out << "</DataArray>\n</CellData>\n<Verts><DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
      for (std::size_t i = 0; i < s.size(); ++i) out << i << '\n';
      out << "</DataArray><DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
      for (std::size_t i = 0; i < s.size(); ++i) out << i + 1 << '\n';
      out << "</DataArray></Verts>\n<Lines><DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
      for (const ContactPair& c : pairs) out << c.i << ' ' << c.j << '\n';
      out << "</DataArray><DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
      for (std::size_t k = 0; k < pairs.size(); ++k) out << 2 * (k + 1) << '\n';
      out << "</DataArray></Lines>\n</Piece>\n</PolyData>\n</VTKFile>\n";
    });
    vtk_frames_.emplace_back(w.time, name);
    io::write_file_atomically(dir_ / "run.pvd", [&](std::ostream& out) {
      out.precision(17);
      out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
      for (const auto& [t, f] : vtk_frames_) out << "<DataSet timestep=\"" << t << "\" file=\"" << f << "\"/>\n";
      out << "</Collection>\n</VTKFile>\n";
    });
  }
}

void write_summary_json(const std::filesystem::path& file, const Simulation& sim, const RunReport& report,
                        const std::string& scene_name) {
  const World& w = sim.world();
  io::write_file_atomically(file, [&](std::ostream& out) {
    io::JsonWriter j(out);
    j.begin_object()
        .field("scene", scene_name)
        .field("steps", static_cast<long long>(w.step))
        .field("time_s", w.time)
        .field("wall_seconds", report.wall_seconds)
        .field("converged", report.converged)
        .key("residual").begin_object()
        .field("max_relative", report.residual.max_relative)
        .field("mean_relative", report.residual.mean_relative)
        .field("mean_contact_force_N_per_mm", report.residual.mean_contact_force)
        .end_object()
        .field("skin_radius_mm", w.skin_radius)
        .field("skin_length_mm", w.skin_length);
    j.key("particles").begin_array();
    for (std::size_t i = 0; i < w.particles.size(); ++i) {
      const Vec2 p = prestress_of(w, i);
      j.begin_object().field("i", i).field("x", w.particles.position[i].x).field("y", w.particles.position[i].y)
          .field("fx", p.x).field("fy", p.y).end_object();
    }
    j.end_array().key("contacts").begin_array();
    for (const ContactPair& c : w.contacts.pairs())
      j.begin_object().field("i", static_cast<long long>(c.i)).field("j", static_cast<long long>(c.j))
          .field("F_n", c.normal_force).end_object();
    j.end_array().end_object();
    out << '\n';
  });
}

void write_network_svg(const std::filesystem::path& file, const World& w) {
  const ParticleState& s = w.particles;
  io::BoundingBox box{INFINITY, INFINITY, -INFINITY, -INFINITY};
  double r_mean = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    box = {std::min(box.x_min, s.position[i].x - s.radius[i]), std::min(box.y_min, s.position[i].y - s.radius[i]),
           std::max(box.x_max, s.position[i].x + s.radius[i]), std::max(box.y_max, s.position[i].y + s.radius[i])};
    r_mean += s.radius[i] / static_cast<double>(s.size());
  }
  box = {box.x_min - r_mean, box.y_min - r_mean, box.x_max + r_mean, box.y_max + r_mean};
  io::SvgWriter svg(box, 900);
  for (std::size_t i = 0; i < s.size(); ++i) svg.circle(s.position[i].x, s.position[i].y, s.radius[i], "#bbb", "none", 0.7);
  double f_max = 0, p_max = 0;
  for (const ContactPair& c : w.contacts.pairs()) f_max = std::max(f_max, c.normal_force);
  for (const Vec2& p : w.prestress) p_max = std::max(p_max, norm(p));
  for (const ContactPair& c : w.contacts.pairs())
    if (c.normal_force > 0)
      svg.line(s.position[c.i].x, s.position[c.i].y, s.position[c.j].x, s.position[c.j].y, "black",
               0.5 + 7.5 * c.normal_force / f_max);
  for (std::size_t i = 0; i < w.prestress.size(); ++i)
    if (p_max > 0 && norm(w.prestress[i]) > 0)
      svg.arrow(s.position[i].x, s.position[i].y, 1.5 * r_mean / p_max * w.prestress[i].x,
                1.5 * r_mean / p_max * w.prestress[i].y, "red", 1.5);
  svg.text_px(10, 18, "contact forces (width ~ F_n, max " + std::to_string(f_max) + " N/mm); red: prestress");
  io::write_file_atomically(file, [&](std::ostream& out) { svg.write(out); });
}

void RunOutput::finish(const Simulation& sim, const RunReport& report, const std::string& scene_name) {
  if (options_.frame_interval == 0 || sim.world().step % options_.frame_interval != 0) write_frame(sim);
  write_summary_json(dir_ / "summary.json", sim, report, scene_name);
  if (options_.svg) write_network_svg(dir_ / "network.svg", sim.world());
  write_restart(dir_ / "state.restart", sim);
}

}  // namespace vac::dem
