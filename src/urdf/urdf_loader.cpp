#include "urdf/urdf_loader.h"

#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "common/input_error.h"
#include "common/input_limits.h"
#include "model/plausibility.h"
#include "model/robot_tree.h"
#include "urdf/mesh_loader.h"
#include "urdf/stand_in_box.h"
#include "urdf/xacro_leftovers.h"

namespace amr {
namespace {

// The deepest element nesting of `xml`, counted by a scan of its tags (comments, declarations,
// processing instructions and self-closing tags skipped), so TinyXML's recursive parser never
// sees a file that would overflow the stack. Stops at the first line past the limit.
void requireShallowXml(const std::string& xml, const std::string& source) {
  int depth = 0, line = 1;
  for (size_t i = 0; i < xml.size(); ++i) {
    if (xml[i] == '\n') ++line;
    if (xml[i] != '<' || i + 1 >= xml.size()) continue;
    const char next = xml[i + 1];
    if (next == '!' || next == '?') {  // <!-- ... -->, <![CDATA[ ... ]]>, <!DOCTYPE>, <? ... ?>
      const char* close = xml.compare(i, 4, "<!--") == 0        ? "-->"
                          : xml.compare(i, 9, "<![CDATA[") == 0 ? "]]>"
                                                                : ">";
      const size_t end = xml.find(close, i);
      if (end == std::string::npos) return;  // TinyXML reports the unterminated construct
      line += static_cast<int>(std::count(xml.begin() + static_cast<long>(i),
                                          xml.begin() + static_cast<long>(end), '\n'));
      i = end;
      continue;
    }
    const size_t end = xml.find('>', i);
    if (end == std::string::npos) return;
    if (next == '/')
      --depth;
    else if (xml[end - 1] != '/')
      ++depth;
    if (depth > limits::kMaxXmlDepth)
      throw InputError(
          {source, line, "<" + xml.substr(i + 1, std::min<size_t>(end - i - 1, 32)) + ">"},
          "XML elements nested at most " + std::to_string(limits::kMaxXmlDepth) + " deep");
  }
}

// Elements a URDF allows once in their parent: urdfdom silently keeps one of two.
bool single(const std::string& tag) {
  for (const char* t : {"inertial", "mass", "inertia", "origin", "geometry", "axis", "parent",
                        "child", "limit", "contact"})
    if (tag == t) return true;
  return false;
}

// A mesh path that could not be used, and why.
struct MeshIssue {
  int line;
  std::string file, why;
  bool visual;
};

bool inside(const std::filesystem::path& full, const std::filesystem::path& root) {
  const auto rel = full.lexically_relative(root);
  return !rel.empty() && *rel.begin() != "..";
}

// Every numeric attribute of the URDF elements amrtwin reads, checked before urdfdom sees them,
// because urdfdom neither reports lines nor rejects NaN or a negative mass.
struct XmlChecker {
  const std::string& source;
  std::filesystem::path folder;  // the URDF's: meshes must be inside it or a package folder
  const UrdfOptions& options;
  std::vector<std::filesystem::path> roots;  // package folders found for $(find)
  mutable std::vector<MeshIssue> issues;

  // A mesh's file: a path relative to the URDF's folder, file://, or package://NAME/...; "" with
  // `why` for what cannot be found, for a URDF that is not a file on disk, and for a path that
  // leaves the URDF's folder tree and every package folder (a robot description reads its own
  // meshes, never /etc/passwd).
  std::string meshPath(const std::string& name, std::string* why = nullptr) const {
    std::string ignored;
    std::string& reason = why ? *why : ignored;
    if (source.rfind("<embedded>", 0) == 0) {
      reason = "a built-in URDF reads no mesh files";
      return "";
    }
    const std::string pkg = "package://", file_uri = "file://";
    std::vector<std::filesystem::path> allowed = roots;
    allowed.push_back(folder);
    std::filesystem::path p;
    if (name.rfind(pkg, 0) == 0) {
      const std::string rest = name.substr(pkg.size());
      const size_t slash = rest.find('/');
      const std::string package = rest.substr(0, slash);
      const std::string dir = findPackage(package, options.package_paths, folder);
      if (dir.empty()) {
        reason = "package '" + package + "' not found (--package-path " + package +
                 "=DIR, robot.package_paths, ROS_PACKAGE_PATH)";
        return "";
      }
      allowed.push_back(dir);
      p = std::filesystem::path(dir) / (slash == std::string::npos ? "" : rest.substr(slash + 1));
    } else if (name.find("://") != std::string::npos && name.rfind(file_uri, 0) != 0) {
      reason = "a URI scheme other than file:// or package://";
      return "";
    } else {
      p = name.rfind(file_uri, 0) == 0 ? name.substr(file_uri.size()) : name;
      if (!p.is_absolute()) p = folder / p;
    }
    const std::filesystem::path full = std::filesystem::weakly_canonical(p);
    if (std::none_of(allowed.begin(), allowed.end(),
                     [&](const std::filesystem::path& r) { return inside(full, r); })) {
      reason = "outside the URDF's folder tree and every package folder";
      return "";
    }
    std::error_code ec;
    if (!std::filesystem::is_regular_file(full, ec)) {
      reason = "no such file (" + full.string() + ")";
      return "";
    }
    return full.string();
  }

  InputLocation at(const TiXmlElement* e, const std::string& attr) const {
    return {source, e->Row(), "<" + std::string(e->Value()) + " " + attr + "=...>"};
  }
  std::vector<double> numbers(const TiXmlElement* e, const char* attr, size_t count) const {
    const char* text = e->Attribute(attr);
    if (!text) return {};
    std::istringstream in(text);
    std::vector<double> out;
    std::string token;
    while (in >> token) {
      char* end = nullptr;
      const double x = std::strtod(token.c_str(), &end);
      if (end == token.c_str() || *end != '\0')
        throw InputError(at(e, attr), std::to_string(count) + " number(s)", "'" + token + "'");
      requireFinite(x, at(e, attr), attr);
      out.push_back(x);
    }
    if (out.size() != count)
      throw InputError(at(e, attr), std::to_string(count) + " number(s)",
                       std::string("'") + text + "'");
    return out;
  }
  // Each of `count` numbers in r (absent: nothing to check); returns them.
  std::vector<double> inRange(const TiXmlElement* e, const char* attr, size_t count,
                              const Range& r) const {
    const std::vector<double> xs = numbers(e, attr, count);
    for (double x : xs) requireInRange(x, at(e, attr), r);
    return xs;
  }
  // A physical inertia tensor: positive principal moments, each at most the sum of the other two.
  void inertia(const TiXmlElement* e) const {
    double v[6] = {0, 0, 0, 0, 0, 0};
    const char* names[6] = {"ixx", "iyy", "izz", "ixy", "ixz", "iyz"};
    for (int k = 0; k < 6; ++k)
      if (e->Attribute(names[k]))
        v[k] = inRange(e, names[k], 1,
                       k < 3 ? limits::kPrincipalInertia_kgm2 : limits::kOffsetInertia_kgm2)[0];
    Eigen::Matrix3d I;
    I << v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2];
    const Eigen::Vector3d p =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I, Eigen::EigenvaluesOnly).eigenvalues();
    const double tol = 1e-9 * p.cwiseAbs().maxCoeff();  // a thin rod or plate sits on the bound
    if (!(p.minCoeff() > 0) || p(0) + p(1) < p(2) * (1 - kTriangleSlack) - tol)
      throw InputError(
          {source, e->Row(), "<inertia>"},
          "a positive-definite inertia whose principal moments obey the triangle inequality "
          "(each <= the sum of the other two; within " +
              showNumber(100 * kTriangleSlack) + " % a warning)",
          "principal moments " + showNumber(p(0)) + ", " + showNumber(p(1)) + ", " +
              showNumber(p(2)) + " kg*m^2");
  }

  // `part`: "visual" or "collision" when inside one.
  void checkTree(const TiXmlElement* e, const std::string& part = "") const {
    std::map<std::string, int> seen;  // tag -> first line, for the elements allowed once
    for (; e; e = e->NextSiblingElement()) {
      const std::string tag = e->Value();
      if (single(tag) && !seen.emplace(tag, e->Row()).second)
        throw InputError(
            {source, e->Row(), "<" + tag + ">"},
            "one <" + tag + "> here (the first is on line " + std::to_string(seen[tag]) + ")",
            "a second");
      if (tag == "origin") {
        inRange(e, "xyz", 3, limits::kOffset_m);
        inRange(e, "rpy", 3, limits::kAngle_rad);
      } else if (tag == "axis") {
        numbers(e, "xyz", 3);
      } else if (tag == "mass") {
        inRange(e, "value", 1, limits::kLinkMass_kg);
      } else if (tag == "inertia") {
        inertia(e);
      } else if (tag == "box") {
        inRange(e, "size", 3, limits::kLength_m);
      } else if (tag == "cylinder") {
        inRange(e, "radius", 1, limits::kLength_m);
        inRange(e, "length", 1, limits::kLength_m);
      } else if (tag == "sphere") {
        inRange(e, "radius", 1, limits::kLength_m);
      } else if (tag == "mesh") {
        inRange(e, "scale", 3, limits::kMeshScale);
        const char* file = e->Attribute("filename");
        std::string why = "no filename attribute";
        if (!file || meshPath(file, &why).empty())
          issues.push_back({e->Row(), file ? file : "", why, part == "visual"});
      } else if (tag == "lateral_friction") {
        inRange(e, "value", 1, limits::kFrictionCoefficient);
      } else if (tag == "rolling_friction" || tag == "spinning_friction") {
        inRange(e, "value", 1, limits::kFrictionLength_m);
      } else if (tag == "stiffness") {
        inRange(e, "value", 1, limits::kContactStiffness_N_per_m);
      } else if (tag == "damping" && part.empty()) {  // <contact><damping>, not <dynamics>
        inRange(e, "value", 1, limits::kContactDamping_N_s_per_m);
      }
      checkTree(e->FirstChildElement(), tag == "visual" || tag == "collision" ? tag : part);
    }
  }
};

Pose toPose(const urdf::Pose& p) {
  Pose out;
  out.p = {p.position.x, p.position.y, p.position.z};
  out.q = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z);
  return out;
}

// The vertices of a collision mesh, scaled, each once (sorted: the same file gives the same hull).
std::vector<Eigen::Vector3d> hullPoints(const std::string& file, const Eigen::Vector3d& scale) {
  const TriangleMesh mesh = loadMesh(file);
  std::vector<std::array<float, 3>> v;
  for (const auto& q : mesh.positions) v.push_back({q.x(), q.y(), q.z()});
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  std::vector<Eigen::Vector3d> out;
  for (const auto& q : v) out.push_back(scale.cwiseProduct(Eigen::Vector3d(q[0], q[1], q[2])));
  return out;
}

// A URDF geometry as a Shape; false for a mesh that was not found (a visual left out).
bool toShape(const urdf::GeometrySharedPtr& g, const urdf::Pose& origin, const XmlChecker& check,
             Shape& s) {
  s.origin = toPose(origin);
  switch (g->type) {
    case urdf::Geometry::BOX: {
      auto b = std::static_pointer_cast<urdf::Box>(g);
      s.type = ShapeType::Box;
      s.box_size_m = {b->dim.x, b->dim.y, b->dim.z};
      break;
    }
    case urdf::Geometry::CYLINDER: {
      auto c = std::static_pointer_cast<urdf::Cylinder>(g);
      s.type = ShapeType::Cylinder;
      s.radius_m = c->radius;
      s.length_m = c->length;
      break;
    }
    case urdf::Geometry::SPHERE: {
      s.type = ShapeType::Sphere;
      s.radius_m = std::static_pointer_cast<urdf::Sphere>(g)->radius;
      break;
    }
    case urdf::Geometry::MESH: {
      auto m = std::static_pointer_cast<urdf::Mesh>(g);
      s.type = ShapeType::Mesh;
      s.mesh_file = check.meshPath(m->filename);  // "": a visual not found (collisions checked)
      s.mesh_scale = {m->scale.x, m->scale.y, m->scale.z};
      return !s.mesh_file.empty();
    }
  }
  return true;
}

ContactParams readContact(const TiXmlElement* contact, const XmlChecker& check) {
  ContactParams c;
  auto value = [&](const char* tag, double& out) {
    const TiXmlElement* e = contact->FirstChildElement(tag);
    if (!e) return false;
    const std::vector<double> v = check.numbers(e, "value", 1);
    if (v.empty()) throw InputError(check.at(e, "value"), "a value attribute (one number)", "none");
    out = v[0];
    return true;
  };
  c.has_lateral = value("lateral_friction", c.lateral_friction);
  c.has_rolling = value("rolling_friction", c.rolling_friction_m);
  c.has_spinning = value("spinning_friction", c.spinning_friction_m);
  value("stiffness", c.stiffness_N_per_m);
  value("damping", c.damping_N_s_per_m);
  c.from = "<contact>";
  return c;
}

// Gazebo's <gazebo reference="LINK"><mu1>, <mu2> (text or value="...") for a link without
// <contact>: lateral friction μ2 (μ1 when alone), μ1/μ2 the longitudinal ratio. kp/kd (ODE's solver
// settings) are noted only.
void readGazebo(const TiXmlElement* robot, const XmlChecker& check, RobotDescription& d) {
  std::string with_kp;  // the links whose gazebo kp/kd are not used
  for (const TiXmlElement* g = robot->FirstChildElement("gazebo"); g;
       g = g->NextSiblingElement("gazebo")) {
    const char* ref = g->Attribute("reference");
    LinkDesc* link = nullptr;
    for (auto& l : d.links)
      if (ref && l.name == ref) link = &l;
    if (!link) continue;
    auto value = [&](const char* tag, const Range& r) -> double {
      const TiXmlElement* e = g->FirstChildElement(tag);
      if (!e) return NAN;
      const InputLocation where{check.source, e->Row(), "<" + std::string(tag) + ">"};
      const char* text = e->Attribute("value") ? e->Attribute("value") : e->GetText();
      char* end = nullptr;
      const double x = text ? std::strtod(text, &end) : NAN;
      if (!text || end == text ||
          std::string(end).find_first_not_of(" \t\r\n") != std::string::npos)
        throw InputError(where, "one number", text ? "'" + std::string(text) + "'" : "nothing");
      requireFinite(x, where, tag);
      return requireInRange(x, where, r);
    };
    const double mu1 = value("mu1", limits::kFrictionCoefficient),
                 mu2 = value("mu2", limits::kFrictionCoefficient);
    if (g->FirstChildElement("kp") || g->FirstChildElement("kd"))
      with_kp += (with_kp.empty() ? "" : ", ") + link->name;
    if (std::isnan(mu1) && std::isnan(mu2)) continue;
    if (!link->contact.from.empty()) {
      d.notes.push_back("link '" + link->name + "': gazebo <mu1>/<mu2> not used, its <contact> is");
      continue;
    }
    ContactParams& c = link->contact;
    c.lateral_friction = std::isnan(mu2) ? mu1 : mu2;
    c.longitudinal_friction_ratio = std::isnan(mu1) || std::isnan(mu2) ? 1.0 : mu1 / mu2;
    c.has_lateral = true;
    c.from = "gazebo <mu1>/<mu2>";
    link->has_contact = true;
  }
  if (!with_kp.empty())
    d.notes.push_back("gazebo <kp>/<kd> of " + with_kp +
                      " not used (ODE's solver settings): contact stiffness and damping come from "
                      "<contact> or the scenario");
}

// Every <transmission>'s <joint name> and <actuator name> (ROS's transmission_interface format).
std::vector<TransmissionDesc> readTransmissions(const TiXmlElement* robot) {
  std::vector<TransmissionDesc> out;
  for (const TiXmlElement* t = robot->FirstChildElement("transmission"); t;
       t = t->NextSiblingElement("transmission")) {
    TransmissionDesc td;
    td.name = t->Attribute("name") ? t->Attribute("name") : "";
    td.line = t->Row();
    for (const auto& [tag, names] : {std::pair{"joint", &td.joints}, {"actuator", &td.actuators}})
      for (const TiXmlElement* e = t->FirstChildElement(tag); e; e = e->NextSiblingElement(tag))
        if (const char* n = e->Attribute("name")) names->push_back(n);
    out.push_back(td);
  }
  return out;
}

std::string issueText(const MeshIssue& m) {
  return "line " + std::to_string(m.line) + ": '" + m.file + "': " + m.why;
}

// Every collision mesh that could not be used, in one refusal (missing visuals are warnings, each
// where its link is read: standInVisual).
void reportMeshIssues(const XmlChecker& check) {
  std::string bad;
  int first_line = 0;
  for (const MeshIssue& m : check.issues) {
    const std::string what = issueText(m);
    if (m.visual) continue;
    if (!first_line) first_line = m.line;
    bad += (bad.empty() ? "" : "; ") + what;
  }
  if (!bad.empty())
    throw InputError({check.source, first_line, "<mesh filename=...>"},
                     "collision mesh files that exist, as a path relative to the URDF, file://, or "
                     "package://NAME/... (--package-path NAME=DIR), inside the URDF's folder tree "
                     "or the package's",
                     bad);
}

}  // namespace

RobotDescription loadUrdf(const std::string& raw_xml, const std::string& source,
                          const UrdfOptions& options) {
  requireShallowXml(raw_xml, source);
  const bool embedded = source.rfind("<embedded>", 0) == 0;
  XmlChecker check{
      source,
      std::filesystem::weakly_canonical(std::filesystem::absolute(source)).parent_path(),
      options,
      {},
      {}};
  RobotDescription d;
  const std::string xml = resolveXacroLeftovers(
      raw_xml, source,
      [&](const std::string& package) {
        const std::string dir =
            embedded ? "" : findPackage(package, options.package_paths, check.folder);
        if (!dir.empty()) check.roots.push_back(dir);
        return dir;
      },
      d.notes);
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error())
    throw InputError({source, doc.ErrorRow(), ""}, "well-formed XML", doc.ErrorDesc());
  const TiXmlElement* robot = doc.RootElement();
  if (!robot || std::string(robot->Value()) != "robot")
    throw InputError({source, robot ? robot->Row() : 0, "<robot>"}, "a <robot> root element");
  check.checkTree(robot->FirstChildElement());
  reportMeshIssues(check);
  size_t next_issue = 0;  // the missing visuals, in file order as the links are read

  urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  if (!model)
    throw InputError({source, robot->Row(), "<robot>"},
                     "a URDF that urdfdom accepts (its reason is printed above)");

  d.name = model->getName();
  d.source = source;
  d.root_link = model->getRoot()->name;
  for (const TiXmlElement* le = robot->FirstChildElement("link"); le;
       le = le->NextSiblingElement("link")) {
    const urdf::LinkConstSharedPtr l = model->getLink(le->Attribute("name"));
    LinkDesc ld;
    ld.name = l->name;
    if (l->inertial) {
      ld.mass_kg = l->inertial->mass;
      ld.inertial_origin = toPose(l->inertial->origin);
      const auto& i = *l->inertial;
      ld.inertia_kgm2 << i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz;
    }
    std::vector<std::pair<Shape, const MeshIssue*>> missing;  // visuals whose mesh is missing
    for (const auto& v : l->visual_array) {
      Shape s;
      const bool found = toShape(v->geometry, v->origin, check, s);
      if (v->material)
        s.rgba = {v->material->color.r, v->material->color.g, v->material->color.b,
                  v->material->color.a};
      if (found) {
        ld.visuals.push_back(s);
        continue;
      }
      const std::string file = std::static_pointer_cast<urdf::Mesh>(v->geometry)->filename;
      const auto issue = std::find_if(
          check.issues.begin() + static_cast<std::ptrdiff_t>(next_issue), check.issues.end(),
          [&](const MeshIssue& m) { return m.visual && m.file == file; });
      if (issue == check.issues.end())
        throw std::logic_error("loadUrdf: a missing visual mesh the checker did not see");
      next_issue = static_cast<size_t>(issue - check.issues.begin()) + 1;
      missing.emplace_back(s, &*issue);
    }
    for (const auto& c : l->collision_array) {
      Shape s;
      toShape(c->geometry, c->origin, check, s);
      if (s.type == ShapeType::Mesh) {
        try {
          s.hull_points_m = hullPoints(s.mesh_file, s.mesh_scale);
        } catch (const std::runtime_error& e) {
          throw withUrdfLine(InputError({source, 0, "link '" + l->name + "'.collision"},
                                        "a readable mesh", e.what()),
                             xml);
        }
        d.notes.push_back("link '" + l->name + "': collision mesh '" +
                          std::filesystem::path(s.mesh_file).filename().string() +
                          "' taken as the convex hull of its " +
                          std::to_string(s.hull_points_m.size()) + " vertices");
      }
      ld.collisions.push_back(s);
    }
    // A missing visual mesh: drawn as a box, with a warning saying which (urdf/stand_in_box.h).
    const std::optional<StandInBox> stand_in = missing.empty() ? std::nullopt : standInBox(ld);
    for (const auto& [visual, issue] : missing) {
      const std::string what = "visual mesh missing, " + issueText(*issue) + "; link '" + ld.name;
      if (!stand_in) {
        d.warnings.push_back(what + "' has no collision geometry and no mass: not drawn");
        continue;
      }
      Shape box = stand_in->box;
      box.rgba = visual.rgba;
      ld.visuals.push_back(box);
      d.warnings.push_back(what + "' drawn as " + stand_in->what);
    }
    if (const TiXmlElement* ce = le->FirstChildElement("contact")) {
      ld.contact = readContact(ce, check);
      ld.has_contact = true;
    }
    d.links.push_back(ld);
  }
  readGazebo(robot, check, d);
  for (const TiXmlElement* je = robot->FirstChildElement("joint"); je;
       je = je->NextSiblingElement("joint")) {
    const urdf::JointConstSharedPtr j = model->getJoint(je->Attribute("name"));
    JointDesc jd;
    jd.name = j->name;
    jd.parent = j->parent_link_name;
    jd.child = j->child_link_name;
    jd.origin = toPose(j->parent_to_joint_origin_transform);
    jd.axis = {j->axis.x, j->axis.y, j->axis.z};
    switch (j->type) {
      case urdf::Joint::FIXED:
        jd.type = JointType::Fixed;
        break;
      case urdf::Joint::CONTINUOUS:
        jd.type = JointType::Continuous;
        break;
      case urdf::Joint::REVOLUTE:
        jd.type = JointType::Revolute;
        break;
      default:
        jd.type = JointType::Other;
        break;
    }
    d.joints.push_back(jd);
  }
  d.transmissions = readTransmissions(robot);
  try {
    return canonicalRobot(d, options.wheel_joints);
  } catch (const InputError& e) {
    throw withUrdfLine(e, xml);
  }
}

InputError withUrdfLine(const InputError& e, const std::string& xml) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  const TiXmlElement* robot = doc.RootElement();
  if (doc.Error() || !robot) return e;
  InputLocation where = e.where();
  where.line = robot->Row();
  const std::string& f = where.field;
  for (const char* kind : {"link", "joint"}) {
    const std::string prefix = std::string(kind) + " '";
    const size_t close = f.find('\'', prefix.size());
    if (f.rfind(prefix, 0) != 0 || close == std::string::npos) continue;
    const std::string name = f.substr(prefix.size(), close - prefix.size());
    const std::string child = close + 2 < f.size() ? f.substr(close + 2) : "";  // after "'."
    for (const TiXmlElement* el = robot->FirstChildElement(kind); el;
         el = el->NextSiblingElement(kind))
      if (el->Attribute("name") && name == el->Attribute("name")) {
        const TiXmlElement* c = child.empty() ? nullptr : el->FirstChildElement(child.c_str());
        where.line = (c ? c : el)->Row();
      }
  }
  return InputError(where, e.expected(), e.got());
}

}  // namespace amr
