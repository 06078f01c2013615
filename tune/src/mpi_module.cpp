#include "mpi_module.h"

#include "module_loader.h"

namespace fish::tune::internal {
namespace {

constexpr const char* kModuleName = "libfish_tune_mpi.so";

using EntryFn = const MpiFunctions* (*)();

}  // namespace

std::vector<std::string> MpiModuleCandidates() {
  // Where tune/CMakeLists.txt installs it and where it builds it (this file is built with MPI).
  return ModuleCandidates(kModuleName, FISH_TUNE_MPI_INSTALL_PATH, FISH_TUNE_MPI_BUILD_PATH);
}

const MpiFunctions& LoadMpiModule() {
  static const MpiFunctions* functions = reinterpret_cast<EntryFn>(
      LoadModuleEntry(MpiModuleCandidates(), "FishTuneMpiFunctions",
                      std::string("MPI module ") + kModuleName + " (Open MPI)"))();
  return *functions;
}

}  // namespace fish::tune::internal
