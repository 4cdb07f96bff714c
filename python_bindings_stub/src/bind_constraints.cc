// ConstraintSet (contacts and loops) and the constrained solvers.
#include "bindings.h"

#include <limits>
#include <memory>
#include <sstream>

namespace sinew_python {

using rbd::ConstraintSet;
using rbd::Model;
using rmath::MatrixNd;
using rmath::SpatialTransform;
using rmath::SpatialVector;
using rmath::VectorNd;

namespace {

constexpr unsigned int kNoUserId = std::numeric_limits<unsigned int>::max();

/// The group-level methods of ConstraintSet do not check the state sizes in
/// C++ (RBDL's contract is a state matching the bound model); Python callers
/// get an error instead.
void checkState(const char* function, const Model& model, const VectorNd& q, const VectorNd* qdot) {
  const auto check = [function](const char* name, const VectorNd& v, unsigned int size,
                                const char* size_name) {
    if (v.size() == static_cast<Eigen::Index>(size)) return;
    std::ostringstream msg;
    msg << function << ": argument " << name << " has shape (" << v.size() << ",), expected ("
        << size << ",) (" << size_name << ")";
    throw rbd::Errors::RBDLSizeMismatchError(msg.str());
  };
  check("q", q, model.q_size, "model.q_size");
  if (qdot) check("qdot", *qdot, model.qdot_size, "model.qdot_size");
}

const char* optionalName(const py::object& name, std::string& storage) {
  if (name.is_none()) return nullptr;
  storage = name.cast<std::string>();
  return storage.c_str();
}

/// A group-sized vector result: written into `out` when given, returned in any case.
py::object groupVectorResult(const ArrayOut& out, const VectorNd& value, const char* fn,
                             const char* name) {
  if (out.isNone()) return toArray1(value);
  VectorOut target(out, {fn, name}, value.size(), "the group's size");
  target.value = value;
  target.store();
  return out.object;
}

py::tuple forcesResult(const std::vector<unsigned int>& ids,
                       const std::vector<SpatialTransform>& frames,
                       const std::vector<SpatialVector>& forces) {
  return py::make_tuple(py::cast(ids), py::cast(frames), toArrayRows(forces, 6));
}

void bindConstraintSet(py::module_& m) {
  py::enum_<rbd::ConstraintType> type(m, "ConstraintType", "Kinds of constraint groups.");
  const std::pair<const char*, rbd::ConstraintType> types[] = {
      {"ConstraintTypeContact", rbd::ConstraintTypeContact},
      {"ConstraintTypeLoop", rbd::ConstraintTypeLoop},
      {"ConstraintTypeCustom", rbd::ConstraintTypeCustom},
      {"ConstraintTypeLast", rbd::ConstraintTypeLast}};
  for (const auto& entry : types)
    type.value(entry.first, entry.second);
  type.export_values();

  py::class_<ConstraintSet> cs(
      m, "ConstraintSet",
      "Contact and loop constraints with the solvers' workspace. Sign convention: H qdd = tau - "
      "C + G^T lambda, G qdd = gamma; `force` holds lambda after every solver. Call Bind(model) "
      "after the last Add* and before use.");
  cs.def(py::init<>())
      .def(
          "AddContactConstraint",
          [](ConstraintSet& self, unsigned int body_id, const ArrayIn& point, const ArrayIn& normal,
             const py::object& name, unsigned int user_id) {
            const char* fn = "AddContactConstraint";
            std::string storage;
            return self.AddContactConstraint(body_id, vector3In(point, {fn, "body_point"}),
                                             vector3In(normal, {fn, "world_normal"}),
                                             optionalName(name, storage), user_id);
          },
          py::arg("body_id"), py::arg("body_point"), py::arg("world_normal"),
          py::arg("constraint_name") = py::none(), py::arg("user_defined_id") = kNoUserId,
          "body_point (m, body coordinates) does not accelerate along the unit world_normal (base "
          "coordinates). Consecutive contacts on the same body, point and user id form one "
          "group. Returns the new row.")
      .def(
          "AddLoopConstraint",
          [](ConstraintSet& self, unsigned int pred, unsigned int succ, const SpatialTransform& Xp,
             const SpatialTransform& Xs, const ArrayIn& axis, bool baumgarte, double t_stab,
             const py::object& name, unsigned int user_id) {
            std::string storage;
            return self.AddLoopConstraint(pred, succ, Xp, Xs,
                                          vector6In(axis, {"AddLoopConstraint", "axis"}), baumgarte,
                                          t_stab, optionalName(name, storage), user_id);
          },
          py::arg("id_predecessor"), py::arg("id_successor"), py::arg("X_predecessor"),
          py::arg("X_successor"), py::arg("axis"), py::arg("baumgarte_enabled") = false,
          py::arg("stabilization_time_constant") = 0.1, py::arg("constraint_name") = py::none(),
          py::arg("user_defined_id") = kNoUserId,
          "Loop-closure row along a spatial axis in predecessor-frame coordinates. Frames: X.r is "
          "the frame origin in body coordinates, X.E rotates frame into body coordinates. "
          "Baumgarte time constant in s. Returns the new row.")
      .def("Copy", &ConstraintSet::Copy,
           "A copy sharing the constraint objects (bind it again); neither set accepts Add* "
           "calls afterwards.")
      .def("SetSolver", &ConstraintSet::SetSolver, py::arg("solver"))
      .def("Bind", &ConstraintSet::Bind, py::arg("model"),
           "Sizes the workspace for the model and checks every constraint's bodies.")
      .def("SetActuationMap", &ConstraintSet::SetActuationMap, py::arg("model"),
           py::arg("actuated_dof"),
           "Which degrees of freedom are actuated (list of qdot_size booleans), for "
           "InverseDynamicsConstraintsRelaxed.")
      .def("size", &ConstraintSet::size, "Number of rows.")
      .def("__len__", &ConstraintSet::size)
      .def("clear", &ConstraintSet::clear, "Zeroes the results and the workspace.")
      .def(
          "getGroupIndexByName",
          [](ConstraintSet& self, const std::string& name) {
            return self.getGroupIndexByName(name.c_str());
          },
          py::arg("name"))
      .def("getGroupIndexById", &ConstraintSet::getGroupIndexById, py::arg("user_defined_id"))
      .def("getGroupIndexByAssignedId", &ConstraintSet::getGroupIndexByAssignedId,
           py::arg("assigned_id"))
      .def("getGroupIndexMax", &ConstraintSet::getGroupIndexMax)
      .def(
          "getGroupName",
          [](ConstraintSet& self, unsigned int group) {
            return std::string(self.getGroupName(group));
          },
          py::arg("group_index"))
      .def("getGroupSize", &ConstraintSet::getGroupSize, py::arg("group_index"))
      .def(
          "getGroupType",
          [](ConstraintSet& self, unsigned int group) {
            return static_cast<rbd::ConstraintType>(self.getGroupType(group));
          },
          py::arg("group_index"))
      .def("getGroupId", &ConstraintSet::getGroupId, py::arg("group_index"))
      .def("getGroupAssignedId", &ConstraintSet::getGroupAssignedId, py::arg("group_index"))
      .def(
          "calcForces",
          [](ConstraintSet& self, unsigned int group, Model& model, const ArrayIn& q,
             const ArrayIn& qdot, bool root_frame, bool update) {
            const char* fn = "ConstraintSet.calcForces";
            const VectorNd q_value = vectorIn(q, {fn, "q"}),
                           qdot_value = vectorIn(qdot, {fn, "qdot"});
            checkState(fn, model, q_value, &qdot_value);
            std::vector<unsigned int> ids;
            std::vector<SpatialTransform> frames;
            std::vector<SpatialVector> forces;
            self.calcForces(group, model, q_value, qdot_value, ids, frames, forces, root_frame,
                            update);
            return forcesResult(ids, frames, forces);
          },
          py::arg("group_index"), py::arg("model"), py::arg("q"), py::arg("qdot"),
          py::arg("resolve_all_in_root_frame") = false, py::arg("update_kinematics") = false,
          "(body_ids, frames, forces k x 6) of a group from the last solve: spatial forces at "
          "the constraint frames, body coordinates (base coordinates with "
          "resolve_all_in_root_frame). Contacts: the body, then the ground; loops: predecessor, "
          "then successor.")
      .def(
          "calcImpulses",
          [](ConstraintSet& self, unsigned int group, Model& model, const ArrayIn& q,
             const ArrayIn& qdot, bool root_frame, bool update) {
            const char* fn = "ConstraintSet.calcImpulses";
            const VectorNd q_value = vectorIn(q, {fn, "q"}),
                           qdot_value = vectorIn(qdot, {fn, "qdot"});
            checkState(fn, model, q_value, &qdot_value);
            std::vector<unsigned int> ids;
            std::vector<SpatialTransform> frames;
            std::vector<SpatialVector> impulses;
            self.calcImpulses(group, model, q_value, qdot_value, ids, frames, impulses, root_frame,
                              update);
            return forcesResult(ids, frames, impulses);
          },
          py::arg("group_index"), py::arg("model"), py::arg("q"), py::arg("qdot"),
          py::arg("resolve_all_in_root_frame") = false, py::arg("update_kinematics") = false,
          "As calcForces, for the impulses of the last impulse computation (N s).")
      .def(
          "calcPositionError",
          [](ConstraintSet& self, unsigned int group, Model& model, const ArrayIn& q,
             const ArrayOut& out, bool update) {
            const char* fn = "ConstraintSet.calcPositionError";
            const VectorNd q_value = vectorIn(q, {fn, "q"});
            checkState(fn, model, q_value, nullptr);
            VectorNd value;
            self.calcPositionError(group, model, q_value, value, update);
            return groupVectorResult(out, value, fn, "position_error");
          },
          py::arg("group_index"), py::arg("model"), py::arg("q"),
          py::arg("position_error") = py::none(), py::arg("update_kinematics") = false,
          "Position errors of a group (m or rad); written into position_error when given.")
      .def(
          "calcVelocityError",
          [](ConstraintSet& self, unsigned int group, Model& model, const ArrayIn& q,
             const ArrayIn& qdot, const ArrayOut& out, bool update) {
            const char* fn = "ConstraintSet.calcVelocityError";
            const VectorNd q_value = vectorIn(q, {fn, "q"}),
                           qdot_value = vectorIn(qdot, {fn, "qdot"});
            checkState(fn, model, q_value, &qdot_value);
            VectorNd value;
            self.calcVelocityError(group, model, q_value, qdot_value, value, update);
            return groupVectorResult(out, value, fn, "velocity_error");
          },
          py::arg("group_index"), py::arg("model"), py::arg("q"), py::arg("qdot"),
          py::arg("velocity_error") = py::none(), py::arg("update_kinematics") = false,
          "Velocity errors of a group; written into velocity_error when given.")
      .def(
          "calcBaumgarteStabilizationForces",
          [](ConstraintSet& self, unsigned int group, Model& model, const ArrayIn& pos,
             const ArrayIn& vel, const ArrayOut& out) {
            const char* fn = "ConstraintSet.calcBaumgarteStabilizationForces";
            VectorNd value;
            self.calcBaumgarteStabilizationForces(group, model,
                                                  vectorIn(pos, {fn, "position_error"}),
                                                  vectorIn(vel, {fn, "velocity_error"}), value);
            return groupVectorResult(out, value, fn, "baumgarte_forces");
          },
          py::arg("group_index"), py::arg("model"), py::arg("position_error"),
          py::arg("velocity_error"), py::arg("baumgarte_forces") = py::none(),
          "-2 alpha errVel - beta^2 errPos of a group; written into baumgarte_forces when given.")
      .def("isBaumgarteStabilizationEnabled", &ConstraintSet::isBaumgarteStabilizationEnabled,
           py::arg("group_index"))
      .def("enableBaumgarteStabilization", &ConstraintSet::enableBaumgarteStabilization,
           py::arg("group_index"))
      .def("disableBaumgarteStabilization", &ConstraintSet::disableBaumgarteStabilization,
           py::arg("group_index"))
      .def(
          "getBaumgarteStabilizationCoefficients",
          [](ConstraintSet& self, unsigned int group, const ArrayOut& out) {
            rmath::Vector2d value;
            self.getBaumgarteStabilizationCoefficients(group, value);
            return groupVectorResult(
                out, value, "ConstraintSet.getBaumgarteStabilizationCoefficients", "coefficients");
          },
          py::arg("group_index"), py::arg("coefficients") = py::none(),
          "(alpha, beta) in 1/s; written into coefficients when given.")
      .def("setBaumgarteTimeConstant", &ConstraintSet::setBaumgarteTimeConstant,
           py::arg("group_index"), py::arg("time_constant"),
           "alpha = beta = 1 / time_constant (s).")
      .def_readwrite("linear_solver", &ConstraintSet::linear_solver)
      .def_readonly("bound", &ConstraintSet::bound)
      .def_property_readonly(
          "constraintType", [](const ConstraintSet& s) { return s.constraintType; },
          "Type of each row.")
      .def_property_readonly(
          "name", [](const ConstraintSet& s) { return s.name; }, "Name of each row.")
      .def_property_readonly(
          "force", [](const ConstraintSet& s) { return toArray1(s.force); },
          "Lagrange multipliers lambda of the last solve (N or N m), a copy.")
      .def_property_readonly(
          "impulse", [](const ConstraintSet& s) { return toArray1(s.impulse); },
          "Impulses Lambda of the last impulse computation (N s): H qd+ = H qd- - G^T Lambda.")
      .def_property(
          "v_plus", [](const ConstraintSet& s) { return toArray1(s.v_plus); },
          [](ConstraintSet& s, const ArrayIn& value) {
            const VectorNd v = vectorIn(value, {"ConstraintSet.v_plus", "value"});
            if (v.size() != s.v_plus.size()) {
              std::ostringstream msg;
              msg << "ConstraintSet.v_plus: value has shape (" << v.size() << ",), expected ("
                  << s.v_plus.size() << ",) (cs.size())";
              throw rbd::Errors::RBDLSizeMismatchError(msg.str());
            }
            s.v_plus = v;
          },
          "Desired post-impact constraint velocities (default 0).")
      .def_property_readonly(
          "err", [](const ConstraintSet& s) { return toArray1(s.err); }, "Position errors.")
      .def_property_readonly(
          "errd", [](const ConstraintSet& s) { return toArray1(s.errd); }, "Velocity errors.")
      .def_property_readonly(
          "gamma", [](const ConstraintSet& s) { return toArray1(s.gamma); }, "G qdd = gamma.")
      .def_property_readonly(
          "G", [](const ConstraintSet& s) { return toArray2(s.G); }, "Constraint Jacobian.")
      .def_property_readonly(
          "H", [](const ConstraintSet& s) { return toArray2(s.H); },
          "Joint-space inertia matrix of the last solve (RangeSpaceSparse leaves its factor L).")
      .def_property_readonly(
          "C", [](const ConstraintSet& s) { return toArray1(s.C); }, "Bias forces.")
      .def("__repr__", [](const ConstraintSet& s) {
        return "sinew.ConstraintSet(rows=" + std::to_string(s.size()) +
               ", groups=" + std::to_string(s.constraints.size()) +
               (s.bound ? ", bound)" : ", not bound)");
      });
}

// ------------------------------------------------------- system functions

void bindSystemFunctions(py::module_& m) {
  m.def(
      "CalcConstraintsPositionError",
      [](Model& model, const ArrayIn& q, ConstraintSet& cs, const ArrayOut& err, bool update) {
        const char* fn = "CalcConstraintsPositionError";
        VectorOut out(err, {fn, "err"}, static_cast<Eigen::Index>(cs.size()), "cs.size()");
        rbd::CalcConstraintsPositionError(model, vectorIn(q, {fn, "q"}), cs, out.value, update);
        out.store();
      },
      py::arg("model"), py::arg("q"), py::arg("cs"), py::arg("err"),
      py::arg("update_kinematics") = true, "Position errors of every row, written into err.");
  m.def(
      "calc_constraints_position_error",
      [](Model& model, const ArrayIn& q, ConstraintSet& cs, bool update) {
        VectorNd err(cs.size());
        rbd::CalcConstraintsPositionError(
            model, vectorIn(q, {"calc_constraints_position_error", "q"}), cs, err, update);
        return toArray1(err);
      },
      py::arg("model"), py::arg("q"), py::arg("cs"), py::arg("update_kinematics") = true,
      "Returns the position errors of every row.");
  m.def(
      "CalcConstraintsJacobian",
      [](Model& model, const ArrayIn& q, ConstraintSet& cs, const ArrayOut& G, bool update) {
        const char* fn = "CalcConstraintsJacobian";
        MatrixOut out(G, {fn, "G"}, static_cast<Eigen::Index>(cs.size()), model.qdot_size,
                      "cs.size() x model.qdot_size");
        rbd::CalcConstraintsJacobian(model, vectorIn(q, {fn, "q"}), cs, out.value, update);
        out.store();
      },
      py::arg("model"), py::arg("q"), py::arg("cs"), py::arg("G"),
      py::arg("update_kinematics") = true,
      "Constraint Jacobian G (rows x qdot_size), written into G.");
  m.def(
      "calc_constraints_jacobian",
      [](Model& model, const ArrayIn& q, ConstraintSet& cs, bool update) {
        MatrixNd G = MatrixNd::Zero(cs.size(), model.qdot_size);
        rbd::CalcConstraintsJacobian(model, vectorIn(q, {"calc_constraints_jacobian", "q"}), cs, G,
                                     update);
        return toArray2(G);
      },
      py::arg("model"), py::arg("q"), py::arg("cs"), py::arg("update_kinematics") = true,
      "Returns the constraint Jacobian G (rows x qdot_size).");
  m.def(
      "CalcConstraintsVelocityError",
      [](Model& model, const ArrayIn& q, const ArrayIn& qdot, ConstraintSet& cs,
         const ArrayOut& err, bool update) {
        const char* fn = "CalcConstraintsVelocityError";
        VectorOut out(err, {fn, "err"}, static_cast<Eigen::Index>(cs.size()), "cs.size()");
        rbd::CalcConstraintsVelocityError(model, vectorIn(q, {fn, "q"}),
                                          vectorIn(qdot, {fn, "qdot"}), cs, out.value, update);
        out.store();
      },
      py::arg("model"), py::arg("q"), py::arg("qdot"), py::arg("cs"), py::arg("err"),
      py::arg("update_kinematics") = true, "Velocity errors of every row, written into err.");
  m.def(
      "calc_constraints_velocity_error",
      [](Model& model, const ArrayIn& q, const ArrayIn& qdot, ConstraintSet& cs, bool update) {
        const char* fn = "calc_constraints_velocity_error";
        VectorNd err(cs.size());
        rbd::CalcConstraintsVelocityError(model, vectorIn(q, {fn, "q"}),
                                          vectorIn(qdot, {fn, "qdot"}), cs, err, update);
        return toArray1(err);
      },
      py::arg("model"), py::arg("q"), py::arg("qdot"), py::arg("cs"),
      py::arg("update_kinematics") = true, "Returns the velocity errors of every row.");
  for (const char* name : {"CalcConstrainedSystemVariables", "calc_constrained_system_variables"})
    m.def(
        name,
        [name](Model& model, const ArrayIn& q, const ArrayIn& qdot, const ArrayIn& tau,
               ConstraintSet& cs, bool update, const ArrayIn& f_ext) {
          ExternalForces f = externalForcesIn(f_ext, {name, "f_ext"});
          rbd::CalcConstrainedSystemVariables(
              model, vectorIn(q, {name, "q"}), vectorIn(qdot, {name, "qdot"}),
              vectorIn(tau, {name, "tau"}), cs, update, f.pointer());
        },
        py::arg("model"), py::arg("q"), py::arg("qdot"), py::arg("tau"), py::arg("cs"),
        py::arg("update_kinematics") = true, py::arg("f_ext") = py::none(),
        "Fills cs.H, cs.C, cs.G, cs.gamma (with Baumgarte terms), cs.err and cs.errd.");
  m.def(
      "CalcAssemblyQ",
      [](Model& model, const ArrayIn& q_init, ConstraintSet& cs, const ArrayOut& q_out,
         const ArrayIn& weights, double tolerance, unsigned int max_iter) {
        const char* fn = "CalcAssemblyQ";
        VectorOut out(q_out, {fn, "q"}, model.q_size, "model.q_size");
        const bool converged =
            rbd::CalcAssemblyQ(model, vectorIn(q_init, {fn, "q_init"}), cs, out.value,
                               vectorIn(weights, {fn, "weights"}), tolerance, max_iter);
        out.store();
        return converged;
      },
      py::arg("model"), py::arg("q_init"), py::arg("cs"), py::arg("q"), py::arg("weights"),
      py::arg("tolerance") = 1e-12, py::arg("max_iter") = 100,
      "Newton projection of q_init onto the position constraints (weights: one per DoF), written "
      "into q; returns False when it does not converge.");
  m.def(
      "calc_assembly_q",
      [](Model& model, const ArrayIn& q_init, ConstraintSet& cs, const ArrayIn& weights,
         double tolerance, unsigned int max_iter) {
        const char* fn = "calc_assembly_q";
        VectorNd q(model.q_size);
        const bool converged =
            rbd::CalcAssemblyQ(model, vectorIn(q_init, {fn, "q_init"}), cs, q,
                               vectorIn(weights, {fn, "weights"}), tolerance, max_iter);
        return py::make_tuple(toArray1(q), converged);
      },
      py::arg("model"), py::arg("q_init"), py::arg("cs"), py::arg("weights"),
      py::arg("tolerance") = 1e-12, py::arg("max_iter") = 100, "Returns (q, converged).");
  m.def(
      "CalcAssemblyQDot",
      [](Model& model, const ArrayIn& q, const ArrayIn& qdot_init, ConstraintSet& cs,
         const ArrayOut& qdot_out, const ArrayIn& weights) {
        const char* fn = "CalcAssemblyQDot";
        VectorOut out(qdot_out, {fn, "qdot"}, model.qdot_size, "model.qdot_size");
        rbd::CalcAssemblyQDot(model, vectorIn(q, {fn, "q"}), vectorIn(qdot_init, {fn, "qdot_init"}),
                              cs, out.value, vectorIn(weights, {fn, "weights"}));
        out.store();
      },
      py::arg("model"), py::arg("q"), py::arg("qdot_init"), py::arg("cs"), py::arg("qdot"),
      py::arg("weights"),
      "The velocity closest to qdot_init (weighted) with G qdot = 0, written into qdot.");
  m.def(
      "calc_assembly_qdot",
      [](Model& model, const ArrayIn& q, const ArrayIn& qdot_init, ConstraintSet& cs,
         const ArrayIn& weights) {
        const char* fn = "calc_assembly_qdot";
        VectorNd qdot(model.qdot_size);
        rbd::CalcAssemblyQDot(model, vectorIn(q, {fn, "q"}), vectorIn(qdot_init, {fn, "qdot_init"}),
                              cs, qdot, vectorIn(weights, {fn, "weights"}));
        return toArray1(qdot);
      },
      py::arg("model"), py::arg("q"), py::arg("qdot_init"), py::arg("cs"), py::arg("weights"),
      "Returns the velocity closest to qdot_init with G qdot = 0.");
}

// ------------------------------------------------------- constrained solvers

using ForwardSolver = void (*)(Model&, const VectorNd&, const VectorNd&, const VectorNd&,
                               ConstraintSet&, VectorNd&, bool, std::vector<SpatialVector>*);

void bindSolvers(py::module_& m) {
  struct Solver {
    const char* rbdl_name;
    const char* python_name;
    ForwardSolver function;
    const char* doc;
  };
  static const Solver solvers[] = {
      {"ForwardDynamicsConstraintsDirect", "forward_dynamics_constraints_direct",
       &rbd::ForwardDynamicsConstraintsDirect, "Dense KKT solve with cs.linear_solver."},
      {"ForwardDynamicsConstraintsRangeSpaceSparse",
       "forward_dynamics_constraints_range_space_sparse",
       &rbd::ForwardDynamicsConstraintsRangeSpaceSparse,
       "Range-space method with the sparse L^T L factorisation of H."},
      {"ForwardDynamicsConstraintsNullSpace", "forward_dynamics_constraints_null_space",
       &rbd::ForwardDynamicsConstraintsNullSpace, "Null-space method (QR of G^T)."},
  };
  for (const Solver& s : solvers) {
    m.def(
        s.rbdl_name,
        [s](Model& model, const ArrayIn& q, const ArrayIn& qdot, const ArrayIn& tau,
            ConstraintSet& cs, const ArrayOut& qddot, bool update, const ArrayIn& f_ext) {
          VectorOut out(qddot, {s.rbdl_name, "qddot"}, model.qdot_size, "model.qdot_size");
          ExternalForces f = externalForcesIn(f_ext, {s.rbdl_name, "f_ext"});
          s.function(model, vectorIn(q, {s.rbdl_name, "q"}), vectorIn(qdot, {s.rbdl_name, "qdot"}),
                     vectorIn(tau, {s.rbdl_name, "tau"}), cs, out.value, update, f.pointer());
          out.store();
        },
        py::arg("model"), py::arg("q"), py::arg("qdot"), py::arg("tau"), py::arg("cs"),
        py::arg("qddot"), py::arg("update_kinematics") = true, py::arg("f_ext") = py::none(),
        (std::string(s.doc) + " Writes qddot; cs.force holds lambda.").c_str());
    m.def(
        s.python_name,
        [s](Model& model, const ArrayIn& q, const ArrayIn& qdot, const ArrayIn& tau,
            ConstraintSet& cs, bool update, const ArrayIn& f_ext) {
          VectorNd qddot(model.qdot_size);
          ExternalForces f = externalForcesIn(f_ext, {s.python_name, "f_ext"});
          s.function(model, vectorIn(q, {s.python_name, "q"}),
                     vectorIn(qdot, {s.python_name, "qdot"}), vectorIn(tau, {s.python_name, "tau"}),
                     cs, qddot, update, f.pointer());
          return toArray1(qddot);
        },
        py::arg("model"), py::arg("q"), py::arg("qdot"), py::arg("tau"), py::arg("cs"),
        py::arg("update_kinematics") = true, py::arg("f_ext") = py::none(),
        (std::string(s.doc) + " Returns qddot; cs.force holds lambda.").c_str());
  }
  m.def(
      "ForwardDynamicsContactsKokkevis",
      [](Model& model, const ArrayIn& q, const ArrayIn& qdot, const ArrayIn& tau, ConstraintSet& cs,
         const ArrayOut& qddot) {
        const char* fn = "ForwardDynamicsContactsKokkevis";
        VectorOut out(qddot, {fn, "qddot"}, model.qdot_size, "model.qdot_size");
        rbd::ForwardDynamicsContactsKokkevis(model, vectorIn(q, {fn, "q"}),
                                             vectorIn(qdot, {fn, "qdot"}),
                                             vectorIn(tau, {fn, "tau"}), cs, out.value);
        out.store();
      },
      py::arg("model"), py::arg("q"), py::arg("qdot"), py::arg("tau"), py::arg("cs"),
      py::arg("qddot"),
      "Kokkevis' method on the articulated-body algorithm (contact constraints only); writes "
      "qddot.");
  m.def(
      "forward_dynamics_contacts_kokkevis",
      [](Model& model, const ArrayIn& q, const ArrayIn& qdot, const ArrayIn& tau,
         ConstraintSet& cs) {
        const char* fn = "forward_dynamics_contacts_kokkevis";
        VectorNd qddot(model.qdot_size);
        rbd::ForwardDynamicsContactsKokkevis(model, vectorIn(q, {fn, "q"}),
                                             vectorIn(qdot, {fn, "qdot"}),
                                             vectorIn(tau, {fn, "tau"}), cs, qddot);
        return toArray1(qddot);
      },
      py::arg("model"), py::arg("q"), py::arg("qdot"), py::arg("tau"), py::arg("cs"),
      "Kokkevis' method (contacts only); returns qddot.");

  using InverseSolver =
      void (*)(Model&, const VectorNd&, const VectorNd&, const VectorNd&, ConstraintSet&, VectorNd&,
               VectorNd&, bool, std::vector<SpatialVector>*);
  struct Inverse {
    const char* rbdl_name;
    const char* python_name;
    InverseSolver function;
    const char* doc;
  };
  static const Inverse inverses[] = {
      {"InverseDynamicsConstraints", "inverse_dynamics_constraints",
       &rbd::InverseDynamicsConstraints,
       "Torques that produce qddot_desired (fully actuated systems)."},
      {"InverseDynamicsConstraintsRelaxed", "inverse_dynamics_constraints_relaxed",
       &rbd::InverseDynamicsConstraintsRelaxed,
       "Torques whose accelerations are closest to qddot_controls on the actuated DoFs "
       "(under-actuated systems; set the actuation map first)."},
  };
  for (const Inverse& s : inverses) {
    m.def(
        s.rbdl_name,
        [s](Model& model, const ArrayIn& q, const ArrayIn& qdot, const ArrayIn& qddot_desired,
            ConstraintSet& cs, const ArrayOut& qddot, const ArrayOut& tau, bool update,
            const ArrayIn& f_ext) {
          VectorOut qddot_out(qddot, {s.rbdl_name, "qddot"}, model.qdot_size, "model.qdot_size");
          VectorOut tau_out(tau, {s.rbdl_name, "tau"}, model.qdot_size, "model.qdot_size");
          ExternalForces f = externalForcesIn(f_ext, {s.rbdl_name, "f_ext"});
          s.function(model, vectorIn(q, {s.rbdl_name, "q"}), vectorIn(qdot, {s.rbdl_name, "qdot"}),
                     vectorIn(qddot_desired, {s.rbdl_name, "qddot_desired"}), cs, qddot_out.value,
                     tau_out.value, update, f.pointer());
          qddot_out.store();
          tau_out.store();
        },
        py::arg("model"), py::arg("q"), py::arg("qdot"), py::arg("qddot_desired"), py::arg("cs"),
        py::arg("qddot"), py::arg("tau"), py::arg("update_kinematics") = true,
        py::arg("f_ext") = py::none(),
        (std::string(s.doc) + " Writes qddot and tau (N m or N).").c_str());
    m.def(
        s.python_name,
        [s](Model& model, const ArrayIn& q, const ArrayIn& qdot, const ArrayIn& qddot_desired,
            ConstraintSet& cs, bool update, const ArrayIn& f_ext) {
          VectorNd qddot(model.qdot_size), tau(model.qdot_size);
          ExternalForces f = externalForcesIn(f_ext, {s.python_name, "f_ext"});
          s.function(model, vectorIn(q, {s.python_name, "q"}),
                     vectorIn(qdot, {s.python_name, "qdot"}),
                     vectorIn(qddot_desired, {s.python_name, "qddot_desired"}), cs, qddot, tau,
                     update, f.pointer());
          return py::make_tuple(toArray1(qddot), toArray1(tau));
        },
        py::arg("model"), py::arg("q"), py::arg("qdot"), py::arg("qddot_desired"), py::arg("cs"),
        py::arg("update_kinematics") = true, py::arg("f_ext") = py::none(),
        (std::string(s.doc) + " Returns (qddot, tau).").c_str());
  }
  for (const char* name :
       {"isConstrainedSystemFullyActuated", "is_constrained_system_fully_actuated"})
    m.def(
        name,
        [name](Model& model, const ArrayIn& q, const ArrayIn& qdot, ConstraintSet& cs, bool update,
               const ArrayIn& f_ext) {
          ExternalForces f = externalForcesIn(f_ext, {name, "f_ext"});
          return rbd::isConstrainedSystemFullyActuated(model, vectorIn(q, {name, "q"}),
                                                       vectorIn(qdot, {name, "qdot"}), cs, update,
                                                       f.pointer());
        },
        py::arg("model"), py::arg("q"), py::arg("qdot"), py::arg("cs"),
        py::arg("update_kinematics") = true, py::arg("f_ext") = py::none(),
        "True when every unactuated DoF is determined by the constraints (G P^T full rank).");

  using ImpulseSolver =
      void (*)(Model&, const VectorNd&, const VectorNd&, ConstraintSet&, VectorNd&);
  struct Impulse {
    const char* rbdl_name;
    const char* python_name;
    ImpulseSolver function;
  };
  static const Impulse impulses[] = {
      {"ComputeConstraintImpulsesDirect", "compute_constraint_impulses_direct",
       &rbd::ComputeConstraintImpulsesDirect},
      {"ComputeConstraintImpulsesRangeSpaceSparse",
       "compute_constraint_impulses_range_space_sparse",
       &rbd::ComputeConstraintImpulsesRangeSpaceSparse},
      {"ComputeConstraintImpulsesNullSpace", "compute_constraint_impulses_null_space",
       &rbd::ComputeConstraintImpulsesNullSpace},
  };
  for (const Impulse& s : impulses) {
    m.def(
        s.rbdl_name,
        [s](Model& model, const ArrayIn& q, const ArrayIn& qdot_minus, ConstraintSet& cs,
            const ArrayOut& qdot_plus) {
          VectorOut out(qdot_plus, {s.rbdl_name, "qdot_plus"}, model.qdot_size, "model.qdot_size");
          s.function(model, vectorIn(q, {s.rbdl_name, "q"}),
                     vectorIn(qdot_minus, {s.rbdl_name, "qdot_minus"}), cs, out.value);
          out.store();
        },
        py::arg("model"), py::arg("q"), py::arg("qdot_minus"), py::arg("cs"), py::arg("qdot_plus"),
        "Post-impact velocities with [H G^T; G 0] [qd+; Lambda] = [H qd-; cs.v_plus], written "
        "into qdot_plus; cs.impulse holds Lambda (N s).");
    m.def(
        s.python_name,
        [s](Model& model, const ArrayIn& q, const ArrayIn& qdot_minus, ConstraintSet& cs) {
          VectorNd qdot_plus(model.qdot_size);
          s.function(model, vectorIn(q, {s.python_name, "q"}),
                     vectorIn(qdot_minus, {s.python_name, "qdot_minus"}), cs, qdot_plus);
          return toArray1(qdot_plus);
        },
        py::arg("model"), py::arg("q"), py::arg("qdot_minus"), py::arg("cs"),
        "Returns the post-impact velocities; cs.impulse holds Lambda (N s).");
  }

  // The linear-algebra kernels of the solvers, on given H, G, c = tau - C and gamma.
  // Eigen does not check these shapes in Release builds, so the module does.
  const auto check_system = [](const char* fn, const MatrixNd& H, const MatrixNd& G,
                               const VectorNd& c, const VectorNd& gamma) {
    const Eigen::Index n = H.rows(), nc = G.rows();
    std::ostringstream msg;
    if (H.cols() != n)
      msg << fn << ": argument H has shape (" << H.rows() << ", " << H.cols()
          << "), expected a square matrix";
    else if (G.cols() != n)
      msg << fn << ": argument G has shape (" << G.rows() << ", " << G.cols() << "), expected ("
          << nc << ", " << n << ") (H.shape[0] columns)";
    else if (c.size() != n)
      msg << fn << ": argument c has shape (" << c.size() << ",), expected (" << n << ",)";
    else if (gamma.size() != nc)
      msg << fn << ": argument gamma has shape (" << gamma.size() << ",), expected (" << nc
          << ",) (G.shape[0])";
    else
      return;
    throw rbd::Errors::RBDLSizeMismatchError(msg.str());
  };
  m.def(
      "solve_constrained_system_direct",
      [check_system](const ArrayIn& H, const ArrayIn& G, const ArrayIn& c, const ArrayIn& gamma,
                     rmath::LinearSolver solver) {
        const char* fn = "solve_constrained_system_direct";
        MatrixNd h = matrixIn(H, {fn, "H"}), A;
        VectorNd lambda, b, x;
        const MatrixNd g = matrixIn(G, {fn, "G"});
        const VectorNd c_value = vectorIn(c, {fn, "c"}),
                       gamma_value = vectorIn(gamma, {fn, "gamma"});
        check_system(fn, h, g, c_value, gamma_value);
        rbd::SolveConstrainedSystemDirect(h, g, c_value, gamma_value, lambda, A, b, x, solver);
        return py::make_tuple(toArray1(x.head(h.rows())), toArray1(lambda));
      },
      py::arg("H"), py::arg("G"), py::arg("c"), py::arg("gamma"),
      py::arg("linear_solver") = rmath::LinearSolverColPivHouseholderQR,
      "(qddot, lambda) of [H G^T; G 0] [qddot; -lambda] = [c; gamma] (dense).");
  m.def(
      "solve_constrained_system_range_space_sparse",
      [check_system](Model& model, const ArrayIn& H, const ArrayIn& G, const ArrayIn& c,
                     const ArrayIn& gamma, rmath::LinearSolver solver) {
        const char* fn = "solve_constrained_system_range_space_sparse";
        MatrixNd h = matrixIn(H, {fn, "H"}), K;
        VectorNd qddot, lambda, a;
        const MatrixNd g = matrixIn(G, {fn, "G"});
        const VectorNd c_value = vectorIn(c, {fn, "c"}),
                       gamma_value = vectorIn(gamma, {fn, "gamma"});
        check_system(fn, h, g, c_value, gamma_value);
        rbd::SolveConstrainedSystemRangeSpaceSparse(model, h, g, c_value, gamma_value, qddot,
                                                    lambda, K, a, solver);
        return py::make_tuple(toArray1(qddot), toArray1(lambda));
      },
      py::arg("model"), py::arg("H"), py::arg("G"), py::arg("c"), py::arg("gamma"),
      py::arg("linear_solver") = rmath::LinearSolverColPivHouseholderQR,
      "(qddot, lambda) of H qddot = c + G^T lambda, G qddot = gamma by the range-space method "
      "(H of this model).");
  m.def(
      "solve_constrained_system_null_space",
      [check_system](const ArrayIn& H, const ArrayIn& G, const ArrayIn& c, const ArrayIn& gamma,
                     rmath::LinearSolver solver) {
        const char* fn = "solve_constrained_system_null_space";
        MatrixNd h = matrixIn(H, {fn, "H"}), Y, Z;
        VectorNd qddot, lambda, qddot_y, qddot_z;
        const MatrixNd g = matrixIn(G, {fn, "G"});
        const VectorNd c_value = vectorIn(c, {fn, "c"}),
                       gamma_value = vectorIn(gamma, {fn, "gamma"});
        check_system(fn, h, g, c_value, gamma_value);
        rbd::SolveConstrainedSystemNullSpace(h, g, c_value, gamma_value, qddot, lambda, Y, Z,
                                             qddot_y, qddot_z, solver);
        return py::make_tuple(toArray1(qddot), toArray1(lambda));
      },
      py::arg("H"), py::arg("G"), py::arg("c"), py::arg("gamma"),
      py::arg("linear_solver") = rmath::LinearSolverColPivHouseholderQR,
      "(qddot, lambda) of the same system by the null-space method.");
}

}  // namespace

void bindConstraints(py::module_& m) {
  bindConstraintSet(m);
  bindSystemFunctions(m);
  bindSolvers(m);
}

}  // namespace sinew_python
