#pragma once
/// \file
/// Where fish::config looks for the files that fish and scenario files name (docs/install.md,
/// Where fishsim finds fish files). A relative name is first taken from the folder of the file
/// that names it (a scenario's `fish: ../fish/tu.yaml`, `base: lighthill_cruise.yaml`), or from the current
/// folder for a file given on the command line; when no file is there, from each folder of the
/// search path in turn.

#include <optional>
#include <string>
#include <vector>

namespace fish::config {

/// The search path, in order: the folders of the environment variable FISHSIM_PATH
/// (colon-separated), the installed data folder next to the running program
/// (`<program's folder>/../share/fishsim`), the data folder of the installation this library
/// was built for (`<prefix>/share/fishsim`), and the `config/` folder of the source tree it was
/// built from. Folders that do not exist are left out. Read anew on every call (the environment
/// may change).
std::vector<std::string> SearchPath();

/// The file that `written` names when written in a file of folder `folder` ("" = the current
/// folder): folder/written when that is a regular file, or when written is absolute; otherwise
/// the first SearchPath() folder holding it; none when no folder does.
std::optional<std::string> FindDataFile(const std::string& written, const std::string& folder);

}  // namespace fish::config
