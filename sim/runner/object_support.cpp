#include "sim/runner/object_support.hpp"

#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

namespace cocarry::sim {

namespace {

bool is_fixture(const btCollisionObject* o, const std::vector<std::unique_ptr<btRigidBody>>& fixtures) {
  for (const auto& f : fixtures)
    if (f.get() == o) return true;
  return false;
}

bool is_part_of(const btCollisionObject* o, const btMultiBody* body) {
  const btMultiBodyLinkCollider* c = btMultiBodyLinkCollider::upcast(o);
  return c != nullptr && c->m_multiBody == body;
}

}  // namespace

double fixture_support_force(btMultiBodyDynamicsWorld& world, const btMultiBody* object,
                             const std::vector<std::unique_ptr<btRigidBody>>& fixtures, double dt) {
  if (object == nullptr || fixtures.empty() || !(dt > 0)) return 0.0;
  btDispatcher* d = world.getDispatcher();
  double impulse = 0.0;
  for (int i = 0; i < d->getNumManifolds(); ++i) {
    const btPersistentManifold* m = d->getManifoldByIndexInternal(i);
    const btCollisionObject* a = m->getBody0();
    const btCollisionObject* b = m->getBody1();
    const bool pair = (is_fixture(a, fixtures) && is_part_of(b, object)) || (is_fixture(b, fixtures) && is_part_of(a, object));
    if (!pair) continue;
    for (int k = 0; k < m->getNumContacts(); ++k) impulse += m->getContactPoint(k).getAppliedImpulse();
  }
  return impulse / dt;
}

}  // namespace cocarry::sim
