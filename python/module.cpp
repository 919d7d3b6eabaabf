// `import vacuumatics`: the closed forms, the skin of any packing, packings and their truss forces,
// DEM scenes and the verification suite, with NumPy arrays in and out. Units as everywhere in the
// toolkit: mm, MPa, N/mm (per mm of depth), N mm/mm, rad, s.
//
// Bad input raises ValueError with the message the command line prints after "vacuumatics: error: "
// (every reader's and solver's InputError); a file that cannot be written raises it too. An input file
// or directory that is not there raises FileNotFoundError (MissingFileError).
#include <filesystem>

#include "core/input_error.hpp"
#include "python/bindings.hpp"

PYBIND11_MODULE(vacuumatics, m) {
  namespace py = pybind11;
  m.doc() =
      "vacuumatics: mechanics of vacuumatic structures (particles in an airtight skin, prestressed by a vacuum).\n"
      "Units: mm, MPa, N/mm per mm of depth, N mm/mm, rad, s. Bad input raises ValueError.";
  m.attr("__version__") = VACUUMATICS_VERSION;
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const vac::MissingFileError& e) {
      PyErr_SetString(PyExc_FileNotFoundError, e.what());
    } catch (const vac::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const std::filesystem::filesystem_error& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  vac::python::bind_calc(m);
  vac::python::bind_skin(m);
  vac::python::bind_packing(m);
  vac::python::bind_simulate(m);
  vac::python::bind_verify(m);
}
