// kanegen fit: islands evolved on MPI ranks (OpenMPI). Rank 0 runs the optimiser; every round it
// sends each island (its algorithm and population, serialised) to a worker rank, island i to rank
// 1 + i mod (size - 1), and places the evolved islands back by index, so that the result is the
// threads' result whatever the ranks' timing. A worker whose evolution fails reports it; its island
// is given to the next worker. A worker sends a heartbeat every second while it evolves; one silent
// for longer than `silence_s` is reported and taken for dead, and its island is evolved elsewhere
// (by rank 0 itself when no worker is left); if it was only slow, what it still sends is taken in
// and dropped, so that it ends with the others. OpenMPI 4.1 has no fault-tolerant MPI: without
// `mpirun --enable-recovery` a process that dies ends the whole job (the checkpoint lets --resume
// continue it).
#pragma once

#include <memory>
#include <vector>

#include "kanegen/fit/optimiser.h"

namespace kanegen::fit {

class MpiIslandRunner : public IslandRunner {
 public:
  // tell every worker rank to stop (after the optimiser) and wait until each has said goodbye or,
  // taken for dead or not, has been silent for longer than the limit; returns the ranks that did
  // not say goodbye (dead, or hung: MPI_Finalize would wait for them)
  virtual std::vector<int> stop_workers() = 0;
};

// MPI must be initialised. Rank 0 only; with one rank the islands evolve in threads.
std::unique_ptr<MpiIslandRunner> mpi_runner(double silence_s = 60);

// the loop of ranks > 0: evolve what rank 0 sends until it says stop. The problem of the islands
// must be registered (register_problem) under the name rank 0 uses.
void mpi_worker_loop();

}  // namespace kanegen::fit
