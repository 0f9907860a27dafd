#!/usr/bin/env python3
"""Tune two cost-function weights of a world with Optuna, through the fleet Python module.

    python3 examples/tune_optuna.py [--world worlds/warehouse.yaml] [--trials 30] [--seed 1]
                                    [--metric idle_time|makespan]
                                    [--turn LO:HI] [--idle LO:HI] [--grid TURNS IDLES]

Searches weights.turn and coordination.idle (by default over [0, 2] x [0, 5], README's sweep
grid) for the smallest total idle time of the team (default) or the smallest makespan: metrics that do
not grow with the weights being tuned (the performance index J does, so it would always prefer
the smallest weights). The TPE sampler is seeded, so the same command gives the same trials.
--grid "0,2" "0,5" searches exactly that grid instead (Optuna's GridSampler), as `fleet sweep
--param weights.turn=0,2 --param coordination.idle=0,5` would. Prints every trial and the best.
Needs the module built (./run.sh or ./test.sh builds build/python) and Debian's python3-optuna.
"""

import argparse
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def imports():
    """fleet (from build/python if not installed) and optuna; Debian's python3 if needed."""
    try:
        import optuna  # noqa: F401
    except ImportError:
        # another python3 first on PATH (pyenv, a venv) without Debian's python3-optuna
        if os.path.exists("/usr/bin/python3") and os.path.realpath(sys.executable) != os.path.realpath(
                "/usr/bin/python3") and not os.environ.get("FLEET_NO_REEXEC"):
            os.environ["FLEET_NO_REEXEC"] = "1"
            os.execv("/usr/bin/python3", ["/usr/bin/python3", *sys.argv])
        sys.exit("tune_optuna.py: needs Optuna: apt-get install python3-optuna")
    try:
        import fleet  # noqa: F401
    except ImportError:
        sys.path.insert(0, os.path.join(ROOT, "build", "python"))
        try:
            import fleet  # noqa: F401
        except ImportError as e:
            sys.exit(f"tune_optuna.py: no fleet module ({e}); build it first: ./run.sh")


def interval(text, what):
    try:
        lo, hi = (float(v) for v in text.split(":"))
    except ValueError:
        sys.exit(f"tune_optuna.py: --{what} wants LO:HI, got {text!r}")
    if not lo <= hi:
        sys.exit(f"tune_optuna.py: --{what}: LO must be <= HI, got {text!r}")
    return lo, hi


def values(text, what):
    try:
        return [float(v) for v in text.split(",")]
    except ValueError:
        sys.exit(f"tune_optuna.py: --grid {what} wants a list like 0,0.5,1, got {text!r}")


def metric_of(summary, metric):
    if summary["status"] != "ok":
        return float("inf")  # a run that did not finish (timeout, deadlock) is never the best
    if metric == "makespan":
        return summary["makespan"]
    return sum(r["idle_time"] for r in summary["robots"])


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--world", default=os.path.join(ROOT, "worlds", "warehouse.yaml"))
    parser.add_argument("--trials", type=int, default=30)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--metric", choices=["idle_time", "makespan"], default="idle_time")
    parser.add_argument("--turn", default="0:2")
    parser.add_argument("--idle", default="0:5")
    parser.add_argument("--grid", nargs=2, metavar=("TURNS", "IDLES"))
    args = parser.parse_args(argv)
    if args.trials < 1:
        sys.exit("tune_optuna.py: --trials must be >= 1")
    imports()
    import fleet
    import optuna

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    try:
        fleet.load_world(args.world)
    except fleet.WorldError as e:
        sys.exit(f"tune_optuna.py: {e}")

    if args.grid:
        turns, idles = values(args.grid[0], "TURNS"), values(args.grid[1], "IDLES")
        sampler = optuna.samplers.GridSampler({"weights.turn": turns, "coordination.idle": idles},
                                              seed=args.seed)
        trials = min(args.trials, len(turns) * len(idles))
        suggest = lambda trial: {  # noqa: E731
            "weights.turn": trial.suggest_float("weights.turn", min(turns), max(turns)),
            "coordination.idle": trial.suggest_float("coordination.idle", min(idles), max(idles))}
    else:
        turn, idle = interval(args.turn, "turn"), interval(args.idle, "idle")
        sampler = optuna.samplers.TPESampler(seed=args.seed)
        trials = args.trials
        suggest = lambda trial: {  # noqa: E731
            "weights.turn": trial.suggest_float("weights.turn", *turn),
            "coordination.idle": trial.suggest_float("coordination.idle", *idle)}

    def objective(trial):
        overrides = suggest(trial)
        summary = fleet.run(fleet.load_world(args.world, overrides), threads=1).summary
        value = metric_of(summary, args.metric)
        print(f"trial {trial.number:3d}: weights.turn={overrides['weights.turn']:.6g} "
              f"coordination.idle={overrides['coordination.idle']:.6g} -> {args.metric} {value:.6g}",
              flush=True)
        return value

    study = optuna.create_study(direction="minimize", sampler=sampler)
    study.optimize(objective, n_trials=trials)
    best = study.best_trial
    print(f"best trial {best.number}: weights.turn={best.params['weights.turn']:.6g} "
          f"coordination.idle={best.params['coordination.idle']:.6g} -> {args.metric} {best.value:.6g}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
