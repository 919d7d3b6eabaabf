// A 3D scene's frames and summary (output/run_output.hpp): the same files as in 2D, with z, vector spins,
// and forces in N (torques N mm), the units in every column name.
#include <algorithm>

#include "io/atomic_file.hpp"
#include "io/json_writer.hpp"
#include "output/run_output.hpp"

namespace vac::output {
std::vector<VectorColumn3D> vector_columns_3d(const dem::Snapshot& s) {
  std::vector<VectorColumn3D> columns;
  for (const dem::ModelFigures& m : s.models)
    for (const auto& [figure_name, v] : m.particle_vectors_3d) {
      const std::string& name = figure_name;
      auto it = std::find_if(columns.begin(), columns.end(), [&](const VectorColumn3D& c) { return c.name == name; });
      if (it == columns.end()) it = columns.insert(columns.end(), {name, std::vector<Vec3>(s.size())});
      for (std::size_t i = 0; i < s.size() && i < v.size(); ++i) it->values[i] += v[i];
    }
  return columns;
}

void write_frame_files_3d(OutputDirectory& dir, const dem::Snapshot& s, const dem::OutputOptions& options,
                          const std::string& tag, const std::string& vtk_name) {
  const dem::SpatialMotion& m = s.spatial;
  const auto vectors = vector_columns_3d(s);
  const auto scalars = scalar_columns(s);
  if (options.csv) {
    io::write_file_atomically(dir.file("particles_" + tag + ".csv"), [&](std::ostream& out) {
      out << "i,x_mm,y_mm,z_mm,r_mm,vx_mm_s,vy_mm_s,vz_mm_s,wx_rad_s,wy_rad_s,wz_rad_s";
      for (const auto& c : vectors) out << ",x_" << c.name << ",y_" << c.name << ",z_" << c.name;
      for (const auto& c : scalars) out << ',' << c.name;
      out << '\n';
      const auto three = [&](Vec3 v) {
        out << ',' << format_number(v.x) << ',' << format_number(v.y) << ',' << format_number(v.z);
      };
      for (std::size_t i = 0; i < s.size(); ++i) {
        out << i;
        three(m.position[i]);
        out << ',' << format_number(s.radius[i]);
        three(m.velocity[i]);
        three(m.angular_velocity[i]);
        for (const auto& c : vectors) three(c.values[i]);
        for (const auto& c : scalars) out << ',' << format_number(c.values[i]);
        out << '\n';
      }
    });
    io::write_file_atomically(dir.file("contacts_" + tag + ".csv"), [&](std::ostream& out) {
      out << "i,j,F_n_N,overlap_mm,fx_on_j_N,fy_on_j_N,fz_on_j_N\n";
      for (const dem::SnapshotContact& c : s.contacts)
        out << c.i << ',' << c.j << ',' << format_number(c.normal_force) << ',' << format_number(c.overlap) << ','
            << format_number(c.force_on_j_3d.x) << ',' << format_number(c.force_on_j_3d.y) << ','
            << format_number(c.force_on_j_3d.z) << '\n';
    });
  }
  if (!options.vtk) return;
  io::write_file_atomically(dir.file(vtk_name), [&](std::ostream& out) {
    // Points with radius_mm: ParaView's Point Gaussian representation (scale array radius_mm, the
    // Gaussian radius 1, "Use Scale Array") draws each as its sphere; contacts are the line cells.
    out.precision(17);
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" "
           "byte_order=\"LittleEndian\">\n<PolyData>\n"
        << "<Piece NumberOfPoints=\"" << s.size() << "\" NumberOfVerts=\"" << s.size() << "\" NumberOfLines=\""
        << s.contacts.size() << "\">\n<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (const Vec3& p : m.position) out << p.x << ' ' << p.y << ' ' << p.z << '\n';
    out << "</DataArray></Points>\n<PointData Scalars=\"radius_mm\" Vectors=\"velocity_mm_s\">\n"
        << "<DataArray type=\"Float64\" Name=\"radius_mm\" format=\"ascii\">\n";
    for (double r : s.radius) out << r << '\n';
    out << "</DataArray>\n";
    const auto vector_array = [&](const std::string& name, const std::vector<Vec3>& v) {
      out << "<DataArray type=\"Float64\" Name=\"" << name << "\" NumberOfComponents=\"3\" format=\"ascii\">\n";
      for (const Vec3& x : v) out << x.x << ' ' << x.y << ' ' << x.z << '\n';
      out << "</DataArray>\n";
    };
    vector_array("velocity_mm_s", m.velocity);
    vector_array("angular_velocity_rad_s", m.angular_velocity);
    vector_array("force_N", m.force);
    for (const auto& c : vectors) vector_array(c.name, c.values);
    for (const auto& c : scalars) {
      out << "<DataArray type=\"Float64\" Name=\"" << c.name << "\" format=\"ascii\">\n";
      for (double x : c.values) out << x << '\n';
      out << "</DataArray>\n";
    }
    out << "</PointData>\n<CellData Scalars=\"F_n_N\">\n<DataArray type=\"Float64\" Name=\"F_n_N\" format=\"ascii\">\n";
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
}

void write_summary_json_3d(const std::filesystem::path& file, const dem::Snapshot& s, const dem::RunReport& report,
                           const std::string& scene_name) {
  const auto vectors = vector_columns_3d(s);
  io::write_file_atomically(file, [&](std::ostream& out) {
    io::JsonWriter j(out);
    j.begin_object()
        .field("scene", scene_name)
        .field("engine", s.engine)
        .field("dimension", 3)
        .key("units")
        .begin_object()
        .field("length", "mm")
        .field("force", "N")
        .field("torque", "N mm")
        .field("mass", "t")
        .field("time", "s")
        .end_object()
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
        .field("mean_contact_force_N", report.residual.mean_contact_force)
        .end_object();
    std::vector<std::string> seen;
    for (const dem::ModelFigures& m : s.models)
      for (const auto& [name, v] : m.scalars)
        if (std::find(seen.begin(), seen.end(), name) == seen.end()) seen.push_back(name), j.field(name, v);
    j.key("models").begin_array();
    for (const dem::ModelFigures& m : s.models) {
      j.begin_object().field("type", m.model);
      for (const auto& [name, v] : m.scalars) j.field(name, v);
      j.end_object();
    }
    j.end_array().key("particles").begin_array();
    for (std::size_t i = 0; i < s.size(); ++i) {
      const Vec3 p = s.spatial.position[i];
      j.begin_object().field("i", i).field("x", p.x).field("y", p.y).field("z", p.z).field("r", s.radius[i]);
      for (const auto& c : vectors)
        j.key(c.name).begin_array().value(c.values[i].x).value(c.values[i].y).value(c.values[i].z).end_array();
      j.end_object();
    }
    j.end_array().key("contacts").begin_array();
    for (const dem::SnapshotContact& c : s.contacts)
      j.begin_object()
          .field("i", static_cast<long long>(c.i))
          .field("j", static_cast<long long>(c.j))
          .field("F_n_N", c.normal_force)
          .end_object();
    j.end_array().end_object();
    out << '\n';
  });
}

}  // namespace vac::output
