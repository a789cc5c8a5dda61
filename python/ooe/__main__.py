"""python3 -m ooe: the commands that can run Python planners (a sweep file's ``python:``;
``ooe sweep`` hands such a sweep over to ``python3 -m ooe sweep`` with its options).

    python3 -m ooe sweep SWEEP.yaml --out DIR [--jobs N] [--resume [--retry-failed]]
            [--shard I/N | auto] [--progress | --quiet] [--set K=V]
    python3 -m ooe run SCENARIO.yaml --planner NAME [--seed S] [--minutes M] [--out DIR]
            [--python FILE.py ...] [--set K=V]
    python3 -m ooe analyze DIR

Exit status as ``ooe``'s: 0 done, 2 bad input (the message names file, line and key), 4 output
that cannot be written, 1 a failed trial (run).
"""

import argparse
import sys

import ooe


def _sets(items):
    out = {}
    for item in items or []:
        key, sep, value = item.partition("=")
        if not sep or not key:
            raise ooe.InputError(f"--set: expected KEY=VALUE, got '{item}'")
        out[key] = value
    return out


def main(argv=None):
    p = argparse.ArgumentParser(prog="python3 -m ooe", description=__doc__.split("\n\n")[0])
    sub = p.add_subparsers(dest="command", required=True)
    s = sub.add_parser("sweep", help="run a sweep file (its python: files loaded first)")
    s.add_argument("sweep")
    s.add_argument("--out", required=True)
    s.add_argument("--jobs", type=int)
    s.add_argument("--resume", action="store_true")
    s.add_argument("--retry-failed", action="store_true")
    s.add_argument("--shard")
    s.add_argument("--progress", action="store_true")
    s.add_argument("--quiet", action="store_true")
    s.add_argument("--set", action="append", metavar="KEY=VALUE")
    r = sub.add_parser("run", help="run one trial")
    r.add_argument("scenario")
    r.add_argument("--planner", required=True)
    r.add_argument("--seed", type=int, default=1)
    r.add_argument("--minutes", type=float)
    r.add_argument("--out", default="results/run")
    r.add_argument("--python", action="append", metavar="FILE.py",
                   help="a Python file that registers planners (repeatable)")
    r.add_argument("--set", action="append", metavar="KEY=VALUE")
    a = sub.add_parser("analyze", help="found times, summary.csv and stats.json")
    a.add_argument("dir")
    args = p.parse_args(argv)
    try:
        if args.command == "sweep":
            if args.progress and args.quiet:
                raise ooe.InputError("--progress and --quiet: choose one")
            rep = ooe.sweep(args.sweep, args.out, jobs=args.jobs, resume=args.resume,
                            retry_failed=args.retry_failed, progress=not args.quiet,
                            set=_sets(args.set), shard=args.shard)
            statuses = ", ".join(f"{n} {k}" for k, n in sorted(rep["by_status"].items()))
            if rep["failed"]:
                print(f"python3 -m ooe sweep: {rep['failed']} trial(s) failed; see their "
                      "trial.json message", file=sys.stderr)
            print(f"sweep {args.sweep}: {rep['trials']} trials, ran {rep['ran']}"
                  f"{' (' + statuses + ')' if statuses else ''}, skipped {rep['skipped']} "
                  f"complete, {rep['wall_s']:.1f} s; results in {args.out}")
            return 0
        if args.command == "run":
            for f in args.python or []:
                ooe.load_python(f)
            t = ooe.run_trial(args.scenario, args.planner, seed=args.seed, out=args.out,
                              minutes=args.minutes, set=_sets(args.set))
            print(f"{t['scenario']}: {t['status']}{': ' + t['message'] if t['message'] else ''}")
            print(t["dir"] + "/trial.json")
            return 1 if t["status"] == "failed" else 0
        stats = ooe.analyze(args.dir)
        for w in stats["warnings"]:
            print(f"python3 -m ooe analyze: warning: {w}", file=sys.stderr)
        print(f"wrote {args.dir}/summary.csv and {args.dir}/stats.json")
        return 0
    except ooe.InputError as e:
        print(f"python3 -m ooe {args.command}: error: {e}", file=sys.stderr)
        return 2
    except ooe.OutputError as e:
        print(f"python3 -m ooe {args.command}: cannot write output: {e}", file=sys.stderr)
        return 4


if __name__ == "__main__":
    sys.exit(main())
