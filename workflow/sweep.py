"""A parameter sweep: a base configuration and a grid (docs/phases.md, "Sweeps").

The sweep file (TOML) names the base configuration and the grid:

    name = "tiny"
    base = "../demo.toml"            # relative to the sweep file
    [grid]
    amplitude = [0.3, 0.5]           # A/d           -> drive.amplitude
    filling_fraction = [0.1, 0.16]   # phi           -> system.filling_fraction
    restitution = [0.9]              # eps           -> contact.restitution  (optional)
    hamaker = [8e-20]                # Hamaker constant in J -> vdw.hamaker          (optional)
    gravity = [0.0]                  # g in m/s^2    -> gravity.g            (optional)
    seeds = [1]                      #               -> init.seed            (default [1])
    protocols = ["random", "anneal"] # random | anneal | swap
    [runs]                           # "section.key" = value for every run
    "run.steps" = 4000
    [runs.anneal]                    # extra overrides for one protocol
    [classify]
    last = 5                         # frames pooled (classify --last)
    thresholds = "my.toml"           # optional, relative to the sweep file
    threshold = ["free_fraction_min=0.03"]  # optional overrides
    runtime = 30                     # minutes per classification (SLURM)
    mem_mb = 2000                    # per classification (SLURM)
    [simulate]
    threads = 1                      # OpenMP threads per run
    runtime = 60                     # minutes per run (SLURM)
    mem_mb = 1000                    # per run (SLURM)
    partition = "long"               # optional, SLURM partition of the runs
    [slurm]                          # optional, for Snakemake's --slurm executor
    account = "myproject"            # sbatch -A of every job
    partition = "short"              # sbatch -p of every job without its own

    [anneal]
    require_steady = true            # the start must also have a steady energy (default)

Protocols (thesis 3.4.2, 5.3.1), per line of the grid (equal phi, eps, H, g,
seed), amplitudes sorted:
- random: a random gas start (init.mode = "random").
- anneal: "a homogeneous steady state previously simulated at the same
  filling fraction but with a higher driving amplitude" (thesis 3.4.2):
  the final frame of the nearest higher-A run of the line (anneal first,
  then random, amplitude by amplitude upwards) that was classified
  homogeneous-gas or homogeneous-liquid and, unless require_steady = false,
  steady. Which one is decided when the run starts (workflow/scripts/point.py);
  with none the run fails with the labels it found. The highest A starts
  from the random run there (or from a random gas when the sweep has no
  random protocol), so it adds no run of its own.
- swap: start from the final frame of the random run at the mirrored
  amplitude (first with last, second with second-to-last, ...), the
  irreversibility test of thesis 5.3.1; needs the random protocol.
"""
import itertools
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

PROTOCOLS = ("random", "anneal", "swap")
GRID_KEYS = {
    "amplitude": "drive.amplitude",
    "filling_fraction": "system.filling_fraction",
    "restitution": "contact.restitution",
    "hamaker": "vdw.hamaker",
    "gravity": "gravity.g",
}


@dataclass
class Point:
    name: str
    protocol: str
    values: dict  # grid key -> value, plus "seed"
    source: str = ""  # name of the point whose final frame starts this one
    source_amplitude: float = None  # its A/d
    # anneal: (name, A/d) of the runs that may start it, nearest A first; the
    # first one verified homogeneous does.
    candidates: list = field(default_factory=list)
    overrides: list = field(default_factory=list)  # "section.key=value"

    def meta(self):
        """Table columns of this point, for a row of a failed run."""
        names = {"amplitude": "A_d", "filling_fraction": "phi", "restitution": "eps", "hamaker": "hamaker",
                 "gravity": "g", "seed": "seed"}
        return ["%s=%s" % (names[k], v) for k, v in self.values.items()]


def toml_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float)):
        return repr(v)
    return str(v)


def fmt(v):
    """A grid value in a point's name, at full precision (Python's shortest
    repr that reads back the same float): 0.35 and 0.3500001 name two points."""
    return repr(v) if isinstance(v, float) else str(v)


# The keys each table may hold (anything else is a typo, refused by name).
TABLE_KEYS = {
    "classify": {"last", "thresholds", "threshold", "runtime", "mem_mb", "partition"},
    "simulate": {"threads", "runtime", "mem_mb", "partition"},
    "slurm": {"account", "partition"},
}


class SweepError(ValueError):
    pass


class Sweep:
    def __init__(self, path):
        self.path = Path(path).resolve()
        with open(self.path, "rb") as f:
            data = tomllib.load(f)
        where = str(self.path)
        known = {"name", "base", "grid", "runs", "classify", "simulate", "anneal", "slurm"}
        unknown = set(data) - known
        if unknown:
            raise SweepError("%s: unknown keys %s" % (where, ", ".join(sorted(unknown))))
        self.name = data.get("name", self.path.stem)
        if "base" not in data:
            raise SweepError("%s: names no base configuration (base = ...)" % where)
        self.base = (self.path.parent / data["base"]).resolve()
        if not self.base.is_file():
            raise SweepError("%s: base = %r: no such file %s" % (where, data["base"], self.base))
        for table, keys in TABLE_KEYS.items():
            unknown = set(data.get(table, {})) - keys
            if unknown:
                raise SweepError("%s: unknown [%s] keys %s (known: %s)"
                                 % (where, table, ", ".join(sorted(unknown)), ", ".join(sorted(keys))))
        grid = dict(data.get("grid", {}))
        self.seeds = grid.pop("seeds", [1])
        self.protocols = grid.pop("protocols", ["random"])
        bad = [p for p in self.protocols if p not in PROTOCOLS]
        if bad:
            raise SweepError("%s: unknown protocols %s (random, anneal, swap)" % (where, bad))
        if "swap" in self.protocols and "random" not in self.protocols:
            raise SweepError("%s: the swap protocol starts from random runs; add \"random\"" % where)
        unknown = set(grid) - set(GRID_KEYS)
        if unknown:
            raise SweepError("%s: unknown grid keys %s" % (where, ", ".join(sorted(unknown))))
        if not grid.get("amplitude") or not grid.get("filling_fraction"):
            raise SweepError("%s: the grid needs amplitude and filling_fraction" % where)
        self.grid = {k: list(v) for k, v in grid.items()}
        for key, values in list(self.grid.items()) + [("seeds", list(self.seeds))]:
            if len(set(values)) != len(values):
                raise SweepError("%s: [grid] %s lists a value twice: %s" % (where, key, values))
        runs = dict(data.get("runs", {}))
        self.protocol_overrides = {p: runs.pop(p, {}) for p in PROTOCOLS}
        self.overrides = runs
        # The grid sets these for every point: a [runs] key would quietly give
        # all points one value under names that say otherwise.
        owned = set(GRID_KEYS.values()) | {"init.seed"}
        for table, keys in [("runs", runs)] + [("runs.%s" % p, o) for p, o in self.protocol_overrides.items()]:
            clash = sorted(set(keys) & owned)
            if clash:
                raise SweepError("%s: [%s] sets %s, which the grid sets for each point (put it in [grid])"
                                 % (where, table, ", ".join(clash)))
        self.classify = data.get("classify", {})
        self.simulate = data.get("simulate", {})
        self.anneal = dict(data.get("anneal", {}))
        unknown = set(self.anneal) - {"require_steady"}
        if unknown:
            raise SweepError("%s: unknown [anneal] keys %s" % (where, ", ".join(sorted(unknown))))
        self.slurm = data.get("slurm", {})
        self.points = self._points()
        self.by_name = {p.name: p for p in self.points}
        if len(self.by_name) != len(self.points):  # names are unique when the values are (fmt)
            raise SweepError("%s: two points share one name" % where)

    def _points(self):
        other_keys = [k for k in GRID_KEYS if k in self.grid and k != "amplitude"]
        amplitudes = sorted(self.grid["amplitude"])
        points = []
        for combo in itertools.product(*[self.grid[k] for k in other_keys], self.seeds):
            line = dict(zip(other_keys, combo[:-1]))
            seed = combo[-1]

            def make(a, protocol, source=""):
                values = {"amplitude": a, **line, "seed": seed}
                name = "_".join(["A" + fmt(a)] + ["%s%s" % (k[:3], fmt(v)) for k, v in line.items()] +
                                ["s" + str(seed), protocol])
                return Point(name, protocol, values, source)

            random = {a: make(a, "random") for a in amplitudes}
            if "random" in self.protocols:
                points += random.values()
            if "anneal" in self.protocols:
                if "random" in self.protocols:
                    chain = amplitudes[:-1]
                else:  # the top of the chain starts from a random gas
                    chain = amplitudes
                anneal = {a: make(a, "anneal") for a in chain}
                for i, a in enumerate(chain):
                    p = anneal[a]
                    for higher in amplitudes[i + 1:]:
                        if higher in anneal:
                            p.candidates.append((anneal[higher].name, higher))
                        if "random" in self.protocols:
                            p.candidates.append((random[higher].name, higher))
                points += [anneal[a] for a in reversed(chain)]
            if "swap" in self.protocols:
                for i, a in enumerate(amplitudes):
                    partner = amplitudes[len(amplitudes) - 1 - i]
                    if partner != a:
                        p = make(a, "swap", random[partner].name)
                        p.source_amplitude = partner
                        points.append(p)
        for p in points:
            p.overrides = self._overrides(p)
        return points

    def _overrides(self, p):
        sets = {GRID_KEYS[k]: v for k, v in p.values.items() if k in GRID_KEYS}
        sets["init.seed"] = p.values["seed"]
        sets.update(self.overrides)
        sets.update(self.protocol_overrides[p.protocol])
        if p.source:
            sets.update({"init.mode": "file", "init.from": "runs/%s.h5" % p.source, "init.frame": -1})
        elif not p.candidates:
            sets["init.mode"] = "random"
        # (a run with candidates gets its init.* when it starts: point.py)
        return ["%s=%s" % (k, toml_value(v)) for k, v in sets.items()]

    def require_steady(self):
        return bool(self.anneal.get("require_steady", True))

    def slurm_resources(self, table):
        """slurm_account and slurm_partition of the [slurm] table, the
        partition overridden by the rule's own table; Snakemake's --slurm
        executor passes them to sbatch (the cluster profile ignores them)."""
        out = {}
        if "account" in self.slurm:
            out["slurm_account"] = str(self.slurm["account"])
        partition = table.get("partition", self.slurm.get("partition"))
        if partition is not None:
            out["slurm_partition"] = str(partition)
        return out

    def classify_args(self):
        args = ["--last", str(self.classify.get("last", 20))]
        if "thresholds" in self.classify:
            args += ["--thresholds", str((self.path.parent / self.classify["thresholds"]).resolve())]
        for t in self.classify.get("threshold", []):
            args += ["--threshold", t]
        return args
