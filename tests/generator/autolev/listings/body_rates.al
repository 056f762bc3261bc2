% a spherical pendulum with body-fixed angular-rate speeds and explicit kinematic equations
% (x-y-z body-fixed angles); each coordinate's equation uses several speeds
Newtonian N
Frames A, C
Bodies B
Constants g = 9.81, L = 0.7, m = 3, I1 = 0.2, I2 = 0.3, I3 = 0.1
Variables q{3}'
MotionVariables' u{3}'
Mass B = m
Inertia B, I1, I2, I3
Simprot(N, A, 1, q1)
Simprot(A, C, 2, q2)
Simprot(C, B, 3, q3)
W_B_N> = u1*B1> + u2*B2> + u3*B3>
q1' = (u1*cos(q3) - u2*sin(q3))/cos(q2)
q2' = u1*sin(q3) + u2*cos(q3)
q3' = u3 - tan(q2)*(u1*cos(q3) - u2*sin(q3))
P_NO_BO> = -L*B3>
V_BO_N> = cross(W_B_N>, P_NO_BO>)
A_BO_N> = DT(V_BO_N>, N)
ALF_B_N> = DT(W_B_N>, B)
Gravity(-g*N3>)
Zero = Fr() + FrStar()
Kane()
Input q1 = 0.1, q2 = 0.2
