#pragma once
// The message of the InputError a call throws, or "(no error)": for tests that look for the name of the
// input a refusal names.
#include <string>

#include "core/input_error.hpp"

namespace vac::test {

template <class F>
std::string input_error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace vac::test
