// Kinematics, dynamics, inverse kinematics and the Utils functions, each in
// RBDL's form (results written into the caller's float64 arrays) and in a
// snake_case form that returns new arrays. All use and update the state kept
// in the Model, as the RBDL-style C++ functions do.
#include "bindings.h"

#include <sstream>

namespace sinew_python {

using rbd::Model;
using rmath::Matrix3d;
using rmath::MatrixNd;
using rmath::SpatialVector;
using rmath::Vector3d;
using rmath::VectorNd;
using IKSet = rbd::InverseKinematicsConstraintSet;

namespace {

/// Whole-body quantities of calc_center_of_mass.
struct CenterOfMass {
  double mass = 0.;
  py::object com, com_velocity, com_acceleration, angular_momentum, change_of_angular_momentum;
};

/// A state vector argument of an algorithm.
struct State {
  const char* fn;
  VectorNd in(const ArrayIn& value, const char* name) const { return vectorIn(value, {fn, name}); }
  Vector3d point(const ArrayIn& value, const char* name) const {
    return vector3In(value, {fn, name});
  }
};

void bindEnums(py::module_& m) {
  py::enum_<rmath::LinearSolver> solver(m, "LinearSolver",
                                        "Dense solvers of ForwardDynamicsLagrangian and the "
                                        "constrained solvers.");
  solver.value("LinearSolverUnknown", rmath::LinearSolverUnknown)
      .value("LinearSolverPartialPivLU", rmath::LinearSolverPartialPivLU)
      .value("LinearSolverColPivHouseholderQR", rmath::LinearSolverColPivHouseholderQR)
      .value("LinearSolverHouseholderQR", rmath::LinearSolverHouseholderQR)
      .value("LinearSolverLLT", rmath::LinearSolverLLT)
      .value("LinearSolverLast", rmath::LinearSolverLast)
      .export_values();
}

// ------------------------------------------------------------- kinematics

void bindKinematics(py::module_& m) {
  m.def(
      "UpdateKinematics",
      [](Model& model, const ArrayIn& q, const ArrayIn& qdot, const ArrayIn& qddot) {
        const State s{"UpdateKinematics"};
        rbd::UpdateKinematics(model, s.in(q, "q"), s.in(qdot, "qdot"), s.in(qddot, "qddot"));
      },
      py::arg("model"), py::arg("q"), py::arg("qdot"), py::arg("qddot"),
      "Updates the model's transforms, body velocities and accelerations for the state.");
  const auto update_custom = [](const char* fn) {
    return [fn](Model& model, const ArrayIn& q, const ArrayIn& qdot, const ArrayIn& qddot) {
      const State s{fn};
      VectorNd q_value, qdot_value, qddot_value;
      if (!q.isNone()) q_value = s.in(q, "q");
      if (!qdot.isNone()) qdot_value = s.in(qdot, "qdot");
      if (!qddot.isNone()) qddot_value = s.in(qddot, "qddot");
      rbd::UpdateKinematicsCustom(model, q.isNone() ? nullptr : &q_value,
                                  qdot.isNone() ? nullptr : &qdot_value,
                                  qddot.isNone() ? nullptr : &qddot_value);
    };
  };
  for (const char* name : {"UpdateKinematicsCustom", "update_kinematics_custom"})
    m.def(name, update_custom(name), py::arg("model"), py::arg("q") = py::none(),
          py::arg("qdot") = py::none(), py::arg("qddot") = py::none(),
          "As UpdateKinematics for the levels that are given (position, velocity, "
          "acceleration); qdot needs q, qddot alone reuses the last position and velocity.");
  m.def(
      "update_kinematics",
      [](Model& model, const ArrayIn& q, const ArrayIn& qdot, const ArrayIn& qddot) {
        const State s{"update_kinematics"};
        rbd::UpdateKinematics(model, s.in(q, "q"), s.in(qdot, "qdot"), s.in(qddot, "qddot"));
      },
      py::arg("model"), py::arg("q"), py::arg("qdot"), py::arg("qddot"),
      "Updates the model's transforms, body velocities and accelerations for the state.");

  // Functions that return their result in C++ as well: one implementation, two names.
  const auto def_both = [&m](const char* rbdl_name, const char* python_name, auto make,
                             auto... extra) {
    m.def(rbdl_name, make(rbdl_name), extra...);
    m.def(python_name, make(python_name), extra...);
  };
  def_both(
      "CalcBodyToBaseCoordinates", "calc_body_to_base_coordinates",
      [](const char* fn) {
        return [fn](Model& model, const ArrayIn& q, unsigned int body_id, const ArrayIn& point,
                    bool update) {
          const State s{fn};
          return toArray1(rbd::CalcBodyToBaseCoordinates(
              model, s.in(q, "q"), body_id, s.point(point, "body_point_position"), update));
        };
      },
      py::arg("model"), py::arg("q"), py::arg("body_id"), py::arg("body_point_position"),
      py::arg("update_kinematics") = true,
      "Base coordinates (m) of a point given in body coordinates.");
  def_both(
      "CalcBaseToBodyCoordinates", "calc_base_to_body_coordinates",
      [](const char* fn) {
        return [fn](Model& model, const ArrayIn& q, unsigned int body_id, const ArrayIn& point,
                    bool update) {
          const State s{fn};
          return toArray1(rbd::CalcBaseToBodyCoordinates(
              model, s.in(q, "q"), body_id, s.point(point, "base_point_position"), update));
        };
      },
      py::arg("model"), py::arg("q"), py::arg("body_id"), py::arg("base_point_position"),
      py::arg("update_kinematics") = true,
      "Body coordinates (m) of a point given in base coordinates.");
  def_both(
      "CalcBodyWorldOrientation", "calc_body_world_orientation",
      [](const char* fn) {
        return [fn](Model& model, const ArrayIn& q, unsigned int body_id, bool update) {
          return toArray2(
              rbd::CalcBodyWorldOrientation(model, State{fn}.in(q, "q"), body_id, update));
        };
      },
      py::arg("model"), py::arg("q"), py::arg("body_id"), py::arg("update_kinematics") = true,
      "Rotation E from base to body coordinates (v_body = E v_base), 3x3.");
  def_both(
      "CalcPointVelocity", "calc_point_velocity",
      [](const char* fn) {
        return [fn](Model& model, const ArrayIn& q, const ArrayIn& qdot, unsigned int body_id,
                    const ArrayIn& point, bool update) {
          const State s{fn};
          return toArray1(rbd::CalcPointVelocity(model, s.in(q, "q"), s.in(qdot, "qdot"), body_id,
                                                 s.point(point, "body_point_position"), update));
        };
      },
      py::arg("model"), py::arg("q"), py::arg("qdot"), py::arg("body_id"),
      py::arg("body_point_position"), py::arg("update_kinematics") = true,
      "Linear velocity (m/s, base coordinates) of a body point (body coordinates).");
  def_both(
      "CalcPointVelocity6D", "calc_point_velocity_6d",
      [](const char* fn) {
        return [fn](Model& model, const ArrayIn& q, const ArrayIn& qdot, unsigned int body_id,
                    const ArrayIn& point, bool update) {
          const State s{fn};
          return toArray1(rbd::CalcPointVelocity6D(model, s.in(q, "q"), s.in(qdot, "qdot"), body_id,
                                                   s.point(point, "body_point_position"), update));
        };
      },
      py::arg("model"), py::arg("q"), py::arg("qdot"), py::arg("body_id"),
      py::arg("body_point_position"), py::arg("update_kinematics") = true,
      "[angular velocity (rad/s); linear velocity (m/s)] of a body point, base coordinates.");
  def_both(
      "CalcPointAcceleration", "calc_point_acceleration",
      [](const char* fn) {
        return [fn](Model& model, const ArrayIn& q, const ArrayIn& qdot, const ArrayIn& qddot,
                    unsigned int body_id, const ArrayIn& point, bool update) {
          const State s{fn};
          return toArray1(rbd::CalcPointAcceleration(
              model, s.in(q, "q"), s.in(qdot, "qdot"), s.in(qddot, "qddot"), body_id,
              s.point(point, "body_point_position"), update));
        };
      },
      py::arg("model"), py::arg("q"), py::arg("qdot"), py::arg("qddot"), py::arg("body_id"),
      py::arg("body_point_position"), py::arg("update_kinematics") = true,
      "Classical linear acceleration (m/s^2, base coordinates) of a body point.");
  def_both(
      "CalcPointAcceleration6D", "calc_point_acceleration_6d",
      [](const char* fn) {
        return [fn](Model& model, const ArrayIn& q, const ArrayIn& qdot, const ArrayIn& qddot,
                    unsigned int body_id, const ArrayIn& point, bool update) {
          const State s{fn};
          return toArray1(rbd::CalcPointAcceleration6D(
              model, s.in(q, "q"), s.in(qdot, "qdot"), s.in(qddot, "qddot"), body_id,
              s.point(point, "body_point_position"), update));
        };
      },
      py::arg("model"), py::arg("q"), py::arg("qdot"), py::arg("qddot"), py::arg("body_id"),
      py::arg("body_point_position"), py::arg("update_kinematics") = true,
      "[angular acceleration; classical linear acceleration] of a body point, base coordinates.");
  def_both(
      "CalcAngularVelocityfromMatrix", "calc_angular_velocity_from_matrix",
      [](const char* fn) {
        return [fn](const ArrayIn& R) {
          return toArray1(rbd::CalcAngularVelocityfromMatrix(matrix3In(R, {fn, "RotMat"})));
        };
      },
      py::arg("RotMat"), "Rotation vector (axis * angle, rad) of a rotation matrix.");

  // Jacobians: RBDL writes only the supporting columns into G; the snake_case
  // forms return a zero-initialised matrix.
  using PointJacobian =
      void (*)(Model&, const VectorNd&, unsigned int, const Vector3d&, MatrixNd&, bool);
  struct Jacobian {
    const char* rbdl_name;
    const char* python_name;
    PointJacobian function;
    int rows;
    const char* doc;
  };
  static const Jacobian jacobians[] = {
      {"CalcPointJacobian", "calc_point_jacobian", &rbd::CalcPointJacobian, 3,
       "3 x qdot_size Jacobian of the base-coordinate position of a body point (body "
       "coordinates, m)."},
      {"CalcPointJacobian6D", "calc_point_jacobian_6d", &rbd::CalcPointJacobian6D, 6,
       "6 x qdot_size Jacobian [angular; linear] of a body point, base orientation."},
  };
  for (const Jacobian& j : jacobians) {
    m.def(
        j.rbdl_name,
        [j](Model& model, const ArrayIn& q, unsigned int body_id, const ArrayIn& point,
            const ArrayOut& G, bool update) {
          const State s{j.rbdl_name};
          MatrixOut g(G, {j.rbdl_name, "G"}, j.rows, model.qdot_size,
                      j.rows == 3 ? "3 x model.qdot_size" : "6 x model.qdot_size");
          j.function(model, s.in(q, "q"), body_id, s.point(point, "body_point_position"), g.value,
                     update);
          g.store();
        },
        py::arg("model"), py::arg("q"), py::arg("body_id"), py::arg("body_point_position"),
        py::arg("G"), py::arg("update_kinematics") = true,
        (std::string(j.doc) + " Writes only the supporting columns of G: zero G first.").c_str());
    m.def(
        j.python_name,
        [j](Model& model, const ArrayIn& q, unsigned int body_id, const ArrayIn& point,
            bool update) {
          const State s{j.python_name};
          MatrixNd G = MatrixNd::Zero(j.rows, model.qdot_size);
          j.function(model, s.in(q, "q"), body_id, s.point(point, "body_point_position"), G,
                     update);
          return toArray2(G);
        },
        py::arg("model"), py::arg("q"), py::arg("body_id"), py::arg("body_point_position"),
        py::arg("update_kinematics") = true, j.doc);
  }
  m.def(
      "CalcBodySpatialJacobian",
      [](Model& model, const ArrayIn& q, unsigned int body_id, const ArrayOut& G, bool update) {
        const char* fn = "CalcBodySpatialJacobian";
        MatrixOut g(G, {fn, "G"}, 6, model.qdot_size, "6 x model.qdot_size");
        rbd::CalcBodySpatialJacobian(model, State{fn}.in(q, "q"), body_id, g.value, update);
        g.store();
      },
      py::arg("model"), py::arg("q"), py::arg("body_id"), py::arg("G"),
      py::arg("update_kinematics") = true,
      "6 x qdot_size Jacobian of the body's spatial velocity in body coordinates. Writes only "
      "the supporting columns: zero G first.");
  m.def(
      "calc_body_spatial_jacobian",
      [](Model& model, const ArrayIn& q, unsigned int body_id, bool update) {
        MatrixNd G = MatrixNd::Zero(6, model.qdot_size);
        rbd::CalcBodySpatialJacobian(model, State{"calc_body_spatial_jacobian"}.in(q, "q"), body_id,
                                     G, update);
        return toArray2(G);
      },
      py::arg("model"), py::arg("q"), py::arg("body_id"), py::arg("update_kinematics") = true,
      "6 x qdot_size Jacobian of the body's spatial velocity in body coordinates.");
}

// --------------------------------------------------- inverse kinematics

void bindInverseKinematics(py::module_& m) {
  py::class_<IKSet> set(m, "InverseKinematicsConstraintSet",
                        "Targets for InverseKinematics: body points (base coordinates, m), "
                        "orientations (base-to-body rotations) and the centre of mass.");
  py::enum_<IKSet::ConstraintType>(set, "ConstraintType")
      .value("ConstraintTypePosition", IKSet::ConstraintTypePosition)
      .value("ConstraintTypeOrientation", IKSet::ConstraintTypeOrientation)
      .value("ConstraintTypeFull", IKSet::ConstraintTypeFull)
      .value("ConstraintTypePositionXY", IKSet::ConstraintTypePositionXY)
      .value("ConstraintTypePositionZ", IKSet::ConstraintTypePositionZ)
      .value("ConstraintTypePositionCoMXY", IKSet::ConstraintTypePositionCoMXY)
      .export_values();
  set.def(py::init<>())
      .def(
          "AddPointConstraint",
          [](IKSet& cs, unsigned int body_id, const ArrayIn& point, const ArrayIn& target) {
            const char* fn = "AddPointConstraint";
            return cs.AddPointConstraint(body_id, vector3In(point, {fn, "body_point"}),
                                         vector3In(target, {fn, "target_pos"}));
          },
          py::arg("body_id"), py::arg("body_point"), py::arg("target_pos"),
          "Point (body coordinates) at target_pos (base coordinates); 3 rows. Returns the "
          "constraint's index.")
      .def(
          "AddPointConstraintXY",
          [](IKSet& cs, unsigned int body_id, const ArrayIn& point, const ArrayIn& target) {
            const char* fn = "AddPointConstraintXY";
            return cs.AddPointConstraintXY(body_id, vector3In(point, {fn, "body_point"}),
                                           vector3In(target, {fn, "target_pos"}));
          },
          py::arg("body_id"), py::arg("body_point"), py::arg("target_pos"),
          "Only x and y of the point; 2 rows.")
      .def(
          "AddPointConstraintZ",
          [](IKSet& cs, unsigned int body_id, const ArrayIn& point, const ArrayIn& target) {
            const char* fn = "AddPointConstraintZ";
            return cs.AddPointConstraintZ(body_id, vector3In(point, {fn, "body_point"}),
                                          vector3In(target, {fn, "target_pos"}));
          },
          py::arg("body_id"), py::arg("body_point"), py::arg("target_pos"),
          "Only z of the point; 1 row.")
      .def(
          "AddPointConstraintCoMXY",
          [](IKSet& cs, unsigned int body_id, const ArrayIn& target) {
            return cs.AddPointConstraintCoMXY(
                body_id, vector3In(target, {"AddPointConstraintCoMXY", "target_pos"}));
          },
          py::arg("body_id"), py::arg("target_pos"), "x and y of the model's centre of mass.")
      .def(
          "AddOrientationConstraint",
          [](IKSet& cs, unsigned int body_id, const ArrayIn& orientation) {
            return cs.AddOrientationConstraint(
                body_id,
                matrix3In(orientation, {"AddOrientationConstraint", "target_orientation"}));
          },
          py::arg("body_id"), py::arg("target_orientation"),
          "Base-to-body rotation of body_id; 3 rows.")
      .def(
          "AddFullConstraint",
          [](IKSet& cs, unsigned int body_id, const ArrayIn& point, const ArrayIn& target,
             const ArrayIn& orientation) {
            const char* fn = "AddFullConstraint";
            return cs.AddFullConstraint(body_id, vector3In(point, {fn, "body_point"}),
                                        vector3In(target, {fn, "target_pos"}),
                                        matrix3In(orientation, {fn, "target_orientation"}));
          },
          py::arg("body_id"), py::arg("body_point"), py::arg("target_pos"),
          py::arg("target_orientation"), "Orientation and point position; 6 rows.")
      .def("ClearConstraints", &IKSet::ClearConstraints,
           "Removes every constraint; returns the new number of constraints (0).")
      .def_readwrite("dlambda", &IKSet::lambda, "Damping of the least-squares steps (RBDL's name).")
      .def_readwrite("max_steps", &IKSet::max_steps)
      .def_readwrite("step_tol", &IKSet::step_tol)
      .def_readwrite("constraint_tol", &IKSet::constraint_tol)
      .def_readonly("num_constraints", &IKSet::num_constraints)
      .def_readonly("num_steps", &IKSet::num_steps, "Steps taken by the last solve.")
      .def_readonly("error_norm", &IKSet::error_norm, "Error norm after the last solve.")
      .def_readonly("delta_q_norm", &IKSet::delta_q_norm, "Norm of the last step.")
      .def_property_readonly("constraint_type", [](const IKSet& cs) { return cs.constraint_type; })
      .def_property_readonly("body_ids", [](const IKSet& cs) { return cs.body_ids; })
      .def_property_readonly("constraint_row_index",
                             [](const IKSet& cs) { return cs.constraint_row_index; })
      .def_property_readonly("body_points",
                             [](const IKSet& cs) { return toArrayRows(cs.body_points, 3); })
      .def_property_readonly("target_positions",
                             [](const IKSet& cs) { return toArrayRows(cs.target_positions, 3); })
      .def_property_readonly(
          "target_orientations",
          [](const IKSet& cs) { return toArrayStack(cs.target_orientations, 3, 3); })
      .def_property_readonly(
          "J", [](const IKSet& cs) { return toArray2(cs.J); }, "Jacobian of the last solve.")
      .def_property_readonly(
          "e", [](const IKSet& cs) { return toArray1(cs.e); },
          "Constraint error of the last solve.");

  const auto points_form = [](Model& model, const ArrayIn& q_init,
                              const std::vector<unsigned int>& body_ids, const ArrayIn& body_points,
                              const ArrayIn& targets, VectorNd& q_res, double step_tol,
                              double lambda, unsigned int max_iter, const char* fn) {
    return rbd::InverseKinematics(model, vectorIn(q_init, {fn, "q_init"}), body_ids,
                                  vector3ListIn(body_points, {fn, "body_points"}),
                                  vector3ListIn(targets, {fn, "target_positions"}), q_res, step_tol,
                                  lambda, max_iter);
  };
  const char* ik_doc =
      "Damped least-squares inverse kinematics: body_points (k x 3, body coordinates) of "
      "body_ids at target_positions (k x 3, base coordinates).";
  for (const char* name : {"InverseKinematics", "InverseKinematicsCS"}) {
    m.def(
        name,
        [name](Model& model, const ArrayIn& q_init, IKSet& cs, const ArrayOut& q_res) {
          VectorOut out(q_res, {name, "q_res"}, model.q_size, "model.q_size");
          const bool converged =
              rbd::InverseKinematics(model, vectorIn(q_init, {name, "q_init"}), cs, out.value);
          out.store();
          return converged;
        },
        py::arg("model"), py::arg("q_init"), py::arg("cs"), py::arg("q_res"),
        "Inverse kinematics for an InverseKinematicsConstraintSet; writes q_res, returns True on "
        "convergence.");
  }
  m.def(
      "InverseKinematics",
      [points_form](Model& model, const ArrayIn& q_init, const std::vector<unsigned int>& body_ids,
                    const ArrayIn& body_points, const ArrayIn& targets, const ArrayOut& q_res,
                    double step_tol, double lambda, unsigned int max_iter) {
        VectorOut out(q_res, {"InverseKinematics", "q_res"}, model.q_size, "model.q_size");
        const bool converged = points_form(model, q_init, body_ids, body_points, targets, out.value,
                                           step_tol, lambda, max_iter, "InverseKinematics");
        out.store();
        return converged;
      },
      py::arg("model"), py::arg("q_init"), py::arg("body_ids"), py::arg("body_points"),
      py::arg("target_positions"), py::arg("q_res"), py::arg("step_tol") = 1e-12,
      py::arg("lambda_") = 0.01, py::arg("max_iter") = 50,
      (std::string(ik_doc) + " Writes q_res, returns True on convergence.").c_str());
  m.def(
      "inverse_kinematics",
      [](Model& model, const ArrayIn& q_init, IKSet& cs) {
        VectorNd q_res(model.q_size);
        const bool converged = rbd::InverseKinematics(
            model, vectorIn(q_init, {"inverse_kinematics", "q_init"}), cs, q_res);
        return py::make_tuple(toArray1(q_res), converged);
      },
      py::arg("model"), py::arg("q_init"), py::arg("cs"),
      "(q, converged) for an InverseKinematicsConstraintSet.");
  m.def(
      "inverse_kinematics",
      [points_form](Model& model, const ArrayIn& q_init, const std::vector<unsigned int>& body_ids,
                    const ArrayIn& body_points, const ArrayIn& targets, double step_tol,
                    double lambda, unsigned int max_iter) {
        VectorNd q_res(model.q_size);
        const bool converged = points_form(model, q_init, body_ids, body_points, targets, q_res,
                                           step_tol, lambda, max_iter, "inverse_kinematics");
        return py::make_tuple(toArray1(q_res), converged);
      },
      py::arg("model"), py::arg("q_init"), py::arg("body_ids"), py::arg("body_points"),
      py::arg("target_positions"), py::arg("step_tol") = 1e-12, py::arg("lambda_") = 0.01,
      py::arg("max_iter") = 50, (std::string(ik_doc) + " Returns (q, converged).").c_str());
}

// --------------------------------------------------------------- dynamics

void bindDynamics(py::module_& m) {
  m.def(
      "InverseDynamics",
      [](Model& model, const ArrayIn& q, const ArrayIn& qdot, const ArrayIn& qddot,
         const ArrayOut& tau, const ArrayIn& f_ext) {
        const State s{"InverseDynamics"};
        VectorOut out(tau, {s.fn, "tau"}, model.qdot_size, "model.qdot_size");
        ExternalForces f = externalForcesIn(f_ext, {s.fn, "f_ext"});
        rbd::InverseDynamics(model, s.in(q, "q"), s.in(qdot, "qdot"), s.in(qddot, "qddot"),
                             out.value, f.pointer());
        out.store();
      },
      py::arg("model"), py::arg("q"), py::arg("qdot"), py::arg("qddot"), py::arg("tau"),
      py::arg("f_ext") = py::none(),
      "Recursive Newton-Euler: tau = H qddot + C - J^T f_ext, written into tau (N m or N). "
      "f_ext: one spatial force [moment; force] per body (len(model.mBodies) x 6, base "
      "coordinates at the base origin) or None.");
  m.def(
      "inverse_dynamics",
      [](Model& model, const ArrayIn& q, const ArrayIn& qdot, const ArrayIn& qddot,
         const ArrayIn& f_ext) {
        const State s{"inverse_dynamics"};
        VectorNd tau(model.qdot_size);
        ExternalForces f = externalForcesIn(f_ext, {s.fn, "f_ext"});
        rbd::InverseDynamics(model, s.in(q, "q"), s.in(qdot, "qdot"), s.in(qddot, "qddot"), tau,
                             f.pointer());
        return toArray1(tau);
      },
      py::arg("model"), py::arg("q"), py::arg("qdot"), py::arg("qddot"),
      py::arg("f_ext") = py::none(),
      "Recursive Newton-Euler: returns tau = H qddot + C - J^T f_ext.");
  m.def(
      "NonlinearEffects",
      [](Model& model, const ArrayIn& q, const ArrayIn& qdot, const ArrayOut& tau,
         const ArrayIn& f_ext) {
        const State s{"NonlinearEffects"};
        VectorOut out(tau, {s.fn, "tau"}, model.qdot_size, "model.qdot_size");
        ExternalForces f = externalForcesIn(f_ext, {s.fn, "f_ext"});
        rbd::NonlinearEffects(model, s.in(q, "q"), s.in(qdot, "qdot"), out.value, f.pointer());
        out.store();
      },
      py::arg("model"), py::arg("q"), py::arg("qdot"), py::arg("tau"),
      py::arg("f_ext") = py::none(),
      "Coriolis, centrifugal, gravity and external-force terms C(q, qdot), written into tau.");
  m.def(
      "nonlinear_effects",
      [](Model& model, const ArrayIn& q, const ArrayIn& qdot, const ArrayIn& f_ext) {
        const State s{"nonlinear_effects"};
        VectorNd tau(model.qdot_size);
        ExternalForces f = externalForcesIn(f_ext, {s.fn, "f_ext"});
        rbd::NonlinearEffects(model, s.in(q, "q"), s.in(qdot, "qdot"), tau, f.pointer());
        return toArray1(tau);
      },
      py::arg("model"), py::arg("q"), py::arg("qdot"), py::arg("f_ext") = py::none(),
      "Returns C(q, qdot) (RNEA with qddot = 0).");
  m.def(
      "CompositeRigidBodyAlgorithm",
      [](Model& model, const ArrayIn& q, const ArrayOut& H, bool update) {
        const char* fn = "CompositeRigidBodyAlgorithm";
        MatrixOut h(H, {fn, "H"}, model.qdot_size, model.qdot_size,
                    "model.qdot_size x model.qdot_size");
        rbd::CompositeRigidBodyAlgorithm(model, State{fn}.in(q, "q"), h.value, update);
        h.store();
      },
      py::arg("model"), py::arg("q"), py::arg("H"), py::arg("update_kinematics") = true,
      "Joint-space inertia matrix H(q) written into H; only the entries of coupled joints are "
      "written: zero H first.");
  m.def(
      "composite_rigid_body_algorithm",
      [](Model& model, const ArrayIn& q, bool update) {
        MatrixNd H = MatrixNd::Zero(model.qdot_size, model.qdot_size);
        rbd::CompositeRigidBodyAlgorithm(model, State{"composite_rigid_body_algorithm"}.in(q, "q"),
                                         H, update);
        return toArray2(H);
      },
      py::arg("model"), py::arg("q"), py::arg("update_kinematics") = true,
      "Returns the joint-space inertia matrix H(q).");
  m.def(
      "ForwardDynamics",
      [](Model& model, const ArrayIn& q, const ArrayIn& qdot, const ArrayIn& tau,
         const ArrayOut& qddot, const ArrayIn& f_ext) {
        const State s{"ForwardDynamics"};
        VectorOut out(qddot, {s.fn, "qddot"}, model.qdot_size, "model.qdot_size");
        ExternalForces f = externalForcesIn(f_ext, {s.fn, "f_ext"});
        rbd::ForwardDynamics(model, s.in(q, "q"), s.in(qdot, "qdot"), s.in(tau, "tau"), out.value,
                             f.pointer());
        out.store();
      },
      py::arg("model"), py::arg("q"), py::arg("qdot"), py::arg("tau"), py::arg("qddot"),
      py::arg("f_ext") = py::none(),
      "Articulated-body algorithm: qddot = H^-1 (tau - C), written into qddot.");
  m.def(
      "forward_dynamics",
      [](Model& model, const ArrayIn& q, const ArrayIn& qdot, const ArrayIn& tau,
         const ArrayIn& f_ext) {
        const State s{"forward_dynamics"};
        VectorNd qddot(model.qdot_size);
        ExternalForces f = externalForcesIn(f_ext, {s.fn, "f_ext"});
        rbd::ForwardDynamics(model, s.in(q, "q"), s.in(qdot, "qdot"), s.in(tau, "tau"), qddot,
                             f.pointer());
        return toArray1(qddot);
      },
      py::arg("model"), py::arg("q"), py::arg("qdot"), py::arg("tau"),
      py::arg("f_ext") = py::none(), "Articulated-body algorithm: returns qddot = H^-1 (tau - C).");
  m.def(
      "ForwardDynamicsLagrangian",
      [](Model& model, const ArrayIn& q, const ArrayIn& qdot, const ArrayIn& tau,
         const ArrayOut& qddot, rmath::LinearSolver solver, const ArrayIn& f_ext, const ArrayOut& H,
         const ArrayOut& C) {
        const State s{"ForwardDynamicsLagrangian"};
        VectorOut out(qddot, {s.fn, "qddot"}, model.qdot_size, "model.qdot_size");
        ExternalForces f = externalForcesIn(f_ext, {s.fn, "f_ext"});
        std::unique_ptr<MatrixOut> h;
        std::unique_ptr<VectorOut> c;
        if (!H.isNone())
          h.reset(new MatrixOut(H, {s.fn, "H"}, model.qdot_size, model.qdot_size,
                                "model.qdot_size x model.qdot_size"));
        if (!C.isNone()) c.reset(new VectorOut(C, {s.fn, "C"}, model.qdot_size, "model.qdot_size"));
        rbd::ForwardDynamicsLagrangian(model, s.in(q, "q"), s.in(qdot, "qdot"), s.in(tau, "tau"),
                                       out.value, solver, f.pointer(), h ? &h->value : nullptr,
                                       c ? &c->value : nullptr);
        out.store();
        if (h) h->store();
        if (c) c->store();
      },
      py::arg("model"), py::arg("q"), py::arg("qdot"), py::arg("tau"), py::arg("qddot"),
      py::arg("linear_solver") = rmath::LinearSolverColPivHouseholderQR,
      py::arg("f_ext") = py::none(), py::arg("H") = py::none(), py::arg("C") = py::none(),
      "Forward dynamics by solving H qddot = tau - C with a dense solver; H and C, when given, "
      "receive the inertia matrix and the bias forces.");
  m.def(
      "forward_dynamics_lagrangian",
      [](Model& model, const ArrayIn& q, const ArrayIn& qdot, const ArrayIn& tau,
         rmath::LinearSolver solver, const ArrayIn& f_ext) {
        const State s{"forward_dynamics_lagrangian"};
        VectorNd qddot(model.qdot_size);
        ExternalForces f = externalForcesIn(f_ext, {s.fn, "f_ext"});
        rbd::ForwardDynamicsLagrangian(model, s.in(q, "q"), s.in(qdot, "qdot"), s.in(tau, "tau"),
                                       qddot, solver, f.pointer());
        return toArray1(qddot);
      },
      py::arg("model"), py::arg("q"), py::arg("qdot"), py::arg("tau"),
      py::arg("linear_solver") = rmath::LinearSolverColPivHouseholderQR,
      py::arg("f_ext") = py::none(), "Returns qddot from H qddot = tau - C (dense solve).");
  m.def(
      "CalcMInvTimesTau",
      [](Model& model, const ArrayIn& q, const ArrayIn& tau, const ArrayOut& qddot, bool update) {
        const State s{"CalcMInvTimesTau"};
        VectorOut out(qddot, {s.fn, "qddot"}, model.qdot_size, "model.qdot_size");
        rbd::CalcMInvTimesTau(model, s.in(q, "q"), s.in(tau, "tau"), out.value, update);
        out.store();
      },
      py::arg("model"), py::arg("q"), py::arg("tau"), py::arg("qddot"),
      py::arg("update_kinematics") = true, "qddot = H(q)^-1 tau in O(n), written into qddot.");
  m.def(
      "calc_minv_times_tau",
      [](Model& model, const ArrayIn& q, const ArrayIn& tau, bool update) {
        const State s{"calc_minv_times_tau"};
        VectorNd qddot(model.qdot_size);
        rbd::CalcMInvTimesTau(model, s.in(q, "q"), s.in(tau, "tau"), qddot, update);
        return toArray1(qddot);
      },
      py::arg("model"), py::arg("q"), py::arg("tau"), py::arg("update_kinematics") = true,
      "Returns H(q)^-1 tau.");
}

// ------------------------------------------------------------------ utils

void bindUtils(py::module_& m) {
  namespace U = rbd::Utils;
  for (const char* name : {"GetModelHierarchy", "get_model_hierarchy"})
    m.def(name, &U::GetModelHierarchy, py::arg("model"),
          "Indented body tree with the degrees of freedom of each joint.");
  for (const char* name : {"GetModelDOFOverview", "get_model_dof_overview"})
    m.def(name, &U::GetModelDOFOverview, py::arg("model"),
          "One line per degree of freedom: q index, body name, axis.");
  for (const char* name : {"GetNamedBodyOriginsOverview", "get_named_body_origins_overview"})
    m.def(name, &U::GetNamedBodyOriginsOverview, py::arg("model"),
          "Base-coordinate origin of every named body at q = 0.");
  for (const char* name : {"CalcPotentialEnergy", "calc_potential_energy"})
    m.def(
        name,
        [name](Model& model, const ArrayIn& q, bool update) {
          return U::CalcPotentialEnergy(model, vectorIn(q, {name, "q"}), update);
        },
        py::arg("model"), py::arg("q"), py::arg("update_kinematics") = true,
        "Potential energy (J) in the model's gravity field, zero at the base origin.");
  for (const char* name : {"CalcKineticEnergy", "calc_kinetic_energy"})
    m.def(
        name,
        [name](Model& model, const ArrayIn& q, const ArrayIn& qdot, bool update) {
          return U::CalcKineticEnergy(model, vectorIn(q, {name, "q"}),
                                      vectorIn(qdot, {name, "qdot"}), update);
        },
        py::arg("model"), py::arg("q"), py::arg("qdot"), py::arg("update_kinematics") = true,
        "Kinetic energy (J).");

  m.def(
      "CalcCenterOfMass",
      [](Model& model, const ArrayIn& q, const ArrayIn& qdot, const ArrayIn& qddot,
         const ArrayOut& com, const ArrayOut& com_velocity, const ArrayOut& com_acceleration,
         const ArrayOut& angular_momentum, const ArrayOut& change_of_angular_momentum,
         bool update) {
        const State s{"CalcCenterOfMass"};
        VectorNd qddot_value;
        if (!qddot.isNone()) qddot_value = s.in(qddot, "qddot");
        const auto optional = [&s](const ArrayOut& out, const char* name) {
          return out.isNone()
                     ? std::unique_ptr<VectorOut>()
                     : std::unique_ptr<VectorOut>(new VectorOut(out, {s.fn, name}, 3, "3"));
        };
        VectorOut com_out(com, {s.fn, "com"}, 3, "3");
        auto v = optional(com_velocity, "com_velocity");
        auto a = optional(com_acceleration, "com_acceleration");
        auto L = optional(angular_momentum, "angular_momentum");
        auto Ldot = optional(change_of_angular_momentum, "change_of_angular_momentum");
        Vector3d c, vv, av, Lv, Ldv;
        double mass = 0.;
        U::CalcCenterOfMass(model, s.in(q, "q"), s.in(qdot, "qdot"),
                            qddot.isNone() ? nullptr : &qddot_value, mass, c, v ? &vv : nullptr,
                            a ? &av : nullptr, L ? &Lv : nullptr, Ldot ? &Ldv : nullptr, update);
        const auto store = [](VectorOut* out, const Vector3d& value) {
          if (!out) return;
          out->value = value;
          out->store();
        };
        store(&com_out, c);
        store(v.get(), vv);
        store(a.get(), av);
        store(L.get(), Lv);
        store(Ldot.get(), Ldv);
        return mass;
      },
      py::arg("model"), py::arg("q"), py::arg("qdot"), py::arg("qddot"), py::arg("com"),
      py::arg("com_velocity") = py::none(), py::arg("com_acceleration") = py::none(),
      py::arg("angular_momentum") = py::none(), py::arg("change_of_angular_momentum") = py::none(),
      py::arg("update_kinematics") = true,
      "Returns the total mass (kg) and writes the centre of mass (m, base coordinates) into com "
      "and, when given, its velocity, acceleration (needs qddot), the angular momentum about it "
      "(kg m^2/s, base coordinates) and its rate (needs qddot). qddot may be None.");

  py::class_<CenterOfMass>(m, "CenterOfMass",
                           "Result of calc_center_of_mass (SI units, base coordinates).")
      .def_readonly("mass", &CenterOfMass::mass, "Total mass (kg).")
      .def_readonly("com", &CenterOfMass::com, "Centre of mass (m).")
      .def_readonly("com_velocity", &CenterOfMass::com_velocity, "m/s.")
      .def_readonly("com_acceleration", &CenterOfMass::com_acceleration,
                    "m/s^2 (None without qddot).")
      .def_readonly("angular_momentum", &CenterOfMass::angular_momentum,
                    "About the centre of mass (kg m^2/s).")
      .def_readonly("change_of_angular_momentum", &CenterOfMass::change_of_angular_momentum,
                    "Its rate (N m; None without qddot).")
      .def("__repr__", [](const CenterOfMass& c) {
        return "CenterOfMass(mass=" + std::to_string(c.mass) +
               ", com=" + py::repr(c.com).cast<std::string>() + ")";
      });
  m.def(
      "calc_center_of_mass",
      [](Model& model, const ArrayIn& q, const ArrayIn& qdot, const ArrayIn& qddot, bool update) {
        const State s{"calc_center_of_mass"};
        VectorNd qddot_value;
        const bool has_qddot = !qddot.isNone();
        if (has_qddot) qddot_value = s.in(qddot, "qddot");
        Vector3d com, v, a, L, Ldot;
        CenterOfMass result;
        U::CalcCenterOfMass(model, s.in(q, "q"), s.in(qdot, "qdot"),
                            has_qddot ? &qddot_value : nullptr, result.mass, com, &v,
                            has_qddot ? &a : nullptr, &L, has_qddot ? &Ldot : nullptr, update);
        result.com = toArray1(com);
        result.com_velocity = toArray1(v);
        result.angular_momentum = toArray1(L);
        result.com_acceleration = has_qddot ? py::object(toArray1(a)) : py::none();
        result.change_of_angular_momentum = has_qddot ? py::object(toArray1(Ldot)) : py::none();
        return result;
      },
      py::arg("model"), py::arg("q"), py::arg("qdot"), py::arg("qddot") = py::none(),
      py::arg("update_kinematics") = true,
      "Mass, centre of mass and its velocity, acceleration, angular momentum and its rate.");

  m.def(
      "CalcZeroMomentPoint",
      [](Model& model, const ArrayIn& q, const ArrayIn& qdot, const ArrayIn& qddot,
         const ArrayOut& zmp, const ArrayIn& normal, const ArrayIn& point, bool update) {
        const State s{"CalcZeroMomentPoint"};
        VectorOut out(zmp, {s.fn, "zmp"}, 3, "3");
        Vector3d value;
        U::CalcZeroMomentPoint(model, s.in(q, "q"), s.in(qdot, "qdot"), s.in(qddot, "qddot"),
                               &value, s.point(normal, "normal"), s.point(point, "point"), update);
        out.value = value;
        out.store();
      },
      py::arg("model"), py::arg("q"), py::arg("qdot"), py::arg("qddot"), py::arg("zmp"),
      py::arg("normal") = py::make_tuple(0., 0., 1.), py::arg("point") = py::make_tuple(0., 0., 0.),
      py::arg("update_kinematics") = true,
      "Zero-moment point (m, base coordinates) on the plane through point with unit normal, "
      "written into zmp.");
  m.def(
      "calc_zero_moment_point",
      [](Model& model, const ArrayIn& q, const ArrayIn& qdot, const ArrayIn& qddot,
         const ArrayIn& normal, const ArrayIn& point, bool update) {
        const State s{"calc_zero_moment_point"};
        Vector3d value;
        U::CalcZeroMomentPoint(model, s.in(q, "q"), s.in(qdot, "qdot"), s.in(qddot, "qddot"),
                               &value, s.point(normal, "normal"), s.point(point, "point"), update);
        return toArray1(value);
      },
      py::arg("model"), py::arg("q"), py::arg("qdot"), py::arg("qddot"),
      py::arg("normal") = py::make_tuple(0., 0., 1.), py::arg("point") = py::make_tuple(0., 0., 0.),
      py::arg("update_kinematics") = true,
      "Returns the zero-moment point (m, base coordinates) on the plane through point with unit "
      "normal.");
}

}  // namespace

void bindAlgorithms(py::module_& m) {
  bindEnums(m);
  bindKinematics(m);
  bindInverseKinematics(m);
  bindDynamics(m);
  bindUtils(m);
}

}  // namespace sinew_python
