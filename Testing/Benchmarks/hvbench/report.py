"""results.md: the Markdown report of a run, from its results alone (no VTK)."""
from . import analysis, kernels, measurement, paraview, renderers
from .analysis import (format_distance, format_psnr, format_ratio, format_seconds,
                       HEADLINE_RENDERER)

READING_GUIDE = """\
## How to read this

- **Renderers.** `{headline}` is this project's mapper at its defaults (brick-face pass 1, empty-space leaping);
  the other `hybrid-*` rows are its other pass-1 modes and thread counts. `pip-*` are VTK's
  mappers from the optimised pip wheel ({pip_vtk}), each rendered by a separate peer process
  (`hvbench/peer.py`) from the same scene description (`scenes/<case>.json`: data file, scalar
  range, transfer-function nodes, shading, camera, window, sample distances): these are the
  headline peers. `fixed-point` and `gpu` are the same mappers from Debian's ParaView VTK, which
  is compiled -O0 (about 1.7x too slow): an extra column, **Debian -O0 (not a headline peer)**.
  The fixed-point mappers run at full quality (AutoAdjustSampleDistances off,
  ImageSampleDistance 1, LockSampleDistanceToInputSpacing off, all cores); the GPU mappers with
  AutoAdjustSampleDistances off and no jittering, on `{gl_renderer}`; `pip-smart` is
  vtkSmartVolumeMapper in its default mode, given the same sample distance (it reports the
  mapper it picked; the mappers it creates lock their step to the input spacing, so it samples
  at a step of its own whatever is asked: it is run at {table1:g} voxel only).
- **Interleaving.** Each case runs {rounds} round(s): a batch of the pip peers in a fresh peer
  process, then this process's runs of `{headline}` and the thread-scaling runs; the other
  `hybrid-*` modes and Debian's peers run in the first round only. Times are medians over all
  rounds' still frames; ratios are ratios of those medians.
- **Times** are wall-clock seconds around `vtkRenderWindow::Render()`, one offscreen window of
  `{size}x{size}` pixels per process, one renderer at a time. *first*: the first frame of a
  fresh mapper (its set-up included; median over the rounds); *median* and *min*: over
  {frames} still frames per round ({all_frames} in the one round of a first-round-only
  renderer), between which the camera turns by {jitter:g} degree and back (so that
  no renderer can show its last image again; the last one, whose pixels are kept, is at the
  exact camera); *TF edit*: the frame right after one node of the scalar opacity function is
  lowered by 2%. On these shared machines times drift: compare ratios within one run.
- **Sample distance** is in voxels: the smallest voxel spacing times this factor, given to
  each mapper in its own units (world units; the GPU mapper's data units are the same here).
- **Error** is against the reference image of the optical model (`shared/docs/optical-model.md`,
  step = smallest spacing x {step_fraction:g}), computed by `vtkHybridVolumeReference` for the
  same camera, window and property, compared by `vtkHybridVolumeImageCompare` with the 8-bit
  pixels of the last still frame of the first round (the peer process hands its pixels back as
  `.npy`): PSNR in dB (higher is better), RMSE in 1/255 steps, *max* the largest channel
  difference in 1/255 steps, *bad* the fraction of pixels off by more than 2/255.
- **Memory.** *peak +MiB* in the run tables is the peak RSS during a run (VmHWM, reset before
  each run) minus the RSS before it, in the process that ran it (first round). The clean
  comparison is *fresh-process memory*: `{headline}` (Debian's Python) and `pip-fixed-point`
  (the wheel's) each render the case alone in a new process at {table1:g} voxel, and the peak
  RSS they add on top of the data set and the window is reported.
- **Ratios** are this project's time over the peer's (below 1: this project is faster), as the
  targets are written. *At equal step*: both at {table1:g} voxel. *At matched error*: the
  target is the lower of the two renderers' best PSNRs over the sample distances run; for each
  renderer the fastest setting (median still frame) that reaches it is taken. The sample
  distances form a coarse grid (factors of 2), so both PSNRs are printed.
"""


def markdown_table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(str(cell) for cell in row) + " |" for row in rows]
    return "\n".join(lines) + "\n"


def time_and_error(summary, with_step=True):
    text = "%s s, %s dB" % (format_seconds(summary["still_median_s"]),
                            format_psnr(summary["psnr_db"]))
    return text + (" @ %s" % format_distance(summary["sample_distance_voxels"])
                   if with_step else "")


def peer_label(name):
    family = renderers.family_of(name)
    return name + (" (Debian -O0, not a headline peer)" if family == "debian" else "")


def machine_section(report):
    machine = report["machine"]
    out = ["## Machine\n\n", markdown_table(
        ["CPU", "cores", "memory", "OpenGL renderer", "OpenGL version", "VTK (this process)",
         "load at start"],
        [[machine["cpu"], machine["cores_available_to_process"],
          "%d MiB" % machine["memory_total_mib"], machine["opengl"].get("renderer", "?"),
          machine["opengl"].get("version", "?"), machine["vtk_version"],
          " ".join(map(str, machine["load_average_at_start"]))]])]
    peer = report.get("peer_process")
    if peer:
        process = peer.get("process", {})
        out.append("\nPeer process: `%s`, VTK %s, numpy %s, OpenGL renderer %s (%s), SMP "
                   "backend %s, start-up (imports, data, window) %s s.\n" % (
                       peer["python"], peer["versions"]["vtk"], peer["versions"]["numpy"],
                       process.get("opengl", {}).get("renderer", "?"),
                       process.get("render_window_class", "?"),
                       process.get("vtk_smp_backend", "?"),
                       format_seconds(peer.get("startup_s"))))
    return "".join(out)


def headline_section(report):
    out = ["## Headline: one line per target\n\n"]
    out += ["- %s\n" % line for line in analysis.headline_lines(report)]
    compared = analysis.comparisons(report)
    matched = compared["matched_error"]
    if matched:
        rows = [[c["case"], peer_label(c["peer"]), format_psnr(c["psnr_target_db"]),
                 time_and_error(c["own"]), time_and_error(c["peer_run"]),
                 format_ratio(c["ours_over_peer"]),
                 "%s / %s" % (format_psnr(c["own_best_psnr_db"]),
                              format_psnr(c["peer_best_psnr_db"]))] for c in matched]
        out.append("\n### At matched error\n\nMedian still frame, PSNR @ sample distance in "
                   "voxels (see *How to read this*):\n\n")
        out.append(markdown_table(["case", "peer", "target dB", HEADLINE_RENDERER, "peer",
                                   "ours / peer", "best dB ours / peer"], rows))
    return "".join(out)


def equal_step_section(report):
    """Per case, ours and every peer at the Table-1 step: times, PSNR and ratios side by side."""
    voxels = analysis.table1_distance(report)
    peers = analysis.peers_run(report)
    runs = report["runs"]
    rows = []
    for case_id in analysis.case_ids(report):
        own = analysis.run_at(runs, case_id, HEADLINE_RENDERER, voxels)
        if not own:
            continue
        row = [case_id, "%s (%s dB)" % (format_seconds(own["still_median_s"]),
                                        format_psnr(analysis.psnr_of(own)))]
        for peer in peers:
            run = analysis.run_at(runs, case_id, peer, voxels)
            if run:
                picked = (run.get("mapper_statistics") or {}).get("last_used_render_mode_name")
                row += ["%s (%s dB%s)" % (format_seconds(run["still_median_s"]),
                                          format_psnr(analysis.psnr_of(run)),
                                          ", " + picked if picked else ""),
                        format_ratio(own["still_median_s"] / run["still_median_s"])]
            else:
                row += ["-", "-"]
        rows.append(row)
    if not rows:
        return ""
    header = ["case", HEADLINE_RENDERER + " s (PSNR)"]
    for peer in peers:
        header += [peer_label(peer) + " s (PSNR)", "ours / " + peer]
    return ("## At equal step (%g voxel)\n\nMedian still frames (PSNR); ratios ours / peer.\n\n"
            % voxels + markdown_table(header, rows))


PASS_HEADER = ["#Smp", "oracle #Smp", "#Smp / oracle", "TexRnd s", "ZbOps s", "RayCast s",
               "Display s", "Total s"]


def pass_cells(passes):
    """Table 1 cells of one run of our mapper (medians over its still frames)."""
    def number(key):
        value = passes.get(key)
        return "-" if value is None else "%.1f" % value
    return [number("samples_per_ray"), number("oracle_samples_per_ray"),
            number("samples_over_oracle")] + [
        format_seconds(passes[key]) for key in ("texrnd_s", "zbops_s", "raycast_s", "display_s",
                                                "total_s")]


def table1_section(report):
    selected, view, voxels = analysis.table1_runs(report)
    selected = [run for run in selected if run.get("passes")]
    size = report["benchmark"]["settings"]["size"]
    out = ["## The paper's Table 1, with the peers\n\n"]
    if not selected:
        return out[0] + "No runs of our mapper.\n"
    out.append("View `%s`, sample distance %g voxel, %dx%d, medians over the still frames. #Smp: "
               "samples per ray cast; oracle #Smp: the samples per ray cast an ideal skipper "
               "would still take (first to last visible sample before termination); #Smp / "
               "oracle: all samples over the oracle's (comparable across pass-1 modes, which "
               "cast different numbers of rays). Times in seconds; *frame*: the median still "
               "frame around Render(); the peers' columns are their median still frames at the "
               "same step. *Display* is the time of the OpenGL calls of the hand-back: llvmpipe "
               "draws its quad after the mapper returns (2-3 ms at 512x512, measured with a "
               "glFinish), which *frame* holds and *Total* does not. Chart: `passes.png`.\n\n"
               % (view, voxels, size, size))
    peers = analysis.peers_run(report)
    headline_rows = []
    for run in selected:
        if run["renderer"] != HEADLINE_RENDERER:
            continue
        row = [run["dataset"], run["transfer_function"]] + pass_cells(run["passes"]) + [
            format_seconds(run["still_median_s"])]
        for peer in peers:
            other = analysis.run_at(report["runs"], run["case"], peer, voxels)
            row.append(format_seconds(other["still_median_s"]) if other else "-")
        fixed = analysis.run_at(report["runs"], run["case"], "pip-fixed-point", voxels)
        row.append(format_ratio(run["still_median_s"] / fixed["still_median_s"])
                   if fixed else "-")
        headline_rows.append(row)
    out.append(markdown_table(["data", "TF"] + PASS_HEADER + ["frame s"] +
                              [peer_label(peer) + " s" for peer in peers] +
                              ["ours / pip-fixed-point"], headline_rows))
    others = [run for run in selected if run["renderer"] != HEADLINE_RENDERER]
    if others:
        out.append("\nThe other modes of our mapper at the same step:\n\n")
        out.append(markdown_table(["data", "TF", "renderer"] + PASS_HEADER + ["frame s"], [
            [run["dataset"], run["transfer_function"], run["renderer"]] +
            pass_cells(run["passes"]) + [format_seconds(run["still_median_s"])]
            for run in others]))
    return "".join(out)


def shares_section(report):
    rows = []
    for run in analysis.headline_runs_at_table1(report):
        shares = analysis.pass_shares(run)
        if shares:
            rows.append([run["case"]] + ["%.0f%%" % (100 * shares[key]) for key in (
                "texrnd_s", "zbops_s", "raycast_s", "display_s")] +
                [format_seconds(run["passes"]["total_s"])])
    if not rows:
        return ""
    return ("## Pass shares of our frame (%s, %g voxel)\n\nEach pass's time over the mapper's "
            "whole Render call (GetLastTotalTime); the rest is set-up and bookkeeping. The quad "
            "of the hand-back, which llvmpipe draws after the call returns, is not counted "
            "(see Table 1).\n\n" % (
                HEADLINE_RENDERER, analysis.table1_distance(report)) +
            markdown_table(["case", "TexRnd (pass 1)", "ZbOps (read-back)", "RayCast (pass 2)",
                            "Display", "Total s"], rows))


def thread_section(report):
    rows = analysis.thread_scaling(report)
    if not rows:
        return ""
    return ("## Thread scaling of our mapper (%g voxel)\n\nSetNumberOfThreads(1) against "
            "SetNumberOfThreads(2), interleaved in every round; this machine has %s cores, "
            "shared with whatever else runs on it. The setting is pass 2's: pass 1 runs in "
            "OpenGL (on llvmpipe's own threads here), so the frame's speed-up is bounded by "
            "the ray-casting share.\n\n"
            % (analysis.table1_distance(report),
               report["machine"].get("cores_available_to_process", "?")) +
            markdown_table(["case", "1 thread s", "2 threads s", "speed-up",
                            "RayCast speed-up"], [
                [row["case"], format_seconds(row["one_thread_s"]),
                 format_seconds(row["two_threads_s"]), "%.2fx" % row["speed_up"],
                 "-" if row["ray_cast_speed_up"] is None else "%.2fx" % row["ray_cast_speed_up"]]
                for row in rows]))


def memory_section(report):
    rows = analysis.fresh_memory(report)
    if not rows:
        return ""

    def mib(value):
        return "-" if value is None else "%.0f" % value
    return ("## Memory: each alone in a fresh process (%g voxel)\n\nPeak RSS added by the "
            "renderer over its whole run (first frame, still frames, TF edit) on top of the "
            "process with the data set loaded and a window open, in MiB; on each data set's "
            "first case (memory depends on the data and the window, hardly on the transfer "
            "function or the view).\n\n" %
            analysis.table1_distance(report) +
            markdown_table(["case", HEADLINE_RENDERER + " MiB", analysis.MEMORY_PEER + " MiB",
                            "ours / peer"],
                           [[row["case"], mib(row["ours_mib"]), mib(row["peer_mib"]),
                             format_ratio(row["ratio"])] for row in rows]))


def tf_edit_section(report):
    rows = analysis.tf_edit_ratios(report)
    if not rows:
        return ""
    return ("## The frame after a transfer-function edit (%g voxel)\n\nOne opacity node lowered "
            "by 2%%, then one frame; its time over the median still frame.\n\n" %
            analysis.table1_distance(report) +
            markdown_table(["case", "renderer", "TF edit s", "still s", "TF edit / still"], [
                [row["case"], peer_label(row["renderer"]), format_seconds(row["tf_edit_s"]),
                 format_seconds(row["still_s"]), "%.2fx" % row["ratio"]] for row in rows]))


def preview_section(report):
    """Frame rate of the interactive preview (pass 1's own image) against the still frame."""
    rows = []
    for run in report["runs"]:
        if run.get("preview_median_s"):
            rows.append([run["case"], format_seconds(run["preview_median_s"]),
                         "%.1f" % (1.0 / run["preview_median_s"]),
                         format_seconds(run["still_median_s"]),
                         "%.1f" % (1.0 / run["still_median_s"])])
    if not rows:
        return ""
    return ("## Interaction: preview against still frames\n\n"
            "The preview is what the mapper shows while the user interacts (pass 1's composited "
            "slices, unshaded, no rays); the still frame casts rays (%s at %g voxel). Medians; "
            "on llvmpipe pass 1 runs on the CPU too, so the preview is not always the faster.\n\n"
            % (HEADLINE_RENDERER, analysis.table1_distance(report))
            + markdown_table(["case", "preview s", "preview fps", "still s", "still fps"], rows))


def every_run_section(report):
    rows = []
    for run in report["runs"]:
        error = run.get("error") or {}
        memory = run["memory"]
        rows.append([
            run["case"], run["renderer"], renderers.FAMILY_LABELS.get(run["family"], "?"),
            format_distance(run["sample_distance_voxels"]), run.get("rounds", 1),
            format_seconds(run["first_frame_s"]), format_seconds(run["still_median_s"]),
            format_seconds(run["still_min_s"]), format_seconds(run["tf_edit_frame_s"]),
            format_psnr(analysis.psnr_of(run)),
            "%.2f" % (255 * error["rmse"]) if error else "-",
            "%.0f" % error["max_255"] if error else "-",
            "%.1f%%" % (100 * error["bad_fraction"]) if error else "-",
            "%.0f" % memory["peak_rss_mib"],
            "-" if memory["peak_growth_mib"] is None else "%+.0f" % memory["peak_growth_mib"]])
    out = ["## Every run\n\n", markdown_table(
        ["case", "renderer", "build", "step (voxels)", "rounds", "first s", "median s", "min s",
         "TF edit s", "PSNR dB", "RMSE /255", "max /255", "bad", "peak RSS MiB", "peak +MiB"],
        rows)]
    rows = [[run["case"], run["renderer"], format_distance(run["sample_distance_voxels"])] +
            pass_cells(run["passes"]) + [format_seconds(run["still_median_s"])]
            for run in report["runs"] if run.get("passes")]
    if rows:
        out.append("\n## Our mapper's passes in every run (medians over the still frames)\n\n")
        out.append(markdown_table(["case", "renderer", "step (voxels)"] + PASS_HEADER +
                                  ["frame s"], rows))
    return "".join(out)


def markdown_report(report):
    report = analysis.upgrade(report)
    benchmark = report["benchmark"]
    settings = benchmark["settings"]
    git = benchmark["git"]
    peer = report.get("peer_process") or {}
    out = ["# HybridVolume benchmark (%s run)\n\n" % benchmark["mode"],
           "Run %s, %.0f s%s, commit `%s`%s.\nCommand: `%s`.\n\n" % (
               benchmark["started"], benchmark.get("wall_s", 0.0),
               " (partial: the run stopped early)" if benchmark.get("partial") else "",
               git.get("describe"),
               " (with uncommitted changes)" if git.get("uncommitted_changes") else "",
               benchmark["command"]),
           machine_section(report), "\n",
           READING_GUIDE.format(
               headline=HEADLINE_RENDERER, size=settings["size"], frames=settings["frames"],
               all_frames=settings["frames"] * settings["rounds"],
               rounds=settings["rounds"], step_fraction=settings["step_fraction"],
               table1=analysis.table1_distance(report),
               jitter=measurement.JITTER_DEGREES,
               gl_renderer=report["machine"]["opengl"].get("renderer", "?"),
               pip_vtk="vtk %s" % peer["versions"]["vtk"] if peer.get("versions")
               else "not in this run")]
    if report.get("schema", 1) < 2:
        out.append("- **Note:** these results are of the one-process benchmark (results schema "
                   "1): no pip peers, one round, no thread scaling and no fresh-process memory; "
                   "the `fixed-point` and `gpu` peers are Debian's -O0 build.\n")
    out += ["- **Note:** %s\n" % note for note in report["notes"]]
    sections = [headline_section(report), equal_step_section(report), table1_section(report),
                shares_section(report), thread_section(report), memory_section(report),
                tf_edit_section(report), preview_section(report),
                paraview.section(report.get("paraview")), kernels.section(report.get("kernels")),
                every_run_section(report)]
    out += ["\n" + section for section in sections if section]
    if report["problems"]:
        out.append("\n## Problems\n\n" + "".join("- %s\n" % p for p in report["problems"]))
    return "".join(out)
