#!/usr/bin/env python3
"""Reference outlet temperatures for the packed_bed_regenerator validation case.

Schumann's (1929) model of a packed bed heated by a gas in plug flow: lumped particles
(no temperature gradient inside them), no axial conduction, constant properties,

    gas:   eps rho_g c_g (dTg/dt + (u_s/eps) dTg/dz) = h a (Ts - Tg),
    solid: (1 - eps) rho_s c_s dTs/dt = h a (Tg - Ts),

with a = 6 (1 - eps)/d the particles' surface per bed volume and u_s the superficial
velocity. In xi = h a z/(rho_g c_g u_s) and eta = h a (t - eps z/u_s)/((1 - eps) rho_s c_s)
they read d(theta_g)/d(xi) = theta_s - theta_g, d(theta_s)/d(eta) = theta_g - theta_s
(theta = (T - T0)/(T_in - T0)); for a cold bed and a hot step at the inlet the solution is
(Schumann 1929; Anzelius 1926; Hougen & Watson's J function)

    theta_g(xi, eta) = J(xi, eta),   theta_s(xi, eta) = 1 - J(eta, xi),
    J(x, y) = 1 - int_0^x exp(-s - y) I0(2 sqrt(s y)) ds.

Only the total particle surface per cross-section enters xi at the bed's outlet:
a L = N pi d^2 / A (N particles of diameter d in a column of cross-section A), and
eta = 6 h t'/(d rho_s c_s) does not depend on the porosity at all. The porosity enters
through h (Gunn's correlation) and the gas delay; the bed's porosity is what the probe
bed.packing_fraction measured (see README.md), written below and checked by the case.

The heat-transfer coefficient is Gunn's (1978), as the particles compute it:
  Nu = (7 - 10 e + 5 e^2)(1 + 0.7 Re^0.2 Pr^1/3) + (1.33 - 2.4 e + 1.2 e^2) Re^0.7 Pr^1/3,
  Re = rho_g u_s d / mu (superficial), h = Nu k_g / d.
For particles with internal resistance (Bi about 1) the resolved interiors are compared with
Schumann's solution at the effective coefficient of Jeffreson (1972, AIChE J. 18, 409-416)
and Hausen (1976): 1/h_eff = 1/h + R/(5 k_s) for spheres, a correlation (an approximation
that keeps the first moments of the breakthrough curve).

Checks (the script stops if one fails): the identity J(x,y) + J(y,x) = 1 + e^(-x-y) I0(2
sqrt(xy)); the energy balance of the bed, the heat the gas left in it up to eta equal to the
heat in its particles (int_0^eta (1 - theta_g(L)) d eta' = int_0^xi_L theta_s d xi'); the
limits theta_g(xi, 0) = e^-xi and theta_g -> 1.

Writes data/outlet_temperatures.csv. Plain python3.
"""
import math
import os

# ---- as in flowsheet.yaml ------------------------------------------------------------
T0, T_IN = 300.0, 400.0            # K: bed and gas at the start, inlet gas from T_START on
T_START = 0.5                      # s: inlet temperature_start (the beds are held from 0.45 s)
U_S = 0.3                          # m/s superficial (inlet velocity)
RHO_G, MU_G, CP_G, K_G = 1.2, 1.8e-5, 1005.0, 0.026   # constant-property gas
END = 500.0                        # s
STEP = 2.0                         # s between reference points

# Each bed: particle count, diameter, column cross-section (side), zone height, solid's
# density, heat capacity, conductivity, and the porosity the probe measured (used in Gunn's
# correlation: the flowsheet's heat_transfer.void_fraction is this value).
BEDS = {
    "small": dict(N=1200, d=2e-3, side=20e-3, H=60e-3, rho=3900.0, cp=880.0, k=30.0, eps=0.4342),
    "large_lumped": dict(N=700, d=6e-3, side=36e-3, H=320e-3, rho=2000.0, cp=700.0, k=100.0, eps=0.4442),
    "large_resolved": dict(N=700, d=6e-3, side=36e-3, H=320e-3, rho=2000.0, cp=700.0, k=0.3, eps=0.4442),
}


# ---- the J function ------------------------------------------------------------------
def i0(x):
    """Modified Bessel function I0 by its power series (all terms positive: no cancellation)."""
    term, total, k = 1.0, 1.0, 0
    q = 0.25 * x * x
    while True:
        k += 1
        term *= q / (k * k)
        total += term
        if term < 1e-17 * total:
            return total


GAUSS = [(-0.9602898564975363, 0.1012285362903763), (-0.7966664774136267, 0.2223810344533745),
         (-0.5255324099163290, 0.3137066458778873), (-0.1834346424956498, 0.3626837833783620),
         (0.1834346424956498, 0.3626837833783620), (0.5255324099163290, 0.3137066458778873),
         (0.7966664774136267, 0.2223810344533745), (0.9602898564975363, 0.1012285362903763)]


def integrate(f, a, b, panels):
    """Composite 8-point Gauss-Legendre quadrature."""
    if b <= a:
        return 0.0
    w = (b - a) / panels
    total = 0.0
    for p in range(panels):
        c = a + (p + 0.5) * w
        for x, g in GAUSS:
            total += g * f(c + 0.5 * w * x)
    return 0.5 * w * total


def kernel(s, y):
    """exp(-s - y) I0(2 sqrt(s y)), written so that neither factor overflows."""
    z = 2.0 * math.sqrt(s * y)
    if z < 600.0:
        return math.exp(-s - y) * i0(z)
    return math.exp(-(math.sqrt(s) - math.sqrt(y)) ** 2) / math.sqrt(2.0 * math.pi * z)  # asymptotic, z >> 1


def J(x, y, panels=80):
    if y <= 0.0:
        return math.exp(-x)
    return 1.0 - integrate(lambda s: kernel(s, y), 0.0, x, panels)


def theta_gas(xi, eta):
    return J(xi, eta) if eta > 0.0 else 0.0


def theta_solid(xi, eta):
    return 1.0 - J(eta, xi) if eta > 0.0 else 0.0


# ---- the beds ------------------------------------------------------------------------
def gunn_h(d, eps):
    re = RHO_G * U_S * d / MU_G
    pr3 = (CP_G * MU_G / K_G) ** (1.0 / 3.0)
    nu = (7 - 10 * eps + 5 * eps * eps) * (1 + 0.7 * re ** 0.2 * pr3) + (1.33 - 2.4 * eps + 1.2 * eps * eps) * re ** 0.7 * pr3
    return nu * K_G / d


def bed_numbers(name, effective):
    b = BEDS[name]
    A = b["side"] ** 2
    h = gunn_h(b["d"], b["eps"])
    if effective:
        h = 1.0 / (1.0 / h + 0.5 * b["d"] / (5.0 * b["k"]))
    xi_out = h * b["N"] * math.pi * b["d"] ** 2 / (RHO_G * CP_G * U_S * A)
    eta_rate = 6.0 * h / (b["d"] * b["rho"] * b["cp"])
    # Plug flow: the gas needs the void volume of the whole zone over the volume flow to
    # cross it (the gas above the bed exchanges nothing, it only delays).
    solid = b["N"] * math.pi * b["d"] ** 3 / 6.0
    delay = (b["H"] * A - solid) / (U_S * A)
    return dict(h=h, xi=xi_out, eta_rate=eta_rate, delay=delay, biot=h * 0.5 * b["d"] / b["k"])


def outlet(numbers, t):
    eta = numbers["eta_rate"] * (t - T_START - numbers["delay"])
    return T0 + (T_IN - T0) * theta_gas(numbers["xi"], eta)


def check():
    for x, y in [(0.5, 2.0), (5.0, 7.0), (20.0, 15.0), (40.0, 60.0)]:
        lhs = J(x, y, 400) + J(y, x, 400)
        rhs = 1.0 + kernel(x, y)
        assert abs(lhs - rhs) < 1e-10, ("J identity", x, y, lhs, rhs)
    assert abs(J(3.0, 0.0) - math.exp(-3.0)) < 1e-15
    assert J(5.0, 400.0) > 1.0 - 1e-12
    # Energy balance of a bed of xi_L = 12 transfer units up to eta = 10.
    xi_l, eta = 12.0, 10.0
    left_in_bed = integrate(lambda e: 1.0 - J(xi_l, e, 200), 0.0, eta, 40)
    in_particles = integrate(lambda x: 1.0 - J(eta, x, 200), 0.0, xi_l, 40)
    assert abs(left_in_bed - in_particles) < 1e-9 * in_particles, ("energy balance", left_in_bed, in_particles)
    return left_in_bed, in_particles


def main():
    stored, particles = check()
    print("checks passed: energy balance %.12f = %.12f (xi_L = 12, eta = 10)" % (stored, particles))
    columns = [("T_small", "small", False), ("T_large_lumped", "large_lumped", False),
               ("T_large_resolved", "large_resolved", True)]
    numbers = {}
    for col, name, eff in columns:
        numbers[col] = bed_numbers(name, eff)
        n = numbers[col]
        print("%-16s h = %.3f W/(m2 K), Bi = %.4f, xi_L = %.4f, eta/t = %.6f 1/s, delay %.4f s" %
              (col, n["h"], n["biot"], n["xi"], n["eta_rate"], n["delay"]))
    here = os.path.dirname(os.path.abspath(__file__))
    out = os.path.join(here, "data", "outlet_temperatures.csv")
    os.makedirs(os.path.dirname(out), exist_ok=True)
    with open(out, "w") as f:
        f.write("# analytic (T_small, T_large_lumped: Schumann 1929, J function; make_reference.py) and correlation "
                "(T_large_resolved: Schumann at the effective coefficient of Jeffreson 1972, 1/h_eff = 1/h + R/(5 k_s)); "
                "h from Gunn 1978 at the measured porosity; packing_* = 1 - porosity measured by bed.packing_fraction\n")
        f.write("time [s],T_small [K],T_large_lumped [K],T_large_resolved [K],packing_small [1],packing_large [1]\n")
        t = 0.0
        while t <= END + 1e-9:
            row = [outlet(numbers[c], t) for c, _, _ in columns]
            f.write("%g,%.6f,%.6f,%.6f,%.4f,%.4f\n" % (t, row[0], row[1], row[2], 1.0 - BEDS["small"]["eps"],
                                                     1.0 - BEDS["large_lumped"]["eps"]))
            t += STEP
    print("wrote", out)


if __name__ == "__main__":
    main()
