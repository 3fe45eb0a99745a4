#include "urdf/urdf_loader.h"

#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "common/input_error.h"

namespace amr {
namespace {

// Every numeric attribute of the URDF elements amrtwin reads, checked before urdfdom sees them,
// because urdfdom neither reports lines nor rejects NaN or a negative mass.
struct XmlChecker {
  const std::string& source;

  // A mesh's file: file:// or a path relative to the URDF's folder; "" for what cannot be found
  // without ROS (package://) or for a URDF that is not a file on disk.
  std::string meshPath(const std::string& name) const {
    const std::string file_uri = "file://";
    if (name.rfind(file_uri, 0) == 0) return name.substr(file_uri.size());
    if (name.find("://") != std::string::npos) return "";
    const std::filesystem::path p(name);
    if (p.is_absolute()) return name;
    if (source.rfind("<embedded>", 0) == 0) return "";
    return (std::filesystem::path(source).parent_path() / p).lexically_normal().string();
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
      throw InputError(at(e, attr), std::to_string(count) + " number(s)", std::string("'") + text + "'");
    return out;
  }
  void nonNegative(const TiXmlElement* e, const char* attr, const char* what) const {
    for (double x : numbers(e, attr, 1)) requireNonNegative(x, at(e, attr), what);
  }
  void positive(const TiXmlElement* e, const char* attr, const char* what) const {
    for (double x : numbers(e, attr, 1)) requirePositive(x, at(e, attr), what);
  }

  void checkTree(const TiXmlElement* e) const {
    for (; e; e = e->NextSiblingElement()) {
      const std::string tag = e->Value();
      if (tag == "origin") {
        numbers(e, "xyz", 3);
        numbers(e, "rpy", 3);
      } else if (tag == "axis") {
        numbers(e, "xyz", 3);
      } else if (tag == "mass") {
        nonNegative(e, "value", "mass [kg]");
      } else if (tag == "inertia") {
        for (const char* a : {"ixx", "iyy", "izz"}) nonNegative(e, a, "principal inertia [kg·m²]");
        for (const char* a : {"ixy", "ixz", "iyz"}) numbers(e, a, 1);
      } else if (tag == "box") {
        for (double x : numbers(e, "size", 3)) requirePositive(x, at(e, "size"), "box size [m]");
      } else if (tag == "cylinder") {
        positive(e, "radius", "radius [m]");
        positive(e, "length", "length [m]");
      } else if (tag == "sphere") {
        positive(e, "radius", "radius [m]");
      } else if (tag == "mesh") {
        numbers(e, "scale", 3);
        const char* file = e->Attribute("filename");
        if (!file || meshPath(file).empty() || !std::filesystem::is_regular_file(meshPath(file)))
          throw InputError(at(e, "filename"),
                           "a mesh file that exists, as a path relative to the URDF or file:// "
                           "(package:// needs a ROS workspace)",
                           file ? std::string("'") + file + "'" : "nothing");
      } else if (tag == "lateral_friction" || tag == "rolling_friction" ||
                 tag == "spinning_friction") {
        nonNegative(e, "value", "friction coefficient");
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
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error())
    throw InputError({source, doc.ErrorRow(), ""}, "well-formed XML", doc.ErrorDesc());
  const TiXmlElement* robot = doc.RootElement();
  if (!robot || std::string(robot->Value()) != "robot")
    throw InputError({source, robot ? robot->Row() : 0, "<robot>"}, "a <robot> root element");
  XmlChecker check{source};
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
      if (v->material) s.rgba = {v->material->color.r, v->material->color.g, v->material->color.b,
                                 v->material->color.a};
      ld.visuals.push_back(s);
    }
    for (const auto& c : l->collision_array) ld.collisions.push_back(toShape(c->geometry, c->origin, check));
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
      case urdf::Joint::FIXED: jd.type = JointType::Fixed; break;
      case urdf::Joint::CONTINUOUS: jd.type = JointType::Continuous; break;
      case urdf::Joint::REVOLUTE: jd.type = JointType::Revolute; break;
      default: jd.type = JointType::Other; break;
    }
    d.joints.push_back(jd);
  }
  return d;
}

}  // namespace amr
