// The cluster on MPI: rank 0 hands tasks to the other ranks' worker threads and takes their
// answers; every other rank serves (task_server.h) until rank 0 stops it. Only one thread per
// process calls MPI, and no call blocks while waiting: OpenMPI's blocking calls busy-wait and
// would take a core from the evaluations.
#include <mpi.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <list>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "base/config_reader.h"
#include "study/tasks/cluster.h"
#include "study/tasks/task_server.h"
#include "study/tasks/worker_pool.h"

namespace walkopt {
namespace {

using Clock = std::chrono::steady_clock;
enum Tag : int { kSetup = 1, kReady = 2, kTask = 3, kAnswer = 4, kStop = 5 };

bool g_started = false;
int g_rank = 0;
int g_size = 1;

bool LaunchedByMpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"}) {
    if (std::getenv(v)) return true;
  }
  return false;
}

double RankTimeoutSeconds() {
  const char* text = std::getenv("WALKOPT_RANK_TIMEOUT_S");
  if (!text) return 600;
  char* end = nullptr;
  const double value = std::strtod(text, &end);
  if (*text == '\0' || *end != '\0' || !(value > 0) || !std::isfinite(value)) {
    throw ConfigError(std::string("WALKOPT_RANK_TIMEOUT_S: expected a positive number of "
                                  "seconds, got '") +
                      text + "'");
  }
  return value;
}

// Sends without blocking: each message's bytes live until MPI has taken them, so two ranks
// sending to each other at once never wait on one another.
class Sender {
 public:
  void Send(int dest, int tag, const nlohmann::json& message) {
    pending_.emplace_back();
    Pending& p = pending_.back();
    p.bytes = ToWire(message);
    MPI_Isend(p.bytes.data(), static_cast<int>(p.bytes.size()), MPI_BYTE, dest, tag, MPI_COMM_WORLD,
              &p.request);
    Reap();
  }
  void Reap() {
    for (auto it = pending_.begin(); it != pending_.end();) {
      int done = 0;
      MPI_Test(&it->request, &done, MPI_STATUS_IGNORE);
      it = done ? pending_.erase(it) : std::next(it);
    }
  }
  void Flush() {
    while (!pending_.empty()) {
      Reap();
      if (!pending_.empty()) std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  }

 private:
  struct Pending {
    std::vector<uint8_t> bytes;
    MPI_Request request;
  };
  std::list<Pending> pending_;
};

Sender& TheSender() {
  static Sender sender;
  return sender;
}

struct Message {
  int source = 0;
  int tag = 0;
  nlohmann::json body;
};

// A message from `source` with `tag` (MPI_ANY_*), waiting at most `wait_s` for it.
std::optional<Message> Receive(int source, int tag, double wait_s) {
  const Clock::time_point until = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                     std::chrono::duration<double>(wait_s));
  while (true) {
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(source, tag, MPI_COMM_WORLD, &flag, &status);
    if (flag) {
      int count = 0;
      MPI_Get_count(&status, MPI_BYTE, &count);
      std::vector<uint8_t> bytes(static_cast<size_t>(count));
      MPI_Recv(bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
               MPI_STATUS_IGNORE);
      return Message{status.MPI_SOURCE, status.MPI_TAG, FromWire(bytes)};
    }
    TheSender().Reap();
    if (Clock::now() >= until) return std::nullopt;
    // Each probe drives OpenMPI's progress engine, a few microseconds; at 1 ms the wait costs
    // well under 1% of a core and adds at most 1 ms to an evaluation of 0.1 s and more.
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

// The other ranks hold the last setup only; Connect with the same one (a rescore's replays of
// one study) reuses it rather than rebuilding every rank's problem.
int64_t g_setup_generation = 0;
nlohmann::json g_last_setup;
std::map<int, int> g_last_capacity;
int64_t g_next_ticket = 0;

class MpiRemoteWorkers : public RemoteWorkers {
 public:
  MpiRemoteWorkers(nlohmann::json spec, int threads, int delay_ms)
      : setup_({{"spec", std::move(spec)}, {"threads", threads}, {"delay_ms", delay_ms}}),
        timeout_s_(RankTimeoutSeconds()) {
    SetUp();
  }

  int ranks() const override { return g_size - 1; }
  int slots() const override {
    int n = 0;
    for (const auto& [rank, capacity] : capacity_) n += capacity;
    return n;
  }
  bool HasFreeSlot() const override {
    for (const auto& [rank, capacity] : capacity_) {
      if (in_flight_.at(rank) < capacity) return true;
    }
    return false;
  }
  int busy() const override { return static_cast<int>(outstanding_.size()); }

  void Submit(int64_t task, const nlohmann::json& request) override {
    if (generation_ != g_setup_generation) SetUp();
    int best = -1;
    for (const auto& [rank, capacity] : capacity_) {
      const int free = capacity - in_flight_[rank];
      if (free > 0 && (best < 0 || free > capacity_[best] - in_flight_[best])) best = rank;
    }
    if (best < 0) throw std::logic_error("RemoteWorkers::Submit: no free slot");
    const int64_t ticket = g_next_ticket++;
    outstanding_[ticket] = {task, best, Clock::now()};
    ++in_flight_[best];
    TheSender().Send(best, kTask, {{"ticket", ticket}, {"request", request}});
  }

  std::optional<Answer> Poll(double wait_s) override {
    CheckHang();
    std::optional<Message> m = Receive(MPI_ANY_SOURCE, kAnswer, wait_s);
    if (!m) return std::nullopt;
    const auto it = outstanding_.find(m->body.at("ticket").get<int64_t>());
    if (it == outstanding_.end()) return std::nullopt;  // of a batch abandoned after an error
    const int64_t task = it->second.task;
    --in_flight_[it->second.rank];
    outstanding_.erase(it);
    return Answer{task, std::move(m->body.at("answer"))};
  }

 private:
  struct InFlight {
    int64_t task;
    int rank;
    Clock::time_point sent;
  };

  void SetUp() {
    in_flight_.clear();
    outstanding_.clear();
    if (g_setup_generation > 0 && setup_ == g_last_setup) {
      generation_ = g_setup_generation;
      capacity_ = g_last_capacity;
      for (const auto& [rank, capacity] : capacity_) in_flight_[rank] = 0;
      return;
    }
    generation_ = ++g_setup_generation;
    g_last_setup = nlohmann::json();  // until every rank has answered
    for (int r = 1; r < g_size; ++r) TheSender().Send(r, kSetup, setup_);
    capacity_.clear();
    for (int r = 1; r < g_size; ++r) {
      std::optional<Message> m = Receive(r, kReady, timeout_s_);
      if (!m) {
        throw std::runtime_error("rank " + std::to_string(r) + " did not answer for " +
                                 FormatSeconds() + " while setting up");
      }
      if (m->body.contains("error")) {
        throw std::runtime_error("rank " + std::to_string(r) + ": " +
                                 m->body.at("error").get<std::string>());
      }
      capacity_[r] = m->body.at("threads").get<int>();
      in_flight_[r] = 0;
    }
    g_last_setup = setup_;
    g_last_capacity = capacity_;
  }

  void CheckHang() const {
    const Clock::time_point now = Clock::now();
    for (const auto& [ticket, f] : outstanding_) {
      if (std::chrono::duration<double>(now - f.sent).count() > timeout_s_) {
        throw std::runtime_error(
            "rank " + std::to_string(f.rank) + " has not answered task " + std::to_string(f.task) +
            " for " + FormatSeconds() +
            " (WALKOPT_RANK_TIMEOUT_S); the results folder keeps its last checkpoint, --resume "
            "continues it");
      }
    }
  }

  std::string FormatSeconds() const {
    return std::to_string(static_cast<int64_t>(std::lround(timeout_s_))) + " s";
  }

  nlohmann::json setup_;
  double timeout_s_;
  int64_t generation_ = 0;
  std::map<int, int> capacity_;
  std::map<int, int> in_flight_;
  std::map<int64_t, InFlight> outstanding_;
};

// Rank 0 ended by the launcher (mpirun ends every rank when one dies): say what happened and
// what is safe, in one line. write() and _exit() are all a signal handler may call.
void OnTerminate(int) {
  static const char kMessage[] =
      "study: this launch was ended (another rank died or was killed); the results folder "
      "holds the last checkpoint: run the same command with --resume to finish it\n";
  [[maybe_unused]] const ssize_t n = ::write(2, kMessage, sizeof kMessage - 1);
  ::_exit(143);
}

}  // namespace

std::unique_ptr<RemoteWorkers> RemoteWorkers::Connect(const nlohmann::json& spec, int threads,
                                                      int eval_delay_ms) {
  if (!g_started || g_size < 2 || g_rank != 0) return nullptr;
  return std::make_unique<MpiRemoteWorkers>(spec, threads, eval_delay_ms);
}

namespace cluster {

std::optional<std::string> Start(int* argc, char*** argv) {
  if (!LaunchedByMpi()) return std::nullopt;
  int provided = 0;
  MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
  g_started = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_size);
  if (g_rank == 0 && g_size > 1) std::signal(SIGTERM, OnTerminate);
  try {
    RankTimeoutSeconds();  // a bad value is refused before anything runs, on every rank alike
  } catch (const ConfigError& e) {
    MPI_Finalize();
    g_started = false;
    return g_rank == 0 ? std::string(e.what()) : std::string();
  }
  return std::nullopt;
}

int Rank() { return g_rank; }
int Size() { return g_size; }

int Serve() {
  WorkerPool pool;
  while (true) {
    if (std::optional<Message> m = Receive(0, MPI_ANY_TAG, 0)) {
      if (m->tag == kStop) break;
      if (m->tag == kSetup) {
        TheSender().Send(0, kReady, pool.SetUp(m->body));
      } else if (m->tag == kTask) {
        pool.Push(m->body.at("ticket").get<int64_t>(), std::move(m->body.at("request")));
      }
      continue;
    }
    if (std::optional<WorkerPool::Done> done = pool.WaitForAnswer(0.001)) {
      TheSender().Send(0, kAnswer, {{"ticket", done->ticket}, {"answer", std::move(done->answer)}});
    }
  }
  pool.Shutdown();
  TheSender().Flush();
  MPI_Finalize();
  return 0;
}

void Stop() {
  if (!g_started) return;
  if (g_rank == 0) {
    for (int r = 1; r < g_size; ++r) TheSender().Send(r, kStop, nlohmann::json::object());
  }
  TheSender().Flush();
  MPI_Finalize();
  g_started = false;
}

void Abort(int exit_code) {
  if (g_started) MPI_Abort(MPI_COMM_WORLD, exit_code);
  std::_Exit(exit_code);
}

}  // namespace cluster
}  // namespace walkopt
