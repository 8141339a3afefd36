"""The charts of a report (matplotlib, Agg): Pareto fronts, our passes, the headline ratios."""
import math
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as pyplot  # noqa: E402

from . import analysis, renderers  # noqa: E402

RENDERER_STYLES = {  # colour, marker
    "hybrid-s1": ("tab:red", "o"), "hybrid-b4": ("tab:pink", "v"),
    "hybrid-b16": ("tab:orange", "s"), "hybrid-nobounds": ("tab:brown", "^"),
    "hybrid-slices": ("tab:purple", "X"), "hybrid-t1": ("lightcoral", "1"),
    "hybrid-t2": ("indianred", "2"),
    "pip-fixed-point": ("tab:blue", "D"), "pip-gpu": ("tab:green", "P"),
    "pip-smart": ("tab:olive", "*"),
    "fixed-point": ("lightsteelblue", "d"), "gpu": ("darkseagreen", "p"),
}
# Thread scaling repeats hybrid-s1 at one step: left out of the Pareto panels.
PARETO_LEFT_OUT = {"hybrid-t1", "hybrid-t2"}


def line_style(name):
    """Solid for ours and the pip peers, dashed for Debian's -O0 build."""
    return "--" if renderers.family_of(name) == "debian" else "-"


def legend_label(name):
    return name + (" (Debian -O0)" if renderers.family_of(name) == "debian" else "")


def plot_pareto(report, output_dir):
    """Per data set: one panel per transfer function and view, median still time against PSNR,
    one curve per renderer through its sample distances."""
    settings = report["benchmark"]["settings"]
    names = [name for name in analysis.renderers_run(report) if name not in PARETO_LEFT_OUT]
    written = []
    for dataset in [info["name"] for info in report["datasets"]]:
        if not any(run["dataset"] == dataset for run in report["runs"]):
            continue
        rows, columns = settings["transfer_functions"], settings["views"]
        figure, axes = pyplot.subplots(len(rows), len(columns), squeeze=False,
                                       figsize=(max(7.5, 4.6 * len(columns)), 3.8 * len(rows)))
        has_error = any(run["error"] for run in report["runs"] if run["dataset"] == dataset)
        for row, tf in enumerate(rows):
            for column, view in enumerate(columns):
                axis = axes[row][column]
                case_id = "%s/%s/%s" % (dataset, tf, view)
                for name in names:
                    runs = sorted(analysis.runs_of(report["runs"], case_id, name),
                                  key=lambda run: -run["sample_distance_voxels"])
                    points = [(analysis.psnr_of(run) if has_error
                               else run["sample_distance_voxels"],
                               run["still_median_s"], run["sample_distance_voxels"])
                              for run in runs if not has_error or
                              analysis.psnr_of(run) is not None]
                    points = [p for p in points if not math.isinf(p[0])]
                    if not points:
                        continue
                    colour, marker = RENDERER_STYLES.get(name, ("black", "."))
                    axis.plot([p[0] for p in points], [p[1] for p in points], marker=marker,
                              color=colour, linestyle=line_style(name), label=legend_label(name))
                    for x, y, distance in points:
                        axis.annotate(analysis.format_distance(distance), (x, y), fontsize=7,
                                      textcoords="offset points", xytext=(3, 3))
                axis.set_yscale("log")
                axis.set_title("%s, %s, %s" % (dataset, tf, view), fontsize=10)
                axis.set_xlabel("PSNR vs reference (dB)" if has_error else
                                "sample distance (voxels; no reference)")
                axis.set_ylabel("median still frame (s)")
                axis.grid(True, which="both", alpha=0.3)
        handles, labels = {}, []
        for axis in axes.flat:
            for handle, label in zip(*axis.get_legend_handles_labels()):
                if label not in handles:
                    handles[label] = handle
                    labels.append(label)
        if labels:
            figure.legend([handles[label] for label in labels], labels, loc="lower center",
                          ncol=min(len(labels), 4), fontsize=8)
        figure.suptitle("%s: time against error at %dx%d\n(point labels: sample distance in "
                        "voxels; lower right is better; dashed: Debian's -O0 VTK)" % (
                            dataset, settings["size"], settings["size"]), fontsize=10)
        figure.tight_layout(rect=(0, 0.12 if len(rows) < 2 else 0.08, 1, 0.92))
        path = os.path.join(output_dir, "pareto_%s.png" % dataset)
        figure.savefig(path, dpi=110)
        pyplot.close(figure)
        written.append(path)
    return written


def plot_passes(report, output_dir):
    """Stacked bars of our mapper's pass times per data set and transfer function (Table 1),
    with the pip fixed-point mapper's still frame as a black tick where it was run."""
    selected, view, distance = analysis.table1_runs(report)
    selected = [run for run in selected if run.get("passes")]
    if not selected:
        return []
    parts = [("texrnd_s", "TexRnd (pass 1)", "tab:blue"),
             ("zbops_s", "ZbOps (read-back)", "tab:orange"),
             ("raycast_s", "RayCast (pass 2)", "tab:red"), ("display_s", "Display", "tab:green")]
    figure, axis = pyplot.subplots(figsize=(max(6.0, 0.55 * len(selected) + 2), 4.5))
    positions, labels, group_starts = [], [], []
    position, previous_group = 0.0, None
    for run in selected:
        group = (run["dataset"], run["transfer_function"])
        if group != previous_group:
            position += 0.6 if previous_group else 0.0
            group_starts.append((position, "%s\n%s" % group))
            previous_group = group
        positions.append(position)
        labels.append(run["renderer"].replace("hybrid-", ""))
        position += 1.0
    bottoms = [0.0] * len(selected)
    for key, label, colour in parts:
        heights = [run["passes"][key] for run in selected]
        axis.bar(positions, heights, bottom=bottoms, color=colour, label=label, width=0.8)
        bottoms = [b + h for b, h in zip(bottoms, heights)]
    for x, run, top in zip(positions, selected, bottoms):
        axis.annotate("%.0f" % run["passes"]["samples_per_ray"], (x, top), ha="center",
                      fontsize=7, textcoords="offset points", xytext=(0, 2))
    peer_label_used = False
    for x, run in zip(positions, selected):
        peer = analysis.run_at(report["runs"], run["case"], "pip-fixed-point", distance)
        if peer:
            axis.plot([x - 0.4, x + 0.4], [peer["still_median_s"]] * 2, color="black",
                      linewidth=1.5, label=None if peer_label_used else
                      "pip fixed-point still frame")
            peer_label_used = True
    axis.set_xticks(positions)
    axis.set_xticklabels(labels, fontsize=7)
    for start, text in group_starts:
        axis.annotate(text, (start - 0.4, 0), xycoords=("data", "axes fraction"),
                      xytext=(0, -30), textcoords="offset points", fontsize=8, va="top")
    axis.set_ylabel("seconds (median still frame)")
    size = report["benchmark"]["settings"]["size"]
    axis.set_title("Our mapper's passes, view %s, %g voxel, %dx%d (numbers: samples per ray)" % (
        view, distance, size, size), fontsize=9)
    axis.legend(fontsize=8)
    figure.tight_layout()
    figure.subplots_adjust(bottom=0.25)
    path = os.path.join(output_dir, "passes.png")
    figure.savefig(path, dpi=110)
    pyplot.close(figure)
    return [path]


def plot_ratios(report, output_dir):
    """Per case and peer, our time over the peer's at equal step and at matched error, on a log
    axis with the targets (0.3x, none above 0.5x) drawn in."""
    compared = analysis.comparisons(report)
    peers = [name for name in analysis.peers_run(report)]
    if not compared["equal_step"] and not compared["matched_error"]:
        return []
    cases = analysis.case_ids(report)
    figure, axes = pyplot.subplots(1, 2, figsize=(max(8.0, 0.5 * len(cases) + 5), 4.8),
                                   sharey=True, squeeze=False)
    width = 0.8 / max(1, len(peers))
    for axis, (kind, title) in zip(axes[0], (
            ("equal_step", "at equal step (%g voxel)" % analysis.table1_distance(report)),
            ("matched_error", "at matched error"))):
        for index, peer in enumerate(peers):
            ratios = {c["case"]: c["ours_over_peer"] for c in compared[kind] if c["peer"] == peer}
            xs = [position + (index - (len(peers) - 1) / 2) * width
                  for position, case_id in enumerate(cases) if case_id in ratios]
            ys = [ratios[case_id] for case_id in cases if case_id in ratios]
            if ys:
                colour, _ = RENDERER_STYLES.get(peer, ("black", "."))
                axis.bar(xs, ys, width=width, color=colour, label=legend_label(peer),
                         hatch="//" if renderers.family_of(peer) == "debian" else None)
        axis.axhline(1.0, color="black", linewidth=0.8)
        axis.axhline(analysis.TARGET_RATIO, color="tab:green", linestyle="--", linewidth=1,
                     label="target %gx (vs pip fixed-point)" % analysis.TARGET_RATIO)
        axis.axhline(analysis.TARGET_WORST_RATIO, color="tab:orange", linestyle=":",
                     linewidth=1, label="none above %gx" % analysis.TARGET_WORST_RATIO)
        axis.set_yscale("log")
        axis.set_xticks(range(len(cases)))
        axis.set_xticklabels(cases, rotation=60, ha="right", fontsize=7)
        axis.set_title("our time / peer's time, " + title, fontsize=9)
        axis.grid(True, axis="y", which="both", alpha=0.3)
    axes[0][0].set_ylabel("ours / peer (below 1: ours faster)")
    axes[0][1].legend(fontsize=7, loc="best")
    figure.tight_layout()
    path = os.path.join(output_dir, "ratios.png")
    figure.savefig(path, dpi=110)
    pyplot.close(figure)
    return [path]


def write_plots(report, output_dir):
    return (plot_pareto(report, output_dir) + plot_passes(report, output_dir) +
            plot_ratios(report, output_dir))
