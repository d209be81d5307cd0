#!/usr/bin/python3
"""Plots of a `passid run` folder like the paper's figures: DIR/topics/*.csv -> DIR/plots/*.png.

hand_force.png (Fig. 4), tank.png (Fig. 5), base_com.png, passivity.png.
Usage: plot_run.py DIR.  Exit status 3 when matplotlib is missing, 1 when DIR has no topics.
"""
import csv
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

    status = read_columns(os.path.join(topics, "controller_status.csv"),
                          ["t", "force_desired", "force_measured", "com_x", "com_y", "com_z",
                           "com_ref_x", "com_ref_y", "com_ref_z"])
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

    tank = read_columns(os.path.join(topics, "tank_state.csv"),
                        ["t", "energy", "alpha", "beta", "gamma", "e_min", "e_max"])
    fig, (a0, a1) = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    a0.plot(tank["t"], tank["energy"], label="E_tank", color="tab:blue")
    if tank["e_min"]:
        a0.axhline(tank["e_min"][-1], color="tab:red", linestyle="--", label="E_min")
        a0.axhline(tank["e_max"][-1], color="tab:red", linestyle="-.", label="E_max")
    mark_events(a0, events)
    a0.set_ylabel("energy [J]")
    a0.set_title("energy tank and its coefficients (Fig. 5) - " + title)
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
                          ["t", "balance", "margin", "port_energy", "storage", "storage_initial",
                           "violations"])
    fig, (a0, a1) = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    stored = [s - s0 for s, s0 in zip(report["storage"], report["storage_initial"])]
    a0.plot(report["t"], stored, label="H(t) - H(0)", color="tab:blue")
    a0.plot(report["t"], report["port_energy"], label="port energy", color="tab:green")
    a0.plot(report["t"], report["balance"], label="balance", color="tab:red")
    mark_events(a0, events)
    a0.set_ylabel("energy [J]")
    a0.set_title("passivity balance from the monitor (eq. 11) - " + title)
    a0.grid(True, alpha=0.3)
    a0.legend(loc="best")
    a1.plot(report["t"], report["margin"], label="margin (>= 0: passive)", color="tab:blue")
    a1.axhline(0.0, color="black", linewidth=0.8)
    a1.set_xlabel("t [s]")
    a1.set_ylabel("margin [J]")
    a1.grid(True, alpha=0.3)
    a1.legend(loc="best")
    save(fig, os.path.join(plots, "passivity.png"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
