#!/usr/bin/python3
"""The lift study's figures next to the paper's, the authors' solution files' and Kingma's.

    compare_with_paper.py FOLDER [FOLDER ...]

Reads summary.json and authors.csv of lift-study result folders and prints a Markdown table:
this run, the paper (Millard, Sreenivasa & Mombaur 2017), the authors' converged solution (its
authors.csv, integrated with the authors' formulation) and, where it applies, Kingma et al.
(2004), with the relative difference to the paper. A missing file or key is an error naming it.
"""
import csv
import json
import math
import os
import sys

DEG = 180.0 / math.pi
MOTOR_PEAK_TORQUE = 200.0 / 3.0

# (key, label, paper human-only, paper with exo, Kingma et al. 2004)
ROWS = [
    ("cost", "activation cost (1/4 integral of sum a^2 dt)", 0.21144, 0.11749, None),
    ("lumbar", "peak lumbar flexion, deg", 49.0, 43.0, "39 +- 14"),
    ("l5s1", "peak L5/S1 extension moment, N m", 192.0, 164.0, "199 +- 12"),
    ("knee", "peak knee flexion, deg", 60.0, None, None),
    ("hip", "peak hip flexion, deg", None, None, None),
    ("h1", "phase 1 (bend), s", None, None, None),
    ("h3", "phase 3 (lift), s", None, None, None),
    ("hip_motor_range", "hip motor rotation range, deg", None, 96.0, None),
    ("lumbar_motor_range", "lumbar motor rotation range, deg", None, 40.0, None),
    ("hip_motor_speed", "hip motor peak speed, deg/s", None, 145.0, None),
    ("pelvis_normal", "pelvis interface normal force, N", None, 338.0, None),
    ("pelvis_shear", "pelvis interface shear force, N", None, 112.0, None),
    ("pelvis_moment", "pelvis interface moment, N m", None, 51.0, None),
]


class InputError(Exception):
    pass


def read_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        raise InputError("%s: %s" % (path, e))


def read_csv(path):
    try:
        with open(path) as f:
            rows = list(csv.reader(f))
    except OSError as e:
        raise InputError("%s: %s" % (path, e))
    header, data = rows[0], rows[1:]
    return {name: [float(r[i]) for r in data] for i, name in enumerate(header)}


def figures_of_run(summary):
    f = {
        "cost": summary.get("activation_cost", summary["cost"]),
        "lumbar": summary["peak_lumbar_flexion_deg"],
        "l5s1": -summary["peak_l5s1_extension_moment_Nm"],
        "knee": summary["peak_knee_flexion_deg"],
        "hip": summary["peak_hip_flexion_deg"],
        "h1": summary["phase_durations_s"][0],
        "h3": summary["phase_durations_s"][2],
    }
    if summary["case"] == "exo":
        f["hip_motor_range"] = summary["hip_motor_rotation_range_deg"]
        f["lumbar_motor_range"] = summary["lumbar_motor_rotation_range_deg"]
        f["hip_motor_speed"] = summary["hip_motor_peak_speed_deg_s"]
        pelvis = summary["interaction"]["pelvis"]
        f["pelvis_normal"] = abs(pelvis["normal_N"])
        f["pelvis_shear"] = abs(pelvis["shear_N"])
        f["pelvis_moment"] = abs(pelvis["moment_Nm"])
    return f


def figures_of_authors(folder, summary):
    a = read_csv(os.path.join(folder, "authors.csv"))
    f = {
        "cost": summary["authors_solution"]["cost"],
        "lumbar": max(x + y for x, y in zip(a["q_lumbar1"], a["q_lumbar2"])) * DEG,
        "l5s1": -min(a["tau_lumbar1"]),
        "knee": max(a["q_knee"]) * DEG,
        "hip": -min(a["q_hip"]) * DEG,
        "h1": summary["authors_solution"]["phase_durations_s"][0],
        "h3": summary["authors_solution"]["phase_durations_s"][2],
    }
    if "q_exo_hip_motor" in a:
        f["hip_motor_range"] = (max(a["q_exo_hip_motor"]) - min(a["q_exo_hip_motor"])) * DEG
        f["lumbar_motor_range"] = (max(a["q_exo_lumbar_motor"])
                                   - min(a["q_exo_lumbar_motor"])) * DEG
    return f


def number(value):
    if value is None:
        return ""
    if isinstance(value, str):
        return value
    return "%.4g" % value


def table(folder):
    summary = read_json(os.path.join(folder, "summary.json"))
    for key in ("authors_solution", "validity"):
        if key not in summary:
            raise InputError("%s/summary.json: missing key '%s'" % (folder, key))
    run = figures_of_run(summary)
    authors = figures_of_authors(folder, summary)
    lines = ["| quantity | Sinew | paper | authors' solution | Kingma et al. 2004 | Sinew / paper |",
             "|---|---|---|---|---|---|"]
    for key, label, paper_human, paper_exo, kingma in ROWS:
        if key not in run:
            continue
        human = summary["case"] == "human"
        paper = paper_human if human else paper_exo
        ratio = "%.2f" % (run[key] / paper) if paper else ""
        lines.append("| %s | %s | %s | %s | %s | %s |" % (
            label, number(run[key]), number(paper), number(authors.get(key)),
            number(kingma) if human else "", ratio))
    validity = summary["validity"]
    verdict = "valid" if validity["valid"] else "INVALID: " + "; ".join(
        validity["failures"].values())
    header = "%s, start `%s`, %s, %d iterations, physically %s" % (
        summary["case"], summary.get("start", "?"),
        "converged" if summary["converged"] else "NOT converged", summary["iterations"], verdict)
    return header + "\n\n" + "\n".join(lines)


def main():
    if len(sys.argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    try:
        for folder in sys.argv[1:]:
            print(table(folder))
            print()
    except (InputError, KeyError) as e:
        print("compare_with_paper.py: error: %s" % e, file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
