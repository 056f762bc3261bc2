// kanegen fit: MPI island runner (mpi_runner.h)
#include "kanegen/fit/mpi_runner.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include <mpi.h>

#include "kanegen/fit/pagmo_problem.h"

namespace kanegen::fit {
namespace {

enum Tag : int { kTask = 1, kResult = 2, kFailed = 3, kStop = 4 };

int world_size() {
  int n = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

void send_text(const std::string& s, int to, int tag) {
  MPI_Send(s.data(), static_cast<int>(s.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD);
}

// a message of unknown length: probe, then receive it
std::string receive_text(int from, int tag, MPI_Status& st) {
  MPI_Probe(from, tag, MPI_COMM_WORLD, &st);
  int n = 0;
  MPI_Get_count(&st, MPI_CHAR, &n);
  std::string s(static_cast<std::size_t>(n), '\0');
  MPI_Recv(s.data(), n, MPI_CHAR, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return s;
}

// a task: "<index> <generations>\n" then the island
std::string task_text(std::size_t index, unsigned generations, const std::string& island) {
  return std::to_string(index) + " " + std::to_string(generations) + "\n" + island;
}

// rank 0 keeps at most one island on each worker (a send to a busy worker could wait on that
// worker's own send of its result), the next waiting island to whichever worker answers; an island
// a worker failed goes to another worker, and when every worker has failed it the run stops
class MpiRunner : public IslandRunner {
 public:
  std::vector<std::string> evolve(const std::vector<std::string>& islands, unsigned generations) override {
    const int size = world_size();
    if (size < 2) return thread_runner()->evolve(islands, generations);
    const int workers = size - 1;
    std::vector<std::string> out(islands.size());
    std::vector<std::vector<int>> failed_by(islands.size());
    std::vector<std::size_t> waiting;  // in order
    for (std::size_t i = 0; i < islands.size(); ++i) waiting.push_back(i);
    std::vector<char> busy(size, 0);
    std::size_t done = 0;
    // the first waiting island worker w has not failed, sent to w
    auto give = [&](int w) {
      for (auto it = waiting.begin(); it != waiting.end(); ++it) {
        const auto& f = failed_by[*it];
        if (std::find(f.begin(), f.end(), w) != f.end()) continue;
        send_text(task_text(*it, generations, islands[*it]), w, kTask);
        busy[w] = 1;
        waiting.erase(it);
        return;
      }
    };
    for (int w = 1; w <= workers; ++w) give(w);
    while (done < islands.size()) {
      MPI_Status st;
      const std::string msg = receive_text(MPI_ANY_SOURCE, MPI_ANY_TAG, st);
      const std::size_t nl = msg.find('\n');
      const std::size_t index = std::stoul(msg.substr(0, nl));
      busy[st.MPI_SOURCE] = 0;
      if (st.MPI_TAG == kFailed) {
        std::fprintf(stderr, "kanegen match: rank %d failed island %zu (%s)\n", st.MPI_SOURCE, index,
                     msg.substr(nl + 1).c_str());
        failed_by[index].push_back(st.MPI_SOURCE);
        if (static_cast<int>(failed_by[index].size()) >= workers)
          throw std::runtime_error("island " + std::to_string(index) + " failed on every worker: " + msg.substr(nl + 1));
        waiting.push_back(index);
      } else {
        out[index] = msg.substr(nl + 1);
        ++done;
      }
      for (int w = 1; w <= workers; ++w)
        if (!busy[w]) give(w);
    }
    return out;
  }
};

}  // namespace

std::unique_ptr<IslandRunner> mpi_runner() { return std::make_unique<MpiRunner>(); }

void mpi_worker_loop() {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  // fault injection for tests: KANEGEN_MPI_FAIL_ONCE=<rank> fails that rank's first task
  const char* fail = std::getenv("KANEGEN_MPI_FAIL_ONCE");
  bool fail_next = fail && std::atoi(fail) == rank;
  for (;;) {
    MPI_Status st;
    const std::string msg = receive_text(0, MPI_ANY_TAG, st);
    if (st.MPI_TAG == kStop) return;
    const std::size_t nl = msg.find('\n');
    const std::string head = msg.substr(0, nl);
    const std::size_t index = std::stoul(head);
    const unsigned generations = static_cast<unsigned>(std::stoul(head.substr(head.find(' ') + 1)));
    try {
      if (fail_next) {
        fail_next = false;
        throw std::runtime_error("injected failure (KANEGEN_MPI_FAIL_ONCE)");
      }
      send_text(std::to_string(index) + "\n" + evolve_island(msg.substr(nl + 1), generations), 0, kResult);
    } catch (const std::exception& e) {
      send_text(std::to_string(index) + "\n" + e.what(), 0, kFailed);
    }
  }
}

void mpi_stop_workers() {
  for (int r = 1; r < world_size(); ++r) send_text("", r, kStop);
}

}  // namespace kanegen::fit
