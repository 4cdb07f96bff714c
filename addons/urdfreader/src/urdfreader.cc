// Sinew: URDF reader on urdfdom.
#include "rbdl/addons/urdfreader/urdfreader.h"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

#include <rbdl/rbdl_errors.h>

namespace RigidBodyDynamics {
namespace Addons {

using namespace Math;

namespace {

std::function<void(const std::string&)>& warningHandler() {
  static std::function<void(const std::string&)> handler = [](const std::string& text) {
    std::cerr << "urdfreader warning: " << text << std::endl;
  };
  return handler;
}

/// Collects urdfdom's console_bridge messages while it parses, so that they
/// end up in our exceptions and warnings instead of on the console.
class CapturedConsole : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR)
      errors.push_back(text);
    else if (level == console_bridge::CONSOLE_BRIDGE_LOG_WARN)
      warnings.push_back(text);
  }
  std::vector<std::string> errors, warnings;
};

std::mutex& consoleMutex() {
  static std::mutex mutex;
  return mutex;
}

[[noreturn]] void parseError(const std::string& source, const std::string& what) {
  throw Errors::RBDLFileParseError("URDF " + source + ": " + what);
}

std::string join(const std::vector<std::string>& parts) {
  std::string out;
  for (const std::string& part : parts)
    out += (out.empty() ? "" : "; ") + part;
  return out;
}

/// XML text must be valid UTF-8 without NUL bytes. Checked first because
/// Debian's TinyXML 2.6.2 (under urdfdom) reads past the end of a truncated
/// multi-byte sequence before a NUL (found by the fuzzer).
void checkEncoding(const std::string& xml, const std::string& source) {
  const size_t n = xml.size();
  for (size_t i = 0; i < n;) {
    const unsigned char c = static_cast<unsigned char>(xml[i]);
    if (c == 0) parseError(source, "NUL byte at offset " + std::to_string(i));
    size_t length = 1;
    if (c >= 0x80) {
      if (c >= 0xC2 && c <= 0xDF)
        length = 2;
      else if (c >= 0xE0 && c <= 0xEF)
        length = 3;
      else if (c >= 0xF0 && c <= 0xF4)
        length = 4;
      else
        parseError(source, "invalid UTF-8 byte at offset " + std::to_string(i));
      if (i + length > n)
        parseError(source, "truncated UTF-8 sequence at offset " + std::to_string(i));
      for (size_t k = 1; k < length; ++k)
        if ((static_cast<unsigned char>(xml[i + k]) & 0xC0) != 0x80)
          parseError(source, "invalid UTF-8 sequence at offset " + std::to_string(i));
    }
    i += length;
  }
}

/// Deepest element nesting accepted. TinyXML (under urdfdom) parses nested
/// elements by recursion, so a deep enough document overflows the stack; a
/// URDF nests about five deep.
constexpr size_t kMaxElementDepth = 1000;

/// Refuses XML whose elements nest deeper than kMaxElementDepth, before any
/// parser recurses: one linear scan over the text that counts start and end
/// tags. It splits the text as TinyXML does, never skipping more than TinyXML
/// does (which could hide nesting from the count): comments up to "-->",
/// CDATA up to "]]>", other "<!" and "<?" markup up to the first '>', and
/// quoted attribute values (a quote right after '=').
void checkNesting(const std::string& xml, const std::string& source) {
  const size_t n = xml.size();
  size_t depth = 0, line = 1, i = 0;
  // Advances i past the first occurrence of `end` (or to the end of the text).
  auto skipPast = [&](const char* end) {
    const size_t found = xml.find(end, i);
    const size_t stop = found == std::string::npos ? n : found + std::strlen(end);
    for (; i < stop; ++i)
      if (xml[i] == '\n') ++line;
  };
  while (i < n) {
    if (xml[i] != '<') {
      if (xml[i] == '\n') ++line;
      ++i;
      continue;
    }
    if (xml.compare(i, 4, "<!--") == 0) {
      skipPast("-->");
      continue;
    }
    if (xml.compare(i, 9, "<![CDATA[") == 0) {
      skipPast("]]>");
      continue;
    }
    if (xml.compare(i, 2, "<!") == 0 || xml.compare(i, 2, "<?") == 0) {
      skipPast(">");
      continue;
    }
    const bool end_tag = i + 1 < n && xml[i + 1] == '/';
    const size_t tag_line = line;
    char quote = 0, previous = 0;
    for (++i; i < n; ++i) {
      const char t = xml[i];
      if (t == '\n') ++line;
      if (quote) {
        if (t == quote) quote = 0;
        continue;
      }
      if ((t == '"' || t == '\'') && previous == '=') {
        quote = t;
      } else if (t == '>') {
        break;
      }
      if (!std::isspace(static_cast<unsigned char>(t))) previous = t;
    }
    ++i;
    if (end_tag) {
      if (depth > 0) --depth;
    } else if (previous != '/' && ++depth > kMaxElementDepth) {
      std::ostringstream msg;
      msg << "elements nested more than " << kMaxElementDepth << " deep (depth " << depth
          << " at line " << tag_line << "); a URDF nests a few levels";
      parseError(source, msg.str());
    }
  }
}

/// Checks the XML and the link/joint graph before urdfdom sees it: urdfdom
/// leaks memory on kinematic loops and names no link in several errors.
void checkTopology(const std::string& xml, const std::string& source) {
  checkEncoding(xml, source);
  checkNesting(xml, source);
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error()) {
    std::ostringstream msg;
    msg << "malformed XML at line " << doc.ErrorRow() << ", column " << doc.ErrorCol() << ": "
        << doc.ErrorDesc();
    parseError(source, msg.str());
  }
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  if (!robot) parseError(source, "no <robot> element");
  std::set<std::string> links;
  for (const TiXmlElement* e = robot->FirstChildElement("link"); e;
       e = e->NextSiblingElement("link")) {
    const char* name = e->Attribute("name");
    if (!name) parseError(source, "a <link> has no name (line " + std::to_string(e->Row()) + ")");
    if (!links.insert(name).second)
      parseError(source, std::string("link '") + name + "' is defined twice");
  }
  std::set<std::string> joints;
  std::map<std::string, std::string> parent_of, joint_of_child;
  for (const TiXmlElement* e = robot->FirstChildElement("joint"); e;
       e = e->NextSiblingElement("joint")) {
    const char* name = e->Attribute("name");
    if (!name) parseError(source, "a <joint> has no name (line " + std::to_string(e->Row()) + ")");
    const std::string joint = name;
    if (!joints.insert(joint).second) parseError(source, "joint '" + joint + "' is defined twice");
    const TiXmlElement* parent = e->FirstChildElement("parent");
    const TiXmlElement* child = e->FirstChildElement("child");
    const char* parent_link = parent ? parent->Attribute("link") : nullptr;
    const char* child_link = child ? child->Attribute("link") : nullptr;
    if (!parent_link) parseError(source, "joint '" + joint + "' has no <parent link=...>");
    if (!child_link) parseError(source, "joint '" + joint + "' has no <child link=...>");
    if (!links.count(parent_link))
      parseError(source, "joint '" + joint + "': parent link '" + parent_link + "' is not defined");
    if (!links.count(child_link))
      parseError(source, "joint '" + joint + "': child link '" + child_link + "' is not defined");
    if (joint_of_child.count(child_link))
      parseError(source, std::string("link '") + child_link + "' is the child of two joints, '" +
                             joint_of_child[child_link] + "' and '" + joint +
                             "' (a kinematic loop)");
    joint_of_child[child_link] = joint;
    parent_of[child_link] = parent_link;
  }
  std::vector<std::string> roots;
  // Each link has at most one parent, so walking up from every link finds
  // each cycle. A walk stops at a link known to reach a root, which keeps the
  // whole check O(n log n) even for a long chain.
  std::set<std::string> reaches_root;
  for (const std::string& link : links) {
    if (!parent_of.count(link)) roots.push_back(link);
    std::vector<const std::string*> path;
    std::set<std::string> on_path;
    const std::string* current = &link;
    while (!reaches_root.count(*current)) {
      if (!on_path.insert(*current).second)
        parseError(source, "kinematic loop through link '" + *current + "' (joint '" +
                               joint_of_child[*current] + "')");
      path.push_back(current);
      const auto parent = parent_of.find(*current);
      if (parent == parent_of.end()) break;
      current = &parent->second;
    }
    for (const std::string* visited : path)
      reaches_root.insert(*visited);
  }
  if (roots.empty()) parseError(source, "no root link (every link has a parent)");
  if (roots.size() > 1) {
    std::string list;
    for (const std::string& r : roots)
      list += (list.empty() ? "'" : ", '") + r + "'";
    parseError(source, "several root links: " + list + " (a URDF tree has exactly one)");
  }
}

urdf::ModelInterfaceSharedPtr parse(const std::string& xml, const std::string& source,
                                    std::vector<std::string>& warnings) {
  checkTopology(xml, source);
  CapturedConsole console;
  urdf::ModelInterfaceSharedPtr model;
  std::string exception_text;
  {
    std::lock_guard<std::mutex> lock(consoleMutex());
    console_bridge::useOutputHandler(&console);
    try {
      model = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      exception_text = e.what();
    }
    console_bridge::restorePreviousOutputHandler();
  }
  for (const std::string& w : console.warnings)
    warnings.push_back(w);
  // urdfdom reports some invalid elements (e.g. a mass of "nan") and still
  // returns a model: any error it reported fails the read.
  if (!model || !console.errors.empty()) {
    std::vector<std::string> reasons = console.errors;
    if (!exception_text.empty()) reasons.push_back(exception_text);
    parseError(source, reasons.empty() ? "urdfdom could not parse the file" : join(reasons));
  }
  return model;
}

// Bounds on the magnitudes a URDF may give. Finite but huge values (a mass
// or an origin of 1e308) overflow in the products of the dynamics (m r^2,
// I v^2) and turn H or qddot into NaN; these bounds are far beyond any robot
// or human model and far below that overflow.
constexpr double kMaxMass = 1e12;     // kg
constexpr double kMaxInertia = 1e15;  // kg m^2
constexpr double kMaxDistance = 1e6;  // m

/// The largest absolute coordinate of a vector.
double magnitude(const urdf::Vector3& v) {
  return std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
}

bool finite(const urdf::Vector3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
bool finite(const urdf::Pose& p) {
  return finite(p.position) && std::isfinite(p.rotation.x) && std::isfinite(p.rotation.y) &&
         std::isfinite(p.rotation.z) && std::isfinite(p.rotation.w);
}

/// Coordinate transform parent -> child of a URDF pose (active rotation R,
/// translation t): E = R^T, r = t.
SpatialTransform transformFromPose(const urdf::Pose& pose) {
  const Quaternion quat(pose.rotation.x, pose.rotation.y, pose.rotation.z, pose.rotation.w);
  return SpatialTransform(Quaternion(Vector4d(quat.normalized())).toMatrix(),
                          Vector3d(pose.position.x, pose.position.y, pose.position.z));
}

class Builder {
 public:
  Builder(const urdf::ModelInterface& urdf, const std::string& source, Model& model,
          bool floating_base, bool verbose, const URDFReadOptions& options, URDFModelInfo& info)
      : urdf_(urdf),
        source_(source),
        model_(model),
        floating_base_(floating_base),
        verbose_(verbose),
        options_(options),
        info_(info) {}

  void build(const std::string& root_name, const std::vector<std::string>& tip_links) {
    const urdf::LinkConstSharedPtr root = urdf_.getLink(root_name);
    if (!root) parseError(source_, "root link '" + root_name + "' is not defined");
    selectLinks(root, tip_links);
    // Only what is read is checked: a partial read ignores the rest of the file.
    for (const auto& entry : urdf_.links_)
      if (selected_.count(entry.first)) checkLink(*entry.second);
    for (const auto& entry : urdf_.joints_)
      if (selected_.count(entry.second->child_link_name)) checkJoint(*entry.second);

    const Body root_body = bodyOf(*root);
    if (floating_base_) {
      model_.AddBody(0, SpatialTransform(), Joint(JointTypeFloatingBase), root_body, root->name);
    } else {
      if (root_body.mMass == 0. && !root_body.mInertia.isZero(0.))
        parseError(source_, "root link '" + root->name + "' has inertia but zero mass");
      model_.AddBody(0, SpatialTransform(), Joint(JointTypeFixed), root_body, root->name);
    }
    if (verbose_) std::cout << "+ root link '" << root->name << "'" << std::endl;
    addChildren(*root);
    model_.gravity = Vector3d(0., 0., -9.81);
  }

 private:
  /// Links of the (partial) model: the chains from root to each tip, or the
  /// whole subtree of root.
  void selectLinks(const urdf::LinkConstSharedPtr& root, const std::vector<std::string>& tips) {
    if (tips.empty()) {
      std::vector<urdf::LinkConstSharedPtr> stack{root};
      while (!stack.empty()) {
        const urdf::LinkConstSharedPtr link = stack.back();
        stack.pop_back();
        selected_.insert(link->name);
        for (const urdf::LinkSharedPtr& child : link->child_links)
          stack.push_back(child);
      }
      return;
    }
    for (const std::string& tip : tips) {
      urdf::LinkConstSharedPtr link = urdf_.getLink(tip);
      if (!link) parseError(source_, "tip link '" + tip + "' is not defined");
      std::vector<std::string> chain;
      while (link && link->name != root->name) {
        chain.push_back(link->name);
        link = link->getParent();
      }
      if (!link)
        parseError(source_,
                   "tip link '" + tip + "' is not a descendant of root link '" + root->name + "'");
      selected_.insert(chain.begin(), chain.end());
    }
    selected_.insert(root->name);
  }

  void checkLink(const urdf::Link& link) {
    if (!link.inertial) return;
    const urdf::Inertial& in = *link.inertial;
    const std::string what = "link '" + link.name + "'";
    if (!std::isfinite(in.mass) || !finite(in.origin) || !std::isfinite(in.ixx) ||
        !std::isfinite(in.ixy) || !std::isfinite(in.ixz) || !std::isfinite(in.iyy) ||
        !std::isfinite(in.iyz) || !std::isfinite(in.izz))
      parseError(source_, what + ": <inertial> has a non-finite number");
    if (in.mass < 0.) {
      std::ostringstream msg;
      msg << what << ": negative mass " << in.mass << " kg";
      parseError(source_, msg.str());
    }
    checkBound(what + ": <mass value>", in.mass, kMaxMass, "kg");
    checkBound(what + ": <inertial><origin xyz>", magnitude(in.origin.position), kMaxDistance, "m");
    for (const double moment : {in.ixx, in.ixy, in.ixz, in.iyy, in.iyz, in.izz})
      checkBound(what + ": <inertia>", std::fabs(moment), kMaxInertia, "kg m^2");
    const Matrix3d I(in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz);
    if (I.isZero(0.)) {
      if (in.mass > 0.) warn(what + ": mass " + std::to_string(in.mass) + " kg with zero inertia");
      return;
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I, Eigen::EigenvaluesOnly);
    const Vector3d moments = eig.eigenvalues();  // ascending
    const double scale = moments.cwiseAbs().maxCoeff();
    std::ostringstream msg;
    msg << what << ": inertia (ixx " << in.ixx << ", ixy " << in.ixy << ", ixz " << in.ixz
        << ", iyy " << in.iyy << ", iyz " << in.iyz << ", izz " << in.izz
        << ") has principal moments " << moments.transpose();
    if (moments[0] < -1e-9 * scale) {
      // Placeholder links of published models (TIAGo's) have masses near 0
      // and inertias printed with few digits, whose rounding leaves a tiny
      // negative moment; it carries no dynamics and is read as 0.
      if (in.mass <= kNearMasslessKg && moments[0] >= -kRoundOffMomentKgM2) {
        warn(msg.str() + ", a negative moment of a near-massless link (read as 0)");
        clamped_inertia_.insert(link.name);
        return;
      }
      parseError(source_, msg.str() + ", not positive definite (a negative moment)");
    }
    if (moments[0] <= 1e-9 * scale) {
      // Singular placeholder inertias occur in published models (ANYmal C's 'hatch').
      warn(msg.str() + ", singular (accepted)");
      return;
    }
    if (moments[0] + moments[1] < moments[2] * (1. - 1e-9)) {
      // Published models contain such inertias (and RBDL accepts them).
      if (options_.reject_triangle_inequality)
        parseError(source_, msg.str() + ", which violate the triangle inequality");
      warn(msg.str() + ", which violate the triangle inequality (physically impossible; accepted)");
    }
  }

  void checkJoint(const urdf::Joint& joint) {
    const std::string what = "joint '" + joint.name + "'";
    if (!finite(joint.parent_to_joint_origin_transform))
      parseError(source_, what + ": <origin> has a non-finite number");
    if (!finite(joint.axis)) parseError(source_, what + ": <axis> has a non-finite number");
    checkBound(what + ": <origin xyz>", magnitude(joint.parent_to_joint_origin_transform.position),
               kMaxDistance, "m");
    if (joint.limits && (std::isnan(joint.limits->lower) || std::isnan(joint.limits->upper) ||
                         std::isnan(joint.limits->velocity) || std::isnan(joint.limits->effort)))
      parseError(source_, what + ": <limit> has a non-finite number");
    if (joint.dynamics &&
        (!std::isfinite(joint.dynamics->damping) || !std::isfinite(joint.dynamics->friction)))
      parseError(source_, what + ": <dynamics> has a non-finite number");
  }

  /// Refuses a magnitude beyond its bound (see kMaxMass).
  void checkBound(const std::string& what, double value, double bound, const char* unit) {
    if (value <= bound) return;
    std::ostringstream msg;
    msg << what << ": expected at most " << bound << " " << unit << " in magnitude, got " << value
        << " " << unit;
    parseError(source_, msg.str());
  }

  void warn(const std::string& text) {
    info_.warnings.push_back("URDF " + source_ + ": " + text);
    if (warningHandler()) warningHandler()(info_.warnings.back());
  }

  /// Body of a link: mass, centre of mass and the inertia rotated from the
  /// inertial frame into the link frame.
  Body bodyOf(const urdf::Link& link) const {
    if (!link.inertial) return Body();
    const urdf::Inertial& in = *link.inertial;
    Matrix3d I(in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz);
    if (clamped_inertia_.count(link.name)) {
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I);
      I = eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.).asDiagonal() *
          eig.eigenvectors().transpose();
    }
    const SpatialTransform X = transformFromPose(in.origin);
    return Body(in.mass, X.r, Body::TransformInertiaToBodyFrame(I, X.E.transpose()));
  }

  Vector3d unitAxis(const urdf::Joint& joint) {
    const Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
    const double norm = axis.norm();
    if (!(norm > 1e-12)) parseError(source_, "joint '" + joint.name + "' has a zero <axis>");
    if (std::fabs(norm - 1.) > 1e-9)
      warn("joint '" + joint.name + "': axis is not a unit vector (norm " + std::to_string(norm) +
           "), normalised");
    return axis / norm;
  }

  /// Adds the joints below `root` depth first, children in file order. An
  /// explicit stack instead of recursion, so that a long chain cannot
  /// overflow the call stack.
  void addChildren(const urdf::Link& root) {
    std::vector<std::pair<const urdf::Link*, size_t> > stack{{&root, 0}};
    while (!stack.empty()) {
      const urdf::Link& link = *stack.back().first;
      const size_t next = stack.back().second++;
      if (next >= link.child_joints.size()) {
        stack.pop_back();
        continue;
      }
      const urdf::Joint& joint = *link.child_joints[next];
      if (!selected_.count(joint.child_link_name)) continue;
      addJoint(joint);
      stack.emplace_back(urdf_.getLink(joint.child_link_name).get(), 0);
    }
  }

  void addJoint(const urdf::Joint& joint) {
    const urdf::LinkConstSharedPtr child = urdf_.getLink(joint.child_link_name);
    const unsigned int parent_id = model_.GetBodyId(joint.parent_link_name.c_str());
    const SpatialTransform X = transformFromPose(joint.parent_to_joint_origin_transform);
    const Body body = bodyOf(*child);
    URDFJointInfo ji;
    ji.name = joint.name;
    ji.parent_link = joint.parent_link_name;
    ji.child_link = joint.child_link_name;
    const unsigned int dofs_before = model_.dof_count;
    unsigned int id = 0;
    switch (joint.type) {
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS: {
        ji.type = joint.type == urdf::Joint::REVOLUTE ? "revolute" : "continuous";
        const Vector3d a = unitAxis(joint);
        id = model_.AddBody(parent_id, X, Joint(SpatialVector(a[0], a[1], a[2], 0., 0., 0.)), body,
                            child->name);
        break;
      }
      case urdf::Joint::PRISMATIC: {
        ji.type = "prismatic";
        const Vector3d a = unitAxis(joint);
        id = model_.AddBody(parent_id, X, Joint(SpatialVector(0., 0., 0., a[0], a[1], a[2])), body,
                            child->name);
        break;
      }
      case urdf::Joint::FIXED:
        ji.type = "fixed";
        id = model_.AddBody(parent_id, X, Joint(JointTypeFixed), body, child->name);
        break;
      case urdf::Joint::FLOATING: {
        ji.type = "floating";
        const unsigned int translate = model_.AddBody(parent_id, X, Joint(JointTypeTranslationXYZ),
                                                      Body(0., Vector3d::Zero(), Vector3d::Zero()),
                                                      child->name + "_Translate");
        id = model_.AddBody(translate, SpatialTransform(), Joint(JointTypeEulerXYZ), body,
                            child->name);
        break;
      }
      case urdf::Joint::PLANAR: {
        // Motion in the plane normal to the axis: translations along u and v, rotation about n.
        ji.type = "planar";
        const Vector3d n = unitAxis(joint);
        const Vector3d helper = std::fabs(n[0]) < 0.9 ? Vector3d(1., 0., 0.) : Vector3d(0., 1., 0.);
        const Vector3d u = (helper - helper.dot(n) * n).normalized();
        const Vector3d v = n.cross(u);
        id = model_.AddBody(parent_id, X,
                            Joint(SpatialVector(0., 0., 0., u[0], u[1], u[2]),
                                  SpatialVector(0., 0., 0., v[0], v[1], v[2]),
                                  SpatialVector(n[0], n[1], n[2], 0., 0., 0.)),
                            body, child->name);
        break;
      }
      default:
        parseError(source_, "joint '" + joint.name + "' has an unsupported type");
    }
    ji.body_id = id;
    ji.q_index = dofs_before;
    ji.dof_count = model_.dof_count - dofs_before;
    if (joint.limits) {
      ji.velocity_limit = joint.limits->velocity;
      ji.effort_limit = joint.limits->effort;
      if (joint.type == urdf::Joint::REVOLUTE || joint.type == urdf::Joint::PRISMATIC) {
        ji.has_limits = true;
        ji.lower = joint.limits->lower;
        ji.upper = joint.limits->upper;
        if (ji.lower > ji.upper) {
          std::ostringstream msg;
          msg << "joint '" << joint.name << "': lower limit " << ji.lower << " > upper limit "
              << ji.upper;
          warn(msg.str());
        }
      } else {
        ji.lower = -std::numeric_limits<double>::infinity();
        ji.upper = std::numeric_limits<double>::infinity();
      }
      if (ji.dof_count == 1)
        info_.limits[ji.q_index] =
            JointLimits{joint.name, ji.lower, ji.upper, ji.velocity_limit, ji.effort_limit};
    }
    if (joint.dynamics) {
      ji.damping = joint.dynamics->damping;
      ji.friction = joint.dynamics->friction;
    }
    if (joint.mimic) {
      ji.is_mimic = true;
      ji.mimic_joint = joint.mimic->joint_name;
      ji.mimic_multiplier = joint.mimic->multiplier;
      ji.mimic_offset = joint.mimic->offset;
      warn("joint '" + joint.name + "' mimics '" + ji.mimic_joint +
           "'; it is an independent coordinate in the model");
    }
    info_.joints.push_back(ji);
    if (verbose_)
      std::cout << "+ joint '" << joint.name << "' (" << ji.type << ") adds body '" << child->name
                << "' (id " << id << ", q index " << ji.q_index << ", " << ji.dof_count
                << " DoF) to '" << joint.parent_link_name << "'" << std::endl;
  }

  const urdf::ModelInterface& urdf_;
  const std::string source_;
  Model& model_;
  const bool floating_base_;
  const bool verbose_;
  const URDFReadOptions options_;
  URDFModelInfo& info_;
  std::set<std::string> selected_;
  /// Near-massless links whose round-off negative moments are read as 0.
  std::set<std::string> clamped_inertia_;
  static constexpr double kNearMasslessKg = 1e-3;
  static constexpr double kRoundOffMomentKgM2 = 1e-6;
};

std::string readFile(const char* filename) {
  if (filename == nullptr) throw Errors::RBDLInvalidFileError("URDF: filename is NULL");
  std::ifstream file(filename, std::ios::in | std::ios::binary);
  if (!file)
    throw Errors::RBDLInvalidFileError(std::string("URDF file '") + filename +
                                       "' cannot be opened: " + std::strerror(errno));
  std::ostringstream content;
  content << file.rdbuf();
  if (file.bad())
    throw Errors::RBDLInvalidFileError(std::string("URDF file '") + filename + "' cannot be read");
  return content.str();
}

bool readModel(const std::string& xml, const std::string& source, Model* model,
               const std::string* root_link, const std::vector<std::string>& tip_links,
               bool floating_base, bool verbose, URDFModelInfo* info,
               const URDFReadOptions& options = URDFReadOptions()) {
  if (model == nullptr)
    throw Errors::RBDLInvalidParameterError("URDF " + source + ": model is NULL");
  if (model->mBodies.size() != 1 || !model->mFixedBodies.empty())
    throw Errors::RBDLInvalidParameterError("URDF " + source +
                                            ": the model must be empty (freshly constructed)");
  URDFModelInfo local_info;
  URDFModelInfo& out = info ? *info : local_info;
  out = URDFModelInfo();
  std::vector<std::string> parser_warnings;
  const urdf::ModelInterfaceSharedPtr urdf = parse(xml, source, parser_warnings);
  out.robot_name = urdf->getName();
  // Build into a scratch model so that a failure leaves the caller's model empty.
  Model scratch;
  Builder builder(*urdf, source, scratch, floating_base, verbose, options, out);
  builder.build(root_link ? *root_link : urdf->getRoot()->name, tip_links);
  *model = scratch;
  for (const std::string& w : parser_warnings) {
    out.warnings.push_back("URDF " + source + ": " + w);
    if (warningHandler()) warningHandler()(out.warnings.back());
  }
  return true;
}

}  // namespace

void SetURDFWarningHandler(std::function<void(const std::string&)> handler) {
  warningHandler() = std::move(handler);
}

bool URDFReadFromFile(const char* filename, Model* model, bool floating_base, bool verbose) {
  return URDFReadFromFile(filename, model, floating_base, verbose, nullptr);
}

bool URDFReadFromString(const char* model_xml_string, Model* model, bool floating_base,
                        bool verbose) {
  return URDFReadFromString(model_xml_string, model, floating_base, verbose, nullptr);
}

bool URDFReadFromFile(const char* filename, Model* model, bool floating_base, bool verbose,
                      URDFModelInfo* info, const URDFReadOptions& options) {
  const std::string xml = readFile(filename);
  return readModel(xml, std::string("file '") + filename + "'", model, nullptr, {}, floating_base,
                   verbose, info, options);
}

bool URDFReadFromString(const char* model_xml_string, Model* model, bool floating_base,
                        bool verbose, URDFModelInfo* info, const URDFReadOptions& options) {
  if (model_xml_string == nullptr)
    throw Errors::RBDLInvalidParameterError("URDFReadFromString: the string is NULL");
  return readModel(model_xml_string, "<string>", model, nullptr, {}, floating_base, verbose, info,
                   options);
}

bool PartialURDFReadFromFile(const char* filename, Model* model, const std::string& root_link,
                             const std::vector<std::string>& tip_links, bool floating_base,
                             bool verbose) {
  const std::string xml = readFile(filename);
  return readModel(xml, std::string("file '") + filename + "'", model, &root_link, tip_links,
                   floating_base, verbose, nullptr);
}

bool PartialURDFReadFromString(const char* model_xml_string, Model* model,
                               const std::string& root_link,
                               const std::vector<std::string>& tip_links, bool floating_base,
                               bool verbose) {
  return PartialURDFReadFromString(model_xml_string, model, root_link, tip_links, floating_base,
                                   verbose, nullptr);
}

bool PartialURDFReadFromString(const char* model_xml_string, Model* model,
                               const std::string& root_link,
                               const std::vector<std::string>& tip_links, bool floating_base,
                               bool verbose, URDFModelInfo* info) {
  if (model_xml_string == nullptr)
    throw Errors::RBDLInvalidParameterError("PartialURDFReadFromString: the string is NULL");
  return readModel(model_xml_string, "<string>", model, &root_link, tip_links, floating_base,
                   verbose, info);
}

}  // namespace Addons
}  // namespace RigidBodyDynamics
