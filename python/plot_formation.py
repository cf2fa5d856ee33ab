#!/usr/bin/env python3
"""Figures of a `des run` output directory (the paper's Figs. 6-9 and a label map).

usage: plot_formation.py DIR

Reads DIR/run.csv, DIR/run_unsmoothed.csv, DIR/regions.json and DIR/summary.json and
writes DIR/paths.png, DIR/follower_states.png, DIR/control.png, DIR/distance.png and
DIR/label_map.png. For a team's directory (DIR/team.json present) it draws each
follower's figures in DIR/NAME/, then DIR/team_paths.png (every path in the world frame
and in the leader's frame over the partitions), DIR/team_separation.png (the distance
of every pair over time against the separation) and DIR/team_labels.png (each
follower's label over time).
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Circle, Patch, Wedge  # noqa: E402

LABEL_COLOURS = {
    "C0": "#4daf4a",
    "Cr-": "#377eb8",
    "Cr+": "#ff7f00",
    "Ctheta+": "#984ea3",
    "Ctheta-": "#e7298a",
}
NUMERIC = ("t", "leader_x", "leader_y", "follower_x", "follower_y", "rel_x", "rel_y",
           "r", "theta", "u_x", "u_y", "vf_x", "vf_y")


def read_run(path):
    """The run's columns by name; a run that never flew has every column, empty."""
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        columns = {key: [] for key in reader.fieldnames or []}
        for row in reader:
            for key, value in row.items():
                columns.setdefault(key, []).append(float(value) if key in NUMERIC else value)
    return columns


def region_wedge(region, partition, **style):
    dr = partition["Rm"] / (partition["nr"] - 1)
    dtheta = 360.0 / (partition["ntheta"] - 1)
    inner = dr * (region["ring"] - 1)
    outer = inner + dr
    start = dtheta * (region["sector"] - 1)
    return Wedge((0, 0), outer, start, start + dtheta, width=outer - inner, **style)


def draw_partition(ax, partition, colour_of=None):
    for region in partition["regions"]:
        face = colour_of(region) if colour_of else "none"
        ax.add_patch(region_wedge(region, partition, facecolor=face, edgecolor="0.75",
                                  linewidth=0.4, hatch="xxx" if region["forbidden"] else None))
    leader = partition["leader"]
    ax.add_patch(Circle(leader, partition["safety_radius_m"], fill=False, color="k",
                        linestyle="--", linewidth=1.0))
    ax.plot(*leader, "k^", markersize=8, label="leader")
    ring = partition["Rm"] / (partition["nr"] - 1) * partition["target_ring"]
    ax.add_patch(Circle((0, 0), ring, fill=False, color="tab:green", linewidth=1.5))
    limit = partition["Rm"] * 1.05
    ax.set_xlim(-limit, limit)
    ax.set_ylim(-limit, limit)
    ax.set_aspect("equal")
    ax.set_xlabel("relative x (m)")
    ax.set_ylabel("relative y (m)")


def main(directory):
    run = read_run(os.path.join(directory, "run.csv"))
    unsmoothed = read_run(os.path.join(directory, "run_unsmoothed.csv"))
    with open(os.path.join(directory, "regions.json")) as f:
        partition = json.load(f)
    with open(os.path.join(directory, "summary.json")) as f:
        summary = json.load(f)
    t = run.get("t", [])
    reach = summary.get("reach_time_s")
    if not t:
        # Nothing was flown (a refused start): the partition is all there is to draw.
        fig, ax = plt.subplots(figsize=(8, 8))
        draw_partition(ax, partition)
        ax.set_title("No flight: %s" % summary.get("status", "not flown"))
        fig.tight_layout()
        fig.savefig(os.path.join(directory, "paths.png"), dpi=120)
        plt.close(fig)
        return

    fig, (absolute, relative) = plt.subplots(1, 2, figsize=(13, 6))
    absolute.plot(run["leader_x"], run["leader_y"], "k-", label="leader")
    absolute.plot(run["follower_x"], run["follower_y"], "tab:blue", label="follower")
    absolute.plot(run["leader_x"][0], run["leader_y"][0], "k^")
    absolute.plot(run["follower_x"][0], run["follower_y"][0], "o", color="tab:blue")
    absolute.set_aspect("equal", adjustable="datalim")
    absolute.set_xlabel("x (m)")
    absolute.set_ylabel("y (m)")
    absolute.set_title("Positions in the x-y plane")
    absolute.legend()
    absolute.grid(True, linewidth=0.3)
    draw_partition(relative, partition)
    relative.plot(run["rel_x"], run["rel_y"], "tab:blue", label="follower (relative)")
    relative.plot(run["rel_x"][0], run["rel_y"][0], "o", color="tab:blue")
    relative.plot(0, 0, "g+", markersize=10, label="desired position")
    relative.set_title("Relative motion over the polar partition")
    relative.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "paths.png"), dpi=120)
    plt.close(fig)

    fig, axes = plt.subplots(2, 2, figsize=(12, 7), sharex=True)
    for ax, key, name in ((axes[0][0], "follower_x", "x (m)"), (axes[0][1], "follower_y", "y (m)"),
                          (axes[1][0], "vf_x", "v_x (m/s)"), (axes[1][1], "vf_y", "v_y (m/s)")):
        ax.plot(t, run[key])
        ax.set_ylabel(name)
        ax.grid(True, linewidth=0.3)
    for ax in axes[1]:
        ax.set_xlabel("t (s)")
    fig.suptitle("Follower states")
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "follower_states.png"), dpi=120)
    plt.close(fig)

    fig, axes = plt.subplots(2, 1, figsize=(12, 7), sharex=True)
    for ax, key in ((axes[0], "u_x"), (axes[1], "u_y")):
        ax.plot(unsmoothed["t"], unsmoothed[key], color="tab:red", linewidth=0.9,
                label="without smoothing")
        ax.plot(t, run[key], color="tab:blue", linewidth=1.2, label="with smoothing (Theorem 3)")
        ax.set_ylabel(key + " = V_rel (m/s)")
        ax.grid(True, linewidth=0.3)
    axes[0].legend()
    axes[1].set_xlabel("t (s)")
    axes[0].set_title("Control signals: largest step %.3f m/s smoothed, %.3f m/s unsmoothed"
                      % (summary["max_control_step"], summary["max_control_step_unsmoothed"]))
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "control.png"), dpi=120)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(12, 4.5))
    ax.plot(t, [math.hypot(x, y) for x, y in zip(run["rel_x"], run["rel_y"])])
    ring = partition["Rm"] / (partition["nr"] - 1) * partition["target_ring"]
    ax.axhline(ring, color="tab:green", linestyle="--", label="target ring (%.2f m)" % ring)
    if reach is not None:
        ax.axvline(reach, color="0.4", linestyle=":", label="reached at %.2f s" % reach)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("distance to the desired position (m)")
    ax.legend()
    ax.grid(True, linewidth=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "distance.png"), dpi=120)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(8, 8))
    draw_partition(ax, partition,
                   lambda region: LABEL_COLOURS.get(region["label"], "white"))
    ax.plot(run["rel_x"], run["rel_y"], "k", linewidth=1.0)
    handles = [Patch(facecolor=c, label=name) for name, c in LABEL_COLOURS.items()]
    handles.append(Patch(facecolor="white", edgecolor="0.5", hatch="xxx", label="forbidden"))
    ax.legend(handles=handles, loc="lower right", fontsize=8)
    ax.set_title("Label applied on entering each region (supervisor and controller)")
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "label_map.png"), dpi=120)
    plt.close(fig)


def draw_team_partitions(ax, partitions):
    """Each follower's partition in the leader's frame: centred on its offset."""
    for index, partition in enumerate(partitions):
        offset = [-partition["leader"][0], -partition["leader"][1]]
        colour = "C%d" % index
        for region in partition["regions"]:
            wedge = region_wedge(region, partition, facecolor="none", edgecolor=colour,
                                 linewidth=0.2, alpha=0.5)
            wedge.set_center(offset)
            ax.add_patch(wedge)
        ring = partition["Rm"] / (partition["nr"] - 1) * partition["target_ring"]
        ax.add_patch(Circle(offset, ring, fill=False, color=colour, linewidth=1.5))
    safety = partitions[0]["safety_radius_m"]
    ax.add_patch(Circle((0, 0), safety, fill=False, color="k", linestyle="--", linewidth=1.0))
    ax.plot(0, 0, "k^", markersize=8, label="leader")


def main_team(directory):
    with open(os.path.join(directory, "summary.json")) as f:
        summary = json.load(f)
    with open(os.path.join(directory, "team.json")) as f:
        record = json.load(f)
    names = [follower["name"] for follower in summary["followers"]]
    for name in names:
        main(os.path.join(directory, name))
    runs = [read_run(os.path.join(directory, name, "run.csv")) for name in names]
    flown = all(run.get("t") for run in runs)
    partitions = []
    for name in names:
        with open(os.path.join(directory, name, "regions.json")) as f:
            partitions.append(json.load(f))
    starts = {follower["name"]: follower["start"] for follower in record.get("followers", [])}

    if flown:
        fig, (world, frame) = plt.subplots(1, 2, figsize=(14, 6.5))
    else:
        # Nothing flew (a refused start): the starts over the partitions say why.
        fig, frame = plt.subplots(figsize=(8, 7))
    draw_team_partitions(frame, partitions)
    for index, (name, run) in enumerate(zip(names, runs)):
        colour = "C%d" % index
        if name in starts:
            frame.plot(*starts[name], "s", color=colour, markersize=6, label=name + " start")
        if not flown:
            continue
        if index == 0:
            world.plot(run["leader_x"], run["leader_y"], "k-", label="leader")
            world.plot(run["leader_x"][0], run["leader_y"][0], "k^")
        world.plot(run["follower_x"], run["follower_y"], colour, label=name)
        world.plot(run["follower_x"][0], run["follower_y"][0], "o", color=colour)
        x = [f - l for f, l in zip(run["follower_x"], run["leader_x"])]
        y = [f - l for f, l in zip(run["follower_y"], run["leader_y"])]
        frame.plot(x, y, colour, label=name)
    if flown:
        world.set_aspect("equal", adjustable="datalim")
        world.set_xlabel("x (m)")
        world.set_ylabel("y (m)")
        world.set_title("Positions in the x-y plane")
        world.legend(fontsize=8)
        world.grid(True, linewidth=0.3)
    frame.set_aspect("equal", adjustable="datalim")
    frame.autoscale_view()
    frame.set_xlabel("x relative to the leader (m)")
    frame.set_ylabel("y relative to the leader (m)")
    refusal = (record.get("plan") or {}).get("refused") or (record.get("stop") or {}).get("reason")
    frame.set_title("In the leader's frame, over each follower's partition" if flown or not refusal
                    else "Refused: " + refusal, fontsize=9 if refusal else None)
    frame.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "team_paths.png"), dpi=120)
    plt.close(fig)
    if not flown:
        return

    fig, ax = plt.subplots(figsize=(12, 4.5))
    t = runs[0]["t"]
    for i in range(len(runs)):
        for j in range(i + 1, len(runs)):
            distance = [math.hypot(a - c, b - d) for a, b, c, d in
                        zip(runs[i]["follower_x"], runs[i]["follower_y"],
                            runs[j]["follower_x"], runs[j]["follower_y"])]
            ax.plot(t[:len(distance)], distance, label="%s - %s" % (names[i], names[j]))
    ax.axhline(summary["separation_m"], color="tab:red", linestyle="--",
               label="separation (%.2f m)" % summary["separation_m"])
    ax.set_xlabel("t (s)")
    ax.set_ylabel("distance between followers (m)")
    if summary.get("min_separation_m") is not None:
        ax.set_title("Least separation %.2f m" % summary["min_separation_m"])
    ax.legend(fontsize=8)
    ax.grid(True, linewidth=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "team_separation.png"), dpi=120)
    plt.close(fig)

    order = list(LABEL_COLOURS)
    fig, axes = plt.subplots(len(runs), 1, figsize=(12, 1.6 + 1.2 * len(runs)), sharex=True,
                             squeeze=False)
    for ax, name, run in zip(axes[:, 0], names, runs):
        ax.scatter(run["t"], [order.index(label) for label in run["label"]],
                   c=[LABEL_COLOURS[label] for label in run["label"]], s=2)
        ax.set_yticks(range(len(order)))
        ax.set_yticklabels(order, fontsize=7)
        ax.set_ylabel(name)
        ax.grid(True, linewidth=0.3)
    axes[-1, 0].set_xlabel("t (s)")
    axes[0, 0].set_title("Labels applied (C0 also while waiting for another follower)")
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "team_labels.png"), dpi=120)
    plt.close(fig)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    if os.path.exists(os.path.join(sys.argv[1], "team.json")):
        main_team(sys.argv[1])
    else:
        main(sys.argv[1])
