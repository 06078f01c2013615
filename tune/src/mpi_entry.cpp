// This file is the module libfish_tune_mpi.so, which fish::tune loads when a process started by
// an MPI launcher joins the job (mpi_module.h): the only code that calls MPI, so that a process
// that does not run under mpirun does not load Open MPI's libraries. It links nothing of
// fish::tune.

#include <mpi.h>

#include "mpi_module.h"

namespace {

using fish::tune::internal::MpiFunctions;

int Join(int* rank, int* size, int* started) {
  *started = 0;
  int initialized = 0;
  if (const int rc = MPI_Initialized(&initialized); rc != MPI_SUCCESS) return rc;
  if (!initialized) {
    int provided = 0;
    if (const int rc = MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
        rc != MPI_SUCCESS)
      return rc;
    *started = 1;
  }
  if (const int rc = MPI_Comm_rank(MPI_COMM_WORLD, rank); rc != MPI_SUCCESS) return rc;
  return MPI_Comm_size(MPI_COMM_WORLD, size);
}

int Finalize() { return MPI_Finalize(); }

int AllgatherLongLongs(const long long* mine, int count, long long* all, const int* counts,
                       const int* offsets) {
  return MPI_Allgatherv(mine, count, MPI_LONG_LONG, all, counts, offsets, MPI_LONG_LONG,
                        MPI_COMM_WORLD);
}

int AllgatherBytes(const char* mine, int count, char* all, const int* counts, const int* offsets) {
  return MPI_Allgatherv(mine, count, MPI_CHAR, all, counts, offsets, MPI_CHAR, MPI_COMM_WORLD);
}

int MaxInt(int mine, int* max) {
  return MPI_Allreduce(&mine, max, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
}

constexpr MpiFunctions kFunctions{Join, Finalize, AllgatherLongLongs, AllgatherBytes, MaxInt};

}  // namespace

// The module's one entry (mpi_module.h), under a name dlsym can find.
extern "C" __attribute__((visibility("default"))) const MpiFunctions* FishTuneMpiFunctions() {
  return &kFunctions;
}
