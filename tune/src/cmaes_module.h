#pragma once
// The CMA-ES search lives in a module of its own, libfish_tune_cmaes.so (search_cmaes.cpp, the
// only code that uses pagmo), loaded with dlopen when a search first needs it. Linking libpagmo
// into a program runs its static initialisers at every start, whatever the program does: they
// copy the tables of pagmo's benchmark problems (about 15 MB of .rodata) into vectors, about
// 50 ms of a `fishsim run`'s 120 ms (docs/results.md, `fishsim run` end to end). Alternatives
// considered: a fishsim-tune program of its own (changes the command line and the Python
// module), or CMA-ES written here (changes every tuning result).

#include <string>
#include <vector>

#include "search_internal.h"

namespace fish::tune::internal {

/// The module's entry, SearchCmaes(t, population) of search_cmaes.cpp.
using SearchCmaesFn = void (*)(Tracker& t, int population);

/// The files tried for the module, in order: beside the object holding fish::tune, then beside
/// the running program (PREFIX/lib/python3/dist-packages/fishsim*.so and PREFIX/bin/fishsim find
/// PREFIX/lib/fishsim/libfish_tune_cmaes.so), the configured installation, the build tree.
std::vector<std::string> CmaesModuleCandidates();

/// The module's entry, loaded on the first call (thread-safe; never unloaded). Throws
/// std::runtime_error naming the files tried and the loader's message when none loads.
SearchCmaesFn LoadSearchCmaes();

}  // namespace fish::tune::internal
