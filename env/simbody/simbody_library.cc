#include "env/simbody/simbody_library.h"

#include <dlfcn.h>

#include "SimTKcommon.h"

namespace walkopt {
namespace {

// Declared by the headers and exported by the library only without NDEBUG.
constexpr const char* kDebugOnlySymbol =
    "_ZNK5SimTK14CacheEntryInfo28validatePrerequisiteVersionsERKNS_9StateImplE";
constexpr const char* kStateConstructor = "_ZN5SimTK5StateC1Ev";  // in every build

}  // namespace

SimbodyLibrary LoadedSimbodyLibrary() {
  const SimTK::State probe;  // keeps libSimTKcommon linked and loaded
  SimbodyLibrary library;
  library.debug_checks = dlsym(RTLD_DEFAULT, kDebugOnlySymbol) != nullptr;
  library.file = "libSimTKcommon";
  Dl_info info{};
  void* constructor = dlsym(RTLD_DEFAULT, kStateConstructor);
  if (constructor && dladdr(constructor, &info) && info.dli_fname) library.file = info.dli_fname;
  return library;
}

}  // namespace walkopt
