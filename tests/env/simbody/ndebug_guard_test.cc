#include <gtest/gtest.h>

#include "SimTKsimbody.h"
#include "env/simbody/simbody_library.h"

// Simbody's headers change class layouts with NDEBUG, so env/ must include them with the
// setting its Simbody library was built with (env/simbody/simbody.cmake): Debian's libsimbody-dev
// without NDEBUG, scripts/build-simbody's cache with it. A mismatch crashes while realizing
// the topology, or fails to link; these tests name it instead.
namespace {

#ifdef NDEBUG
constexpr bool kHeadersNdebug = true;
#else
constexpr bool kHeadersNdebug = false;
#endif

TEST(NdebugGuardTest, HeadersSeeTheConfiguredSetting) {
  EXPECT_EQ(kHeadersNdebug, WALKOPT_SIMBODY_NDEBUG == 1)
      << "env/ must see Simbody's headers with NDEBUG exactly when its library has it";
}

TEST(NdebugGuardTest, LoadedLibraryMatchesTheHeaders) {
  // The library loaded at run time, whichever the loader found (RPATH, LD_LIBRARY_PATH).
  const walkopt::SimbodyLibrary library = walkopt::LoadedSimbodyLibrary();
  EXPECT_EQ(library.debug_checks, !kHeadersNdebug)
      << library.file << " was built " << (library.debug_checks ? "without" : "with")
      << " NDEBUG, the headers were included " << (kHeadersNdebug ? "with" : "without") << " it";
}

TEST(NdebugGuardTest, SimbodyRealizesTopology) {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  SimTK::Force::Gravity gravity(forces, matter, -SimTK::YAxis, 9.81);
  SimTK::Body::Rigid body(SimTK::MassProperties(1.0, SimTK::Vec3(0), SimTK::UnitInertia(1)));
  SimTK::MobilizedBody::Pin pendulum(matter.Ground(), SimTK::Transform(SimTK::Vec3(0)), body,
                                     SimTK::Transform(SimTK::Vec3(0, 1, 0)));
  SimTK::State state = system.realizeTopology();
  system.realize(state, SimTK::Stage::Acceleration);
  EXPECT_EQ(state.getNU(), 1);
}

}  // namespace
