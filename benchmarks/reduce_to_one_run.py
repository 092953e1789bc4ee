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

import sys, yaml
src, dst = sys.argv[1], sys.argv[2]
d = yaml.safe_load(open(src))
a = d["analyses"]
td = a["time_domain"]
td.update(seeds=[td.get("seeds", [1])[0]], variants=False)
td.pop("decay", None)
td["sea_states"] = td["sea_states"][:1]
td.pop("conditions", None)
d["analyses"] = {"time_domain": td}
for k in ("variants", "design", "fatigue"):
    d.pop(k, None)
yaml.safe_dump(d, open(dst, "w"), sort_keys=False)
print(dst, td["duration"], td["lines"], td["seeds"])
