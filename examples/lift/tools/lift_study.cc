// lift-study: predicts the stoop lift of the 15 kg box by optimal control
// (lift-model.md §7), with or without the exoskeleton.
//
//   lift-study [--case human|exo] [--solver ipopt|slsqp] [--quick] [--intervals N1,N2,N3]
//              [--tolerance 1e-8] [--max-iterations N] [--time-limit S]
//              [--warm-start DIR] [--out DIR] [--no-plots]
#include "lift/lift_ocp.h"
#include "lift/output.h"
#include "lift/simulation.h"

#include <ocp/nlp.h>
#include <rbdl/rbdl_errors.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <sstream>

using namespace sinew::lift;
using namespace sinew;

namespace {

const double kDeg = 180. / M_PI;

int usage(const std::string& message) {
  std::cerr << "lift-study: " << message << "\n"
            << "usage: lift-study [--case human|exo] [--solver ipopt|slsqp] [--quick]\n"
            << "                  [--intervals N1,N2,N3] [--tolerance 1e-8] [--max-iterations N]\n"
            << "                  [--time-limit S] [--warm-start DIR] [--out DIR] [--no-plots]\n";
  return 2;
}

/// Reads a solution written by a previous run (nodes.csv) as a warm start.
ocp::ShootingTrajectory readWarmStart(const std::string& dir,
                                      const ocp::MultipleShootingProblem& problem, int nx, int nu) {
  const MatrixNd nodes = readNumericCsv(dir + "/nodes.csv", 0, 1);
  const MatrixNd durations = readNumericCsv(dir + "/durations.csv", 3, 1);
  if (nodes.rows() != problem.nodeCount() || nodes.cols() != 3 + nx + nu) {
    std::ostringstream msg;
    msg << dir << "/nodes.csv: expected " << problem.nodeCount() << " rows of " << 3 + nx + nu
        << " columns (this grid and case), got " << nodes.rows() << " x " << nodes.cols();
    throw RigidBodyDynamics::Errors::RBDLFileParseError(msg.str());
  }
  ocp::ShootingTrajectory t;
  for (Eigen::Index k = 0; k < nodes.rows(); ++k) {
    t.states.push_back(nodes.row(k).segment(3, nx).transpose());
    t.controls.push_back(nodes.row(k).segment(3 + nx, nu).transpose());
  }
  t.durations = {durations(0, 0), durations(0, 1), durations(0, 2)};
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  std::string case_name = "human", solver = "ipopt", out_dir, warm_start;
  LiftOcpSettings settings;
  ocp::SolverOptions solver_options;
  bool plots = true, quick = false;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      const bool has_value = i + 1 < argc;
      if (arg == "--case" && has_value)
        case_name = argv[++i];
      else if (arg == "--solver" && has_value)
        solver = argv[++i];
      else if (arg == "--quick")
        quick = true;
      else if (arg == "--intervals" && has_value) {
        std::stringstream list(argv[++i]);
        std::string item;
        for (int p = 0; p < 3; ++p) {
          if (!std::getline(list, item, ',')) return usage("--intervals needs N1,N2,N3");
          settings.intervals[static_cast<size_t>(p)] =
              static_cast<int>(parseNumber(arg, item.c_str()));
        }
      } else if (arg == "--tolerance" && has_value)
        settings.tolerance = parseNumber(arg, argv[++i]);
      else if (arg == "--max-iterations" && has_value)
        solver_options.max_iterations = static_cast<int>(parseNumber(arg, argv[++i]));
      else if (arg == "--time-limit" && has_value)
        solver_options.max_seconds = parseNumber(arg, argv[++i]);
      else if (arg == "--warm-start" && has_value)
        warm_start = argv[++i];
      else if (arg == "--out" && has_value)
        out_dir = argv[++i];
      else if (arg == "--no-plots")
        plots = false;
      else
        return usage("unknown or incomplete argument '" + arg + "'");
    }
    settings.which = parseCase(case_name);
    if (quick)
      settings.intervals = {3, 3, 3}, settings.tolerance = std::max(settings.tolerance, 1e-6);
    if (out_dir.empty()) out_dir = std::string("lift-study-") + caseName(settings.which);

    const LiftShootingSystem system(settings.which, settings.intervals);
    ocp::ShootingOptions shooting;
    shooting.integrator.absolute_tolerance = shooting.integrator.relative_tolerance =
        settings.tolerance;
    shooting.threads = settings.threads;
    ocp::MultipleShootingProblem problem(system, liftPhases(settings), shooting);
    const int nx = system.stateSize(), nu = system.controlSize();
    problem.setInitialGuess(warm_start.empty() ? liftInitialGuess(problem, system.model())
                                               : readWarmStart(warm_start, problem, nx, nu));
    StagedFolder out(out_dir);
    std::cout << "Lift study, case " << caseName(settings.which) << ", solver " << solver << ": "
              << settings.intervals[0] << "/" << settings.intervals[1] << "/"
              << settings.intervals[2] << " intervals, " << problem.variableCount()
              << " variables, " << problem.constraintCount() << " constraints, RKF45 tolerance "
              << settings.tolerance
              << (warm_start.empty() ? ", naive guess (§7.7)" : ", warm start from " + warm_start)
              << "\n";
    std::cout << " iter        cost    violation       step   time [s]" << std::endl;
    solver_options.progress = [](const ocp::IterationInfo& it) {
      std::cout << std::setw(5) << it.iteration << std::scientific << std::setprecision(4)
                << std::setw(12) << it.objective << std::setw(13) << it.constraint_violation
                << std::setw(11) << it.step << std::fixed << std::setprecision(1) << std::setw(10)
                << it.seconds << std::endl;
    };
    const ocp::SolverResult r = ocp::solve(solver, problem, solver_options);
    const ocp::ShootingTrajectory t = problem.decode(r.x);
    std::cout << std::defaultfloat << "Solver: " << r.message << "; " << r.iterations
              << " iterations, " << r.seconds << " s; cost " << r.objective << ", max violation "
              << r.max_constraint_violation << ", KKT residual " << r.kkt_residual
              << (r.converged ? " (converged)" : " (NOT converged)") << "\n";

    // Node quantities.
    LiftShootingSystem evaluator(system);
    const LiftModel& lift = evaluator.model();
    const Coordinates& c = lift.coordinates();
    std::vector<std::string> header = {"phase", "node", "t"};
    const std::vector<std::string> names = lift.coordinateNames();
    for (const std::string& n : names)
      header.push_back("q_" + n);
    for (const std::string& n : names)
      header.push_back("qdot_" + n);
    for (const JointMtg& m : evaluator.muscles().mtgs()) {
      std::string n = "a_" + m.name;
      for (char& ch : n)
        if (ch == ' ') ch = '_';
      header.push_back(n);
    }
    if (lift.hasExo()) header.insert(header.end(), {"u_hip_motor", "u_lumbar_motor"});
    std::vector<std::string> force_header = {"t"};
    for (const std::string& n : names)
      force_header.push_back("tau_" + n);
    force_header.insert(
        force_header.end(),
        {"heel_x", "heel_z", "toe_z", "grip_x", "grip_z", "proximal_x", "weld_fx", "weld_fz",
         "weld_my", "exo_pelvis_normal", "exo_pelvis_shear", "exo_pelvis_moment",
         "exo_thigh_normal", "exo_thigh_shear", "exo_thigh_moment", "exo_trunk_normal",
         "exo_trunk_shear", "exo_trunk_moment"});
    std::vector<std::vector<double>> node_rows, force_rows;
    double peak_lumbar = -1e9, peak_l5s1 = 0., peak_knee = -1e9, peak_hip = -1e9,
           peak_knee_torque = 0., hip_motor_min = 1e9, hip_motor_max = -1e9, lumbar_motor_min = 1e9,
           lumbar_motor_max = -1e9, hip_motor_speed = 0., hip_motor_torque = 0.,
           lumbar_motor_torque = 0.;
    std::array<PlanarWrench, 3> peak_interaction;
    for (int k = 0; k < problem.nodeCount(); ++k) {
      const ocp::NodeInfo info = problem.nodeInfo(k, t.durations);
      const VectorNd& x = t.states[static_cast<size_t>(k)];
      const VectorNd& u = t.controls[static_cast<size_t>(k)];
      const LiftNodeState s = evaluator.evaluateNode(info.phase, x, u);
      std::vector<double> row = {static_cast<double>(info.phase + 1), static_cast<double>(k),
                                 info.time};
      row.insert(row.end(), x.data(), x.data() + nx);
      row.insert(row.end(), u.data(), u.data() + nu);
      node_rows.push_back(row);
      std::vector<double> frow = {info.time};
      frow.insert(frow.end(), s.tau.data(), s.tau.data() + s.tau.size());
      const PhaseForces& f = s.forces;
      frow.insert(frow.end(), {f.heel.fx, f.heel.fz, f.toe_z, f.grip.fx, f.grip.fz, f.proximal_x,
                               f.hand_weld.fx, f.hand_weld.fz, f.hand_weld.my});
      for (const PlanarWrench& w : f.exo_interaction)
        frow.insert(frow.end(), {w.fx, w.fz, w.my});
      force_rows.push_back(frow);
      peak_lumbar = std::max(peak_lumbar, (s.q[c.lumbar1] + s.q[c.lumbar2]) * kDeg);
      peak_l5s1 = std::min(peak_l5s1, s.tau[c.lumbar1]);
      peak_knee = std::max(peak_knee, s.q[c.knee] * kDeg);
      peak_hip = std::max(peak_hip, -s.q[c.hip] * kDeg);
      if (std::fabs(s.tau[c.knee]) > std::fabs(peak_knee_torque)) peak_knee_torque = s.tau[c.knee];
      if (lift.hasExo()) {
        hip_motor_min = std::min(hip_motor_min, s.q[c.exo_hip_motor]);
        hip_motor_max = std::max(hip_motor_max, s.q[c.exo_hip_motor]);
        lumbar_motor_min = std::min(lumbar_motor_min, s.q[c.exo_lumbar_motor]);
        lumbar_motor_max = std::max(lumbar_motor_max, s.q[c.exo_lumbar_motor]);
        hip_motor_speed = std::max(hip_motor_speed, std::fabs(s.qdot[c.exo_hip_motor]) * kDeg);
        const double th = kExoMotorPeakTorque * u[LiftMuscles::kMtgCount];
        const double tl = kExoMotorPeakTorque * u[LiftMuscles::kMtgCount + 1];
        if (std::fabs(th) > std::fabs(hip_motor_torque)) hip_motor_torque = th;
        if (std::fabs(tl) > std::fabs(lumbar_motor_torque)) lumbar_motor_torque = tl;
        for (int w = 0; w < 3; ++w) {
          PlanarWrench& p = peak_interaction[static_cast<size_t>(w)];
          const PlanarWrench& v = f.exo_interaction[static_cast<size_t>(w)];
          if (std::fabs(v.fx) > std::fabs(p.fx)) p.fx = v.fx;
          if (std::fabs(v.fz) > std::fabs(p.fz)) p.fz = v.fz;
          if (std::fabs(v.my) > std::fabs(p.my)) p.my = v.my;
        }
      }
    }
    writeCsv(out.file("nodes.csv"), header, node_rows);
    writeCsv(out.file("forces.csv"), force_header, force_rows);
    writeCsv(out.file("durations.csv"), {"h1", "h2", "h3"}, {t.durations});

    JsonObject s;
    s.add("case", std::string(caseName(settings.which)))
        .add("solver", solver)
        .add("intervals", std::vector<double>{static_cast<double>(settings.intervals[0]),
                                              static_cast<double>(settings.intervals[1]),
                                              static_cast<double>(settings.intervals[2])})
        .add("variables", static_cast<double>(problem.variableCount()))
        .add("constraints", static_cast<double>(problem.constraintCount()))
        .add("converged", r.converged)
        .add("solver_message", r.message)
        .add("iterations", static_cast<double>(r.iterations))
        .add("solve_seconds", r.seconds)
        .add("cost", r.objective)
        .add("max_constraint_violation", r.max_constraint_violation)
        .add("kkt_residual", r.kkt_residual)
        .add("phase_durations_s", t.durations)
        .add("peak_lumbar_flexion_deg", peak_lumbar)
        .add("peak_l5s1_extension_moment_Nm", peak_l5s1)
        .add("peak_knee_flexion_deg", peak_knee)
        .add("peak_hip_flexion_deg", peak_hip)
        .add("peak_knee_torque_Nm", peak_knee_torque);
    if (lift.hasExo()) {
      JsonObject motor, interaction;
      motor.add("hip", hip_motor_torque).add("lumbar", lumbar_motor_torque);
      const char* segment[3] = {"pelvis", "thigh", "trunk"};
      for (int w = 0; w < 3; ++w) {
        JsonObject o;
        const PlanarWrench& p = peak_interaction[static_cast<size_t>(w)];
        o.add("normal_N", p.fx).add("shear_N", p.fz).add("moment_Nm", p.my);
        interaction.add(segment[w], o);
      }
      s.add("hip_motor_rotation_range_deg", (hip_motor_max - hip_motor_min) * kDeg)
          .add("lumbar_motor_rotation_range_deg", (lumbar_motor_max - lumbar_motor_min) * kDeg)
          .add("hip_motor_peak_speed_deg_s", hip_motor_speed)
          .add("motor_peak_torque_Nm", motor)
          .add("interaction", interaction);
    }
    s.add("values_at", std::string("shooting nodes"));
    if (plots) runPlotScript("study", out.file(""));
    writeTextFile(out.file("summary.json"), s.str() + "\n");
    out.commit();
    std::cout << "Wrote " << out_dir << "/summary.json, nodes.csv, forces.csv, durations.csv"
              << (plots ? ", *.png" : "") << "\n";
    return r.converged ? 0 : 3;
  } catch (const std::exception& e) {
    std::cerr << "lift-study: error: " << e.what() << "\n";
    return 1;
  }
}
