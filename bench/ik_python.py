"""Per-call time of the IK methods from Python (LWA3): python bench/ik_python.py"""
import timeit, numpy as np, mobman
arm = mobman.Arm.lwa3()
q = np.array([0.2, 0.6, -0.3, 1.1, 0.4, -0.8, 0.3]); T = arm.fk(q); psi = arm.arm_angle(q); r = q + 0.05
for name, f in [("ik", lambda: arm.ik(T, psi)), ("ik_nearest", lambda: arm.ik_nearest(T, r)),
                ("arm_angle", lambda: arm.arm_angle(q)), ("arm_angle_intervals", lambda: arm.arm_angle_intervals(T))]:
    n = 2000
    t = min(timeit.repeat(f, number=n, repeat=7)) / n
    print(f"{name}: {t*1e6:.2f} us/call")
