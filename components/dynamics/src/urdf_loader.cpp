// URDF -> Model: walks the urdfdom tree depth-first, merges fixed joints, checks inertias.
#include "passid/dynamics/urdf_loader.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace passid::dynamics {
namespace {

/// Collects urdfdom's console messages so that errors can name the fault.
class CapturingOutputHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      if (!messages.empty()) messages += "; ";
      messages += text;
    }
  }
  std::string messages;
};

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
  Inertia linkInertia(const urdf::Link& link) const {
    const urdf::Inertial& in = *link.inertial;
    Matrix3 I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const SE3 lMc = toSE3(in.origin);
    if (!std::isfinite(in.mass) || in.mass < 0.0)
      fail("link '" + link.name + "' has an invalid mass " + std::to_string(in.mass));
    if (!I.allFinite() || !allFinite(lMc))
      fail("link '" + link.name + "' has a non-finite inertia or inertial origin");
    const Eigen::Vector3d eig = Eigen::SelfAdjointEigenSolver<Matrix3>(I).eigenvalues();
    const double tol = 1e-12 * std::max(1.0, eig.cwiseAbs().maxCoeff());
    if (eig.minCoeff() < -tol)
      fail("link '" + link.name + "' has an inertia tensor that is not positive semi-definite");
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
  CapturingOutputHandler handler;
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(urdf_xml);
  console_bridge::restorePreviousOutputHandler();
  if (!urdf)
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
