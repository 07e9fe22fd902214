"""The project's independent numpy model of the platform (docs/model.md, "Geometry", "Rotation", "Mass
data", "Stroke limits", "Cases"): attachment points, R(c), inverse and forward kinematics, the leg
Jacobian, the paper's 18 joint coordinates, the cubic path and its det J sign changes, and the stand-in
mass data derived from the bodies' dimensions. It shares no code with the Rust model, so the FMU can be
checked against it; shared by the tests, ``srspm.reproduce`` and the sweep's plots. The FMU wrapper is
``srspm.fmu``.
"""

import math

import numpy as np

# ----------------------------------------------------------------------------- the paper's cases
# docs/model.md, "Cases".
STEP = 1e-3  # communication step (s)
KP = 2000.0  # eq 23
KV = 2.0 * math.sqrt(KP)
START_POSE = (0.3520, 0.7040, 1.7040, 0.2056, 0.3408, 0.5760)
PAPER_END_C = (0.4, 0.6, 0.9)
HALFWAY_END_C = (0.3028, 0.4704, 0.7380)
PAPER_END_POSE = START_POSE[:3] + PAPER_END_C
HALFWAY_END_POSE = START_POSE[:3] + HALFWAY_END_C

# docs/model.md, "Stroke limits".
STROKE_MIN_M, STROKE_MAX_M = 1.55, 2.40

# FMU variable names.
POSE = ["pose.x", "pose.y", "pose.z", "pose.c1", "pose.c2", "pose.c3"]
REFERENCE = ["reference.x", "reference.y", "reference.z", "reference.c1", "reference.c2", "reference.c3"]
FORCES = [f"leg[{i}].force" for i in range(1, 7)]
LENGTHS = [f"leg[{i}].length" for i in range(1, 7)]
OUTPUTS = (
    POSE
    + REFERENCE
    + LENGTHS
    + FORCES
    + ["error.position", "error.orientation", "error.p1_x", "effort.passive", "jacobian.condition", "constraint.residual"]
)
STATUS_NAMES = ["OK", "WARNING", "DISCARD", "ERROR", "FATAL", "PENDING"]


# ----------------------------------------------------------------------------- geometry and rotation


def ring(r, gamma):
    """Six points at radius r in z = 0, at 60°∓γ, 180°∓γ, 300°∓γ (legs 1..6). docs/model.md, "Geometry"."""
    centres = np.deg2rad([60.0, 60.0, 180.0, 180.0, 300.0, 300.0])
    angles = centres + gamma * np.array([-1.0, 1.0, -1.0, 1.0, -1.0, 1.0])
    return np.stack([r * np.cos(angles), r * np.sin(angles), np.zeros(6)], axis=1)


def rotation(c):
    """R(c) = ((1 − cᵀc) I + 2ccᵀ + 2[c]×) / (1 + cᵀc). docs/model.md, "Rotation"."""
    c = np.asarray(c, dtype=float)
    cc = c @ c
    cross = np.array([[0.0, -c[2], c[1]], [c[2], 0.0, -c[0]], [-c[1], c[0], 0.0]])
    return ((1.0 - cc) * np.eye(3) + 2.0 * np.outer(c, c) + 2.0 * cross) / (1.0 + cc)


def rodrigues(R):
    """c = tan(θ/2)·axis of a rotation matrix (not at a half-turn)."""
    w = math.sqrt(max(1.0 + np.trace(R), 0.0)) / 2.0
    return np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]) / (4.0 * w * w)


class Geometry:
    """The semi-regular platform, in numpy. docs/model.md, "Geometry"."""

    r_b, r_t = 1.0, 0.5803
    gamma_b, gamma_t = 0.2985, 0.6573

    ring = staticmethod(ring)
    rotation = staticmethod(rotation)

    def __init__(self):
        self.b = ring(self.r_b, self.gamma_b)
        self.a = ring(self.r_t, self.gamma_t)

    def tops(self, pose):
        """The six top joints p + R a_i, shape (6, 3)."""
        return np.asarray(pose[:3], dtype=float) + self.a @ rotation(pose[3:]).T

    def legs(self, pose):
        """Leg vectors (6, 3) from b_i to p + R a_i."""
        return self.tops(pose) - self.b

    def lengths(self, pose):
        return np.linalg.norm(self.legs(pose), axis=1)

    def jacobian(self, pose):
        """Rows [u_i, (R a_i) × u_i]: l̇ = J (ṗ, ω), and the wrench on the platform is Jᵀ f."""
        legs = self.legs(pose)
        u = legs / np.linalg.norm(legs, axis=1)[:, None]
        return np.hstack([u, np.cross(self.a @ rotation(pose[3:]).T, u)])

    def joint_coordinates(self, pose):
        """The paper's q = (l_1..6, φ_1..6, ψ_1..6), u = R_y(φ) R_x(ψ) e_z. docs/model.md,
        "Coordinates and constraints"."""
        legs = self.legs(pose)
        l = np.linalg.norm(legs, axis=1)
        u = legs / l[:, None]
        return np.concatenate([l, np.arctan2(u[:, 0], u[:, 2]), np.arcsin(-u[:, 1])])

    def twist_joint_map(self, pose, h=1e-6):
        """Q_t (18×6) with q̇ = Q_t (ṗ, ω), by central differences of q along small rigid motions."""
        pose = np.asarray(pose, dtype=float)
        R = rotation(pose[3:])
        cols = []
        for k in range(6):
            def moved(s):
                d = np.zeros(6)
                d[k] = s
                p = pose[:3] + d[:3]
                # A rotation by the small angle vector d[3:] in the base frame, then R.
                return np.concatenate([p, rodrigues(turn(d[3:]) @ R)])
            cols.append((self.joint_coordinates(moved(h)) - self.joint_coordinates(moved(-h))) / (2.0 * h))
        return np.column_stack(cols)

    def forward(self, lengths, guess, tol=1e-14, iterations=50):
        """The pose whose legs have these lengths, by Newton's method from `guess` (l̇ = J t)."""
        x = np.asarray(guess, dtype=float).copy()
        for _ in range(iterations):
            r = self.lengths(x) - lengths
            if np.abs(r).max() < tol:
                break
            t = np.linalg.solve(self.jacobian(x), -r)
            x = np.concatenate([x[:3] + t[:3], rodrigues(turn(t[3:]) @ rotation(x[3:]))])
        return x


def turn(theta):
    """The rotation by the angle |θ| about θ (base frame): c = tan(|θ|/2) θ/|θ|."""
    n = np.linalg.norm(theta)
    return rotation(np.tan(0.5 * n) / n * np.asarray(theta)) if n > 0 else np.eye(3)


# ----------------------------------------------------------------------------- the path


def cubic(tau):
    """s(τ) = 3τ² − 2τ³ on [0, 1], constant outside: zero end velocities."""
    tau = np.clip(tau, 0.0, 1.0)
    return 3.0 * tau**2 - 2.0 * tau**3


def cubic_pose(start, end, t, duration=1.0):
    """The planned pose at time t."""
    start, end = np.asarray(start, dtype=float), np.asarray(end, dtype=float)
    return start + cubic(t / duration) * (end - start)


def _bisect_det(geometry, start, end, lo, hi, d_lo):
    det = lambda tau: np.linalg.det(geometry.jacobian(cubic_pose(start, end, tau)))  # noqa: E731
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if np.sign(det(mid)) == np.sign(d_lo):
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def path_check(geometry, start, end, samples=2000):
    """det J, cond J and the leg lengths along the path, on a grid of τ = t / t_f ∈ [0, 1], and every
    sign change of det J bisected to rounding: {"tau", "det", "cond", "lengths", "crossings"}, each
    crossing {"tau", "path_fraction"}."""
    tau = np.linspace(0.0, 1.0, samples + 1)
    jac = [geometry.jacobian(cubic_pose(start, end, t)) for t in tau]
    det = np.array([np.linalg.det(j) for j in jac])
    cond = np.array([np.linalg.cond(j) for j in jac])
    lengths = np.array([geometry.lengths(cubic_pose(start, end, t)) for t in tau])
    crossings = []
    for k in np.nonzero(np.sign(det[1:]) != np.sign(det[:-1]))[0]:
        tc = _bisect_det(geometry, start, end, tau[k], tau[k + 1], det[k])
        crossings.append({"tau": tc, "path_fraction": float(cubic(tc))})
    return {"tau": tau, "det": det, "cond": cond, "lengths": lengths, "crossings": crossings}


def det_sign_change(geometry, start, end, duration=1.0, samples=1000):
    """The first time det J changes sign along the cubic path (bisected), or None."""
    c = path_check(geometry, start, end, samples)["crossings"]
    return c[0]["tau"] * duration if c else None


# ----------------------------------------------------------------------------- mass data
# docs/model.md, "Mass data": each stand-in derived from its dimensions and density.
STEEL_DENSITY = 7858.0  # kg/m³
ALUMINIUM_DENSITY = 2810.0  # kg/m³ (a 7075-type alloy)


def tube(r_o, r_i, length, density):
    """A thick tube about its centre: mass, (I_transverse, I_transverse, I_axial)."""
    m = density * math.pi * (r_o**2 - r_i**2) * length
    axial = 0.5 * m * (r_o**2 + r_i**2)
    transverse = m * (3.0 * (r_o**2 + r_i**2) + length**2) / 12.0
    return m, (transverse, transverse, axial)


def hexagon_plate(circumradius, thickness, density):
    """A regular hexagonal plate about its centre: mass, (I_x, I_y, I_z), z normal to the plate."""
    m = density * 1.5 * math.sqrt(3.0) * circumradius**2 * thickness
    i_z = 5.0 / 12.0 * m * circumradius**2
    i_x = i_z / 2.0 + m * thickness**2 / 12.0
    return m, (i_x, i_x, i_z)


def mass_data():
    """The FMU parameters of the stand-in bodies, derived here: a 1.0 m steel tube (moves with the
    U-joint), a 1.5 m steel rod (slides with the platform joint), a 10 mm aluminium hexagon plate."""
    lower_m, lower_i = tube(0.02, 0.0175, 1.0, STEEL_DENSITY)
    upper_m, upper_i = tube(0.0175, 0.0, 1.5, STEEL_DENSITY)
    platform_m, platform_i = hexagon_plate(Geometry.r_t, 0.010, ALUMINIUM_DENSITY)
    out = {"platform.mass": platform_m, "leg.lower.mass": lower_m, "leg.lower.com": 0.5,
           "leg.upper.mass": upper_m, "leg.upper.com": 0.75}
    for body, inertia in (("platform", platform_i), ("leg.lower", lower_i), ("leg.upper", upper_i)):
        out.update({f"{body}.I{axis}": v for axis, v in zip(("xx", "yy", "zz"), inertia)})
    return out


# ----------------------------------------------------------------------------- Newton–Euler
# docs/model.md, "Payload and wrench": the leg forces from a sum over the bodies, d'Alembert's
# principle body by body, with every body's motion found from the inverse kinematics alone (finite
# differences along the pose's Taylor polynomial), none of the model's equations of motion.
LEG_PARTS = ("leg.lower", "leg.upper")


def _vee(m):
    """The axial vector of the skew part of m."""
    return 0.5 * np.array([m[2, 1] - m[1, 2], m[0, 2] - m[2, 0], m[1, 0] - m[0, 1]])


def _pose_moved(pose, twist):
    """The pose moved by the small rigid motion twist = (δp, δθ) (δθ in the base frame)."""
    pose = np.asarray(pose, dtype=float)
    return np.concatenate([pose[:3] + twist[:3], rodrigues(turn(twist[3:]) @ rotation(pose[3:]))])


def bodies(geometry, params, pose):
    """Every moving body at the pose: [(mass, centre of mass, rotation, principal inertias)], the
    platform, the payload (its tensor turned to principal axes) and the 12 leg parts. Each leg
    frame is R_y(φ) R_x(ψ), its z axis the leg; the lower part's centre is `com` from b_i, the upper
    part's `com` below the top joint."""
    pose = np.asarray(pose, dtype=float)
    R = rotation(pose[3:])
    p = pose[:3]
    out = [(params["platform.mass"], p, R, np.array([params[f"platform.I{a}"] for a in ("xx", "yy", "zz")]))]
    m = params.get("payload.mass", 0.0)
    if m:
        t = np.array(
            [[params["payload.Ixx"], params["payload.Ixy"], params["payload.Ixz"]],
             [params["payload.Ixy"], params["payload.Iyy"], params["payload.Iyz"]],
             [params["payload.Ixz"], params["payload.Iyz"], params["payload.Izz"]]]
        )
        principal, axes = np.linalg.eigh(t)
        com = np.array([params["payload.com.x"], params["payload.com.y"], params["payload.com.z"]])
        out.append((m, p + R @ com, R @ axes, principal))
    legs = geometry.legs(pose)
    for b, leg in zip(geometry.b, legs):
        length = np.linalg.norm(leg)
        u = leg / length
        phi, psi = math.atan2(u[0], u[2]), math.asin(-u[1])
        ry = np.array([[math.cos(phi), 0, math.sin(phi)], [0, 1, 0], [-math.sin(phi), 0, math.cos(phi)]])
        rx = np.array([[1, 0, 0], [0, math.cos(psi), -math.sin(psi)], [0, math.sin(psi), math.cos(psi)]])
        frame = ry @ rx
        for part, along in zip(LEG_PARTS, (params["leg.lower.com"], length - params["leg.upper.com"])):
            inertia = np.array([params[f"{part}.I{a}"] for a in ("xx", "yy", "zz")])
            out.append((params[f"{part}.mass"], b + along * u, frame, inertia))
    return out


def newton_euler_leg_forces(geometry, params, x, x_dot, x_ddot, wrench=(0.0,) * 6, h=1e-3, eps=1e-6):
    """The six leg forces that give the pose x the rate ẋ and the acceleration ẍ (Rodrigues
    coordinates) under gravity and the external wrench (F at p, M about p, base frame).

    Body by body: the velocity, acceleration, angular velocity and acceleration by 5-point central
    differences of its position and rotation along x(s) = x + ẋ s + ẍ s²/2; the inertial force
    m (a + g e_z) and moment I α + ω × I ω. Six virtual rigid motions δt_k of the platform move each
    body by δr and turn it by δθ (central differences of the inverse kinematics) and the legs by
    δl; virtual work, Σ_bodies (m (a + g e_z)·δr + (I α + ω × I ω)·δθ) = Σ_i f_i δl_i + w·δt_k,
    is six equations for the six f_i."""
    x, x_dot, x_ddot = (np.asarray(v, dtype=float) for v in (x, x_dot, x_ddot))
    g = np.array([0.0, 0.0, params["gravity"]])
    path = [bodies(geometry, params, x + x_dot * s + 0.5 * x_ddot * s * s) for s in (-2 * h, -h, 0.0, h, 2 * h)]
    first = lambda f: (f[0] - 8 * f[1] + 8 * f[3] - f[4]) / (12 * h)  # noqa: E731
    second = lambda f: (-f[0] + 16 * f[1] - 30 * f[2] + 16 * f[3] - f[4]) / (12 * h * h)  # noqa: E731
    now = path[2]
    loads = []
    for k, (mass, _, frame, principal) in enumerate(now):
        r = [bs[k][1] for bs in path]
        rot = [bs[k][2] for bs in path]
        a = second(r)
        omega = _vee(first(rot) @ frame.T)  # Ṙ = [ω]× R
        w = np.array([[0, -omega[2], omega[1]], [omega[2], 0, -omega[0]], [-omega[1], omega[0], 0]])
        alpha = _vee((second(rot) - w @ w @ frame) @ frame.T)  # R̈ = ([α]× + [ω]×²) R
        inertia = frame @ np.diag(principal) @ frame.T
        loads.append((mass * (a + g), inertia @ alpha + np.cross(omega, inertia @ omega)))
    wrench = np.asarray(wrench, dtype=float)
    rows, rhs = [], []
    for k in range(6):
        d = np.zeros(6)
        d[k] = eps
        plus, minus = _pose_moved(x, d), _pose_moved(x, -d)
        work = 0.0
        for (force, moment), bp, bm, b0 in zip(loads, bodies(geometry, params, plus), bodies(geometry, params, minus), now):
            dr = (bp[1] - bm[1]) / (2 * eps)
            dtheta = _vee((bp[2] - bm[2]) @ b0[2].T) / (2 * eps)
            work += force @ dr + moment @ dtheta
        rows.append((geometry.lengths(plus) - geometry.lengths(minus)) / (2 * eps))
        rhs.append(work - wrench[k])
    return np.linalg.solve(np.array(rows), np.array(rhs))
