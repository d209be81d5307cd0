#!/usr/bin/python3
"""Plots of a `passid run` folder like the paper's figures: DIR/topics/*.csv -> DIR/plots/*.png.

Force scenario: hand_force.png (Fig. 4), tank.png (Fig. 5), base_com.png, passivity.png.
Walk (summary.json "walk"): tank.png (Fig. 6), base_com.png, feet.png (sole tracking),
footprints.png (top view: soles, footholds, CoM and base paths), passivity.png.
Usage: plot_run.py DIR.  Exit status 3 when matplotlib is missing, 1 when DIR has no topics.
"""
import csv
import json
import math
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("plot_run.py: python3-matplotlib is missing", file=sys.stderr)
    sys.exit(3)


def read_columns(path, names):
    """The named columns of a CSV file as lists of floats (missing columns: empty lists)."""
    out = {n: [] for n in names}
    if not os.path.exists(path):
        return out
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader, None)
        if header is None:
            return out
        index = {n: header.index(n) for n in names if n in header}
        for row in reader:
            for n, i in index.items():
                try:
                    out[n].append(float(row[i]))
                except (ValueError, IndexError):
                    out[n].append(math.nan)
    return out


def read_events(path):
    events = []
    if not os.path.exists(path):
        return events
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            try:
                events.append((float(row["t"]), row["source"], row["kind"], row["text"]))
            except (KeyError, ValueError):
                pass
    return events


def mark_events(ax, events):
    styles = {"body_removed": ("tab:red", "block removed"),
              "contact_lost": ("tab:purple", "contact loss detected"),
              "fell": ("black", "fell"),
              "passivity_alarm": ("tab:orange", "passivity alarm")}
    seen = set()
    for t, _, kind, _ in events:
        if kind in styles:
            color, label = styles[kind]
            ax.axvline(t, color=color, linestyle=":", linewidth=1.0,
                       label=None if kind in seen else label)
            seen.add(kind)


def save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    print("plot_run.py: wrote", path)


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    run = sys.argv[1]
    topics = os.path.join(run, "topics")
    plots = os.path.join(run, "plots")
    if not os.path.isdir(topics):
        print("plot_run.py: no topics folder in", run, file=sys.stderr)
        return 1
    os.makedirs(plots, exist_ok=True)
    events = read_events(os.path.join(topics, "events.csv"))
    title = os.path.basename(os.path.normpath(run))

    walk = False
    try:
        with open(os.path.join(run, "summary.json")) as f:
            walk = bool(json.load(f).get("walk", False))
    except (OSError, ValueError):
        pass
    sole_columns = [side + "_" + a for side in ("lf", "rf", "lf_ref", "rf_ref") for a in "xyz"]
    status = read_columns(os.path.join(topics, "controller_status.csv"),
                          ["t", "force_desired", "force_measured", "com_x", "com_y", "com_z",
                           "com_ref_x", "com_ref_y", "com_ref_z"] + sole_columns)
    if walk:
        plot_walk(status, events, title, plots,
                  read_columns(os.path.join(topics, "robot_state.csv"), ["base_px", "base_py"]))
    else:
        plot_hand_force(status, events, title, plots)
    plot_common(topics, plots, status, events, title, "Fig. 6" if walk else "Fig. 5")
    return 0


def plot_walk(status, events, title, plots, base):
    """feet.png and footprints.png of a walk."""
    fig, axes = plt.subplots(3, 1, figsize=(9, 8), sharex=True)
    for ax, axis in zip(axes, "xyz"):
        for side, color in (("lf", "tab:blue"), ("rf", "tab:red")):
            ax.plot(status["t"], status[side + "_" + axis], color=color,
                    label=("left" if side == "lf" else "right") + " sole")
            ax.plot(status["t"], status[side + "_ref_" + axis], color=color, linestyle="--",
                    linewidth=0.8, label="reference")
        ax.set_ylabel(axis + " [m]")
        ax.grid(True, alpha=0.3)
    mark_events(axes[0], events)
    axes[0].set_title("sole tracking - " + title)
    axes[0].legend(loc="best", ncol=2, fontsize="small")
    axes[2].set_xlabel("t [s]")
    save(fig, os.path.join(plots, "feet.png"))

    fig, ax = plt.subplots(figsize=(10, 4))
    half_x, half_y, back = 0.105, 0.069, -0.005  # the sole rectangle (config/controller)
    for side, color in (("lf", "tab:blue"), ("rf", "tab:red")):
        xs, ys, zs = (status[side + "_ref_" + a] for a in "xyz")
        # footholds: where the reference rests for 0.1 s or more
        still, placed = 0, []
        for k in range(1, len(xs)):
            moved = abs(xs[k] - xs[k - 1]) + abs(ys[k] - ys[k - 1]) + abs(zs[k] - zs[k - 1])
            still = still + 1 if moved < 1e-7 else 0
            if still == 100 and not any(abs(xs[k] - p[0]) < 1e-3 and abs(ys[k] - p[1]) < 1e-3
                                        for p in placed):
                placed.append((xs[k], ys[k]))
        for i, (x, y) in enumerate(placed):
            ax.add_patch(plt.Rectangle((x + back - half_x, y - half_y), 2 * half_x, 2 * half_y,
                                       facecolor=color, alpha=0.12, edgecolor=color,
                                       label=("left" if side == "lf" else "right") + " footholds"
                                       if i == 0 else None))
        ax.plot(status[side + "_x"], status[side + "_y"], color=color, linewidth=0.8,
                label=("left" if side == "lf" else "right") + " sole path")
    ax.plot(status["com_x"], status["com_y"], color="tab:green", label="CoM")
    ax.plot(status["com_ref_x"], status["com_ref_y"], color="tab:green", linestyle="--",
            linewidth=0.8, label="CoM reference")
    ax.plot(base["base_px"], base["base_py"], color="tab:gray", linewidth=0.8, label="base")
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title("footprints - " + title)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper left", fontsize="small", ncol=3)
    save(fig, os.path.join(plots, "footprints.png"))


def plot_hand_force(status, events, title, plots):
    fig, ax = plt.subplots(figsize=(9, 4))
    ax.plot(status["t"], status["force_desired"], label="desired", color="tab:blue")
    ax.plot(status["t"], status["force_measured"], label="measured", color="tab:green",
            linewidth=0.8)
    mark_events(ax, events)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("normal force [N]")
    ax.set_title("hand contact normal force (Fig. 4) - " + title)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best")
    save(fig, os.path.join(plots, "hand_force.png"))


def plot_common(topics, plots, status, events, title, tank_figure):
    tank = read_columns(os.path.join(topics, "tank_state.csv"),
                        ["t", "energy", "alpha", "beta", "gamma", "e_min", "e_max"])
    fig, (a0, a1) = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    a0.plot(tank["t"], tank["energy"], label="E_tank", color="tab:blue")
    if tank["e_min"]:
        a0.axhline(tank["e_min"][-1], color="tab:red", linestyle="--", label="E_min")
        a0.axhline(tank["e_max"][-1], color="tab:red", linestyle="-.", label="E_max")
    mark_events(a0, events)
    a0.set_ylabel("energy [J]")
    a0.set_title("energy tank and its coefficients (" + tank_figure + ") - " + title)
    a0.grid(True, alpha=0.3)
    a0.legend(loc="best")
    for key, color in (("alpha", "tab:orange"), ("beta", "tab:green"), ("gamma", "tab:purple")):
        a1.plot(tank["t"], tank[key], label=key, color=color, linewidth=0.9)
    a1.set_ylim(-0.05, 1.05)
    a1.set_xlabel("t [s]")
    a1.set_ylabel("coefficient")
    a1.grid(True, alpha=0.3)
    a1.legend(loc="best")
    save(fig, os.path.join(plots, "tank.png"))

    state = read_columns(os.path.join(topics, "robot_state.csv"), ["t", "base_pz"])
    fig, (a0, a1) = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    a0.plot(state["t"], state["base_pz"], color="tab:blue", label="base height")
    a0.axhline(0.8, color="tab:red", linestyle="--", label="fall threshold 0.8 m")
    mark_events(a0, events)
    a0.set_ylabel("z [m]")
    a0.set_title("base height and centre of mass - " + title)
    a0.grid(True, alpha=0.3)
    a0.legend(loc="best")
    for axis, color in (("x", "tab:blue"), ("y", "tab:green"), ("z", "tab:orange")):
        a1.plot(status["t"], status["com_" + axis], color=color, label="CoM " + axis)
        a1.plot(status["t"], status["com_ref_" + axis], color=color, linestyle="--",
                linewidth=0.8, label="reference " + axis)
    a1.set_xlabel("t [s]")
    a1.set_ylabel("CoM [m]")
    a1.grid(True, alpha=0.3)
    a1.legend(loc="best", ncol=3, fontsize="small")
    save(fig, os.path.join(plots, "base_com.png"))

    report = read_columns(os.path.join(topics, "passivity_report.csv"),
                          ["t", "independent_work", "independent_budget", "independent_margin",
                           "storage", "rate_excess"])
    fig, (a0, a1) = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    a0.plot(report["t"], report["independent_work"], color="tab:green",
            label="energy delivered by the controller, sum tau^T dq (plant)")
    a0.plot(report["t"], report["independent_budget"], color="tab:red", linestyle="--",
            label="budget H(0) - E_min (declared at start)")
    a0.plot(report["t"], report["storage"], color="tab:blue", linewidth=0.8,
            label="H(t) reported by the controller")
    mark_events(a0, events)
    a0.set_ylabel("energy [J]")
    a0.set_title("independent passivity check (eq. 9, 11) - " + title)
    a0.grid(True, alpha=0.3)
    a0.legend(loc="best", fontsize="small")
    a1.plot(report["t"], report["independent_margin"], color="tab:blue",
            label="independent margin budget - delivered (>= 0: passive)")
    a1.axhline(0.0, color="black", linewidth=0.8)
    a1.set_xlabel("t [s]")
    a1.set_ylabel("margin [J]")
    a1.grid(True, alpha=0.3)
    a1.legend(loc="best", fontsize="small")
    save(fig, os.path.join(plots, "passivity.png"))


if __name__ == "__main__":
    sys.exit(main())
