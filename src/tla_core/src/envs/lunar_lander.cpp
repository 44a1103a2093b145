#include "tla_core/envs/lunar_lander.h"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>

namespace tla {
namespace {

constexpr double kMainEnginePower = 13.0;
constexpr double kSideEnginePower = 0.6;
constexpr double kInitialRandom = 1000.0;
constexpr double kLegAway = 20.0;
constexpr double kLegDown = 18.0;
constexpr double kLegWidth = 2.0;
constexpr double kLegHeight = 8.0;
constexpr double kLegSpringTorque = 40.0;
constexpr double kSideEngineHeight = 14.0;
constexpr double kSideEngineAway = 12.0;
constexpr std::uint16_t kTerrainCategory = 0x0001;
constexpr std::uint16_t kLanderCategory = 0x0010;
constexpr std::uint16_t kLegCategory = 0x0020;

b2Vec2 vec(double x, double y) { return b2Vec2(static_cast<float>(x), static_cast<float>(y)); }

}  // namespace

// Body contact ends the game; leg contacts are tracked while they last (legs and body collide
// only with the terrain).
class LunarLander::ContactListener : public b2ContactListener {
 public:
  void BeginContact(b2Contact* contact) override { update(contact, true); }
  void EndContact(b2Contact* contact) override { update(contact, false); }

  b2Body* lander = nullptr;
  std::array<b2Body*, 2> legs{};
  bool game_over = false;
  std::array<bool, 2> leg_contact{};

 private:
  void update(b2Contact* contact, bool begin) {
    const b2Body* a = contact->GetFixtureA()->GetBody();
    const b2Body* b = contact->GetFixtureB()->GetBody();
    if (begin && (a == lander || b == lander)) game_over = true;
    for (int i = 0; i < 2; ++i) {
      if (a == legs[i] || b == legs[i]) leg_contact[i] = begin;
    }
  }
};

LunarLander::LunarLander() : contacts_(std::make_unique<ContactListener>()) {
  observation_spec_.low = Vector::Constant(8, -INFINITY);
  observation_spec_.high = Vector::Constant(8, INFINITY);
  action_spec_.low = Vector::Constant(2, -1.0f);
  action_spec_.high = Vector::Constant(2, 1.0f);
}

LunarLander::~LunarLander() = default;

bool LunarLander::leg_contact(int leg) const { return contacts_->leg_contact[leg]; }

void LunarLander::build_world() {
  world_ = std::make_unique<b2World>(b2Vec2(0.0f, -10.0f));
  *contacts_ = ContactListener();
  world_->SetContactListener(contacts_.get());

  // Terrain: 11 chunks; the middle five heights are the helipad's; smoothed with neighbours.
  std::array<double, kChunks + 1> height{};
  for (double& h : height) h = rng_.uniform(0.0, kHeight / 2.0);
  std::array<double, kChunks> chunk_x{};
  for (int i = 0; i < kChunks; ++i) chunk_x[i] = kWidth / (kChunks - 1) * i;
  helipad_y_ = kHeight / 4.0;
  for (int i = kChunks / 2 - 2; i <= kChunks / 2 + 2; ++i) height[i] = helipad_y_;
  for (int i = 0; i < kChunks; ++i) {
    const double before = height[i == 0 ? kChunks : i - 1];  // index -1 wraps to the last height
    smooth_y_[i] = 0.33 * (before + height[i] + height[i + 1]);
  }
  b2BodyDef moon_def;
  b2Body* moon = world_->CreateBody(&moon_def);
  b2EdgeShape edge;
  edge.SetTwoSided(vec(0, 0), vec(kWidth, 0));
  b2FixtureDef ground;
  ground.shape = &edge;
  ground.filter.categoryBits = kTerrainCategory;
  moon->CreateFixture(&ground);
  for (int i = 0; i + 1 < kChunks; ++i) {
    edge.SetTwoSided(vec(chunk_x[i], smooth_y_[i]), vec(chunk_x[i + 1], smooth_y_[i + 1]));
    b2FixtureDef chunk;
    chunk.shape = &edge;
    chunk.density = 0.0f;
    chunk.friction = 0.1f;
    chunk.filter.categoryBits = kTerrainCategory;
    moon->CreateFixture(&chunk);
  }

  // The lander: a six-sided body at the top centre, pushed by a random force.
  const double initial_y = kHeight;
  b2BodyDef body_def;
  body_def.type = b2_dynamicBody;
  body_def.position = vec(kWidth / 2.0, initial_y);
  lander_ = world_->CreateBody(&body_def);
  const double outline[6][2] = {{-14, 17}, {-17, 0}, {-17, -10}, {17, -10}, {17, 0}, {14, 17}};
  b2Vec2 vertices[6];
  for (int i = 0; i < 6; ++i) vertices[i] = vec(outline[i][0] / kScale, outline[i][1] / kScale);
  b2PolygonShape hull;
  hull.Set(vertices, 6);
  b2FixtureDef hull_def;
  hull_def.shape = &hull;
  hull_def.density = 5.0f;
  hull_def.friction = 0.1f;
  hull_def.restitution = 0.0f;
  hull_def.filter.categoryBits = kLanderCategory;
  hull_def.filter.maskBits = kTerrainCategory;
  lander_->CreateFixture(&hull_def);
  const double fx = rng_.uniform(-kInitialRandom, kInitialRandom);
  const double fy = rng_.uniform(-kInitialRandom, kInitialRandom);
  lander_->ApplyForceToCenter(vec(fx, fy), true);

  // Two legs on motorised revolute joints that act as springs within their limits.
  for (int k = 0; k < 2; ++k) {
    const double side = k == 0 ? -1.0 : 1.0;
    b2BodyDef leg_def;
    leg_def.type = b2_dynamicBody;
    leg_def.position = vec(kWidth / 2.0 - side * kLegAway / kScale, initial_y);
    leg_def.angle = static_cast<float>(side * 0.05);
    legs_[k] = world_->CreateBody(&leg_def);
    b2PolygonShape box;
    box.SetAsBox(static_cast<float>(kLegWidth / kScale), static_cast<float>(kLegHeight / kScale));
    b2FixtureDef leg_fixture;
    leg_fixture.shape = &box;
    leg_fixture.density = 1.0f;
    leg_fixture.restitution = 0.0f;
    leg_fixture.filter.categoryBits = kLegCategory;
    leg_fixture.filter.maskBits = kTerrainCategory;
    legs_[k]->CreateFixture(&leg_fixture);
    b2RevoluteJointDef joint;
    joint.bodyA = lander_;
    joint.bodyB = legs_[k];
    joint.localAnchorA = vec(0, 0);
    joint.localAnchorB = vec(side * kLegAway / kScale, kLegDown / kScale);
    joint.enableMotor = true;
    joint.enableLimit = true;
    joint.maxMotorTorque = static_cast<float>(kLegSpringTorque);
    joint.motorSpeed = static_cast<float>(0.3 * side);
    joint.lowerAngle = static_cast<float>(side < 0 ? 0.4 : -0.9);
    joint.upperAngle = static_cast<float>(side < 0 ? 0.9 : -0.4);
    world_->CreateJoint(&joint);
  }
  contacts_->lander = lander_;
  contacts_->legs = legs_;
}

Vector LunarLander::reset(std::uint64_t seed) {
  rng_ = Rng(seed);
  return reset();
}

Vector LunarLander::reset() {
  build_world();
  steps_ = 0;
  // As the original: the first observation is that of one step with the engines off, which
  // also sets the shaping potential the first reward is measured from.
  const Vector first = step(Vector::Zero(2)).observation;
  steps_ = 0;
  return first;
}

double LunarLander::shaping(const Vector& s) const {
  return -100.0 * std::sqrt(s[0] * s[0] + s[1] * s[1]) - 100.0 * std::sqrt(s[2] * s[2] + s[3] * s[3]) -
         100.0 * std::abs(s[4]) + 10.0 * s[6] + 10.0 * s[7];
}

void LunarLander::observe(Vector& s) const {
  const b2Vec2 position = lander_->GetPosition();
  const b2Vec2 velocity = lander_->GetLinearVelocity();
  s.resize(8);
  s << static_cast<float>((position.x - kWidth / 2.0) / (kWidth / 2.0)),
      static_cast<float>((position.y - (helipad_y_ + kLegDown / kScale)) / (kHeight / 2.0)),
      static_cast<float>(velocity.x * (kWidth / 2.0) / kFps), static_cast<float>(velocity.y * (kHeight / 2.0) / kFps),
      lander_->GetAngle(), static_cast<float>(20.0 * lander_->GetAngularVelocity() / kFps),
      contacts_->leg_contact[0] ? 1.0f : 0.0f, contacts_->leg_contact[1] ? 1.0f : 0.0f;
}

const StepResult& LunarLander::step(const Vector& action) {
  validate_action(action, action_spec_);
  const double main = std::clamp(static_cast<double>(action[0]), -1.0, 1.0);
  const double lateral = std::clamp(static_cast<double>(action[1]), -1.0, 1.0);
  const double angle = lander_->GetAngle();
  const double tip[2] = {std::sin(angle), std::cos(angle)};
  const double side[2] = {-tip[1], tip[0]};
  const double dispersion[2] = {rng_.uniform(-1.0, 1.0) / kScale, rng_.uniform(-1.0, 1.0) / kScale};
  const b2Vec2 centre = lander_->GetPosition();

  double main_power = 0.0;
  if (main > 0.0) {
    main_power = (std::clamp(main, 0.0, 1.0) + 1.0) * 0.5;
    const double ox = tip[0] * (4.0 / kScale + 2.0 * dispersion[0]) + side[0] * dispersion[1];
    const double oy = -tip[1] * (4.0 / kScale + 2.0 * dispersion[0]) - side[1] * dispersion[1];
    lander_->ApplyLinearImpulse(vec(-ox * kMainEnginePower * main_power, -oy * kMainEnginePower * main_power),
                                vec(centre.x + ox, centre.y + oy), true);
  }
  double side_power = 0.0;
  if (std::abs(lateral) > 0.5) {
    const double direction = lateral > 0 ? 1.0 : -1.0;
    side_power = std::clamp(std::abs(lateral), 0.5, 1.0);
    const double ox = tip[0] * dispersion[0] + side[0] * (3.0 * dispersion[1] + direction * kSideEngineAway / kScale);
    const double oy = -tip[1] * dispersion[0] - side[1] * (3.0 * dispersion[1] + direction * kSideEngineAway / kScale);
    lander_->ApplyLinearImpulse(
        vec(-ox * kSideEnginePower * side_power, -oy * kSideEnginePower * side_power),
        vec(centre.x + ox - tip[0] * 17.0 / kScale, centre.y + oy + tip[1] * kSideEngineHeight / kScale), true);
  }

  world_->Step(static_cast<float>(1.0 / kFps), 6 * 30, 2 * 30);
  ++steps_;

  StepResult& result = result_;
  result.terminal = false;
  observe(result.observation);
  const double potential = shaping(result.observation);
  result.reward = potential - prev_shaping_ - 0.30 * main_power - 0.03 * side_power;
  prev_shaping_ = potential;
  if (const auto end = terminal_reward(contacts_->game_over, result.observation[0], lander_->IsAwake())) {
    result.reward = *end;
    result.terminal = true;
  }
  result.truncated = !result.terminal && steps_ >= kMaxSteps;
  return result;
}

std::optional<double> terminal_reward(bool crashed, double x, bool awake) {
  std::optional<double> reward;
  if (crashed || std::abs(x) >= 1.0) reward = -100.0;
  if (!awake) reward = 100.0;  // checked second, as Gym does: at rest overrides a crash
  return reward;
}

}  // namespace tla
