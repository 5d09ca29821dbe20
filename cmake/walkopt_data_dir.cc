// Compiled into each program that links walkopt::env from the installed package
// (walkopt-config.cmake): registers that package's data folder before main() runs, so the
// library finds its URDFs and configs under the prefix (base/data_dir.h).
#include "base/data_dir.h"

namespace {

[[maybe_unused]] const bool kWalkoptDataDirRegistered =
    walkopt::RegisterPackageDataDir(WALKOPT_PACKAGE_DATA_DIR);

}  // namespace
