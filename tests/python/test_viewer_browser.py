"""The replay page in a real browser: headless Chromium (Debian's chromium) driven by Selenium
through Debian's chromium-driver, with the network switched off. The page loads with no console
error and requests nothing but itself; the scene holds the robot's objects; play advances the
time and pause holds it; the time slider changes the rendered frame; the flange drawn at t is
the log's FK at t, as the scene's transform and as the marker's pixels on a screenshot.

make test installs both (Makefile DEB_PACKAGES); where Chromium cannot start, these tests fail
saying why, rather than pass untested."""
import io
import json
import shutil
import time

import numpy as np
import pytest

import mobman
from mobman import viewer
from mobman.viewer import scene

from selenium import webdriver
from selenium.webdriver.chrome.service import Service

WIDTH, HEIGHT = 800, 600
CHROMIUM_FLAGS = ["--headless=new", "--no-sandbox", "--disable-dev-shm-usage", f"--window-size={WIDTH},{HEIGHT}",
                  # WebGL without a GPU: ANGLE on SwiftShader, Chromium's software renderer
                  "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--force-device-scale-factor=1"]


@pytest.fixture(scope="module")
def browser():
    found = {name: shutil.which(name) for name in ("chromium", "chromedriver")}
    missing = [name for name, path in found.items() if path is None]
    if missing:
        pytest.fail(f"{' and '.join(missing)} not found: the browser tests need Debian's chromium and "
                    "chromium-driver (make system-deps installs them)", pytrace=False)
    options = webdriver.ChromeOptions()
    options.binary_location = found["chromium"]
    for flag in CHROMIUM_FLAGS:
        options.add_argument(flag)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL", "performance": "ALL"})
    try:
        driver = webdriver.Chrome(service=Service(found["chromedriver"]), options=options)
    except Exception as e:  # selenium's SessionNotCreatedException, WebDriverException, OSError
        pytest.fail(f"headless Chromium did not start: {type(e).__name__}: {str(e).splitlines()[0]}", pytrace=False)
    driver.execute_cdp_cmd("Network.enable", {})
    driver.execute_cdp_cmd("Network.emulateNetworkConditions",
                           {"offline": True, "latency": 0, "downloadThroughput": 0, "uploadThroughput": 0})
    yield driver
    driver.quit()


def _mm_log(mm, duration=4.0):
    t = np.arange(0.0, duration + 5e-4, 1e-3)
    q_a = np.array([0.0, 0.6, 0.0, 1.0, 0.0, 0.8, 0.0]) + 0.5 * np.sin(np.outer(t, np.linspace(0.5, 1.5, 7)))
    Q = np.column_stack([0.3 * t, 0.2 * np.sin(t), 0.25 * t, q_a])
    ee = mm.fk(Q)[:, :3, 3]
    return {"t": t, "q": Q, "ee_position": ee, "desired_position": ee + 0.02}


@pytest.fixture(scope="module")
def pages(tmp_path_factory):
    folder = tmp_path_factory.mktemp("pages")
    mm, arm, base = mobman.MobileManipulator.lwa3_rmp400(), mobman.Arm.lwa3(), mobman.SkidSteer.rmp400()
    log = _mm_log(mm)
    t = log["t"]
    base_log = {"t": t, "pose": log["q"][:, :3], "reference_pose": log["q"][:, :3] + 0.05,
                "wheel_speed": np.column_stack([np.full_like(t, 2.0), np.full_like(t, 3.0)])}
    arm_log = {"t": t, "q": log["q"][:, 3:], "ee_position": arm.fk(log["q"][:, 3:])[:, :3, 3]}
    return {"mobile_manipulator": (mm, log, viewer.replay(mm, log, folder / "mm.html", title="mm")),
            "arm": (arm, arm_log, viewer.replay(arm, arm_log, folder / "arm.html")),
            "base": (base, base_log, viewer.replay(base, base_log, folder / "base.html"))}


def _open(driver, page):
    """The page shown, paused, its controls closed (loaded only when another page is shown: a load
    takes a second or two of software WebGL)."""
    if driver.current_url != page.resolve().as_uri():
        driver.get_log("browser"), driver.get_log("performance")  # what came before this page
        driver.get(page.resolve().as_uri())
    driver.execute_script("window.mobman.pause(); window.mobman.viewer.gui.close();")


def _requests(driver) -> list[str]:
    out = []
    for entry in driver.get_log("performance"):
        message = json.loads(entry["message"])["message"]
        if message["method"] == "Network.requestWillBeSent":
            out.append(message["params"]["request"]["url"])
    return out


def _loads_cleanly(driver, page):
    _open(driver, page)
    time.sleep(0.3)  # a few frames drawn
    errors = [e for e in driver.get_log("browser") if e["level"] == "SEVERE"]
    assert errors == []
    requested = _requests(driver)
    assert requested[0] == page.resolve().as_uri()
    # Everything else is inside the page (the GUI's two icons are data: URLs of its stylesheet).
    assert all(url.startswith("data:") for url in requested[1:]), requested
    assert driver.execute_script("return window.mobman.viewer.renderer.getContext() !== null")


def _has(driver, path: str) -> bool:
    return driver.execute_script("return window.mobman.has(arguments[0])", path)


# The tests go page by page (each page loads once): the arm, the base, the mobile manipulator.
def test_arm_page_loads_offline_with_no_error_and_no_request(browser, pages):
    _loads_cleanly(browser, pages["arm"][2])


def test_arm_scene_has_the_links_and_no_base(browser, pages):
    _open(browser, pages["arm"][2])
    assert all(_has(browser, f"mobman/robot/arm/link_{i}/shape_0") for i in range(8))
    assert _has(browser, "mobman/paths/end_effector")
    assert "chassis" not in browser.execute_script("return window.mobman.paths()")


def test_base_page_loads_offline_with_no_error_and_no_request(browser, pages):
    _loads_cleanly(browser, pages["base"][2])


def test_play_advances_and_pause_holds(browser, pages):
    _open(browser, pages["base"][2])
    m = "window.mobman."
    browser.execute_script(m + "seek(0.0)")
    assert browser.execute_script(f"return {m}frame()") == 0
    browser.execute_script(m + "play()")
    time.sleep(0.6)
    browser.execute_script(m + "pause()")
    frame = browser.execute_script(f"return {m}frame()")
    assert frame >= 5 and not browser.execute_script(f"return {m}playing()")
    time.sleep(0.3)
    assert browser.execute_script(f"return {m}frame()") == frame


def test_mobile_manipulator_page_loads_offline_with_no_error_and_no_request(browser, pages):
    _loads_cleanly(browser, pages["mobile_manipulator"][2])


def test_mobile_manipulator_scene_has_the_robot_and_the_paths(browser, pages):
    _open(browser, pages["mobile_manipulator"][2])
    expected = (["mobman/ground", "mobman/world_frame", "mobman/robot/base/chassis/shape_0",
                 "mobman/paths/end_effector", "mobman/paths/end_effector_desired", "mobman/paths/base"]
                + [f"mobman/robot/base/wheel_{k}/shape_0" for k in range(1, 5)]
                + [f"mobman/robot/arm/link_{i}/shape_0" for i in range(8)])
    assert [p for p in expected if not _has(browser, p)] == []


def _screenshot(driver) -> np.ndarray:
    from PIL import Image

    time.sleep(0.15)  # the render reaches the screen
    return np.asarray(Image.open(io.BytesIO(driver.get_screenshot_as_png())).convert("RGB")).astype(int)


def test_time_slider_changes_the_rendered_frame(browser, pages):
    _open(browser, pages["mobile_manipulator"][2])
    shots = []
    for t in (0.5, 3.0, 0.5):
        browser.execute_script(f"window.mobman.seek({t})")
        assert browser.execute_script("return window.mobman.time()") == pytest.approx(t, abs=1e-6)
        shots.append(_screenshot(browser))
    changed = np.mean(np.any(shots[0] != shots[1], axis=2))
    assert changed > 0.002  # the robot moved: part of the picture changed
    assert np.mean(np.any(shots[0] != shots[2], axis=2)) < changed / 10  # and the same time draws the same


def _viewport(driver) -> tuple[int, int]:
    return tuple(driver.execute_script("const c = window.mobman.viewer.renderer.domElement; "
                                       "return [c.clientWidth, c.clientHeight];"))


def _projected(driver, p_world: np.ndarray) -> np.ndarray:
    """Pixel (x, y) of a world point through the page's camera."""
    m = driver.execute_script("""
        const v = window.mobman.viewer; v.camera.updateMatrixWorld(true); v.scene.updateMatrixWorld(true);
        return [v.scene.matrixWorld.toArray(), v.camera.matrixWorldInverse.toArray(),
                v.camera.projectionMatrix.toArray(), v.renderer.domElement.clientWidth,
                v.renderer.domElement.clientHeight];""")
    scene_m, view, projection = (np.array(a).reshape(4, 4).T for a in m[:3])
    clip = projection @ view @ scene_m @ np.append(p_world, 1.0)
    ndc = clip[:3] / clip[3]
    return np.array([(ndc[0] + 1) / 2 * m[3], (1 - ndc[1]) / 2 * m[4]])


@pytest.mark.parametrize("t", [0.0, 1.5, 2.9])
def test_flange_drawn_at_t_is_the_fk_of_the_log_at_t(browser, pages, t):
    mm, log, page = pages["mobile_manipulator"]
    _open(browser, page)
    browser.execute_script(f"window.mobman.seek({t})")
    k = int(np.argmin(np.abs(log["t"] - t)))  # t is a displayed frame (1/30 s apart): a logged sample
    T = mm.fk(log["q"][k])
    drawn = np.array(browser.execute_script("return window.mobman.pose('robot/arm/link_7')")).reshape(4, 4).T
    np.testing.assert_allclose(drawn[:3, 3], T[:3, 3], atol=2e-5)  # float32 tracks
    np.testing.assert_allclose(drawn[:3, :3], T[:3, :3], atol=2e-5)
    # The marker (a colour nothing else has) on a close-up, where the camera projects the FK.
    browser.execute_script("window.mobman.look(arguments[0], arguments[1])",
                           (T[:3, 3] + [0.6, -0.6, 0.5]).tolist(), (T[:3, 3] + [0.1, 0.0, 0.1]).tolist())
    image = _screenshot(browser)
    colour = np.array([(scene.EE_MARKER >> s) & 0xFF for s in (16, 8, 0)])
    rows, cols = np.nonzero(np.all(np.abs(image - colour) < 60, axis=2))
    assert len(rows) >= 4, "the end-effector marker is not on the screenshot"
    centre = np.array([cols.mean(), rows.mean()])
    expected = _projected(browser, T[:3, 3])
    # The visible part's centroid: the arm hides a little of the marker (about 9 px in radius).
    assert np.linalg.norm(centre - expected) < 6.0, (centre, expected)
    assert np.linalg.norm(expected - [WIDTH / 2, _viewport(browser)[1] / 2]) > 20  # not the centre itself

