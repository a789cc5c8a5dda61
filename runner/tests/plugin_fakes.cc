// Shared libraries that `ooe --plugin` must refuse: without OOE_TEST_OTHER_VERSION, a library with
// no ooe entry points; with it, a plugin that claims to be built against another ooe version.
#ifdef OOE_TEST_OTHER_VERSION
#include "ooe/runner/plugin.h"
#undef OOE_VERSION
#define OOE_VERSION "0.0.9"
OOE_PLUGIN {}
#else
extern "C" int not_an_ooe_plugin() { return 42; }
#endif
