// lift-analyze: the model checks of the lift study and the inverse dynamics
// of the recorded lift (data/stoop2) with the human-only model.
//
//   lift-analyze [--data DIR] [--out DIR] [--no-plots]
//
// Writes DIR/analysis.json, DIR/timeseries.csv, the two models as URDF and PNG plots (joint angles,
// joint torques, pelvis residuals, activations).
#include "lift/analysis.h"
#include "lift/data_paths.h"
#include "lift/output.h"
#include "lift/urdf_writer.h"

#include <rbdl/rbdl_errors.h>

#include "sinew_cli.h"

#include <cmath>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <string>

using namespace sinew::lift;

namespace {

const double kDeg = 180. / M_PI;

JsonObject statistics(const AbsoluteStatistics& s) {
  JsonObject o;
  o.add("mean", s.mean).add("sd", s.sd).add("peak", s.peak).add("peak_time_s", s.peak_time);
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  std::string data_option, out_dir = "lift-analysis";
  bool no_plots = false;
  CLI::App app("The model checks of the lift study and the inverse dynamics of the recorded lift.",
               "lift-analyze");
  sinew::cli::addCommonOptions(app);
  app.add_option("--data", data_option,
                 "the recorded trial (data/stoop2) or the data folder holding it "
                 "(default: $SINEW_DATA_DIR, else the installed data, else the source tree's)");
  app.add_option("--out", out_dir, "result folder (default lift-analysis)");
  app.add_flag("--no-plots", no_plots, "write no PNG plots");
  if (const int status = sinew::cli::parse(app, argc, argv); status >= 0) return status;
  const bool plots = !no_plots;
  try {
    const std::string data_dir = findTrialDirectory(data_option);
    StagedFolder out(out_dir, "lift-analyze");
    const LiftModel human(Case::HumanOnly), exo(Case::WithExo);
    const LiftMuscles muscles(human);

    // Model checks: the static start pose (§2.6), the exo welds (§4.3).
    std::cout << "Lift models: human-only " << human.dofCount() << " coordinates ("
              << human.humanMass() << " kg human + 15 kg box), with exo " << exo.dofCount()
              << " coordinates (exo " << exo.exoMass() << " kg)\n";
    const StaticEquilibrium still =
        staticEquilibrium(human, muscles, Phase::Bend, human.startPose());
    std::cout << "Static start pose (feet and box constrained):\n";
    const auto joints = human.coordinates().actuatedHumanJoints();
    JsonObject static_torques;
    for (size_t j = 0; j < joints.size(); ++j) {
      std::cout << "  " << std::setw(9) << LiftMuscles::jointNames()[j] << std::fixed
                << std::setprecision(2) << std::setw(9) << still.tau[joints[j]] << " N m\n";
      static_torques.add(LiftMuscles::jointNames()[j], still.tau[joints[j]]);
    }
    std::cout << "  heel (x, z) = (" << still.forces.heel.fx << ", " << still.forces.heel.fz
              << ") N, toe z = " << still.forces.toe_z << " N\n";
    const VectorNd exo_start = exo.startPose();

    // The recorded lift.
    std::cout << "Reading " << data_dir << " ...\n";
    const Stoop2Trial trial = loadStoop2(data_dir);
    const RecordedLiftAnalysis r = analyseRecordedLift(human, muscles, trial);
    std::cout << std::setprecision(1) << "Inverse dynamics of " << trial.rows()
              << " samples; pelvis residuals (mean +- sd, peak), lumped model vs authors':\n"
              << "  |Fx| " << r.fx.mean << " +- " << r.fx.sd << " N (" << r.fx.peak << ")   "
              << r.authors_fx.mean << " +- " << r.authors_fx.sd << " (" << r.authors_fx.peak
              << ")\n"
              << "  |Fz| " << r.fz.mean << " +- " << r.fz.sd << " N (" << r.fz.peak << ")   "
              << r.authors_fz.mean << " +- " << r.authors_fz.sd << " (" << r.authors_fz.peak
              << ")\n"
              << "  |My| " << r.my.mean << " +- " << r.my.sd << " N m (" << r.my.peak << ")   "
              << r.authors_my.mean << " +- " << r.authors_my.sd << " (" << r.authors_my.peak
              << ")\n";
    std::cout << std::setprecision(2) << "  peak lumbar flexion " << r.peak_lumbar_flexion_deg
              << " deg at " << r.peak_lumbar_flexion_time << " s (paper 14)\n"
              << "  peak L5/S1 extension moment " << r.peak_l5s1_extension_moment << " N m at "
              << r.peak_l5s1_time << " s (paper 200)\n"
              << "  peak knee flexion " << r.peak_knee_flexion_deg
              << " deg (paper 49), knee torque " << r.peak_knee_torque << " N m at "
              << r.peak_knee_torque_time << " s (paper 56)\n"
              << "  peak hip flexion " << r.peak_hip_flexion_deg << " deg, hip torque "
              << r.peak_hip_torque << " N m\n"
              << "  peak hip-extensor activation " << r.peak_hip_extensor_activation << " at "
              << r.peak_hip_extensor_activation_time << " s with the joint damping of eq. 6, "
              << r.peak_hip_extensor_activation_without_damping
              << " without it (§5.5 quotes below 0.75)\n";

    JsonObject residuals, authors, peaks, activation, models, checks;
    residuals.add("fx_N", statistics(r.fx))
        .add("fz_N", statistics(r.fz))
        .add("my_Nm", statistics(r.my));
    residuals.add("three_component_mean", (r.fx.mean + r.fz.mean + r.my.mean) / 3.)
        .add("three_component_sd", (r.fx.sd + r.fz.sd + r.my.sd) / 3.);
    authors.add("fx_N", statistics(r.authors_fx))
        .add("fz_N", statistics(r.authors_fz))
        .add("my_Nm", statistics(r.authors_my));
    peaks.add("peak_lumbar_flexion_deg", r.peak_lumbar_flexion_deg)
        .add("peak_lumbar_flexion_time_s", r.peak_lumbar_flexion_time)
        .add("peak_l5s1_extension_moment_Nm", r.peak_l5s1_extension_moment)
        .add("peak_l5s1_time_s", r.peak_l5s1_time)
        .add("peak_knee_flexion_deg", r.peak_knee_flexion_deg)
        .add("peak_knee_torque_Nm", r.peak_knee_torque)
        .add("peak_knee_torque_time_s", r.peak_knee_torque_time)
        .add("peak_hip_flexion_deg", r.peak_hip_flexion_deg)
        .add("peak_hip_torque_Nm", r.peak_hip_torque);
    JsonObject per_mtg;
    for (int k = 0; k < LiftMuscles::kMtgCount; ++k)
      per_mtg.add(muscles.mtgs()[k].name, r.peak_activation[k]);
    activation.add("peak_hip_extensor", r.peak_hip_extensor_activation)
        .add("peak_hip_extensor_time_s", r.peak_hip_extensor_activation_time)
        .add("peak_hip_extensor_without_joint_damping",
             r.peak_hip_extensor_activation_without_damping)
        .add("peak_per_mtg", per_mtg);
    models.add("human_only_coordinates", static_cast<double>(human.dofCount()))
        .add("with_exo_coordinates", static_cast<double>(exo.dofCount()))
        .add("human_mass_kg", human.humanMass())
        .add("exo_mass_kg", exo.exoMass());
    JsonObject forces;
    forces.add("heel_x_N", still.forces.heel.fx)
        .add("heel_z_N", still.forces.heel.fz)
        .add("toe_z_N", still.forces.toe_z);
    std::vector<double> exo_q(exo_start.data(), exo_start.data() + 9);
    checks.add("static_start_pose_torques_Nm", static_torques)
        .add("static_start_pose_foot_forces", forces)
        .add("exo_start_state", exo_q);
    JsonObject root;
    root.add("data", data_dir)
        .add("samples", static_cast<double>(trial.rows()))
        .add("models", models)
        .add("model_checks", checks)
        .add("pelvis_residuals_lumped_model", residuals)
        .add("pelvis_residuals_authors_two_legged", authors)
        .add("recorded_motion", peaks)
        .add("activations", activation);

    // Time series.
    std::vector<std::string> header = {"t"};
    for (const std::string& n : human.coordinateNames())
      header.push_back("q_" + n);
    for (const char* n : LiftMuscles::jointNames())
      header.push_back(std::string("tau_") + n);
    header.insert(header.end(), {"residual_fx", "residual_fz", "residual_my"});
    for (const JointMtg& m : muscles.mtgs()) {
      std::string name = "a_" + m.name;
      for (char& ch : name)
        if (ch == ' ') ch = '_';
      header.push_back(name);
    }
    std::vector<std::vector<double>> rows;
    for (size_t i = 0; i < r.time.size(); ++i) {
      std::vector<double> row = {r.time[i]};
      row.insert(row.end(), r.q[i].data(), r.q[i].data() + r.q[i].size());
      for (int j : joints)
        row.push_back(r.tau[i][j]);
      row.insert(row.end(), {r.residual_fx[i], r.residual_fz[i], r.residual_my[i]});
      row.insert(row.end(), r.activations[i].data(), r.activations[i].data() + 18);
      rows.push_back(row);
    }
    writeCsv(out.file("timeseries.csv"), header, rows);
    writeUrdf(human.model(), "sinew_lift_human_box", out.file("human_box.urdf"));
    writeUrdf(exo.model(), "sinew_lift_human_box_exo", out.file("human_box_exo.urdf"));
    if (plots) runPlotScript("analysis", out.file(""));
    writeTextFile(out.file("analysis.json"), root.str() + "\n");
    const std::string written = out.commit();
    std::cout << "Wrote " << written << "/analysis.json, timeseries.csv, *.urdf"
              << (plots ? ", *.png" : "") << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "lift-analyze: error: " << e.what() << "\n";
    return 1;
  }
}
