#include "core/io/vtk_writer.hpp"

#include <cstdint>
#include <sstream>

#include "core/io/atomic_file.hpp"

namespace rbc::io {

void write_vti(const std::string& path, const Grid& g, double a0, const std::vector<VtkField>& fields) {
  const std::size_t N = g.nodes();
  AtomicFile file(path);
  std::ostream& o = file.stream();
  const double h = 1.0 / a0;  // node spacing in a0
  o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"1.0\" byte_order=\"LittleEndian\" "
       "header_type=\"UInt64\">\n";
  o << "<ImageData WholeExtent=\"0 " << g.nx - 1 << " 0 " << g.ny - 1 << " 0 " << g.nz - 1 << "\" Origin=\""
    << 0.5 * h << " " << (0.5 - 0.5 * g.ny) * h << " " << 0.5 * h << "\" Spacing=\"" << h << " " << h << " " << h
    << "\">\n<Piece Extent=\"0 " << g.nx - 1 << " 0 " << g.ny - 1 << " 0 " << g.nz - 1 << "\">\n<PointData>\n";
  std::uint64_t offset = 0;
  for (const auto& f : fields) {
    o << "<DataArray type=\"Float64\" Name=\"" << f.name << "\" NumberOfComponents=\"" << f.components
      << "\" format=\"appended\" offset=\"" << offset << "\"/>\n";
    offset += sizeof(std::uint64_t) + sizeof(double) * N * f.components;
  }
  o << "</PointData>\n</Piece>\n</ImageData>\n<AppendedData encoding=\"raw\">\n_";
  std::vector<double> buf;
  for (const auto& f : fields) {
    const std::uint64_t bytes = sizeof(double) * N * f.components;
    file.write(&bytes, sizeof bytes);
    if (f.components == 1) {
      file.write(f.data->data(), bytes);
    } else {  // SoA -> interleaved
      buf.resize(N * f.components);
      for (std::size_t n = 0; n < N; ++n)
        for (int c = 0; c < f.components; ++c) buf[n * f.components + c] = (*f.data)[c * N + n];
      file.write(buf.data(), bytes);
    }
  }
  o << "\n</AppendedData>\n</VTKFile>\n";
  file.commit();
}

void write_pvd(const std::string& path, const std::vector<PvdDataSet>& sets) {
  std::ostringstream pvd;
  pvd << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (const auto& d : sets)
    pvd << "<DataSet timestep=\"" << d.time << "\" part=\"" << d.part << "\" file=\"" << d.file << "\"/>\n";
  pvd << "</Collection>\n</VTKFile>\n";
  write_file_atomic(path, pvd.str());
}

}  // namespace rbc::io
