#include "dem/lammps/mpi_context.hpp"

#include <cstdlib>

#ifdef VACUUMATICS_HAVE_LAMMPS
#include <mpi.h>
#endif

namespace vac::dem {

bool started_by_mpirun() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMI_SIZE") != nullptr ||
         std::getenv("PMIX_RANK") != nullptr;
}

#ifdef VACUUMATICS_HAVE_LAMMPS
namespace {
void finish_mpi() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
}
}  // namespace

void start_mpi() {
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (initialized) return;
  MPI_Init(nullptr, nullptr);
  std::atexit(finish_mpi);
}

int mpi_rank() {
  int initialized = 0, rank = 0;
  MPI_Initialized(&initialized);
  if (initialized) MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  return rank;
}

int mpi_size() {
  int initialized = 0, size = 1;
  MPI_Initialized(&initialized);
  if (initialized) MPI_Comm_size(MPI_COMM_WORLD, &size);
  return size;
}
#else
void start_mpi() {}
int mpi_rank() { return 0; }
int mpi_size() { return 1; }
#endif

}  // namespace vac::dem
