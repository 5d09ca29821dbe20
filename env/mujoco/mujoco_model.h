#ifndef WALKOPT_ENV_MUJOCO_MUJOCO_MODEL_H_
#define WALKOPT_ENV_MUJOCO_MUJOCO_MODEL_H_

// The MuJoCo engine's model of the NAO, written as MJCF from the robot model every engine
// builds its world from (RobotModel::merged_bodies), so all engines see one robot.

#include <string>
#include <vector>

#include "env/env_config.h"
#include "env/robot_model.h"

namespace walkopt {

// MJCF text: a free torso, one hinge per merged body (no MuJoCo limits, damping or armature:
// the stops belong to walkopt's servo model), the bodies' mass properties as given, one sphere
// geom per contact sphere (ModelGeometry::spheres order, named "sphere<i>") that collides with
// the terrain only, and the terrain: on flat ground the plane z = 0, on an uphill ramp that
// plane and the uphill plane from ramp_start_x (their union is the Terrain's solid); on a course
// or a downhill ramp a static box under each face (Terrain::FaceSlabs, as Bullet builds it).
// Every terrain geom takes the same contact settings: env.mujoco's soft constraint (solref,
// solimp) and friction cones with the config's mu_static.
std::string MujocoModelXml(const RobotModel& model, const EnvConfig& config);

}  // namespace walkopt

#endif  // WALKOPT_ENV_MUJOCO_MUJOCO_MODEL_H_
