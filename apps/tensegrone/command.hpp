#pragma once
// Each subcommand lives in its own file and registers itself here, so the CLI stays thin.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace tensegrone::cli {

/// Adds its options to `sub` and returns the action to run when `sub` was chosen (an exit code).
using CommandSetup = std::function<std::function<int()>(CLI::App& sub)>;

struct Command {
  std::string name;
  std::string description;
  CommandSetup setup;
};

std::vector<Command>& commands();

/// `static const bool registered = registerCommand({...});` in a command's file.
bool registerCommand(Command c);

}  // namespace tensegrone::cli
