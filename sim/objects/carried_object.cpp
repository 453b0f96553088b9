#include "sim/objects/carried_object.hpp"

namespace cocarry::sim {

Eigen::Vector3d bounding_center(const ObjectSpec& s) {
  if (s.kind == ObjectKind::kTable) return Eigen::Vector3d(0, 0, 0.5 * (s.size.z() - s.table_height));
  return Eigen::Vector3d::Zero();
}

Eigen::Vector3d bounding_half_extents(const ObjectSpec& s) {
  const Eigen::Vector3d& d = s.size;
  switch (s.kind) {
    case ObjectKind::kTable: return Eigen::Vector3d(d.x() / 2, d.y() / 2, s.table_height / 2);
    case ObjectKind::kBucket: return Eigen::Vector3d(d.x() / 2, d.x() / 2, d.z() / 2);
    case ObjectKind::kPipe: return Eigen::Vector3d(d.x() / 2, d.y() / 2, d.y() / 2);
    default: return d / 2;
  }
}

CarriedObject::CarriedObject(btMultiBodyDynamicsWorld& world, const ObjectSpec& spec, const Eigen::Isometry3d& pose,
                             int collide_with)
    : world_(world), spec_(spec) {
  const Eigen::Vector3d& d = spec.size;
  const double m = spec.mass;
  btCollisionShape* shape = nullptr;
  switch (spec.kind) {
    case ObjectKind::kBucket: {
      auto c = std::make_unique<btCylinderShapeZ>(btVector3(d.x() / 2, d.x() / 2, d.z() / 2));
      shape = c.get();
      shapes_.push_back(std::move(c));
      const double r = d.x() / 2, h = d.z();
      inertia_ = Eigen::Vector3d(m * (3 * r * r + h * h) / 12, m * (3 * r * r + h * h) / 12, m * r * r / 2);
      break;
    }
    case ObjectKind::kPipe: {
      if (spec.square_section) {
        auto b = std::make_unique<btBoxShape>(btVector3(d.x() / 2, d.y() / 2, d.y() / 2));
        shape = b.get();
        shapes_.push_back(std::move(b));
        const double a = d.y(), l = d.x();
        inertia_ = Eigen::Vector3d(m * a * a / 6, m * (a * a + l * l) / 12, m * (a * a + l * l) / 12);
        break;
      }
      auto c = std::make_unique<btCylinderShapeX>(btVector3(d.x() / 2, d.y() / 2, d.y() / 2));
      shape = c.get();
      shapes_.push_back(std::move(c));
      const double r = d.y() / 2, l = d.x();
      inertia_ = Eigen::Vector3d(m * r * r / 2, m * (3 * r * r + l * l) / 12, m * (3 * r * r + l * l) / 12);
      break;
    }
    case ObjectKind::kTable: {
      // Top plus four legs; the legs are light (inertia of the top only, documented).
      auto compound = std::make_unique<btCompoundShape>();
      auto top = std::make_unique<btBoxShape>(btVector3(d.x() / 2, d.y() / 2, d.z() / 2));
      compound->addChildShape(btTransform::getIdentity(), top.get());
      const double leg = spec.table_height - d.z();
      auto legs = std::make_unique<btBoxShape>(btVector3(0.02, 0.02, leg / 2));
      for (int sx = -1; sx <= 1; sx += 2)
        for (int sy = -1; sy <= 1; sy += 2)
          compound->addChildShape(btTransform(btQuaternion::getIdentity(),
                                              btVector3(sx * (d.x() / 2 - 0.05), sy * (d.y() / 2 - 0.05), -d.z() / 2 - leg / 2)),
                                  legs.get());
      shape = compound.get();
      shapes_.push_back(std::move(top));
      shapes_.push_back(std::move(legs));
      shapes_.push_back(std::move(compound));
      inertia_ = Eigen::Vector3d(m * (d.y() * d.y() + d.z() * d.z()) / 12, m * (d.x() * d.x() + d.z() * d.z()) / 12,
                                 m * (d.x() * d.x() + d.y() * d.y()) / 12);
      break;
    }
    default: {
      auto b = std::make_unique<btBoxShape>(btVector3(d.x() / 2, d.y() / 2, d.z() / 2));
      shape = b.get();
      shapes_.push_back(std::move(b));
      inertia_ = Eigen::Vector3d(m * (d.y() * d.y() + d.z() * d.z()) / 12, m * (d.x() * d.x() + d.z() * d.z()) / 12,
                                 m * (d.x() * d.x() + d.y() * d.y()) / 12);
      break;
    }
  }
  shape->setMargin(0.001);
  body_ = std::make_unique<btMultiBody>(0, m, to_bt(inertia_), false, false);
  body_->finalizeMultiDof();
  body_->setLinearDamping(0);
  body_->setAngularDamping(0);
  body_->setCanSleep(false);
  body_->setBaseWorldTransform(to_bt(pose));
  collider_ = std::make_unique<btMultiBodyLinkCollider>(body_.get(), -1);
  collider_->setCollisionShape(shape);
  collider_->setFriction(spec.friction);
  collider_->setWorldTransform(to_bt(pose));
  body_->setBaseCollider(collider_.get());
  world_.addMultiBody(body_.get(), kGroupObject, collide_with);
  world_.addCollisionObject(collider_.get(), kGroupObject, collide_with);
}

CarriedObject::~CarriedObject() {
  world_.removeCollisionObject(collider_.get());
  world_.removeMultiBody(body_.get());
}

Eigen::Isometry3d CarriedObject::pose() const { return to_eigen(body_->getBaseWorldTransform()); }
Eigen::Vector3d CarriedObject::velocity() const { return to_eigen(body_->getBaseVel()); }
Eigen::Vector3d CarriedObject::angular_velocity() const { return to_eigen(body_->getBaseOmega()); }

Eigen::Isometry3d CarriedObject::handle_pose(const std::string& h) const {
  auto it = spec_.handles.find(h);
  return it == spec_.handles.end() ? pose() : pose() * it->second;
}

Eigen::Vector3d CarriedObject::point_velocity(const Eigen::Vector3d& p) const {
  return velocity() + angular_velocity().cross(p - pose().translation());
}

void CarriedObject::apply(const Wrench& w, const Eigen::Vector3d& p) {
  body_->addBaseForce(to_bt(w.f));
  body_->addBaseTorque(to_bt(Eigen::Vector3d(w.n + (p - pose().translation()).cross(w.f))));
}

}  // namespace cocarry::sim
