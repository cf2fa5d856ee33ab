#!/usr/bin/env python3
"""The figure of a flight campaign (des_bench_campaign's report, docs/benchmarks.md).

usage: plot_campaign.py REPORT.json OUT.png

Draws the report's two histograms side by side: the reach times of the flights that
formed, with the largest reach bound of des verify's closed loop over the flights' start
regions, and the least leader distance of every flight, with the safety radius.
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def bars(axis, distribution, colour):
    """The report's histogram as bars: equal bins over [low, high]."""
    histogram = distribution["histogram"]
    counts = histogram["counts"]
    low, high = histogram["low"], histogram["high"]
    # A sample of one value has one bin of no width; it is drawn a unit wide.
    width = (high - low) / len(counts) if high > low else 1.0
    edges = [low + k * width for k in range(len(counts))]
    axis.bar(edges, counts, width=width, align="edge", color=colour, edgecolor="white")


def panel(axis, distribution, colour, line, line_label, xlabel, title):
    """One histogram with its reference line, axes and title."""
    bars(axis, distribution, colour)
    axis.axvline(line, color="#e41a1c", linestyle="--", label=line_label)
    axis.set_xlabel(xlabel)
    axis.set_ylabel("flights")
    axis.set_title(title)
    axis.legend(loc="upper right")


def main(argv):
    if len(argv) != 3:
        sys.stderr.write(__doc__)
        return 2
    with open(argv[1]) as f:
        report = json.load(f)
    figure, (reach, distance) = plt.subplots(1, 2, figsize=(11, 4.2))
    figure.suptitle(
        f"{report['scenario']}: {report['reached']} of {report['flights']} flights reached "
        f"and kept ring {report['target_ring']} (seed {report['seed']})")

    times = report["reach_time_s"]
    bound = report["largest_reach_bound_s"]
    panel(reach, times, "#377eb8", bound, f"largest reach bound {bound:.1f} s", "reach time (s)",
          f"median {times['median']:.1f} s, p99 {times['p99']:.1f} s, max {times['max']:.1f} s")
    least = report["min_leader_distance_m"]
    radius = report["safety_radius_m"]
    panel(distance, least, "#4daf4a", radius, f"safety radius {radius:g} m",
          "least distance to the leader (m)",
          f"min {least['min']:.2f} m, median {least['median']:.2f} m")

    figure.tight_layout()
    figure.savefig(argv[2], dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
