"""The granvdw model (docs/model.md sections 1-3) in the terms a LAMMPS input needs.

Reads the same TOML configuration and `--set section.key=value` overrides as
granvdw-sim and derives the same quantities as common/src/params.cpp and the
contact and vdW parts of common/include/granvdw/{contact_law,vdw}.hpp, so
that both programs are driven from one source of parameters.
"""
import math
import tomllib

# granvdw-sim's defaults (common/include/granvdw/config.hpp) for every key a
# configuration may leave out.
DEFAULTS = {
    "particles": {"diameter": 70e-6, "density": 8900.0},
    "contact": {"stiffness": 0.5, "restitution": 0.9, "damping_mass": "reduced"},
    "vdw": {"model": "shifted", "hamaker": 8.0e-20, "h0": 2e-10, "shift_c": 100.0},
    "box": {"lx": 160.0, "ly": 20.0, "lz": 18.5},
    "drive": {"amplitude": 0.46, "frequency": 50.0},
    "run": {"dt": 1e-6},
    "neighbor": {"skin": 0.1},
}


class Model:
    def __init__(self, config_path, overrides=()):
        with open(config_path, "rb") as f:
            c = tomllib.load(f)
        for item in overrides:
            key, _, value = item.partition("=")
            section, _, name = key.partition(".")
            if not name or not value:
                raise SystemExit(f"--set {item}: expected section.key=value")
            c.setdefault(section, {})[name] = tomllib.loads(f"v = {value}")["v"]
        for section, keys in DEFAULTS.items():
            for name, value in keys.items():
                c.setdefault(section, {}).setdefault(name, value)

        self.d = c["particles"]["diameter"]
        self.density = c["particles"]["density"]
        self.m = self.density * math.pi * self.d**3 / 6
        self.k = c["contact"]["stiffness"]
        self.eps = c["contact"]["restitution"]
        # The dashpot convention (contact_law.hpp): "particle" converts eps
        # with the particle mass, one mu for pairs and walls.
        damping = c["contact"]["damping_mass"]
        if damping not in ("reduced", "particle"):
            raise SystemExit(f"contact.damping_mass = {damping!r}: expected \"reduced\" or \"particle\"")
        self.mu_pair = dashpot_from_restitution(self.eps, self.m / 2 if damping == "reduced" else self.m, self.k)
        eps_w = c["contact"].get("wall_restitution")
        self.mu_wall = self.mu_pair if eps_w is None else dashpot_from_restitution(eps_w, self.m, self.k)

        vdw = c["vdw"]
        if vdw.get("model", "shifted") != "shifted":
            raise SystemExit("bench/lammps supports only vdw.model = \"shifted\" (the benchmarked model)")
        hamaker, h0 = vdw["hamaker"], vdw["h0"]
        self.h_cut = vdw.get("range", 0.25 * self.d)
        self.U0 = hamaker * self.d / (24 * h0) + hamaker * self.d / 24 * (1 / h0 - 1 / self.h_cut)
        self.a = self.d / vdw["shift_c"]  # shifted-force range d/c
        self.A_s = self.U0 / (1 / self.a - 1 / (self.h_cut + self.a))
        self.r_cut = self.d + self.h_cut

        self.lx = c["box"]["lx"] * self.d
        self.ly = c["box"]["ly"] * self.d
        self.L = c["box"]["lz"] * self.d
        self.amplitude = c["drive"]["amplitude"] * self.d
        self.period = 1 / c["drive"]["frequency"]
        self.dt = c["run"]["dt"]
        self.skin = c["neighbor"]["skin"] * self.d

    def vdw_force(self, h):
        """Magnitude of the shifted vdW attraction at surface gap h (h < h_cut)."""
        return self.A_s / (max(h, 0.0) + self.a) ** 2

    def vdw_energy(self, h):
        """Potential: 0 at h_cut, -U0 at contact, continued linearly in overlap."""
        if h >= 0:
            return -self.A_s * (1 / (h + self.a) - 1 / (self.h_cut + self.a))
        return -self.U0 + self.vdw_force(h) * h

    def lammps_gamma_pair(self):
        """gran/hooke damps with meff * gamma_n * v_n, meff = m/2 for a pair."""
        return self.mu_pair / (self.m / 2)

    def lammps_gamma_wall(self):
        """fix wall/gran hooke damps with m * gamma_n * v_n (the wall is infinitely heavy)."""
        return self.mu_wall / self.m


def dashpot_from_restitution(eps, m_eff, k):
    le = math.log(eps)
    return -2 * le * math.sqrt(m_eff * k) / math.sqrt(math.pi**2 + le**2)


def restitution_from_dashpot(mu, m_eff, k):
    gamma = mu / (2 * m_eff)
    w2 = k / m_eff - gamma**2
    return math.exp(-math.pi * gamma / math.sqrt(w2)) if w2 > 0 else 0.0
