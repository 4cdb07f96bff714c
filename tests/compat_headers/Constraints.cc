// RBDL 3.3 program including only <rbdl/Constraints.h>: constraint sets with
// contacts, loops and a user constraint, solved by every RBDL method.
#include <rbdl/Constraints.h>

#include <iostream>

using namespace RigidBodyDynamics;
using namespace RigidBodyDynamics::Math;

int main() {
  Model model;
  model.gravity = Vector3d(0., 0., -9.81);
  unsigned int box = model.AddBody(0, SpatialTransform(), Joint(JointTypeTranslationXYZ),
                                   Body(2., Vector3d(0., 0., 0.), Vector3d(0.1, 0.1, 0.1)), "box");
  ConstraintSet contacts;
  contacts.AddContactConstraint(box, Vector3d(0., 0., -0.1), Vector3d(1., 0., 0.), "floor", 42);
  contacts.AddContactConstraint(box, Vector3d(0., 0., -0.1), Vector3d(0., 1., 0.), "floor", 42);
  contacts.AddContactConstraint(box, Vector3d(0., 0., -0.1), Vector3d(0., 0., 1.), "floor", 42);
  contacts.SetSolver(LinearSolverPartialPivLU);
  contacts.Bind(model);
  const unsigned int n = model.qdot_size;
  VectorNd Q = VectorNd::Zero(n), QDot = VectorNd::Zero(n), Tau = VectorNd::Zero(n);
  VectorNd direct(n), sparse(n), nullspace(n), kokkevis(n);
  ForwardDynamicsConstraintsDirect(model, Q, QDot, Tau, contacts, direct);
  ForwardDynamicsConstraintsRangeSpaceSparse(model, Q, QDot, Tau, contacts, sparse);
  ForwardDynamicsConstraintsNullSpace(model, Q, QDot, Tau, contacts, nullspace);
  ForwardDynamicsContactsKokkevis(model, Q, QDot, Tau, contacts, kokkevis);
  // Resting on the floor: no motion, and the z row carries the weight.
  const double weight = contacts.force[2];
  std::vector<unsigned int> ids;
  std::vector<SpatialTransform> frames;
  std::vector<SpatialVector> forces;
  contacts.calcForces(contacts.getGroupIndexById(42), model, Q, QDot, ids, frames, forces, true);

  VectorNd QDotMinus = VectorNd::Zero(n), QDotPlus(n);
  QDotMinus[2] = -1.;
  ComputeConstraintImpulsesDirect(model, Q, QDotMinus, contacts, QDotPlus);
  VectorNd plusSparse(n), plusNull(n);
  ComputeConstraintImpulsesRangeSpaceSparse(model, Q, QDotMinus, contacts, plusSparse);
  ComputeConstraintImpulsesNullSpace(model, Q, QDotMinus, contacts, plusNull);

  ConstraintSet loops;
  loops.AddLoopConstraint(0, box, Xtrans(Vector3d(0.5, 0., 0.)), SpatialTransform(),
                          SpatialVector(0., 0., 0., 1., 0., 0.), true, 0.1, "rail");
  loops.Bind(model);
  VectorNd err(loops.size()), QAssembled(n), QDotAssembled(n);
  CalcConstraintsPositionError(model, Q, loops, err);
  VectorNd weights = VectorNd::Ones(n);
  const bool assembled = CalcAssemblyQ(model, Q, loops, QAssembled, weights);
  CalcAssemblyQDot(model, QAssembled, VectorNd::Ones(n), loops, QDotAssembled, weights);
  MatrixNd G = MatrixNd::Zero(loops.size(), n);
  CalcConstraintsJacobian(model, QAssembled, loops, G);
  VectorNd velocityError(loops.size());
  CalcConstraintsVelocityError(model, QAssembled, QDotAssembled, loops, velocityError);
  CalcConstrainedSystemVariables(model, QAssembled, QDotAssembled, Tau, loops);

  ConstraintSet actuated = contacts.Copy();
  actuated.SetActuationMap(model, std::vector<bool>(n, true));
  actuated.Bind(model);
  VectorNd QDDotOut(n), TauOut(n);
  const bool full = isConstrainedSystemFullyActuated(model, Q, QDot, actuated);
  InverseDynamicsConstraints(model, Q, QDot, VectorNd::Zero(n), actuated, QDDotOut, TauOut);
  InverseDynamicsConstraintsRelaxed(model, Q, QDot, VectorNd::Zero(n), actuated, QDDotOut, TauOut);

  if (direct.norm() > 1e-9 || (sparse - direct).norm() > 1e-9 ||
      (nullspace - direct).norm() > 1e-9 || (kokkevis - direct).norm() > 1e-9 ||
      std::abs(weight - 2. * 9.81) > 1e-9 || forces.size() != 2 || QDotPlus.norm() > 1e-12 ||
      plusSparse.norm() > 1e-12 || plusNull.norm() > 1e-12 || std::abs(err[0] + 0.5) > 1e-12 ||
      !assembled || std::abs(QAssembled[0] - 0.5) > 1e-9 || std::abs(QDotAssembled[0]) > 1e-9 ||
      velocityError.norm() > 1e-9 || loops.getGroupIndexByName("rail") != 0 ||
      contacts.getGroupSize(0) != 3 || contacts.getGroupType(0) != ConstraintTypeContact ||
      !loops.isBaumgarteStabilizationEnabled(0) || contacts.size() != 3 || !full)
    return 1;
  std::cout << "rbdl/Constraints.h: ok" << std::endl;
  return 0;
}
