#include <gtest/gtest.h>

#include "SimTKsimbody.h"

// Debian's Simbody 3.7 was compiled without NDEBUG; code that includes its headers with
// NDEBUG defined sees different class layouts and crashes while realizing the topology.
// This test fails at once if a build type ever reintroduces -DNDEBUG.
TEST(NdebugGuardTest, BuiltWithoutNdebug) {
#ifdef NDEBUG
  FAIL() << "walkopt must be compiled without NDEBUG against Debian's Simbody";
#else
  SUCCEED();
#endif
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
