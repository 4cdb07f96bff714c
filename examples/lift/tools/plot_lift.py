#!/usr/bin/python3
"""Plots of the lift programs (Debian's /usr/bin/python3 with python3-matplotlib).

    plot_lift.py analysis FOLDER     # lift-analyze: timeseries.csv -> *.png
    plot_lift.py simulation FOLDER   # lift-simulate: trajectory.csv -> *.png
    plot_lift.py study FOLDER [OTHER_FOLDER]
        # lift-study: FOLDER/trajectory.csv (+ summary.json, recorded.csv if present) ->
        # fig4_lumbar.png, fig5_legs.png, activations.png, contact_forces.png, filmstrip.png,
        # and for the exo case fig7_motors.png, fig8_interaction.png (figures of Millard et al.
        # 2017). OTHER_FOLDER (the other case's results) and recorded.csv (the recorded subject)
        # are drawn as overlays in figs. 4 and 5 when they can be read; otherwise left out,
        # and so is FOLDER/authors.csv (the authors' converged solution of the same case).
        # Figs. 4 and 5 are drawn over phase-normalised time (each phase from its start to
        # its end maps onto one unit: bend 0-1, load 1-2, lift 2-3), since the runs, the
        # authors' solution and the recorded subject have phases of different durations.

Bad input (missing file or column, a field that is not a number) is reported on stderr naming the
file and column, with exit code 2. A problem in OTHER_FOLDER only gives a warning.
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

DEG = 180.0 / math.pi


class InputError(Exception):
    """A missing or malformed input file or column; main() reports it and exits with 2."""


class Columns(dict):
    """Column name -> values of one CSV file; a missing column raises InputError naming both."""

    def __init__(self, path, data):
        super().__init__(data)
        self.path = path

    def __missing__(self, name):
        raise InputError("%s: missing column '%s'" % (self.path, name))

    def require(self, names):
        missing = [n for n in names if n not in self]
        if missing:
            raise InputError("%s: missing column%s %s" % (
                self.path, "s" if len(missing) > 1 else "", ", ".join(missing)))


def read_columns(path):
    try:
        with open(path, newline="") as f:
            rows = [r for r in csv.reader(f) if r]
    except OSError as e:
        raise InputError("%s: cannot read (%s)" % (path, e.strerror or e))
    except (csv.Error, UnicodeDecodeError) as e:
        raise InputError("%s: not a readable CSV file (%s)" % (path, e))
    if not rows:
        raise InputError("%s: empty file (no header row)" % path)
    header, data = [h.strip() for h in rows[0]], rows[1:]
    if not data:
        raise InputError("%s: no data rows" % path)
    columns = [[] for _ in header]
    for line, r in enumerate(data, start=2):
        if len(r) != len(header):
            raise InputError("%s: line %d has %d fields, the header has %d"
                             % (path, line, len(r), len(header)))
        for k, field in enumerate(r):
            try:
                columns[k].append(float(field))
            except ValueError:
                raise InputError("%s: line %d, column '%s': '%s' is not a number"
                                 % (path, line, header[k], field)) from None
    return Columns(path, zip(header, columns))


def save(fig, path):
    fig.savefig(path, dpi=110)
    plt.close(fig)
    print("wrote", path)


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
    save(fig, path)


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
    save(fig, os.path.join(folder, "activations.png"))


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


# ---------------------------------------------------------------------------------------------
# lift-study

PHASE_NAMES = {1: "bend", 2: "load", 3: "lift"}
PHASE_COLORS = {1: "tab:blue", 2: "tab:orange", 3: "tab:green"}
CASE_LABELS = {"human": "human-only OCP", "exo": "with-exoskeleton OCP"}
CASE_COLORS = {"human": "tab:blue", "exo": "tab:red"}
RECORDED_STYLE = dict(color="0.2", ls=":", lw=1.7, label="recorded subject")
AUTHORS_STYLE = dict(color="tab:purple", ls="-.", lw=1.5, label="authors' solution")
RECORDED_EVENTS = (0.0, 1.50, 2.22, 3.90)  # s: start, touch, box off the ground, end
MOTOR_PEAK_TORQUE = 200.0 / 3.0  # N m at |u| = 1
SEGMENTS = ("pelvis", "thigh", "trunk")  # exoskeleton interaction ports
BODY_CHAIN = ("toe", "heel", "ankle", "knee", "hip", "lumbar1", "lumbar2", "neck", "head")
ARM_CHAIN = ("neck", "shoulder", "elbow", "wrist", "grip")
BOX = ("box1", "box2", "box3", "box4")
EXO_POINTS = ("exo_pelvis", "exo_thigh", "exo_trunk")
HUMAN_FORCES = ("heel_x", "heel_z", "toe_z", "grip_x", "grip_z", "proximal_x", "weld_fx",
                "weld_fz", "weld_my")
LEG_JOINTS = ("hip", "knee", "ankle")
# Required columns of recorded.csv (and, with more, of trajectory.csv).
RECORDED_COLUMNS = (["t", "q_lumbar1", "q_lumbar2", "tau_lumbar1"]
                    + ["q_" + j for j in LEG_JOINTS] + ["tau_" + j for j in LEG_JOINTS])


def points_columns(points):
    return [p + "_" + n for n in points for p in ("px", "pz")]


def study_columns(exo):
    names = ["phase"] + RECORDED_COLUMNS + list(HUMAN_FORCES)
    names += points_columns(BODY_CHAIN + ARM_CHAIN[1:] + BOX)
    if exo:
        names += ["u_hip_motor", "u_lumbar_motor", "q_exo_hip_motor", "q_exo_lumbar_motor",
                  "qdot_exo_hip_motor", "qdot_exo_lumbar_motor"]
        names += ["exo_%s_%s" % (s, k) for s in SEGMENTS for k in ("normal", "shear", "moment")]
        names += points_columns(EXO_POINTS)
    return names


class Run:
    """One lift-study results folder: trajectory columns (numpy arrays), case, phase changes."""

    def __init__(self, folder):
        self.folder = folder
        path = os.path.join(folder, "trajectory.csv")
        if not os.path.isfile(path):
            raise InputError("%s: file not found" % path)
        raw = read_columns(path)
        self.c = Columns(path, {k: np.asarray(v) for k, v in raw.items()})
        summary = read_summary(os.path.join(folder, "summary.json"))
        self.case = summary.get("case")
        if self.case not in CASE_LABELS:
            self.case = "exo" if "u_hip_motor" in self.c or "q_exo_hip_motor" in self.c \
                else "human"
        self.converged = summary.get("converged")
        self.cost = summary.get("cost")
        self.c.require(study_columns(self.exo))
        if not any(n.startswith("a_") for n in self.c):
            raise InputError("%s: missing column a_<mtg> (no activation columns)" % path)
        self.t = self.c["t"]
        if len(self.t) < 2:
            raise InputError("%s: needs at least 2 data rows" % path)
        phase = self.c["phase"]
        for name, values in (("t", self.t), ("phase", phase)):
            if not np.all(np.isfinite(values)):
                raise InputError("%s: column '%s' has a value that is not finite" % (path, name))
        if np.any(np.diff(self.t) < 0):
            raise InputError("%s: column 't' is not non-decreasing" % path)
        changes = np.flatnonzero(phase[1:] != phase[:-1]) + 1
        self.bounds = [0.5 * (self.t[i - 1] + self.t[i]) for i in changes]
        # (start, end, phase number) of each phase segment, for labels
        edges = [self.t[0]] + self.bounds + [self.t[-1]]
        starts = [0] + list(changes)
        self.segments = [(edges[k], edges[k + 1], int(round(phase[i])))
                         for k, i in enumerate(starts)]
        self.label = CASE_LABELS[self.case]
        self.style = dict(color=CASE_COLORS[self.case], ls="-", lw=1.8, label=self.label)

    @property
    def exo(self):
        return self.case == "exo"

    def title(self):
        text = self.label
        if self.converged is False:
            text += " (NOT converged)"
        if isinstance(self.cost, (int, float)) and not isinstance(self.cost, bool):
            text += ", cost %.4g" % self.cost
        return text


def read_summary(path):
    if not os.path.isfile(path):
        return {}
    try:
        with open(path) as f:
            summary = json.load(f)
    except (OSError, ValueError) as e:
        raise InputError("%s: not readable JSON (%s)" % (path, e))
    if not isinstance(summary, dict):
        raise InputError("%s: not a JSON object" % path)
    return summary


def phase_edges(c):
    """Start, phase changes and end of a table with columns t and phase."""
    t, phase = c["t"], c["phase"]
    changes = np.flatnonzero(phase[1:] != phase[:-1]) + 1
    return [t[0]] + [t[i] for i in changes] + [t[-1]]


def normalised_time(t, edges):
    """Each phase [edges[p], edges[p + 1]] onto [p, p + 1]."""
    return np.interp(t, edges, np.arange(len(edges), dtype=float))


class Overlay:
    """A curve source for figs. 4 and 5: columns, phase-normalised time and line style."""

    def __init__(self, c, style, edges):
        self.c, self.style = c, style
        self.t = normalised_time(c["t"], edges)


def mark_phases(axes, run, other=None, label_axis=None, color="0.35"):
    """Dashed vertical lines at this run's phase changes (fainter ones for the other run)."""
    for ax in axes:
        for b in run.bounds:
            ax.axvline(b, color=color, ls="--", lw=0.9, zorder=1)
        if other is not None:
            for b in other.bounds:
                ax.axvline(b, color=other.style["color"], ls="--", lw=0.7, alpha=0.45, zorder=1)
    if label_axis is not None:
        for start, end, p in run.segments:
            label_axis.text(0.5 * (start + end), 1.01, PHASE_NAMES.get(p, "phase %d" % p),
                            transform=label_axis.get_xaxis_transform(), ha="center",
                            va="bottom", fontsize=8, color="0.3")


def finish_axes(axes, xlabel_axes):
    for ax in axes:
        ax.grid(alpha=0.3)
        ax.axhline(0, color="0.6", lw=0.6, zorder=0)
    for ax in xlabel_axes:
        ax.set_xlabel("time [s]")


def overlays(run, other, recorded, authors):
    out = [Overlay(run.c, run.style, phase_edges(run.c))]
    if other is not None:
        out.append(Overlay(other.c, dict(other.style, ls="--", lw=1.5), phase_edges(other.c)))
    if authors is not None:
        out.append(Overlay(authors, AUTHORS_STYLE, phase_edges(authors)))
    if recorded is not None:
        out.append(Overlay(recorded, RECORDED_STYLE, RECORDED_EVENTS))
    return out


def mark_normalised_phases(axes, label_axis=None):
    """Phase changes at 1 and 2 of the phase-normalised time, phase names above."""
    for ax in axes:
        for b in (1.0, 2.0):
            ax.axvline(b, color="0.35", ls="--", lw=0.9, zorder=1)
        ax.set_xlim(0.0, 3.0)
    if label_axis is not None:
        for p in (1, 2, 3):
            label_axis.text(p - 0.5, 1.01, PHASE_NAMES[p],
                            transform=label_axis.get_xaxis_transform(), ha="center",
                            va="bottom", fontsize=8, color="0.3")


NORMALISED_LABEL = "phase-normalised time (bend 0-1, load 1-2, lift 2-3)"


def fig4_lumbar(run, other, recorded, authors):
    fig, axes = plt.subplots(2, 1, figsize=(7.5, 6.2), sharex=True)
    for src in overlays(run, other, recorded, authors):
        axes[0].plot(src.t, (src.c["q_lumbar1"] + src.c["q_lumbar2"]) * DEG, **src.style)
        axes[1].plot(src.t, src.c["tau_lumbar1"], **src.style)
    mark_normalised_phases(axes, label_axis=axes[0])
    axes[0].set_ylabel("lumbar flexion [deg]\n(q_lumbar1 + q_lumbar2)")
    axes[1].set_ylabel("L5/S1 moment [N m]\n(< 0: extension)")
    axes[0].legend(fontsize=8, loc="best")
    finish_axes(axes, [])
    axes[-1].set_xlabel(NORMALISED_LABEL)
    fig.suptitle("Lumbar flexion and L5/S1 moment (cf. paper Fig. 4)\n" + run.title(),
                 fontsize=11)
    fig.tight_layout()
    save(fig, os.path.join(run.folder, "fig4_lumbar.png"))


def fig5_legs(run, other, recorded, authors):
    fig, axes = plt.subplots(3, 2, figsize=(11, 7.8), sharex=True)
    angle = {"hip": ("hip flexion [deg]\n(-q_hip)", -DEG), "knee": ("knee flexion [deg]", DEG),
             "ankle": ("ankle angle [deg]\n(plantarflexion > 0)", DEG)}
    for src in overlays(run, other, recorded, authors):
        for row, j in enumerate(LEG_JOINTS):
            axes[row, 0].plot(src.t, src.c["q_" + j] * angle[j][1], **src.style)
            axes[row, 1].plot(src.t, src.c["tau_" + j], **src.style)
    for row, j in enumerate(LEG_JOINTS):
        axes[row, 0].set_ylabel(angle[j][0])
        axes[row, 1].set_ylabel("%s torque [N m]\n(model sign)" % j)
    axes[0, 0].set_title("joint angles", fontsize=10, pad=14)
    axes[0, 1].set_title("joint torques", fontsize=10, pad=14)
    mark_normalised_phases(axes.flat)
    for ax in axes[0]:
        mark_normalised_phases([], label_axis=ax)
    axes[0, 0].legend(fontsize=8, loc="best")
    finish_axes(axes.flat, [])
    for ax in axes[-1]:
        ax.set_xlabel(NORMALISED_LABEL)
    fig.suptitle("Hip, knee and ankle (cf. paper Fig. 5): " + run.title(), fontsize=11)
    fig.tight_layout()
    save(fig, os.path.join(run.folder, "fig5_legs.png"))


def exo_runs(run, other):
    """This run and, if it is also an exo case, the other one (dashed)."""
    out = [(run.c, run.style)]
    if other is not None and other.exo:
        out.append((other.c, dict(other.style, ls="--", lw=1.5)))
    return out


def fig7_motors(run, other):
    fig, axes = plt.subplots(3, 2, figsize=(10, 7.5), sharex=True)
    for c, style in exo_runs(run, other):
        for col, m in enumerate(("hip", "lumbar")):
            axes[0, col].plot(c["t"], c["q_exo_%s_motor" % m] * DEG, **style)
            axes[1, col].plot(c["t"], c["qdot_exo_%s_motor" % m] * DEG, **style)
            axes[2, col].plot(c["t"], MOTOR_PEAK_TORQUE * c["u_%s_motor" % m], **style)
    for col, m in enumerate(("hip", "lumbar")):
        q = run.c["q_exo_%s_motor" % m] * DEG
        qdot = run.c["qdot_exo_%s_motor" % m] * DEG
        axes[0, col].set_title("%s motor (range %.1f deg, peak speed %.0f deg/s)"
                               % (m, q.max() - q.min(), np.abs(qdot).max()), fontsize=10, pad=14)
        for lim in (-MOTOR_PEAK_TORQUE, MOTOR_PEAK_TORQUE):
            axes[2, col].axhline(lim, color="0.4", ls=":", lw=0.9)
        mark_phases([], run, label_axis=axes[0, col])
    axes[0, 0].set_ylabel("motor angle [deg]")
    axes[1, 0].set_ylabel("motor speed [deg/s]")
    axes[2, 0].set_ylabel("motor torque [N m]\n(200/3 u, limits dotted)")
    mark_phases(axes.flat, run)
    if len(exo_runs(run, other)) > 1:
        axes[0, 0].legend(fontsize=8)
    finish_axes(axes.flat, axes[-1])
    fig.suptitle("Exoskeleton motors (cf. paper Fig. 7): " + run.title(), fontsize=11)
    fig.tight_layout()
    save(fig, os.path.join(run.folder, "fig7_motors.png"))


def fig8_interaction(run, other):
    kinds = (("normal", "normal force [N]"), ("shear", "shear force [N]"),
             ("moment", "moment [N m]"))
    fig, axes = plt.subplots(3, 3, figsize=(12, 7.5), sharex=True)
    for c, style in exo_runs(run, other):
        for row, s in enumerate(SEGMENTS):
            for col, (k, _) in enumerate(kinds):
                axes[row, col].plot(c["t"], c["exo_%s_%s" % (s, k)], **style)
    for row, s in enumerate(SEGMENTS):
        for col, (k, label) in enumerate(kinds):
            v = run.c["exo_%s_%s" % (s, k)]
            peak = v[np.argmax(np.abs(v))]
            axes[row, col].text(0.02, 0.95, "peak %.3g" % peak, transform=axes[row, col].transAxes,
                                va="top", fontsize=8, color="0.3",
                                bbox=dict(facecolor="w", edgecolor="none", alpha=0.8, pad=1))
            axes[row, col].set_ylabel("%s\n%s" % (s, label))
    for col, (k, _) in enumerate(kinds):
        axes[0, col].set_title(k, fontsize=10, pad=14)
        mark_phases([], run, label_axis=axes[0, col])
    mark_phases(axes.flat, run)
    if len(exo_runs(run, other)) > 1:
        axes[0, 0].legend(fontsize=8)
    finish_axes(axes.flat, axes[-1])
    fig.suptitle("Human-exoskeleton interaction forces (cf. paper Fig. 8): " + run.title(),
                 fontsize=11)
    fig.tight_layout()
    save(fig, os.path.join(run.folder, "fig8_interaction.png"))


def activations(run):
    names = [n for n in run.c if n.startswith("a_")]
    a = np.vstack([run.c[n] for n in names])
    motors = run.exo
    fig = plt.figure(figsize=(10, 7.5 if motors else 6.2))
    rows = (4, 1) if motors else (1,)
    gs = fig.add_gridspec(len(rows), 2, height_ratios=rows, width_ratios=(40, 1))
    ax = fig.add_subplot(gs[0, 0])
    mesh = ax.pcolormesh(run.t, np.arange(len(names)), a, shading="nearest", cmap="viridis",
                         vmin=0.0, vmax=1.0)
    ax.set_yticks(np.arange(len(names)))
    ax.set_yticklabels([n[2:].replace("_", " ") for n in names], fontsize=8)
    ax.invert_yaxis()
    right = ax.twinx()
    right.set_ylim(ax.get_ylim())
    right.set_yticks(np.arange(len(names)))
    right.set_yticklabels(["%.2f" % v for v in a.max(axis=1)], fontsize=7)
    right.set_ylabel("peak activation")
    fig.colorbar(mesh, cax=fig.add_subplot(gs[0, 1]), label="activation [-]")
    mark_phases([ax], run, color="w", label_axis=ax)
    ax.set_title("MTG activations: " + run.title(), pad=16)
    if motors:
        ax.tick_params(labelbottom=False)
        mx = fig.add_subplot(gs[1, 0], sharex=ax)
        for m, color in (("hip", "tab:purple"), ("lumbar", "tab:brown")):
            mx.plot(run.t, run.c["u_%s_motor" % m], color=color, lw=1.5, label="u_%s_motor" % m)
        mark_phases([mx], run)
        mx.set_ylim(-1.1, 1.1)
        mx.set_ylabel("exo motor\ncontrol [-]")
        mx.legend(fontsize=7, ncol=2, loc="lower left")
        finish_axes([mx], [mx])
    else:
        ax.set_xlabel("time [s]")
    fig.tight_layout()
    save(fig, os.path.join(run.folder, "activations.png"))


def contact_forces(run):
    c = run.c
    panels = [("feet on the floor\n[N]", (("heel_x", "heel x"), ("heel_z", "heel z"),
                                          ("toe_z", "toe z"))),
              ("hands on the box\n(load phase) [N]", (("grip_x", "grip x"), ("grip_z", "grip z"),
                                                      ("proximal_x", "proximal x"))),
              ("hand-box weld\n(lift phase) [N]", (("weld_fx", "weld Fx"),
                                                   ("weld_fz", "weld Fz"))),
              ("hand-box weld\nmoment [N m]", (("weld_my", "weld My"),))]
    fig, axes = plt.subplots(len(panels), 1, figsize=(8.5, 8.5), sharex=True)
    for ax, (ylabel, series) in zip(axes, panels):
        for name, label in series:
            ax.plot(run.t, c[name], lw=1.5, label=label)
        ax.set_ylabel(ylabel, fontsize=9)
    axes[0].plot(run.t, c["heel_z"] + c["toe_z"], color="0.4", lw=1.0, ls="-.",
                 label="heel z + toe z")
    for ax in axes:
        ax.legend(fontsize=7, ncol=4, loc="best", framealpha=0.9)
    mark_phases(axes, run, label_axis=axes[0])
    finish_axes(axes, axes[-1:])
    fig.suptitle("Contact and constraint forces: " + run.title(),
                 fontsize=11)
    fig.tight_layout()
    save(fig, os.path.join(run.folder, "contact_forces.png"))


def filmstrip(run, frames=8):
    c = run.c
    times = np.linspace(run.t[0], run.t[-1], frames)
    index = [int(np.argmin(np.abs(run.t - s))) for s in times]
    names = BODY_CHAIN + ARM_CHAIN[1:] + BOX + (EXO_POINTS if run.exo else ())
    xs = np.concatenate([c["px_" + n][index] for n in names])
    zs = np.concatenate([c["pz_" + n][index] for n in names])
    left, width = xs.min(), xs.max() - xs.min()
    step = width + 0.25
    top = max(zs.max(), 0.1) + 0.1
    bottom = min(zs.min(), 0.0) - 0.25
    span = frames * step
    fig, ax = plt.subplots(figsize=(16, max(2.5, 15.0 * (top - bottom) / span + 1.2)))
    ax.axhline(0.0, color="k", lw=1.2)
    ax.axhspan(bottom, 0.0, color="0.9", zorder=0)
    for k, i in enumerate(index):
        dx = k * step - left + 0.125
        p = int(round(c["phase"][i]))
        color = PHASE_COLORS.get(p, "k")

        def xz(n):
            return c["px_" + n][i] + dx, c["pz_" + n][i]

        box = np.array([xz(n) for n in BOX])
        ax.add_patch(plt.Polygon(box, closed=True, facecolor="burlywood", edgecolor="saddlebrown",
                                 lw=1.0, zorder=2))
        for chain in (BODY_CHAIN, ARM_CHAIN):
            pts = np.array([xz(n) for n in chain])
            ax.plot(pts[:, 0], pts[:, 1], "-o", color=color, lw=2.0, ms=2.5, zorder=3)
        foot = np.array([xz("ankle"), xz("toe")])
        ax.plot(foot[:, 0], foot[:, 1], "-", color=color, lw=1.2, zorder=3)
        hx, hz = xz("head")
        ax.plot([hx], [hz], "o", color=color, ms=9, mfc="w", mew=2.0, zorder=4)
        if run.exo:
            pts = np.array([xz(n) for n in EXO_POINTS])
            for a, b in ((0, 1), (0, 2)):
                ax.plot(pts[[a, b], 0], pts[[a, b], 1], color="crimson", lw=0.8, alpha=0.7,
                        zorder=4)
            ax.plot(pts[:, 0], pts[:, 1], "s", color="crimson", ms=5, zorder=5)
        ax.text(k * step + 0.5 * step, bottom + 0.04, "t = %.2f s\n%s" % (
            run.t[i], PHASE_NAMES.get(p, "phase %d" % p)), ha="center", va="bottom", fontsize=9)
    handles = [plt.Line2D([], [], color=PHASE_COLORS[p], lw=2, label=PHASE_NAMES[p])
               for p in sorted(PHASE_COLORS)]
    handles.append(plt.Polygon([[0, 0]], facecolor="burlywood", edgecolor="saddlebrown",
                               label="box"))
    if run.exo:
        handles.append(plt.Line2D([], [], color="crimson", marker="s", ls="", label="exo ports"))
    ax.legend(handles=handles, fontsize=8, loc="upper right", ncol=len(handles))
    ax.set_xlim(0.0, span)
    ax.set_ylim(bottom, top + 0.15)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_ylabel("z [m]")
    ax.set_xlabel("frames side by side, each shifted by %.2f m in x (x forward, to the right)"
                  % step)
    ax.set_title("Lift motion, %d evenly spaced instants: %s" % (frames, run.title()))
    fig.tight_layout()
    save(fig, os.path.join(run.folder, "filmstrip.png"))


def study(folder, other_folder=None):
    run = Run(folder)
    other = None
    if other_folder is not None:
        try:
            other = Run(other_folder)
        except InputError as e:
            print("plot_lift.py: warning: %s; the other case is left out" % e, file=sys.stderr)
    if other is not None and other.case == run.case:
        other.label += " (" + other_folder + ")"
        other.style.update(color="tab:green", label=other.label)
    recorded = None
    path = os.path.join(folder, "recorded.csv")
    if os.path.isfile(path):
        raw = read_columns(path)
        recorded = Columns(path, {k: np.asarray(v) for k, v in raw.items()})
        recorded.require(RECORDED_COLUMNS)
    authors = None
    path = os.path.join(folder, "authors.csv")
    if os.path.isfile(path):
        raw = read_columns(path)
        authors = Columns(path, {k: np.asarray(v) for k, v in raw.items()})
        authors.require(["phase"] + RECORDED_COLUMNS)
    fig4_lumbar(run, other, recorded, authors)
    fig5_legs(run, other, recorded, authors)
    if run.exo:
        fig7_motors(run, other)
        fig8_interaction(run, other)
    activations(run)
    contact_forces(run)
    filmstrip(run)


def main():
    kinds = {"analysis": analysis, "simulation": simulation}
    args = sys.argv[1:]
    if not (len(args) == 2 and args[0] in kinds or len(args) in (2, 3) and args[0] == "study"):
        print(__doc__, file=sys.stderr)
        return 2
    try:
        if args[0] == "study":
            study(*args[1:])
        else:
            kinds[args[0]](args[1])
    except InputError as e:
        print("plot_lift.py: error: %s" % e, file=sys.stderr)
        return 2
    except OSError as e:
        print("plot_lift.py: error: %s" % e, file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
