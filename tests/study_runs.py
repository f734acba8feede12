"""Quick-profile study runs shared by the study and results-safety tests."""

from iwmlib.studies import run_study

#: A small layout subset keeps the quick studies fast.
LAYOUTS = ("I-1", "III-3")


def quick_run(name, results_dir, **kwargs):
    """``run_study(name, "quick")`` on :data:`LAYOUTS`, in-process, without progress bars."""
    kwargs.setdefault("layouts", LAYOUTS)
    kwargs.setdefault("n_jobs", 1)
    return run_study(name, "quick", results_dir=results_dir, progress=False, **kwargs)


def without_times(records):
    """Records without the wall times (which differ between runs)."""
    return [{k: v for k, v in rec.items() if k != "wall_time_s"} for rec in records]
