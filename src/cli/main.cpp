// src/cli/main.cpp — the `certmesh` command: dispatch to subcommands.
// Subcommands register themselves (command.hpp); this file only dispatches and
// turns escaped exceptions into exit code 4 with a message (never a crash).
#include "command.hpp"

#include "certmesh/exact/gmp_pool.hpp"

#include <algorithm>
#include <exception>
#include <iostream>

namespace certmesh::cli {

static std::vector<Command>& registry() {
  static std::vector<Command> all;
  return all;
}

const std::vector<Command>& commands() { return registry(); }

Registration::Registration(std::string name, std::string summary, CommandFn run) {
  auto& all = registry();
  all.push_back({std::move(name), std::move(summary), std::move(run)});
  std::sort(all.begin(), all.end(),
            [](const Command& a, const Command& b) { return a.name < b.name; });
}

static void print_usage(std::ostream& os) {
  os << "usage: certmesh <command> [options]\n\ncommands:\n";
  for (const auto& c : commands()) os << "  " << c.name << std::string(12 - std::min<size_t>(c.name.size(), 11), ' ') << c.summary << '\n';
  os << "\nexit codes: 0 ok, 1 a requested check failed, 2 bad input or usage, 3 a limit was"
        " reached, 4 internal error\n";
}

}  // namespace certmesh::cli

int main(int argc, char** argv) {
  using namespace certmesh::cli;
  certmesh::install_gmp_pool();  // exact/gmp_pool.hpp: allocation is a large part of exact arithmetic
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    print_usage(args.empty() ? std::cerr : std::cout);
    return args.empty() ? kBadInput : kOk;
  }
  if (args[0] == "--version") {
    std::cout << "certmesh " << CERTMESH_VERSION << '\n';
    return kOk;
  }
  for (const auto& c : commands()) {
    if (c.name != args[0]) continue;
    try {
      return c.run(std::vector<std::string>(args.begin() + 1, args.end()));
    } catch (const std::exception& e) {
      std::cerr << "certmesh " << c.name << ": internal error: " << e.what() << '\n';
      return kInternal;
    }
  }
  std::cerr << "certmesh: unknown command '" << args[0] << "'\n\n";
  print_usage(std::cerr);
  return kBadInput;
}
