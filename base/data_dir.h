#ifndef WALKOPT_BASE_DATA_DIR_H_
#define WALKOPT_BASE_DATA_DIR_H_

#include <string>

namespace walkopt {

// The folder holding walkopt's data files, laid out as in the source tree (env/models/*.urdf,
// configs/individuals/*.yaml). The first of these that holds env/models/nao_h25.urdf:
//   1. $WALKOPT_DATA_DIR (taken as is when set, so a wrong value names its own path later);
//   2. the folder an installed package's program registered (RegisterPackageDataDir);
//   3. <the running executable's folder>/../share/walkopt (an installed `study`);
//   4. the source tree this library was built from (in-tree builds);
//   5. the install folder configured at build time (<CMAKE_INSTALL_PREFIX>/share/walkopt).
// When none does, the source tree, so a missing-file error names a path. Decided once.
std::string DataDir();
// DataDir() + "/" + relative.
std::string DataPath(const std::string& relative);

// Called before main() by every program built against the installed CMake package
// (walkopt-config.cmake adds the call to walkopt::env's consumers) with that package's
// <prefix>/share/walkopt, found wherever the prefix was copied. Returns true.
bool RegisterPackageDataDir(const char* dir);

}  // namespace walkopt

#endif  // WALKOPT_BASE_DATA_DIR_H_
