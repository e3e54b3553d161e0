// URDF -> RobotModel. The only file that includes urdfdom and TinyXML. TinyXML gives line numbers
// and document order; urdfdom gives the parsed model; this file checks what neither checks.
#include "feedsim/urdf.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include "feedsim/number_text.hpp"
#include "io/confined_path.hpp"
#include "io/xml_scan.hpp"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>

namespace fs = std::filesystem;

namespace feedsim {
namespace {

// Collects urdfdom's console_bridge messages instead of printing them.
class CaptureLog : public console_bridge::OutputHandler {
 public:
  CaptureLog() {
    previous_level_ = console_bridge::getLogLevel();
    console_bridge::useOutputHandler(this);
    console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_ERROR);
  }
  ~CaptureLog() override {
    console_bridge::restorePreviousOutputHandler();
    console_bridge::setLogLevel(previous_level_);
  }
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) messages.push_back(text);
  }
  std::vector<std::string> messages;

 private:
  console_bridge::LogLevel previous_level_;
};

// What TinyXML tells us about the document: element lines and the joints' document order.
struct XmlIndex {
  std::map<std::string, int> link_line, joint_line;
  std::vector<std::string> joint_order;
  std::map<std::string, std::string> parent_joint;  // child link -> the joint whose child it is
};

// The numeric attributes of URDF elements: each space-separated value must be a finite number.
struct NumericAttrs {
  const char* element;
  std::vector<const char*> attrs;
};
const std::vector<NumericAttrs>& numericAttrs() {
  static const std::vector<NumericAttrs> table = {
      {"origin", {"xyz", "rpy"}},  {"mass", {"value"}},    {"inertia", {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"}},
      {"box", {"size"}},           {"sphere", {"radius"}}, {"cylinder", {"radius", "length"}},
      {"mesh", {"scale"}},         {"axis", {"xyz"}},      {"limit", {"lower", "upper", "effort", "velocity"}},
      {"color", {"rgba"}},         {"dynamics", {"damping", "friction"}}};
  return table;
}

// The first value of `text` that is not a finite number, or nullopt.
std::optional<std::string> badNumber(const std::string& text) {
  std::istringstream in(text);
  for (std::string token; in >> token;) {
    char* end = nullptr;
    const double v = std::strtod(token.c_str(), &end);
    if (*end != '\0' || !std::isfinite(v)) return token;
  }
  return std::nullopt;
}

std::string attr(const TiXmlElement* e, const char* name) {
  const char* v = e->Attribute(name);
  return v ? v : "";
}

std::string elem(const char* kind, const std::string& name) {
  return "<" + std::string(kind) + " name=\"" + name + "\">";
}

class Loader {
 public:
  Loader(std::string source, std::string base_dir, const UrdfOptions& opt)
      : source_(std::move(source)), base_dir_(std::move(base_dir)), opt_(opt) {}

  Result<RobotModel> run(const std::string& xml);

 private:
  Error at(int line, const std::string& what) const {
    return line > 0 ? fail(source_, line, what) : fail(source_, what);
  }
  Status indexXml(const std::string& xml);
  Status checkNumbers(const TiXmlElement* owner, const std::string& owner_name) const;
  Status checkTree(const TiXmlElement* joint, const std::string& name, const std::string& parent,
                   const std::string& child);
  Error urdfdomError(const std::vector<std::string>& messages) const;
  Status checkInertial(const Link& link) const;
  Status checkSize(double size, const Link& link, const std::string& what) const {
    if (size <= kMaxShapeSize) return {};
    return at(link.line, elem("link", link.name) + ": " + what + " of " + shortestNumber(size) + " m is over " +
                             shortestNumber(kMaxShapeSize) + " m");
  }
  Status convertGeometry(const urdf::Geometry& g, const urdf::Pose& origin, const Link& link,
                         Geometry& out);
  // The folders meshes must stay in (UrdfOptions::confine_meshes_to and ROS_PACKAGE_PATH's); none = anywhere.
  std::vector<std::string> meshFolders() const {
    std::vector<std::string> dirs = opt_.confine_meshes_to;
    if (dirs.empty() || !opt_.packages.use_ros_package_path) return dirs;
    for (const std::string& d : rosPackagePath()) dirs.push_back(d);
    return dirs;
  }

  std::string source_, base_dir_;
  const UrdfOptions& opt_;
  XmlIndex index_;
  RobotModel model_;
  std::map<std::string, int> mesh_by_path_;
};

Eigen::Isometry3d toIso(const urdf::Pose& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized().toRotationMatrix();
  T.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return T;
}

// Every numeric attribute below `owner` (a <link> or <joint>, named `owner_name`) is finite.
Status Loader::checkNumbers(const TiXmlElement* owner, const std::string& owner_name) const {
  std::vector<const TiXmlElement*> todo{owner};  // depth is bounded by scanXml
  while (!todo.empty()) {
    const TiXmlElement* e = todo.back();
    todo.pop_back();
    for (const NumericAttrs& n : numericAttrs()) {
      if (std::string(e->Value()) != n.element) continue;
      for (const char* a : n.attrs)
        if (const char* v = e->Attribute(a))
          if (auto bad = badNumber(v))
            return at(e->Row(), owner_name + ": <" + n.element + "> " + a + ": '" + *bad + "' is not a finite number");
    }
    for (const TiXmlElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) todo.push_back(c);
  }
  return {};
}

// A joint keeps the links a tree: not its own parent, and each link the child of one joint.
Status Loader::checkTree(const TiXmlElement* joint, const std::string& name, const std::string& parent,
                         const std::string& child) {
  if (parent == child)
    return at(joint->Row(), elem("joint", name) + ": parent and child are the same link '" + child + "'");
  if (auto it = index_.parent_joint.find(child); it != index_.parent_joint.end())
    return at(joint->Row(), elem("joint", name) + ": link '" + child + "' is already the child of joint '" +
                                it->second + "' (line " + std::to_string(index_.joint_line[it->second]) +
                                "); a link has one parent");
  index_.parent_joint[child] = name;
  return {};
}

Status Loader::indexXml(const std::string& xml) {
  if (Status s = io::scanXml(xml, source_, opt_.max_file_bytes, opt_.max_xml_depth); !s.ok()) return s;
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error())
    return at(doc.ErrorRow(), std::string("malformed XML: ") + doc.ErrorDesc());
  const TiXmlElement* robot = doc.RootElement();
  if (!robot || std::string(robot->Value()) != "robot")
    return at(robot ? robot->Row() : 0, "not a URDF: the root element must be <robot>");
  for (const TiXmlElement* e = robot->FirstChildElement("link"); e; e = e->NextSiblingElement("link")) {
    const std::string name = attr(e, "name");
    if (name.empty()) return at(e->Row(), "<link> without a name attribute");
    if (index_.link_line.count(name))
      return at(e->Row(), elem("link", name) + ": duplicate link name (first defined at line " +
                              std::to_string(index_.link_line[name]) + ")");
    index_.link_line[name] = e->Row();
    if (static_cast<int>(index_.link_line.size()) > opt_.max_links)
      return at(e->Row(), "more than " + std::to_string(opt_.max_links) + " links (the limit of a URDF)");
    if (Status s = checkNumbers(e, elem("link", name)); !s.ok()) return s;
  }
  for (const TiXmlElement* e = robot->FirstChildElement("joint"); e; e = e->NextSiblingElement("joint")) {
    const std::string name = attr(e, "name");
    if (name.empty()) return at(e->Row(), "<joint> without a name attribute");
    if (index_.joint_line.count(name))
      return at(e->Row(), elem("joint", name) + ": duplicate joint name (first defined at line " +
                              std::to_string(index_.joint_line[name]) + ")");
    index_.joint_line[name] = e->Row();
    index_.joint_order.push_back(name);
    const std::string type = attr(e, "type");
    if (type != "fixed" && type != "revolute" && type != "continuous" && type != "prismatic") {
      if (type == "floating" || type == "planar")
        return at(e->Row(), elem("joint", name) + ": joint type '" + type + "' is not supported");
      return at(e->Row(), elem("joint", name) + ": unknown joint type '" + type + "'");
    }
    for (const char* role : {"parent", "child"}) {
      const TiXmlElement* r = e->FirstChildElement(role);
      if (!r || attr(r, "link").empty())
        return at(e->Row(), elem("joint", name) + ": missing <" + role + " link=\"...\"/>");
      const std::string link = attr(r, "link");
      if (!index_.link_line.count(link))
        return at(r->Row(), elem("joint", name) + ": " + role + " link '" + link +
                                "' is not defined (no <link name=\"" + link + "\">)");
    }
    if (Status s = checkTree(e, name, attr(e->FirstChildElement("parent"), "link"), attr(e->FirstChildElement("child"), "link"));
        !s.ok())
      return s;
    if (Status s = checkNumbers(e, elem("joint", name)); !s.ok()) return s;
  }
  if (index_.link_line.empty()) return at(robot->Row(), "<robot> has no <link>");
  return {};
}

Error Loader::urdfdomError(const std::vector<std::string>& messages) const {
  std::string text = messages.empty() ? "invalid URDF" : messages.front();
  // urdfdom names elements as "[name]": point at the line of the first joint or link named.
  int line = 0;
  for (size_t open = text.find('['); open != std::string::npos && line == 0; open = text.find('[', open + 1)) {
    const size_t close = text.find(']', open);
    if (close == std::string::npos) break;
    const std::string name = text.substr(open + 1, close - open - 1);
    if (auto it = index_.joint_line.find(name); it != index_.joint_line.end()) line = it->second;
    else if (auto it2 = index_.link_line.find(name); it2 != index_.link_line.end()) line = it2->second;
  }
  for (size_t i = 1; i < messages.size(); ++i) text += "; " + messages[i];
  return at(line, "URDF: " + text);
}

Status Loader::checkInertial(const Link& link) const {
  const Inertial& in = link.inertial;
  const std::string where = elem("link", link.name) + ": bad inertia: ";
  if (!std::isfinite(in.mass) || in.mass < 0.0)
    return at(link.line, where + "mass must be finite and >= 0 (got " + std::to_string(in.mass) + ")");
  if (in.mass > kMaxLinkMass)
    return at(link.line, where + "mass " + shortestNumber(in.mass) + " kg is over " + shortestNumber(kMaxLinkMass) +
                             " kg (not a link of an arm)");
  if (!in.inertia.allFinite()) return at(link.line, where + "inertia has a non-finite entry");
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(in.inertia);
  const Eigen::Vector3d d = es.eigenvalues();
  const double scale = std::max(1e-12, d.cwiseAbs().maxCoeff());
  if (d.minCoeff() < -1e-9 * scale)
    return at(link.line, where + "inertia matrix is not positive semi-definite (principal moments " +
                             std::to_string(d[0]) + ", " + std::to_string(d[1]) + ", " +
                             std::to_string(d[2]) + ")");
  if (d[0] + d[1] < d[2] - 1e-9 * scale)
    return at(link.line, where + "principal moments violate the triangle inequality (" +
                             std::to_string(d[0]) + " + " + std::to_string(d[1]) + " < " +
                             std::to_string(d[2]) + ")");
  if (in.mass == 0.0 && d.maxCoeff() > 0.0)
    return at(link.line, where + "inertia given with zero mass");
  return {};
}

Status Loader::convertGeometry(const urdf::Geometry& g, const urdf::Pose& origin, const Link& link,
                               Geometry& out) {
  out.T_link_geom = toIso(origin);
  const std::string where = elem("link", link.name) + ": ";
  switch (g.type) {
    case urdf::Geometry::SPHERE:
      out.type = ShapeType::Sphere;
      out.radius = static_cast<const urdf::Sphere&>(g).radius;
      if (!(out.radius > 0.0)) return at(link.line, where + "sphere radius must be > 0");
      return checkSize(out.radius, link, "sphere radius");
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(g);
      out.type = ShapeType::Box;
      out.size = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
      if (!(out.size.minCoeff() > 0.0)) return at(link.line, where + "box size must be > 0");
      return checkSize(out.size.maxCoeff(), link, "box size");
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(g);
      out.type = ShapeType::Cylinder;
      out.radius = c.radius;
      out.length = c.length;
      if (!(c.radius > 0.0 && c.length > 0.0))
        return at(link.line, where + "cylinder radius and length must be > 0");
      return checkSize(std::max(c.radius, c.length), link, "cylinder radius and length");
    }
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(g);
      out.type = ShapeType::Mesh;
      out.scale = Eigen::Vector3d(m.scale.x, m.scale.y, m.scale.z);
      if (!(out.scale.minCoeff() > 0.0 && out.scale.maxCoeff() <= kMaxMeshScale))
        return at(link.line, where + "mesh '" + m.filename + "': scale must be in (0, " + shortestNumber(kMaxMeshScale) + "]");
      if (!opt_.load_meshes) return {};
      auto resolved = resolveMeshUri(m.filename, base_dir_, opt_.packages);
      if (!resolved) return at(link.line, where + resolved.error().message);
      if (resolved->path.empty()) {
        std::string tried;
        for (const auto& t : resolved->tried) tried += (tried.empty() ? "" : ", ") + t;
        return at(link.line, where + "mesh '" + m.filename + "' not found (tried: " + tried + ")");
      }
      const std::string path = resolved->path;
      if (auto out_of = io::outsideFolders(path, meshFolders()))
        return at(link.line, where + "mesh '" + m.filename + "' leads outside the allowed folders to " + *out_of +
                                 " (needs --allow-io)");
      if (auto it = mesh_by_path_.find(path); it != mesh_by_path_.end()) {
        out.mesh = it->second;
      } else {
        auto mesh = loadMeshFile(path);
        if (!mesh) return at(link.line, where + "mesh '" + m.filename + "': " + mesh.error().message);
        out.mesh = static_cast<int>(model_.meshes.size());
        mesh_by_path_[path] = out.mesh;
        model_.meshes.push_back(MeshAsset{m.filename, path, std::move(mesh.value())});
      }
      const geom::TriMesh& mesh = model_.meshes[static_cast<size_t>(out.mesh)].mesh;
      const auto box = geom::bounds(mesh);
      return checkSize((box[1] - box[0]).cwiseProduct(out.scale).maxCoeff(), link, "mesh '" + m.filename + "' (scaled)");
    }
  }
  return at(link.line, where + "unknown geometry type");
}

// urdfdom's links hold their children by shared_ptr, so links on a cycle of joints (which
// parseURDF accepts and checkTree refuses) keep each other alive: their child lists are cleared
// when the model is dropped (LeakSanitizer, UrdfLimits.LinksOnACycleOfJointsAreRefused).
struct BreakLinkCycles {
  urdf::ModelInterfaceSharedPtr& model;
  ~BreakLinkCycles() {
    if (!model) return;
    for (auto& [name, link] : model->links_)
      if (link) {
        link->child_links.clear();
        link->child_joints.clear();
      }
  }
};

Result<RobotModel> Loader::run(const std::string& xml) {
  if (Status s = indexXml(xml); !s.ok()) return s.error();
  urdf::ModelInterfaceSharedPtr urdf;
  const BreakLinkCycles unlink{urdf};
  {
    CaptureLog log;
    urdf = urdf::parseURDF(xml);
    if (!urdf) return urdfdomError(log.messages);
  }
  model_.name = urdf->getName();
  model_.source = source_;

  std::map<std::string, int> order;  // joint name -> document position
  for (size_t i = 0; i < index_.joint_order.size(); ++i) order[index_.joint_order[i]] = static_cast<int>(i);

  // Depth-first from the root, children in document order: parents always precede children.
  // Iterative (a chain may be max_links long): `todo` holds the joints still to take, the next on top.
  struct Pending {
    urdf::JointSharedPtr joint;
    int parent_link;
  };
  std::vector<Pending> todo;
  auto addLink = [&](const urdf::LinkConstSharedPtr& ul, int parent_joint) -> Status {
    Link link;
    link.name = ul->name;
    link.parent_joint = parent_joint;
    link.line = index_.link_line[ul->name];
    if (ul->inertial) {
      const urdf::Inertial& i = *ul->inertial;
      link.inertial.mass = i.mass;
      link.inertial.T_link_inertial = toIso(i.origin);
      link.inertial.inertia << i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz;
    }
    if (Status s = checkInertial(link); !s.ok()) return s;
    for (const auto& v : ul->visual_array) {
      if (!v || !v->geometry) continue;
      Geometry g;
      g.name = v->name;
      if (v->material) g.rgba = {v->material->color.r, v->material->color.g, v->material->color.b, v->material->color.a};
      if (Status s = convertGeometry(*v->geometry, v->origin, link, g); !s.ok()) return s;
      link.visuals.push_back(g);
    }
    for (const auto& c : ul->collision_array) {
      if (!c || !c->geometry) continue;
      Geometry g;
      g.name = c->name;
      if (Status s = convertGeometry(*c->geometry, c->origin, link, g); !s.ok()) return s;
      link.collisions.push_back(g);
    }
    const int self = static_cast<int>(model_.links.size());
    model_.links.push_back(link);
    if (parent_joint >= 0) model_.joints[static_cast<size_t>(parent_joint)].child_link = self;
    std::vector<urdf::JointSharedPtr> children = ul->child_joints;
    std::sort(children.begin(), children.end(),
              [&](const auto& a, const auto& b) { return order[a->name] > order[b->name]; });  // the first on top
    for (const auto& uj : children) todo.push_back({uj, self});
    return {};
  };
  if (!urdf->getRoot()) return at(0, "URDF has no root link");
  if (Status s = addLink(urdf->getRoot(), -1); !s.ok()) return s.error();
  while (!todo.empty()) {
    const Pending p = todo.back();
    todo.pop_back();
    const urdf::JointSharedPtr& uj = p.joint;
    Joint j;
    j.name = uj->name;
    j.parent_link = p.parent_link;
    j.line = index_.joint_line[uj->name];
    j.T_parent_joint = toIso(uj->parent_to_joint_origin_transform);
    switch (uj->type) {
      case urdf::Joint::FIXED: j.type = JointType::Fixed; break;
      case urdf::Joint::REVOLUTE: j.type = JointType::Revolute; break;
      case urdf::Joint::CONTINUOUS: j.type = JointType::Continuous; break;
      case urdf::Joint::PRISMATIC: j.type = JointType::Prismatic; break;
      default: return at(j.line, elem("joint", j.name) + ": joint type is not supported");
    }
    const std::string where = elem("joint", j.name) + ": ";
    if (j.type != JointType::Fixed) {
      const Eigen::Vector3d axis(uj->axis.x, uj->axis.y, uj->axis.z);
      if (!(axis.norm() > 1e-9)) return at(j.line, where + "axis must be a non-zero vector");
      j.axis = axis.normalized();
    }
    if (uj->limits) {
      j.lower = uj->limits->lower;
      j.upper = uj->limits->upper;
      j.velocity = uj->limits->velocity;
      j.effort = uj->limits->effort;
      if (j.velocity < 0.0 || j.effort < 0.0)
        return at(j.line, where + "limit velocity and effort must be >= 0");
    }
    j.limited = j.type == JointType::Revolute || j.type == JointType::Prismatic;
    if (j.limited && !(j.lower <= j.upper))
      return at(j.line, where + "limit lower (" + std::to_string(j.lower) + ") > upper (" +
                            std::to_string(j.upper) + ")");
    const int ji = static_cast<int>(model_.joints.size());
    model_.joints.push_back(j);
    model_.links[static_cast<size_t>(p.parent_link)].child_joints.push_back(ji);
    const urdf::LinkConstSharedPtr child = urdf->getLink(uj->child_link_name);
    if (!child) return at(j.line, where + "child link '" + uj->child_link_name + "' is not defined");
    if (Status s = addLink(child, ji); !s.ok()) return s.error();
  }
  // Links the walk did not reach hang on a cycle of joints (each has a parent, none is the root).
  if (model_.links.size() != index_.link_line.size())
    for (const auto& [name, line] : index_.link_line)
      if (model_.linkIndex(name) < 0)
        return at(line, elem("link", name) + ": not connected to the root link '" + model_.links[0].name +
                            "' (its joints form a cycle)");

  // Actuated joints take their q index in document order.
  std::vector<int> actuated;
  for (size_t j = 0; j < model_.joints.size(); ++j)
    if (model_.joints[j].type != JointType::Fixed) actuated.push_back(static_cast<int>(j));
  std::sort(actuated.begin(), actuated.end(), [&](int a, int b) {
    return order[model_.joints[static_cast<size_t>(a)].name] < order[model_.joints[static_cast<size_t>(b)].name];
  });
  for (size_t k = 0; k < actuated.size(); ++k) model_.joints[static_cast<size_t>(actuated[k])].q_index = static_cast<int>(k);
  model_.nq = static_cast<int>(actuated.size());

  // A movable joint must move mass: its child plus whatever is welded to it by fixed joints.
  std::function<double(int)> weldedMass = [&](int l) {
    double m = model_.links[static_cast<size_t>(l)].inertial.mass;
    for (int cj : model_.links[static_cast<size_t>(l)].child_joints)
      if (model_.joints[static_cast<size_t>(cj)].type == JointType::Fixed)
        m += weldedMass(model_.joints[static_cast<size_t>(cj)].child_link);
    return m;
  };
  for (const Joint& j : model_.joints)
    if (j.type != JointType::Fixed && !(weldedMass(j.child_link) > 0.0))
      return at(j.line, elem("joint", j.name) + ": bad inertia: movable joint's child link '" +
                            model_.links[static_cast<size_t>(j.child_link)].name + "' has no mass");
  return std::move(model_);
}

}  // namespace

Result<RobotModel> loadUrdfString(const std::string& xml, const std::string& source,
                                  const std::string& base_dir, const UrdfOptions& options) {
  Loader loader(source, base_dir, options);
  return loader.run(xml);
}

Result<RobotModel> loadUrdfFile(const std::string& path, const UrdfOptions& options) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return fail(path, "cannot open URDF: file not found");
  if (fs::is_directory(path, ec)) return fail(path, "cannot open URDF: is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail(path, "cannot open URDF: permission denied or unreadable");
  std::stringstream ss;
  ss << in.rdbuf();
  return loadUrdfString(ss.str(), path, fs::path(path).parent_path().string(), options);
}

}  // namespace feedsim
