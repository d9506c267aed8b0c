"""Choosing the OpenGL backend for offscreen MuJoCo rendering, whatever was imported first.

:func:`configure` keeps a ``MUJOCO_GL`` the user set; otherwise it tries EGL (Mesa's headless
device platform), then OSMesa, each in a short subprocess that creates a context and renders one
frame, so a broken backend cannot leave this process half-initialised. The answer is stored in
the environment (``MUJOCO_GL``, ``PYOPENGL_PLATFORM`` and ``SGOLAM_GL_BACKEND``), so spawned
worker processes inherit it without probing again. The CLI calls it first; a renderer calls it
itself when nobody did (a training script, a notebook).

MuJoCo binds ``mujoco.GLContext`` once, when it is first imported, from the ``MUJOCO_GL`` of that
moment: a user who imported mujoco before anything chose a backend has the GLFW one, which needs
a display. So :func:`context_class` takes the chosen backend's own class (``mujoco.egl`` or
``mujoco.osmesa``), which works whenever PyOpenGL was not yet loaded for another platform.
PyOpenGL fixes its platform (``PYOPENGL_PLATFORM``) when ``OpenGL`` is first imported; only
then is the choice out of our hands, and the error says what to do. Which platform it took is
read from its plugin registry (the entry marked ``loaded``), and it conflicts only where that
entry loads another class than the chosen backend's entry would: PyOpenGL 3.1 has one class
per platform (``egl``, ``glx``...), PyOpenGL 4 serves ``linux``, ``glx`` and ``egl`` with one
class that finds the current context's API at run time.

With EGL on a machine of several GPUs, :func:`place_worker` puts worker i on GPU i mod GPUs
(``MUJOCO_EGL_DEVICE_ID``, unless the user set it) before its first context; Mesa's software
device (llvmpipe) is no GPU, so a machine without one is left exactly as it was. When the
workers fill the cores, it also draws each worker's frames on that worker's own thread
(``LP_NUM_THREADS=0``, unless the user set it): llvmpipe's default, one rasterizer thread per
core in every worker, could then only compete with the other workers (measured: 2 workers on 2
cores, 8 % less wall time, the same pixels).
"""

from __future__ import annotations

import ctypes
import os
import subprocess
import sys
from collections.abc import Mapping, MutableMapping, Sequence
from dataclasses import dataclass

from sgolam_cli.errors import SgolamError
from sgolam_cli.sim.mujoco_install import check_mujoco_install

CHOSEN_VAR = "SGOLAM_GL_BACKEND"  # set once a backend was probed and works
DEVICE_VAR = "MUJOCO_EGL_DEVICE_ID"  # mujoco.egl's choice of EGL device (GPUs first, in CUDA order)
THREADS_VAR = "LP_NUM_THREADS"  # Mesa llvmpipe's rasterizer threads (default: one per core); GPUs ignore it
EGL_EXTENSIONS = 0x3055
SOFTWARE_DEVICE = b"EGL_MESA_device_software"  # the extension of Mesa's llvmpipe device
PROBE_TIMEOUT_S = 60.0


class GLBackendError(SgolamError):
    """No OpenGL backend can render offscreen: names the packages to install and the errors seen."""


@dataclass(frozen=True)
class Backend:
    """A MUJOCO_GL value with the shared libraries it loads and the Debian packages that hold them.

    libraries: ((alternative sonames...), Debian package) pairs; one soname of each must load.
    """

    name: str
    libraries: tuple[tuple[tuple[str, ...], str], ...]

    @property
    def packages(self) -> tuple[str, ...]:
        return tuple(dict.fromkeys(pkg for _, pkg in self.libraries))


EGL = Backend("egl", (
    (("libEGL.so.1",), "libegl1"),
    (("libEGL_mesa.so.0",), "libgl1-mesa-dri"),  # the vendor library; the driver rides along
    (("libOpenGL.so.0", "libGL.so.1"), "libopengl0"),
))
OSMESA = Backend("osmesa", ((("libOSMesa.so.8", "libOSMesa.so.6"), "libosmesa6"),))
BACKENDS = {b.name: b for b in (EGL, OSMESA)}
DEFAULT_ORDER = ("egl", "osmesa")

# Creates a context and renders one frame of a one-box model: the failures seen on machines
# without the libraries happen at import, at context creation or at the first GL call.
_PROBE_SCRIPT = """
import mujoco
m = mujoco.MjModel.from_xml_string(
    '<mujoco><visual><global offwidth="8" offheight="8"/></visual>'
    '<worldbody><geom type="box" size="1 1 1"/></worldbody></mujoco>')
d = mujoco.MjData(m)
ctx = mujoco.GLContext(8, 8)
ctx.make_current()
con = mujoco.MjrContext(m, mujoco.mjtFontScale.mjFONTSCALE_150)
mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN, con)
scn = mujoco.MjvScene(m, maxgeom=10)
cam = mujoco.MjvCamera()
mujoco.mjv_defaultFreeCamera(m, cam)
mujoco.mjv_updateScene(m, d, mujoco.MjvOption(), None, cam, mujoco.mjtCatBit.mjCAT_ALL, scn)
rect = mujoco.MjrRect(0, 0, 8, 8)
mujoco.mjr_render(rect, scn, con)
con.free()
ctx.free()
print("sgolam-gl-ok")
"""


def missing_libraries(backend: Backend, load=ctypes.CDLL) -> list[tuple[str, str]]:
    """The (soname, package) pairs of a backend whose library cannot be loaded.

    Args:
        backend: the backend to check.
        load: loads a shared library by soname, raising OSError when it cannot (ctypes.CDLL).
    """
    missing = []
    for sonames, package in backend.libraries:
        for soname in sonames:
            try:
                load(soname)
                break
            except OSError:
                continue
        else:
            missing.append((" or ".join(sonames), package))
    return missing


def probe(backend: str, env: Mapping[str, str] | None = None,
          timeout_s: float = PROBE_TIMEOUT_S) -> str | None:
    """Tries one MUJOCO_GL value in a subprocess; returns None if it renders, else the error seen.

    Args:
        backend: a MUJOCO_GL value (egl, osmesa, glfw...).
        env: the environment for the subprocess (default: this one); MUJOCO_GL and
            PYOPENGL_PLATFORM are set from backend.
        timeout_s: how long the probe may take [s].
    """
    child_env = dict(os.environ if env is None else env)
    child_env["MUJOCO_GL"] = backend
    if backend in BACKENDS:
        child_env["PYOPENGL_PLATFORM"] = backend
    else:
        child_env.pop("PYOPENGL_PLATFORM", None)
    try:
        done = subprocess.run([sys.executable, "-c", _PROBE_SCRIPT], env=child_env,
                              capture_output=True, text=True, timeout=timeout_s)
    except subprocess.TimeoutExpired:
        return f"the probe did not finish within {timeout_s:.0f} s"
    if done.returncode == 0 and "sgolam-gl-ok" in done.stdout:
        return None
    return _last_error_line(done.stderr) or f"the probe exited with status {done.returncode}"


def configure(environ: MutableMapping[str, str] | None = None,
              order: Sequence[str] = DEFAULT_ORDER) -> str:
    """Chooses the GL backend, sets MUJOCO_GL and PYOPENGL_PLATFORM, and returns its name.

    Call it before anything imports mujoco (or OpenGL). A MUJOCO_GL the user set is kept, and
    checked; otherwise the backends in ``order`` are probed and the first that renders is used.

    Args:
        environ: the environment to read and update (default: os.environ).
        order: MUJOCO_GL values to try, in order, when the user set none.

    Raises:
        GLBackendError: if no backend works; the message names the packages to install.
        MujocoInstallError: the environment mixes MuJoCo 3 and 4 packages (``mujoco_install``).
    """
    env = os.environ if environ is None else environ
    user_choice = env.get("MUJOCO_GL", "").strip().lower()
    if user_choice and env.get(CHOSEN_VAR) == user_choice:
        return user_choice  # probed already, by this process or the parent
    check_mujoco_install()  # a broken MuJoCo would fail every probe, read as a broken OpenGL
    candidates = [user_choice] if user_choice else list(order)
    failures = []
    for name in candidates:
        error = probe(name, env)
        if error is None:
            env["MUJOCO_GL"] = name
            if name in BACKENDS:  # mujoco's egl/osmesa modules refuse any other value
                env["PYOPENGL_PLATFORM"] = name
            env[CHOSEN_VAR] = name
            return name
        failures.append((name, error))
    raise GLBackendError(failure_message(failures, user_set=bool(user_choice)))


def context_class(environ: MutableMapping[str, str] | None = None) -> type:
    """The GLContext class of the chosen backend (:func:`configure` runs first if nobody chose).

    Raises:
        GLBackendError: no backend works, or PyOpenGL was loaded for another platform before
            sgolam could choose; the message says what to do.
    """
    env = os.environ if environ is None else environ
    name = env.get(CHOSEN_VAR) or configure(environ)
    if name in BACKENDS:
        conflict = platform_conflict(name, loaded_platform_plugin(), platform_plugins())
        if conflict:
            raise GLBackendError(_platform_conflict(name, conflict))
    try:
        if name == "egl":
            from mujoco.egl import GLContext
        elif name == "osmesa":
            from mujoco.osmesa import GLContext
        else:  # a MUJOCO_GL of the user's own (glfw with a display): mujoco's own choice
            from mujoco import GLContext
    except ImportError as e:  # mujoco's check of PYOPENGL_PLATFORM
        raise GLBackendError(f"{_platform_conflict(name, env.get('PYOPENGL_PLATFORM', ''))} ({e})") from None
    return GLContext


def worker_device(worker: int, gpus: int, environ: Mapping[str, str]) -> str | None:
    """The MUJOCO_EGL_DEVICE_ID for a worker: worker mod gpus when EGL renders and there are
    several GPUs, else None (one GPU or none, another backend, or the user's own choice)."""
    if environ.get("MUJOCO_GL") != "egl" or DEVICE_VAR in environ or gpus < 2:
        return None
    return str(worker % gpus)


def software_threads(workers: int, cores: int, environ: Mapping[str, str]) -> str | None:
    """The LP_NUM_THREADS for a worker: "0" (no rasterizer threads) when the workers fill the
    cores, else None (Mesa's default, or the user's own setting)."""
    if THREADS_VAR in environ or workers < cores:
        return None
    return "0"


def place_worker(worker: int, workers: int | None = None, environ: MutableMapping[str, str] | None = None) -> None:
    """Puts a worker process on its GPU (:func:`worker_device`) and, given the number of local
    workers, sizes llvmpipe's threads (:func:`software_threads`); call it after
    :func:`configure`, before the process's first GL context."""
    env = os.environ if environ is None else environ
    threads = None if workers is None else software_threads(workers, os.cpu_count() or 1, env)
    if threads is not None:
        env[THREADS_VAR] = threads
    if env.get("MUJOCO_GL") == "egl" and DEVICE_VAR not in env:
        device = worker_device(worker, egl_gpu_count(), env)
        if device is not None:
            env[DEVICE_VAR] = device


def egl_gpu_count() -> int:
    """The EGL devices that are not Mesa's software renderer (0 when they cannot be listed)."""
    try:
        from mujoco.egl import egl_ext as EGL

        devices = EGL.eglQueryDevicesEXT()
        address = EGL.eglGetProcAddress("eglQueryDeviceStringEXT")
    except Exception:  # no EGL, or no device enumeration: nothing to place on
        return 0
    if not address:
        return 0
    query = ctypes.CFUNCTYPE(ctypes.c_char_p, EGL.EGLDeviceEXT, EGL.EGLint)(address)
    return sum(SOFTWARE_DEVICE not in (query(d, EGL_EXTENSIONS) or b"") for d in devices)


@dataclass(frozen=True)
class PlatformPlugin:
    """One entry of PyOpenGL's platform registry: a platform name and the class it loads."""

    name: str
    import_path: str


def platform_plugins() -> tuple[PlatformPlugin, ...]:
    """PyOpenGL's platform registry (empty while OpenGL is not imported: nothing to conflict with)."""
    return tuple(PlatformPlugin(p.name, p.import_path) for p in _registry())


def loaded_platform_plugin() -> PlatformPlugin | None:
    """The registry entry PyOpenGL loaded its platform from, or None while it loaded none."""
    loaded = [p for p in _registry() if getattr(p, "loaded", False)]
    return PlatformPlugin(loaded[0].name, loaded[0].import_path) if loaded else None


def _registry() -> list:
    plugins = sys.modules.get("OpenGL.plugins")
    registry = getattr(plugins, "PlatformPlugin", None)
    return registry.all() if registry is not None else []


def platform_conflict(name: str, loaded: PlatformPlugin | None,
                      registry: Sequence[PlatformPlugin]) -> str:
    """The platform PyOpenGL loaded when it is not the one backend ``name`` needs, else ''.

    The same class under another name is no conflict (PyOpenGL 4 loads its one Linux class
    for ``linux``, ``glx`` and ``egl``); a name the registry lacks is taken at its word.
    """
    if loaded is None or loaded.name == name:
        return ""
    wanted = next((p.import_path for p in registry if p.name == name), None)
    return "" if wanted == loaded.import_path else loaded.name


def _platform_conflict(name: str, platform: str) -> str:
    return (f"PyOpenGL was loaded for the {platform!r} platform before sgolam chose {name!r} to render "
            f"offscreen: start Python with MUJOCO_GL={name} PYOPENGL_PLATFORM={name} set in the "
            "environment, or import sgolam_cli (or make the env) before anything imports OpenGL")


def failure_message(failures: Sequence[tuple[str, str]], user_set: bool = False,
                    load=ctypes.CDLL) -> str:
    """One line for failed backends: each one's error and the apt-get line that fixes it."""
    parts = []
    for name, error in failures:
        error = error.rstrip(". ")
        backend = BACKENDS.get(name)
        if backend is None:
            parts.append(f"MUJOCO_GL={name} failed ({error})")
            continue
        missing = missing_libraries(backend, load)
        packages = [pkg for _, pkg in missing] or list(backend.packages)
        if missing:
            error += f"; cannot load {', '.join(so for so, _ in missing)}"
        label = {"egl": "EGL", "osmesa": "OSMesa"}[name]
        parts.append(f"{label} failed ({error}), fix: apt-get install "
                     + " ".join(dict.fromkeys(packages)))
    message = "cannot render offscreen with OpenGL: " + "; ".join(parts)
    if user_set:
        message += "; or unset MUJOCO_GL to let sgolam choose between egl and osmesa"
    return message


def _last_error_line(stderr: str) -> str:
    """The exception line of a traceback (or the last non-empty line)."""
    lines = [ln.strip() for ln in stderr.strip().splitlines() if ln.strip()]
    for line in reversed(lines):
        if ":" in line and not line.startswith(("File ", "^", "~")):
            return line
    return lines[-1] if lines else ""
