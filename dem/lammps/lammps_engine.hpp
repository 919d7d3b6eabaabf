#pragma once
// The LAMMPS engine: a scene run by LAMMPS through its library interface, in memory, on every MPI rank
// of the program (mpirun -np N). dem/lammps/lammps_mapping.hpp says what LAMMPS computes and what runs
// in our callback; docs/lammps.md derives the mapping and estimates how it scales.
//
// The callback (fix external pf/callback, every step, after the pair forces): every rank gathers the
// state of all particles (position, velocity, spin, pair force and torque: MPI_Allgatherv of 9 doubles
// a particle) into a shadow World, runs the scene's other Models on it in the native engine's order
// (force Models, supports, the residual, damping), and hands back, for its own atoms, the difference
// between that net force and LAMMPS' pair force through fix external's array. fix external carries no
// torque, so the callback writes the net torque into LAMMPS' torque array itself (fix enforce2d, defined
// after it, only clears the x and y components). Every rank computes the same skin from the same
// gathered state, so the ranks agree without further messages.
//
// The residual is measured as the native engine measures it, on the net force before damping, at every
// residual_interval-th step; its scale, the mean contact force, is LAMMPS' own (compute pair/local) at the
// end of that step. Restart files are refused: LAMMPS' restart would carry its tangential history but not
// our Models' state, and a restart that drops state silently is worse than none.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "dem/engine.hpp"
#include "dem/lammps/lammps_mapping.hpp"
#include "dem/simulation.hpp"

namespace vac::dem {

// Templated on the dimension (dem/space.hpp), as the native engine: LammpsEngine for 2D scenes (dimension 2,
// fix enforce2d), LammpsEngine3D for 3D ones (dimension 3, every component of the state gathered: 16
// doubles a particle).
template <class S>
class BasicLammpsEngine final : public Engine {
public:
  using Simulation = BasicSimulation<S>;
  explicit BasicLammpsEngine(const SceneSpec& spec);
  ~BasicLammpsEngine() override;
  BasicLammpsEngine(const BasicLammpsEngine&) = delete;
  BasicLammpsEngine& operator=(const BasicLammpsEngine&) = delete;

  const char* name() const override { return "lammps"; }
  RunReport run(const RunObserver& observer) override;
  Snapshot snapshot() const override;
  bool set_control(std::string_view name, double value) override;
  void add_supports(const std::vector<std::size_t>& particles, std::uint8_t hold) override;
  void place(const std::vector<std::size_t>& particles, const std::vector<Vec2>& positions) override;
  bool restartable() const override { return false; }
  void write_restart(const std::filesystem::path& file) const override;
  void read_restart(const std::filesystem::path& file) override;
  std::string checkpoint() const override;
  void restore(const std::string& checkpoint) override;
  const char* log_file_name() const override { return "lammps.log"; }
  void set_log_file(const std::filesystem::path& file) override;

  // Wall time this rank spent in the callback (the gather and our Models) since the engine started, s.
  double callback_seconds() const { return callback_seconds_; }

private:
  static void forces_callback(void* self, std::int64_t step, int nlocal, int* ids, double** x, double** f_external);
  void on_forces(std::int64_t step, int nlocal, const int* ids, double** f_external);
  void command(const std::string& line) const;
  void place_planar(const std::vector<std::size_t>& particles, const std::vector<Vec2>& positions);  // 2D
  std::vector<SnapshotContact> contacts() const;  // collective: every rank gets all of them
  void measure_residual();                        // collective, at the end of a checked step
  void throw_if_failed() const;

  SceneSpec spec_;
  Simulation shadow_;  // the scene's Models and the gathered state they see; its contact Model only sets dt
  LammpsSetup setup_;
  void* lammps_ = nullptr;
  std::filesystem::path log_, private_log_;  // LAMMPS' log now, and the engine's own until a run names one
  mutable bool needs_setup_ = true;          // the next run must re-run LAMMPS' setup (first run, or particles placed)
  std::string failure_;                      // a Model's failure in the callback, raised after the run command returns
  std::vector<double> send_, gathered_;
  std::vector<int> counts_, offsets_;
  UnbalancedSums unbalanced_;  // the residual's numerators, taken in the callback at a checked step
  double callback_seconds_ = 0;
  double min_radius_ = INFINITY;  // mm
};

using LammpsEngine = BasicLammpsEngine<Planar>;
using LammpsEngine3D = BasicLammpsEngine<Spatial>;
extern template class BasicLammpsEngine<Planar>;
extern template class BasicLammpsEngine<Spatial>;

}  // namespace vac::dem
