// The common shell of every hycoast executable: --help, --version, and the
// mapping of failures to exit statuses (see input_error.hpp).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace hycoast {

// Parses the command line with `app` (already configured by the caller), then
// runs `body`. Returns the process exit status:
//   --help / --version -> 0; command-line errors and InputError -> 2 (message on
//   stderr naming the option or the file and field); NumericalError -> 3; any
//   other exception -> 1. `app`'s name is used as the message prefix.
int run_app(CLI::App& app, int argc, char** argv, const std::function<int()>& body);

// "PROGRAM VERSION (git REVISION)", as --version prints and `source` attributes record.
std::string version_string(const std::string& program);

}  // namespace hycoast
