// kanegen fit: MPI island runner (mpi_runner.h)
#include "kanegen/fit/mpi_runner.h"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <future>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <mpi.h>

#include "kanegen/fit/pagmo_problem.h"

namespace kanegen::fit {
namespace {

enum Tag : int { kTask = 1, kResult = 2, kFailed = 3, kStop = 4, kAlive = 5, kBye = 6 };

using Clock = std::chrono::steady_clock;
constexpr auto kHeartbeat = std::chrono::seconds(1);

int world_size() {
  int n = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

void send_text(const std::string& s, int to, int tag) {
  MPI_Send(s.data(), static_cast<int>(s.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD);
}

// the message st names (probed), received
std::string receive_probed(const MPI_Status& st) {
  int n = 0;
  MPI_Get_count(&st, MPI_CHAR, &n);
  std::string s(static_cast<std::size_t>(n), '\0');
  MPI_Recv(s.data(), n, MPI_CHAR, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return s;
}

// a message of unknown length: probe, then receive it
std::string receive_text(int from, int tag, MPI_Status& st) {
  MPI_Probe(from, tag, MPI_COMM_WORLD, &st);
  return receive_probed(st);
}

// what rank 0 knows of the other ranks, by rank (rank 0 is never a worker): taken for dead, and
// when it was last heard from (a task sent counts)
struct Ranks {
  explicit Ranks(std::size_t n) : dead(n, 0), heard(n, Clock::now()) {}
  std::vector<char> dead;
  std::vector<Clock::time_point> heard;
};

// a task: "<index> <generations>\n" then the island
std::string task_text(std::size_t index, unsigned generations, const std::string& island) {
  return std::to_string(index) + " " + std::to_string(generations) + "\n" + island;
}

// One round's islands over the workers. Rank 0 keeps at most one island on each worker (a send to
// a busy worker could wait on that worker's own send of its result) and gives the next waiting
// island to whichever worker answers. An island a worker failed goes to another worker; when every
// worker has failed it the run stops. A busy worker silent for longer than the limit (it sends a
// heartbeat every second while it evolves) is taken for dead: its island goes back to the waiting
// ones and it is sent nothing more. With no worker left, rank 0 evolves the rest in threads.
class Round {
 public:
  Round(const std::vector<std::string>& islands, unsigned generations, Ranks& ranks, double silence_s)
      : islands_(islands), generations_(generations), dead_(ranks.dead), heard_(ranks.heard), silence_(silence_s),
        out_(islands.size()), failed_by_(islands.size()), task_of_(ranks.dead.size(), -1) {
    for (std::size_t i = 0; i < islands.size(); ++i) waiting_.push_back(i);
    had_workers_ = live_workers() > 0;
  }

  std::vector<std::string> run() {
    give_idle();
    while (done_ < islands_.size()) {
      if (live_workers() == 0) return evolve_rest_here();
      int flag = 0;
      MPI_Status st;
      MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
      if (flag) {
        take(st.MPI_SOURCE, st.MPI_TAG, receive_probed(st));
      } else {
        declare_silent_workers_dead();
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      }
      give_idle();
    }
    return out_;
  }

 private:
  int live_workers() const {
    int n = 0;
    for (std::size_t w = 1; w < dead_.size(); ++w) n += !dead_[w];
    return n;
  }

  bool failed_on_every_live_worker(std::size_t index) const {
    const auto& f = failed_by_[index];
    for (std::size_t w = 1; w < dead_.size(); ++w)
      if (!dead_[w] && std::find(f.begin(), f.end(), static_cast<int>(w)) == f.end()) return false;
    return true;
  }

  // the first waiting island worker w has not failed, sent to w
  void give(int w) {
    for (auto it = waiting_.begin(); it != waiting_.end(); ++it) {
      const auto& f = failed_by_[*it];
      if (std::find(f.begin(), f.end(), w) != f.end()) continue;
      send_text(task_text(*it, generations_, islands_[*it]), w, kTask);
      task_of_[w] = static_cast<long>(*it);
      heard_[w] = Clock::now();
      waiting_.erase(it);
      return;
    }
  }

  void give_idle() {
    for (std::size_t w = 1; w < dead_.size(); ++w)
      if (!dead_[w] && task_of_[w] < 0) give(static_cast<int>(w));
  }

  void take(int w, int tag, const std::string& msg) {
    heard_[w] = Clock::now();
    if (dead_[w]) return;  // late news from a worker given up: its island is done elsewhere
    if (tag == kAlive) return;
    const std::size_t nl = msg.find('\n');
    const std::size_t index = std::stoul(msg.substr(0, nl));
    task_of_[w] = -1;
    if (tag == kFailed) {
      std::fprintf(stderr, "kanegen match: rank %d failed island %zu (%s)\n", w, index, msg.substr(nl + 1).c_str());
      failed_by_[index].push_back(w);
      if (failed_on_every_live_worker(index))
        throw std::runtime_error("island " + std::to_string(index) + " failed on every worker: " + msg.substr(nl + 1));
      waiting_.push_back(index);
    } else {
      out_[index] = msg.substr(nl + 1);
      ++done_;
    }
  }

  void declare_silent_workers_dead() {
    const auto now = Clock::now();
    for (std::size_t w = 1; w < dead_.size(); ++w) {
      if (dead_[w] || task_of_[w] < 0) continue;
      const double silent = std::chrono::duration<double>(now - heard_[w]).count();
      if (silent <= silence_) continue;
      std::fprintf(stderr, "kanegen match: rank %zu silent for %.0f s, taken for dead; island %ld goes to another rank\n",
                   w, silent, task_of_[w]);
      dead_[w] = 1;
      waiting_.push_back(static_cast<std::size_t>(task_of_[w]));
      task_of_[w] = -1;
    }
  }

  std::vector<std::string> evolve_rest_here() {
    if (had_workers_)
      std::fprintf(stderr, "kanegen match: no worker rank left; rank 0 evolves the islands from now on\n");
    std::vector<std::string> rest;
    for (std::size_t i : waiting_) rest.push_back(islands_[i]);
    const std::vector<std::string> evolved = thread_runner()->evolve(rest, generations_);
    for (std::size_t k = 0; k < waiting_.size(); ++k) out_[waiting_[k]] = evolved[k];
    return out_;
  }

  const std::vector<std::string>& islands_;
  const unsigned generations_;
  std::vector<char>& dead_;
  std::vector<Clock::time_point>& heard_;
  const double silence_;
  std::vector<std::string> out_;
  std::vector<std::vector<int>> failed_by_;
  std::vector<std::size_t> waiting_;  // in order
  std::vector<long> task_of_;         // the island each worker has, -1: idle
  std::size_t done_ = 0;
  bool had_workers_ = false;  // at the round's start
};

// Every rank is sent its stop, the ones taken for dead too, and rank 0 takes in what still comes
// until each has said goodbye or has been silent for longer than the limit, counted from the stop
// (a message sent long ago need not be visible to the first probe). A rank taken for dead that was
// only slow may still be evolving its island: it says so every second, and its result is received
// (and dropped) here, else its send would wait for ever and the job never end. A worker that finds
// a stop waiting before it sends a result says goodbye instead.
std::vector<int> stop_ranks(Ranks& ranks, double silence_s) {
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);  // a send to a dead rank fails, not the job
  std::vector<char> waiting(ranks.dead.size(), 1);
  waiting[0] = 0;
  for (std::size_t r = 1; r < waiting.size(); ++r) send_text("", static_cast<int>(r), kStop);
  std::fill(ranks.heard.begin(), ranks.heard.end(), Clock::now());
  std::vector<int> silent;
  for (;;) {
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
    if (flag) {
      receive_probed(st);
      ranks.heard[st.MPI_SOURCE] = Clock::now();
      if (st.MPI_TAG == kBye) waiting[st.MPI_SOURCE] = 0;
      continue;
    }
    const auto now = Clock::now();
    bool any = false;
    for (std::size_t r = 1; r < waiting.size(); ++r) {
      if (waiting[r] && std::chrono::duration<double>(now - ranks.heard[r]).count() > silence_s) {
        waiting[r] = 0;
        silent.push_back(static_cast<int>(r));
      }
      any = any || waiting[r];
    }
    if (!any) return silent;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

class MpiRunner : public MpiIslandRunner {
 public:
  explicit MpiRunner(double silence_s) : silence_(silence_s), ranks_(static_cast<std::size_t>(world_size())) {}

  std::vector<std::string> evolve(const std::vector<std::string>& islands, unsigned generations) override {
    if (ranks_.dead.size() < 2) return thread_runner()->evolve(islands, generations);
    return Round(islands, generations, ranks_, silence_).run();
  }

  std::vector<int> stop_workers() override { return stop_ranks(ranks_, silence_); }

 private:
  double silence_;
  Ranks ranks_;
};

// fault injection for tests: KANEGEN_MPI_FAIL_ONCE=<rank> fails that rank's first task,
// KANEGEN_MPI_DIE_ONCE=<rank> kills the rank's process (SIGKILL) when its first task arrives,
// KANEGEN_MPI_STALL_ONCE=<rank>:<seconds> makes it sleep that long, silent, before its first task
bool injected_for(const char* variable, int rank) {
  const char* v = std::getenv(variable);
  return v && std::atoi(v) == rank;
}

double injected_stall_s(int rank) {
  const char* v = std::getenv("KANEGEN_MPI_STALL_ONCE");
  const char* colon = v ? std::strchr(v, ':') : nullptr;
  return colon && std::atoi(v) == rank ? std::atof(colon + 1) : 0.0;
}

// a stop from rank 0 already waiting behind the task just received: rank 0 has finished
bool stop_waiting() {
  int flag = 0;
  MPI_Iprobe(0, kStop, MPI_COMM_WORLD, &flag, MPI_STATUS_IGNORE);
  return flag != 0;
}

// a worker's last message: rank 0 waits for it after sending the stops
void say_goodbye() { send_text("", 0, kBye); }

// the island evolved in a thread while this one tells rank 0 that it is alive, at once and then
// every second
std::string evolve_with_heartbeat(const std::string& island, unsigned generations) {
  auto evolved = std::async(std::launch::async, [&] { return evolve_island(island, generations); });
  do send_text("", 0, kAlive);
  while (evolved.wait_for(kHeartbeat) != std::future_status::ready);
  return evolved.get();
}

}  // namespace

std::unique_ptr<MpiIslandRunner> mpi_runner(double silence_s) { return std::make_unique<MpiRunner>(silence_s); }

void mpi_worker_loop() {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  bool fail_next = injected_for("KANEGEN_MPI_FAIL_ONCE", rank);
  const bool die = injected_for("KANEGEN_MPI_DIE_ONCE", rank);
  double stall_s = injected_stall_s(rank);
  for (;;) {
    MPI_Status st;
    const std::string msg = receive_text(0, MPI_ANY_TAG, st);
    if (st.MPI_TAG == kTask && die) std::raise(SIGKILL);
    if (st.MPI_TAG == kTask && stall_s > 0)
      std::this_thread::sleep_for(std::chrono::duration<double>(std::exchange(stall_s, 0.0)));
    if (st.MPI_TAG == kStop || stop_waiting()) return say_goodbye();
    const std::size_t nl = msg.find('\n');
    const std::string head = msg.substr(0, nl);
    const std::size_t index = std::stoul(head);
    const unsigned generations = static_cast<unsigned>(std::stoul(head.substr(head.find(' ') + 1)));
    try {
      if (fail_next) {
        fail_next = false;
        throw std::runtime_error("injected failure (KANEGEN_MPI_FAIL_ONCE)");
      }
      const std::string evolved = evolve_with_heartbeat(msg.substr(nl + 1), generations);
      if (stop_waiting()) return say_goodbye();  // taken for dead meanwhile: rank 0 wants no result
      send_text(std::to_string(index) + "\n" + evolved, 0, kResult);
    } catch (const std::exception& e) {
      send_text(std::to_string(index) + "\n" + e.what(), 0, kFailed);
    }
  }
}

}  // namespace kanegen::fit
