// RBDL 3.3 program including only <rbdl/rbdl_config.h>: the version and
// export macros RBDL's headers and user code rely on.
#include <rbdl/rbdl_config.h>

#include <cstdio>

#ifndef RBDL_API_VERSION
#error "rbdl_config.h must define RBDL_API_VERSION"
#endif

RBDL_DLLAPI int answer() {
  return RBDL_API_VERSION;
}

int main() {
  if (answer() != (3 << 16) + (3 << 8) + 1) return 1;
  std::printf("build type %s, commit %s, branch %s\n", RBDL_BUILD_TYPE, RBDL_BUILD_COMMIT,
              RBDL_BUILD_BRANCH);
#ifdef RBDL_BUILD_ADDON_URDFREADER
  std::printf("URDF reader add-on built\n");
#endif
#ifdef RBDL_BUILD_ADDON_MUSCLE
  std::printf("muscle add-on built\n");
#endif
  std::printf("rbdl/rbdl_config.h: ok\n");
  return 0;
}
