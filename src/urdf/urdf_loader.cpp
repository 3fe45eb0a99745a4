#include "urdf/urdf_loader.h"

#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "common/input_error.h"
#include "common/input_limits.h"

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

// Every numeric attribute of the URDF elements amrtwin reads, checked before urdfdom sees them,
// because urdfdom neither reports lines nor rejects NaN or a negative mass.
struct XmlChecker {
  const std::string& source;
  std::filesystem::path folder;  // the URDF's: meshes must be inside it

  // A mesh's file: file:// or a path relative to the URDF's folder; "" for what cannot be found
  // without ROS (package://), for a URDF that is not a file on disk, and for a path that leaves
  // the URDF's folder tree (a robot description reads its own meshes, never /etc/passwd).
  std::string meshPath(const std::string& name) const {
    const std::string file_uri = "file://";
    if (name.find("://") != std::string::npos && name.rfind(file_uri, 0) != 0) return "";
    if (source.rfind("<embedded>", 0) == 0) return "";
    const std::filesystem::path p(name.rfind(file_uri, 0) == 0 ? name.substr(file_uri.size())
                                                               : name);
    const std::filesystem::path full =
        std::filesystem::weakly_canonical(p.is_absolute() ? p : folder / p);
    const auto rel = full.lexically_relative(folder);
    if (rel.empty() || *rel.begin() == "..") return "";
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
    if (!(p.minCoeff() > 0) || p(0) + p(1) < p(2) - tol)
      throw InputError(
          {source, e->Row(), "<inertia>"},
          "a positive-definite inertia whose principal moments obey the triangle inequality "
          "(each <= the sum of the other two)",
          "principal moments " + showNumber(p(0)) + ", " + showNumber(p(1)) + ", " +
              showNumber(p(2)) + " kg*m^2");
  }

  void checkTree(const TiXmlElement* e) const {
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
        if (!file || meshPath(file).empty() || !std::filesystem::is_regular_file(meshPath(file)))
          throw InputError(
              at(e, "filename"),
              "a mesh file that exists inside the URDF's folder tree, as a path relative "
              "to the URDF or file:// (package:// needs a ROS workspace)",
              file ? std::string("'") + file + "'" : "nothing");
      } else if (tag == "lateral_friction") {
        inRange(e, "value", 1, limits::kFrictionCoefficient);
      } else if (tag == "rolling_friction" || tag == "spinning_friction") {
        inRange(e, "value", 1, limits::kFrictionLength_m);
      }
      checkTree(e->FirstChildElement());
    }
  }
};

Pose toPose(const urdf::Pose& p) {
  Pose out;
  out.p = {p.position.x, p.position.y, p.position.z};
  out.q = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z);
  return out;
}

Shape toShape(const urdf::GeometrySharedPtr& g, const urdf::Pose& origin, const XmlChecker& check) {
  Shape s;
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
      s.mesh_file = check.meshPath(m->filename);  // checked to exist
      s.mesh_scale = {m->scale.x, m->scale.y, m->scale.z};
      break;
    }
  }
  return s;
}

ContactParams readContact(const TiXmlElement* contact, const XmlChecker& check) {
  ContactParams c;
  auto value = [&](const char* tag, double& out) {
    const TiXmlElement* e = contact->FirstChildElement(tag);
    if (!e) return;
    const std::vector<double> v = check.numbers(e, "value", 1);
    if (v.empty()) throw InputError(check.at(e, "value"), "a value attribute (one number)", "none");
    out = v[0];
  };
  value("lateral_friction", c.lateral_friction);
  value("rolling_friction", c.rolling_friction_m);
  value("spinning_friction", c.spinning_friction_m);
  return c;
}

}  // namespace

RobotDescription loadUrdf(const std::string& xml, const std::string& source) {
  requireShallowXml(xml, source);
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error())
    throw InputError({source, doc.ErrorRow(), ""}, "well-formed XML", doc.ErrorDesc());
  const TiXmlElement* robot = doc.RootElement();
  if (!robot || std::string(robot->Value()) != "robot")
    throw InputError({source, robot ? robot->Row() : 0, "<robot>"}, "a <robot> root element");
  XmlChecker check{
      source, std::filesystem::weakly_canonical(std::filesystem::absolute(source)).parent_path()};
  check.checkTree(robot->FirstChildElement());

  urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  if (!model)
    throw InputError({source, robot->Row(), "<robot>"},
                     "a URDF that urdfdom accepts (its reason is printed above)");

  RobotDescription d;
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
    for (const auto& v : l->visual_array) {
      Shape s = toShape(v->geometry, v->origin, check);
      if (v->material)
        s.rgba = {v->material->color.r, v->material->color.g, v->material->color.b,
                  v->material->color.a};
      ld.visuals.push_back(s);
    }
    for (const auto& c : l->collision_array)
      ld.collisions.push_back(toShape(c->geometry, c->origin, check));
    if (const TiXmlElement* ce = le->FirstChildElement("contact")) {
      ld.contact = readContact(ce, check);
      ld.has_contact = true;
    }
    d.links.push_back(ld);
  }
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
  return d;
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
