"""Scratch builds for the benchmark's controls and experiments.

Everything is built outside the repository (SCRATCH, under the system temp
directory); the repository's sources and build directories are only read.

- build_plugin(): libliggghts_sinter.so with other compiler flags, or from a
  patched copy of plugin/ (bench/patches/*.patch), to measure a suggestion
  without editing plugin/.
- build_hertz_rebuilt(): LIGGGHTS' built-in hertz/history pair style compiled
  with exactly the plugin's compiler flags (bench/hertz_rebuilt.cpp), which
  replaces the library's entry when loaded.
"""

import os
import re
import shutil
import subprocess
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
SCRATCH = os.path.join(tempfile.gettempdir(), "sinter-bench-builds")

FLAG_VARIANTS = {
    "O2": "-O2 -DNDEBUG",
    "O3": "-O3 -DNDEBUG",
    "O3g": "-O3 -DNDEBUG -g",
    "O3native": "-O3 -DNDEBUG -march=native",
    "O2nomatherrno": "-O2 -DNDEBUG -fno-math-errno",
    "O3nomatherrno": "-O3 -DNDEBUG -fno-math-errno",
}


def _run(cmd, what, cwd=None):
    r = subprocess.run(cmd, capture_output=True, text=True, cwd=cwd)
    if r.returncode != 0:
        raise RuntimeError("%s failed:\n%s" % (what, (r.stdout + r.stderr)[-3000:]))
    return r


def build_plugin(name, flags, patch=None):
    """libliggghts_sinter.so built with CMAKE_CXX_FLAGS_RELEASE=flags into
    SCRATCH/name; with a patch, from a patched copy of the sources."""
    bdir = os.path.join(SCRATCH, name)
    src = ROOT
    if patch:
        src = os.path.join(SCRATCH, name + "-src")
        if os.path.exists(src):
            shutil.rmtree(src)
        os.makedirs(src)
        for item in ("CMakeLists.txt", "cmake", "plugin"):
            p = os.path.join(ROOT, item)
            (shutil.copytree if os.path.isdir(p) else shutil.copy)(p, os.path.join(src, item))
        _run(["patch", "-p1", "-i", os.path.abspath(patch)], "patch " + patch, cwd=src)
    _run(["cmake", "-S", src, "-B", bdir, "-DCMAKE_BUILD_TYPE=Release",
          "-DCMAKE_CXX_FLAGS_RELEASE=" + flags, "-DSINTER_BUILD_TESTS=OFF"], "configure " + name)
    _run(["cmake", "--build", bdir, "-j2", "--target", "liggghts_sinter"], "build " + name)
    return os.path.join(bdir, "lib", "libliggghts_sinter.so")


def _plugin_compile_flags(build_dir):
    """The compiler flags, defines and include paths CMake used for the plugin."""
    fm = os.path.join(build_dir, "plugin", "CMakeFiles", "liggghts_sinter.dir", "flags.make")
    vals = {}
    with open(fm) as f:
        for line in f:
            m = re.match(r"(CXX_FLAGS|CXX_DEFINES|CXX_INCLUDES) = (.*)", line)
            if m:
                vals[m.group(1)] = m.group(2).split()
    defines = [d for d in vals.get("CXX_DEFINES", []) if not d.startswith("-Dliggghts_sinter")]
    return vals.get("CXX_FLAGS", []), defines, vals.get("CXX_INCLUDES", [])


def build_hertz_rebuilt(build_dir, name="hertz-rebuilt", flags=None):
    """bench/hertz_rebuilt.cpp compiled like the plugin in build_dir (or with
    `flags` instead of the plugin's optimisation flags). Cached."""
    cxxflags, defines, includes = _plugin_compile_flags(build_dir)
    if flags is not None:
        cxxflags = [f for f in cxxflags if not re.match(r"-O\d|-g$|-DNDEBUG|-march", f)]
        cxxflags = flags.split() + cxxflags
    out_dir = os.path.join(SCRATCH, name)
    os.makedirs(out_dir, exist_ok=True)
    lib = os.path.join(out_dir, "libhertz_rebuilt.so")
    src = os.path.join(HERE, "hertz_rebuilt.cpp")
    stamp = os.path.join(out_dir, "command.txt")
    libs = ["/usr/lib/x86_64-linux-gnu/libliggghts.so"]
    link = os.path.join(build_dir, "plugin", "CMakeFiles", "liggghts_sinter.dir", "link.txt")
    if os.path.exists(link):
        libs = [w for w in open(link).read().split() if w.endswith(".so") and "/lib" in w
                and "liggghts_sinter" not in w]
    cmd = ["c++"] + cxxflags + defines + includes + ["-shared", "-Wl,--no-undefined", "-o", lib, src] + libs
    key = " ".join(cmd) + "\n%f\n" % os.path.getmtime(src)
    if os.path.exists(lib) and os.path.exists(stamp) and open(stamp).read() == key:
        return lib
    _run(cmd, "compile hertz_rebuilt.cpp")
    with open(stamp, "w") as f:
        f.write(key)
    return lib
