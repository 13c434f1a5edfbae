#include "twin/collision_scene.hpp"

#include <algorithm>
#include <map>
#include <set>

#include <BulletCollision/CollisionShapes/btHeightfieldTerrainShape.h>
#include <btBulletCollisionCommon.h>

namespace tandem::twin {
namespace {

// Parts touch parts; rays see parts and the ground; the ground touches nothing.
constexpr int kPartGroup = 1;
constexpr int kGroundGroup = 2;
constexpr int kRayGroup = 4;
constexpr int kNoPart = -1;

btVector3 vec(const std::array<double, 3>& a) {
  return {btScalar(a[0]), btScalar(a[1]), btScalar(a[2])};
}

btTransform origin_of(const std::array<double, 3>& xyz, const std::array<double, 3>& rpy) {
  btQuaternion q;
  q.setEulerZYX(btScalar(rpy[2]), btScalar(rpy[1]), btScalar(rpy[0]));  // URDF: Rz Ry Rx
  return btTransform(q, vec(xyz));
}

struct Part {
  int machine = 0;
  std::string link;
  std::string name;
  btTransform in_link;
  std::unique_ptr<btBoxShape> shape;
  std::unique_ptr<btCollisionObject> object;
};

struct MachineEntry {
  std::string id;
  Chain chain;
  std::vector<std::size_t> parts;
  std::set<std::pair<std::string, std::string>> self_pairs;
  std::map<std::string, btTransform> link_pose;  // from the last set_pose
};

Vec3 plain(const btVector3& v) { return {double(v.x()), double(v.y()), double(v.z())}; }

}  // namespace

struct CollisionScene::Impl : public btOverlapFilterCallback {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &config};
  std::unique_ptr<btHeightfieldTerrainShape> ground_shape;
  btCollisionObject ground;
  double min_z = 0, max_z = 0;
  std::vector<Part> parts;
  std::vector<MachineEntry> machines;

  [[nodiscard]] bool reportable(int a, int b) const {
    if (a == kNoPart || b == kNoPart) return false;
    const Part& pa = parts[static_cast<std::size_t>(a)];
    const Part& pb = parts[static_cast<std::size_t>(b)];
    if (pa.machine != pb.machine) return true;
    const auto& allowed = machines[static_cast<std::size_t>(pa.machine)].self_pairs;
    return allowed.count({pa.link, pb.link}) > 0 || allowed.count({pb.link, pa.link}) > 0;
  }

  bool needBroadphaseCollision(btBroadphaseProxy* p0, btBroadphaseProxy* p1) const override {
    if ((p0->m_collisionFilterGroup & p1->m_collisionFilterMask) == 0 ||
        (p1->m_collisionFilterGroup & p0->m_collisionFilterMask) == 0) {
      return false;
    }
    const auto* a = static_cast<const btCollisionObject*>(p0->m_clientObject);
    const auto* b = static_cast<const btCollisionObject*>(p1->m_clientObject);
    return reportable(a->getUserIndex(), b->getUserIndex());
  }

  void bind(const terrain::Heightfield& g) {
    if (ground_shape) world.removeCollisionObject(&ground);
    ground_shape = std::make_unique<btHeightfieldTerrainShape>(
        g.nx(), g.ny(), g.data(), btScalar(min_z), btScalar(max_z), 2, false);
    const double c = g.cell_size();
    ground_shape->setLocalScaling(btVector3(btScalar(c), btScalar(c), 1));
    // Bullet centres the shape on its bounding box; heights are at cell centres.
    const double cx = g.cell_x(0) + 0.5 * (g.nx() - 1) * c;
    const double cy = g.cell_y(0) + 0.5 * (g.ny() - 1) * c;
    ground.setCollisionShape(ground_shape.get());
    ground.setWorldTransform(
        btTransform(btQuaternion::getIdentity(),
                    btVector3(btScalar(cx), btScalar(cy), btScalar(0.5 * (min_z + max_z)))));
    ground.setUserIndex(kNoPart);
    world.addCollisionObject(&ground, kGroundGroup, kRayGroup);
  }
};

CollisionScene::CollisionScene(const terrain::Heightfield& ground, double min_z, double max_z)
    : impl_(std::make_unique<Impl>()) {
  impl_->min_z = min_z;
  impl_->max_z = max_z;
  impl_->world.getPairCache()->setOverlapFilterCallback(impl_.get());
  impl_->bind(ground);
}

CollisionScene::~CollisionScene() {
  for (Part& p : impl_->parts) impl_->world.removeCollisionObject(p.object.get());
  impl_->world.removeCollisionObject(&impl_->ground);
}

void CollisionScene::rebind_ground(const terrain::Heightfield& ground) {
  impl_->bind(ground);
  ground_stale_ = true;
}

int CollisionScene::add_machine(
    const std::string& id, const Chain& chain,
    const std::vector<std::pair<std::string, std::string>>& self_pairs) {
  const int handle = static_cast<int>(impl_->machines.size());
  // Registered first: Bullet asks the pair filter about each part as it is added.
  impl_->machines.push_back({id, chain, {}, {self_pairs.begin(), self_pairs.end()}, {}});
  MachineEntry& entry = impl_->machines.back();
  for (const LinkGeometry& link : chain.links) {
    for (std::size_t k = 0; k < link.boxes.size(); ++k) {
      const Box& box = link.boxes[k];
      Part p;
      p.machine = handle;
      p.link = link.name;
      p.name = id + "/" + link.name + (link.boxes.size() > 1 ? "#" + std::to_string(k) : "");
      p.in_link = origin_of(box.origin, box.rpy);
      p.shape = std::make_unique<btBoxShape>(vec(box.size) * btScalar(0.5));
      p.object = std::make_unique<btCollisionObject>();
      p.object->setCollisionShape(p.shape.get());
      p.object->setUserIndex(static_cast<int>(impl_->parts.size()));
      entry.parts.push_back(impl_->parts.size());
      btCollisionObject* object = p.object.get();
      impl_->parts.push_back(std::move(p));
      impl_->world.addCollisionObject(object, kPartGroup, kPartGroup | kRayGroup);
    }
  }
  return handle;
}

void CollisionScene::set_pose(int machine, const Base& base,
                              const std::vector<JointValue>& joints) {
  MachineEntry& m = impl_->machines[static_cast<std::size_t>(machine)];
  std::map<std::string, btTransform>& link_pose = m.link_pose;
  // Yaw, then the ground's tilt: pitch raises the front (about -y), roll the left side.
  btQuaternion tilt;
  tilt.setEulerZYX(btScalar(base.yaw), btScalar(-base.pitch), btScalar(base.roll));
  link_pose[m.chain.root] =
      btTransform(tilt, btVector3(btScalar(base.x), btScalar(base.y), btScalar(base.z)));
  for (const JointFrame& j : m.chain.joints) {
    double q = 0;
    for (const JointValue& v : joints) {
      if (v.joint == j.name) q = v.value;
    }
    btTransform t = link_pose[j.parent] * origin_of(j.xyz, j.rpy);
    if (!j.fixed) t = t * btTransform(btQuaternion(vec(j.axis), btScalar(q)));
    link_pose[j.child] = t;
  }
  for (std::size_t index : m.parts) {
    Part& p = impl_->parts[index];
    p.object->setWorldTransform(link_pose[p.link] * p.in_link);
  }
  aabbs_stale_ = true;
}

std::vector<OrientedBox> CollisionScene::boxes() const {
  std::vector<OrientedBox> out;
  out.reserve(impl_->parts.size());
  for (const Part& p : impl_->parts) {
    const btTransform& t = p.object->getWorldTransform();
    OrientedBox b;
    b.centre = plain(t.getOrigin());
    for (int k = 0; k < 3; ++k) b.axis[k] = plain(t.getBasis().getColumn(k));
    const btVector3 h = p.shape->getHalfExtentsWithMargin();
    for (int k = 0; k < 3; ++k) b.half[k] = double(h[k]);
    b.machine = p.machine;
    out.push_back(b);
  }
  return out;
}

Frame CollisionScene::link_frame(int machine, const std::string& link) const {
  const MachineEntry& m = impl_->machines[static_cast<std::size_t>(machine)];
  auto it = m.link_pose.find(link);
  Frame f;
  if (it == m.link_pose.end()) return f;
  f.origin = plain(it->second.getOrigin());
  for (int k = 0; k < 3; ++k) f.axis[k] = plain(it->second.getBasis().getColumn(k));
  return f;
}

std::vector<std::pair<std::string, std::string>> CollisionScene::contacts() {
  impl_->world.performDiscreteCollisionDetection();
  std::vector<std::pair<std::string, std::string>> out;
  const int n = impl_->dispatcher.getNumManifolds();
  for (int i = 0; i < n; ++i) {
    const btPersistentManifold* m = impl_->dispatcher.getManifoldByIndexInternal(i);
    bool touching = false;
    for (int k = 0; k < m->getNumContacts(); ++k)
      touching = touching || m->getContactPoint(k).getDistance() < 0;
    if (!touching) continue;
    const int a = m->getBody0()->getUserIndex(), b = m->getBody1()->getUserIndex();
    if (!impl_->reportable(a, b)) continue;
    std::string na = impl_->parts[static_cast<std::size_t>(a)].name;
    std::string nb = impl_->parts[static_cast<std::size_t>(b)].name;
    if (nb < na) std::swap(na, nb);
    out.emplace_back(std::move(na), std::move(nb));
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::optional<double> CollisionScene::ray_test(const Vec3& from, const Vec3& to) {
  if (ground_stale_) {
    impl_->ground_shape->buildAccelerator();
    ground_stale_ = false;
  }
  if (aabbs_stale_) {
    impl_->world.updateAabbs();
    aabbs_stale_ = false;
  }
  const btVector3 a(btScalar(from.x), btScalar(from.y), btScalar(from.z));
  const btVector3 b(btScalar(to.x), btScalar(to.y), btScalar(to.z));
  btCollisionWorld::ClosestRayResultCallback hit(a, b);
  hit.m_collisionFilterGroup = kRayGroup;
  hit.m_collisionFilterMask = kPartGroup | kGroundGroup;
  impl_->world.rayTest(a, b, hit);
  if (!hit.hasHit()) return std::nullopt;
  return double(hit.m_closestHitFraction) * double((b - a).length());
}

}  // namespace tandem::twin
