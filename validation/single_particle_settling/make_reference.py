#!/usr/bin/env python3
"""Settling of one sphere in a quiescent liquid with the drag of Schiller & Naumann (1933).

Newton's law for the sphere's downward velocity v, with buoyancy and the drag of an
isolated sphere (no added mass, no Basset history force: the coupled model has neither),

    m_p dv/dt = (m_p - m_f) g - 3 pi mu d v (1 + 0.15 Re^0.687),   Re = rho_f v d / mu,

integrated by classical Runge-Kutta with a step of tau/2000 (tau = rho_p d^2 / (18 mu)),
and the terminal velocity from the force balance by bisection. Three cases at Re about
0.1, 10 and 200 (glass, 2500 kg/m3, in liquids of 1000 kg/m3). Written: data/settling_<case>.csv
(the vertical velocity, negative downwards, from the time the sphere is within 0.1 % of
its terminal velocity; before that the comparison would test the transient, which
depends on forces the model leaves out). Run from this folder: python3 make_reference.py
"""
import math

G = 9.81
RHO_P = 2500.0
RHO_F = 1000.0
CASES = {  # name: (diameter m, viscosity Pa s, end time s, output interval s)
    "a": (1.0e-3, 0.09, 0.4, 0.002),
    "b": (2.0e-3, 0.0195, 0.4, 0.002),
    "c": (2.0e-3, 0.0021, 0.4, 0.002),
}


def drag(v, d, mu):
    re = RHO_F * abs(v) * d / mu
    return 3.0 * math.pi * mu * d * v * (1.0 + 0.15 * re ** 0.687)


def terminal(d, mu):
    w = (RHO_P - RHO_F) * math.pi * d ** 3 / 6.0 * G
    lo, hi = 0.0, 10.0
    for _ in range(200):
        v = 0.5 * (lo + hi)
        if drag(v, d, mu) > w:
            hi = v
        else:
            lo = v
    return 0.5 * (lo + hi)


def settle(d, mu, t_end, dt_out):
    m = RHO_P * math.pi * d ** 3 / 6.0
    a0 = (1.0 - RHO_F / RHO_P) * G
    f = lambda v: a0 - drag(v, d, mu) / m
    tau = RHO_P * d * d / (18.0 * mu)
    h = tau / 2000.0
    n_out = int(round(t_end / dt_out))
    per = max(1, int(math.ceil(dt_out / h)))
    h = dt_out / per
    v, out = 0.0, [(0.0, 0.0)]
    for k in range(n_out):
        for _ in range(per):
            k1 = f(v)
            k2 = f(v + 0.5 * h * k1)
            k3 = f(v + 0.5 * h * k2)
            k4 = f(v + h * k3)
            v += h * (k1 + 2 * k2 + 2 * k3 + k4) / 6.0
        out.append(((k + 1) * dt_out, v))
    return out


def main():
    for name, (d, mu, t_end, dt_out) in CASES.items():
        vt = terminal(d, mu)
        re = RHO_F * vt * d / mu
        rows = settle(d, mu, t_end, dt_out)
        # The integration must end at the force balance.
        assert abs(rows[-1][1] - vt) < 1e-6 * vt, (name, rows[-1][1], vt)
        t_from = next(t for t, v in rows if v >= 0.999 * vt)
        with open(f"data/settling_{name}.csv", "w") as out:
            out.write(f"# correlation: Newton's law for a {d*1e3:g} mm sphere ({RHO_P:g} kg/m3) settling in a liquid "
                      f"({RHO_F:g} kg/m3, {mu:g} Pa s) with the drag of Schiller & Naumann (1933), no added mass, integrated by RK4; "
                      f"terminal velocity {vt:.6g} m/s, Re = {re:.4g}; written by make_reference.py\n")
            out.write("time [s],vz [m/s]\n")
            for t, v in rows:
                if t >= t_from:
                    out.write(f"{t:.6g},{-v:.10g}\n")
        print(f"case {name}: d = {d} m, mu = {mu} Pa s, v_t = {vt:.6g} m/s, Re = {re:.4g}, "
              f"tau = {RHO_P*d*d/(18*mu):.3g} s, within 0.1 % from t = {t_from:.3g} s")


if __name__ == "__main__":
    main()
