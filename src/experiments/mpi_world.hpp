#pragma once
// The MPI world an experiment runs in (Open MPI, C bindings): launched by `mpirun -n N`, each
// of the N ranks takes its share of every job list (resumable_csv.hpp) and rank 0 writes the
// files; launched without mpirun, MPI is never initialised and there is one rank.
//
// MPI is initialised only when the environment says mpirun started the process
// (OMPI_COMM_WORLD_SIZE or PMI_SIZE set): MPI_Init allocates memory it never frees, which a
// leak-checking build would report for every other command. It is finalised at exit.
namespace agvroute::experiments {

struct MpiWorld {
  int rank = 0;
  int size = 1;
  bool active() const { return size > 1; }
  bool root() const { return rank == 0; }
};

// Initialises MPI on the first call when launched by mpirun; the same world afterwards.
const MpiWorld& mpi_world();

}  // namespace agvroute::experiments
