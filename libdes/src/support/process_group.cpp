// The process groups of des/support/process_group.h: one process, and the world an MPI
// launcher started, joined through MPI's C interface when the build has it
// (DES_HAVE_MPI). An all-gather is two collectives, the sizes and then the bytes, each
// waited for asleep.

#include "des/support/process_group.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <thread>

#ifdef DES_HAVE_MPI
#include <mpi.h>
#endif

namespace des {

std::vector<std::size_t> ProcessGroup::owned(std::size_t count) const {
  std::vector<std::size_t> tasks;
  for (std::size_t k = 0; k < count; ++k)
    if (owner(k) == rank()) tasks.push_back(k);
  return tasks;
}

namespace {

class SingleProcess final : public ProcessGroup {
 public:
  unsigned rank() const override { return 0; }
  unsigned size() const override { return 1; }
  std::vector<std::string> all_gather(std::string_view local) const override {
    return {std::string(local)};
  }
};

// A decimal number from the environment; nullopt when unset or not one.
std::optional<unsigned> environment_number(const char* name) {
  const char* text = std::getenv(name);
  if (!text || *text < '0' || *text > '9') return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const unsigned long value = std::strtoul(text, &end, 10);
  if (*end != '\0' || errno != 0 || value > UINT_MAX) return std::nullopt;
  return static_cast<unsigned>(value);
}

}  // namespace

const ProcessGroup& single_process() {
  static const SingleProcess group;
  return group;
}

Launch launch_from_environment() {
  // Open MPI's mpirun sets OMPI_COMM_WORLD_*; MPICH's Hydra and srun --mpi=pmi2 set
  // PMI_*; a PMIx launcher (Open MPI 5, srun --mpi=pmix) sets PMIX_RANK.
  Launch launch;
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
    if (!std::getenv(name)) continue;
    launch.launched = true;
    if (launch.size == 0) launch.size = environment_number(name).value_or(0);
  }
  for (const char* name : {"OMPI_COMM_WORLD_RANK", "PMI_RANK", "PMIX_RANK"}) {
    if (!std::getenv(name)) continue;
    launch.launched = true;
    if (launch.rank == 0) launch.rank = environment_number(name).value_or(0);
  }
  return launch;
}

#ifdef DES_HAVE_MPI

bool mpi_built() { return true; }

namespace {
void check(int code, const char* call) {
  if (code == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  if (MPI_Error_string(code, text, &length) != MPI_SUCCESS) length = 0;
  throw std::runtime_error(std::string(call) + " failed: " +
                           (length > 0 ? std::string(text, static_cast<std::size_t>(length))
                                       : "MPI error " + std::to_string(code)));
}
// Waits for `request` without holding a core. A process that has finished its share
// would otherwise spin in MPI's progress loop until the last one arrives, and on a
// shared machine take the CPU from those still computing. The pauses grow from 10 us to
// 2 ms, a delay no collective of ours notices.
void wait_sleeping(MPI_Request& request, const char* call) {
  std::chrono::microseconds pause(10);
  for (;;) {
    int done = 0;
    check(MPI_Test(&request, &done, MPI_STATUS_IGNORE), call);
    if (done) return;
    std::this_thread::sleep_for(pause);
    pause = std::min(2 * pause, std::chrono::microseconds(2000));
  }
}
}  // namespace

// Undoes what the constructor did, also when it throws half way.
struct ProcessWorld::Mpi {
  MPI_Comm comm = MPI_COMM_NULL;
  bool finalize = false;  // MPI was initialised here

  ~Mpi() {
    if (comm != MPI_COMM_NULL) MPI_Comm_free(&comm);
    if (finalize) MPI_Finalize();
  }
};

ProcessWorld::ProcessWorld() {
  if (!launch_from_environment().launched) return;
  int initialised = 0, finalised = 0;
  check(MPI_Initialized(&initialised), "MPI_Initialized");
  check(MPI_Finalized(&finalised), "MPI_Finalized");
  if (finalised) throw std::logic_error("ProcessWorld: MPI is finalised (one world per process)");
  mpi_ = std::make_unique<Mpi>();
  if (!initialised) {
    // Worker threads compute and only this thread calls MPI, which FUNNELED allows.
    int provided = 0;
    check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
    mpi_->finalize = true;
    if (provided < MPI_THREAD_FUNNELED)
      throw std::runtime_error("MPI_Init_thread: this MPI cannot run beside worker threads "
                               "(no MPI_THREAD_FUNNELED)");
    // The world is this process's own then, and its errors should throw, not end it.
    check(MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN), "MPI_Comm_set_errhandler");
  }
  // A communicator of our own, so that a host program's messages never meet ours.
  check(MPI_Comm_dup(MPI_COMM_WORLD, &mpi_->comm), "MPI_Comm_dup");
  check(MPI_Comm_set_errhandler(mpi_->comm, MPI_ERRORS_RETURN), "MPI_Comm_set_errhandler");
  int rank = 0, size = 1;
  check(MPI_Comm_rank(mpi_->comm, &rank), "MPI_Comm_rank");
  check(MPI_Comm_size(mpi_->comm, &size), "MPI_Comm_size");
  rank_ = static_cast<unsigned>(rank);
  size_ = static_cast<unsigned>(size);
}

std::vector<std::string> ProcessWorld::all_gather(std::string_view local) const {
  if (!mpi_) return {std::string(local)};
  // MPI counts bytes in int.
  if (local.size() > static_cast<std::size_t>(INT_MAX))
    throw std::runtime_error("all_gather: more than INT_MAX bytes from one rank");
  const int mine = static_cast<int>(local.size());
  std::vector<int> counts(size_), offsets(size_);
  MPI_Request request;
  check(MPI_Iallgather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, mpi_->comm, &request),
        "MPI_Iallgather");
  wait_sleeping(request, "MPI_Iallgather");
  long long total = 0;
  for (unsigned r = 0; r < size_; ++r) {
    offsets[r] = static_cast<int>(total);
    total += counts[r];
    // Every rank sees the same counts, so every rank throws here alike.
    if (total > INT_MAX) throw std::runtime_error("all_gather: more than INT_MAX bytes in all");
  }
  std::string bytes(static_cast<std::size_t>(total), '\0');
  check(MPI_Iallgatherv(local.data(), mine, MPI_BYTE, bytes.data(), counts.data(),
                        offsets.data(), MPI_BYTE, mpi_->comm, &request),
        "MPI_Iallgatherv");
  wait_sleeping(request, "MPI_Iallgatherv");
  std::vector<std::string> gathered;
  for (unsigned r = 0; r < size_; ++r)
    gathered.push_back(bytes.substr(static_cast<std::size_t>(offsets[r]),
                                    static_cast<std::size_t>(counts[r])));
  return gathered;
}

void ProcessWorld::abort(int code) const {
  std::fflush(nullptr);
  if (mpi_) MPI_Abort(mpi_->comm, code);
  std::_Exit(code);
}

#else

bool mpi_built() { return false; }

struct ProcessWorld::Mpi {};

ProcessWorld::ProcessWorld() {
  const Launch launch = launch_from_environment();
  if (launch.size > 1 || launch.rank > 0)
    throw std::runtime_error(
        "started by an MPI launcher as one of several processes, but built without MPI "
        "(DES_MPI, docs/install.md): each would do all the work alone; run one process "
        "with threads instead");
}

std::vector<std::string> ProcessWorld::all_gather(std::string_view local) const {
  return {std::string(local)};
}

void ProcessWorld::abort(int code) const {
  std::fflush(nullptr);
  std::_Exit(code);
}

#endif

ProcessWorld::~ProcessWorld() = default;

}  // namespace des
