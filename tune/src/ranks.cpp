#include "fish/tune/ranks.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

#ifdef FISH_HAVE_MPI
#include "mpi_module.h"
#endif

namespace fish::tune {
namespace {

// The world size an MPI launcher put in the environment (0: not launched by one; -1: launched,
// the size not given, as under srun with only PMIX_RANK).
int LauncherSize() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_SIZE", "PMI_SIZE"})
    if (const char* v = std::getenv(name)) return std::max(1, std::atoi(v));
  for (const char* name : {"PMIX_RANK", "PMI_RANK"})
    if (std::getenv(name)) return -1;
  return 0;
}

#ifdef FISH_HAVE_MPI
// Throws on an MPI error (MPI's default handler aborts first; this is for the record).
void Mpi(int rc, const char* what) {
  if (rc != 0) throw std::runtime_error(std::string("MPI error in ") + what);  // MPI_SUCCESS
}
#endif

}  // namespace

bool MpiBuilt() {
#ifdef FISH_HAVE_MPI
  return true;
#else
  return false;
#endif
}

Ranks::Ranks() {
  const int launcher = LauncherSize();
  launched_ = launcher != 0;
  size_known_ = launcher > 0;
  launched_size_ = std::max(1, launcher);
#ifdef FISH_HAVE_MPI
  if (!launched_) return;
  const internal::MpiFunctions* mpi = nullptr;
  try {
    mpi = &internal::LoadMpiModule();
  } catch (const std::runtime_error& e) {
    load_error_ = e.what();  // Check() reports it
    return;
  }
  // Only the main thread calls MPI; the trials' worker threads never do.
  int started = 0;
  const int rc = mpi->join(&rank_, &size_, &started);
  started_ = started != 0;  // before the check: an MPI started here is finalised here
  Mpi(rc, "MPI_Init_thread");
#endif
}

Ranks::~Ranks() {
#ifdef FISH_HAVE_MPI
  if (started_) internal::LoadMpiModule().finalize();
#endif
}

sim::Result<bool> Ranks::Check() const {
  // Unless the launcher said there is one process, each would run the whole job alone.
  if (!load_error_.empty() && (launched_size_ > 1 || !size_known_))
    return sim::Error{"fishsim was started by an MPI launcher" +
                      (size_known_ ? " on " + std::to_string(launched_size_) + " processes" : "") +
                      " but " + load_error_};
  if (!MpiBuilt() && launched_size_ > 1)
    return sim::Error{
        "fishsim was built without MPI (no OpenMPI found by CMake), so under mpirun "
        "each of the " +
        std::to_string(launched_size_) +
        " processes would run the whole job; install libopenmpi-dev and rebuild, "
        "or run one process"};
  return true;
}

std::vector<std::string> Ranks::Spread(
    size_t n,
    const std::function<std::vector<std::string>(const std::vector<size_t>&)>& run) const {
  std::vector<size_t> mine;
  for (size_t k = static_cast<size_t>(rank_); k < n; k += static_cast<size_t>(size_))
    mine.push_back(k);
  std::vector<std::string> local = run(mine);
  if (local.size() != mine.size()) throw std::logic_error("Ranks::Spread: a result per job");
  if (size_ == 1) return local;
#ifdef FISH_HAVE_MPI
  // Every rank's results as one buffer with their lengths; then everyone gets everyone's.
  std::vector<long long> my_lengths;
  std::string my_bytes;
  for (const std::string& s : local) {
    my_lengths.push_back(static_cast<long long>(s.size()));
    my_bytes += s;
  }
  // Lengths per job, in job order: rank r owns jobs r, r + size, ...
  std::vector<int> count_of(static_cast<size_t>(size_)), offset_of(static_cast<size_t>(size_));
  for (int r = 0; r < size_; ++r)
    count_of[static_cast<size_t>(r)] = static_cast<int>(
        n > static_cast<size_t>(r) ? (n - static_cast<size_t>(r) + static_cast<size_t>(size_) - 1) /
                                         static_cast<size_t>(size_)
                                   : 0);
  for (int r = 1; r < size_; ++r)
    offset_of[static_cast<size_t>(r)] =
        offset_of[static_cast<size_t>(r - 1)] + count_of[static_cast<size_t>(r - 1)];
  std::vector<long long> lengths(n);
  const internal::MpiFunctions& mpi = internal::LoadMpiModule();
  Mpi(mpi.allgather_long_longs(my_lengths.data(), static_cast<int>(my_lengths.size()),
                               lengths.data(), count_of.data(), offset_of.data()),
      "MPI_Allgatherv (lengths)");
  // The bytes, rank by rank.
  std::vector<int> bytes_of(static_cast<size_t>(size_), 0), bytes_at(static_cast<size_t>(size_));
  for (int r = 0; r < size_; ++r)
    for (int j = 0; j < count_of[static_cast<size_t>(r)]; ++j)
      bytes_of[static_cast<size_t>(r)] +=
          static_cast<int>(lengths[static_cast<size_t>(offset_of[static_cast<size_t>(r)] + j)]);
  for (int r = 1; r < size_; ++r)
    bytes_at[static_cast<size_t>(r)] =
        bytes_at[static_cast<size_t>(r - 1)] + bytes_of[static_cast<size_t>(r - 1)];
  std::string all(static_cast<size_t>(bytes_at.back() + bytes_of.back()), '\0');
  Mpi(mpi.allgather_bytes(my_bytes.data(), static_cast<int>(my_bytes.size()), all.data(),
                          bytes_of.data(), bytes_at.data()),
      "MPI_Allgatherv (bytes)");
  // Back into job order.
  std::vector<std::string> out(n);
  for (int r = 0; r < size_; ++r) {
    size_t at = static_cast<size_t>(bytes_at[static_cast<size_t>(r)]);
    for (int j = 0; j < count_of[static_cast<size_t>(r)]; ++j) {
      const size_t slot = static_cast<size_t>(offset_of[static_cast<size_t>(r)] + j);
      const size_t len = static_cast<size_t>(lengths[slot]);
      out[static_cast<size_t>(r) + static_cast<size_t>(j) * static_cast<size_t>(size_)] =
          all.substr(at, len);
      at += len;
    }
  }
  return out;
#else
  return local;  // unreachable: size_ is 1 without MPI
#endif
}

bool Ranks::AnyOf(bool flag) const {
#ifdef FISH_HAVE_MPI
  if (size_ > 1) {
    int mine = flag ? 1 : 0, any = 0;
    Mpi(internal::LoadMpiModule().max_int(mine, &any), "MPI_Allreduce");
    return any != 0;
  }
#endif
  return flag;
}

BatchRunner RankedBatchRunner(const Ranks& ranks, const config::TuneDef& tune, int threads,
                              const std::atomic<bool>* signal, std::atomic<bool>* stop) {
  return [&ranks, tune, threads, signal, stop](const std::vector<std::vector<double>>& values) {
    const std::vector<std::string> bytes =
        ranks.Spread(values.size(), [&](const std::vector<size_t>& mine) {
          std::vector<std::vector<double>> subset;
          for (size_t k : mine) subset.push_back(values[k]);
          std::vector<std::string> out;
          for (const Trial& t : RunTrials(tune, subset, threads)) out.push_back(EncodeTrial(t));
          return out;
        });
    std::vector<Trial> trials;
    for (const std::string& b : bytes) trials.push_back(DecodeTrial(b));
    if (stop) stop->store(ranks.AnyOf(signal && signal->load()));
    return trials;
  };
}

}  // namespace fish::tune
