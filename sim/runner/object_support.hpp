#pragma once
// The normal force that fixtures (the scenario's stands) exert on the carried object: the plant's
// truth of how much of the object no one is holding. The fault campaign uses it to tell a
// partner's let-go the robot can feel from one a stand absorbs (docs/faults.md).
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

#include <memory>
#include <vector>

namespace cocarry::sim {

/// [N] the sum of the contact impulses between `object` (any of its colliders) and `fixtures`
/// over the world's last step, divided by that step `dt`; 0 when they do not touch.
double fixture_support_force(btMultiBodyDynamicsWorld& world, const btMultiBody* object,
                             const std::vector<std::unique_ptr<btRigidBody>>& fixtures, double dt);

}  // namespace cocarry::sim
