// src/cli/command.hpp — how a subcommand of `certmesh` plugs into the CLI.
//
// Each subcommand lives in its own src/cli/cmd_<name>.cpp and registers itself with
//   static const certmesh::cli::Registration reg{"name", "one-line summary", &run};
// where run(args) gets the arguments after the subcommand name and returns the exit
// code. Exit codes (documented in README): 0 success, 1 a requested bound/check
// failed, 2 bad input or usage, 3 a limit was reached, 4 internal error.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace certmesh::cli {

enum ExitCode : int { kOk = 0, kCheckFailed = 1, kBadInput = 2, kLimitReached = 3, kInternal = 4 };

using CommandFn = std::function<int(const std::vector<std::string>& args)>;

struct Command {
  std::string name;
  std::string summary;
  CommandFn run;
};

// All registered subcommands, sorted by name.
const std::vector<Command>& commands();

struct Registration {
  Registration(std::string name, std::string summary, CommandFn run);
};

}  // namespace certmesh::cli
