#!/usr/bin/python3
"""SymPy baseline for the kanegen benchmark: derive a planar chain with KanesMethod.

Run with Debian's interpreter, /usr/bin/python3 (python3-sympy, python3-numpy); a python3 found
first on PATH (e.g. a pyenv build) may lack SymPy.

    /usr/bin/python3 bench/sympy_kane.py --chain N [--timeout S] [--eval-state STATE.json]
    /usr/bin/python3 bench/sympy_kane.py --floating-compliant [--timeout S] [--eval-state ...]

Prints one JSON line {"name", "dof", "sympy_derive_s"}; the time covers building the system
(frames, points, bodies, loads) and KanesMethod.kanes_equations() plus mass_matrix and forcing,
without simplification, as a user would write it. With --timeout S the derivation gives up
after S seconds and prints "sympy_derive_s": null, "timeout": true.

The chains are those of tests/reference/planar_chain.h and chain_models.h (same names, order
and defaults): link j (1..n) has mass m<j>, length l<j>, mass centre at c<j> from its proximal
joint along the link (the link's -y axis), central inertia I<j>; gravity g along -y.
  --chain N             fixed base, q<j> relative joint angles, u<j> = q<j>'
  --floating-compliant  13 links (--links), planar root (x, y, q1), joints of links 2, 4,
                        ..., 12 (j % 2 == 0, --compliant-every) compliant: child's proximal point displaced by (dx<j>, dy<j>) along the
                        parent's x, y axes, spring-damper (-k<j> dx<j> - b<j> udx<j>, ...) on
                        the child, reaction on the parent's distal point; 27 DOF
--eval-state FILE.json (kanegen eval's state format: {"q": {...}, "u": {...}, "parameters":
{...}}; missing q, u are 0, missing parameters take the defaults) lambdifies M and F and adds
"q_names", "u_names", "mass_matrix" (rows and columns in u order) and "forcing" to the line.
"""
import argparse
import json
import signal
import sys
import time

FLOATING_LINKS = 13
FLOATING_COMPLIANT_EVERY = 2


class DerivationTimeout(Exception):
    pass


def default_parameters(links, compliant):
    """defaults of tests/reference/planar_chain.h default_planar_chain() and floating_compliant_joints()"""
    values = {}
    for j in range(1, links + 1):
        mass = 1.0 + 0.1 * ((j - 1) % 4)
        values[f"m{j}"] = mass
        values[f"l{j}"] = 0.4
        values[f"c{j}"] = 0.2
        values[f"I{j}"] = mass * 0.4 * 0.4 / 12.0
        if j in compliant:
            values[f"k{j}"] = 2000.0
            values[f"b{j}"] = 5.0
    values["g"] = 9.81
    return values


def compliant_links(links, every):
    """link numbers j (2..links) whose joint is compliant: j % every == 0"""
    return {j for j in range(2, links + 1) if every > 0 and j % every == 0}


def derive_chain(links, floating, compliant):
    """build the chain and derive M, F with KanesMethod; returns (q, u, parameters, M, F)"""
    import sympy as sm
    import sympy.physics.mechanics as me

    # inertial frame and its origin
    N = me.ReferenceFrame("N")
    O = me.Point("O")
    O.set_vel(N, 0)
    g = sm.Symbol("g")

    q, u, kd, bodies, loads, parameters = [], [], [], [], [], []
    parent_frame, parent_distal = N, O
    for j in range(1, links + 1):
        m, l, c, I = sm.symbols(f"m{j} l{j} c{j} I{j}")
        parameters += [m, l, c, I]

        # proximal point of link j: free in the plane (floating root), displaced from the
        # parent's distal point (compliant joint), or at it (pin)
        if j == 1 and floating:
            x, y = me.dynamicsymbols("x y")
            ux, uy = me.dynamicsymbols("ux uy")
            q += [x, y]
            u += [ux, uy]
            kd += [x.diff() - ux, y.diff() - uy]
            origin = O.locatenew("O1", x * N.x + y * N.y)
            origin.set_vel(N, ux * N.x + uy * N.y)
        elif j in compliant:
            dx, dy = me.dynamicsymbols(f"dx{j} dy{j}")
            udx, udy = me.dynamicsymbols(f"udx{j} udy{j}")
            k, b = sm.symbols(f"k{j} b{j}")
            parameters += [k, b]
            q += [dx, dy]
            u += [udx, udy]
            kd += [dx.diff() - udx, dy.diff() - udy]
            origin = parent_distal.locatenew(f"O{j}", dx * parent_frame.x + dy * parent_frame.y)
            origin.set_vel(parent_frame, udx * parent_frame.x + udy * parent_frame.y)
            origin.v1pt_theory(parent_distal, N, parent_frame)
            spring = (-k * dx - b * udx) * parent_frame.x + (-k * dy - b * udy) * parent_frame.y
            loads += [(origin, spring), (parent_distal, -spring)]
        else:
            origin = parent_distal

        # link frame: rotated by the joint angle about z relative to the parent
        qj, uj = me.dynamicsymbols(f"q{j} u{j}")
        q.append(qj)
        u.append(uj)
        kd.append(qj.diff() - uj)
        A = me.ReferenceFrame(f"A{j}")
        A.orient(parent_frame, "Axis", [qj, parent_frame.z])
        A.set_ang_vel(parent_frame, uj * parent_frame.z)

        # mass centre and distal point along the link's -y axis
        G = origin.locatenew(f"G{j}", -c * A.y)
        G.v2pt_theory(origin, N, A)
        E = origin.locatenew(f"E{j}", -l * A.y)
        E.v2pt_theory(origin, N, A)

        # body and its weight
        bodies.append(me.RigidBody(f"L{j}", G, A, m, (me.inertia(A, 0, 0, I), G)))
        loads.append((G, -m * g * N.y))
        parent_frame, parent_distal = A, E
    parameters.append(g)

    # Kane's equations, M u' = F
    kane = me.KanesMethod(N, q_ind=q, u_ind=u, kd_eqs=kd)
    kane.kanes_equations(bodies, loads)
    return q, u, parameters, kane.mass_matrix, kane.forcing


def symbol_name(s):
    """name of a dynamicsymbol q1(t) -> q1, or of a plain symbol"""
    return getattr(s, "name", None) or s.func.__name__


def evaluate(state_file, q, u, parameters, M, F, defaults):
    """M, F at the state of state_file (lambdified, with common subexpressions)"""
    import sympy as sm

    with open(state_file) as f:
        state = json.load(f)
    q_values = [float(state.get("q", {}).get(symbol_name(s), 0.0)) for s in q]
    u_values = [float(state.get("u", {}).get(symbol_name(s), 0.0)) for s in u]
    given = state.get("parameters", {})
    p_values = [float(given.get(symbol_name(s), defaults[symbol_name(s)])) for s in parameters]
    evaluate_mf = sm.lambdify([q, u, parameters], [M, F], modules="numpy", cse=True)
    M_value, F_value = evaluate_mf(q_values, u_values, p_values)
    return {
        "q_names": [symbol_name(s) for s in q],
        "u_names": [symbol_name(s) for s in u],
        "mass_matrix": [[float(x) for x in row] for row in M_value.tolist()],
        "forcing": [float(x) for x in F_value.reshape(-1).tolist()],
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    which = parser.add_mutually_exclusive_group(required=True)
    which.add_argument("--chain", type=int, metavar="N", help="fixed-base planar chain of N links")
    which.add_argument("--floating-compliant", action="store_true",
                       help="27-DOF floating-base chain with compliant joints")
    parser.add_argument("--links", type=int, default=FLOATING_LINKS, metavar="N",
                        help="links of the floating compliant chain (default 13)")
    parser.add_argument("--compliant-every", type=int, default=FLOATING_COMPLIANT_EVERY,
                        metavar="K", help="joint of link j compliant when j %% K == 0 (default 2)")
    parser.add_argument("--timeout", type=float, metavar="S", help="give up after S seconds")
    parser.add_argument("--eval-state", metavar="FILE.json",
                        help="also print M and F at this state")
    args = parser.parse_args()

    if args.chain is not None:
        if args.chain < 1:
            parser.error("--chain needs N >= 1")
        links, floating, compliant = args.chain, False, set()
        name = f"chain{args.chain}"
    else:
        links, floating = args.links, True
        compliant = compliant_links(links, args.compliant_every)
        name = "floating_compliant_chain"
        if (links, args.compliant_every) != (FLOATING_LINKS, FLOATING_COMPLIANT_EVERY):
            name += f"{links}_{args.compliant_every}"
    dof = links + (2 if floating else 0) + 2 * len(compliant)

    # import outside the timed region
    import sympy  # noqa: F401
    import sympy.physics.mechanics  # noqa: F401

    # derive under an alarm: SymPy is pure Python, so the handler interrupts it promptly
    def on_alarm(signum, frame):
        raise DerivationTimeout()

    result = {"name": name, "dof": dof}
    if args.timeout:
        signal.signal(signal.SIGALRM, on_alarm)
        signal.setitimer(signal.ITIMER_REAL, args.timeout)
    try:
        start = time.perf_counter()
        q, u, parameters, M, F = derive_chain(links, floating, compliant)
        result["sympy_derive_s"] = time.perf_counter() - start
    except DerivationTimeout:
        result["sympy_derive_s"] = None
        result["timeout"] = True
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)

    if args.eval_state and result["sympy_derive_s"] is not None:
        result.update(evaluate(args.eval_state, q, u, parameters, M, F,
                               default_parameters(links, compliant)))
    print(json.dumps(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
