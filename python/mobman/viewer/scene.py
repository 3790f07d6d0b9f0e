"""The robots as simple shapes sized from their model data (no drawing library here: numpy only).

A drawing is a set of nodes, each a rigid frame holding shapes in its own coordinates; the
animated nodes get a pose per displayed frame from a configuration (robots.Figure.poses), the
others keep a fixed placement in their parent. Frames: the world is z up (the ground z = 0);
a base's node is its frame B (x forward, y left, on the ground below the centre of mass); an
arm's links are its joint frames (mobman.Arm.frames), so what is drawn at the last link is
where the model's FK puts the flange.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from mobman import _core

# Colours (0xRRGGBB): the modules' housings and links, the base's body and tyres, the paths as in
# the matplotlib figures (mobman/plots.py: desired dashed black, actual tab:blue, base tab:orange).
HOUSING, LINK, GRIPPER, CHASSIS, TYRE, SPOKE = 0x2f5d9e, 0xa7b0b8, 0xd0d0d0, 0x4a4a4a, 0x1e1e1e, 0xc8c8c8
EE_MARKER = 0xff00ff  # unlit: a colour nothing else has, for finding the end-effector on a screenshot
DESIRED, ACTUAL, BASE_PATH = 0x000000, 0x1f77b4, 0xff7f0e
# Drawing choices where the model has no datum (stated in docs/design.md, "Replay viewer"):
WHEEL_WIDTH_OF_RADIUS = 0.6   # tyre width / tyre radius (the RMP400's 0.79 m width less its 0.62 m track)
CHASSIS_CLEARANCE_OF_RADIUS = 0.5  # the body's underside above the ground / tyre radius
FALLBACK_DIAMETER = 0.05      # [m] a massless link (a frame without a body)


@dataclass(frozen=True)
class Shape:
    """kind "box" (size: lengths along x, y, z), "cylinder" (size: (length, diameter), axis along
    local z, centred), "sphere" (size: (diameter,)); pose (4, 4) in its node's frame."""
    kind: str
    size: tuple
    pose: np.ndarray
    color: int
    unlit: bool = False


@dataclass
class Drawing:
    """nodes: path -> shapes; placements: path -> fixed pose (4, 4) in the parent (identity where
    none). Paths are '/'-separated, parents before children."""
    nodes: dict[str, list[Shape]] = field(default_factory=dict)
    placements: dict[str, np.ndarray] = field(default_factory=dict)


def translation(p) -> np.ndarray:
    T = np.eye(4)
    T[:3, 3] = p
    return T


def rotation_z(angle: float) -> np.ndarray:
    c, s = np.cos(angle), np.sin(angle)
    T = np.eye(4)
    T[:2, :2] = [[c, -s], [s, c]]
    return T


def cylinder_between(a: np.ndarray, b: np.ndarray, diameter: float, color: int) -> Shape:
    """A cylinder of `diameter` whose axis runs from point a to point b."""
    return cylinder_along(0.5 * (a + b), b - a, float(np.linalg.norm(b - a)), diameter, color)


def cylinder_along(centre: np.ndarray, axis: np.ndarray, length: float, diameter: float, color: int) -> Shape:
    z = axis / np.linalg.norm(axis)
    helper = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = np.cross(helper, z)
    x /= np.linalg.norm(x)
    T = translation(centre)
    T[:3, :3] = np.column_stack([x, np.cross(z, x), z])
    return Shape("cylinder", (length, diameter), T, color)


def link_diameters(arm) -> np.ndarray:
    """Each link's diameter [m]: that of the solid cylinder, as long as it is wide, with the link's
    mass and inertia (the body data/lwa3.toml models each LWA3 module as: its module's housing
    diameter, Tables 2.1-2.4); for another body the cylinder of the same size. The cylinder's
    inertia grows with the square of its size, so one of unit size scales to it."""
    out = []
    for body in arm.link_inertials:
        mass, inertia = body["mass"], np.asarray(body["inertia"])
        unit = np.trace(_core.solid_cylinder_inertia(mass, 1.0, 1.0)) if mass > 0 else 0.0
        out.append(float(np.sqrt(np.trace(inertia) / unit)) if unit > 0 and np.trace(inertia) > 0
                   else FALLBACK_DIAMETER)
    return np.array(out)


def arm_drawing(arm, prefix: str = "arm") -> Drawing:
    """The arm's links: link i (moved by joint i) as its module's housing (a cylinder as long as wide
    on joint i's axis) and a cylinder of the same diameter from joint i to joint i+1, both fixed in
    joint frame i; a gripper (palm and two fingers, sized from the last module) at the flange and a
    marker at the flange's origin."""
    frames = arm.frames(np.zeros(arm.dof))
    diameters = link_diameters(arm)
    drawing = Drawing()
    base = f"{prefix}/link_0"
    drawing.nodes[base] = [cylinder_along(np.array([0, 0, 0.1 * diameters[0]]), np.array([0, 0, 1.0]),
                                          0.2 * diameters[0], 1.3 * diameters[0], LINK)]
    drawing.placements[base] = frames[0]
    for i in range(1, arm.dof + 1):
        inv = np.linalg.inv(frames[i])
        joint = (inv @ frames[i - 1])  # joint i's frame (its axis z) seen from link i
        origin, axis, d = joint[:3, 3], joint[:3, 2], diameters[i - 1]
        shapes = [cylinder_along(origin, axis, d, d, HOUSING)]
        if np.linalg.norm(origin) > 0.5 * d:
            shapes.append(cylinder_between(origin, np.zeros(3), 0.85 * d, LINK))
        path = f"{prefix}/link_{i}"
        drawing.nodes[path] = shapes
    drawing.nodes[f"{prefix}/link_{arm.dof}"] += gripper(diameters[-1])
    return drawing


def gripper(d: float) -> list[Shape]:
    """A parallel gripper on the flange's +z: a palm and two fingers, sized from the last module's
    diameter d (the model has no gripper data), and the end-effector marker at the flange."""
    palm = Shape("box", (1.2 * d, 0.5 * d, 0.4 * d), translation([0, 0, 0.2 * d]), GRIPPER)
    fingers = [Shape("box", (0.2 * d, 0.4 * d, 1.0 * d), translation([s * 0.45 * d, 0, 0.9 * d]), GRIPPER)
               for s in (-1.0, 1.0)]
    marker = Shape("sphere", (1.2 * d,), np.eye(4), EE_MARKER, unlit=True)
    return [palm, *fingers, marker]


def wheel_centres(params: dict) -> np.ndarray:
    """(4, 3) wheel centres in B, wheels 1 rear-left, 2 front-left, 3 front-right, 4 rear-right."""
    a, b, c, r = params["rear_axle"], params["front_axle"], params["half_track"], params["wheel_radius"]
    return np.array([[-a, c, r], [b, c, r], [b, -c, r], [-a, -c, r]])


def base_drawing(base, deck_height: float, prefix: str = "base") -> Drawing:
    """The skid-steer base: a box as long as the wheelbase plus a tyre (Table 2.9's overall length),
    between the tyres, up to the deck; four tyres of the wheel radius at the axles and half track,
    each with a spoke that shows its spin."""
    p = base.params
    r = p["wheel_radius"]
    width = WHEEL_WIDTH_OF_RADIUS * r
    length = p["rear_axle"] + p["front_axle"] + 2 * r
    bottom = CHASSIS_CLEARANCE_OF_RADIUS * r
    body = (length, 2 * p["half_track"] - width, deck_height - bottom)
    centre = [(p["front_axle"] - p["rear_axle"]) / 2, 0.0, bottom + body[2] / 2]
    drawing = Drawing()
    drawing.nodes[f"{prefix}/chassis"] = [Shape("box", body, translation(centre), CHASSIS)]
    for k, c in enumerate(wheel_centres(p), start=1):
        path = f"{prefix}/wheel_{k}"
        side = 1.0 if c[1] > 0 else -1.0  # the spoke on the outer face
        drawing.nodes[path] = [cylinder_along(np.zeros(3), np.array([0, 1.0, 0]), width, 2 * r, TYRE),
                               Shape("box", (1.6 * r, 0.02, 0.15 * r), translation([0, side * width / 2, 0]), SPOKE)]
        drawing.placements[path] = translation(c)
    return drawing


def merged(*drawings: Drawing, under: str = "") -> Drawing:
    out = Drawing()
    for d in drawings:
        for path, shapes in d.nodes.items():
            out.nodes[f"{under}{path}"] = shapes
        out.placements.update({f"{under}{k}": v for k, v in d.placements.items()})
    return out


def planar_pose(pose: np.ndarray) -> np.ndarray:
    """(k, 4, 4) frames of planar poses (k, 3) = [x, y, heading] on the ground."""
    pose = np.asarray(pose, dtype=float)
    T = np.broadcast_to(np.eye(4), (len(pose), 4, 4)).copy()
    c, s = np.cos(pose[:, 2]), np.sin(pose[:, 2])
    T[:, 0, 0], T[:, 0, 1], T[:, 1, 0], T[:, 1, 1] = c, -s, s, c
    T[:, 0, 3], T[:, 1, 3] = pose[:, 0], pose[:, 1]
    return T


def wheel_spin(angle: np.ndarray) -> np.ndarray:
    """(k, 4, 4) rotations about the wheel axle (B's y) by the wheel angles (k,)."""
    c, s = np.cos(angle), np.sin(angle)
    T = np.broadcast_to(np.eye(4), (len(angle), 4, 4)).copy()
    T[:, 0, 0], T[:, 0, 2], T[:, 2, 0], T[:, 2, 2] = c, s, -s, c
    return T


def world_poses(drawing: Drawing, poses: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """Every node's pose (4, 4) in the world at one instant: its pose (poses, else its placement,
    else the identity) after its parents'."""
    out = {}
    for path in drawing.nodes:
        local = poses.get(path, drawing.placements.get(path, np.eye(4)))
        parent = path.rpartition("/")[0]
        out[path] = (out[parent] if parent in out else np.eye(4)) @ local
    return out


def surface(shape: Shape, T: np.ndarray, segments: int = 18) -> list[np.ndarray]:
    """The shape's faces at pose T as polygons (each (m, 3), world points): for a renderer that
    takes polygons (matplotlib's Poly3DCollection)."""
    M = T @ shape.pose
    if shape.kind == "box":
        h = np.asarray(shape.size) / 2
        corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * h
        faces = [[0, 1, 3, 2], [4, 5, 7, 6], [0, 1, 5, 4], [2, 3, 7, 6], [0, 2, 6, 4], [1, 3, 7, 5]]
        local = [corners[f] for f in faces]
    elif shape.kind == "cylinder":
        length, r = shape.size[0], shape.size[1] / 2
        a = np.linspace(0, 2 * np.pi, segments + 1)
        ring = np.column_stack([r * np.cos(a), r * np.sin(a)])
        bottom, top = (np.column_stack([ring, np.full(len(a), z)]) for z in (-length / 2, length / 2))
        local = [np.array([bottom[k], bottom[k + 1], top[k + 1], top[k]]) for k in range(segments)]
        local += [bottom[:-1], top[:-1]]
    else:
        r = shape.size[0] / 2
        u, v = np.meshgrid(np.linspace(0, 2 * np.pi, segments + 1), np.linspace(0, np.pi, segments // 2 + 1))
        P = r * np.stack([np.cos(u) * np.sin(v), np.sin(u) * np.sin(v), np.cos(v)], axis=-1)
        local = [np.array([P[i, j], P[i, j + 1], P[i + 1, j + 1], P[i + 1, j]])
                 for i in range(P.shape[0] - 1) for j in range(P.shape[1] - 1)]
    return [f @ M[:3, :3].T + M[:3, 3] for f in local]
