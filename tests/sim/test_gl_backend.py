"""Choosing the GL backend, and the one message users get when none works."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

from sgolam_cli.errors import SgolamError
from sgolam_cli.sim import gl_backend
from sgolam_cli.sim.gl_backend import GLBackendError, configure, failure_message, missing_libraries


def clean_env(**extra: str) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items()
           if k not in ("MUJOCO_GL", "PYOPENGL_PLATFORM", gl_backend.CHOSEN_VAR)}
    env.update(extra)
    return env


def test_this_machine_gets_egl_and_workers_inherit_it():
    env = clean_env()
    assert configure(env) == "egl"
    assert (env["MUJOCO_GL"], env["PYOPENGL_PLATFORM"], env[gl_backend.CHOSEN_VAR]) == ("egl",) * 3
    assert configure(env, order=()) == "egl"  # cached: no second probe


def test_a_user_choice_is_kept():
    env = clean_env(MUJOCO_GL="osmesa")
    assert configure(env) == "osmesa"
    assert env["PYOPENGL_PLATFORM"] == "osmesa"


def test_a_broken_user_choice_names_the_way_out():
    with pytest.raises(GLBackendError, match=r"MUJOCO_GL=bogus failed \(.*invalid value.*unset MUJOCO_GL"):
        configure(clean_env(MUJOCO_GL="bogus"))


def test_broken_egl_names_its_packages():
    env = clean_env(__EGL_VENDOR_LIBRARY_FILENAMES="/nonexistent/egl_vendor.json")  # no EGL driver
    with pytest.raises(GLBackendError) as info:
        configure(env, order=("egl",))
    message = str(info.value)
    assert "EGL failed (" in message and "EGL" in message.split("failed (")[1]
    assert "apt-get install libegl1 libgl1-mesa-dri libopengl0" in message
    assert isinstance(info.value, SgolamError)
    assert "MUJOCO_GL" not in env  # nothing chosen


def test_missing_libraries_are_named_with_their_package():
    def load(soname):
        if soname.startswith("libOSMesa"):
            raise OSError(f"{soname}: cannot open shared object file")

    assert missing_libraries(gl_backend.OSMESA, load) == [("libOSMesa.so.8 or libOSMesa.so.6",
                                                           "libosmesa6")]
    assert missing_libraries(gl_backend.EGL, load) == []
    message = failure_message([("egl", "Cannot initialize a EGL device display."),
                               ("osmesa", "'NoneType' object has no attribute 'glGetError'")],
                              load=load)
    assert message == (
        "cannot render offscreen with OpenGL: EGL failed (Cannot initialize a EGL device display), "
        "fix: apt-get install libegl1 libgl1-mesa-dri libopengl0; OSMesa failed ('NoneType' object "
        "has no attribute 'glGetError'; cannot load libOSMesa.so.8 or libOSMesa.so.6), "
        "fix: apt-get install libosmesa6")


def test_a_fresh_process_can_render_after_configure():
    script = ("from sgolam_cli.sim import gl_backend; name = gl_backend.configure(); "
              "import mujoco; ctx = mujoco.GLContext(4, 4); ctx.make_current(); ctx.free(); "
              "print(name)")
    done = subprocess.run([sys.executable, "-c", script], env=clean_env(), capture_output=True,
                          text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "egl"


# PyOpenGL's platform registries as its releases declare them (OpenGL/__init__.py): 3.1 has a
# class per platform, 4.0 one Linux class for GLX and EGL alike.
REGISTRY_3_1 = {"linux": "OpenGL.platform.glx.GLXPlatform", "glx": "OpenGL.platform.glx.GLXPlatform",
                "osmesa": "OpenGL.platform.osmesa.OSMesaPlatform", "egl": "OpenGL.platform.egl.EGLPlatform",
                "wayland": "OpenGL.platform.egl.EGLPlatform"}
REGISTRY_4_0 = {"linux": "OpenGL.platform.linux.LinuxPlatform", "glx": "OpenGL.platform.linux.LinuxPlatform",
                "osmesa": "OpenGL.platform.osmesa.OSMesaPlatform", "egl": "OpenGL.platform.linux.LinuxPlatform",
                "wayland": "OpenGL.platform.linux.LinuxPlatform"}


def conflict(registry: dict[str, str], chosen: str, loaded: str | None) -> str:
    plugins = [gl_backend.PlatformPlugin(n, path) for n, path in registry.items()]
    entry = None if loaded is None else gl_backend.PlatformPlugin(loaded, registry[loaded])
    return gl_backend.platform_conflict(chosen, entry, plugins)


@pytest.mark.parametrize("registry", [REGISTRY_3_1, REGISTRY_4_0], ids=["pyopengl-3.1", "pyopengl-4.0"])
def test_nothing_loaded_or_the_same_platform_is_no_conflict(registry):
    assert conflict(registry, "egl", None) == ""
    assert conflict(registry, "egl", "egl") == ""
    assert conflict(registry, "osmesa", "osmesa") == ""


@pytest.mark.parametrize("registry", [REGISTRY_3_1, REGISTRY_4_0], ids=["pyopengl-3.1", "pyopengl-4.0"])
def test_osmesa_against_egl_conflicts_under_both_namings(registry):
    assert conflict(registry, "egl", "osmesa") == "osmesa"
    assert conflict(registry, "osmesa", "linux") == "linux"


def test_glx_loaded_conflicts_with_egl_only_where_it_is_another_class():
    assert conflict(REGISTRY_3_1, "egl", "linux") == "linux"
    assert conflict(REGISTRY_3_1, "egl", "wayland") == ""  # 3.1 serves wayland with its EGL class
    assert conflict(REGISTRY_4_0, "egl", "linux") == ""  # the false conflict PyOpenGL 4 once met


def test_the_installed_pyopengl_reports_the_platform_it_loaded():
    code = ("import os; os.environ['PYOPENGL_PLATFORM'] = 'egl'\n"
            "from sgolam_cli.sim import gl_backend\n"
            "assert gl_backend.loaded_platform_plugin() is None\n"
            "import OpenGL.GL\n"
            "p = gl_backend.loaded_platform_plugin()\n"
            "print(p.name, gl_backend.platform_conflict('egl', p, gl_backend.platform_plugins()) or '-')\n")
    done = subprocess.run([sys.executable, "-c", code], env=clean_env(), capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr[-2000:]
    assert done.stdout.split() == ["egl", "-"]


def test_mujoco_3_beside_mujoco_core_4_is_named_with_its_repair():
    from sgolam_cli.sim.mujoco_install import mixed_install

    versions = {"mujoco": "3.17.0", "mujoco-core": "4.2.0"}
    problem = mixed_install(versions.get)
    assert "mujoco 3.17.0 and mujoco-core 4.2.0" in problem and "pip uninstall -y mujoco mujoco-core" in problem
    assert mixed_install({"mujoco": "4.2.0", "mujoco-core": "4.2.0"}.get) == ""  # the 4.x metapackage on its core
    assert mixed_install({"mujoco-core": "4.2.0"}.get) == "" and mixed_install({"mujoco": "3.17.0"}.get) == ""
