"""Many searches as Ray tasks: the paper's Table 6 (three environments × two fitters), each
cell training its oracle and searching, on a local Ray instance or a Ray cluster, with the
programs `pirl reproduce table6` finds.

    .venv/bin/python python/examples/ray_sweep.py                 # Table 6's smoke run
    .venv/bin/python python/examples/ray_sweep.py --paper --compare out/table6.json
    .venv/bin/python python/examples/ray_sweep.py --address auto  # on the cluster this
                                                                  # machine belongs to

On a cluster every node needs pirl installed (`pip install` of the checkout, or Ray's
`runtime_env`); nothing else is shared between cells.
"""

import argparse
import json
import time

import pirl
from pirl import sweep

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--paper", action="store_true", help="Table 6's budgets (about 10 minutes on 2 cores)")
parser.add_argument("--seed", type=int, default=0)
parser.add_argument("--address", help="a Ray cluster's address (default: a local instance)")
parser.add_argument("--compare", help="a table6.json from `pirl reproduce table6`, to compare programs with")
args = parser.parse_args()

# %% The cells: Table 6's, or any grid of environments × fitters × seeds (sweep.grid).
cells = sweep.table6(seed=args.seed, quick=not args.paper)

# %% Each cell is a Ray task; the rows come back in the cells' order.
started = time.monotonic()
rows = sweep.run(cells, executor="ray", ray_address=args.address)
print(f"{len(rows)} searches on Ray in {time.monotonic() - started:.0f} s")
for row in rows:
    print(f"{row['env']:15} {row['fitter']:5} reward {row['reward']:8.2f}  {row['rounded'].splitlines()[-1]}")

# %% The same programs as the command line's Table 6, cell by cell.
if args.compare:
    with open(args.compare) as f:
        report = json.load(f)
    methods = {"smt": "NDPS-SMT", "bayes": "NDPS-BOPT"}
    theirs = {(c["env"], c["method"]): c["unrounded"] for c in report["cells"] if c["unrounded"]}
    same = [pirl.Program.parse(theirs[r["env"], methods[r["fitter"]]]) == pirl.Program.parse(r["program"]) for r in rows]
    print(f"the same program as {args.compare} in {sum(same)} of {len(rows)} cells")
    if not all(same):
        raise SystemExit(1)
