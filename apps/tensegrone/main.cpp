// tensegrone: the command line. Parses arguments, runs one subcommand, maps errors to exit codes
// (0 ok, 1 internal error, 2 bad input or usage, 3 no plan).
#include <algorithm>
#include <exception>
#include <iostream>

#include "command.hpp"
#include "tensegrone/core/error.hpp"

namespace tensegrone::cli {

std::vector<Command>& commands() {
  static std::vector<Command> all;
  return all;
}

bool registerCommand(Command c) {
  commands().push_back(std::move(c));
  return true;
}

}  // namespace tensegrone::cli

int main(int argc, char** argv) {
  using namespace tensegrone;
  CLI::App app{
      "tensegrone: joint terrestrial-aerial planning for a rolling, flying tensegrity robot"};
  app.set_version_flag("--version", std::string("tensegrone ") + TENSEGRONE_VERSION);
  app.require_subcommand(1);
  auto& cmds = cli::commands();
  std::sort(cmds.begin(), cmds.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  std::vector<std::pair<CLI::App*, std::function<int()>>> actions;
  for (auto& c : cmds) {
    CLI::App* sub = app.add_subcommand(c.name, c.description);
    actions.emplace_back(sub, c.setup(*sub));
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }
  try {
    for (auto& [sub, action] : actions) {
      if (sub->parsed()) return action();
    }
  } catch (const InputError& e) {
    std::cerr << e.what() << '\n';
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "tensegrone: internal error: " << e.what() << '\n';
    return kExitInternal;
  }
  return kExitBadInput;
}
