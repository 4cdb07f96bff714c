#!/usr/bin/python3
"""Schema check of lift-study's summary.json (issue keys, types, convergence).

    check_study_summary.py FOLDER [--require-converged]
"""
import json
import math
import os
import sys

COMMON = {
    "case": str, "converged": bool, "iterations": (int, float), "solve_seconds": (int, float),
    "cost": (int, float), "max_constraint_violation": (int, float),
    "kkt_residual": (int, float), "phase_durations_s": list,
    "peak_lumbar_flexion_deg": (int, float), "peak_l5s1_extension_moment_Nm": (int, float),
    "peak_knee_flexion_deg": (int, float), "peak_hip_flexion_deg": (int, float),
    "peak_knee_torque_Nm": (int, float), "formulation": str,
}
EXO = {
    "hip_motor_rotation_range_deg": (int, float), "lumbar_motor_rotation_range_deg": (int, float),
    "hip_motor_peak_speed_deg_s": (int, float), "motor_peak_torque_Nm": dict,
    "interaction": dict,
}


def fail(message):
    print("check_study_summary: " + message, file=sys.stderr)
    sys.exit(1)


def main():
    if len(sys.argv) < 2:
        fail("usage: check_study_summary.py FOLDER [--require-converged]")
    folder = sys.argv[1]
    path = os.path.join(folder, "summary.json")
    try:
        with open(path) as f:
            summary = json.load(f)
    except (OSError, ValueError) as e:
        fail("%s: %s" % (path, e))
    keys = dict(COMMON)
    if summary.get("case") == "exo":
        keys.update(EXO)
    for key, kind in keys.items():
        if key not in summary:
            fail("%s: missing key '%s'" % (path, key))
        if not isinstance(summary[key], kind):
            fail("%s: key '%s' has the wrong type" % (path, key))
        if isinstance(summary[key], float) and not math.isfinite(summary[key]):
            fail("%s: key '%s' is not finite" % (path, key))
    if summary["case"] not in ("human", "exo"):
        fail("%s: case must be 'human' or 'exo'" % path)
    if summary["formulation"] not in ("full", "compact"):
        fail("%s: formulation must be 'full' or 'compact'" % path)
    if len(summary["phase_durations_s"]) != 3:
        fail("%s: expected 3 phase durations" % path)
    if summary["case"] == "exo":
        for side in ("hip", "lumbar"):
            if side not in summary["motor_peak_torque_Nm"]:
                fail("%s: motor_peak_torque_Nm lacks '%s'" % (path, side))
        for segment in ("pelvis", "thigh", "trunk"):
            entry = summary["interaction"].get(segment)
            if not isinstance(entry, dict) or any(
                    k not in entry for k in ("normal_N", "shear_N", "moment_Nm")):
                fail("%s: interaction.%s needs normal_N, shear_N, moment_Nm" % (path, segment))
    if "--require-converged" in sys.argv[2:]:
        if not summary["converged"]:
            fail("%s: not converged (violation %g, KKT residual %g)" % (
                path, summary["max_constraint_violation"], summary["kkt_residual"]))
        if summary["max_constraint_violation"] > 1e-6 or summary["kkt_residual"] > 1e-5:
            fail("%s: converged is set but violation %g / KKT %g exceed 1e-6 / 1e-5" % (
                path, summary["max_constraint_violation"], summary["kkt_residual"]))
    for name in ("trajectory.csv", "nodes.csv"):
        if not os.path.exists(os.path.join(folder, name)):
            fail("%s: missing %s" % (folder, name))
    print("summary.json of %s: schema ok%s" % (
        folder, ", converged" if summary["converged"] else ", not converged"))


if __name__ == "__main__":
    main()
