% a double pendulum written the way lab listings are: the bodies before NEWTONIAN, values in the
% declarations, points named from the newtonian origin, units, trailing semicolons
Bodies A, B
Newtonian N
Points P
Constants g = 9.81, LA = 1.2, LB = 0.8;
MotionVariables' qA'', qB''
Mass A = mA = 2, B = mB = 1.5
Inertia A, 0, 0, IA = 0.3
Inertia B(B), 0, 0, IB = 0.2;
Simprot(N, A, 3, qA);
Simprot(A, B, -3, qB);
P_NO_AO> = LA/2*A1>
P_NO_P> = LA*A1>;
P_P_BO> = LB/2*B1>
V_AO_N> = DT(P_NO_AO>, N)
V_P_N> = DT(P_NO_P>, N)
V2pts(N, B, P, BO);
A_AO_N> = DT(V_AO_N>, N)
A_P_N> = DT(V_P_N>, N)
A2pts(N, B, P, BO);
Gravity(-g*N2>)
Specified Tk
Torque(A/B, Tk*N3>)
Zero = Fr() + FrStar()
Kane()
Input qA = 30 deg, qB = -10 deg, qA' = 0.5 rad/sec
Input g = 9.80665 m/sec^2
Output qA deg, qB deg
