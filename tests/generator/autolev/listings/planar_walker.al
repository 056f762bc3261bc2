% a planar trunk and two-link leg written as gait2d is: parameters declared as VARIABLES and used
% as lengths in V2PTS, second-order motion variables, VECTOR(), FORCE_P> +=, a macro file
% (ground_spring.a), matrices for output
Variables par__mT, par__IT, par__cT, par__mH, par__IH, par__cH, par__LH, par__mS, par__IS, par__cS
Newtonian Ground
Variables gravity
MotionVariables' q{5}''
Bodies Trunk, Thigh, Shank
Points Hip, Knee, Foot
P_GroundO_Hip> = Vector(Ground, q1, q2, 0)
V_Hip_Ground> = Vector(Ground, q1', q2', 0)
A_Hip_Ground> = Vector(Ground, q1'', q2'', 0)
Simprot(Ground, Trunk, 3, q3);
Mass Trunk = par__mT
Inertia Trunk, 0, 0, par__IT
P_Hip_TrunkO> = par__cT*Trunk2>
W_Trunk_Ground> = q3'*Ground3>
ALF_Trunk_Ground> = q3''*Ground3>
V2pts(Ground, Trunk, Hip, TrunkO);
A2pts(Ground, Trunk, Hip, TrunkO);
Simprot(Trunk, Thigh, 3, q4)
Mass Thigh = par__mH
Inertia Thigh, 0, 0, par__IH
P_Hip_ThighO> = par__cH*Thigh2>
P_Hip_Knee> = -par__LH*Thigh2>;
V2pts(Ground, Thigh, Hip, ThighO);
A2pts(Ground, Thigh, Hip, ThighO);
V2pts(Ground, Thigh, Hip, Knee);
A2pts(Ground, Thigh, Hip, Knee);
Simprot(Thigh, Shank, 3, q5)
Mass Shank = par__mS
Inertia Shank, 0, 0, par__IS
P_Knee_ShankO> = par__cS*Shank2>
P_Knee_Foot> = 2*par__cS*Shank2>
V2pts(Ground, Shank, Knee, ShankO);
A2pts(Ground, Shank, Knee, ShankO);
V2pts(Ground, Shank, Knee, Foot);
Gravity( -gravity*Ground2> )
Variables mom{5}
Force_TrunkO> += mom1*Ground1> + mom2*Ground2>
Torque(Ground/Trunk, mom3*Ground3>)
Torque(Trunk/Thigh, mom4*Ground3>)
Torque(Thigh/Shank, mom5*Ground3>)
ground_spring(Foot)
Stick = [dot(P_GroundO_Foot>, Ground1>); yFoot]
encode Stick
Zero = (Fr() + FrStar())
qdd = [q1''; q2''; q3''; q4''; q5'']
solve(Zero, qdd)
encode qdd
EXIT
this line is not read
