// Does this machine's OpenMPI let a job go on when one of its processes dies? Rank 1 kills itself
// (SIGKILL) after MPI_Init; rank 0 waits a second and finalises, without the barrier at the start
// of MPI_Finalize, as kanegen does. Under `mpirun --enable-recovery` the job should then end; mpi_test.sh runs this under a timeout before the cases in
// which a worker dies, so that a machine whose OpenMPI cannot do it skips them with a message.
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <thread>

#include <mpi.h>

int main(int argc, char** argv) {
  setenv("OMPI_MCA_async_mpi_finalize", "1", 0);
  MPI_Init(&argc, &argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 1) std::raise(SIGKILL);
  std::this_thread::sleep_for(std::chrono::seconds(1));
  MPI_Finalize();
  return 0;
}
