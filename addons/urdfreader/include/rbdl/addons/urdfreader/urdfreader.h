/// @file
/// URDF reader add-on (RBDL 3.3 addons/urdfreader/urdfreader.h), on Debian's
/// urdfdom. urdfdom is private: none of its headers appear here.
///
/// Model layout as RBDL 3.3 builds it from the same file: the root link is
/// attached with JointTypeFixed (or JointTypeFloatingBase when floating_base:
/// TranslationXYZ + Spherical, quaternion w at the end of q), bodies follow
/// in depth-first order, revolute/continuous joints are one-DoF revolute
/// joints, prismatic joints one-DoF prismatic joints, fixed joints are merged
/// into their movable parent as fixed bodies (names kept), `floating` joints
/// become a `<child>_Translate` TranslationXYZ body followed by an EulerXYZ
/// body, and gravity is (0, 0, -9.81).
///
/// Beyond RBDL: rotated inertial frames (`<inertial><origin rpy>`) are rotated
/// into the link frame; `planar` joints become two prismatic joints in the
/// plane and a revolute joint about its normal; joint limits, velocity and
/// effort limits, damping, friction and mimic joints are reported in
/// URDFModelInfo without changing the model.
///
/// Errors: every function returns true on success and throws on failure:
/// Errors::RBDLInvalidFileError when the file cannot be read,
/// Errors::RBDLFileParseError for invalid contents (malformed XML, undefined
/// or duplicate links, loops, several roots, unknown joint types, negative
/// mass, inertia that is not positive definite, non-finite numbers; inertia
/// that violates the triangle inequality only with URDFReadOptions); the message names the file (or
/// `<string>`) and the offending link or joint. (RBDL 3.3 returns false or aborts in these cases.)
/// Errors::RBDLInvalidParameterError when the model is not empty (freshly
/// constructed) or a pointer is NULL; a failed read leaves the model empty.
/// Warnings (physically implausible values that are accepted) go to URDFModelInfo::warnings and to
/// the handler set with SetURDFWarningHandler (default: standard error), never to stdout.
/// `verbose` prints the bodies as they are added to standard output.
#ifndef RBDL_URDFREADER_H
#define RBDL_URDFREADER_H

#include <functional>
#include <map>
#include <string>
#include <vector>

#include <rbdl/rbdl_config.h>
#include <rbdl/Model.h>

namespace RigidBodyDynamics {
namespace Addons {

/// What the URDF says about one joint of the model (all units SI).
struct URDFJointInfo {
  std::string name;         ///< URDF joint name
  std::string type;         ///< URDF type: revolute, continuous, prismatic, fixed, floating, planar
  std::string parent_link;  ///< URDF parent link
  std::string child_link;   ///< URDF child link (the body's name)
  unsigned int body_id = 0;    ///< body the joint moves (a fixed-body id for fixed joints)
  unsigned int q_index = 0;    ///< first coordinate in q (meaningless for fixed joints)
  unsigned int dof_count = 0;  ///< degrees of freedom the joint added (0 for fixed joints)
  /// A `<limit>` element with position limits was given (revolute and prismatic joints).
  bool has_limits = false;
  /// Lower position limit (rad or m); -infinity for other joint types with a
  /// `<limit>` element, 0 without one.
  double lower = 0., upper = 0.;
  /// @var upper
  /// Upper position limit (rad or m); +infinity for other joint types with a
  /// `<limit>` element, 0 without one.
  double velocity_limit = 0.;  ///< rad/s or m/s
  double effort_limit = 0.;    ///< N m or N
  /// Damping from `<dynamics>` (N m s/rad or N s/m).
  double damping = 0., friction = 0.;
  /// @var friction
  /// Friction from `<dynamics>` (N m or N).
  bool is_mimic = false;    ///< q = multiplier * q(mimic_joint) + offset
  std::string mimic_joint;  ///< name of the joint this one mimics
  /// Multiplier of the mimic relation.
  double mimic_multiplier = 1., mimic_offset = 0.;
  /// @var mimic_offset
  /// Offset of the mimic relation (rad or m).
};

/// Position, velocity and effort limits of one coordinate.
struct JointLimits {
  std::string joint_name;  ///< URDF joint name
  /// Lower position limit (rad or m; -infinity for a continuous joint).
  double lower, upper, velocity, effort;
  /// @var upper
  /// Upper position limit (rad or m; +infinity for a continuous joint).
  /// @var velocity
  /// Velocity limit (rad/s or m/s).
  /// @var effort
  /// Effort limit (N m or N).
};

/// Extra information read from a URDF file.
struct URDFModelInfo {
  std::string robot_name;             ///< name attribute of `<robot>`
  std::vector<URDFJointInfo> joints;  ///< in the order the bodies were added
  /// Keyed by q index, for the one-DoF joints with a `<limit>` element.
  std::map<unsigned int, JointLimits> limits;
  std::vector<std::string> warnings;  ///< every warning of the read, in order
};

/// How strict the reader is where published models are known to be wrong.
struct URDFReadOptions {
  /// Principal moments of inertia that violate the triangle inequality
  /// (physically impossible, but present in published models such as
  /// ANYmal C's camera links, and accepted by RBDL) are a warning by default
  /// and an RBDLFileParseError when this is true.
  bool reject_triangle_inequality = false;
};

/// Receives every warning of the reader (default: prints to standard error).
RBDL_ADDON_DLLAPI void SetURDFWarningHandler(std::function<void(const std::string&)> handler);

// ------------------------------------------------------------- RBDL 3.3

/// Reads a URDF file into the empty `model`; floating_base attaches the root
/// link with JointTypeFloatingBase instead of a fixed joint. Returns true or throws.
RBDL_ADDON_DLLAPI bool URDFReadFromFile(const char* filename, Model* model, bool floating_base,
                                        bool verbose = false);
/// As URDFReadFromFile, from the URDF text model_xml_string.
RBDL_ADDON_DLLAPI bool URDFReadFromString(const char* model_xml_string, Model* model,
                                          bool floating_base, bool verbose = false);
/// Only the chains from root_link to each of tip_links (the whole subtree of
/// root_link when tip_links is empty); root_link becomes the model's root.
RBDL_ADDON_DLLAPI bool PartialURDFReadFromFile(const char* filename, Model* model,
                                               const std::string& root_link,
                                               const std::vector<std::string>& tip_links,
                                               bool floating_base, bool verbose = false);
/// As PartialURDFReadFromFile, from the URDF text model_xml_string.
RBDL_ADDON_DLLAPI bool PartialURDFReadFromString(const char* model_xml_string, Model* model,
                                                 const std::string& root_link,
                                                 const std::vector<std::string>& tip_links,
                                                 bool floating_base, bool verbose = false);

// --------------------------------------------------- with the model info

/// Sinew: URDFReadFromFile that also fills `info` (when not NULL) with the
/// joints, limits and warnings, under the given options.
RBDL_ADDON_DLLAPI bool URDFReadFromFile(const char* filename, Model* model, bool floating_base,
                                        bool verbose, URDFModelInfo* info,
                                        const URDFReadOptions& options = URDFReadOptions());
/// Sinew: URDFReadFromString that also fills `info` (when not NULL).
RBDL_ADDON_DLLAPI bool URDFReadFromString(const char* model_xml_string, Model* model,
                                          bool floating_base, bool verbose, URDFModelInfo* info,
                                          const URDFReadOptions& options = URDFReadOptions());
/// Sinew: PartialURDFReadFromString that also fills `info` (when not NULL).
RBDL_ADDON_DLLAPI bool PartialURDFReadFromString(const char* model_xml_string, Model* model,
                                                 const std::string& root_link,
                                                 const std::vector<std::string>& tip_links,
                                                 bool floating_base, bool verbose,
                                                 URDFModelInfo* info);

}  // namespace Addons
}  // namespace RigidBodyDynamics

#endif
