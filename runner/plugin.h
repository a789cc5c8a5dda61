#pragma once
// Plugins: shared libraries that add planners, detectors and world sources to ooe without editing
// it. A plugin is built against the installed package (target ooe::plugin: headers only, since
// the symbols come from the `ooe` executable that loads it) and registers its components in one
// function:
//
//   #include <ooe/runner/plugin.h>
//   OOE_PLUGIN {
//     ooe::planners::registerPlanner("random_hop", makeRandomHop, {}, randomHopParams());
//     ooe::detection::registerDetector("...", ...);
//     ooe::scenarios::registerWorldSource("...", ...);
//   }
//
// and is loaded with `ooe run|sweep|validate|render|detect --plugin lib.so` (repeatable) or a
// sweep file's `plugins: [lib.so]`, before any scenario is read; sweep workers are forked from
// the loading process and have it too. docs/adding-a-planner.md walks through one.

#include <functional>
#include <string>
#include <vector>

#include "ooe_version.h"

// The plugin's entry points: the ooe version it was compiled against, then its registration
// (called once, after the version matched). The body of the registration follows the macro.
#define OOE_PLUGIN                                                                     \
  extern "C" __attribute__((visibility("default"))) const char* ooe_plugin_version() { \
    return OOE_VERSION " " OOE_GIT_HASH;                                               \
  }                                                                                    \
  extern "C" __attribute__((visibility("default"))) void ooe_plugin_register()

namespace ooe::runner {

struct LoadedPlugin {
  std::string path;      // Absolute, as loaded.
  std::string version;   // The ooe version the plugin was built against.
  std::string git_hash;  // And that ooe's git hash.
};

// Loads the shared library at `path`, checks it was built against this ooe version and calls its
// registration. A file already loaded (by absolute path) is not loaded again. Throws InputError
// "plugin PATH: ..." for a missing file, one dlopen cannot load (its message, e.g. an undefined
// symbol), a library without the OOE_PLUGIN entry points, another ooe version, or a registration
// that throws. A plugin of the same version but another git hash loads, with a warning on stderr.
const LoadedPlugin& loadPlugin(const std::string& path);
// The plugins loaded so far, in loading order.
std::vector<LoadedPlugin> loadedPlugins();
// Removes every `--plugin PATH` and `--plugin=PATH` from argv (from index `first` on), loads each
// in order and returns the new argc. Throws InputError as loadPlugin() does, or for a --plugin
// without a path.
int loadPluginArguments(int argc, char** argv, int first);

// A sweep's `python:` files (Python that registers planners) are loaded by ooe's Python package,
// which sets the loader (ooe.sweep, ooe.run_trial); without one, a sweep listing Python files is
// an InputError saying how to run it. A file already loaded is not loaded again.
using PythonLoader = std::function<void(const std::string& path)>;
void setPythonLoader(PythonLoader loader);
// Throws InputError without a loader; what the loader throws, as it is.
void loadPythonFile(const std::string& path);
// The Python files loaded so far (absolute paths), in loading order.
std::vector<std::string> loadedPythonFiles();

}  // namespace ooe::runner
