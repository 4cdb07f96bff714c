#!/usr/bin/python3
"""Plots of the lift programs (Debian's /usr/bin/python3 with python3-matplotlib).

    plot_lift.py analysis FOLDER     # lift-analyze: timeseries.csv -> *.png
    plot_lift.py simulation FOLDER   # lift-simulate: trajectory.csv -> *.png
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

DEG = 180.0 / math.pi


def read_columns(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, data = rows[0], rows[1:]
    return {name: [float(r[k]) for r in data] for k, name in enumerate(header)}


def grid(series, time, title, ylabel, path, scale=1.0):
    fig, axes = plt.subplots(len(series), 1, figsize=(8, 1.9 * len(series)), sharex=True)
    for ax, (label, values) in zip(axes, series):
        ax.plot(time, [v * scale for v in values], lw=1.4)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[0].set_title(title)
    axes[-1].set_xlabel("time [s]")
    fig.text(0.01, 0.5, ylabel, rotation=90, va="center")
    fig.tight_layout(rect=(0.03, 0, 1, 1))
    fig.savefig(path, dpi=110)
    plt.close(fig)
    print("wrote", path)


def analysis(folder):
    c = read_columns(os.path.join(folder, "timeseries.csv"))
    t = c["t"]
    lumbar = [a + b for a, b in zip(c["q_lumbar1"], c["q_lumbar2"])]
    grid([("hip", c["q_hip"]), ("knee", c["q_knee"]), ("ankle", c["q_ankle"]),
          ("lumbar 1+2", lumbar), ("shoulder", c["q_shoulder"]), ("elbow", c["q_elbow"])],
         t, "Recorded stoop lift: joint angles (model sign)", "angle [deg]",
         os.path.join(folder, "joint_angles.png"), DEG)
    grid([("hip", c["tau_hip"]), ("knee", c["tau_knee"]), ("ankle", c["tau_ankle"]),
          ("L5/S1", c["tau_lumbar1"]), ("shoulder", c["tau_shoulder"]),
          ("elbow", c["tau_elbow"])],
         t, "Inverse dynamics of the recorded lift: joint torques", "torque [N m]",
         os.path.join(folder, "joint_torques.png"))
    grid([("Fx [N]", c["residual_fx"]), ("Fz [N]", c["residual_fz"]),
          ("My [N m]", c["residual_my"])],
         t, "Pelvis residual forces and moment", "residual",
         os.path.join(folder, "residuals.png"))
    fig, ax = plt.subplots(figsize=(8, 4))
    for name in c:
        if name.startswith("a_") and max(c[name]) > 0.05:
            ax.plot(t, c[name], label=name[2:].replace("_", " "), lw=1.2)
    ax.axhline(0.75, color="k", ls=":", lw=0.8)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("activation")
    ax.set_title("Activations that produce the recorded joint torques")
    ax.legend(fontsize=7, ncol=3)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    path = os.path.join(folder, "activations.png")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    print("wrote", path)


def simulation(folder):
    c = read_columns(os.path.join(folder, "trajectory.csv"))
    t = c["t"]
    grid([("pelvis pitch", c["q_pelvis_pitch"]), ("hip", c["q_hip"]), ("knee", c["q_knee"]),
          ("ankle", c["q_ankle"]), ("lumbar 1", c["q_lumbar1"])],
         t, "Forward simulation: joint angles", "angle [deg]",
         os.path.join(folder, "joint_angles.png"), DEG)
    grid([("position drift", c["position_drift"]), ("velocity drift", c["velocity_drift"]),
          ("E - E0 - W [J]", c["energy_error"])],
         t, "Constraint drift and energy balance", "",
         os.path.join(folder, "drift_energy.png"))


def main():
    if len(sys.argv) != 3 or sys.argv[1] not in ("analysis", "simulation"):
        print(__doc__, file=sys.stderr)
        return 2
    {"analysis": analysis, "simulation": simulation}[sys.argv[1]](sys.argv[2])
    return 0


if __name__ == "__main__":
    sys.exit(main())
