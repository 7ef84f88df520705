#!/usr/bin/env python3
"""References of the minimum_fluidisation case (run from this folder: python3 make_reference.py).

data/weight_per_area.csv (analytic: a force balance): a fluidised bed's frictional pressure
drop carries the weight of its particles less their buoyancy, over the column's cross-section,
    dp = N (rho_p - rho_f) (pi d^3 / 6) g / A.
data/minimum_fluidisation.csv (correlation): the minimum fluidisation velocity of Wen & Yu
(1966, AIChE J. 12, 610-612),
    Re_mf = sqrt(33.7^2 + 0.0408 Ar) - 33.7,   Ar = d^3 rho_f (rho_p - rho_f) g / mu^2,
    U_mf = Re_mf mu / (rho_f d),
as one row (U_mf, the weight per area): the knee at which the pressure drop first reaches it.
"""
import math

N, D, RHO_P = 2000, 3.0e-3, 2500.0  # the bed of flowsheet.yaml
RHO_F, MU, G = 1.2, 1.8e-5, 9.81
AREA = 0.03 * 0.03


def main():
    w = N * (RHO_P - RHO_F) * math.pi * D ** 3 / 6.0 * G / AREA
    ar = D ** 3 * RHO_F * (RHO_P - RHO_F) * G / MU ** 2
    re_mf = math.sqrt(33.7 ** 2 + 0.0408 * ar) - 33.7
    u_mf = re_mf * MU / (RHO_F * D)
    with open("data/weight_per_area.csv", "w") as out:
        out.write(f"# analytic: the weight of {N} glass spheres of {D*1e3:g} mm ({RHO_P:g} kg/m3) less their buoyancy in air "
                  f"({RHO_F:g} kg/m3) over the {AREA*1e6:g} mm2 cross-section; written by make_reference.py\n")
        out.write("U_inlet [m/s],pressure_drop [Pa]\n")
        for u in (0.0, 2.0):  # beyond the velocities the run covers, 0 ... 1.8 m/s
            out.write(f"{u:g},{w:.6g}\n")
    with open("data/minimum_fluidisation.csv", "w") as out:
        out.write(f"# correlation: Wen & Yu, AIChE J. 12 (1966) 610-612: Re_mf = sqrt(33.7^2 + 0.0408 Ar) - 33.7, "
                  f"Ar = {ar:.6g}, Re_mf = {re_mf:.6g}; at the weight per area; written by make_reference.py\n")
        out.write("U_inlet [m/s],pressure_drop [Pa]\n")
        out.write(f"{u_mf:.6g},{w:.6g}\n")
    print(f"weight per area {w:.6g} Pa, Ar = {ar:.6g}, Re_mf = {re_mf:.6g}, U_mf = {u_mf:.6g} m/s")


if __name__ == "__main__":
    main()
