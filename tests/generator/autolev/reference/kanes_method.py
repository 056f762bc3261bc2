#!/usr/bin/env python3
"""Independent references for the importer's test listings (tests/generator/autolev/listings/):
each system written anew with SymPy's KanesMethod, and its mass matrix M, forcing F (M u' = F)
and kinematic equations q' evaluated at seeded states. Run once when a listing is written:

    python3 tests/generator/autolev/reference/kanes_method.py tests/generator/autolev/reference

writes one <listing>.json per listing: {"q", "u", "r", "p", "states": [{"q", "u", "r", "M", "F", "qdot"}]}.
"""
import json
import random
import sys

import sympy as sm
import sympy.physics.mechanics as me


def states(kane, q, u, r, kd_rhs, subs, n=4, seed=7):
    rng = random.Random(seed)
    M = kane.mass_matrix
    F = kane.forcing
    out = []
    for _ in range(n):
        s = {x: rng.uniform(-0.8, 0.8) for x in list(q) + list(u)}
        s.update({x: rng.uniform(-5, 5) for x in r})
        s.update(subs)
        out.append({
            "q": [float(s[x]) for x in q],
            "u": [float(s[x]) for x in u],
            "r": [float(s[x]) for x in r],
            "M": [float(sm.N(M[i, j].xreplace(s), 17)) for i in range(M.rows) for j in range(M.cols)],
            "F": [float(sm.N(F[i].xreplace(s), 17)) for i in range(F.rows)],
            "qdot": [float(sm.N(e.xreplace(s), 17)) for e in kd_rhs],
        })
    return out


def declarations():
    # double pendulum: B rotated from A about -a3 by qB; a torque Tk between A and B
    qA, qB, uA, uB = me.dynamicsymbols("qA qB u_qA u_qB")
    Tk = me.dynamicsymbols("Tk")
    g, LA, LB, mA, mB, IA, IB = sm.symbols("g LA LB mA mB IA IB")
    N = me.ReferenceFrame("N")
    A = N.orientnew("A", "Axis", [qA, N.z])
    B = A.orientnew("B", "Axis", [-qB, A.z])
    A.set_ang_vel(N, uA * N.z)
    B.set_ang_vel(A, -uB * A.z)
    O = me.Point("O")
    O.set_vel(N, 0)
    AO = O.locatenew("AO", LA / 2 * A.x)
    P = O.locatenew("P", LA * A.x)
    BO = P.locatenew("BO", LB / 2 * B.x)
    for pt in (AO, P, BO):
        pt.v2pt_theory(O, N, A) if pt is not BO else pt.v2pt_theory(P, N, B)
    bodyA = me.RigidBody("A", AO, A, mA, (me.inertia(A, 0, 0, IA), AO))
    bodyB = me.RigidBody("B", BO, B, mB, (me.inertia(B, 0, 0, IB), BO))
    loads = [(AO, -mA * g * N.y), (BO, -mB * g * N.y), (B, Tk * N.z), (A, -Tk * N.z)]
    kane = me.KanesMethod(N, [qA, qB], [uA, uB], kd_eqs=[qA.diff() - uA, qB.diff() - uB])
    kane.kanes_equations([bodyA, bodyB], loads)
    p = {g: 9.80665, LA: 1.2, LB: 0.8, mA: 2, mB: 1.5, IA: 0.3, IB: 0.2}
    return kane, [qA, qB], [uA, uB], [Tk], [uA, uB], p


def body_rates():
    # spherical pendulum, x-y-z body-fixed angles, body-fixed angular-rate speeds
    q1, q2, q3, u1, u2, u3 = me.dynamicsymbols("q1 q2 q3 u1 u2 u3")
    g, L, m, I1, I2, I3 = sm.symbols("g L m I1 I2 I3")
    N = me.ReferenceFrame("N")
    B = N.orientnew("B", "Body", [q1, q2, q3], "XYZ")
    w = B.ang_vel_in(N)
    kd = [u1 - w.dot(B.x), u2 - w.dot(B.y), u3 - w.dot(B.z)]
    B.set_ang_vel(N, u1 * B.x + u2 * B.y + u3 * B.z)
    O = me.Point("O")
    O.set_vel(N, 0)
    BO = O.locatenew("BO", -L * B.z)
    BO.v2pt_theory(O, N, B)
    body = me.RigidBody("B", BO, B, m, (me.inertia(B, I1, I2, I3), BO))
    kane = me.KanesMethod(N, [q1, q2, q3], [u1, u2, u3], kd_eqs=kd)
    kane.kanes_equations([body], [(BO, -m * g * N.z)])
    qdot = kane.kindiffdict()
    p = {g: 9.81, L: 0.7, m: 3, I1: 0.2, I2: 0.3, I3: 0.1}
    return kane, [q1, q2, q3], [u1, u2, u3], [], [qdot[x.diff()] for x in (q1, q2, q3)], p


def planar_walker():
    # a trunk translating and turning in the plane, a thigh and a shank; a penalty spring under the foot
    q = me.dynamicsymbols("q1:6")
    u = me.dynamicsymbols("u_q1:6")
    names = " ".join("par__" + n for n in "mT IT cT mH IH cH LH mS IS cS".split()) + " gravity mom1 mom2 mom3 mom4 mom5"
    mT, IT, cT, mH, IH, cH, LH, mS, IS, cS, grav, m1, m2, m3, m4, m5 = sm.symbols(names)
    G = me.ReferenceFrame("G")
    T = G.orientnew("T", "Axis", [q[2], G.z])
    H = T.orientnew("H", "Axis", [q[3], T.z])
    S = H.orientnew("S", "Axis", [q[4], H.z])
    T.set_ang_vel(G, u[2] * G.z)
    H.set_ang_vel(T, u[3] * T.z)
    S.set_ang_vel(H, u[4] * H.z)
    O = me.Point("O")
    O.set_vel(G, 0)
    hip = O.locatenew("Hip", q[0] * G.x + q[1] * G.y)
    hip.set_vel(G, u[0] * G.x + u[1] * G.y)
    TO = hip.locatenew("TO", cT * T.y)
    HO = hip.locatenew("HO", cH * H.y)
    knee = hip.locatenew("Knee", -LH * H.y)
    SO = knee.locatenew("SO", cS * S.y)
    foot = knee.locatenew("Foot", 2 * cS * S.y)
    TO.v2pt_theory(hip, G, T)
    HO.v2pt_theory(hip, G, H)
    knee.v2pt_theory(hip, G, H)
    SO.v2pt_theory(knee, G, S)
    foot.v2pt_theory(knee, G, S)
    bodies = [me.RigidBody("T", TO, T, mT, (me.inertia(T, 0, 0, IT), TO)),
              me.RigidBody("H", HO, H, mH, (me.inertia(H, 0, 0, IH), HO)),
              me.RigidBody("S", SO, S, mS, (me.inertia(S, 0, 0, IS), SO))]
    y_foot = foot.pos_from(O).dot(G.y)
    f_foot = -1000 * y_foot * G.y - 10 * foot.vel(G).dot(G.x) * G.x
    loads = [(TO, -mT * grav * G.y + m1 * G.x + m2 * G.y), (HO, -mH * grav * G.y), (SO, -mS * grav * G.y),
             (T, m3 * G.z - m4 * G.z), (H, m4 * G.z - m5 * G.z), (S, m5 * G.z), (foot, f_foot)]
    kane = me.KanesMethod(G, q, u, kd_eqs=[qi.diff() - ui for qi, ui in zip(q, u)])
    kane.kanes_equations(bodies, loads)
    p = {mT: 30, IT: 2.5, cT: 0.3, mH: 8, IH: 0.15, cH: -0.2, LH: 0.45, mS: 3.5, IS: 0.05, cS: -0.22,
         grav: 9.81, m1: 12, m2: -40, m3: 3, m4: -7, m5: 5}
    return kane, q, u, [], u, p


def main(out_dir):
    for name, build in (("declarations", declarations), ("body_rates", body_rates), ("planar_walker", planar_walker)):
        kane, q, u, r, kd_rhs, p = build()
        strip = lambda x: str(x).replace("(t)", "")
        doc = {"q": [strip(x) for x in q], "u": [strip(x) for x in u], "r": [strip(x) for x in r],
               "p": {str(k): float(v) for k, v in p.items()},
               "states": states(kane, q, u, r, kd_rhs, p)}
        with open(f"{out_dir}/{name}.json", "w") as f:
            json.dump(doc, f, indent=1)
            f.write("\n")
        print(name, "written")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else ".")
