"""PteraSoftware 5.1 run of the issue-6 comparison case (flat plate AR 6, 6 x 20 panels per
half, root 5 deg, 45 deg flapping, k = 0.1, 40 steps per cycle, 3 cycles).

Set-up (not needed by CI; Python 3.11 was used here):
    python3 -m venv /work/venv-ptera && /work/venv-ptera/bin/pip install -r benches/ptera/requirements.txt

Usage: python ptera_case.py [free|prescribed] [sign] [steps_per_cycle] [history.csv];
measure with /usr/bin/time -v. `sign` -1 flaps the left wing in antiphase (default +1, the
symmetric case); `steps_per_cycle` defaults to 40; the optional CSV receives every step's
wind-axis force coefficients (on the area of one half, as PteraSoftware reports them).

Variants by environment (defaults = the issue-6 case above; docs/chapter5-uvlm3d.md):
ALPHA (deg, 5), FLAP (flapping amplitude, deg, 45; 0 = static wing), NC (chordwise panels, 6),
SPACING (uniform|cosine), AIRFOIL (naca0012, any PteraSoftware name such as naca8312, or
`thin` = an outline on the exact NACA 4-digit mean line with camber CAMBER_M (0.08) at 0.3 c
and thickness 2e-5, i.e. the thin 83XX wing of Table 5.2).
"""
import sys
import math
import os
import numpy as np
import pterasoftware as ps

ALPHA = float(os.environ.get("ALPHA", "5"))
FLAP = float(os.environ.get("FLAP", "45"))
NC = int(os.environ.get("NC", "6"))
SPACING = os.environ.get("SPACING", "uniform")
AIRFOIL = os.environ.get("AIRFOIL", "naca0012")


def thin_mean_line_outline(m, p=0.3, n=801, eps=2e-5):
    """Outline hugging the NACA 4-digit mean line (upper and lower surface z +- t at equal x,
    so PteraSoftware's mean line, their average, is the exact one)."""
    x = 0.5 * (1 - np.cos(np.linspace(0, np.pi, n)))
    z = np.where(x < p, m / p**2 * (2 * p * x - x * x),
                 m / (1 - p) ** 2 * (1 - 2 * p + 2 * p * x - x * x))
    t = eps * (np.sqrt(x) + 0.1) * (x > 0)
    upper = np.column_stack([x[::-1], (z + t)[::-1]])
    lower = np.column_stack([x[1:], (z - t)[1:]])
    return np.vstack([upper, lower])


def airfoil():
    if AIRFOIL == "thin":
        m = float(os.environ.get("CAMBER_M", "0.08"))
        return ps.geometry.airfoil.Airfoil(name="thin", outline_A_lp=thin_mean_line_outline(m))
    return ps.geometry.airfoil.Airfoil(name=AIRFOIL)


prescribed = not (len(sys.argv) > 1 and sys.argv[1] == "free")
U, c, k = 10.0, 1.0, 0.1
period = math.pi * c / (k * U)  # omega = 2kU/c

root = ps.geometry.wing_cross_section.WingCrossSection(
    airfoil=airfoil(),
    num_spanwise_panels=20, chord=c, spanwise_spacing="uniform",
    control_surface_symmetry_type="symmetric")
tip = ps.geometry.wing_cross_section.WingCrossSection(
    airfoil=airfoil(),
    num_spanwise_panels=None, chord=c, Lp_Wcsp_Lpp=(0.0, 3.0, 0.0),
    control_surface_symmetry_type="symmetric")
wing = ps.geometry.wing.Wing(
    wing_cross_sections=[root, tip], symmetric=True,
    symmetryNormal_G=(0.0, 1.0, 0.0), symmetryPoint_G_Cg=(0.0, -1e-6, 0.0),
    num_chordwise_panels=NC, chordwise_spacing=SPACING)
airplane = ps.geometry.airplane.Airplane(wings=[wing])
op = ps.operating_point.OperatingPoint(rho=1.225, vCg__E=U, alpha=ALPHA)
sign = float(sys.argv[2]) if len(sys.argv) > 2 else 1.0
steps = int(sys.argv[3]) if len(sys.argv) > 3 else 40
wing_moves = []
for i, w in enumerate(airplane.wings):
    wing_moves.append(ps.movements.wing_movement.WingMovement(
        base_wing=w,
        wing_cross_section_movements=[
            ps.movements.wing_cross_section_movement.WingCrossSectionMovement(base_wing_cross_section=s)
            for s in w.wing_cross_sections],
        ampAngles_Gs_to_Wn_ixyz=(FLAP, 0.0, 0.0),
        periodAngles_Gs_to_Wn_ixyz=(period if FLAP > 0 else 0.0, 0.0, 0.0),
        phaseAngles_Gs_to_Wn_ixyz=(0.0 if (i == 0 or sign > 0) else 180.0, 0.0, 0.0)))
ap_move = ps.movements.airplane_movement.AirplaneMovement(base_airplane=airplane, wing_movements=wing_moves)
op_move = ps.movements.operating_point_movement.OperatingPointMovement(base_operating_point=op)
movement = ps.movements.movement.Movement(
    airplane_movements=[ap_move], operating_point_movement=op_move,
    delta_time=period / steps,
    **({"num_cycles": 3} if FLAP > 0 else {"num_steps": 3 * steps}))
problem = ps.problems.UnsteadyProblem(movement=movement)
solver = ps.unsteady_ring_vortex_lattice_method.UnsteadyRingVortexLatticeMethodSolver(unsteady_problem=problem)
solver.run(prescribed_wake=prescribed, calculate_streamlines=False, show_progress=False)
if FLAP > 0:
    cf = problem.finalMeanForceCoefficients_W[0]
else:  # a static movement has no cycle mean: the last step (steady by then)
    cf = solver._get_steady_problem_at(solver.num_steps - 1).airplanes[0].forceCoefficients_W
print("PTERA", "prescribed" if prescribed else "free", "CF_W", list(cf))
print("PTERA steps", solver.num_steps, "first_averaging_step", solver._first_averaging_step)
if len(sys.argv) > 4:
    with open(sys.argv[4], "w") as f:
        f.write("step,t,cx_w,cy_w,cz_w\n")
        for step in range(solver.num_steps):
            a = solver._get_steady_problem_at(step).airplanes[0]
            c = a.forceCoefficients_W
            if c is None:
                continue
            f.write(f"{step},{step * solver.delta_time},{c[0]},{c[1]},{c[2]}\n")
