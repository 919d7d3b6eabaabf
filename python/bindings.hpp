#pragma once
// The Python module `vacuumatics`: each file binds one part of the toolkit, and shares these helpers
// for NumPy arrays. Every loop over elements runs here in C++, never in Python.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <string>
#include <vector>

#include "core/disk.hpp"
#include "core/vec2.hpp"
#include "core/vec3.hpp"

namespace vac::python {
namespace py = pybind11;

using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

void bind_calc(py::module_& m);
void bind_skin(py::module_& m);
void bind_packing(py::module_& m);
void bind_simulate(py::module_& m);
void bind_verify(py::module_& m);

// A 1-D array of the values (copied: the caller's vector may go out of scope).
template <class T>
py::array_t<T> to_array(const std::vector<T>& values) {
  py::array_t<T> a(static_cast<py::ssize_t>(values.size()));
  T* out = a.mutable_data();
  for (std::size_t k = 0; k < values.size(); ++k) out[k] = values[k];
  return a;
}

// An (n, 2) array of the vectors' x and y.
py::array_t<double> to_array(const std::vector<Vec2>& vectors);  // (n, 2)
py::array_t<double> to_array(const std::vector<Vec3>& vectors);  // (n, 3): a 3D scene's

// Disks from equally long 1-D arrays x, y, r (mm). ValueError naming the arrays when they differ in
// length or are not 1-D.
Packing disks_from_arrays(const DoubleArray& x, const DoubleArray& y, const DoubleArray& r);

// The disks as the dict entries x, y, r (mm) of `out`.
void add_disks(py::dict& out, const Packing& disks);

}  // namespace vac::python
