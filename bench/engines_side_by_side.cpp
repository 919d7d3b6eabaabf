// The two engines side by side on one large packing: wall time per particle-step of the native engine
// on 1 and 2 threads and of LAMMPS on 1 and 2 ranks, and the share of LAMMPS' step spent in our
// callback (the gather of every particle and the atmospheric pressure Model). bench/engines_side_by_side.sh
// runs all four in one go; run alone it is one configuration:
//   engines_side_by_side ENGINE THREADS [ROWS COLUMNS STEPS SKIN_INTERVAL]   (mpirun -np N: LAMMPS on N ranks)
// The scene: a hex-packed beam of ROWS x COLUMNS disks (R_p = 1 mm; default 100 x 1000 = 1e5), Hertz with
// a fixed depth, frictionless, the APM with R_s = 1 mm recomputed every SKIN_INTERVAL steps (default 1),
// Cundall damping, STEPS steps (default 200).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/input_error.hpp"
#include "dem/engine.hpp"
#include "dem/lammps/lammps_engine.hpp"
#include "dem/lammps/mpi_context.hpp"
#include "dem/scene_reader.hpp"

int main(int argc, char** argv) {
  using namespace vac::dem;
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s native|lammps THREADS [ROWS COLUMNS STEPS]\n", argv[0]);
    return 2;
  }
  const std::string engine = argv[1];
  const int threads = std::atoi(argv[2]);
  const int rows = argc > 3 ? std::atoi(argv[3]) : 100, columns = argc > 4 ? std::atoi(argv[4]) : 1000;
  const int steps = argc > 5 ? std::atoi(argv[5]) : 200;
  const int skin_interval = argc > 6 ? std::atoi(argv[6]) : 1;  // steps between skin updates
  if (started_by_mpirun() || engine == "lammps") start_mpi();
  try {
    SceneSpec spec =
        read_scene_text("[scene]\nname = \"bench\"\n[particles]\ngenerator = \"beam\"\nrows = " + std::to_string(rows) +
                            "\ncolumns = " + std::to_string(columns) +
                            "\nradius_mm = 1.0\n[material]\ndepth_mm = 2.0\n[[models]]\ntype = \"contact\"\n"
                            "law = \"hertz\"\n[[models]]\ntype = \"atmospheric_pressure\"\npressure_MPa = "
                            "0.1\nskin_radius_mm = 1.0\nupdate_interval = " +
                            std::to_string(skin_interval) +
                            "\n"
                            "[[models]]\ntype = \"damping\"\nkind = \"cundall\"\ncoefficient = 0.7\n[run]\nrelaxation "
                            "= \"none\"\nmax_steps = " +
                            std::to_string(steps) + "\nthreads = " + std::to_string(threads) + "\n",
                        "bench.toml");
    auto e = make_engine(spec, engine);
    e->snapshot();  // setup outside the timing (LAMMPS: neighbour lists, the first forces)
    const vac::dem::RunReport report = e->run();
    const double particles = static_cast<double>(spec.particles.size());
    const double per_step = report.wall_seconds / static_cast<double>(report.steps) / particles * 1e9;
    std::string callback = "-";
    if (const auto* l = dynamic_cast<const LammpsEngine*>(e.get())) {
      // The callback of the timed steps only: the setup's own call is a negligible part of it.
      callback = std::to_string(static_cast<int>(100.0 * l->callback_seconds() / report.wall_seconds + 0.5)) + " %";
    }
    if (mpi_rank() == 0)
      std::printf(
          "%-7s %s=%d  %8.0f particles  skin every %d  %4llu steps  %8.3f s  %7.1f ns/particle-step  callback %s\n",
          engine.c_str(), engine == "lammps" ? "ranks" : "threads", engine == "lammps" ? mpi_size() : threads,
          particles, skin_interval, static_cast<unsigned long long>(report.steps), report.wall_seconds, per_step,
          callback.c_str());
  } catch (const vac::InputError& error) {
    std::fprintf(stderr, "engines_side_by_side: %s\n", error.what());
    return 2;
  }
  return 0;
}
