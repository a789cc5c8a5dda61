#include "ooe/runner/plugin.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <mutex>

#include "ooe/common/status.h"

namespace ooe::runner {

namespace {

namespace fs = std::filesystem;

std::vector<LoadedPlugin>& plugins() {
  static std::vector<LoadedPlugin> p;
  return p;
}
std::mutex& pluginsMutex() {
  static std::mutex m;
  return m;
}

}  // namespace

const LoadedPlugin& loadPlugin(const std::string& path) {
  std::lock_guard<std::mutex> lock(pluginsMutex());
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw InputError("plugin " + path + ": file not found");
  const std::string abs = fs::canonical(path, ec).string();
  for (const LoadedPlugin& p : plugins())
    if (p.path == abs) return p;
  const std::string what = "plugin " + path + ": ";
  // RTLD_NOW: an undefined symbol (a plugin built against another ooe) fails here, not mid-trial.
  void* handle = ::dlopen(abs.c_str(), RTLD_NOW | RTLD_GLOBAL);
  if (handle == nullptr) throw InputError(what + "cannot load: " + ::dlerror());
  using VersionFn = const char* (*)();
  using RegisterFn = void (*)();
  const auto version_fn = reinterpret_cast<VersionFn>(::dlsym(handle, "ooe_plugin_version"));
  const auto register_fn = reinterpret_cast<RegisterFn>(::dlsym(handle, "ooe_plugin_register"));
  if (version_fn == nullptr || register_fn == nullptr) {
    ::dlclose(handle);
    throw InputError(what +
                     "no ooe_plugin_version / ooe_plugin_register symbol: not an ooe plugin (build "
                     "it with OOE_PLUGIN from <ooe/runner/plugin.h>)");
  }
  const std::string built = version_fn();
  LoadedPlugin loaded;
  loaded.path = abs;
  loaded.version = built.substr(0, built.find(' '));
  loaded.git_hash = built.find(' ') == std::string::npos ? "" : built.substr(built.find(' ') + 1);
  if (loaded.version != OOE_VERSION) {
    ::dlclose(handle);
    throw InputError(what + "built against ooe " + loaded.version + ", this is ooe " + OOE_VERSION +
                     ": rebuild it against this ooe");
  }
  if (loaded.git_hash != OOE_GIT_HASH) {
    std::fprintf(stderr,
                 "ooe: warning: plugin %s was built against ooe %s (%s), this is %s: rebuild it if "
                 "ooe's headers changed\n",
                 path.c_str(), loaded.version.c_str(), loaded.git_hash.c_str(), OOE_GIT_HASH);
  }
  try {
    register_fn();
  } catch (const std::exception& e) {
    throw InputError(what + "registration failed: " + e.what());
  }
  plugins().push_back(loaded);
  return plugins().back();
}

std::vector<LoadedPlugin> loadedPlugins() {
  std::lock_guard<std::mutex> lock(pluginsMutex());
  return plugins();
}

int loadPluginArguments(int argc, char** argv, int first) {
  int out = first;
  for (int i = first; i < argc; ++i) {
    const char* a = argv[i];
    if (std::strcmp(a, "--plugin") == 0) {
      if (i + 1 >= argc || argv[i + 1][0] == '\0' || std::strncmp(argv[i + 1], "--", 2) == 0)
        throw InputError("--plugin: needs a path to a shared library");
      loadPlugin(argv[++i]);
    } else if (std::strncmp(a, "--plugin=", 9) == 0) {
      if (a[9] == '\0') throw InputError("--plugin: needs a path to a shared library");
      loadPlugin(a + 9);
    } else {
      argv[out++] = argv[i];
    }
  }
  argv[out] = nullptr;
  return out;
}

namespace {

struct PythonFiles {
  std::mutex mutex;
  PythonLoader loader;
  std::vector<std::string> loaded;
};

PythonFiles& pythonFiles() {
  static PythonFiles p;
  return p;
}

}  // namespace

void setPythonLoader(PythonLoader loader) {
  PythonFiles& p = pythonFiles();
  std::lock_guard<std::mutex> lock(p.mutex);
  p.loader = std::move(loader);
}

void loadPythonFile(const std::string& path) {
  PythonFiles& p = pythonFiles();
  PythonLoader loader;
  {
    std::lock_guard<std::mutex> lock(p.mutex);
    if (std::find(p.loaded.begin(), p.loaded.end(), path) != p.loaded.end()) return;
    loader = p.loader;
  }
  if (!loader) {
    throw InputError("python: " + path +
                     ": Python planners run in ooe's Python package: python3 -m ooe sweep ... "
                     "(or ooe.sweep() from Python; docs/python.md)");
  }
  loader(path);
  std::lock_guard<std::mutex> lock(p.mutex);
  p.loaded.push_back(path);
}

std::vector<std::string> loadedPythonFiles() {
  PythonFiles& p = pythonFiles();
  std::lock_guard<std::mutex> lock(p.mutex);
  return p.loaded;
}

}  // namespace ooe::runner
