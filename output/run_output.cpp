#include "output/run_output.hpp"

#include <algorithm>
#include <cstdio>

#include "dem/figure_keys.hpp"
#include "dem/membrane_view.hpp"
#include "io/atomic_file.hpp"
#include "io/json_writer.hpp"
#include "output/figure_columns.hpp"
#include "output/network_projection.hpp"
#include "output/network_svg.hpp"

namespace vac::output {
namespace {

std::string padded(std::uint64_t step) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%09llu", static_cast<unsigned long long>(step));
  return buffer;
}

// The shortest text that reads back as the same double: 0.05, not 0.050000000000000003.
std::string exact(double v) { return format_number(v); }

void write_membrane_frame(OutputDirectory& dir, const dem::MembraneView& m, const std::string& tag, bool csv,
                          bool vtk) {
  const std::size_t n = m.beads.size();
  if (csv)
    io::write_file_atomically(dir.file("membrane_" + tag + ".csv"), [&](std::ostream& out) {
      out << "bead,particle,x_mm,y_mm,r_mm,tension_to_next_N_per_mm,length_to_next_mm,rest_length_to_next_mm\n";
      for (std::size_t k = 0; k < n; ++k)
        out << k << ',' << m.first + k << ',' << exact(m.beads[k].x) << ',' << exact(m.beads[k].y) << ','
            << exact(m.bead_radius) << ',' << exact(m.tension[k]) << ',' << exact(m.length[k]) << ','
            << exact(m.rest_length[k]) << '\n';
    });
  if (vtk)
    io::write_file_atomically(dir.file("membrane_" + tag + ".vtp"), [&](std::ostream& out) {
      // One line cell per segment, so that each carries its tension.
      out.precision(17);
      out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" "
             "byte_order=\"LittleEndian\">\n<PolyData>\n"
          << "<Piece NumberOfPoints=\"" << n << "\" NumberOfLines=\"" << n
          << "\">\n<Points><DataArray type=\"Float64\" "
          << "NumberOfComponents=\"3\" format=\"ascii\">\n";
      for (Vec2 p : m.beads) out << p.x << ' ' << p.y << " 0\n";
      out << "</DataArray></Points>\n<CellData Scalars=\"tension_N_per_mm\">\n<DataArray type=\"Float64\" "
             "Name=\"tension_N_per_mm\" "
          << "format=\"ascii\">\n";
      for (double t : m.tension) out << t << '\n';
      out << "</DataArray>\n</CellData>\n<Lines><DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
      for (std::size_t k = 0; k < n; ++k) out << k << ' ' << (k + 1) % n << '\n';
      out << "</DataArray><DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
      for (std::size_t k = 0; k < n; ++k) out << 2 * (k + 1) << '\n';
      out << "</DataArray></Lines>\n</Piece>\n</PolyData>\n</VTKFile>\n";
    });
}

}  // namespace

RunOutput::RunOutput(OutputDirectory& directory, dem::OutputOptions options) : dir_(directory), options_(options) {}

void RunOutput::write_frame(const dem::Snapshot& s) {
  last_frame_step_ = s.step;
  const std::string tag = padded(s.step);
  if (s.dimension == 3) {
    const std::string name = "frame_" + tag + ".vtp";
    write_frame_files_3d(dir_, s, options_, tag, name);
    if (options_.vtk) add_to_collection(s.time_s, name);
    return;
  }
  const auto vectors = vector_columns(s);
  const auto scalars = scalar_columns(s);
  if (options_.csv) {
    io::write_file_atomically(dir_.file("particles_" + tag + ".csv"), [&](std::ostream& out) {
      // Plain CSV: no comment line (the step is in the file name and in run.pvd), one header row.
      out << "i,x_mm,y_mm,r_mm,vx_mm_s,vy_mm_s,angle_rad";
      for (const auto& c : vectors) out << ",fx_" << c.name << ",fy_" << c.name;
      for (const auto& c : scalars) out << ',' << c.name;
      out << '\n';
      for (std::size_t i = 0; i < s.size(); ++i) {
        out << i << ',' << exact(s.position[i].x) << ',' << exact(s.position[i].y) << ',' << exact(s.radius[i]) << ','
            << exact(s.velocity[i].x) << ',' << exact(s.velocity[i].y) << ',' << exact(s.angle[i]);
        for (const auto& c : vectors) out << ',' << exact(c.values[i].x) << ',' << exact(c.values[i].y);
        for (const auto& c : scalars) out << ',' << exact(c.values[i]);
        out << '\n';
      }
    });
    io::write_file_atomically(dir_.file("contacts_" + tag + ".csv"), [&](std::ostream& out) {
      out << "i,j,F_n_N_per_mm,overlap_mm,fx_on_j_N_per_mm,fy_on_j_N_per_mm\n";
      for (const dem::SnapshotContact& c : s.contacts)
        out << c.i << ',' << c.j << ',' << exact(c.normal_force) << ',' << exact(c.overlap) << ','
            << exact(c.force_on_j.x) << ',' << exact(c.force_on_j.y) << '\n';
    });
  }
  if (const auto m = dem::membrane_view(s)) write_membrane_frame(dir_, *m, tag, options_.csv, options_.vtk);
  if (options_.vtk) {
    const std::string name = "frame_" + tag + ".vtp";
    io::write_file_atomically(dir_.file(name), [&](std::ostream& out) {
      out.precision(17);
      const std::string vectors_name = vectors.empty() ? "velocity_mm_s" : vectors.front().name;
      out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" "
             "byte_order=\"LittleEndian\">\n<PolyData>\n"
          << "<Piece NumberOfPoints=\"" << s.size() << "\" NumberOfVerts=\"" << s.size() << "\" NumberOfLines=\""
          << s.contacts.size()
          << "\">\n<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
      for (std::size_t i = 0; i < s.size(); ++i) out << s.position[i].x << ' ' << s.position[i].y << " 0\n";
      out << "</DataArray></Points>\n<PointData Scalars=\"radius_mm\" Vectors=\"" << vectors_name << "\">\n"
          << "<DataArray type=\"Float64\" Name=\"radius_mm\" format=\"ascii\">\n";
      for (double r : s.radius) out << r << '\n';
      out << "</DataArray>\n";
      auto vector_array = [&](const std::string& array, const std::vector<Vec2>& v) {
        out << "<DataArray type=\"Float64\" Name=\"" << array << "\" NumberOfComponents=\"3\" format=\"ascii\">\n";
        for (const Vec2& x : v) out << x.x << ' ' << x.y << " 0\n";
        out << "</DataArray>\n";
      };
      for (const auto& c : vectors) vector_array(c.name, c.values);
      for (const auto& c : scalars) {
        out << "<DataArray type=\"Float64\" Name=\"" << c.name << "\" format=\"ascii\">\n";
        for (double x : c.values) out << x << '\n';
        out << "</DataArray>\n";
      }
      vector_array("velocity_mm_s", s.velocity);
      out << "</PointData>\n<CellData Scalars=\"F_n_N_per_mm\">\n"
          << "<DataArray type=\"Float64\" Name=\"F_n_N_per_mm\" format=\"ascii\">\n";
      for (std::size_t i = 0; i < s.size(); ++i) out << "0\n";  // the vertex cells carry no contact force
      for (const dem::SnapshotContact& c : s.contacts) out << c.normal_force << '\n';
      out << "</DataArray>\n</CellData>\n<Verts><DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
      for (std::size_t i = 0; i < s.size(); ++i) out << i << '\n';
      out << "</DataArray><DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
      for (std::size_t i = 0; i < s.size(); ++i) out << i + 1 << '\n';
      out << "</DataArray></Verts>\n<Lines><DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
      for (const dem::SnapshotContact& c : s.contacts) out << c.i << ' ' << c.j << '\n';
      out << "</DataArray><DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
      for (std::size_t k = 0; k < s.contacts.size(); ++k) out << 2 * (k + 1) << '\n';
      out << "</DataArray></Lines>\n</Piece>\n</PolyData>\n</VTKFile>\n";
    });
    add_to_collection(s.time_s, name);
  }
}

void RunOutput::add_to_collection(double time_s, const std::string& name) {
  vtk_frames_.emplace_back(time_s, name);
  io::write_file_atomically(dir_.file("run.pvd"), [&](std::ostream& out) {
    out.precision(17);
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
    for (const auto& [t, f] : vtk_frames_) out << "<DataSet timestep=\"" << t << "\" file=\"" << f << "\"/>\n";
    out << "</Collection>\n</VTKFile>\n";
  });
}

void write_summary_json(const std::filesystem::path& file, const dem::Snapshot& s, const dem::RunReport& report,
                        const std::string& scene_name) {
  const auto vectors = vector_columns(s);
  const std::vector<Vec2> prestress = s.prestress();
  io::write_file_atomically(file, [&](std::ostream& out) {
    io::JsonWriter j(out);
    j.begin_object()
        .field("scene", scene_name)
        .field("engine", s.engine)
        .field("steps", static_cast<long long>(s.step))
        .field("time_s", s.time_s)
        .field("wall_seconds", report.wall_seconds)
        .field("converged", report.converged)
        .field("interrupted", report.interrupted)
        .key("residual")
        .begin_object()
        .field("max_relative", report.residual.max_relative)
        .field("mean_relative", report.residual.mean_relative)
        .field("max_torque_relative", report.residual.max_torque_relative)
        .field("mean_torque_relative", report.residual.mean_torque_relative)
        .field("mean_contact_force_N_per_mm", report.residual.mean_contact_force)
        .end_object();
    // Each scalar figure under its own name at the top level (the first Model to report it), and every
    // Model's figures by type.
    std::vector<std::string> seen;
    for (const dem::ModelFigures& m : s.models)
      for (const auto& [name, v] : m.scalars)
        if (std::find(seen.begin(), seen.end(), name) == seen.end()) seen.push_back(name), j.field(name, v);
    j.key("models").begin_array();
    for (const dem::ModelFigures& m : s.models) {
      j.begin_object().field("type", m.model);
      for (const auto& [name, v] : m.scalars) j.field(name, v);
      for (const auto& [name, v] : m.series) {
        j.key(name).begin_array();
        for (double x : v) j.value(x);
        j.end_array();
      }
      j.end_object();
    }
    j.end_array();
    if (const auto m = dem::membrane_view(s)) {
      j.key("membrane")
          .begin_object()
          .field("length_mm", m->total_length)
          .field(dem::figure::first_bead, static_cast<long long>(m->first));
      j.key("beads").begin_array();
      for (Vec2 p : m->beads) j.begin_object().field("x", p.x).field("y", p.y).field("r", m->bead_radius).end_object();
      j.end_array().key("tension_N_per_mm").begin_array();
      for (double t : m->tension) j.value(t);
      j.end_array().end_object();
    }
    j.key("particles").begin_array();
    for (std::size_t i = 0; i < s.size(); ++i) {
      j.begin_object()
          .field("i", i)
          .field("x", s.position[i].x)
          .field("y", s.position[i].y)
          .field("r", s.radius[i])
          .field("fx", prestress[i].x)
          .field("fy", prestress[i].y);
      for (const auto& c : vectors) j.key(c.name).begin_array().value(c.values[i].x).value(c.values[i].y).end_array();
      j.end_object();
    }
    j.end_array().key("contacts").begin_array();
    for (const dem::SnapshotContact& c : s.contacts)
      j.begin_object()
          .field("i", static_cast<long long>(c.i))
          .field("j", static_cast<long long>(c.j))
          .field("F_n", c.normal_force)
          .end_object();
    j.end_array().end_object();
    out << '\n';
  });
}

void RunOutput::finish(const dem::Snapshot& s, const dem::RunReport& report, const std::string& scene_name) {
  if (s.step != last_frame_step_) write_frame(s);
  if (s.dimension == 3) {
    write_summary_json_3d(dir_.file("summary.json"), s, report, scene_name);
    if (options_.svg)
      write_network_svg(dir_.file("network.svg"),
                        projected_network_of(s,
                                             scene_name + ": step " + std::to_string(s.step) + ", " +
                                                 std::to_string(s.contacts.size()) + " contacts",
                                             options_.projection));
    return;
  }
  write_summary_json(dir_.file("summary.json"), s, report, scene_name);
  if (options_.svg)
    write_network_svg(
        dir_.file("network.svg"), s,
        scene_name + ": step " + std::to_string(s.step) + ", " + std::to_string(s.contacts.size()) + " contacts");
}

}  // namespace vac::output
