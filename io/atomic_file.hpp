#pragma once
// Writes a file so that a reader never sees half of it and a failure never destroys the old one:
// the content goes to "<path>.tmp.<pid>" in the same directory, and only a complete, flushed file is
// renamed over the target (rename is atomic within one file system).
#include <filesystem>
#include <functional>
#include <ostream>

#include "core/input_error.hpp"

namespace vac::io {

// An output file that cannot be written (a missing directory, no permission, a full disk). It is bad
// input, naming the file: the user's path is the cause.
class OutputError : public InputError {
public:
  using InputError::InputError;
};

// Calls write(stream); on success renames into place. On any exception (or a stream error) the
// temporary file is removed, the target is left untouched, and the exception propagates (OutputError
// for the file system's own failures).
void write_file_atomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write);

}  // namespace vac::io
