// lift-study: predicts the stoop lift of the 15 kg box by optimal control
// (lift-model.md §7), with or without the exoskeleton.
//
//   lift-study [--case human|exo] [--solver ipopt|slsqp] [--formulation full|compact]
//              [--quick] [--intervals N1,N2,N3]
//              [--tolerance 1e-8] [--max-iterations N] [--time-limit S]
//              [--cost-scale C] [--warm-start DIR] [--out DIR] [--no-plots]
//              [--lumbar-coupling dynamics|nodes] [--authors-boundary-conditions]
//              [--data DIR] [--compare-with DIR] [--ipopt-print-level N]
//              [--guess naive|static] [--help] [--version]
#include "lift/analysis.h"
#include "lift/compact_ocp.h"
#include "lift/data_paths.h"
#include "lift/lift_ocp.h"
#include "lift/output.h"
#include "lift/simulation.h"

#include <ocp/nlp.h>
#include <rbdl/rbdl_errors.h>

#include "sinew_cli.h"

#include <chrono>
#include <filesystem>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>

using namespace sinew::lift;
using namespace sinew;
using RigidBodyDynamics::Model;
using RigidBodyDynamics::Math::Vector3d;

namespace {

const double kDeg = 180. / M_PI;

/// Every command-line choice of a study; `addOptions` declares them all, so a
/// new option is one member here and one line there.
struct StudyOptions {
  std::string case_name = "human", solver = "ipopt", formulation, guess = "naive";
  std::string out_dir, warm_start, compare_with, data_dir, lumbar_coupling = "dynamics";
  std::vector<int> intervals;              // empty: the formulation's default grid
  double tolerance = 0., cost_scale = 0.;  // 0: not given (the default of --quick / the solver)
  double time_limit = 0.;                  // 0: no limit
  int max_iterations = 0;                  // 0: the solver's default
  int ipopt_print_level = -1;              // -1: the solver's default
  bool quick = false, no_plots = false, authors_boundary_conditions = false;
};

/// Intervals of one phase at most: bounds the problem's size (and memory) well
/// above the grids the study uses.
constexpr int kMaxIntervalsPerPhase = 1000;

void addOptions(CLI::App& app, StudyOptions& o) {
  namespace cli = sinew::cli;
  app.add_option("--case", o.case_name, "human or exo (default human)");
  app.add_option("--solver", o.solver, "ipopt or slsqp (default ipopt)");
  app.add_option("--formulation", o.formulation,
                 "full or compact (default: full with Ipopt, compact with SLSQP)")
      ->check(cli::oneOf({"full", "compact"}));
  app.add_flag("--quick", o.quick, "RKF45 tolerance 1e-6 instead of 1e-8 (unless --tolerance)");
  app.add_option("--intervals", o.intervals, "shooting intervals of the three phases, N1,N2,N3")
      ->delimiter(',')
      ->expected(3)
      ->check(cli::integerIn(1, kMaxIntervalsPerPhase));
  app.add_option("--tolerance", o.tolerance, "RKF45 tolerance (default 1e-8)")
      ->check(cli::positiveNumber());
  app.add_option("--max-iterations", o.max_iterations, "solver iterations at most")
      ->check(cli::integerIn(1, std::numeric_limits<int>::max()));
  app.add_option("--time-limit", o.time_limit, "solve time at most, s")
      ->check(cli::positiveNumber());
  app.add_option("--cost-scale", o.cost_scale, "divide the cost by C (default: the solver's)")
      ->check(cli::positiveNumber());
  app.add_option("--warm-start", o.warm_start, "start from the nodes.csv of an earlier run's DIR");
  app.add_option("--out", o.out_dir, "result folder (default lift-study-<case>)");
  app.add_flag("--no-plots", o.no_plots, "write no PNG plots");
  app.add_option("--ipopt-print-level", o.ipopt_print_level, "Ipopt's print level")
      ->check(cli::integerIn(0, 12));
  app.add_option("--guess", o.guess, "naive or static initial guess (default naive)")
      ->check(cli::oneOf({"naive", "static"}));
  app.add_option(
      "--data", o.data_dir,
      "the recorded trial (data/stoop2) or the data folder holding it, for recorded.csv");
  app.add_option("--compare-with", o.compare_with, "plot against the results in DIR");
  app.add_option("--lumbar-coupling", o.lumbar_coupling,
                 "the lumbar coupling as a row of the dynamics or at the nodes (default dynamics)")
      ->check(cli::oneOf({"dynamics", "nodes"}));
  app.add_flag("--authors-boundary-conditions", o.authors_boundary_conditions,
               "the boundary conditions of the authors' solution files");
}

/// Reads a solution written by a previous run (nodes.csv) as a warm start. A
/// human-only solution also starts the exo case: the exo coordinates are
/// assembled onto each node's pose (§4.3), exo velocities and motors start at 0.
ocp::ShootingTrajectory readWarmStart(const std::string& dir,
                                      const ocp::MultipleShootingProblem& problem,
                                      const LiftModel& lift, int nx, int nu) {
  const MatrixNd nodes = readNumericCsv(dir + "/nodes.csv", 0, 1);
  const MatrixNd durations = readNumericCsv(dir + "/durations.csv", 3, 1);
  const int human_nx = 30, human_nu = LiftMuscles::kMtgCount;
  const bool from_human = lift.hasExo() && nodes.rows() == problem.nodeCount() &&
                          nodes.cols() == 3 + human_nx + human_nu;
  if (nodes.rows() != problem.nodeCount() || (nodes.cols() != 3 + nx + nu && !from_human)) {
    std::ostringstream msg;
    msg << dir << "/nodes.csv: expected " << problem.nodeCount() << " rows of " << 3 + nx + nu
        << " columns (this grid and case), got " << nodes.rows() << " x " << nodes.cols();
    throw RigidBodyDynamics::Errors::RBDLFileParseError(msg.str());
  }
  ocp::ShootingTrajectory t;
  for (Eigen::Index k = 0; k < nodes.rows(); ++k) {
    if (from_human) {
      const int n = nx / 2;
      VectorNd x = VectorNd::Zero(nx), u = VectorNd::Zero(nu);
      const VectorNd q_human = nodes.row(k).segment(3, 15).transpose();
      const VectorNd qdot_human = nodes.row(k).segment(18, 15).transpose();
      if (k == 0) {
        x.head(n) = lift.startPose();
      } else {
        try {
          x.head(n) = lift.assembleExo(lift.fromHumanOnly(q_human));
        } catch (const RigidBodyDynamics::Errors::RBDLError&) {
          x.head(n) = lift.exoGuess(lift.fromHumanOnly(q_human));  // welds not closable
        }
      }
      x.tail(n) = lift.fromHumanOnly(qdot_human);
      u.head(human_nu) = nodes.row(k).segment(3 + human_nx, human_nu).transpose();
      t.states.push_back(x);
      t.controls.push_back(u);
    } else {
      t.states.push_back(nodes.row(k).segment(3, nx).transpose());
      t.controls.push_back(nodes.row(k).segment(3 + nx, nu).transpose());
    }
  }
  t.durations = {durations(0, 0), durations(0, 1), durations(0, 2)};
  return t;
}

/// Appends tau, then the force columns of forces.csv and trajectory.csv
/// (heel_x ... weld_my, then normal, shear, moment of each exo interface).
void appendTorquesAndForces(const LiftNodeState& s, std::vector<double>& row) {
  row.insert(row.end(), s.tau.data(), s.tau.data() + s.tau.size());
  const PhaseForces& f = s.forces;
  row.insert(row.end(), {f.heel.fx, f.heel.fz, f.toe_z, f.grip.fx, f.grip.fz, f.proximal_x,
                         f.hand_weld.fx, f.hand_weld.fz, f.hand_weld.my});
  for (const PlanarWrench& w : f.exo_interaction)
    row.insert(row.end(), {w.fx, w.fz, w.my});
}

/// Net moment across L5/S1 (N m): the lumbar-1 joint torque plus, when the
/// lumbar coupling is a row of the dynamics, its torque pair (zero at nodes).
double l5s1Moment(const LiftShootingSystem& system, int phase, const LiftNodeState& s) {
  const int row = system.phaseConstraints(phase).rows.lumbar_coupling;
  return s.tau[system.model().coordinates().lumbar1] + (row >= 0 ? s.lambda[row] : 0.);
}

/// The recorded subject's lift (inverse dynamics of the stoop2 trial) as
/// recorded.csv for the comparison plots; skipped with a note without the data.
void writeRecordedLift(const std::string& data_option, const std::string& path) {
  std::string data_dir;
  try {
    data_dir = findTrialDirectory(data_option);
  } catch (const RigidBodyDynamics::Errors::RBDLInvalidFileError& e) {
    std::cout << "No recorded trial (" << e.what() << "): recorded.csv not written\n";
    return;
  }
  if (!std::filesystem::exists(data_dir + "/q_stoop2.csv")) {
    std::cout << "No recorded trial at " << data_dir << " (--data): recorded.csv not written\n";
    return;
  }
  const LiftModel human(Case::HumanOnly);
  const LiftMuscles muscles(human);
  const RecordedLiftAnalysis r = analyseRecordedLift(human, muscles, loadStoop2(data_dir));
  std::vector<std::string> header = {"t"};
  for (const char* prefix : {"q_", "tau_"})
    for (const std::string& n : human.coordinateNames())
      header.push_back(prefix + n);
  std::vector<std::vector<double>> rows;
  for (size_t i = 0; i < r.time.size(); ++i) {
    std::vector<double> row = {r.time[i]};
    row.insert(row.end(), r.q[i].data(), r.q[i].data() + r.q[i].size());
    row.insert(row.end(), r.tau[i].data(), r.tau[i].data() + r.tau[i].size());
    rows.push_back(row);
  }
  writeCsv(path, header, rows);
}

}  // namespace

int main(int argc, char** argv) {
  StudyOptions o;
  CLI::App app(
      "Predicts the stoop lift of the 15 kg box by optimal control, with or without the "
      "exoskeleton.",
      "lift-study");
  sinew::cli::addCommonOptions(app);
  addOptions(app, o);
  if (const int status = sinew::cli::parse(app, argc, argv); status >= 0) return status;
  std::string case_name = o.case_name, solver = o.solver, out_dir = o.out_dir,
              warm_start = o.warm_start, compare_with = o.compare_with, formulation = o.formulation,
              data_dir = o.data_dir;
  LiftOcpSettings settings;
  ocp::SolverOptions solver_options;
  double cost_scale = o.cost_scale;  // 0: the solver's default
  const bool plots = !o.no_plots, quick = o.quick, static_guess = o.guess == "static",
             tolerance_given = o.tolerance > 0., intervals_given = !o.intervals.empty(),
             max_iterations_given = o.max_iterations > 0;
  if (intervals_given)
    for (size_t p = 0; p < 3; ++p)
      settings.intervals[p] = o.intervals[p];
  if (tolerance_given) settings.tolerance = o.tolerance;
  if (max_iterations_given) solver_options.max_iterations = o.max_iterations;
  if (o.time_limit > 0.) solver_options.max_seconds = o.time_limit;
  if (o.ipopt_print_level >= 0) solver_options.ipopt_print_level = o.ipopt_print_level;
  settings.formulation.lumbar_coupling_in_dynamics = o.lumbar_coupling == "dynamics";
  if (o.authors_boundary_conditions) settings.formulation.authors_boundary_conditions = true;
  try {
    settings.which = parseCase(case_name);
    // --quick: RKF45 1e-6 instead of the paper's 1e-8 (unless --tolerance is
    // given), on the paper's grid. Coarser grids (3/3/3, 5/4/5, 8/6/8) stalled at
    // infeasible points from the naive guess; tolerances above 1e-6 make the NLP
    // functions noisy through the adaptive step sequence and Ipopt stalls.
    if (quick && !tolerance_given) settings.tolerance = 1e-6;
    if (out_dir.empty()) out_dir = std::string("lift-study-") + caseName(settings.which);
    if (compare_with.empty()) {
      // The other case's results next to ours, if a previous run left them.
      const std::filesystem::path sibling =
          std::filesystem::path(out_dir).parent_path() /
          (std::string("lift-study-") +
           caseName(settings.which == Case::HumanOnly ? Case::WithExo : Case::HumanOnly));
      if (std::filesystem::exists(sibling / "summary.json")) compare_with = sibling.string();
    }

    // SLSQP is dense: it solves the compact formulation unless told otherwise.
    if (formulation.empty()) formulation = solver == "slsqp" ? "compact" : "full";
    const bool compact = formulation == "compact";
    if (compact && !intervals_given) settings.intervals = kCompactIntervals;
    // SLSQP's iterations are NLopt's function evaluations (line-search trials included).
    if (solver == "slsqp" && !max_iterations_given) solver_options.max_iterations = 20000;
    std::unique_ptr<CompactLiftSystem> compact_system;
    std::unique_ptr<LiftShootingSystem> full_system;
    if (compact)
      compact_system = std::make_unique<CompactLiftSystem>(settings.which, settings.intervals,
                                                           settings.formulation);
    else
      full_system = std::make_unique<LiftShootingSystem>(settings.which, settings.intervals,
                                                         settings.formulation);
    const ocp::ShootingSystem& system =
        compact ? static_cast<const ocp::ShootingSystem&>(*compact_system) : *full_system;
    const LiftShootingSystem& spec_system = compact ? compact_system->fullSystem() : *full_system;
    ocp::ShootingOptions shooting;
    shooting.integrator.absolute_tolerance = shooting.integrator.relative_tolerance =
        settings.tolerance;
    shooting.threads = settings.threads;
    const std::vector<ocp::PhaseSpec> phases = liftPhases(settings);
    // SLSQP's quasi-Newton matrix starts as the identity; unscaled, the cost's
    // curvature in the activations is 0.07 of it, and SLSQP had not converged
    // from the naive guess in 60 min. Divided by half that curvature (at the
    // guessed durations), the activations' block starts at twice the identity.
    // In 30-minute trials the full curvature stalled at a worse point (cost
    // 0.23596) and 0.43 of it reached the optimum (README). Ipopt: unscaled.
    if (cost_scale == 0. && solver == "slsqp") {
      std::vector<double> durations;
      std::vector<int> intervals;
      for (const ocp::PhaseSpec& p : phases)
        durations.push_back(p.duration_guess), intervals.push_back(p.intervals);
      cost_scale = 0.5 * meanActivationCurvature(durations, intervals);
    }
    if (cost_scale > 0.) shooting.cost_scale = cost_scale;
    ocp::MultipleShootingProblem problem(system, phases, shooting);
    // Guesses and warm starts are full states (nodes.csv is always written in
    // the spec model's coordinates); the compact formulation keeps its part.
    const int nx = 2 * static_cast<int>(spec_system.model().dofCount()), nu = system.controlSize();
    ocp::ShootingTrajectory guess =
        warm_start.empty() ? liftInitialGuess(problem, spec_system.model(), static_guess)
                           : readWarmStart(warm_start, problem, spec_system.model(), nx, nu);
    if (compact)
      for (VectorNd& x : guess.states)
        x = compact_system->reducedState(x);
    problem.setInitialGuess(guess);
    StagedFolder out(out_dir, "lift-study");
    std::cout << "Lift study, case " << caseName(settings.which) << ", solver " << solver << ", "
              << formulation << " formulation: " << settings.intervals[0] << "/"
              << settings.intervals[1] << "/" << settings.intervals[2] << " intervals, "
              << problem.variableCount() << " variables, " << problem.constraintCount()
              << " constraints, RKF45 tolerance " << settings.tolerance
              << (warm_start.empty() ? ", naive guess (§7.7)" : ", warm start from " + warm_start)
              << ", cost divided by " << shooting.cost_scale << "\n";
    std::cout << " iter        cost    violation       step   time [s]" << std::endl;
    // The solvers see the cost divided by cost_scale; we print and save the cost.
    const double cost_unit = shooting.cost_scale;
    solver_options.progress = [cost_unit](const ocp::IterationInfo& it) {
      std::cout << std::setw(5) << it.iteration << std::scientific << std::setprecision(4)
                << std::setw(12) << it.objective * cost_unit << std::setw(13)
                << it.constraint_violation << std::setw(11) << it.step << std::fixed
                << std::setprecision(1) << std::setw(10) << it.seconds << std::endl;
    };
    const ocp::SolverResult r = ocp::solve(solver, problem, solver_options);
    const ocp::ShootingTrajectory t = problem.decode(r.x);
    std::cout << std::defaultfloat << std::setprecision(6) << "Solver: " << r.message << "; "
              << r.iterations << " iterations, " << r.seconds << " s; cost "
              << r.objective * cost_unit << ", max violation " << r.max_constraint_violation
              << ", KKT residual " << r.kkt_residual
              << (r.converged ? " (converged)" : " (NOT converged)") << "\n";

    // Node quantities.
    LiftShootingSystem evaluator(spec_system);
    std::unique_ptr<CompactLiftSystem> reconstruction =
        compact ? std::make_unique<CompactLiftSystem>(*compact_system) : nullptr;
    // The spec model's state of a node or sample state of the solution.
    const auto fullState = [&](int phase, const VectorNd& x) {
      return compact ? reconstruction->fullState(phase, x) : x;
    };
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
      const VectorNd x = fullState(info.phase, t.states[static_cast<size_t>(k)]);
      const VectorNd& u = t.controls[static_cast<size_t>(k)];
      const LiftNodeState s = evaluator.evaluateNode(info.phase, x, u);
      std::vector<double> row = {static_cast<double>(info.phase + 1), static_cast<double>(k),
                                 info.time};
      row.insert(row.end(), x.data(), x.data() + nx);
      row.insert(row.end(), u.data(), u.data() + nu);
      node_rows.push_back(row);
      std::vector<double> frow = {info.time};
      appendTorquesAndForces(s, frow);
      force_rows.push_back(frow);
    }

    // Dense samples: each interval integrated from its node, `kSamples` per interval.
    constexpr int kSamples = 10;
    LiftModel kinematics(settings.which);
    Model& km = kinematics.mutableModel();
    const std::vector<std::pair<std::string, std::pair<unsigned int, Vector3d>>> stick = {
        {"toe", {lift.foot, points::toe}},
        {"heel", {lift.foot, points::heel}},
        {"ankle", {lift.foot, Vector3d::Zero()}},
        {"knee", {lift.shank, Vector3d::Zero()}},
        {"hip", {lift.thigh, Vector3d::Zero()}},
        {"lumbar1", {lift.middle_trunk, Vector3d::Zero()}},
        {"lumbar2", {lift.upper_trunk, Vector3d::Zero()}},
        {"neck", {lift.head, Vector3d::Zero()}},
        {"head", {lift.head, Vector3d(0., 0., 0.22)}},  // schematic head top
        {"shoulder", {lift.upper_arm, Vector3d::Zero()}},
        {"elbow", {lift.lower_arm, Vector3d::Zero()}},
        {"wrist", {lift.hand, Vector3d::Zero()}},
        {"grip", {lift.hand, points::grip}},
        {"box1", {lift.box, Vector3d(-0.125, 0., -0.125)}},  // §3 sagittal outline
        {"box2", {lift.box, Vector3d(0.125, 0., -0.125)}},
        {"box3", {lift.box, Vector3d(0.125, 0., 0.225)}},
        {"box4", {lift.box, Vector3d(-0.125, 0., 0.225)}},
        {"exo_pelvis", {lift.exo_pelvis_module, Vector3d::Zero()}},
        {"exo_thigh", {lift.exo_thigh_module, Vector3d::Zero()}},
        {"exo_trunk", {lift.exo_torso_module, Vector3d::Zero()}}};
    const size_t stick_points = lift.hasExo() ? stick.size() : stick.size() - 3;
    std::vector<std::string> trajectory_header = {"t", "phase"};
    trajectory_header.insert(trajectory_header.end(), header.begin() + 3, header.end());
    trajectory_header.insert(trajectory_header.end(), force_header.begin() + 1, force_header.end());
    for (size_t p = 0; p < stick_points; ++p)
      trajectory_header.insert(trajectory_header.end(),
                               {"px_" + stick[p].first, "pz_" + stick[p].first});
    std::vector<std::vector<double>> trajectory_rows;
    for (int k = 0; k < problem.intervalCount(); ++k) {
      const ocp::NodeInfo info = problem.nodeInfo(k, t.durations);
      const auto samples = problem.integrateInterval(t, k, kSamples);
      const bool last_interval = k + 1 == problem.intervalCount();
      for (int j = 0; j <= kSamples; ++j) {
        if (j == kSamples && !last_interval) break;  // the next interval's first sample
        const double w = static_cast<double>(j) / kSamples;
        const VectorNd x = fullState(info.phase, samples[static_cast<size_t>(j)].second);
        const VectorNd u = (1. - w) * t.controls[static_cast<size_t>(k)] +
                           w * t.controls[static_cast<size_t>(k) + 1];
        const LiftNodeState s = evaluator.evaluateNode(info.phase, x, u);
        const PhaseForces& f = s.forces;
        std::vector<double> row = {samples[static_cast<size_t>(j)].first,
                                   static_cast<double>(info.phase + 1)};
        row.insert(row.end(), x.data(), x.data() + nx);
        row.insert(row.end(), u.data(), u.data() + nu);
        appendTorquesAndForces(s, row);
        for (size_t p = 0; p < stick_points; ++p) {
          const Vector3d r = CalcBodyToBaseCoordinates(km, s.q, stick[p].second.first,
                                                       stick[p].second.second, p == 0);
          row.insert(row.end(), {r.x(), r.z()});
        }
        trajectory_rows.push_back(row);
        peak_lumbar = std::max(peak_lumbar, (s.q[c.lumbar1] + s.q[c.lumbar2]) * kDeg);
        peak_l5s1 = std::min(peak_l5s1, l5s1Moment(evaluator, info.phase, s));
        peak_knee = std::max(peak_knee, s.q[c.knee] * kDeg);
        peak_hip = std::max(peak_hip, -s.q[c.hip] * kDeg);
        if (std::fabs(s.tau[c.knee]) > std::fabs(peak_knee_torque))
          peak_knee_torque = s.tau[c.knee];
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
    }
    writeCsv(out.file("nodes.csv"), header, node_rows);
    writeCsv(out.file("trajectory.csv"), trajectory_header, trajectory_rows);
    writeCsv(out.file("forces.csv"), force_header, force_rows);
    writeCsv(out.file("durations.csv"), {"h1", "h2", "h3"}, {t.durations});

    JsonObject s;
    s.add("case", std::string(caseName(settings.which)))
        .add("solver", solver)
        .add("formulation", formulation)
        .add("intervals", std::vector<double>{static_cast<double>(settings.intervals[0]),
                                              static_cast<double>(settings.intervals[1]),
                                              static_cast<double>(settings.intervals[2])})
        .add("variables", static_cast<double>(problem.variableCount()))
        .add("constraints", static_cast<double>(problem.constraintCount()))
        .add("converged", r.converged)
        .add("solver_message", r.message)
        .add("iterations", static_cast<double>(r.iterations))
        .add("solve_seconds", r.seconds)
        .add("cost", r.objective * cost_unit)
        .add("cost_scale", cost_unit)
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
    s.add("values_at", "trajectory.csv samples (" + std::to_string(kSamples) + " per interval)");
    writeTextFile(out.file("summary.json"), s.str() + "\n");
    writeRecordedLift(data_dir, out.file("recorded.csv"));
    if (plots)
      runPlotScript("study", out.file(""),
                    compare_with.empty() ? std::vector<std::string>{}
                                         : std::vector<std::string>{compare_with});
    // A run that did not converge (Ctrl-C, a limit) keeps an earlier converged result.
    const std::string written = out.commit(r.converged);
    if (written != out.folder())
      std::cout << "Kept the earlier converged result in " << out.folder()
                << "; this run did not converge, its results are in " << written << "\n";
    std::cout << "Wrote " << written
              << "/summary.json, trajectory.csv, nodes.csv, forces.csv, durations.csv"
              << (plots ? ", *.png" : "") << "\n";
    return r.converged ? 0 : 3;
  } catch (const std::exception& e) {
    std::cerr << "lift-study: error: " << e.what() << "\n";
    return 1;
  }
}
