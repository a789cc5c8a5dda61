#pragma once
// A small command-line parser for the `ooe` subcommands: --key value, --key=value, --flag,
// positionals. Bad usage throws ooe::InputError (exit code 2).

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace ooe::scenarios {
struct Scenario;
}

namespace ooe::cli {

class Args {
 public:
  // `flags` are options that take no value (e.g. "resume", "help").
  Args(int argc, char** argv, const std::vector<std::string>& flags = {});

  bool has(const std::string& key) const;                         // Flag or option given.
  std::optional<std::string> get(const std::string& key) const;   // The last value given.
  std::vector<std::string> getAll(const std::string& key) const;  // Every value, in order.
  std::string getOr(const std::string& key, const std::string& fallback) const;
  std::string require(const std::string& key) const;
  double getDouble(const std::string& key, double fallback) const;
  int64_t getInt(const std::string& key, int64_t fallback) const;
  const std::vector<std::string>& positionals() const { return positionals_; }
  std::string positional(size_t i, const std::string& what) const;
  // Throws InputError for any option not in `known` (typos must not pass silently, wherever they
  // stand), then for an option left without its value, then for more than `max_positionals`
  // positional arguments (naming the first one too many).
  void allowOnly(const std::vector<std::string>& known,
                 size_t max_positionals = static_cast<size_t>(-1)) const;

 private:
  std::map<std::string, std::string> options_;
  std::vector<std::string> positionals_;
  std::vector<std::pair<std::string, std::string>> all_;  // Every option with a value, in order.
  std::string missing_value_;  // An option given last without its value ("" when none).
};

// Parses "X,Y,Z,YAW_DEG" into four numbers; throws InputError naming `what`.
std::vector<double> parseNumberList(const std::string& text, size_t count, const std::string& what);
// A pose "X,Y,Z,YAW_DEG": four finite numbers, |x|, |y|, |z| <= 10 km, |yaw| <= 360 degrees.
std::vector<double> parsePose(const std::string& text, const std::string& what);

// Writes the scenario resolved (every default filled in) to `path`, atomically, after checking
// that the text loads there (validation included); prints "wrote PATH: scenario 'NAME' with N
// people (HOW)" and each object's foot point and heading. World and mesh paths are written
// relative to the file's folder, or absolute where the two share no folder below the root. For
// `ooe maze` and `ooe place`.
void writeScenarioWithPeople(const scenarios::Scenario& scenario, const std::string& path,
                             const std::string& how);

// A subcommand: `run` gets argv after the subcommand name (argv[0] = subcommand name).
struct Command {
  std::string name;
  std::string summary;  // One line for `ooe --help`.
  std::function<int(int argc, char** argv)> run;
};

std::vector<Command>& commandRegistry();

struct CommandRegistrar {
  CommandRegistrar(std::string name, std::string summary, std::function<int(int, char**)> fn) {
    commandRegistry().push_back({std::move(name), std::move(summary), std::move(fn)});
  }
};

}  // namespace ooe::cli

// In one cli/cmd_<name>.cc: OOE_REGISTER_COMMAND(render, "render one view", runRender);
#define OOE_REGISTER_COMMAND(ident, summary, fn) \
  static ::ooe::cli::CommandRegistrar ooe_registrar_##ident(#ident, summary, fn)
