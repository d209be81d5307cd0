// URDF -> Model: checks every number in the XML, walks the urdfdom tree depth-first, merges
// fixed joints, checks masses and inertias.
#include "passid/dynamics/urdf_loader.hpp"

#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

namespace passid::dynamics {
namespace {

/// Collects urdfdom's console messages so that errors can name the fault. urdfdom 3 logs an
/// error for a number it cannot read (e.g. mass "inf") and goes on with 0 in its place, so any
/// error it logged fails the load.
class CapturingOutputHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      if (!messages.empty()) messages += "; ";
      messages += text;
    }
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors = true;
  }
  std::string messages;
  bool errors = false;
};

std::string show(double x) {
  std::ostringstream o;
  o << std::setprecision(10) << x;
  return o.str();
}

/// Attributes that hold numbers (one or several, space separated) in the URDF elements that
/// passid reads: origins, axes, masses, inertias, limits, dynamics, geometry, colours.
bool isNumericAttribute(const std::string& name) {
  static const std::string kNames =
      " xyz rpy value ixx ixy ixz iyy iyz izz lower upper effort velocity damping friction size"
      " radius length scale rgba rising falling soft_lower_limit soft_upper_limit k_position"
      " k_velocity multiplier offset ";
  return name.find(' ') == std::string::npos && kNames.find(" " + name + " ") != std::string::npos;
}

/// Every number in `element` and its descendants must be finite: urdfdom replaces a number it
/// cannot read by 0 (and strtod-like readers take "nan" and "inf"). `where` names the link or
/// joint, `path` the elements down to this one (e.g. "inertial/origin").
void checkNumbers(const tinyxml2::XMLElement& element, const std::string& where,
                  const std::string& path, const std::string& source) {
  for (const tinyxml2::XMLAttribute* a = element.FirstAttribute(); a != nullptr; a = a->Next()) {
    if (!isNumericAttribute(a->Name())) continue;
    const std::string text = a->Value();
    std::istringstream words(text);
    std::string word;
    int count = 0;
    while (words >> word) {
      ++count;
      char* end = nullptr;
      const double x = std::strtod(word.c_str(), &end);
      if (end == word.c_str() || *end != '\0' || !std::isfinite(x))
        throw ModelError(source + ": " + where + ": " + path + " " + a->Name() + "=\"" + text +
                         "\": '" + word + "' is not a finite number");
    }
    if (count == 0)
      throw ModelError(source + ": " + where + ": " + path + " " + a->Name() +
                       " is empty (a number is expected)");
  }
  for (const tinyxml2::XMLElement* c = element.FirstChildElement(); c != nullptr;
       c = c->NextSiblingElement())
    checkNumbers(*c, where, path.empty() ? c->Name() : path + "/" + c->Name(), source);
}

/// Runs checkNumbers on every link and joint of the robot (before urdfdom reads it).
void checkAllNumbers(const std::string& urdf_xml, const std::string& source) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(urdf_xml.c_str(), urdf_xml.size()) != tinyxml2::XML_SUCCESS)
    throw ModelError(source + ": not a valid URDF (XML: " + std::string(doc.ErrorStr()) + ")");
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (robot == nullptr) throw ModelError(source + ": not a valid URDF (no <robot> element)");
  for (const char* kind : {"link", "joint"}) {
    for (const tinyxml2::XMLElement* e = robot->FirstChildElement(kind); e != nullptr;
         e = e->NextSiblingElement(kind)) {
      const char* name = e->Attribute("name");
      const std::string where = std::string(kind) + " '" + (name ? name : "?") + "'";
      for (const tinyxml2::XMLElement* c = e->FirstChildElement(); c != nullptr;
           c = c->NextSiblingElement())
        checkNumbers(*c, where, c->Name(), source);
    }
  }
}

/// Tolerance of the triangle inequalities on the principal moments, relative to their sum (see
/// the README: talos-data's gripper motor links break them by 1.3 %).
constexpr double kTriangleTolerance = 0.02;

SE3 toSE3(const urdf::Pose& pose) {
  SE3 M;
  M.R = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
            .normalized()
            .toRotationMatrix();
  M.p = Vector3(pose.position.x, pose.position.y, pose.position.z);
  return M;
}

bool allFinite(const SE3& M) {
  return M.R.allFinite() && M.p.allFinite();
}

class TreeBuilder {
 public:
  TreeBuilder(Model& model, const std::string& source) : model_(model), source_(source) {}

  void addLink(const urdf::Link& link, int body, const SE3& bodyMlink) {
    model_.frames.push_back({link.name, body, bodyMlink});
    if (link.inertial) model_.inertia[body] += linkInertia(link).transformedBy(bodyMlink);
    for (const auto& joint : link.child_joints) addJoint(*joint, body, bodyMlink);
  }

 private:
  /// The link's inertia; a link whose <inertial> is all zero (mass and tensor) is massless,
  /// like one without <inertial>. The tensor is symmetric by construction (URDF gives 6 values).
  Inertia linkInertia(const urdf::Link& link) const {
    const urdf::Inertial& in = *link.inertial;
    Matrix3 I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const SE3 lMc = toSE3(in.origin);
    const std::string what = "link '" + link.name + "': ";
    if (!std::isfinite(in.mass)) fail(what + "inertial mass " + show(in.mass) + " is not finite");
    if (!I.allFinite()) fail(what + "inertia is not finite");
    if (!allFinite(lMc)) fail(what + "inertial origin is not finite");
    if (in.mass == 0.0 && I.isZero(0.0)) return Inertia::Zero();
    if (!(in.mass > 0.0))
      fail(what + "inertial mass " + show(in.mass) +
           " is not positive (a massless link has no <inertial>, or mass and inertia 0)");
    const Eigen::Vector3d eig = Eigen::SelfAdjointEigenSolver<Matrix3>(I).eigenvalues();
    const std::string moments = "principal moments (" + show(eig[0]) + ", " + show(eig[1]) + ", " +
                                show(eig[2]) + ") kg m^2";
    // a point mass (all zero, e.g. TALOS's F/T sensor links) is a legitimate limit; the body it
    // is merged into must be positive definite (checked on the bodies)
    if (eig[0] < -1e-12 * std::max(1e-12, eig.cwiseAbs().maxCoeff()))
      fail(what + "inertia (ixx " + show(in.ixx) + ", iyy " + show(in.iyy) + ", izz " +
           show(in.izz) + ") is not positive semi-definite: " + moments);
    // each principal moment <= the sum of the other two: the largest is the binding one
    const double excess = eig[2] - (eig[0] + eig[1]);
    if (excess > kTriangleTolerance * eig.sum())
      fail(what + "inertia (ixx " + show(in.ixx) + ", iyy " + show(in.iyy) + ", izz " +
           show(in.izz) + ") breaks the triangle inequality: " + moments +
           ", the largest exceeds " + "the sum of the other two by " + show(excess) +
           " (no rigid body has this inertia)");
    return Inertia::FromCom(in.mass, lMc.p, lMc.R * I * lMc.R.transpose());
  }

  void addJoint(const urdf::Joint& joint, int body, const SE3& bodyMlink) {
    const SE3 lMj = toSE3(joint.parent_to_joint_origin_transform);
    if (!allFinite(lMj)) fail("joint '" + joint.name + "' has a non-finite origin");
    const SE3 bodyMjoint = bodyMlink * lMj;
    const urdf::LinkConstSharedPtr child =
        joint.child_link_name.empty() ? nullptr : findChild(joint.child_link_name);
    switch (joint.type) {
      case urdf::Joint::FIXED:
        addLink(*child, body, bodyMjoint);
        return;
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS:
        break;
      default:
        fail("joint '" + joint.name + "' has an unsupported type (only revolute, continuous and " +
             "fixed joints below a free-flyer root are supported)");
    }
    Vector3 axis(joint.axis.x, joint.axis.y, joint.axis.z);
    if (!axis.allFinite() || axis.norm() < 1e-9)
      fail("joint '" + joint.name + "' has a zero or non-finite axis");
    axis.normalize();

    const double inf = std::numeric_limits<double>::infinity();
    double lower = -inf, upper = inf, velocity = inf, effort = inf;
    if (joint.limits) {
      if (!(joint.limits->velocity >= 0.0) || !(joint.limits->effort >= 0.0))
        fail("joint '" + joint.name + "': limit velocity " + show(joint.limits->velocity) +
             " and effort " + show(joint.limits->effort) + " must be >= 0 (0: no limit)");
      velocity = joint.limits->velocity > 0.0 ? joint.limits->velocity : inf;
      effort = joint.limits->effort > 0.0 ? joint.limits->effort : inf;
      if (joint.type == urdf::Joint::REVOLUTE) {
        lower = joint.limits->lower;
        upper = joint.limits->upper;
        if (!(lower <= upper))
          fail("joint '" + joint.name + "' has lower limit " + std::to_string(lower) +
               " above upper limit " + std::to_string(upper));
      }
    }

    const int new_body = model_.nbodies();
    model_.nj += 1;
    model_.body_names.push_back(child->name);
    model_.parent.push_back(body);
    model_.joint_placement.push_back(bodyMjoint);
    model_.axis.push_back(axis);
    model_.inertia.push_back(Inertia::Zero());
    model_.joint_names.push_back(joint.name);
    limits_.push_back({lower, upper, velocity, effort});
    addLink(*child, new_body, SE3::Identity());
  }

  urdf::LinkConstSharedPtr findChild(const std::string& name) const {
    auto it = urdf_links_->find(name);
    if (it == urdf_links_->end()) fail("link '" + name + "' is referenced but not defined");
    return it->second;
  }

 public:
  [[noreturn]] void fail(const std::string& what) const { throw ModelError(source_ + ": " + what); }

  struct Limits {
    double lower, upper, velocity, effort;
  };
  std::vector<Limits> limits_;
  const std::map<std::string, urdf::LinkSharedPtr>* urdf_links_ = nullptr;

 private:
  Model& model_;
  std::string source_;
};

}  // namespace

Model buildModelFromUrdfString(const std::string& urdf_xml, const std::string& source) {
  checkAllNumbers(urdf_xml, source);
  CapturingOutputHandler handler;
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(urdf_xml);
  console_bridge::restorePreviousOutputHandler();
  if (!urdf || handler.errors)
    throw ModelError(source + ": not a valid URDF" +
                     (handler.messages.empty() ? std::string() : " (" + handler.messages + ")"));
  const urdf::LinkConstSharedPtr root = urdf->getRoot();
  if (!root) throw ModelError(source + ": the URDF has no root link");

  Model model;
  model.name = urdf->getName();
  model.body_names.push_back(root->name);
  model.parent.push_back(-1);
  model.joint_placement.push_back(SE3::Identity());
  model.axis.push_back(Vector3::Zero());
  model.inertia.push_back(Inertia::Zero());

  TreeBuilder builder(model, source);
  builder.urdf_links_ = &urdf->links_;
  builder.addLink(*root, 0, SE3::Identity());

  model.nq = 7 + model.nj;
  model.nv = 6 + model.nj;
  model.lower_position.resize(model.nj);
  model.upper_position.resize(model.nj);
  model.velocity_limit.resize(model.nj);
  model.effort_limit.resize(model.nj);
  for (int j = 0; j < model.nj; ++j) {
    const auto& l = builder.limits_[j];
    model.lower_position[j] = l.lower;
    model.upper_position[j] = l.upper;
    model.velocity_limit[j] = l.velocity;
    model.effort_limit[j] = l.effort;
  }

  model.support.resize(model.nbodies());
  for (int b = 0; b < model.nbodies(); ++b) {
    const Inertia& I = model.inertia[b];
    if (I.mass <= 0.0) {
      const std::string joint =
          b == 0 ? "the free-flyer" : "joint '" + model.joint_names[b - 1] + "'";
      builder.fail("link '" + model.body_names[b] + "' (moved by " + joint +
                   ") and the links fixed to it have no inertia");
    }
    const Eigen::Vector3d eig =
        Eigen::SelfAdjointEigenSolver<Matrix3>(I.inertiaAtCom()).eigenvalues();
    if (!(eig[0] > 1e-12 * eig[2])) {
      const std::string joint =
          b == 0 ? "the free-flyer" : "joint '" + model.joint_names[b - 1] + "'";
      builder.fail("link '" + model.body_names[b] + "' (moved by " + joint +
                   ") and the links fixed to it have an inertia that is not positive definite: "
                   "principal moments (" +
                   show(eig[0]) + ", " + show(eig[1]) + ", " + show(eig[2]) +
                   ") kg m^2 at their centre of mass");
    }
    model.total_mass += I.mass;
    for (int a = b; a >= 0; a = model.parent[a]) model.support[b].push_back(a);
    std::reverse(model.support[b].begin(), model.support[b].end());
  }
  return model;
}

Model buildModelFromUrdfFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ModelError(path + ": cannot open the URDF file");
  std::stringstream text;
  text << in.rdbuf();
  return buildModelFromUrdfString(text.str(), path);
}

}  // namespace passid::dynamics
