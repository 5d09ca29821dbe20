#ifndef WALKOPT_ENV_SIMBODY_SIMBODY_LIBRARY_H_
#define WALKOPT_ENV_SIMBODY_SIMBODY_LIBRARY_H_

// The Simbody engine: which Simbody the program loaded. Simbody's headers change class layouts
// with NDEBUG, so env/simbody/ must be compiled with the setting of the library it runs with
// (env/simbody/simbody.cmake, docs/simbody-build.md).

#include <string>

namespace walkopt {

struct SimbodyLibrary {
  // Built with its debug checks (Debian's libsimbody-dev), not with NDEBUG.
  bool debug_checks = false;
  std::string file;  // the loaded libSimTKcommon, as the loader found it
};

// The library loaded at run time (RPATH, LD_LIBRARY_PATH): a debug-checked SimTKcommon exports
// a symbol an NDEBUG one does not.
SimbodyLibrary LoadedSimbodyLibrary();

}  // namespace walkopt

#endif  // WALKOPT_ENV_SIMBODY_SIMBODY_LIBRARY_H_
