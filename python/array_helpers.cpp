#include <string>

#include "core/input_error.hpp"
#include "python/bindings.hpp"

namespace vac::python {

py::array_t<double> to_array(const std::vector<Vec2>& vectors) {
  py::array_t<double> a({static_cast<py::ssize_t>(vectors.size()), py::ssize_t{2}});
  auto out = a.mutable_unchecked<2>();
  for (std::size_t k = 0; k < vectors.size(); ++k) {
    out(static_cast<py::ssize_t>(k), 0) = vectors[k].x;
    out(static_cast<py::ssize_t>(k), 1) = vectors[k].y;
  }
  return a;
}

py::array_t<double> to_array(const std::vector<Vec3>& vectors) {
  py::array_t<double> a({static_cast<py::ssize_t>(vectors.size()), py::ssize_t{3}});
  auto out = a.mutable_unchecked<2>();
  for (std::size_t k = 0; k < vectors.size(); ++k) {
    out(static_cast<py::ssize_t>(k), 0) = vectors[k].x;
    out(static_cast<py::ssize_t>(k), 1) = vectors[k].y;
    out(static_cast<py::ssize_t>(k), 2) = vectors[k].z;
  }
  return a;
}

Packing disks_from_arrays(const DoubleArray& x, const DoubleArray& y, const DoubleArray& r) {
  if (x.ndim() != 1 || y.ndim() != 1 || r.ndim() != 1)
    throw InputError("x, y, r: give 1-D arrays (mm), not arrays of " + std::to_string(x.ndim()) + ", " +
                     std::to_string(y.ndim()) + " and " + std::to_string(r.ndim()) + " dimensions");
  if (x.size() != y.size() || x.size() != r.size())
    throw InputError("x, y, r: the arrays differ in length (" + std::to_string(x.size()) + ", " +
                     std::to_string(y.size()) + ", " + std::to_string(r.size()) + "); give one x, y and r per disk");
  Packing disks(static_cast<std::size_t>(x.size()));
  const double* px = x.data();
  const double* py_ = y.data();
  const double* pr = r.data();
  for (std::size_t k = 0; k < disks.size(); ++k) disks[k] = {{px[k], py_[k]}, pr[k]};
  return disks;
}

void add_disks(py::dict& out, const Packing& disks) {
  std::vector<double> x(disks.size()), y(disks.size()), r(disks.size());
  for (std::size_t k = 0; k < disks.size(); ++k) {
    x[k] = disks[k].centre.x;
    y[k] = disks[k].centre.y;
    r[k] = disks[k].radius;
  }
  out["x"] = to_array(x);
  out["y"] = to_array(y);
  out["r"] = to_array(r);
}

}  // namespace vac::python
