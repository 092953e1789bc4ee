"""A case file reduced to one three-hour run (issue 13, goal 3: end to end against moorsim 0.1.0).

The first seed of the first sea state of ``analyses.time_domain``, intact; no variants, decay,
fatigue, design checks or other analyses. Used for the end-to-end comparison in the README::

    git worktree add /tmp/old b607c26                                   # moorsim 0.1.0
    python benchmarks/reduce_to_one_run.py examples/semi_fowt.yaml new.yaml
    python benchmarks/reduce_to_one_run.py /tmp/old/examples/semi_fowt.yaml old.yaml
    PYTHONPATH=/tmp/old/src python -m moorsim.cli run old.yaml -o old1  # warm-up (BEM, numba)
    PYTHONPATH=/tmp/old/src /usr/bin/time python -m moorsim.cli run old.yaml -o old2
    moorsim run new.yaml -o new1 --workers 1                            # warm-up
    /usr/bin/time moorsim run new.yaml -o new2 --workers 1

Run:  python benchmarks/reduce_to_one_run.py CASE.yaml OUT.yaml
"""
from __future__ import annotations

import sys
from pathlib import Path

import yaml

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_td_loop import reduced  # noqa: E402


def main() -> None:
    src, dst = Path(sys.argv[1]), Path(sys.argv[2])
    data = reduced(src, None)
    data.pop("design", None)  # no design checks (and so no fatigue runs): the run itself, end to end
    td = data["analyses"]["time_domain"]
    dst.write_text(yaml.safe_dump(data, sort_keys=False))
    print(dst, td["duration"], td["lines"], td["seeds"])


if __name__ == "__main__":
    main()
