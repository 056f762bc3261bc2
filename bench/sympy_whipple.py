#!/usr/bin/python3
"""SymPy baseline for the bicycle benchmark: the Whipple bicycle of examples/bicycle/whipple.toml
(same coordinates, speeds, bodies and rolling contacts) with KanesMethod's dependent speeds.

    /usr/bin/python3 bench/sympy_whipple.py [--timeout S] [--no-linearize]

Prints one JSON line {"sympy_derive_s", "sympy_linearize_s"}: derive is building the system and
kanes_equations() with mass_matrix and forcing (no simplification, as a user would write it);
linearize is KanesMethod.linearize() about upright straight running at 1 m/s, the benchmark values
in its operating point (about 40 minutes on a 2-core machine).
A step that exceeds --timeout S gives null and "timeout": true.
"""
import argparse
import json
import signal
import time


class Timeout(Exception):
    pass


def on_alarm(signum, frame):
    raise Timeout()


VALUES = dict(w=1.02, c=0.08, g=9.81, rR=0.3, mR=2.0, IRxx=0.0603, IRyy=0.12, xB=0.3, zB=-0.9, mB=85.0,
              IBxx=9.2, IByy=11.0, IBzz=2.8, IBxz=2.4, xH=0.9, zH=-0.7, mH=4.0, IHxx=0.05892, IHyy=0.06,
              IHzz=0.00708, IHxz=-0.00756, rF=0.35, mF=3.0, IFxx=0.1405, IFyy=0.28)


def derive():
    import sympy as sm
    import sympy.physics.mechanics as me
    p = {k: sm.Symbol(k) for k in VALUES}
    names = ["xP", "yP", "psi", "phi", "theta", "thetaR", "delta", "thetaF"]
    q = {n: me.dynamicsymbols(n) for n in names}
    u = {n: me.dynamicsymbols("u_" + n) for n in names}
    lam = sm.pi / 10
    N = me.ReferenceFrame("N")
    Y = N.orientnew("Y", "Axis", (q["psi"], N.z))
    L = Y.orientnew("L", "Axis", (q["phi"], Y.x))
    B = L.orientnew("B", "Axis", (q["theta"], L.y))
    R = B.orientnew("R", "Axis", (q["thetaR"], B.y))
    H = B.orientnew("H", "Body", (lam, q["delta"], -lam), "YZY")
    F = H.orientnew("F", "Axis", (q["thetaF"], H.y))
    O = me.Point("O")
    O.set_vel(N, 0)
    P = O.locatenew("P", q["xP"] * N.x + q["yP"] * N.y)
    P.set_vel(N, u["xP"] * N.x + u["yP"] * N.y)
    Rc = P.locatenew("Rc", -p["rR"] * L.z)
    Rc.v2pt_theory(P, N, L)
    Bo = Rc.locatenew("Bo", p["xB"] * B.x + (p["zB"] + p["rR"]) * B.z)
    Bo.v2pt_theory(Rc, N, B)
    J = Rc.locatenew("J", (p["w"] + p["c"]) * B.x + p["rR"] * B.z)
    J.v2pt_theory(Rc, N, B)
    Ho = J.locatenew("Ho", (p["xH"] - p["w"] - p["c"]) * H.x + p["zH"] * H.z)
    Ho.v2pt_theory(J, N, H)
    Fc = J.locatenew("Fc", -p["c"] * H.x - p["rF"] * H.z)
    Fc.v2pt_theory(J, N, H)
    kd = [q[n].diff() - u[n] for n in names]

    def contact(centre, disc, radius):
        e = (N.z - N.z.dot(disc.y) * disc.y).normalize()
        return centre.pos_from(O) + radius * e, centre.vel(N) + disc.ang_vel_in(N).cross(radius * e)

    _, v_rear = contact(Rc, R, p["rR"])
    r_front, v_front = contact(Fc, F, p["rF"])
    bodies = [
        me.RigidBody("B", Bo, B, p["mB"], (me.inertia(B, p["IBxx"], p["IByy"], p["IBzz"], 0, 0, p["IBxz"]), Bo)),
        me.RigidBody("R", Rc, R, p["mR"], (me.inertia(R, p["IRxx"], p["IRyy"], p["IRxx"]), Rc)),
        me.RigidBody("H", Ho, H, p["mH"], (me.inertia(H, p["IHxx"], p["IHyy"], p["IHzz"], 0, 0, p["IHxz"]), Ho)),
        me.RigidBody("F", Fc, F, p["mF"], (me.inertia(F, p["IFxx"], p["IFyy"], p["IFxx"]), Fc)),
    ]
    loads = [(b.masscenter, b.mass * p["g"] * N.z) for b in bodies]
    dep = ["xP", "yP", "psi", "theta", "thetaF"]
    ind = ["phi", "thetaR", "delta"]
    km = me.KanesMethod(N, q_ind=[q[n] for n in names if n != "theta"], u_ind=[u[n] for n in ind],
                        kd_eqs=kd, q_dependent=[q["theta"]], configuration_constraints=[r_front.dot(N.z)],
                        u_dependent=[u[n] for n in dep],
                        velocity_constraints=[v_rear.dot(N.x), v_rear.dot(N.y), v_front.dot(N.x), v_front.dot(N.y),
                                              v_front.dot(N.z)])
    km.kanes_equations(bodies, loads)
    km.mass_matrix
    km.forcing
    return km, p, q, u


def linearize(km, p, q, u):
    op = {s: 0 for s in q.values()}
    op.update({s: 0 for s in u.values()})
    op[u["thetaR"]] = -1.0 / VALUES["rR"]
    op[u["xP"]] = 1.0
    op[u["thetaF"]] = -1.0 / VALUES["rF"]
    op.update({p[k]: v for k, v in VALUES.items()})
    op.update({s.diff(): 0 for s in u.values()})
    # (M, A, B, r): M [dq, du]' = A [dq, du] + B dr in all the coordinates and speeds
    return km.linearize(op_point=op, A_and_B=False, simplify=False)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--timeout", type=float, default=600)
    ap.add_argument("--no-linearize", action="store_true")
    args = ap.parse_args()
    signal.signal(signal.SIGALRM, on_alarm)
    out = {"sympy_derive_s": None, "sympy_linearize_s": None}
    try:
        signal.setitimer(signal.ITIMER_REAL, args.timeout)
        t0 = time.perf_counter()
        km, p, q, u = derive()
        out["sympy_derive_s"] = time.perf_counter() - t0
        signal.setitimer(signal.ITIMER_REAL, 0)
        if not args.no_linearize:
            signal.setitimer(signal.ITIMER_REAL, args.timeout)
            t1 = time.perf_counter()
            linearize(km, p, q, u)
            out["sympy_linearize_s"] = time.perf_counter() - t1
            signal.setitimer(signal.ITIMER_REAL, 0)
    except Timeout:
        out["timeout"] = True
    print(json.dumps(out))


if __name__ == "__main__":
    main()
