#pragma once
// The processes one computation is spread over: this one's rank, the owner of each task
// index (dealt out in turn) and an all-gather of one byte string per rank. The MPI
// world when an MPI launcher started the process and the build has MPI, else one
// process. An all-gather costs O(total bytes) on every rank.

#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "des/support/byte_codec.h"
#include "des/support/splitmix64.h"

namespace des {

class ProcessGroup {
 public:
  virtual ~ProcessGroup() = default;
  virtual unsigned rank() const = 0;
  virtual unsigned size() const = 0;
  /// Every rank's `local`, in rank order, on every rank. Collective: each rank calls it
  /// the same number of times, in the same order among its collectives.
  virtual std::vector<std::string> all_gather(std::string_view local) const = 0;

  /// The rank that computes task `k`. Tasks are dealt in rounds of `size`, one to each
  /// rank, task k to rank (k + r) mod size for a key r of its round. Neighbouring tasks
  /// tend to cost alike (one region's labels), so each rank gets its share of every
  /// costly stretch, where blocks could hand one rank all the slow ones; the turn by r
  /// keeps a period of the costs (a costly label every fourth task) from falling to one
  /// rank, as it would under k mod size.
  unsigned owner(std::size_t k) const {
    const std::size_t n = size();
    return static_cast<unsigned>((k % n + splitmix64(k / n) % n) % n);
  }
  /// The tasks below `count` whose owner is this rank, ascending.
  std::vector<std::size_t> owned(std::size_t count) const;
};

/// Hands every process the items below `count` the others computed: each rank writes
/// put(writer, k) for the items it owns, in index order, and reads every other rank's
/// with read(reader, k) into their places. Collective, as all_gather. Throws
/// std::logic_error when a rank is missing, std::runtime_error (ByteReader) when bytes
/// are short or left over.
template <class Put, class Read>
void gather_owned(const ProcessGroup& group, std::size_t count, const Put& put, const Read& read) {
  if (group.size() == 1) return;
  ByteWriter writer;
  for (std::size_t k = 0; k < count; ++k)
    if (group.owner(k) == group.rank()) put(writer, k);
  const std::vector<std::string> sent = group.all_gather(writer.bytes());
  if (sent.size() != group.size()) throw std::logic_error("gather_owned: an all-gather lost a rank");
  std::vector<ByteReader> readers(sent.begin(), sent.end());
  for (std::size_t k = 0; k < count; ++k)
    if (group.owner(k) != group.rank()) read(readers[group.owner(k)], k);
  for (unsigned r = 0; r < group.size(); ++r)
    if (r != group.rank()) readers[r].finish();
}

/// One process: rank 0 of 1, whose all-gather returns {local}.
const ProcessGroup& single_process();

/// What the environment says of an MPI launch (mpirun, mpiexec, srun with PMI or
/// PMIx): whether a launcher started this process, and, where it says so, how many it
/// started (0: not said) and this one's rank.
struct Launch {
  bool launched = false;
  unsigned size = 0;
  unsigned rank = 0;
};
Launch launch_from_environment();

/// Whether this build of libdes can join an MPI world (DES_MPI, docs/install.md).
bool mpi_built();

/// The processes launched with this one. In an MPI build started by a launcher, MPI's
/// world: MPI is initialised here (unless the program already did) and finalised by the
/// destructor; MPI errors throw std::runtime_error naming the call. Otherwise one
/// process, without MPI. Throws std::runtime_error when a launcher started several
/// processes but the build has no MPI, since each would then do all the work alone.
/// At most one per process.
class ProcessWorld final : public ProcessGroup {
 public:
  ProcessWorld();
  ~ProcessWorld() override;
  ProcessWorld(const ProcessWorld&) = delete;
  ProcessWorld& operator=(const ProcessWorld&) = delete;

  unsigned rank() const override { return rank_; }
  unsigned size() const override { return size_; }
  std::vector<std::string> all_gather(std::string_view local) const override;

  /// Ends every process of the world with exit status `code` (MPI_Abort): what a rank
  /// does when it fails alone, so that the others do not wait for it in a collective.
  [[noreturn]] void abort(int code) const;

 private:
  struct Mpi;
  std::unique_ptr<Mpi> mpi_;  // null without MPI
  unsigned rank_ = 0, size_ = 1;
};

}  // namespace des
