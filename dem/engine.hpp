#pragma once
// The engine seam: an engine takes a scene spec, runs it, and answers in Snapshots. The native engine
// (dem/native_engine.hpp) is this toolkit's own DEM; others (LAMMPS) plug in through make_engine's
// table. Outputs, verify/ and the protocols use only this interface.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "dem/scene_spec.hpp"
#include "dem/snapshot.hpp"

namespace vac::dem {

struct RunProgress {
  std::uint64_t step = 0, first_step = 0, max_steps = 0;
  Residual residual;  // of the last residual check
};

// What a caller watches during a run. Every callback may be empty.
struct RunObserver {
  std::uint64_t frame_interval = 0;  // steps between on_frame calls; 0: none during the run
  std::function<void(const Snapshot&)> on_frame;
  std::function<void(const RunProgress&)> on_progress;  // after every step
  // true: stop at the end of this step (the native engine takes one whole step more where this one left
  // the pair forces unrecorded, dem/simulation.hpp)
  std::function<bool()> stop_requested;
};

class Engine {
public:
  virtual ~Engine() = default;
  virtual const char* name() const = 0;
  // Runs until relaxed, or for the scene's max_steps (exactly, with relaxation "none").
  virtual RunReport run(const RunObserver& observer = {}) = 0;
  virtual Snapshot snapshot() const = 0;

  // A protocol's changes to a running scene.
  // Sets a named control on every Model that takes it ("load_factor" of the point loads); false if none did.
  virtual bool set_control(std::string_view name, double value) = 0;
  // Holds degrees of freedom of more particles from now on, their reactions reported like a supports Model's.
  virtual void add_supports(const std::vector<std::size_t>& particles, std::uint8_t hold) = 0;
  // Places particles (held ones, moved by a displacement-controlled protocol).
  virtual void place(const std::vector<std::size_t>& particles, const std::vector<Vec2>& positions) = 0;

  // The engine's own log (LAMMPS'): its file name in a run's output directory, or nullptr (the native
  // engine has none); set_log_file starts it there.
  virtual const char* log_file_name() const { return nullptr; }
  virtual void set_log_file(const std::filesystem::path& /*file*/) {}

  // Restart: everything the next step reads. A file from another scene, or a damaged one, is refused.
  // An engine that is not restartable refuses all four with InputError, naming why.
  virtual bool restartable() const { return true; }
  virtual void write_restart(const std::filesystem::path& file) const = 0;
  virtual void read_restart(const std::filesystem::path& file) = 0;
  // The same in memory: a state to return to (a protocol's bisection tries a level from it, again and again).
  virtual std::string checkpoint() const = 0;
  virtual void restore(const std::string& checkpoint) = 0;
};

// The engine the scene names (spec.engine), or `engine` when not empty. InputError for an engine that
// is unknown or not built into this program, naming what is missing.
std::unique_ptr<Engine> make_engine(const SceneSpec& spec, std::string_view engine = {});
std::vector<std::string> engine_names();  // the engines this build can run

}  // namespace vac::dem
