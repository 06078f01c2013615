#include "cmaes_module.h"

#include "module_loader.h"

namespace fish::tune::internal {
namespace {

constexpr const char* kModuleName = "libfish_tune_cmaes.so";

}  // namespace

std::vector<std::string> CmaesModuleCandidates() {
  // Where tune/CMakeLists.txt installs it and where it builds it.
  return ModuleCandidates(kModuleName, FISH_TUNE_CMAES_INSTALL_PATH, FISH_TUNE_CMAES_BUILD_PATH);
}

SearchCmaesFn LoadSearchCmaes() {
  static const SearchCmaesFn entry = reinterpret_cast<SearchCmaesFn>(
      LoadModuleEntry(CmaesModuleCandidates(), "FishTuneSearchCmaes",
                      std::string("CMA-ES module ") + kModuleName + " (pagmo)"));
  return entry;
}

}  // namespace fish::tune::internal
