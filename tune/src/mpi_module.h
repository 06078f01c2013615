#pragma once
// MPI lives in a module of its own, libfish_tune_mpi.so (mpi_entry.cpp, the only code that calls
// MPI), loaded with dlopen when a process started by an MPI launcher joins the job (Ranks).
// Linking Open MPI into the program loaded libmpi and its libraries (open-pal, open-rte, hwloc,
// libevent, ...) at every start, about 3 ms of a `fishsim run`'s 66 ms, whatever it did
// (docs/results.md, `fishsim run` end to end). Internal to fish::tune.

#include <string>
#include <vector>

namespace fish::tune::internal {

/// The module's functions (C calling convention, MPI_COMM_WORLD throughout); each returns
/// MPI's error code (0: MPI_SUCCESS).
struct MpiFunctions {
  /// Initialises MPI unless it is (MPI_THREAD_FUNNELED: only the calling thread calls MPI),
  /// then this process's rank and the number of ranks; *started = 1 when it initialised MPI.
  int (*join)(int* rank, int* size, int* started);
  /// MPI_Finalize.
  int (*finalize)();
  /// MPI_Allgatherv of long longs: `count` from here, counts[r] at offsets[r] from rank r.
  int (*allgather_long_longs)(const long long* mine, int count, long long* all, const int* counts,
                              const int* offsets);
  /// MPI_Allgatherv of bytes, the same way.
  int (*allgather_bytes)(const char* mine, int count, char* all, const int* counts,
                         const int* offsets);
  /// MPI_Allreduce with MPI_MAX of one int into *max.
  int (*max_int)(int mine, int* max);
};

/// The files tried for the module (module_loader.h's order).
std::vector<std::string> MpiModuleCandidates();

/// The module's functions, loaded on the first call (thread-safe; never unloaded). Throws
/// std::runtime_error naming the files tried and the loader's message when none loads.
const MpiFunctions& LoadMpiModule();

}  // namespace fish::tune::internal
