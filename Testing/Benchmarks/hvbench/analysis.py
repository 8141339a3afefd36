"""Comparisons and headline figures, computed from a report's runs alone (so that --remake
gives the same figures as the run that measured them). Pure Python, no VTK.

Ratios are this project's time over the peer's (below 1: this project is faster), the way the
project's targets are written (issue 8: at most 0.3x the pip fixed-point mapper's time, none
above 0.5x).
"""
import math
import statistics

from . import renderers

HEADLINE_RENDERER = renderers.HEADLINE_RENDERER
# Table 1 of the paper: 0.5 voxel (the mapper's default step) from the oblique view.
TABLE1_SAMPLE_DISTANCE = 0.5
TABLE1_VIEW = "oblique"
# Issue 8's targets for this project's time over the pip fixed-point mapper's.
TARGET_PEER = "pip-fixed-point"
TARGET_RATIO = 0.3
TARGET_WORST_RATIO = 0.5
THREAD_SCALING = ("hybrid-t1", "hybrid-t2")
MEMORY_PEER = TARGET_PEER


# ------------------------------------------------------------------------------------------------
# Formatting (shared by the console, the report and the plots)
# ------------------------------------------------------------------------------------------------
def format_seconds(value):
    return "-" if value is None else ("%.3f" % value if value < 10 else "%.1f" % value)


def format_psnr(value):
    if value is None:
        return "-"
    return "identical" if math.isinf(value) else "%.1f" % value


def format_distance(voxels):
    return "%g" % voxels


def format_ratio(value):
    return "-" if value is None else "%.2fx" % value


# ------------------------------------------------------------------------------------------------
# Reading a report
# ------------------------------------------------------------------------------------------------
def upgrade(report):
    """A report of any schema in the layout analysis reads (in place). Schema 1 (the one-process
    benchmark) had Debian's peers as family "peer", one round, and stored comparisons that are
    recomputed here."""
    for run in report["runs"]:
        if run.get("family") in (None, "peer"):
            run["family"] = renderers.family_of(run["renderer"])
    settings = report["benchmark"]["settings"]
    settings.setdefault("rounds", 1)
    settings.setdefault("table1_distance", min(
        settings["sample_distances"], key=lambda d: abs(d - TABLE1_SAMPLE_DISTANCE)))
    report.setdefault("peer_process", None)
    report.pop("matched_error", None)
    report.pop("equal_step", None)
    return report


def runs_of(runs, case_id, renderer_name):
    return [run for run in runs if run["case"] == case_id and run["renderer"] == renderer_name]


def run_at(runs, case_id, renderer_name, voxels):
    found = [run for run in runs_of(runs, case_id, renderer_name)
             if run["sample_distance_voxels"] == voxels]
    return found[0] if found else None


def psnr_of(run):
    error = run.get("error") if run else None
    if not error:
        return None
    return error["psnr_db"] if error["psnr_db"] is not None else float("inf")


def case_ids(report):
    return [case["id"] for case in report["cases"]]


def case_record(report, case_id):
    return next(case for case in report["cases"] if case["id"] == case_id)


def renderers_run(report):
    names = {run["renderer"] for run in report["runs"]}
    order = list(renderers.RENDERERS)
    return sorted(names, key=lambda name: order.index(name) if name in order else len(order))


def peers_run(report):
    """The peers of this report: the pip peers first (the headline), then Debian's."""
    present = renderers_run(report)
    return ([name for name in present if renderers.family_of(name) == "pip"] +
            [name for name in present if renderers.family_of(name) == "debian"])


def table1_distance(report):
    return report["benchmark"]["settings"]["table1_distance"]


def geometric_mean(values):
    values = [value for value in values if value is not None and value > 0]
    return math.exp(sum(math.log(value) for value in values) / len(values)) if values else None


def spread(values):
    """{n, geomean, median, min, max} of the numbers among values (None where there are none)."""
    values = [value for value in values if value is not None]
    if not values:
        return None
    return {"n": len(values), "geomean": geometric_mean(values),
            "median": statistics.median(values), "min": min(values), "max": max(values)}


# ------------------------------------------------------------------------------------------------
# Comparisons with a peer
# ------------------------------------------------------------------------------------------------
def summary_of(run):
    return {"sample_distance_voxels": run["sample_distance_voxels"],
            "still_median_s": run["still_median_s"], "psnr_db": psnr_of(run)}


def fastest_reaching(runs, psnr_target):
    candidates = [run for run in runs if psnr_of(run) is not None and psnr_of(run) >= psnr_target]
    return min(candidates, key=lambda run: run["still_median_s"]) if candidates else None


def matched_error(runs, case_id, peer_name, own_name=HEADLINE_RENDERER):
    """The most demanding accuracy both renderers reach on this case (the lower of their best
    PSNRs), and the fastest setting of each that reaches it."""
    own, peer = runs_of(runs, case_id, own_name), runs_of(runs, case_id, peer_name)
    own_psnrs = [psnr_of(run) for run in own if psnr_of(run) is not None]
    peer_psnrs = [psnr_of(run) for run in peer if psnr_of(run) is not None]
    if not own_psnrs or not peer_psnrs:
        return None
    target = min(max(own_psnrs), max(peer_psnrs))
    own_run, peer_run = fastest_reaching(own, target), fastest_reaching(peer, target)
    return {"case": case_id, "peer": peer_name, "psnr_target_db": target,
            "own": summary_of(own_run), "peer_run": summary_of(peer_run),
            "ours_over_peer": own_run["still_median_s"] / peer_run["still_median_s"],
            "own_best_psnr_db": max(own_psnrs), "peer_best_psnr_db": max(peer_psnrs)}


def equal_step(runs, case_id, peer_name, voxels, own_name=HEADLINE_RENDERER):
    own, peer = run_at(runs, case_id, own_name, voxels), run_at(runs, case_id, peer_name, voxels)
    if not own or not peer:
        return None
    return {"case": case_id, "peer": peer_name, "own": summary_of(own),
            "peer_run": summary_of(peer),
            "ours_over_peer": own["still_median_s"] / peer["still_median_s"]}


def comparisons(report):
    """{"matched_error": [...], "equal_step": [...]} for every case and peer of the report."""
    runs, voxels = report["runs"], table1_distance(report)
    out = {"matched_error": [], "equal_step": []}
    if not any(run["renderer"] == HEADLINE_RENDERER for run in runs):
        return out
    for case_id in case_ids(report):
        for peer in peers_run(report):
            matched = matched_error(runs, case_id, peer)
            if matched:
                out["matched_error"].append(matched)
            equal = equal_step(runs, case_id, peer, voxels)
            if equal:
                out["equal_step"].append(equal)
    return out


# ------------------------------------------------------------------------------------------------
# Figures of our mapper (at the Table-1 step)
# ------------------------------------------------------------------------------------------------
def table1_runs(report, family="hybrid"):
    """Per case, the runs at the Table-1 distance from the Table-1 view (or the first view)."""
    settings = report["benchmark"]["settings"]
    view = TABLE1_VIEW if TABLE1_VIEW in settings["views"] else settings["views"][0]
    voxels = table1_distance(report)
    selected = [run for run in report["runs"] if run["view"] == view and
                run["sample_distance_voxels"] == voxels and
                (family is None or run["family"] == family)]
    return selected, view, voxels


def headline_runs_at_table1(report):
    voxels = table1_distance(report)
    return [run for run in report["runs"] if run["renderer"] == HEADLINE_RENDERER and
            run["sample_distance_voxels"] == voxels]


def pass_shares(run):
    passes = run.get("passes")
    if not passes or not passes.get("total_s"):
        return None
    total = passes["total_s"]
    return {key: passes[key] / total for key in ("texrnd_s", "zbops_s", "raycast_s",
                                                 "display_s")}


def thread_scaling(report):
    """Per case: our mapper's still frame with 1 thread over the one with 2, and the same for
    its ray casting alone (NumberOfThreads sets pass 2's threads; pass 1 runs in OpenGL, on
    llvmpipe's own threads here)."""
    voxels, rows = table1_distance(report), []
    for case_id in case_ids(report):
        one, two = (run_at(report["runs"], case_id, name, voxels) for name in THREAD_SCALING)
        if one and two:
            ray_cast = [(run.get("passes") or {}).get("raycast_s") for run in (one, two)]
            rows.append({"case": case_id, "one_thread_s": one["still_median_s"],
                         "two_threads_s": two["still_median_s"],
                         "speed_up": one["still_median_s"] / two["still_median_s"],
                         "ray_cast_speed_up": ray_cast[0] / ray_cast[1]
                         if all(ray_cast) else None})
    return rows


def fresh_memory(report):
    """Per case: the peak added memory of ours and of the pip fixed-point mapper, each alone
    in a fresh process."""
    rows = []
    for case in report["cases"]:
        measured = case.get("fresh_process_memory") or {}
        ours = measured.get(HEADLINE_RENDERER, {}).get("memory", {}).get("peak_growth_mib")
        peer = measured.get(MEMORY_PEER, {}).get("memory", {}).get("peak_growth_mib")
        if ours is not None or peer is not None:
            rows.append({"case": case["id"], "ours_mib": ours, "peer_mib": peer,
                         "ratio": ours / peer if ours is not None and peer else None})
    return rows


def tf_edit_ratios(report):
    """Per case and renderer (ours and the headline peers) at the Table-1 distance: the frame
    after a transfer-function edit over the median still frame."""
    voxels, rows = table1_distance(report), []
    for case_id in case_ids(report):
        for name in [HEADLINE_RENDERER] + renderers.HEADLINE_PEERS + ["fixed-point"]:
            run = run_at(report["runs"], case_id, name, voxels)
            if run and run.get("still_median_s"):
                rows.append({"case": case_id, "renderer": name,
                             "tf_edit_s": run["tf_edit_frame_s"],
                             "still_s": run["still_median_s"],
                             "ratio": run["tf_edit_frame_s"] / run["still_median_s"]})
    return rows


# ------------------------------------------------------------------------------------------------
# The headline
# ------------------------------------------------------------------------------------------------
def headline(report):
    """The figures of the headline summary, one entry per target (None where not measured)."""
    compared = comparisons(report)
    voxels = table1_distance(report)
    figures = {"table1_distance": voxels, "peers": {}}
    for peer in peers_run(report):
        figures["peers"][peer] = {
            "equal_step": spread([c["ours_over_peer"] for c in compared["equal_step"]
                                  if c["peer"] == peer]),
            "matched_error": spread([c["ours_over_peer"] for c in compared["matched_error"]
                                     if c["peer"] == peer]),
            "equal_step_above_worst": sum(1 for c in compared["equal_step"] if c["peer"] == peer
                                          and c["ours_over_peer"] > TARGET_WORST_RATIO),
            "matched_error_above_worst": sum(1 for c in compared["matched_error"]
                                             if c["peer"] == peer and
                                             c["ours_over_peer"] > TARGET_WORST_RATIO),
        }
    ours = headline_runs_at_table1(report)
    with_oracle = [run for run in ours if run.get("passes") and
                   run["passes"].get("oracle_samples_per_ray") is not None]
    figures["samples_per_ray"] = spread([run["passes"]["samples_per_ray"] for run in with_oracle])
    figures["oracle_samples_per_ray"] = spread([run["passes"]["oracle_samples_per_ray"]
                                                for run in with_oracle])
    figures["samples_over_oracle"] = spread([run["passes"].get("samples_over_oracle")
                                             for run in with_oracle])
    shares = [pass_shares(run) for run in ours]
    figures["pass_one_share"] = spread([share["texrnd_s"] for share in shares if share])
    figures["read_back_share"] = spread([share["zbops_s"] for share in shares if share])
    figures["ray_cast_share"] = spread([share["raycast_s"] for share in shares if share])
    scaling = thread_scaling(report)
    figures["thread_speed_up"] = spread([row["speed_up"] for row in scaling])
    figures["ray_cast_thread_speed_up"] = spread([row["ray_cast_speed_up"] for row in scaling])
    memory = fresh_memory(report)
    figures["memory_ours_mib"] = spread([row["ours_mib"] for row in memory])
    figures["memory_peer_mib"] = spread([row["peer_mib"] for row in memory])
    figures["memory_ratio"] = spread([row["ratio"] for row in memory])
    edits = tf_edit_ratios(report)
    figures["tf_edit_ratio"] = {name: spread([row["ratio"] for row in edits
                                              if row["renderer"] == name])
                                for name in {row["renderer"] for row in edits}}
    smooth = {}
    for name in [HEADLINE_RENDERER] + peers_run(report):
        values = [psnr_of(run) for run in report["runs"] if run["renderer"] == name and
                  run["transfer_function"] == "smooth" and
                  run["sample_distance_voxels"] == voxels and psnr_of(run) is not None]
        smooth[name] = spread(values)
    figures["psnr_smooth"] = smooth
    return figures


def _range(figures, fmt):
    return "%s-%s" % (fmt(figures["min"]), fmt(figures["max"]))


def headline_lines(report):
    """One line per target, plain text (Markdown-safe), honest about what is missing."""
    report = upgrade(report)
    figures = headline(report)
    voxels = figures["table1_distance"]
    lines = []
    peers = figures["peers"]

    def ratio_text(peer, kind):
        found = peers.get(peer, {}).get(kind)
        if not found:
            return None
        return "%s (geometric mean over %d cases, range %s)" % (
            format_ratio(found["geomean"]), found["n"], _range(found, format_ratio))

    fixed = TARGET_PEER
    if fixed in peers and (peers[fixed]["equal_step"] or peers[fixed]["matched_error"]):
        parts = []
        for kind, label in (("equal_step", "at equal step (%g voxel)" % voxels),
                            ("matched_error", "at matched error")):
            found = peers[fixed][kind]
            if not found:
                continue
            met = (found["geomean"] <= TARGET_RATIO and
                   peers[fixed][kind + "_above_worst"] == 0)
            parts.append("%s %s: %s; %d of %d cases above %gx" % (
                label, "met" if met else "NOT met", ratio_text(fixed, kind),
                peers[fixed][kind + "_above_worst"], found["n"], TARGET_WORST_RATIO))
        lines.append("Ours / pip vtkFixedPointVolumeRayCastMapper (target <= %gx, none above "
                     "%gx): %s." % (TARGET_RATIO, TARGET_WORST_RATIO, "; ".join(parts)))
    else:
        lines.append("Ours / pip vtkFixedPointVolumeRayCastMapper: not measured in this run "
                     "(no pip peers).")
    for peer, label in (("pip-gpu", "pip vtkGPUVolumeRayCastMapper (llvmpipe)"),
                        ("pip-smart", "pip vtkSmartVolumeMapper")):
        equal, matched = ratio_text(peer, "equal_step"), ratio_text(peer, "matched_error")
        if equal or matched:
            lines.append("Ours / %s: at equal step %s; at matched error %s." % (
                label, equal or "-", matched or "-"))
        else:
            lines.append("Ours / %s: not measured in this run." % label)
    for peer in [name for name in peers if renderers.family_of(name) == "debian"]:
        equal, matched = ratio_text(peer, "equal_step"), ratio_text(peer, "matched_error")
        lines.append("Ours / Debian -O0 %s (not a headline peer): at equal step %s; at matched "
                     "error %s." % (peer, equal or "-", matched or "-"))
    if figures["samples_per_ray"]:
        lines.append("Samples per ray at %g voxel: ours %.1f, the oracle's %.1f (medians over "
                     "%d cases); all samples / oracle samples %s (geometric mean, range %s)." % (
                         voxels, figures["samples_per_ray"]["median"],
                         figures["oracle_samples_per_ray"]["median"],
                         figures["samples_per_ray"]["n"],
                         "%.1fx" % figures["samples_over_oracle"]["geomean"]
                         if figures["samples_over_oracle"] else "-",
                         _range(figures["samples_over_oracle"], lambda v: "%.1fx" % v)
                         if figures["samples_over_oracle"] else "-"))
    else:
        lines.append("Samples per ray against the oracle: not measured in this run.")
    if figures["pass_one_share"]:
        lines.append("Pass-1 share of our frame (TexRnd / Total) at %g voxel: median %.0f%% "
                     "(range %s); read-back %.0f%%, ray casting %.0f%%." % (
                         voxels, 100 * figures["pass_one_share"]["median"],
                         _range(figures["pass_one_share"], lambda v: "%.0f%%" % (100 * v)),
                         100 * figures["read_back_share"]["median"],
                         100 * figures["ray_cast_share"]["median"]))
    if figures["thread_speed_up"]:
        found = figures["thread_speed_up"]
        ray_cast = figures["ray_cast_thread_speed_up"]
        lines.append("2-thread speed-up of our mapper (1-thread still frame / 2-thread) at %g "
                     "voxel: %.2fx (geometric mean over %d cases, range %.2f-%.2fx); of its ray "
                     "casting alone (RayCast): %s." % (
                         voxels, found["geomean"], found["n"], found["min"], found["max"],
                         "%.2fx (range %.2f-%.2fx)" % (ray_cast["geomean"], ray_cast["min"],
                                                       ray_cast["max"]) if ray_cast else "-"))
    else:
        lines.append("2-thread speed-up: not measured in this run.")
    if figures["memory_ours_mib"] or figures["memory_peer_mib"]:
        ours, peer, ratio = (figures["memory_ours_mib"], figures["memory_peer_mib"],
                             figures["memory_ratio"])
        lines.append("Peak added memory, each alone in a fresh process, at %g voxel: ours %s "
                     "MiB, pip fixed-point %s MiB (medians over the data sets); ours / "
                     "fixed-point "
                     "%s." % (voxels, "%.0f" % ours["median"] if ours else "-",
                              "%.0f" % peer["median"] if peer else "-",
                              "%.2fx (range %s)" % (ratio["median"], _range(ratio, format_ratio))
                              if ratio else "-"))
    else:
        lines.append("Peak added memory in fresh processes: not measured in this run.")
    edits = figures["tf_edit_ratio"]
    if edits.get(HEADLINE_RENDERER):
        lines.append("Frame after a transfer-function edit / still frame at %g voxel: ours "
                     "%.2fx%s (medians)." % (voxels, edits[HEADLINE_RENDERER]["median"], "".join(
                         ", %s %.2fx" % (name, edits[name]["median"])
                         for name in renderers.HEADLINE_PEERS if edits.get(name))))
    smooth = figures["psnr_smooth"]
    if smooth.get(HEADLINE_RENDERER):
        lines.append("PSNR on the smooth cases at %g voxel: ours %s dB%s." % (
            voxels, _range(smooth[HEADLINE_RENDERER], format_psnr), "".join(
                ", %s %s dB" % (name, _range(smooth[name], format_psnr))
                for name in peers_run(report) if smooth.get(name))))
    else:
        lines.append("PSNR on the smooth cases: not measured in this run.")
    return lines


# ------------------------------------------------------------------------------------------------
# Two runs of the benchmark (--compare)
# ------------------------------------------------------------------------------------------------
def compare_reports(old, new, voxels=TABLE1_SAMPLE_DISTANCE, peer=TARGET_PEER):
    """This mapper's still frames in `new` against `old`, case by case at `voxels`, beside the
    same change of `peer` (unchanged code between two runs: what it moved is the machine's):
    [{case, old_s, new_s, change, peer_old_s, peer_new_s, peer_change, corrected, old_psnr_db,
    new_psnr_db, old_samples_per_ray, new_samples_per_ray}] for the cases both have, and the
    geometric means {change, peer_change, corrected} of those with figures."""
    rows = []
    new_cases = set(case_ids(new))
    for case_id in case_ids(old):
        if case_id not in new_cases:
            continue
        ours = [run_at(report["runs"], case_id, HEADLINE_RENDERER, voxels) for report in (old, new)]
        theirs = [run_at(report["runs"], case_id, peer, voxels) for report in (old, new)]
        if ours[0] is None or ours[1] is None:
            continue
        times = [run["still_median_s"] for run in ours]
        peer_times = [run["still_median_s"] if run else None for run in theirs]
        change = times[1] / times[0] if times[0] else None
        peer_change = (peer_times[1] / peer_times[0]
                       if peer_times[0] and peer_times[1] else None)
        samples = [(run.get("passes") or {}).get("samples_per_ray") for run in ours]
        rows.append({
            "case": case_id, "old_s": times[0], "new_s": times[1], "change": change,
            "peer_old_s": peer_times[0], "peer_new_s": peer_times[1], "peer_change": peer_change,
            "corrected": change / peer_change if change and peer_change else None,
            "old_psnr_db": psnr_of(ours[0]), "new_psnr_db": psnr_of(ours[1]),
            "old_samples_per_ray": samples[0], "new_samples_per_ray": samples[1]})
    means = {key: geometric_mean([row[key] for row in rows])
             for key in ("change", "peer_change", "corrected")}
    return rows, means


def comparison_lines(old, new, voxels=TABLE1_SAMPLE_DISTANCE, peer=TARGET_PEER):
    """compare_reports as text, a line per case and one of geometric means."""
    rows, means = compare_reports(old, new, voxels, peer)
    if not rows:
        return ["no case of both runs has %s at %s voxel" % (HEADLINE_RENDERER,
                                                             format_distance(voxels))]
    samples = lambda value: "-" if value is None else "%.1f" % value
    lines = ["%s at %s voxel, new run over old; %s beside it (its code unchanged: what it moved "
             "is the machine's); corrected = ours / %s" % (
                 HEADLINE_RENDERER, format_distance(voxels), peer, peer)]
    for row in rows:
        lines.append("%-26s %s -> %s s (%s)  %s %s -> %s s (%s)  corrected %s  PSNR %s -> %s dB"
                     "  samples/ray %s -> %s" % (
                         row["case"], format_seconds(row["old_s"]), format_seconds(row["new_s"]),
                         format_ratio(row["change"]), peer, format_seconds(row["peer_old_s"]),
                         format_seconds(row["peer_new_s"]), format_ratio(row["peer_change"]),
                         format_ratio(row["corrected"]), format_psnr(row["old_psnr_db"]),
                         format_psnr(row["new_psnr_db"]), samples(row["old_samples_per_ray"]),
                         samples(row["new_samples_per_ray"])))
    lines.append("geometric means over %d cases: ours %s, %s %s, corrected %s" % (
        len(rows), format_ratio(means["change"]), peer, format_ratio(means["peer_change"]),
        format_ratio(means["corrected"])))
    return lines
