"""Install test: `cmake --install BUILD --prefix P` into a fresh temporary prefix, then the tree is
checked and used as a user would, with PV_PLUGIN_PATH only (no SONICVOLUME_PLUGIN, no
PYTHONPATH, no sys.path edit):
- the tree holds the plugin folder and SonicVolume.plugins.xml under lib/paraview-X.Y/plugins (X.Y: the ParaView built against)
  and nothing else: no headers, no static libraries, no CMake package, no loose Python copy;
- the README's pvpython example (the block after the marker in README.md's Install section) and
  the docstring example of sonicvolume/__init__.py run as written, and each must print the
  notes of its MIDI Field (their last line prints the legend's note count).
- SonicVolume.plugins.xml given as PV_PLUGIN_CONFIG_FILE loads the plugin too.

Usage: python3 run_install.py CMAKE BUILD_DIR SOURCE_DIR PVPYTHON RUN_WITH_XVFB XVFB WORKDIR
       PLUGIN_SUBDIR   (lib/paraview-X.Y/plugins, from CMake)
"""
import ast
import os
import re
import shutil
import subprocess
import sys
import tempfile

cmake, build, source, pvpython, with_xvfb, xvfb, work, plugin_subdir = sys.argv[1:9]
os.makedirs(work, exist_ok=True)
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


def readme_example():
    """The ```python block after README.md's install-example marker."""
    with open(os.path.join(source, "README.md")) as f:
        text = f.read()
    match = re.search(r"<!-- install-example[^>]*-->\s*```python\n(.*?)```", text, re.S)
    if match is None:
        raise RuntimeError("README.md has no <!-- install-example --> python block")
    return match.group(1)


def docstring_example():
    """The indented code of sonicvolume/__init__.py's docstring."""
    path = os.path.join(source, "Plugin", "Python", "sonicvolume", "__init__.py")
    with open(path) as f:
        doc = ast.get_docstring(ast.parse(f.read()), clean=False)
    lines = [line[4:] for line in doc.splitlines() if line.startswith("    ")]
    if not lines:
        raise RuntimeError("no indented example in %s's docstring" % path)
    return "\n".join(lines) + "\n"


def run_pvpython(script_text, name, env_extra):
    """Runs a script in pvpython under its own X server with only `env_extra` pointing at the
    installed tree; returns (exit code, output)."""
    script = os.path.join(work, name)
    with open(script, "w") as f:
        f.write(script_text)
    env = {k: v for k, v in os.environ.items()
           if k not in ("PYTHONPATH", "SONICVOLUME_PLUGIN", "PV_PLUGIN_PATH",
                        "PV_PLUGIN_CONFIG_FILE")}
    assignments = ["%s=%s" % kv for kv in env_extra.items()]
    # run_with_xvfb.sh clears PV_PLUGIN_PATH for the command, so `env` sets it inside.
    result = subprocess.run([with_xvfb, xvfb, "env"] + assignments + [pvpython, "--dr", script],
                            cwd=work, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True, timeout=300)
    print("--- %s (%s): exit %d\n%s" % (name, " ".join(assignments), result.returncode,
                                        result.stdout[-3000:]))
    return result.returncode, result.stdout


prefix = tempfile.mkdtemp(prefix="sonicvolume-install-", dir=work)
try:
    subprocess.run([cmake, "--install", build, "--prefix", prefix], check=True, timeout=300,
                   stdout=subprocess.DEVNULL)
    plugins = os.path.join(prefix, plugin_subdir)
    installed = sorted(os.path.relpath(os.path.join(d, f), prefix)
                       for d, _, files in os.walk(prefix) for f in files)
    print("installed:\n  " + "\n  ".join(installed))
    check(os.path.isfile(os.path.join(plugins, "SonicVolume", "SonicVolume.so")), "no plugin")
    check(os.path.isfile(os.path.join(plugins, "SonicVolume.plugins.xml")), "no .plugins.xml")
    for path in installed:
        check(path.startswith(os.path.normpath(plugin_subdir) + os.sep),
              "installed outside the plugin folder: %s" % path)
        check(not re.search(r"\.(h|hxx|txx|a|cmake|py)$", path),
              "installed for no consumer: %s" % path)
    with open(os.path.join(plugins, "SonicVolume.plugins.xml")) as f:
        check('name="SonicVolume"' in f.read(), "SonicVolume.plugins.xml does not name the plugin")

    # The examples print the notes they legend; a pass needs the plugin loaded, the package
    # imported from it and a MIDI Field that ran.
    probe = ("\nprint('sonicvolume from', type(sonicvolume.__loader__).__name__)\n"
             "print('legend notes:', len(sonicvolume.piano_annotations(midi)))\n")
    for name, text in (("readme_example.py", readme_example()),
                       ("docstring_example.py", docstring_example())):
        code, out = run_pvpython(text + probe, name, {"PV_PLUGIN_PATH": plugins})
        check(code == 0, "%s failed (exit %d)" % (name, code))
        check("sonicvolume from ParaViewLoader" in out,
              "%s: sonicvolume did not come from the plugin" % name)
        check("legend notes: 14" in out, "%s: not the 14 notes of two major octaves" % name)

    # The plugins file: ParaView's way to name installed plugins (PV_PLUGIN_CONFIG_FILE loads
    # every plugin it lists; the GUI's plugin manager also honours auto_load).
    code, out = run_pvpython(
        "from paraview.simple import *\nimport sonicvolume\n"
        "print('MIDIField' in dir(), sonicvolume.__version__)\n",
        "plugins_file.py", {"PV_PLUGIN_CONFIG_FILE": os.path.join(plugins, "SonicVolume.plugins.xml")})
    check(code == 0 and "True" in out, "PV_PLUGIN_CONFIG_FILE did not load the plugin")
finally:
    shutil.rmtree(prefix, ignore_errors=True)

print("%d failure(s)" % len(failures))
sys.exit(1 if failures else 0)
