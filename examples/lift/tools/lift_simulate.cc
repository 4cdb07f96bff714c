// lift-simulate: forward simulation of the constrained lift model driven by
// MTG activations, integrated with adaptive RKF45; reports constraint drift
// and energy balance.
//
//   lift-simulate [--case human|exo] [--phase bend|load|lift] [--duration S]
//                 [--static | --activation A | --controls FILE.csv]
//                 [--atol X] [--rtol X] [--sample S] [--out DIR] [--no-plots]
//                 [--help] [--version]
//
// Starts from the §2.6 start pose at rest. --static (default) holds the
// activations that keep the start pose in equilibrium (the static analysis);
// --activation A drives all 18 MTGs with A (exo motors off); --controls reads
// "t, a_1..a_18[, motor_hip, motor_lumbar]" rows after one header line.
#include "lift/analysis.h"
#include "lift/output.h"
#include "lift/simulation.h"

#include <rbdl/rbdl_errors.h>

#include "sinew_cli.h"

#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <string>

using namespace sinew::lift;

namespace {

/// Samples a simulation may write: bounds --duration / --sample, the length of
/// trajectory.csv and the memory of the run.
constexpr double kMaxSamples = 1e6;

}  // namespace

int main(int argc, char** argv) {
  std::string case_name = "human", phase_name = "bend", controls_file, out_dir = "lift-simulation";
  double activation = -1.;
  bool plots = true, no_plots = false, static_controls = false;
  SimulationOptions options;
  CLI::App app("Forward simulation of the constrained lift model driven by MTG activations.",
               "lift-simulate");
  sinew::cli::addCommonOptions(app);
  app.add_option("--case", case_name, "human or exo (default human)");
  app.add_option("--phase", phase_name, "bend, load or lift (default bend)");
  app.add_option("--duration", options.duration, "simulated time, s")
      ->check(sinew::cli::numberWhere("a number in (0, 3600]",
                                      [](double v) { return v > 0. && v <= 3600.; }))
      ->capture_default_str();
  CLI::Option* static_option = app.add_flag(
      "--static", static_controls, "hold the start pose's equilibrium activations (default)");
  CLI::Option* activation_option =
      app.add_option("--activation", activation, "drive all 18 MTGs with A (exo motors off)")
          ->check(sinew::cli::numberIn(0., 1.));
  CLI::Option* controls_option = app.add_option(
      "--controls", controls_file, "CSV of t, a_1..a_18[, motor_hip, motor_lumbar] rows");
  static_option->excludes(activation_option)->excludes(controls_option);
  activation_option->excludes(controls_option);
  app.add_option("--atol", options.integrator.absolute_tolerance, "RKF45 absolute tolerance")
      ->check(sinew::cli::positiveNumber())
      ->capture_default_str();
  app.add_option("--rtol", options.integrator.relative_tolerance, "RKF45 relative tolerance")
      ->check(sinew::cli::positiveNumber())
      ->capture_default_str();
  app.add_option("--sample", options.sample_interval, "output sample interval, s")
      ->check(sinew::cli::positiveNumber())
      ->capture_default_str();
  app.add_option("--out", out_dir, "result folder (default lift-simulation)");
  app.add_flag("--no-plots", no_plots, "write no PNG plots");
  if (const int status = sinew::cli::parse(app, argc, argv); status >= 0) return status;
  plots = !no_plots;
  if (options.duration / options.sample_interval > kMaxSamples) {
    std::cerr << "lift-simulate: error: --duration / --sample: expected at most " << kMaxSamples
              << " samples, got " << options.duration / options.sample_interval << "\n";
    return 2;
  }
  try {
    const Case which = parseCase(case_name);
    options.phase = parsePhase(phase_name);
    if (options.phase != Phase::Bend)
      throw RigidBodyDynamics::Errors::RBDLInvalidParameterError(
          "phase '" + phase_name +
          "': the start pose of §2.6 satisfies only the 'bend' constraint set (the hand does not "
          "reach the handle); later phases start from an OCP solution");

    const LiftModel model(which);
    const LiftMuscles muscles(model);
    const VectorNd q0 = model.startPose();
    const VectorNd qdot0 = VectorNd::Zero(model.dofCount());
    const int control_count = LiftMuscles::kMtgCount + (model.hasExo() ? 2 : 0);
    ControlSchedule controls = ControlSchedule::constant(VectorNd::Zero(control_count));
    std::string source;
    if (!controls_file.empty()) {
      controls = ControlSchedule::fromCsv(controls_file, control_count);
      source = controls_file;
    } else if (activation >= 0.) {
      VectorNd u = VectorNd::Zero(control_count);
      u.head(LiftMuscles::kMtgCount).setConstant(activation);
      controls = ControlSchedule::constant(u);
      source = "constant activation " + std::to_string(activation);
    } else {
      const StaticEquilibrium still = staticEquilibrium(model, muscles, Phase::Bend, q0);
      VectorNd u = VectorNd::Zero(control_count);
      u.head(LiftMuscles::kMtgCount) = still.activations;
      controls = ControlSchedule::constant(u);
      source = "static start-pose activations";
    }
    StagedFolder out(out_dir, "lift-simulate");
    std::cout << "Simulating " << caseName(which) << " model, phase " << phaseName(options.phase)
              << ", " << options.duration << " s, " << source << ", RKF45 atol "
              << options.integrator.absolute_tolerance << " rtol "
              << options.integrator.relative_tolerance << "\n";
    double next_report = 0.;
    options.progress = [&](double t, double fraction) {
      if (fraction + 1e-12 < next_report && fraction < 1.) return;
      next_report += 0.1;
      std::cout << "  t = " << std::fixed << std::setprecision(2) << t << " s (" << std::setw(3)
                << static_cast<int>(std::lround(100. * fraction)) << " %)" << std::endl;
    };
    const SimulationResult result = simulate(model, muscles, controls, q0, qdot0, options);
    const SimulationSample& last = result.samples.back();
    const auto& c = model.coordinates();
    std::cout << std::scientific << std::setprecision(3)
              << "Steps: " << result.integrator.accepted_steps << " accepted, "
              << result.integrator.rejected_steps << " rejected, "
              << result.integrator.rhs_evaluations << " dynamics evaluations\n"
              << "Max constraint drift: position " << result.max_position_drift
              << " (m|rad), velocity " << result.max_velocity_drift << " (m/s|rad/s)\n"
              << "Energy balance: max |E - E0 - W| = " << result.max_energy_error << " J\n"
              << std::fixed << std::setprecision(4) << "Final pelvis pitch "
              << last.q[c.pelvis_pitch] << " rad (start " << q0[c.pelvis_pitch]
              << "), pelvis height " << last.q[c.pelvis_z] << " m (start " << q0[c.pelvis_z]
              << ")\n";

    std::vector<std::string> header = {"t"};
    for (const std::string& n : model.coordinateNames())
      header.push_back("q_" + n);
    for (const std::string& n : model.coordinateNames())
      header.push_back("qdot_" + n);
    for (const std::string& n : model.coordinateNames())
      header.push_back("tau_" + n);
    header.insert(header.end(),
                  {"position_drift", "velocity_drift", "energy", "work", "energy_error"});
    std::vector<std::vector<double>> rows;
    for (const SimulationSample& s : result.samples) {
      std::vector<double> row = {s.t};
      for (const VectorNd* v : {&s.q, &s.qdot, &s.tau})
        row.insert(row.end(), v->data(), v->data() + v->size());
      row.insert(row.end(), {s.position_drift, s.velocity_drift, s.energy, s.work, s.energy_error});
      rows.push_back(row);
    }
    writeCsv(out.file("trajectory.csv"), header, rows);
    JsonObject summary;
    summary.add("case", std::string(caseName(which)))
        .add("phase", std::string(phaseName(options.phase)))
        .add("duration_s", options.duration)
        .add("controls", source)
        .add("absolute_tolerance", options.integrator.absolute_tolerance)
        .add("relative_tolerance", options.integrator.relative_tolerance)
        .add("accepted_steps", static_cast<double>(result.integrator.accepted_steps))
        .add("rejected_steps", static_cast<double>(result.integrator.rejected_steps))
        .add("max_position_drift", result.max_position_drift)
        .add("max_velocity_drift", result.max_velocity_drift)
        .add("max_energy_error_J", result.max_energy_error)
        .add("final_pelvis_pitch_rad", last.q[c.pelvis_pitch])
        .add("final_pelvis_z_m", last.q[c.pelvis_z]);
    if (plots) runPlotScript("simulation", out.file(""));
    writeTextFile(out.file("summary.json"), summary.str() + "\n");
    const std::string written = out.commit();
    std::cout << "Wrote " << written << "/summary.json, trajectory.csv" << (plots ? ", *.png" : "")
              << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "lift-simulate: error: " << e.what() << "\n";
    return 1;
  }
}
