// RBDL 3.3 program including only <rbdl/Constraint.h>: a user constraint
// derived from RBDL's abstract Constraint, called through its interface.
#include <rbdl/Constraint.h>

#include <iostream>

using namespace RigidBodyDynamics;
using namespace RigidBodyDynamics::Math;

// Holds coordinate 0 of q at zero: G = e_0^T, gamma = 0.
class PinFirstCoordinate : public Constraint {
 public:
  PinFirstCoordinate() : Constraint("pin", ConstraintTypeCustom, 1, 7) {}
  void bind(const Model& model) override { n = model.qdot_size; }
  void calcConstraintJacobian(Model&, const double, const VectorNd&, const VectorNd&,
                              MatrixNd& GSysOutput, ConstraintCache&, bool) override {
    GSysOutput.row(rowInSystem).setZero();
    GSysOutput(rowInSystem, 0) = 1.;
  }
  void calcGamma(Model&, const double, const VectorNd&, const VectorNd&, const MatrixNd&,
                 VectorNd& gammaSysOutput, ConstraintCache&, bool) override {
    gammaSysOutput[rowInSystem] = 0.;
  }
  void calcPositionError(Model&, const double, const VectorNd& Q, VectorNd& errSysOutput,
                         ConstraintCache&, bool) override {
    errSysOutput[rowInSystem] = Q[0];
  }
  void calcVelocityError(Model&, const double, const VectorNd&, const VectorNd& QDot,
                         const MatrixNd&, VectorNd& derrSysOutput, ConstraintCache&,
                         bool) override {
    derrSysOutput[rowInSystem] = QDot[0];
  }
  void calcConstraintForces(Model&, const double, const VectorNd&, const VectorNd&, const MatrixNd&,
                            const VectorNd& LagrangeMultipliersSys,
                            std::vector<unsigned int>& constraintBodiesOutput,
                            std::vector<SpatialTransform>& constraintBodyFramesOutput,
                            std::vector<SpatialVector>& constraintForcesOutput, ConstraintCache&,
                            bool, bool) override {
    constraintBodiesOutput.assign(1, 1);
    constraintBodyFramesOutput.assign(1, SpatialTransform());
    constraintForcesOutput.assign(
        1, SpatialVector(0., 0., LagrangeMultipliersSys[rowInSystem], 0., 0., 0.));
  }
  unsigned int n = 0;
};

int main() {
  Model model;
  model.AddBody(0, SpatialTransform(), Joint(JointTypeRevoluteZ),
                Body(1., Vector3d(0.5, 0., 0.), Vector3d(0.1, 0.1, 0.1)));
  PinFirstCoordinate pin;
  pin.bind(model);
  pin.addToConstraintSet(2);
  pin.setBaumgarteTimeConstant(0.05);
  pin.setEnableBaumgarteStabilization(true);
  pin.enableConstraintErrorFromPositionLevel();
  ConstraintCache cache;
  VectorNd Q = VectorNd::Constant(1, 0.2), QDot = VectorNd::Constant(1, -1.);
  MatrixNd GSys = MatrixNd::Zero(3, 1), G;
  VectorNd err = VectorNd::Zero(3), derr = VectorNd::Zero(3), errPin, derrPin, stab;
  // Through the base class, as a ConstraintSet calls it, with RBDL's defaults.
  Constraint& constraint = pin;
  constraint.calcConstraintJacobian(model, 0., Q, QDot, GSys, cache);
  constraint.calcPositionError(model, 0., Q, err, cache);
  constraint.calcVelocityError(model, 0., Q, QDot, GSys, derr, cache);
  pin.getConstraintJacobian(GSys, G);
  pin.getPositionError(err, errPin);
  pin.getVelocityError(derr, derrPin);
  pin.getBaumgarteStabilizationForces(errPin, derrPin, stab);
  Vector2d coefficients;
  pin.getBaumgarteStabilizationParameters(coefficients);
  // gamma_stab = -2 alpha derr - beta^2 err with alpha = beta = 1 / 0.05 s.
  const double expected = -2. * 20. * -1. - 400. * 0.2;
  if (G(0, 0) != 1. || errPin[0] != 0.2 || derrPin[0] != -1. ||
      std::abs(stab[0] - expected) > 1e-9 || coefficients[0] != 20. ||
      std::string(pin.getName()) != "pin" || pin.getUserDefinedId() != 7 ||
      pin.getConstraintType() != ConstraintTypeCustom || pin.getConstraintSize() != 1 ||
      pin.getConstraintIndex() != 2 || !pin.isBaumgarteStabilizationEnabled() ||
      !pin.getPositionLevelError(0))
    return 1;
  std::cout << "rbdl/Constraint.h: ok" << std::endl;
  return 0;
}
