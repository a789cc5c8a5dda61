// The `ooe` command. Subcommands live one per file in runner/cli/cmd_*.cc and register themselves.
// Exit codes: 0 success, 2 bad input (message names file, line, key), 4 output that cannot be
// written (the message names the path), 1 internal failure; `ooe merge` 3 when trials are missing.

#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>

#include "ooe/common/status.h"
#include "ooe/runner/cli/args.h"
#include "ooe/runner/plugin.h"
#include "ooe_version.h"

namespace {

void printUsage() {
  auto& reg = ooe::cli::commandRegistry();
  std::sort(reg.begin(), reg.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  std::printf(
      "ooe %s (%s): benchmarks object-oriented exploration for aerial robots.\n\n"
      "usage: ooe <command> [options]    (ooe help <command> or ooe <command> --help: its "
      "options)\n\ncommands:\n",
      OOE_VERSION, OOE_GIT_HASH);
  for (const auto& c : reg) std::printf("  %-10s %s\n", c.name.c_str(), c.summary.c_str());
  std::printf(
      "\nevery command also takes --plugin LIB.so (repeatable): a shared library that adds\n"
      "planners, detectors or world sources (docs/adding-a-planner.md)\n");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h" ||
      (std::string(argv[1]) == "help" && argc == 2)) {
    printUsage();
    return argc < 2 ? 2 : 0;
  }
  std::string name = argv[1];
  // `ooe help CMD` is `ooe CMD --help`.
  char help_flag[] = "--help";
  char* help_argv[4] = {argv[0], nullptr, help_flag, nullptr};
  if (name == "help") {
    if (argc > 3) {
      std::fprintf(stderr, "ooe help: unexpected argument '%s' (usage: ooe help [COMMAND])\n",
                   argv[3]);
      return 2;
    }
    name = argv[2];
    help_argv[1] = argv[2];
    argv = help_argv;  // argv + 1 below is {CMD, "--help"}.
    argc = 3;
  }
  if (name == "--version") {
    std::printf("ooe %s %s\n", OOE_VERSION, OOE_GIT_HASH);
    return 0;
  }
  for (const auto& c : ooe::cli::commandRegistry()) {
    if (c.name != name) continue;
    try {
      // --plugin LIB.so (any command, repeatable): loaded before the command reads anything.
      argc = ooe::runner::loadPluginArguments(argc, argv, 2);
      return c.run(argc - 1, argv + 1);
    } catch (const ooe::InputError& e) {
      std::fprintf(stderr, "ooe %s: error: %s\n", name.c_str(), e.what());
      return 2;
    } catch (const ooe::OutputError& e) {
      std::fprintf(stderr, "ooe %s: cannot write output: %s\n", name.c_str(), e.what());
      return 4;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "ooe %s: internal error: %s\n", name.c_str(), e.what());
      return 1;
    }
  }
  std::fprintf(stderr, "ooe: unknown command '%s' (see ooe --help)\n", name.c_str());
  return 2;
}
