#include "experiments/mpi_world.hpp"

#include <cstdlib>

#include <mpi.h>

#include "util/errors.hpp"

namespace agvroute::experiments {

namespace {

bool launched_by_mpirun() { return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE"); }

void finalize_at_exit() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
}

MpiWorld start() {
  MpiWorld world;
  if (!launched_by_mpirun()) return world;
  int provided = 0;
  // Rank 0's collector thread and other ranks' worker threads call MPI, one at a time.
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided) != MPI_SUCCESS)
    fail_input("mpirun", "MPI_Init_thread failed");
  std::atexit(finalize_at_exit);
  if (provided < MPI_THREAD_SERIALIZED) fail_input("mpirun", "this MPI library cannot be called from threads");
  MPI_Comm_rank(MPI_COMM_WORLD, &world.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &world.size);
  return world;
}

}  // namespace

const MpiWorld& mpi_world() {
  static const MpiWorld world = start();
  return world;
}

}  // namespace agvroute::experiments
