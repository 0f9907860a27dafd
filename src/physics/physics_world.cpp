// PhysicsWorld: the true world as a Box2D 2.4 world (the only Box2D user in Fleet).
//
// Units: 1 Box2D metre = 1 cell; cell (x, y) is the unit square centred on (x, y).
//
// Bodies (created in a fixed order, so runs are reproducible):
//   - robots by id: dynamic bodies, one square box fixture of side `size`, zero gravity,
//     fixed rotation, no damping, no friction/restitution, never asleep;
//   - the grid's border: four static walls (kBorderThickness thick) just outside the map,
//     so a robot pushed towards the edge (e.g. by a drop onto it) stays inside the world;
//     a contact with them is a robot-obstacle contact whose `other` is -1;
//   - obstacle blocks: the prior map (`WorldSpec::blocked` merged by mergeIntoBlocks,
//     row-major, source 0), then hidden obstacles (cells not already covered, merged, source
//     1), then drops, added by dropObstacle() between steps (source 2). Their indices (the
//     order of obstacleBlocks()) never change.
// Every obstacle block is one static body with one box fixture of the block's exact extent
// ([lo.x - 0.5, hi.x + 0.5] x [lo.y - 0.5, hi.y + 0.5]). Box2D adds its polygon skin
// (b2_polygonRadius = 0.01) around every polygon, so two shapes "touch" when their exact
// extents are within ~0.02: a 0.8 robot centred in a 1-wide corridor keeps 0.1 per side and
// touches nothing.
//
// Streaming (so that a large map costs nothing per step): Box2D 2.4 walks its whole body list
// several times per step, static bodies included, so a block is in the Box2D world only while
// something is near it. The grid is cut into kTileCells x kTileCells tiles, each listing the
// blocks that overlap it; a tile is live while it is in use, and a block has its body while
// at least one of its tiles is live. A tile is in use when, before a step, a robot (not frozen)
// is within kNearMargin cells of it beyond its half size plus its move in that step (so every
// block it could touch during the step is a body before the step begins), and when a query
// (obstacleCellsInBox, firstObstacleHit) covers it (so queries see every block). A tile
// unused for more than kKeepSeconds of simulated time is dropped with its bodies (checked
// before each step). All of this is a function of the run, so runs stay reproducible; a block
// that is a body behaves exactly as if it had always been one (the same body and fixture).
// Only the order in which Box2D reports several contacts that begin in one step, and the
// order in which its solver visits several contacts of one robot, can depend on which bodies
// were created when.
//
// Precision: Box2D stores positions as float. So that a robot follows its command exactly,
// the world keeps each robot's position and velocity in double and uses Box2D as the
// authority only when something touches the robot: before a step every body is placed at
// float(position) with velocity float(velocity); after the step a robot that has no touching
// Box2D contact (so no contact constraint acted on it) advances by exactly velocity * dt in
// double, and a robot with a touching contact takes Box2D's resulting position and velocity.
//
// Contact time convention: a ContactEvent's time is time() at the START of the step during
// which Box2D reported the begin-contact. Box2D updates contacts at the start of b2World::Step
// from the poses reached by the previous step, so this is the simulated instant of the poses
// found touching (a contact caught by Box2D's continuous (TOI) phase inside a step also gets
// the step's start time). A contact whose poses are reached by the last step taken is reported
// by the next step.
//
// Each step uses 8 velocity and 3 position iterations; time() is the running sum of the dt's.
// Box2D clamps a body's move to b2_maxTranslation (2 m) per step and the double integration
// above does not sweep: the caller keeps every step's move small (Simulation sub-steps so no
// robot moves more than a quarter of its size per step), so contacts are seen.
//
// A frozen robot (freeze(), a trapped robot) is a static body from then on: it never moves,
// other robots collide with it, and it touches no obstacle any more (static-static).
//
// Contacts: every begin-contact is counted; the first kMaxRecordedContacts are also kept as
// events (a long run whose robots keep touching and leaving does not grow memory per step).

#include <box2d/box2d.h>
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>

#include "fleet/physics/physics_world.hpp"

namespace fleet {
namespace {

constexpr int kVelocityIterations = 8;
constexpr int kPositionIterations = 3;

// User data (body and fixture `pointer`): (index << 2) | tag; 0 means "not ours".
constexpr std::uintptr_t kRobotTag = 1;
constexpr std::uintptr_t kObstacleTag = 2;
constexpr std::uintptr_t kBorderTag = 3;  // index 0; reported as obstacle -1

// Thickness (cells) of the walls around the grid.
constexpr float kBorderThickness = 2.0f;

// Streaming (see the file comment): tile side (cells), how far beyond its half size and its
// move a robot keeps tiles in use (cells), how long an unused tile stays live (seconds).
constexpr int kTileCells = 8;
constexpr double kNearMargin = 1.0;
constexpr double kKeepSeconds = 1.0;
// A query's box grows by this (cells, more than Box2D's polygon skin) when choosing tiles.
constexpr double kQuerySlack = 0.1;

std::uintptr_t encode(std::uintptr_t tag, int index) {
  return (static_cast<std::uintptr_t>(index) << 2) | tag;
}
std::uintptr_t tagOf(std::uintptr_t data) {
  return data & 3u;
}
int indexOf(std::uintptr_t data) {
  return static_cast<int>(data >> 2);
}
std::uintptr_t dataOf(b2Fixture* fixture) {
  return fixture->GetUserData().pointer;
}

b2Vec2 toB2(const Vec2& v) {
  return {static_cast<float>(v.x()), static_cast<float>(v.y())};
}
Vec2 fromB2(const b2Vec2& v) {
  return {static_cast<double>(v.x), static_cast<double>(v.y)};
}

// Records begin-contacts between robots and between a robot and an obstacle block.
class ContactRecorder : public b2ContactListener {
 public:
  ContactRecorder(std::vector<ContactEvent>& out, std::uint64_t& robotRobot,
                  std::uint64_t& robotObstacle, const double& stepStart)
      : out_(out), robotRobot_(robotRobot), robotObstacle_(robotObstacle), stepStart_(stepStart) {}

  void BeginContact(b2Contact* contact) override {
    const std::uintptr_t a = dataOf(contact->GetFixtureA());
    const std::uintptr_t b = dataOf(contact->GetFixtureB());
    ContactEvent event;
    event.time = stepStart_;
    if (tagOf(a) == kRobotTag && tagOf(b) == kRobotTag) {
      event.kind = ContactEvent::Kind::RobotRobot;
      event.robot = std::min(indexOf(a), indexOf(b));
      event.other = std::max(indexOf(a), indexOf(b));
    } else if (tagOf(a) == kRobotTag && isWall(b)) {
      event.kind = ContactEvent::Kind::RobotObstacle;
      event.robot = indexOf(a);
      event.other = wallIndex(b);
    } else if (isWall(a) && tagOf(b) == kRobotTag) {
      event.kind = ContactEvent::Kind::RobotObstacle;
      event.robot = indexOf(b);
      event.other = wallIndex(a);
    } else {
      return;
    }
    ++(event.kind == ContactEvent::Kind::RobotRobot ? robotRobot_ : robotObstacle_);
    if (out_.size() < PhysicsWorld::kMaxRecordedContacts) out_.push_back(event);
  }

 private:
  static bool isWall(std::uintptr_t data) {
    return tagOf(data) == kObstacleTag || tagOf(data) == kBorderTag;
  }
  static int wallIndex(std::uintptr_t data) {
    return tagOf(data) == kBorderTag ? -1 : indexOf(data);
  }

  std::vector<ContactEvent>& out_;
  std::uint64_t& robotRobot_;
  std::uint64_t& robotObstacle_;
  const double& stepStart_;
};

// Collects the obstacle blocks whose fixture AABB overlaps a query box.
class BlockQuery : public b2QueryCallback {
 public:
  bool ReportFixture(b2Fixture* fixture) override {
    const std::uintptr_t data = dataOf(fixture);
    if (tagOf(data) == kObstacleTag) blocks.push_back(indexOf(data));
    return true;
  }
  std::vector<int> blocks;  ///< block indices, in Box2D's report order
};

// Keeps the closest obstacle hit along a ray; robot fixtures are filtered out.
class ClosestObstacleRay : public b2RayCastCallback {
 public:
  float ReportFixture(b2Fixture* fixture, const b2Vec2& /*point*/, const b2Vec2& normal,
                      float fraction) override {
    const std::uintptr_t data = dataOf(fixture);
    if (tagOf(data) != kObstacleTag) return -1.0f;  // not an obstacle: ignore, go on
    const int index = indexOf(data);
    if (block < 0 || fraction < bestFraction || (fraction == bestFraction && index < block)) {
      block = index;
      bestFraction = fraction;
      bestNormal = normal;
    }
    return fraction;  // clip the ray to this hit
  }
  int block = -1;           ///< closest block hit, -1 if none
  float bestFraction = 0;   ///< its fraction along the segment
  b2Vec2 bestNormal{0, 0};  ///< its face normal
};

// A static body at `centre` with one box fixture of half extents `halfExtent`, frictionless
// and inelastic, body and fixture tagged `data`: a border wall or an obstacle block.
b2Body* createStaticBox(b2World& world, b2Vec2 centre, b2Vec2 halfExtent, std::uintptr_t data) {
  b2BodyDef def;
  def.type = b2_staticBody;
  def.position = centre;
  def.userData.pointer = data;
  b2Body* body = world.CreateBody(&def);
  b2PolygonShape box;
  box.SetAsBox(halfExtent.x, halfExtent.y);
  b2FixtureDef fixture;
  fixture.shape = &box;
  fixture.friction = 0.0f;
  fixture.restitution = 0.0f;
  fixture.userData.pointer = data;
  body->CreateFixture(&fixture);
  return body;
}

bool touchesAnything(const b2Body* body) {
  for (const b2ContactEdge* edge = body->GetContactList(); edge != nullptr; edge = edge->next)
    if (edge->contact->IsTouching()) return true;
  return false;
}

// FNV-1a 64 over the 8 bytes of a double's bits, least significant byte first.
void fnvMix(std::uint64_t& hash, double value) {
  const auto bits = std::bit_cast<std::uint64_t>(value);
  for (int byte = 0; byte < 8; ++byte) {
    hash ^= (bits >> (8 * byte)) & 0xffu;
    hash *= 1099511628211ull;
  }
}

}  // namespace

// One kTileCells x kTileCells square of the grid and the blocks that overlap it.
struct Tile {
  std::vector<int> blocks;  // block indices, ascending
  double lastUse = 0.0;     // simulated time it was last in use
  bool live = false;
};

struct PhysicsWorld::Impl {
  explicit Impl(const WorldSpec& spec);

  void addBlocks(const std::vector<ObstacleBlock>& newBlocks);
  void addCells(const std::vector<Cell>& cells, int source, int eventIndex);
  void addBorder(int width, int height);
  int checkedRobot(int robot) const;

  // streaming (see the file comment)
  void createBlockBody(int index);
  // marks every tile that a box [lo, hi] (cell units) overlaps as in use now, making it live
  void useTilesInBox(const Vec2& lo, const Vec2& hi);
  // the tiles near each moving robot are in use; tiles unused for kKeepSeconds are dropped
  void streamBeforeStep(double dt);
  void makeLive(int tile);
  void dropTile(int tile);

  // Members in construction order: the recorder outlives the Box2D world that points to it.
  std::vector<ContactEvent> contacts;
  std::uint64_t robotRobotContacts = 0;
  std::uint64_t robotObstacleContacts = 0;
  double time = 0.0;
  double stepStart = 0.0;  // time() at the start of the step in progress
  ContactRecorder recorder{contacts, robotRobotContacts, robotObstacleContacts, stepStart};
  b2World world{b2Vec2(0.0f, 0.0f)};
  std::vector<DropEvent> events;
  Grid<std::uint8_t> covered;  // 1 where some obstacle block already covers the cell
  std::vector<ObstacleBlock> blocks;
  std::vector<b2Body*> blockBodies;  // per block: its body while live, else nullptr
  std::vector<int> blockLiveTiles;   // per block: how many of its tiles are live
  int tilesX = 0;
  int tilesY = 0;
  std::vector<Tile> tiles;     // row-major
  std::vector<int> liveTiles;  // indices of the live tiles
  std::size_t liveBodies = 0;  // obstacle blocks that are bodies now
  std::vector<b2Body*> robots;
  std::vector<double> halfSizes;     // per robot: half its side (cells)
  std::vector<Vec2> positions;       // authoritative robot centres (double)
  std::vector<Vec2> velocities;      // velocity for the next step / of the last step
  std::vector<std::uint8_t> frozen;  // 1 once freeze() made the robot static
};

PhysicsWorld::Impl::Impl(const WorldSpec& spec)
    : events(spec.events),
      covered(spec.width(), spec.height(), 0),
      tilesX((spec.width() + kTileCells - 1) / kTileCells),
      tilesY((spec.height() + kTileCells - 1) / kTileCells),
      tiles(static_cast<std::size_t>(tilesX) * static_cast<std::size_t>(tilesY)) {
  world.SetContactListener(&recorder);
  world.SetAllowSleeping(false);

  for (std::size_t id = 0; id < spec.robots.size(); ++id) {
    const RobotSpec& robot = spec.robots[id];
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.position = toB2(centreOf(robot.start));
    def.fixedRotation = true;
    def.bullet = false;
    def.allowSleep = false;
    def.linearDamping = 0.0f;
    def.angularDamping = 0.0f;
    def.userData.pointer = encode(kRobotTag, static_cast<int>(id));
    b2Body* body = world.CreateBody(&def);

    b2PolygonShape box;
    const auto half = static_cast<float>(robot.size / 2.0);
    box.SetAsBox(half, half);
    b2FixtureDef fixture;
    fixture.shape = &box;
    fixture.density = 1.0f;
    fixture.friction = 0.0f;
    fixture.restitution = 0.0f;
    fixture.userData.pointer = def.userData.pointer;
    body->CreateFixture(&fixture);

    robots.push_back(body);
    halfSizes.push_back(robot.size / 2.0);
    positions.push_back(centreOf(robot.start));
    velocities.push_back(Vec2::Zero());
    frozen.push_back(0);
  }
  addBorder(spec.width(), spec.height());

  const std::vector<ObstacleBlock> prior = mergeIntoBlocks(spec.blocked, 0);
  blocks.reserve(prior.size());  // later ones (hidden, drops) grow them as they come
  blockBodies.reserve(prior.size());
  blockLiveTiles.reserve(prior.size());
  addBlocks(prior);
  std::vector<Cell> hidden;
  for (const ObstacleSpec& obstacle : spec.hiddenObstacles)
    hidden.insert(hidden.end(), obstacle.cells.begin(), obstacle.cells.end());
  addCells(hidden, 1, -1);
}

void PhysicsWorld::Impl::addBorder(int width, int height) {
  // four walls: left and right span the full height plus the corners, bottom and top the width
  const float w = static_cast<float>(width);
  const float h = static_cast<float>(height);
  const float t = kBorderThickness;
  struct Wall {
    float cx, cy, hx, hy;  // centre and half extents
  };
  const Wall walls[] = {
      {-0.5f - t / 2, (h - 1) / 2, t / 2, h / 2 + t},     // left
      {w - 0.5f + t / 2, (h - 1) / 2, t / 2, h / 2 + t},  // right
      {(w - 1) / 2, -0.5f - t / 2, w / 2, t / 2},         // bottom
      {(w - 1) / 2, h - 0.5f + t / 2, w / 2, t / 2},      // top
  };
  for (const Wall& wall : walls)
    createStaticBox(world, {wall.cx, wall.cy}, {wall.hx, wall.hy}, encode(kBorderTag, 0));
}

void PhysicsWorld::Impl::addBlocks(const std::vector<ObstacleBlock>& newBlocks) {
  for (const ObstacleBlock& block : newBlocks) {
    const int index = static_cast<int>(blocks.size());
    blocks.push_back(block);
    blockBodies.push_back(nullptr);
    blockLiveTiles.push_back(0);
    for (int y = block.lo.y; y <= block.hi.y; ++y)
      for (int x = block.lo.x; x <= block.hi.x; ++x)
        if (covered.contains(x, y)) covered.at(x, y) = 1;
    // blocks lie inside the grid (mergeIntoBlocks of the grid or of cells inside it)
    for (int ty = block.lo.y / kTileCells; ty <= block.hi.y / kTileCells; ++ty) {
      for (int tx = block.lo.x / kTileCells; tx <= block.hi.x / kTileCells; ++tx) {
        Tile& tile = tiles[static_cast<std::size_t>(ty) * static_cast<std::size_t>(tilesX) +
                           static_cast<std::size_t>(tx)];
        tile.blocks.push_back(index);
        if (tile.live) ++blockLiveTiles.back();
      }
    }
    if (blockLiveTiles.back() > 0) createBlockBody(index);  // a drop where something is near
  }
}

void PhysicsWorld::Impl::createBlockBody(int index) {
  const ObstacleBlock& block = blocks[static_cast<std::size_t>(index)];
  const b2Vec2 centre(static_cast<float>(0.5 * (block.lo.x + block.hi.x)),
                      static_cast<float>(0.5 * (block.lo.y + block.hi.y)));
  const b2Vec2 halfExtent(static_cast<float>(0.5 * (block.hi.x - block.lo.x + 1)),
                          static_cast<float>(0.5 * (block.hi.y - block.lo.y + 1)));
  blockBodies[static_cast<std::size_t>(index)] =
      createStaticBox(world, centre, halfExtent, encode(kObstacleTag, index));
  ++liveBodies;
}

void PhysicsWorld::Impl::makeLive(int index) {
  Tile& tile = tiles[static_cast<std::size_t>(index)];
  tile.live = true;
  liveTiles.push_back(index);
  for (const int b : tile.blocks)
    if (blockLiveTiles[static_cast<std::size_t>(b)]++ == 0) createBlockBody(b);
}

void PhysicsWorld::Impl::dropTile(int index) {
  Tile& tile = tiles[static_cast<std::size_t>(index)];
  tile.live = false;
  for (const int b : tile.blocks) {
    const auto i = static_cast<std::size_t>(b);
    if (--blockLiveTiles[i] > 0) continue;
    world.DestroyBody(blockBodies[i]);
    blockBodies[i] = nullptr;
    --liveBodies;
  }
}

void PhysicsWorld::Impl::useTilesInBox(const Vec2& lo, const Vec2& hi) {
  // cells whose unit square overlaps the box, clipped to the grid (in double: boxes may be
  // far larger than the grid); blocks lie inside the grid
  const double w = covered.width();
  const double h = covered.height();
  const double cx0 = std::max(0.0, std::floor(lo.x() + 0.5));
  const double cy0 = std::max(0.0, std::floor(lo.y() + 0.5));
  const double cx1 = std::min(w - 1, std::floor(hi.x() + 0.5));
  const double cy1 = std::min(h - 1, std::floor(hi.y() + 0.5));
  if (!(cx0 <= cx1 && cy0 <= cy1)) return;  // outside the grid, empty or NaN
  const int tx0 = static_cast<int>(cx0) / kTileCells;
  const int ty0 = static_cast<int>(cy0) / kTileCells;
  const int tx1 = static_cast<int>(cx1) / kTileCells;
  const int ty1 = static_cast<int>(cy1) / kTileCells;
  for (int ty = ty0; ty <= ty1; ++ty) {
    for (int tx = tx0; tx <= tx1; ++tx) {
      const int index = ty * tilesX + tx;
      tiles[static_cast<std::size_t>(index)].lastUse = time;
      if (!tiles[static_cast<std::size_t>(index)].live) makeLive(index);
    }
  }
}

void PhysicsWorld::Impl::streamBeforeStep(double dt) {
  for (std::size_t i = 0; i < robots.size(); ++i) {
    if (frozen[i] != 0) continue;  // static: it touches no obstacle
    const double reach = halfSizes[i] + velocities[i].norm() * dt + kNearMargin;
    const Vec2 r(reach, reach);
    useTilesInBox(positions[i] - r, positions[i] + r);
  }
  for (std::size_t k = 0; k < liveTiles.size();) {
    const int index = liveTiles[k];
    if (time - tiles[static_cast<std::size_t>(index)].lastUse > kKeepSeconds) {
      dropTile(index);
      liveTiles[k] = liveTiles.back();
      liveTiles.pop_back();
    } else {
      ++k;
    }
  }
}

void PhysicsWorld::Impl::addCells(const std::vector<Cell>& cells, int source, int eventIndex) {
  // Only cells inside the grid and not already covered by an earlier block.
  std::vector<Cell> fresh;
  for (const Cell c : cells)
    if (covered.contains(c) && covered[c] == 0) fresh.push_back(c);
  if (fresh.empty()) return;
  Cell lo = fresh.front();
  Cell hi = fresh.front();
  for (const Cell c : fresh) {
    lo = {std::min(lo.x, c.x), std::min(lo.y, c.y)};
    hi = {std::max(hi.x, c.x), std::max(hi.y, c.y)};
  }
  Grid<std::uint8_t> local(hi.x - lo.x + 1, hi.y - lo.y + 1, 0);
  for (const Cell c : fresh) local.at(c.x - lo.x, c.y - lo.y) = 1;
  std::vector<ObstacleBlock> merged = mergeIntoBlocks(local, source, eventIndex);
  for (ObstacleBlock& block : merged) {
    block.lo = {block.lo.x + lo.x, block.lo.y + lo.y};
    block.hi = {block.hi.x + lo.x, block.hi.y + lo.y};
  }
  addBlocks(merged);
}

int PhysicsWorld::Impl::checkedRobot(int robot) const {
  if (robot < 0 || robot >= static_cast<int>(robots.size()))
    throw std::out_of_range("PhysicsWorld: no robot " + std::to_string(robot));
  return robot;
}

PhysicsWorld::PhysicsWorld(const WorldSpec& world) : impl_(std::make_unique<Impl>(world)) {}

PhysicsWorld::~PhysicsWorld() = default;

void PhysicsWorld::dropObstacle(int eventIndex) {
  if (eventIndex < 0 || eventIndex >= static_cast<int>(impl_->events.size()))
    throw std::out_of_range("PhysicsWorld: no event " + std::to_string(eventIndex));
  impl_->addCells(impl_->events[static_cast<std::size_t>(eventIndex)].obstacle.cells, 2,
                  eventIndex);
}

void PhysicsWorld::setVelocity(int robot, const Vec2& velocity) {
  const auto i = static_cast<std::size_t>(impl_->checkedRobot(robot));
  if (impl_->frozen[i] == 0) impl_->velocities[i] = velocity;
}

void PhysicsWorld::freeze(int robot) {
  const auto i = static_cast<std::size_t>(impl_->checkedRobot(robot));
  if (impl_->frozen[i] != 0) return;
  impl_->frozen[i] = 1;
  impl_->velocities[i] = Vec2::Zero();
  b2Body* body = impl_->robots[i];
  body->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
  body->SetTransform(toB2(impl_->positions[i]), 0.0f);
  body->SetType(b2_staticBody);
}

bool PhysicsWorld::frozen(int robot) const {
  return impl_->frozen[static_cast<std::size_t>(impl_->checkedRobot(robot))] != 0;
}

void PhysicsWorld::step(double dt) {
  if (!(dt >= 0.0) || !std::isfinite(dt))
    throw std::invalid_argument("PhysicsWorld::step: dt must be finite and >= 0");
  Impl& m = *impl_;
  m.streamBeforeStep(dt);
  for (std::size_t i = 0; i < m.robots.size(); ++i) {
    if (m.frozen[i] != 0) continue;
    b2Body* body = m.robots[i];
    const b2Vec2 position = toB2(m.positions[i]);
    if (!(body->GetPosition() == position)) body->SetTransform(position, 0.0f);
    body->SetLinearVelocity(toB2(m.velocities[i]));
    body->SetAwake(true);
  }
  m.stepStart = m.time;
  m.world.Step(static_cast<float>(dt), kVelocityIterations, kPositionIterations);
  m.time += dt;
  for (std::size_t i = 0; i < m.robots.size(); ++i) {
    if (m.frozen[i] != 0) continue;
    const b2Body* body = m.robots[i];
    if (touchesAnything(body)) {
      m.positions[i] = fromB2(body->GetPosition());
      m.velocities[i] = fromB2(body->GetLinearVelocity());
    } else {
      m.positions[i] += m.velocities[i] * dt;
    }
  }
}

double PhysicsWorld::time() const {
  return impl_->time;
}

Vec2 PhysicsWorld::position(int robot) const {
  return impl_->positions[static_cast<std::size_t>(impl_->checkedRobot(robot))];
}

Vec2 PhysicsWorld::velocity(int robot) const {
  return impl_->velocities[static_cast<std::size_t>(impl_->checkedRobot(robot))];
}

int PhysicsWorld::robotCount() const {
  return static_cast<int>(impl_->robots.size());
}

const std::vector<ContactEvent>& PhysicsWorld::contacts() const {
  return impl_->contacts;
}

std::uint64_t PhysicsWorld::robotRobotContacts() const {
  return impl_->robotRobotContacts;
}

std::uint64_t PhysicsWorld::robotObstacleContacts() const {
  return impl_->robotObstacleContacts;
}

const std::vector<ObstacleBlock>& PhysicsWorld::obstacleBlocks() const {
  return impl_->blocks;
}

std::size_t PhysicsWorld::liveObstacleBodies() const {
  return impl_->liveBodies;
}

std::vector<Cell> PhysicsWorld::obstacleCellsInBox(const Vec2& lo, const Vec2& hi) const {
  std::vector<Cell> cells;
  if (!(lo.x() <= hi.x() && lo.y() <= hi.y())) return cells;
  // Box2D's fat AABBs (margin b2_aabbExtension = 0.1) make the candidates a superset even
  // after rounding the box to float; the exact cell test below is done in double.
  const Vec2 skin(kQuerySlack, kQuerySlack);
  impl_->useTilesInBox(lo - skin, hi + skin);
  BlockQuery query;
  b2AABB box;
  box.lowerBound = toB2(lo);
  box.upperBound = toB2(hi);
  impl_->world.QueryAABB(&query, box);
  // Cells whose unit square overlaps the closed box: centre within [lo - 0.5, hi + 0.5].
  const int x0 = static_cast<int>(std::ceil(lo.x() - 0.5));
  const int y0 = static_cast<int>(std::ceil(lo.y() - 0.5));
  const int x1 = static_cast<int>(std::floor(hi.x() + 0.5));
  const int y1 = static_cast<int>(std::floor(hi.y() + 0.5));
  for (const int index : query.blocks) {
    const ObstacleBlock& block = impl_->blocks[static_cast<std::size_t>(index)];
    for (int y = std::max(y0, block.lo.y); y <= std::min(y1, block.hi.y); ++y)
      for (int x = std::max(x0, block.lo.x); x <= std::min(x1, block.hi.x); ++x)
        cells.push_back({x, y});
  }
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  return cells;
}

std::optional<Vec2> PhysicsWorld::firstObstacleHit(const Vec2& from, const Vec2& to) const {
  const b2Vec2 p1 = toB2(from);
  const b2Vec2 p2 = toB2(to);
  if (from == to || p1 == p2) return std::nullopt;
  // every block the segment may hit is a body (the tiles of its bounding box)
  const Vec2 skin(kQuerySlack, kQuerySlack);
  impl_->useTilesInBox(from.cwiseMin(to) - skin, from.cwiseMax(to) + skin);

  // A segment that starts inside (or on the boundary of) a block hits it at `from`; Box2D's
  // polygon ray cast does not report shapes that contain the ray's origin.
  {
    BlockQuery query;
    b2AABB box;
    box.lowerBound = p1;
    box.upperBound = p1;
    impl_->world.QueryAABB(&query, box);
    for (const int index : query.blocks) {
      const ObstacleBlock& b = impl_->blocks[static_cast<std::size_t>(index)];
      if (from.x() >= b.lo.x - 0.5 && from.x() <= b.hi.x + 0.5 && from.y() >= b.lo.y - 0.5 &&
          from.y() <= b.hi.y + 0.5)
        return from;
    }
  }

  ClosestObstacleRay ray;
  impl_->world.RayCast(&ray, p1, p2);
  if (ray.block < 0) return std::nullopt;

  // Box2D found the block and its face (float); put the point exactly on that face (double).
  const ObstacleBlock& b = impl_->blocks[static_cast<std::size_t>(ray.block)];
  const Vec2 d = to - from;
  Vec2 hit = from + static_cast<double>(ray.bestFraction) * d;
  const bool xFace = std::abs(ray.bestNormal.x) >= std::abs(ray.bestNormal.y);
  const int axis = xFace ? 0 : 1;
  const double face = (xFace ? ray.bestNormal.x : ray.bestNormal.y) < 0.0f
                          ? (xFace ? b.lo.x : b.lo.y) - 0.5
                          : (xFace ? b.hi.x : b.hi.y) + 0.5;
  if (d[axis] != 0.0) {
    const double t = (face - from[axis]) / d[axis];
    if (t >= 0.0 && t <= 1.0) {
      hit = from + t * d;
      hit[axis] = face;
    }
  }
  return hit;
}

std::uint64_t PhysicsWorld::stateHash() const {
  std::uint64_t hash = 14695981039346656037ull;
  for (std::size_t i = 0; i < impl_->robots.size(); ++i) {
    fnvMix(hash, impl_->positions[i].x());
    fnvMix(hash, impl_->positions[i].y());
    fnvMix(hash, impl_->velocities[i].x());
    fnvMix(hash, impl_->velocities[i].y());
  }
  return hash;
}

}  // namespace fleet
