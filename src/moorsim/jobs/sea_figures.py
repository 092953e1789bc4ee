"""The figures of one sea state's runs: the first run's time series, every run's tension box
plot and the decay histories.

Drawn as a task of the batch (:func:`moorsim.jobs.tasks.sea_figures_task`) once the sea
state's runs are done, on a worker, while other runs go on; post-processing draws them in
process only if that task could not (:func:`moorsim.jobs.time_domain.assemble_time_domain`).
"""
from __future__ import annotations

from pathlib import Path

__all__ = ["draw_sea_figures", "sea_figures_entry"]


def sea_figures_entry(case_name: str, runs: list[dict], decay: list[dict], folder: Path, discard: float, sea: str,
                      allowable: float | None) -> dict:
    """:func:`draw_sea_figures` as the sea state's summary wants it: ``{"figures": [...]}``, or
    ``{"figures": [], "figures_error": ...}`` if drawing failed. Figures are a view of the runs on
    disk: a failure to draw them is said, and loses no result."""
    try:
        return {"figures": draw_sea_figures(case_name, runs, decay, Path(folder), discard, sea, allowable)}
    except Exception as exc:
        return {"figures": [], "figures_error": f"{type(exc).__name__}: {exc}"}


def draw_sea_figures(case_name: str, runs: list[dict], decay: list[dict], folder: Path, discard: float, sea: str,
                     allowable: float | None) -> list[str]:
    """Time series of the first run and tension box plots of all runs of a sea state, and its decays.

    ``runs`` and ``decay`` are the finished runs' and decay tests' entries (their ``file``
    is read); ``discard`` (s) the start-up left out of the statistics; ``allowable`` (N) the
    line drawn on the box plots. Returns the figure paths.
    """
    import xarray as xr

    from moorsim.report.decay_figures import plot_decay_records
    from moorsim.report.time_domain_figures import plot_tension_boxes, plot_time_series

    decay_fig = plot_decay_records(decay, folder / "decay.png",
                                   title=f"{case_name}: free decay (no waves, wind or current)")
    decay_figs = [str(decay_fig)] if decay_fig is not None else []
    datasets = {}
    several = len({r.get("lines_model") for r in runs}) > 1
    for r in runs:
        if r.get("file"):
            model = f" {r.get('lines_model')}" if several else ""
            datasets[f"{r['condition']}{model} seed {r['seed']}"] = xr.open_dataset(r["file"], engine="h5netcdf")
    if not datasets:
        return decay_figs
    try:
        label, first = next(iter(datasets.items()))
        figs = [plot_time_series(first, folder / "time_series.png", title=f"{case_name} / {sea}: {label}",
                                 discard=discard),
                plot_tension_boxes(datasets, folder / "tension_boxes.png", title=f"{case_name} / {sea}: line tension",
                                   discard=discard, allowable=allowable)]
    finally:
        for ds in datasets.values():
            ds.close()
    return decay_figs + [str(f) for f in figs]
