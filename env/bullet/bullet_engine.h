#ifndef WALKOPT_ENV_BULLET_BULLET_ENGINE_H_
#define WALKOPT_ENV_BULLET_BULLET_ENGINE_H_

// Internal to env/: what the Bullet engine shows beyond the PhysicsEngine interface (tests).

#include <vector>

#include "env/physics_engine.h"

namespace walkopt {

// For a Bullet engine: per sole box (left foot's four, then the right's), 1 when it had a
// contact point within 0.1 mm of the terrain in the last step. Empty for other engines or
// feet that are not boxes.
std::vector<int> BulletTouchingSoleBoxes(const PhysicsEngine& engine);

}  // namespace walkopt

#endif  // WALKOPT_ENV_BULLET_BULLET_ENGINE_H_
