#pragma once
// The MPI ranks this program runs on. Without LAMMPS (the only user of MPI here) or outside mpirun there
// is one rank, 0. `start_mpi` initialises MPI once (a singleton run when not under mpirun) and
// finalises it at exit; the LAMMPS engine calls it, and the program's main does when started by mpirun,
// so that every rank knows its number before it reads a scene.
namespace vac::dem {

void start_mpi();
bool started_by_mpirun();  // the launcher's environment (Open MPI's or PMI's rank count) is there
int mpi_rank();
int mpi_size();

}  // namespace vac::dem
