"""A drawing and its animation as one self-contained HTML page, drawn by meshcat's viewer.

meshcat (PyPI) ships its three.js viewer as one JavaScript bundle and describes scenes as
msgpack commands (meshcat.geometry, meshcat.commands); its own static export asks a running
meshcat server for the scene and loads each command through fetch() of a data: URL. Here the
same commands are built without a server and handed to the viewer directly
(handle_command_bytearray), so the page needs nothing but itself. The animation is a meshcat
set_animation command whose tracks hold their times [s] and values as Float32Array (three.js
keyframe tracks), which keeps a page a few hundred kB beside the 0.85 MB viewer.
"""
from __future__ import annotations

import base64
import html
import json
import os
from importlib import resources
from pathlib import Path

import numpy as np

from mobman.viewer import scene

ROOT = "/mobman"  # every object of the page is under this meshcat path
# The page's own script: load the commands, place the camera, open the controls, and expose the
# state that the tests (tests/python/test_viewer_browser.py) and a user's console read.
_SCRIPT = """
const viewer = new MeshCat.Viewer(document.getElementById("meshcat-pane"));
function bytesOf(text) {
  const s = atob(text), out = new Uint8Array(s.length);
  for (let i = 0; i < s.length; i++) out[i] = s.charCodeAt(i);
  return out;
}
for (const command of COMMANDS) viewer.handle_command_bytearray(bytesOf(command));
const VIEW = %(view)s;
// meshcat's scene is y up (three.js), the world z up: (x, y, z) -> (x, z, -y).
const threeOf = (p) => new MeshCat.THREE.Vector3(p[0], p[2], -p[1]);
function look(eye, target) {
  viewer.camera.position.copy(threeOf(eye));
  viewer.controls.target.copy(threeOf(target));
  viewer.controls.update();
  viewer.render();
}
viewer.camera.far = VIEW.far;
look(VIEW.eye, VIEW.target);
viewer.gui.open();
const animator = viewer.animator;
const caption = document.getElementById("mobman-caption");
window.mobman = {
  viewer: viewer,
  fps: VIEW.fps, duration: VIEW.duration, start: VIEW.start,
  time: () => VIEW.start + animator.time,
  frame: () => Math.round(animator.time * VIEW.fps),
  playing: () => animator.playing,
  play: () => animator.play(),
  pause: () => animator.pause(),
  look: look,  // the camera at eye looking at target (world points [m])
  seek: (t) => { animator.time_scrubber.setValue(t - VIEW.start); viewer.render(); },
  paths: () => { const out = []; viewer.scene.traverse((o) => { if (o.name) out.push(o.name); }); return out; },
  has: (path) => viewer.scene_tree.find(path.split("/").filter((s) => s)).object.children.length > 0,
  // the world pose (16 numbers, column-major) of a node of the drawing, e.g. "robot/arm/link_7"
  pose: (path) => {
    const node = viewer.scene_tree.find(["mobman"].concat(path.split("/"))).object;
    viewer.scene.updateMatrixWorld(true);
    const world = new MeshCat.THREE.Matrix4().copy(viewer.scene.matrixWorld).invert();
    return world.multiply(node.matrixWorld).toArray();
  },
};
function showTime() {
  caption.textContent = VIEW.title + "  t = " + window.mobman.time().toFixed(2) + " s";
  requestAnimationFrame(showTime);
}
showTime();
"""


def viewer_bundle() -> str:
    """meshcat's viewer (three.js and its controls) as one script."""
    return (resources.files("meshcat") / "viewer" / "dist" / "main.min.js").read_text(encoding="utf-8")


def _float32(values) -> object:
    import umsgpack

    return umsgpack.Ext(0x17, np.ascontiguousarray(values, dtype="<f4").tobytes())


def _pack(command: dict) -> str:
    import umsgpack

    return base64.b64encode(umsgpack.packb(command)).decode("ascii")


def _geometry(shape: scene.Shape):
    import meshcat.geometry as g

    if shape.kind == "box":
        geometry = g.Box(list(shape.size))
    elif shape.kind == "cylinder":
        geometry = g.Cylinder(height=shape.size[0], radius=shape.size[1] / 2)
    else:
        geometry = g.Sphere(shape.size[0] / 2)
    material = (g.MeshBasicMaterial(color=shape.color) if shape.unlit
                else g.MeshLambertMaterial(color=shape.color))
    return geometry, material


# meshcat's cylinder runs along its y axis, a Shape's along z.
_Y_TO_Z = np.array([[1.0, 0, 0, 0], [0, 0, -1.0, 0], [0, 1.0, 0, 0], [0, 0, 0, 1.0]])


def _set_object(path: str, obj) -> dict:
    return {"type": "set_object", "object": obj.lower(), "path": path}


def set_transform(path: str, T: np.ndarray) -> dict:
    return {"type": "set_transform", "path": path, "matrix": _float32(np.asarray(T).T.ravel())}


def drawing_commands(drawing: scene.Drawing) -> list[dict]:
    """set_object and set_transform commands of every shape and fixed placement."""
    import meshcat.geometry as g

    out = []
    for node, shapes in drawing.nodes.items():
        for k, shape in enumerate(shapes):
            path = f"{ROOT}/{node}/shape_{k}"
            geometry, material = _geometry(shape)
            out.append(_set_object(path, g.Mesh(geometry, material)))
            out.append(set_transform(path, shape.pose @ _Y_TO_Z if shape.kind == "cylinder" else shape.pose))
    for node, T in drawing.placements.items():
        out.append(set_transform(f"{ROOT}/{node}", T))
    return out


def line_command(path: str, points: np.ndarray, color: int) -> dict:
    import meshcat.geometry as g

    geometry = g.PointsGeometry(np.asarray(points, dtype=np.float32).T)
    return _set_object(f"{ROOT}/{path}", g.Line(geometry, g.LineBasicMaterial(color=color)))


def ground_commands(lo: np.ndarray, hi: np.ndarray, spacing: float = 0.5) -> list[dict]:
    """A grid on the ground over [lo, hi] (x, y) widened to whole cells, the world frame's triad,
    and meshcat's own 20 m grid and axes hidden (they would not follow the run's extent)."""
    import meshcat.geometry as g

    lo = np.floor(lo / spacing) * spacing - spacing
    hi = np.ceil(hi / spacing) * spacing + spacing
    xs, ys = np.arange(lo[0], hi[0] + spacing / 2, spacing), np.arange(lo[1], hi[1] + spacing / 2, spacing)
    segments = [[[x, lo[1], 0], [x, hi[1], 0]] for x in xs] + [[[lo[0], y, 0], [hi[0], y, 0]] for y in ys]
    grid = g.LineSegments(g.PointsGeometry(np.asarray(segments, dtype=np.float32).reshape(-1, 3).T),
                          g.LineBasicMaterial(color=0x888888))
    return [_set_object(f"{ROOT}/ground", grid), _set_object(f"{ROOT}/world_frame", g.triad(0.5)),
            {"type": "set_property", "path": "/Grid", "property": "visible", "value": False},
            {"type": "set_property", "path": "/Axes", "property": "visible", "value": False}]


def _quaternions(R: np.ndarray) -> np.ndarray:
    """(k, 4) unit quaternions [x, y, z, w] (three.js order) of rotations (k, 3, 3), each the one
    nearer the previous (so that three.js interpolates the short way). Bar-Itzhack's method, as
    meshcat.transformations.quaternion_from_matrix, for all k in one batched eigh: the
    quaternion is the eigenvector of the largest eigenvalue of a symmetric 4x4 K."""
    (m00, m01, m02), (m10, m11, m12), (m20, m21, m22) = np.moveaxis(R, (-2, -1), (0, 1))
    K = np.stack([np.stack([m00 - m11 - m22, m01 + m10, m02 + m20, m21 - m12], -1),
                  np.stack([m01 + m10, m11 - m00 - m22, m12 + m21, m02 - m20], -1),
                  np.stack([m02 + m20, m12 + m21, m22 - m00 - m11, m10 - m01], -1),
                  np.stack([m21 - m12, m02 - m20, m10 - m01, m00 + m11 + m22], -1)], -2) / 3.0
    q = np.linalg.eigh(K)[1][..., -1]  # [x, y, z, w]: eigh's eigenvalues ascend
    sign = np.sign(np.sum(q[1:] * q[:-1], axis=1))
    sign[sign == 0] = 1.0
    q[1:] *= np.cumprod(sign)[:, None]
    return q


def animation_command(times: np.ndarray, poses: dict[str, np.ndarray], play: bool = True) -> dict:
    """meshcat's set_animation of the nodes' poses (k, 4, 4) at `times` [s] (from 0)."""
    times = _float32(times)
    animations = []
    for node, T in poses.items():
        tracks = [{"name": ".position", "type": "vector3", "times": times, "values": _float32(T[:, :3, 3])},
                  {"name": ".quaternion", "type": "quaternion", "times": times,
                   "values": _float32(_quaternions(T[:, :3, :3]))}]
        animations.append({"path": f"{ROOT}/{node}", "clip": {"fps": 1.0, "name": "default", "tracks": tracks}})
    return {"type": "set_animation", "animations": animations, "path": "",
            "options": {"play": play, "repetitions": 1}}


def view_of(points: np.ndarray, extra: dict) -> dict:
    """The camera: looking at the middle of everything drawn (points (k, 3)) from the front
    right and above, far enough for all of it to fit the viewer's 75-degree field."""
    lo, hi = points.min(axis=0), points.max(axis=0)
    target = (lo + hi) / 2
    radius = max(float(np.linalg.norm(hi - lo)) / 2, 0.5)
    direction = np.array([1.0, -1.3, 0.9]) / np.linalg.norm([1.0, -1.3, 0.9])
    distance = 1.15 * radius / np.sin(np.radians(75) / 2)
    return dict(extra, eye=(target + distance * direction).tolist(), target=target.tolist(),
                far=float(max(100.0, 4 * distance)))


def write(path: str | os.PathLike, commands: list[dict], view: dict, title: str) -> Path:
    """The page: meshcat's viewer, the commands, the page's script; returns its path."""
    path = Path(path)
    packed = json.dumps([_pack(c) for c in commands])
    script = f"const COMMANDS = {packed};\n" + _SCRIPT % {"view": json.dumps(view)}
    text = ("<!DOCTYPE html>\n<html>\n<head>\n<meta charset=\"utf-8\">\n"
            f"<title>{html.escape(title)}</title>\n"
            "<style>body { margin: 0; overflow: hidden; } #meshcat-pane { width: 100vw; height: 100vh; }\n"
            "#mobman-caption { position: absolute; left: 10px; bottom: 10px; font: 14px sans-serif; color: white; "
            "text-shadow: 0 0 3px black; }</style>\n</head>\n<body>\n"
            "<div id=\"meshcat-pane\"></div>\n<div id=\"mobman-caption\"></div>\n"
            f"<script>\n{viewer_bundle()}\n</script>\n<script>\n{script}</script>\n</body>\n</html>\n")
    path.write_text(text, encoding="utf-8")
    return path
