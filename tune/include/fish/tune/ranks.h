#pragma once
/// \file
/// The MPI ranks of one fishsim job (docs/tuning.md, MPI): `mpirun -np N fishsim tune ...`
/// spreads each batch of trials (or a sweep's runs) over the ranks. Every rank runs the same
/// deterministic search and receives every result, so the ranks never disagree; rank 0 alone
/// prints and writes. Without MPI in the build, or outside mpirun, a job is one rank.

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "fish/config/tune_file.h"
#include "fish/sim/result.h"
#include "fish/tune/tuner.h"

namespace fish::tune {

/// Whether this build has MPI (OpenMPI found at configure time; its calls live in the module
/// lib/fishsim/libfish_tune_mpi.so, loaded only by a process an MPI launcher started).
bool MpiBuilt();

/// The ranks of this process's job. At most one alive at a time (it starts and ends MPI).
class Ranks {
 public:
  /// Joins the MPI job when the process was started by an MPI launcher (OMPI_COMM_WORLD_SIZE,
  /// PMIX_RANK or PMI_RANK in the environment) and MPI is built; otherwise one rank.
  Ranks();
  /// Ends MPI when it was started here.
  ~Ranks();
  Ranks(const Ranks&) = delete;
  Ranks& operator=(const Ranks&) = delete;

  /// This process's rank, 0..size()-1.
  int rank() const { return rank_; }
  /// Number of ranks (1 without MPI).
  int size() const { return size_; }
  /// Rank 0: the only one that prints and writes.
  bool root() const { return rank_ == 0; }
  /// An error when launched by mpirun on several ranks but built without MPI, or by a launcher
  /// (on several ranks, or not saying how many) with an MPI module that did not load: each
  /// process would run the whole job alone. Ok otherwise.
  sim::Result<bool> Check() const;

  /// Runs jobs 0..n-1 spread over the ranks (job k on rank k mod size()): run(mine) returns
  /// the results of the jobs `mine` (ascending) as bytes, in that order. Returns every job's
  /// bytes in job order, on every rank (a collective call: every rank must make it).
  std::vector<std::string> Spread(
      size_t n,
      const std::function<std::vector<std::string>(const std::vector<size_t>&)>& run) const;

  /// True on every rank when `flag` is true on any (a collective call).
  bool AnyOf(bool flag) const;

 private:
  int rank_ = 0;
  int size_ = 1;
  bool started_ = false;     // MPI_Init was called here
  bool launched_ = false;    // the environment names an MPI launcher
  int launched_size_ = 1;    // its world size (1 when it did not say)
  bool size_known_ = false;  // the launcher said its world size
  std::string load_error_;   // why the MPI module did not load (launched, MPI built)
};

/// A TuneOptions::run_batch that spreads each batch over the ranks, `threads` threads each.
/// After each batch it sets *stop on every rank when *signal is set on any (so all ranks stop
/// after the same batch); pass the same `stop` as TuneOptions::stop.
BatchRunner RankedBatchRunner(const Ranks& ranks, const config::TuneDef& tune, int threads,
                              const std::atomic<bool>* signal, std::atomic<bool>* stop);

}  // namespace fish::tune
