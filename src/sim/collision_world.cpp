#include "hernav/sim/collision_world.hpp"

#include <BulletCollision/CollisionDispatch/btCollisionWorld.h>
#include <btBulletCollisionCommon.h>

#include <Eigen/Geometry>

#include <vector>

namespace hernav::sim {

struct CollisionWorld::Bullet {
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &configuration};
  std::vector<std::unique_ptr<btTriangleMesh>> meshes;
  std::vector<std::unique_ptr<btBvhTriangleMeshShape>> shapes;
  std::vector<std::unique_ptr<btCollisionObject>> objects;
  std::unique_ptr<btCylinderShape> agent;
  std::unique_ptr<btCollisionObject> probe;  // the agent's body for overlap tests

  ~Bullet() {
    for (auto& object : objects) world.removeCollisionObject(object.get());
  }
};

namespace {

// Counts contacts that actually penetrate (touching at a distance does not block).
struct PenetrationCallback : btCollisionWorld::ContactResultCallback {
  bool hit = false;
  btScalar addSingleResult(btManifoldPoint& point, const btCollisionObjectWrapper*, int, int,
                           const btCollisionObjectWrapper*, int, int) override {
    if (point.getDistance() < -1e-4f) hit = true;
    return 0;
  }
};

}  // namespace

CollisionWorld::CollisionWorld(const Scene& scene, double agent_radius, double agent_height)
    : bullet_(std::make_unique<Bullet>()) {
  // The cylinder stands from just above the floor (so the floor itself is never an obstacle)
  // up to the agent's height.
  const float body = static_cast<float>(agent_height) - kStepHeight;
  centre_height_ = scene.floor_height + kStepHeight + body / 2;
  bullet_->agent = std::make_unique<btCylinderShape>(
      btVector3(static_cast<btScalar>(agent_radius), body / 2, static_cast<btScalar>(agent_radius)));
  bullet_->agent->setMargin(0.0f);

  for (const auto& part : scene.parts) {
    if (!part.collide) continue;
    auto mesh = std::make_unique<btTriangleMesh>(true, false);
    for (std::size_t t = 0; t + 2 < part.indices.size(); t += 3) {
      const auto& a = part.positions[part.indices[t]];
      const auto& b = part.positions[part.indices[t + 1]];
      const auto& c = part.positions[part.indices[t + 2]];
      if ((b - a).cross(c - a).squaredNorm() < 1e-16f) continue;  // degenerate triangles break Bullet's BVH
      mesh->addTriangle(btVector3(a.x(), a.y(), a.z()), btVector3(b.x(), b.y(), b.z()), btVector3(c.x(), c.y(), c.z()));
      ++triangles_;
    }
    if (mesh->getNumTriangles() == 0) continue;
    auto shape = std::make_unique<btBvhTriangleMeshShape>(mesh.get(), true);
    auto object = std::make_unique<btCollisionObject>();
    object->setCollisionShape(shape.get());
    bullet_->world.addCollisionObject(object.get());
    bullet_->meshes.push_back(std::move(mesh));
    bullet_->shapes.push_back(std::move(shape));
    bullet_->objects.push_back(std::move(object));
  }
  bullet_->probe = std::make_unique<btCollisionObject>();
  bullet_->probe->setCollisionShape(bullet_->agent.get());
  bullet_->world.updateAabbs();
}

CollisionWorld::~CollisionWorld() = default;

bool CollisionWorld::overlaps(const Eigen::Vector2d& position) const {
  btTransform at;
  at.setIdentity();
  at.setOrigin(btVector3(static_cast<btScalar>(position.x()), centre_height_, static_cast<btScalar>(position.y())));
  bullet_->probe->setWorldTransform(at);
  PenetrationCallback callback;
  bullet_->world.contactTest(bullet_->probe.get(), callback);
  return callback.hit;
}

bool CollisionWorld::sweep_hits(const Eigen::Vector2d& from, const Eigen::Vector2d& to) const {
  btTransform start, end;
  start.setIdentity();
  end.setIdentity();
  start.setOrigin(btVector3(static_cast<btScalar>(from.x()), centre_height_, static_cast<btScalar>(from.y())));
  end.setOrigin(btVector3(static_cast<btScalar>(to.x()), centre_height_, static_cast<btScalar>(to.y())));
  btCollisionWorld::ClosestConvexResultCallback callback(start.getOrigin(), end.getOrigin());
  bullet_->world.convexSweepTest(bullet_->agent.get(), start, end, callback);
  return callback.hasHit();
}

}  // namespace hernav::sim
