// Scene drawing: meshes, food, tints, overlay.
#include "viewer/gl/scene_renderer.hpp"

#include <set>

namespace feedsim::viewer::gl {
namespace {

const char* kLitVertex = R"(#version 330 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec3 aOffset;
layout(location = 3) in vec3 aColour;
uniform mat4 uViewProj;
uniform mat4 uModel;
uniform mat3 uNormalMat;
uniform int uInstanced;
uniform vec3 uColour;
out vec3 vNormal;
out vec3 vWorld;
out vec3 vColour;
void main() {
  vec4 w = uModel * vec4(aPos, 1.0);
  if (uInstanced == 1) w.xyz += aOffset;
  vWorld = w.xyz;
  vNormal = uNormalMat * aNormal;
  vColour = uInstanced == 1 ? aColour : uColour;
  gl_Position = uViewProj * w;
})";

// a sun from above, in front and to the right, a headlight, ambient and a little specular
const char* kLitFragment = R"(#version 330 core
in vec3 vNormal;
in vec3 vWorld;
in vec3 vColour;
uniform vec3 uEye;
out vec4 fragColour;
void main() {
  vec3 n = normalize(vNormal);
  if (!gl_FrontFacing) n = -n;
  vec3 v = normalize(uEye - vWorld);
  vec3 sun = normalize(vec3(0.4, -0.6, 0.8));
  float diffuse = 0.5 * max(dot(n, sun), 0.0) + 0.25 * max(dot(n, v), 0.0);
  float spec = 0.2 * pow(max(dot(n, normalize(sun + v)), 0.0), 32.0);
  fragColour = vec4(vColour * (0.45 + diffuse) + vec3(spec), 1.0);
})";

const char* kFlatVertex = R"(#version 330 core
layout(location = 0) in vec3 aPos;
layout(location = 3) in vec3 aColour;
uniform mat4 uViewProj;
out vec3 vColour;
void main() {
  vColour = aColour;
  gl_Position = uViewProj * vec4(aPos, 1.0);
})";

const char* kFlatFragment = R"(#version 330 core
in vec3 vColour;
out vec4 fragColour;
void main() { fragColour = vec4(vColour, 1.0); })";

// A URDF visual element as a mesh in its link's frame.
geom::TriMesh visualMesh(const RobotModel& model, const Geometry& g, Eigen::Vector3d& scale) {
  scale = Eigen::Vector3d::Ones();
  switch (g.type) {
    case ShapeType::Box: return geom::box(g.size / 2);
    case ShapeType::Sphere: return geom::sphere(Eigen::Vector3d::Zero(), g.radius);
    case ShapeType::Cylinder:
      return geom::cylinder(Eigen::Vector3d(0, 0, -g.length / 2), Eigen::Vector3d(0, 0, g.length / 2), g.radius);
    case ShapeType::Mesh:
      scale = g.scale;
      if (g.mesh >= 0 && static_cast<std::size_t>(g.mesh) < model.meshes.size()) return model.meshes[static_cast<std::size_t>(g.mesh)].mesh;
      return {};
  }
  return {};
}

Eigen::Vector3f regionColour(const std::string& body, const std::string& region) {
  if (body == "head") return region == "mouth" ? Eigen::Vector3f(0.72f, 0.32f, 0.32f) : Eigen::Vector3f(0.9f, 0.72f, 0.6f);
  return region == "floor" ? Eigen::Vector3f(0.92f, 0.93f, 0.95f) : Eigen::Vector3f(0.97f, 0.97f, 0.95f);
}

Eigen::Vector3f foodColour(FoodFate f) {
  switch (f) {
    case FoodFate::OnSpoon: return {1.0f, 0.85f, 0.2f};
    case FoodFate::OnFace: return {0.85f, 0.25f, 0.1f};
    case FoodFate::Spilled: return {0.6f, 0.45f, 0.3f};
    default: return {0.93f, 0.58f, 0.13f};
  }
}

Eigen::Matrix4f toGl(const Eigen::Isometry3d& T) { return T.matrix().cast<float>(); }

}  // namespace

Result<std::unique_ptr<SceneRenderer>> SceneRenderer::create(const SceneModel& scene) {
  std::unique_ptr<SceneRenderer> r(new SceneRenderer());
  auto lit = Program::build("lit", kLitVertex, kLitFragment);
  if (!lit) return lit.error();
  r->lit_ = std::move(lit.value());
  auto flat = Program::build("flat", kFlatVertex, kFlatFragment);
  if (!flat) return flat.error();
  r->flat_ = std::move(flat.value());

  const SceneDef& def = scene.def;
  Eigen::Isometry3d T_table = def.table.top.transform();
  T_table.translate(Eigen::Vector3d(0, 0, -def.table.size.z() / 2));
  r->parts_.push_back({"table", -1, T_table, {0.74f, 0.58f, 0.4f}, Mesh(geom::box(def.table.size / 2))});
  for (const geom::TriMesh& m : scene.plate_regions)
    r->parts_.push_back({"plate/" + m.name, -1, def.plate.pose.transform(), regionColour("plate", m.name), Mesh(m)});
  for (const geom::TriMesh& m : scene.head_regions)
    r->parts_.push_back({"head/" + m.name, -1, def.head.pose.transform(), regionColour("head", m.name), Mesh(m)});
  for (std::size_t l = 0; l < scene.arm.links.size(); ++l)
    for (const Geometry& g : scene.arm.links[l].visuals) {
      Eigen::Vector3d scale;
      const geom::TriMesh m = visualMesh(scene.arm, g, scale);
      if (m.triangles.empty()) continue;
      r->parts_.push_back({scene.arm.links[l].name, static_cast<int>(l), Eigen::Isometry3d::Identity(),
                           g.rgba.head<3>().cast<float>(), Mesh(m, g.T_link_geom, scale)});
    }
  const Eigen::Vector3f grid(0.62f, 0.66f, 0.7f);
  for (int i = -10; i <= 10; ++i) {
    r->grid_.add({i * 0.2, -2.0, 0.0}, {i * 0.2, 2.0, 0.0}, grid);
    r->grid_.add({-2.0, i * 0.2, 0.0}, {2.0, i * 0.2, 0.0}, grid);
  }
  r->particle_ = Mesh(geom::sphere(Eigen::Vector3d::Zero(), def.food.diameter / 2, 10, 6));
  return r;
}

void SceneRenderer::draw(const Session& session, const Camera& camera, int width, int height, bool contacts) {
  glViewport(0, 0, width, height);
  glClearColor(0.82f, 0.87f, 0.92f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  const Eigen::Matrix4f view_proj = camera.projection(static_cast<double>(width) / std::max(1, height)) * camera.view();

  // who touches whom now, the food left out (it always lies on the plate)
  std::set<std::string> touching;
  for (const Contact& c : session.world().contacts()) {
    if (c.a == "food" || c.b == "food") continue;
    touching.insert(c.a);
    touching.insert(c.b);
  }
  const auto& stops = session.safetyStops();
  const bool stopped = !stops.empty() && session.time() - stops.back().t < 3.0;

  lit_.use();
  lit_.set("uViewProj", view_proj);
  lit_.set("uEye", Eigen::Vector3f(camera.eye().cast<float>()));
  lit_.set("uInstanced", 0);
  const PhysicsWorld& world = session.world();
  const RobotId arm = session.arm().robot();
  for (const Part& p : parts_) {
    const Eigen::Isometry3d T = p.link >= 0 ? world.linkPose(arm, p.link) : p.T;
    Eigen::Vector3f c = p.rgb;
    const bool head = p.name.rfind("head/", 0) == 0;
    if (head && stopped) {
      c = {0.95f, 0.08f, 0.05f};
    } else if (touching.count(p.name)) {
      c = 0.5f * c + Eigen::Vector3f(0.5f, 0.32f, 0.0f);  // tinted orange
    }
    const Eigen::Matrix4f model = toGl(T);
    lit_.set("uModel", model);
    lit_.set("uNormalMat", Eigen::Matrix3f(model.topLeftCorner<3, 3>()));
    lit_.set("uColour", c);
    p.mesh.draw();
  }
  if (const FoodState* food = session.food()) {
    instances_.clear();
    for (std::size_t i = 0; i < food->bodies().size(); ++i) {
      const BodyId b = food->bodies()[i];
      if (!world.bodyInWorld(b)) continue;
      const Eigen::Vector3d x = world.bodyPose(b).translation();
      const Eigen::Vector3f c = foodColour(food->fate(i));
      for (float v : {static_cast<float>(x.x()), static_cast<float>(x.y()), static_cast<float>(x.z()), c.x(), c.y(), c.z()})
        instances_.push_back(v);
    }
    lit_.set("uInstanced", 1);
    lit_.set("uModel", Eigen::Matrix4f(Eigen::Matrix4f::Identity()));
    lit_.set("uNormalMat", Eigen::Matrix3f(Eigen::Matrix3f::Identity()));
    particle_.drawInstanced(instances_);
    lit_.set("uInstanced", 0);
  }

  lines_.clear();
  overlay_.build(session, contacts, lines_);
  flat_.use();
  flat_.set("uViewProj", view_proj);
  grid_.draw();
  glDisable(GL_DEPTH_TEST);
  lines_.draw();
  glEnable(GL_DEPTH_TEST);
  glBindVertexArray(0);
}

}  // namespace feedsim::viewer::gl
